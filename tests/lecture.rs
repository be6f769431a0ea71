//! The lecture notes (`docs/lecture.md`) against the app: every link opens without a
//! refusal and solves, and every figure the notes quote is the one the physics gives for it.

use orthoglide::app::settings::{Settings, View};
use orthoglide::app::url::apply_query;
use orthoglide::physics::map::{MapSpec, Plane, map_plane_with};
use orthoglide::physics::sampling::Detail;
use orthoglide::physics::summary::Figure;
use orthoglide::physics::sweep::{self, SweepAxis};
use orthoglide::physics::{
    CaseSpec, Comparison, Keep, MotionRequest, PlanningMode, Profile, RobotParams,
};

/// The queries the lecture notes give as links: every code span that starts with `?`.
fn lecture_links(text: &str) -> Vec<&str> {
    text.split('`')
        .skip(1)
        .step_by(2)
        .filter(|span| span.starts_with('?'))
        .collect()
}

#[test]
fn every_link_of_the_lecture_notes_opens_without_a_refusal() {
    let notes = notes();
    let links = lecture_links(&notes);
    assert!(links.len() >= 8, "{links:?}");
    for link in links {
        let (mut settings, mut view) = (Settings::default(), View::default());
        let refused = apply_query(link, &mut settings, &mut view);
        assert!(refused.is_empty(), "{link}: {refused:?}");
        // And the motion it opens solves.
        Comparison::run(&settings.params, &settings.request(), &settings.cases)
            .unwrap_or_else(|err| panic!("{link}: {err}"));
    }
}

/// `text` must quote `figure`, as the lecture notes write it.
fn assert_quotes(text: &str, figure: String, what: &str) {
    assert!(
        text.contains(&figure),
        "docs/lecture.md should quote {what} as {figure:?}"
    );
}

/// The notes, with one space for every run of white space: a figure may wrap across a line.
fn notes() -> String {
    let text = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/lecture.md"))
        .expect("docs/lecture.md");
    text.split_whitespace().collect::<Vec<_>>().join(" ")
}

fn percent(value: f64) -> String {
    format!("{value:.1} %")
}

fn run(cases: &[CaseSpec]) -> Comparison {
    Comparison::run(&RobotParams::default(), &MotionRequest::paper(), cases).expect("solves")
}

/// How much lower case 2's peak actuator power is than case 1's, in %.
fn power_reduction(comparison: &Comparison) -> f64 {
    comparison
        .reduction_percent(1, Figure::PeakActuatorPower)
        .expect("a baseline")
}

#[test]
fn the_notes_quote_the_robots_figures() {
    let notes = notes();
    // Steps 1-3: the paper's comparison, and the profile alone.
    let comparison = run(&CaseSpec::PAPER);
    let force = comparison.force_reduction_percent(1).expect("a baseline");
    assert_quotes(&notes, percent(force), "the force reduction");
    let moment = comparison.moment_reduction_percent(1).expect("a baseline");
    assert_quotes(&notes, percent(moment), "the moment reduction");
    for (case, what) in comparison
        .cases
        .iter()
        .zip(["the quintic's peak", "bang-bang's |F|"])
    {
        assert_quotes(&notes, format!("{:.3} N", case.summary.peak_force_n), what);
    }
    let profile_alone = run(&[CaseSpec::PAPER[0], CaseSpec::PLATFORM_BANG_BANG]);
    let alone = profile_alone
        .force_reduction_percent(1)
        .expect("a baseline");
    assert_quotes(&notes, percent(alone), "the profile alone");
    assert_quotes(
        &notes,
        format!("{:.1} points", force - alone),
        "the COM line's part",
    );
    // Step 2: the peak actuator powers the power chart marks, the balanced one's at
    // mid-motion (to a sample: bang-bang's speed peaks there as its acceleration flips).
    for case in &comparison.cases {
        let peak_w = case.summary.peak_actuator_power_w;
        assert_quotes(&notes, format!("{peak_w:.3} W"), "a peak actuator power");
    }
    let balanced = &comparison.cases[1];
    let step_s = balanced.samples[1].t_s - balanced.samples[0].t_s;
    let mid_s = 0.5 * MotionRequest::paper().duration_s;
    assert!((balanced.summary.peak_actuator_power_time_s - mid_s).abs() <= step_s + 1e-12);
    // Step 4: the actuators' cost of bang-bang, and the trapezoid on the COM line.
    let cost = -power_reduction(&comparison);
    assert_quotes(&notes, format!("{cost:.1} % more"), "bang-bang's cost");
    let trapezoid = CaseSpec {
        mode: PlanningMode::ComLine,
        profile: Profile::catalogue()[2],
    };
    let cheap = run(&[CaseSpec::PAPER[0], trapezoid]);
    let cheap_force = cheap.force_reduction_percent(1).expect("a baseline");
    assert_quotes(&notes, percent(cheap_force), "the trapezoid's force");
    let saving = power_reduction(&cheap);
    assert_quotes(
        &notes,
        format!("{saving:.1} % less"),
        "the trapezoid's power",
    );
}

#[test]
fn the_notes_quote_the_maps_and_the_durations_figures() {
    let notes = notes();
    // Steps 5-6: the app's live map (25 x 25 over +-0.15 m through the target, 101 samples).
    let robot = RobotParams::default();
    let live = MotionRequest {
        samples: 101,
        ..MotionRequest::paper()
    };
    let spec = MapSpec {
        plane: Plane::Xy,
        at_m: live.to_m.z,
        extent_m: 0.15,
        resolution: 25,
    };
    let map = |cases: &[CaseSpec], detail| {
        map_plane_with(&robot, &robot, &live, cases, &spec, detail).expect("the slice")
    };
    let range = |values: Vec<f64>| {
        let least = values.iter().copied().fold(f64::INFINITY, f64::min);
        let most = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        format!("{least:.1} to {most:.1} %")
    };
    let paper_map = map(&CaseSpec::PAPER, Detail::Full);
    let forces = paper_map
        .cells
        .iter()
        .filter_map(|c| c.point.force_reduction_percent());
    assert_quotes(&notes, range(forces.collect()), "the map's range");
    let com_alone = map(
        &[CaseSpec::PLATFORM_BANG_BANG, CaseSpec::PAPER[1]],
        Detail::Loads,
    );
    let alone = com_alone
        .cells
        .iter()
        .filter_map(|c| c.point.force_reduction_percent());
    assert_quotes(&notes, range(alone.collect()), "the COM line alone's range");
    let powers: Vec<f64> = paper_map
        .cells
        .iter()
        .filter_map(|c| c.point.actuator_power_reduction_percent())
        .collect();
    // Higher by more than the headline's "unchanged" (0.05 %).
    let higher: Vec<f64> = powers.iter().filter(|&&p| p <= -0.05).map(|p| -p).collect();
    let cells = format!("higher in {} of {} cells", higher.len(), powers.len());
    assert_quotes(&notes, cells, "the cells the balance costs");
    let most = higher.iter().copied().fold(0.0, f64::max);
    assert_quotes(&notes, format!("by up to {most:.1} %"), "the most it costs");
    let durations = sweep::sweep_with(
        &robot,
        None,
        &live,
        &CaseSpec::PAPER,
        SweepAxis::Duration,
        &[0.25, 3.0],
        Detail::Full,
    )
    .expect("both durations");
    for (point, at) in durations.iter().zip(["0.25 s", "3 s"]) {
        let higher = -point.actuator_power_reduction_percent().expect("solved");
        assert_quotes(
            &notes,
            format!("{higher:.1} % at {at}"),
            "the cost at a duration",
        );
    }
}

#[test]
fn the_notes_quote_what_a_payload_the_plan_ignores_costs() {
    let notes = notes();
    // Step 7: 0.5 kg carried, the plan made for none.
    let (robot, paper) = (RobotParams::default(), MotionRequest::paper());
    let mut carrying = robot;
    carrying.masses.payload_kg = 0.5;
    let ignored =
        Comparison::run_planned(&carrying, &robot, &paper, &CaseSpec::PAPER, Keep::Summary)
            .expect("solves");
    let known = Comparison::run(&carrying, &paper, &CaseSpec::PAPER).expect("solves");
    let instead = format!(
        "{} lower instead of {}",
        percent(ignored.force_reduction_percent(1).expect("a baseline")),
        percent(known.force_reduction_percent(1).expect("a baseline"))
    );
    assert_quotes(&notes, instead, "what ignoring the payload costs");
    let strays_mm = ignored.cases[1].summary.max_com_deviation_m * 1e3;
    assert_quotes(&notes, format!("{strays_mm:.2} mm"), "the COM's deviation");
}
