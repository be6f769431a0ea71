//! Presentation mode's one chart: the force by default, the moment on request (the M key, or
//! the bar's *|M|*), with the readout and the link following; its fit from a phone to 1080p.

use egui::accesskit::Role;
use egui_kittest::kittest::{By, Queryable};
use orthoglide::physics::{CaseSpec, Comparison, MotionRequest, RobotParams, Sample};
use orthoglide::units::measured;

use super::{harness, painted, painted_containing, sized_harness, summary};

/// `value` of a case's samples at `t_s`, drawn straight between the samples either side.
fn at_time(samples: &[Sample], t_s: f64, value: impl Fn(&Sample) -> f64) -> f64 {
    let after = samples
        .iter()
        .position(|sample| sample.t_s > t_s)
        .expect("t is inside the motion");
    let (a, b) = (&samples[after - 1], &samples[after]);
    let along = (t_s - a.t_s) / (b.t_s - a.t_s);
    value(a) + along * (value(b) - value(a))
}

/// Each case's name, |F| and |M| at `t_s` of the paper's motion, each drawn straight between
/// the samples either side.
fn readings_at(t_s: f64) -> Vec<(String, f64, f64)> {
    let comparison = Comparison::run(
        &RobotParams::default(),
        &MotionRequest::paper(),
        &CaseSpec::PAPER,
    )
    .expect("the paper's motion solves");
    comparison
        .cases
        .iter()
        .map(|case| {
            (
                case.title.clone(),
                at_time(&case.samples, t_s, |s| s.force_n.norm()),
                at_time(&case.samples, t_s, |s| s.moment_nm.norm()),
            )
        })
        .collect()
}

#[test]
fn the_m_key_charts_the_moment_and_the_readout_follows() {
    let sink = orthoglide::app::SummarySink::default();
    let mut harness = sized_harness("present=1&t=0.3", (1280.0, 720.0), Some(sink.clone()));
    // Presentation plays as it opens; held still, the readout has one time to be read at.
    harness.key_press(egui::Key::Space);
    harness.run_steps(4);
    assert_eq!(summary(&sink)["playing"], false);
    let t_s = summary(&sink)["time_s"].as_f64().expect("a time");
    let cases = readings_at(t_s);
    harness.get_by_label("|F| now:");
    for (name, force_n, _) in &cases {
        harness.get_by_label(&format!("{name} {} N", measured(*force_n)));
    }

    harness.key_press(egui::Key::M);
    harness.run_steps(4);
    harness.get_by_label("|M| now:");
    assert!(harness.query_by_label("|F| now:").is_none());
    for (name, force_n, moment_nm) in &cases {
        // The two would read alike if the readout had kept the force.
        assert_ne!(measured(*force_n), measured(*moment_nm));
        harness.get_by_label(&format!("{name} {} N m", measured(*moment_nm)));
    }
    // The link carries the choice, and opens on it.
    let query = summary(&sink)["query"]
        .as_str()
        .expect("a query")
        .to_string();
    assert!(query.contains("chart=moment"), "{query}");
    let reopened = harness_at(&query);
    reopened.get_by_label("|M| now:");

    harness.key_press(egui::Key::F);
    harness.run_steps(4);
    harness.get_by_label("|F| now:");
    let query = summary(&sink)["query"]
        .as_str()
        .expect("a query")
        .to_string();
    assert!(
        !query.contains("chart="),
        "the default is not written: {query}"
    );
}

#[test]
fn the_p_key_charts_what_the_balance_costs_the_actuators_and_the_headline_says_it() {
    let sink = orthoglide::app::SummarySink::default();
    let mut harness = sized_harness("present=1&t=0.3", (1280.0, 720.0), Some(sink.clone()));
    harness.key_press(egui::Key::Space);
    harness.run_steps(4);
    harness.key_press(egui::Key::P);
    harness.run_steps(4);
    let t_s = summary(&sink)["time_s"].as_f64().expect("a time");
    // Worked out here from each sample's actuator forces and speeds: the largest |f_i rho_i'|.
    let comparison = Comparison::run(
        &RobotParams::default(),
        &MotionRequest::paper(),
        &CaseSpec::PAPER,
    )
    .expect("the paper's motion solves");
    let largest_w = |sample: &Sample| {
        (0..3)
            .map(|i| (sample.actuator_forces_n[i] * sample.actuator_speed_mps[i]).abs())
            .fold(0.0, f64::max)
    };
    harness.get_by_label("max |P| now:");
    let mut peaks_w = Vec::new();
    for case in &comparison.cases {
        let now_w = at_time(&case.samples, t_s, largest_w);
        harness.get_by_label(&format!("{} {} W", case.title, measured(now_w)));
        peaks_w.push(case.samples.iter().map(largest_w).fold(0.0, f64::max));
    }
    // Beside the force, the figure the chart shows: the peak power, case 2 against case 1, in
    // the moment's place.
    let higher = 100.0 * (peaks_w[1] - peaks_w[0]) / peaks_w[0];
    assert!(higher > 1.0, "the balance costs the actuators: {higher}");
    harness.get_by_label(&format!("peak actuator power {higher:.1} % higher"));
    assert!(harness.query_by_label_contains("peak moment").is_none());
    harness.get_by_label("peak shaking force 32.1 % lower");
    let query = summary(&sink)["query"]
        .as_str()
        .expect("a query")
        .to_string();
    assert!(query.contains("chart=power"), "{query}");
    harness_at(&query).get_by_label("max |P| now:");
    // Back to the moment: the headline says it again.
    harness.key_press(egui::Key::M);
    harness.run_steps(4);
    harness.get_by_label_contains("peak moment");
    assert!(
        harness
            .query_by_label_contains("peak actuator power")
            .is_none()
    );
}

fn harness_at(query: &str) -> egui_kittest::Harness<'static, orthoglide::app::OrthoglideApp> {
    let mut harness = harness(query);
    harness.run_steps(4);
    harness
}

#[test]
fn the_bar_offers_both_charts_and_a_bad_link_keeps_the_force() {
    let mut harness = harness_at("present=1&chart=torque");
    // The link's bad value is named and the rest of it applies.
    harness.get_by_label_contains("'chart': chart 'torque' is not force, moment or power");
    harness.get_by_label("|F| now:");
    // The bar's choice names the quantity as the chart's title and the readout do.
    harness.get_by_label("|M|").click();
    harness.run_steps(4);
    harness.get_by_label("|M| now:");
}

#[test]
fn presentation_fits_a_phone_a_tablet_and_every_projector() {
    // By its height alone a phone held upright got a zoom of 1.76: 222 pt of width, and the
    // headline, the view and the chart ran off its right edge.
    for (width, height) in [
        (390.0, 844.0),
        (768.0, 1024.0),
        (640.0, 360.0),
        (844.0, 390.0),
        (1024.0, 768.0),
        (1280.0, 720.0),
        (1920.0, 1080.0),
    ] {
        let mut harness = sized_harness("present=1", (width, height), None);
        harness.run_steps(6);
        let rightmost = super::layouts::rightmost_widget_px(&harness);
        assert!(
            rightmost <= f64::from(width) + 0.5,
            "at {width}x{height} a widget ends at {rightmost:.0}"
        );
        let compared = harness
            .get_by_label_contains("COM line · bang-bang 1.")
            .rect();
        let baseline = harness
            .get_by_label_contains("platform line · quintic ")
            .rect();
        // On a phone each case's reading gets a line, rather than type too small to read.
        if width < 500.0 {
            assert!(
                baseline.top() >= compared.bottom() - 1.0,
                "at {width}x{height} {baseline:?} is not under {compared:?}"
            );
        } else {
            assert!(
                baseline.left() > compared.right(),
                "at {width}x{height} {baseline:?} is not right of {compared:?}"
            );
        }
        // Type of 14 pt or more: its row, in points, is 1.15 times as tall (23 pt for 20 pt).
        assert!(
            compared.height() >= 1.15 * 14.0,
            "at {width}x{height} the reading's row is {:.1} pt tall",
            compared.height()
        );
    }
}

#[test]
fn a_kiosk_charts_the_force_whatever_its_link_or_a_visitor_asks() {
    // Its tour is about the force, and it offers no way back by touch.
    let mut harness = harness_at("kiosk=1&chart=moment");
    harness.get_by_label("|F| now:");
    assert!(
        harness.query_by_label("|M|").is_none(),
        "a kiosk offers no choice"
    );
    harness.key_press(egui::Key::M);
    harness.run_steps(4);
    harness.get_by_label("|F| now:");
    assert!(harness.query_by_label("|M| now:").is_none());
}

#[test]
fn the_lit_presentation_button_says_how_to_leave() {
    let sink = orthoglide::app::SummarySink::default();
    let mut harness = super::sized_harness("present=1", super::SIZE, Some(sink.clone()));
    harness.run_steps(4);
    harness.get_by_label("Presentation").hover();
    // egui waits a moment before it shows a tooltip; the harness's clock moves with its steps.
    harness.run_steps(6);
    harness.get_by_label_contains("press Esc to leave presentation");
    harness.get_by_label("Presentation").click();
    harness.run_steps(4);
    assert_eq!(super::summary(&sink)["presentation"], false);
}

#[test]
fn a_phone_presenting_keeps_its_bar_in_one_row_with_the_way_out_in_sight() {
    let mut harness = super::sized_harness("present=1", (390.0, 844.0), None);
    harness.run_steps(6);
    let toggle = harness.get_by_label("Presentation").rect();
    let more = harness.get_by_label("More").rect();
    let title = harness.get_by_label("Orthoglide").rect();
    // One row: every item of the bar shares the title's line, inside the window.
    for (name, rect) in [("Presentation", toggle), ("More", more)] {
        assert!(
            (rect.center().y - title.center().y).abs() < 4.0 && rect.right() <= 390.5,
            "{name} at {rect:?}, the title at {title:?}"
        );
    }
    assert!(harness.query_by_label("Record").is_none());
    // The playback bar is a finger's height, as on the phone's own screen (they were 20 pt).
    for name in ["Pause", "|F|", "|M|", "max |P|"] {
        let height_pt = harness.get_by_label(name).rect().height();
        assert!(height_pt >= 36.0, "{name} is {height_pt:.1} pt tall");
    }
    // The headline's and the readout's lines are text and keep their own height: at the
    // controls' 40 pt each row was mostly air, taken from the 3D view.
    let moment = harness.get_by_label_contains("peak moment").rect();
    let readout = harness.get_by_label("|F| now:").rect();
    let gap_pt = readout.top() - moment.bottom();
    assert!(
        (0.0..10.0).contains(&gap_pt),
        "{gap_pt:.1} pt between the moment's line and the readout's"
    );
    harness.get_by_label("More").click();
    harness.run_steps(2);
    harness.get_by_label("Record");
    harness.get_by_label("Reset view");
    // One loop, as on a phone's own bar: a drop-down inside the menu closed the menu before a
    // choice could be made.
    assert!(harness.query_by_label("recording length").is_none());
}

#[test]
fn a_small_projectors_bar_gives_the_scrubber_the_width_rather_than_the_speed() {
    // At 640x360 the scrubber was 70 pt beside the speed's 100 pt: the time is scrubbed all
    // through a talk, the speed set once.
    let mut harness = super::sized_harness("present=1", (640.0, 360.0), None);
    harness.run_steps(6);
    // The bar's two sliders, left to right: the speed's, then the scrubber.
    let mut sliders: Vec<egui::Rect> = harness
        .query_all(By::new().role(Role::Slider))
        .map(|slider| slider.rect())
        .collect();
    sliders.sort_by(|a, b| a.left().total_cmp(&b.left()));
    let [speed, time] = sliders[..] else {
        panic!("the bar has sliders at {sliders:?}");
    };
    let (time_pt, speed_pt) = (time.width(), speed.width());
    assert!(
        time_pt >= 2.0 * speed_pt,
        "the scrubber is {time_pt:.0} pt, the speed {speed_pt:.0} pt"
    );
}

#[test]
fn the_axes_stand_whole_or_not_at_all_beside_the_projectors_key() {
    // In a 640 x 360 window the key reached the view's top right corner, and its plate lay
    // over the axes' "+x".
    for (size, axes_drawn) in [((640.0, 360.0), false), ((1280.0, 720.0), true)] {
        let mut harness = sized_harness("present=1", size, None);
        harness.run_steps(6);
        let key = painted_containing(&harness, "solid, compared");
        assert_eq!(key.len(), 1, "at {size:?} one key: {key:?}");
        let letters: Vec<egui::Rect> = ["+x", "+y", "+z"]
            .iter()
            .flat_map(|letter| painted(&harness, letter))
            .collect();
        for letter in &letters {
            assert!(
                !letter.intersects(key[0]),
                "at {size:?} {letter:?} under the key"
            );
        }
        assert_eq!(!letters.is_empty(), axes_drawn, "at {size:?}: {letters:?}");
    }
}
