//! What the figures say beyond the peaks: the payload panel (what a plan that ignores the
//! payload loses) and where the headline's reduction comes from.

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use orthoglide::physics::{CaseSpec, Comparison, MotionRequest, RobotParams};

use super::sized_harness;

#[test]
fn the_map_tabs_payload_reads_as_the_robot_panels() {
    // Two fixed decimals wrote the panel's 0.125 kg as "0.12 kg" and its 0 as "0.00 kg".
    let mut harness = sized_harness("payload_kg=0.125&tab=map", (1400.0, 900.0), None);
    harness.run_steps(6);
    let carried = harness
        .get_all_by_role(Role::SpinButton)
        .filter_map(|node| node.value())
        .filter(|value| value.contains("kg"))
        .collect::<Vec<_>>();
    assert_eq!(carried, ["0.125 kg", "0 kg"], "{carried:?}");
    // And they look like its fields, white at rest: in egui's grey, beside the panel's
    // buttons, a reviewer took "0 kg" for a button or a disabled control.
    let field_fill = harness.ctx.global_style().visuals.text_edit_bg_color();
    for node in harness
        .get_all_by_role(Role::SpinButton)
        .filter(|node| node.value().is_some_and(|value| value.contains("kg")))
    {
        let field = node.rect();
        let fills = painted_fills(&harness, field);
        assert!(
            fills.contains(&field_fill),
            "{:?} at {field:?} is painted in {fills:?}, not {field_fill:?}",
            node.value()
        );
    }
}

/// The fills of the rectangles egui painted over `rect` (to half a point) in the last frame.
fn painted_fills(
    harness: &egui_kittest::Harness<'static, orthoglide::app::OrthoglideApp>,
    rect: egui::Rect,
) -> Vec<egui::Color32> {
    harness
        .output()
        .shapes
        .iter()
        .filter_map(|clipped| match &clipped.shape {
            egui::Shape::Rect(shape)
                if (shape.rect.min - rect.min).length() < 0.5
                    && (shape.rect.max - rect.max).length() < 0.5 =>
            {
                Some(shape.fill)
            }
            _ => None,
        })
        .collect()
}

#[test]
fn one_click_shows_what_a_plan_that_ignores_the_payload_loses() {
    let mut harness = sized_harness("tab=map", (1400.0, 900.0), None);
    harness.run_steps(6);
    let button = harness.get_by_label("Carry 0.5 kg, planned for 0 kg");
    // A button as wide as its words, not a bar across the column that reads as a field.
    assert!(button.rect().width() < 300.0, "{:?}", button.rect());
    button.click();
    harness.run_steps(4);
    // The robot carries the payload; the plan is still made for none.
    assert_eq!(harness.state().settings().params.masses.payload_kg, 0.5);
    assert!(
        harness
            .query_by_label("Carry 0.5 kg, planned for 0 kg")
            .is_none()
    );
    // AccessKit keeps a label's text as its value.
    let labels: Vec<String> = harness
        .get_all_by_role(Role::Label)
        .filter_map(|node| node.value())
        .collect();
    assert!(
        labels
            .iter()
            .any(|text| text.starts_with("with the plan made for 0 kg;")),
        "{labels:?}"
    );
    // Planned for the bare robot, the carrying robot's COM leaves the line: by a tenth of a
    // millimetre, not by the solver's 1e-12 m.
    let strays_mm = labels
        .iter()
        .find_map(|text| text.split("strays up to ").nth(1))
        .and_then(|rest| rest.split(' ').next())
        .and_then(|number| number.parse::<f64>().ok())
        .unwrap_or_else(|| panic!("no deviation in {labels:?}"));
    assert!(strays_mm > 0.01, "{strays_mm} mm");
    // Under the figures, the chart against the carried payload, whole in the window: 130 pt
    // under its caption.
    let caption = harness
        .get_by_label_contains("against the payload carried: solid, a plan that knows it")
        .rect();
    assert!(caption.bottom() + 130.0 <= 900.0, "{caption:?}");
}

#[test]
fn the_headline_says_on_hover_how_much_of_the_reduction_is_the_profiles() {
    let mut harness = sized_harness("", (1400.0, 900.0), None);
    harness.run_steps(6);
    harness
        .get_by_label("peak shaking force 32.1 % lower")
        .hover();
    // egui waits a moment before it shows a tooltip; the harness's clock moves with its steps.
    harness.run_steps(6);
    // The paper's motion: 27.5 % from the bang-bang profile alone, 32.1 % in all (the CLI's
    // table, `simulate --case platform-line/bang-bang`).
    harness.get_by_label_contains(
        "Bang-bang on the COM line lowers the peak shaking force by 32.1 %; the bang-bang profile \
         alone, on the platform line, lowers it by 27.5 %, so planning in COM space adds 4.6",
    );
}

#[test]
fn the_headline_says_what_the_balance_costs_the_actuators_where_there_is_room() {
    // The paper's motion: the largest |f_i rho_i'| of any actuator over each case's samples,
    // taken here from the samples themselves (5.420 W against 5.049 W: 7.3 % higher).
    let comparison = Comparison::run(
        &RobotParams::default(),
        &MotionRequest::paper(),
        &CaseSpec::PAPER,
    )
    .expect("the paper's motion solves");
    let peak_power_w = |case: usize| {
        comparison.cases[case]
            .samples
            .iter()
            .map(|s| s.actuator_powers_w.amax())
            .fold(0.0, f64::max)
    };
    let higher_percent = 100.0 * (peak_power_w(1) / peak_power_w(0) - 1.0);
    assert!((7.0..7.6).contains(&higher_percent), "{higher_percent}");
    let power_label = format!("peak actuator power {higher_percent:.1} % higher");
    // On a laptop beside the force; on a tablet held upright on the row its cases' names take
    // anyway (students there saw what the balance saves and not what it costs).
    for (size, beside) in [
        ((1400.0, 900.0), "peak shaking force 32.1 % lower"),
        (
            (768.0, 1024.0),
            "COM line · bang-bang against platform line · quintic",
        ),
    ] {
        let mut harness = sized_harness("", size, None);
        harness.run_steps(6);
        let power = harness.get_by_label(&power_label).rect();
        let beside = harness.get_by_label(beside).rect();
        assert!(
            (power.center().y - beside.center().y).abs() < 12.0 && power.right() <= size.0,
            "at {size:?}: {power:?} beside {beside:?}"
        );
    }
    // Not on a phone, whose charts have little height to give, nor on a projector.
    for (query, size) in [("", (390.0, 844.0)), ("present=1", (1280.0, 720.0))] {
        let mut harness = sized_harness(query, size, None);
        harness.run_steps(6);
        assert!(
            harness
                .query_by_label_contains("peak actuator power")
                .is_none(),
            "{query} at {size:?}"
        );
    }
}

/// The headline's peak force reduction, in %.
fn headline_force_percent(
    harness: &egui_kittest::Harness<'static, orthoglide::app::OrthoglideApp>,
) -> f64 {
    let labels: Vec<String> = harness
        .get_all_by_role(Role::Label)
        .filter_map(|node| node.value())
        .collect();
    labels
        .iter()
        .find_map(|text| {
            text.strip_prefix("peak shaking force ")?
                .strip_suffix(" % lower")
        })
        .and_then(|number| number.parse().ok())
        .unwrap_or_else(|| panic!("no headline in {labels:?}"))
}

#[test]
fn the_explanation_shows_each_part_of_the_reduction_on_the_robots() {
    let mut harness = sized_harness("", (1400.0, 900.0), None);
    harness.run_steps(6);
    harness.get_by_label("Explain").click();
    harness.run_steps(4);
    harness.get_by_label("The profile alone").click();
    harness.run_steps(4);
    let [baseline, compared] = harness.state().settings().cases;
    assert_eq!(baseline, CaseSpec::PAPER[0]);
    assert_eq!(compared.to_string(), "platform-line/bang-bang");
    // The figures for the paper's motion: the bang-bang profile alone on the platform
    // line lowers the peak force by 27.5 %, on the COM line by 32.1 %.
    assert_eq!(headline_force_percent(&harness), 27.5);
    harness.get_by_label("The COM line alone").click();
    harness.run_steps(4);
    let [baseline, compared] = harness.state().settings().cases;
    assert_eq!(baseline.to_string(), "platform-line/bang-bang");
    assert_eq!(compared, CaseSpec::PAPER[1]);
    // Against the bang-bang platform line: 1 - (1 - 0.321) / (1 - 0.275) = 6.3 %, within what
    // the two figures' rounding to a tenth leaves (6.2 to 6.5 %).
    let com_line_alone = headline_force_percent(&harness);
    assert!((6.2..=6.5).contains(&com_line_alone), "{com_line_alone}");
    // The panel's lesson says so, not that the profile "leaves it unchanged".
    harness.get_by_label_contains(&format!(
        "the bang-bang profile is case 1's already, so the change is planning in COM space \
         alone: bang-bang on the COM line lowers the peak shaking force by {com_line_alone:.1} %."
    ));
    harness.get_by_label("The paper's comparison").click();
    harness.run_steps(4);
    assert_eq!(harness.state().settings().cases, CaseSpec::PAPER);
    assert_eq!(headline_force_percent(&harness), 32.1);
}

#[test]
fn a_phones_headline_keeps_the_force_and_the_moment_on_one_row() {
    // "peak shaking force 32.1 % lower" and "peak moment 20.6 % lower" overran a 390 px row at
    // the phone's 18 pt: the moment wrapped onto a row of its own, taken from the charts.
    let mut harness = sized_harness("", (390.0, 844.0), None);
    harness.run_steps(6);
    let force = harness
        .get_by_label("peak shaking force 32.1 % lower")
        .rect();
    let moment = harness.get_by_label("peak moment 20.6 % lower").rect();
    assert!(
        (force.center().y - moment.center().y).abs() < 6.0 && moment.left() > force.right(),
        "{force:?} {moment:?}"
    );
    assert!(moment.right() <= 390.0, "{moment:?}");
}

#[test]
fn a_payload_carried_is_in_the_key_and_none_is_not() {
    let mut carrying = super::sized_harness("payload_kg=0.5", (1280.0, 800.0), None);
    carrying.run_steps(8);
    carrying.get_by_label_contains("dark block under the platform: the payload, 0.5 kg");
    let mut bare = super::sized_harness("", (1280.0, 800.0), None);
    bare.run_steps(8);
    assert!(bare.query_by_label_contains("the payload,").is_none());
}
