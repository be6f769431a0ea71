//! The *Map* tab against the full simulation run here cell by cell or motion by motion: what
//! the balance costs the actuators, where each part of the reduction (the profile, the COM
//! line) pays off, and what the payload and the duration change.

use egui::accesskit::Toggled;
use egui_kittest::kittest::{NodeT, Queryable};
use orthoglide::physics::{
    CaseResult, CaseSpec, CaseSummary, Keep, MotionRequest, RobotParams, Vec3,
};

use egui_kittest::Harness;
use orthoglide::app::{OrthoglideApp, SummarySink};

use super::sized_harness;

/// How case 2's `figure` compares with case 1's over the live map, worked out here target by
/// target with the full simulation: 25 x 25 over [-0.15, 0.15] m on the xy slice through the
/// paper's target (z = -0.11), 101 samples. The cells lower and higher by how many %, and how
/// many unchanged (under 0.05 % either way, as in the headline).
fn live_map_changes(
    cases: [CaseSpec; 2],
    figure: fn(&CaseSummary) -> f64,
) -> (Vec<f64>, Vec<f64>, usize) {
    let robot = RobotParams::default();
    let (mut lower, mut higher, mut unchanged) = (Vec::new(), Vec::new(), 0);
    let at = |k: usize| -0.15 + 0.3 * k as f64 / 24.0;
    for row in 0..25 {
        for column in 0..25 {
            let request = MotionRequest {
                to_m: Vec3::new(at(column), at(row), -0.11),
                samples: 101,
                ..MotionRequest::paper()
            };
            let [baseline, compared] = cases.map(|case| {
                figure(
                    &CaseResult::simulate(&robot, &request, &case)
                        .expect("every cell of this slice solves")
                        .summary,
                )
            });
            let lower_percent = 100.0 * (baseline - compared) / baseline;
            if lower_percent.abs() < 0.05 {
                unchanged += 1;
            } else if lower_percent > 0.0 {
                lower.push(lower_percent);
            } else {
                higher.push(-lower_percent);
            }
        }
    }
    (lower, higher, unchanged)
}

fn most(values: &[f64]) -> f64 {
    values.iter().copied().fold(0.0, f64::max)
}

#[test]
fn the_map_shows_where_the_balance_costs_the_actuators_most() {
    let sink = SummarySink::default();
    let mut harness = sized_harness("tab=map", (1280.0, 800.0), Some(sink.clone()));
    harness.run_steps(6);
    harness.get_by_label("actuator power").click();
    harness.run_steps(6);
    harness.get_by_label_contains("peak actuator power of case 2 against case 1, xy slice");
    let map_ms = || {
        super::summary(&sink)["map_ms"]
            .as_f64()
            .expect("a map was made")
    };
    let with_actuators_ms = map_ms();
    // The largest |f_i rho_i'| of any actuator, each case's.
    let (lower, higher, unchanged) = live_map_changes(CaseSpec::PAPER, |s| s.peak_actuator_power_w);
    // A cost in most of the slice, not everywhere: the map has something to show.
    assert!(
        higher.len() > 300 && !lower.is_empty(),
        "{} {}",
        higher.len(),
        lower.len()
    );
    let mut expected = format!(
        "of 625 cells: lower in {} (by up to {:.1} %), higher in {} (by up to {:.1} %)",
        lower.len(),
        most(&lower),
        higher.len(),
        most(&higher)
    );
    if unchanged > 0 {
        expected += &format!(", unchanged in {unchanged}");
    }
    harness.get_by_label(&expected);
    // Back to the force: the shaking force pays off in every cell, read from the same map (its
    // force peaks are those of the same samples), not made again.
    harness.get_by_label("force").click();
    harness.run_steps(4);
    harness.get_by_label_contains("lower in every cell");
    assert_eq!(map_ms(), with_actuators_ms);
}

#[test]
fn the_map_shows_where_the_com_line_alone_pays_off() {
    let mut harness = sized_harness("tab=map", (1280.0, 800.0), None);
    harness.run_steps(6);
    harness.get_by_label("The COM line alone").click();
    harness.run_steps(6);
    let cases = harness.state().settings().cases;
    assert_eq!(cases[0].to_string(), "platform-line/bang-bang");
    assert_eq!(cases[1], CaseSpec::PAPER[1]);
    harness.get_by_label_contains("peak shaking force of case 2 against case 1, xy slice");
    let (lower, higher, unchanged) = live_map_changes(cases, |s| s.peak_force_n);
    // Planning in COM space pays off in every cell, but by very different amounts across the
    // slice: where it matters is what this map is for.
    assert!(
        higher.is_empty() && unchanged == 0,
        "{higher:?} {unchanged}"
    );
    let least = lower.iter().copied().fold(f64::INFINITY, f64::min);
    assert!(most(&lower) - least > 5.0, "{least} to {}", most(&lower));
    harness.get_by_label(&format!(
        "lower in every cell: by {least:.1} to {:.1} %",
        most(&lower)
    ));
    // A screen reader hears which comparison is shown: the buttons are toggles.
    let toggled = |label: &str| harness.get_by_label(label).accesskit_node().toggled();
    assert_eq!(toggled("The COM line alone"), Some(Toggled::True));
    assert_eq!(toggled("The paper's comparison"), Some(Toggled::False));
    // The paper's comparison is a click away.
    harness.get_by_label("The paper's comparison").click();
    harness.run_steps(4);
    assert_eq!(harness.state().settings().cases, CaseSpec::PAPER);
}

#[test]
fn the_payload_panel_shows_what_the_map_shows_the_actuators_cost_included() {
    let mut harness = sized_harness("tab=map", (1280.0, 800.0), None);
    harness.run_steps(6);
    harness
        .get_by_label("Carry 0.5 kg, planned for 0 kg")
        .click();
    harness.run_steps(6);
    harness.get_by_label("actuator power").click();
    harness.run_steps(6);
    // Worked out here: the robot carrying 0.5 kg, the COM line planned for none, and the plan
    // that knows the payload; the largest |f_i rho_i'| of each case's stored samples.
    let peak_power_w = |robot: &RobotParams, planner: &RobotParams, case: &CaseSpec| {
        CaseResult::run(robot, planner, &MotionRequest::paper(), case, Keep::Samples)
            .expect("the paper's motion")
            .samples
            .iter()
            .map(|s| s.actuator_powers_w.amax())
            .fold(0.0, f64::max)
    };
    let bare = RobotParams::default();
    let mut carrying = bare;
    carrying.masses.payload_kg = 0.5;
    let higher_percent = |planner: &RobotParams| {
        let [baseline, balanced] =
            CaseSpec::PAPER.map(|case| peak_power_w(&carrying, planner, &case));
        100.0 * (balanced - baseline) / baseline
    };
    let (ignored, known) = (higher_percent(&bare), higher_percent(&carrying));
    assert!(ignored > 0.05 && known > 0.05, "{ignored} {known}");
    harness.get_by_label(&format!("peak actuator power {ignored:.1} % higher"));
    // The target's own figures say which plan they are of.
    harness.get_by_label(
        "These figures are of a plan made for the payload carried, 0.5 kg; the panel below plans \
         for 0 kg.",
    );
    harness.get_by_label(&format!(
        "with the plan made for 0 kg; a plan that knows the payload: {known:.1} % higher"
    ));
    harness.get_by_label_contains(
        "How much higher case 2's peak actuator power is than case 1's, against the payload carried",
    );
    // Back to the force: the panel's figures and its chart follow.
    harness.get_by_label("force").click();
    harness.run_steps(4);
    harness.get_by_label_contains("Peak shaking force reduction against the payload carried");
    assert!(
        harness
            .query_by_label_contains("How much higher case 2's peak actuator power")
            .is_none()
    );
}

#[test]
fn the_duration_panel_shows_the_loads_reduction_stays_and_the_actuators_cost_grows_with_speed() {
    let mut harness = sized_harness("tab=map", (1280.0, 800.0), None);
    harness.run_steps(6);
    harness.get_by_label("the duration").click();
    harness.run_steps(6);
    // Worked out here, as the panel samples it (101 samples): the paper's comparison four
    // times as fast and three times as slow as the paper's 1 s.
    let robot = RobotParams::default();
    let change_percent = |duration_s: f64, figure: fn(&CaseSummary) -> f64| {
        let request = MotionRequest {
            duration_s,
            samples: 101,
            ..MotionRequest::paper()
        };
        let [baseline, balanced] = CaseSpec::PAPER.map(|case| {
            figure(
                &CaseResult::simulate(&robot, &request, &case)
                    .expect("the paper's motion")
                    .summary,
            )
        });
        100.0 * (balanced - baseline) / baseline
    };
    let force = |s: &CaseSummary| s.peak_force_n;
    let (fast, slow) = (change_percent(0.25, force), change_percent(3.0, force));
    // The accelerations scale as 1/T^2 in both cases: the ratio, to rounding, stays.
    assert!((fast - slow).abs() < 1e-9, "{fast} {slow}");
    harness.get_by_label(&format!(
        "peak shaking force {:.1} % lower at every duration from 0.25 to 3 s: both cases' peak \
         shaking forces scale as 1/T\u{b2}, as the accelerations do.",
        -fast
    ));
    harness.get_by_label_contains("Peak shaking force reduction against the motion's duration");
    harness.get_by_label("actuator power").click();
    harness.run_steps(6);
    let power = |s: &CaseSummary| s.peak_actuator_power_w;
    let (fast, slow) = (change_percent(0.25, power), change_percent(3.0, power));
    assert!(fast > slow + 5.0, "{fast} {slow}");
    harness.get_by_label(&format!(
        "peak actuator power {fast:.1} % higher at 0.25 s, {slow:.1} % higher at 3 s: the \
         inertial forces scale as 1/T\u{b2}, the weights the actuators hold up do not."
    ));
    harness.get_by_label_contains(
        "How much higher case 2's peak actuator power is than case 1's, against the motion's duration",
    );
    // The span is the motion's own duration's: from a quarter of it to three times it.
    let mut slower = sized_harness("tab=map&duration=2", (1280.0, 800.0), None);
    slower.run_steps(6);
    slower.get_by_label("the duration").click();
    slower.run_steps(6);
    slower.get_by_label_contains("lower at every duration from 0.5 to 6 s");
}

#[test]
fn a_click_on_the_duration_chart_sets_the_duration_and_one_on_the_payload_chart_the_payload() {
    let sink = SummarySink::default();
    let mut harness = sized_harness("tab=map", (1280.0, 800.0), Some(sink.clone()));
    harness.run_steps(6);
    harness.get_by_label("the duration").click();
    harness.run_steps(6);
    let click_across = |harness: &mut Harness<'_, OrthoglideApp>, share: f32| {
        let [x, y, w, h] = super::rect(&super::summary(&sink)["sweep_plot_px"]);
        let at = egui::pos2((x + share as f64 * w) as f32, (y + 0.5 * h) as f32);
        harness.hover_at(at);
        harness.run_steps(1);
        harness.drag_at(at);
        harness.run_steps(1);
        harness.drop_at(at);
        harness.run_steps(6);
    };
    // Three significant figures, by the formatter's rounding rather than the app's arithmetic.
    let three_figures = |value: f64| format!("{value:.2e}").parse::<f64>().expect("a number");
    // The chart spans 0.25 to 3 s and the plot's margins: 80 % across lies between 2.1 and
    // 2.7 s whatever the margins' size.
    click_across(&mut harness, 0.8);
    let duration_s = harness.state().settings().duration_s;
    assert!((2.1..2.7).contains(&duration_s), "{duration_s}");
    assert_eq!(duration_s, three_figures(duration_s));
    // The span stays while the duration lies in it: the marked line moves over the same chart.
    harness.get_by_label_contains("at every duration from 0.25 to 3 s");
    // Typed outside it, in the Motion panel, the duration gets a span of its own: from a
    // quarter of it to three times it.
    super::retype(&mut harness, &format!("{duration_s}"), "8");
    assert_eq!(harness.state().settings().duration_s, 8.0);
    harness.run_steps(4);
    harness.get_by_label_contains("at every duration from 2 to 24 s");
    // The payload chart spans 0 to 2 kg: 25 % across is about half a kilogram, carried.
    harness.get_by_label("the payload").click();
    harness.run_steps(6);
    click_across(&mut harness, 0.25);
    let payload_kg = harness.state().settings().params.masses.payload_kg;
    assert!((0.3..0.7).contains(&payload_kg), "{payload_kg}");
    assert_eq!(payload_kg, three_figures(payload_kg));
}

#[test]
fn a_link_under_each_sweep_chart_shows_the_other_side_of_the_balance() {
    let mut harness = sized_harness("tab=map", (1280.0, 800.0), None);
    harness.run_steps(6);
    let shown = |harness: &Harness<'_, OrthoglideApp>, name: &str| {
        harness.get_by_label(name).accesskit_node().toggled() == Some(Toggled::True)
    };
    assert!(shown(&harness, "force"));
    for vary in ["the payload", "the duration"] {
        harness.get_by_label(vary).click();
        harness.run_steps(4);
        // From the force's chart to the actuators' cost: the Show: choice follows, map and all.
        harness.get_by_label("Show the actuators' cost").click();
        harness.run_steps(4);
        assert!(shown(&harness, "actuator power"), "{vary}");
        harness.get_by_label_contains("How much higher case 2's peak actuator power");
        // And back.
        harness.get_by_label("Show the shaking force").click();
        harness.run_steps(4);
        assert!(shown(&harness, "force"), "{vary}");
        harness.get_by_label_contains("Peak shaking force reduction against the");
    }
}

#[test]
fn a_link_opens_the_map_as_it_was_shared() {
    // A lecture prepared beforehand: the yz slice by the actuators' power, the duration panel,
    // and a plan made for 0.5 kg.
    let query = "tab=map&plane=yz&show=actuator-power&vary=duration&planned_kg=0.5";
    let sink = SummarySink::default();
    let mut harness = sized_harness(query, (1280.0, 800.0), Some(sink.clone()));
    harness.run_steps(8);
    let toggled = |label: &str| harness.get_by_label(label).accesskit_node().toggled();
    for on in ["yz", "actuator power", "the duration"] {
        assert_eq!(toggled(on), Some(Toggled::True), "{on}");
    }
    for off in ["xy", "force", "the payload"] {
        assert_eq!(toggled(off), Some(Toggled::False), "{off}");
    }
    harness.get_by_label_contains("peak actuator power of case 2 against case 1, yz slice");
    // The link the app writes keeps them, and the planned payload the panel shows.
    let written = super::summary(&sink)["query"]
        .as_str()
        .unwrap_or_default()
        .to_owned();
    assert!(
        written.ends_with("&tab=map&plane=yz&show=actuator-power&vary=duration&planned_kg=0.5"),
        "{written}"
    );
    harness.get_by_label("the payload").click();
    harness.run_steps(6);
    harness.get_by_label_contains("with the plan made for 0.5 kg;");
}
