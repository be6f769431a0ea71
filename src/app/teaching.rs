//! The explanation panel: the method in five sentences, its equations, and how to read the
//! charts.

use egui::RichText;

use super::OrthoglideApp;
use super::refusal::Cause;
use crate::physics::CaseSpec;

const METHOD: [&str; 5] = [
    "The Orthoglide's three orthogonal actuators push parallelogram legs that keep its platform translating.",
    "Every motion accelerates the robot's common centre of mass (COM): that takes the shaking force F = M s'' (M: total moving mass, s'': COM acceleration), and the frame feels its reaction, -F.",
    "Usually the platform follows a straight line with a quintic profile, whose peak acceleration is 10 S / (sqrt(3) t^2) for a stroke S in time t.",
    "The paper moves the COM itself on a straight line with a bang-bang profile instead, whose peak 4 S / t^2 is the least any rest-to-rest motion can have: about 31 % less.",
    "At every instant a 3x3 nonlinear system (eq. 12) gives the platform pose whose COM lies on that line, and the inverse kinematics gives the actuators.",
];

const EQUATIONS: [&str; 6] = [
    "F = M s''                       shaking force (eq. 4)",
    "quintic:   |a|max = 10 S / (sqrt(3) t^2) = 5.77 S / t^2",
    "bang-bang: |a|max = 4 S / t^2   (1 - 4 sqrt(3)/10 = 31 % less)",
    "M S = (m1 (1 - lambda) + m2) rho + (3 lambda m1 + m3) p + 2 mu m2 l",
    "rho_x = p_x + s_x sqrt(L^2 - p_y^2 - p_z^2)  (and y, z alike)",
    "f = q_rho + J^-T q_P            actuator forces by virtual work, gravity included",
];

/// What in the charts looks odd at first sight and is the model, not a glitch.
const READING: [&str; 6] = [
    "Bang-bang on the COM line has a flat |F|: its COM acceleration keeps one size and only flips sign at mid-motion.",
    "The shaking moment |M| is taken about O, where the three actuator axes meet (the platform's home pose, p = 0), and counts the links' inertia only, as the frame feels it.",
    "A bang-bang profile's shaking moment jumps at mid-motion, where its acceleration flips sign at once.",
    "The actuator forces hold the robot up against gravity: with the paper's masses the vertical (z) one stays near 20 N, at rest too.",
    "Balancing is not free. Bang-bang's peak speed is 2 S / t against the quintic's 1.875 S / t, and its acceleration is still at full size at that speed. The power that holds the robot up against gravity grows with that speed, and in the paper's 1 s motion it is most of the peak (the z actuator braking the descent): 7 % higher. The power that accelerates the robot peaks about a fifth higher (8 M S^2 / t^3 against 6.7 M S^2 / t^3 for a point mass of mass M), and it takes over as the motion gets faster.",
    "So the faster the motion, the more the balance costs the actuators. The Map tab shows where (Show: actuator power) and at what speed (Vary: the duration); Compare all profiles names the profile that lowers the force for the least actuator power.",
];

/// The three comparisons that take the paper's reduction apart, each as (button, what it
/// isolates, [case 1, case 2]). A lecturer asked "how much is the profile, how much the COM
/// line?" can show each part on the robots and the charts, not only state it.
const COMPARISONS: [(&str, &str, [CaseSpec; 2]); 3] = [
    (
        "The paper's comparison",
        "the whole method: the COM on a line with bang-bang against the platform on a line with a quintic",
        CaseSpec::PAPER,
    ),
    (
        "The profile alone",
        "both platforms on the same line; bang-bang against the quintic",
        [CaseSpec::PAPER[0], CaseSpec::PLATFORM_BANG_BANG],
    ),
    (
        "The COM line alone",
        "both with bang-bang; the COM on a line against the platform on a line",
        [CaseSpec::PLATFORM_BANG_BANG, CaseSpec::PAPER[1]],
    ),
];

/// The model document: served beside the app on the web (web/build.sh copies it), in the
/// repository natively.
const MODEL_DOCUMENT: &str = if cfg!(target_arch = "wasm32") {
    "model.md"
} else {
    "docs/model.md"
};

impl OrthoglideApp {
    /// The panel, scrolling, with a picked comparison loaded as the two cases.
    pub(super) fn teaching_panel(&mut self, ui: &mut egui::Ui) {
        let lesson = self.explain_lesson();
        let cases = self.settings.cases;
        let picked = egui::ScrollArea::vertical()
            .show(ui, |ui| show(ui, lesson, &cases))
            .inner;
        if let Some(pair) = picked {
            self.propose(Cause::Other, |s| s.cases = pair);
        }
    }
}

/// The panel; `lesson` is the baseline's name and how the current motion's reduction splits
/// between the profile and planning in COM space (`ranking::Lesson::sentence`), `cases` the
/// cases shown. Returns the cases of a comparison the user picked.
fn show(
    ui: &mut egui::Ui,
    lesson: Option<(String, String)>,
    cases: &[CaseSpec; 2],
) -> Option<[CaseSpec; 2]> {
    ui.heading("How it works");
    for (index, sentence) in METHOD.iter().enumerate() {
        ui.label(format!("{}. {sentence}", index + 1));
    }
    if let Some((baseline, sentence)) = lesson {
        ui.add_space(6.0);
        ui.label(RichText::new("This motion").strong());
        ui.label(format!(
            "Against case 1 ({baseline}), {sentence} Compare all profiles ranks the ten."
        ));
    }
    let picked = comparisons(ui, cases);
    ui.add_space(6.0);
    ui.label(RichText::new("Equations").strong());
    for equation in EQUATIONS {
        ui.label(RichText::new(equation).monospace());
    }
    ui.add_space(6.0);
    ui.label(RichText::new("Reading the charts").strong());
    for sentence in READING {
        ui.label(sentence);
    }
    ui.add_space(6.0);
    ui.label(
        RichText::new(
            "Source: J. Geng, V. Arakelian, D. Chablat, \"Shaking Force Balancing of the Orthoglide\".",
        )
        .small(),
    );
    ui.horizontal(|ui| {
        ui.label(RichText::new("Conventions, equations and the paper's errata:").small());
        ui.hyperlink_to(RichText::new("the model document").small(), MODEL_DOCUMENT)
            .on_hover_text(MODEL_DOCUMENT);
    });
    picked
}

/// The comparisons under their heading, each with what it isolates.
fn comparisons(ui: &mut egui::Ui, cases: &[CaseSpec; 2]) -> Option<[CaseSpec; 2]> {
    ui.add_space(6.0);
    ui.label(RichText::new("See each part on the robots").strong());
    comparison_buttons(ui, cases, true)
}

/// One button per comparison, the one shown selected; the cases of the one clicked. Where
/// `described`, a line under each says what it isolates; otherwise its tooltip does.
pub(super) fn comparison_buttons(
    ui: &mut egui::Ui,
    cases: &[CaseSpec; 2],
    described: bool,
) -> Option<[CaseSpec; 2]> {
    let mut picked = None;
    for (button, isolates, pair) in COMPARISONS {
        let shown = *cases == pair;
        let names = format!("case 1: {}; case 2: {}", pair[0].title(), pair[1].title());
        let hover = if described {
            names
        } else {
            format!("{isolates} ({names})")
        };
        // The app's framed toggle: as selectable labels, the unselected read as plain text.
        let response = super::buttons::toggle(ui, shown, button).on_hover_text(hover);
        if response.clicked() && !shown {
            picked = Some(pair);
        }
        if described {
            ui.weak(isolates);
        }
    }
    picked
}
