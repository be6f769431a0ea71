//! The whole app under egui_kittest on the software adapter: snapshots at fixed states, and bad
//! input through the fields and the URL.
//!
//! Regenerate the snapshots with `UPDATE_SNAPSHOTS=1 cargo test --test app_ui`.

mod common;
#[path = "app_ui/first_look.rs"]
mod first_look;
#[path = "app_ui/layouts.rs"]
mod layouts;
#[path = "app_ui/map.rs"]
mod map;
#[path = "app_ui/monkey.rs"]
mod monkey;
#[path = "app_ui/painted.rs"]
mod painted;
#[path = "app_ui/payload.rs"]
mod payload;
#[path = "app_ui/phone.rs"]
mod phone;
#[path = "app_ui/presentation.rs"]
mod presentation;
#[path = "app_ui/units.rs"]
mod units;

use egui::accesskit::Role;
use egui_kittest::kittest::{By, Queryable};
use egui_kittest::{Harness, SnapshotOptions};
use orthoglide::app::settings::Settings;
use orthoglide::app::{OrthoglideApp, SummarySink};
use orthoglide::physics::Vec3;
use painted::{painted, painted_containing};

const SIZE: (f32, f32) = (1400.0, 900.0);

fn harness(query: &str) -> Harness<'static, OrthoglideApp> {
    sized_harness(query, SIZE, None)
}

fn sized_harness(
    query: &str,
    size: (f32, f32),
    sink: Option<SummarySink>,
) -> Harness<'static, OrthoglideApp> {
    let query = query.to_string();
    Harness::builder()
        .with_size(egui::vec2(size.0, size.1))
        .wgpu()
        .build_eframe(move |cc| OrthoglideApp::new(cc, &query, sink))
}

/// The app's `summary()` JSON as the page would publish it.
fn summary(sink: &SummarySink) -> serde_json::Value {
    serde_json::from_str(&sink.borrow()).expect("the summary is JSON")
}

fn rect(value: &serde_json::Value) -> [f64; 4] {
    let a = value.as_array().expect("a rectangle");
    std::array::from_fn(|i| a[i].as_f64().unwrap())
}

fn options() -> SnapshotOptions {
    // Lavapipe is deterministic; the slack covers anti-aliasing on another CPU.
    SnapshotOptions::new().threshold(1.0).max_failed_pixels(400)
}

#[test]
fn default_state_snapshot() {
    let mut harness = harness("");
    harness.run_steps(6);
    assert_eq!(harness.state().settings(), &Settings::default());
    harness.snapshot_options("app_default", &options());
}

#[test]
fn the_link_and_both_downloads_are_one_menu() {
    let mut harness = harness("");
    harness.run_steps(4);
    assert!(harness.query_by_label("Copy link").is_none());
    assert!(
        harness
            .query_by_label("Download CSV: both cases' samples")
            .is_none()
    );
    harness.get_by_label("Share").click();
    harness.run_steps(2);
    harness.get_by_label("Download CSV: both cases' samples");
    harness.get_by_label("Download JSON: the summary and samples");
    harness.get_by_label("Copy link").click();
    harness.run_steps(2);
    assert_eq!(harness.state().message().as_deref(), Some("link copied"));
}

#[test]
fn shared_state_and_presentation_snapshot() {
    let mut harness = harness(
        "to=0.05,-0.06,0.04&duration=0.8&case2=com-line/s-curve:0.3&present=1&t=0.2&az=120",
    );
    harness.run_steps(6);
    let settings = harness.state().settings();
    assert_eq!(settings.to_m, Vec3::new(0.05, -0.06, 0.04));
    assert_eq!(settings.duration_s, 0.8);
    assert_eq!(settings.cases[1].to_string(), "com-line/s-curve:0.3");
    assert!(harness.state().message().is_none());
    // The headline keeps one row, its percentages: the readout right under it names both cases
    // in their colours, larger (a long profile name used to wrap the headline's names onto a
    // row of their own).
    let percent = harness.get_by_label_contains("peak shaking force").rect();
    assert!(
        harness
            .query_by_label(
                "COM line · S-curve (jerk fraction 0.3) against platform line · quintic"
            )
            .is_none()
    );
    let now = harness.get_by_label("|F| now:").rect();
    assert!(
        now.top() >= percent.bottom() - 1.0 && now.top() <= percent.bottom() + 12.0,
        "the readout {now:?} is not right under the headline {percent:?}"
    );
    for name in [
        "platform line · quintic 1.",
        "COM line · S-curve (jerk fraction 0.3) 1.",
    ] {
        harness.get_by_label_contains(name);
    }
    harness.snapshot_options("app_presentation", &options());
}

fn field<'a>(value: &'a str) -> By<'a> {
    By::new().role(Role::TextInput).value(value)
}

/// Types `text` into the field that shows `current`, and commits it with Enter.
fn retype(harness: &mut Harness<'static, OrthoglideApp>, current: &str, text: &str) {
    harness.get(field(current)).focus();
    harness.run_steps(2);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness.get(field(current)).type_text(text);
    harness.run_steps(1);
    harness.key_press(egui::Key::Enter);
    harness.run_steps(3);
}

#[test]
fn bad_field_input_is_refused_with_a_message() {
    let mut harness = harness("");
    harness.run_steps(4);
    let huge = "9".repeat(10_000);
    let mut last_typed = "-0.1";
    for (typed, mentions) in [
        ("abc", "not a number"),
        ("NaN", "not a finite number"),
        (huge.as_str(), "not a finite number"),
        // (0.3, 0.07, -0.11): x^2 + z^2 > L^2, beyond the y leg's reach.
        ("0.3", "too far: the y leg cannot reach it"),
    ] {
        // The marked field keeps what was typed, to be corrected, until it is.
        let current = harness
            .query(field("-0.1"))
            .map_or_else(|| last_typed.to_string(), |_| "-0.1".to_string());
        retype(&mut harness, &current, typed);
        last_typed = typed;
        let message = harness.state().message().unwrap_or_default().to_string();
        assert!(
            message.contains(mentions),
            "typed {:.20}: message {message:?}",
            typed
        );
        assert!(message.len() < 400, "the message quotes the input in full");
        assert_eq!(
            harness.state().settings(),
            &Settings::default(),
            "typed {:.20}",
            typed
        );
        // The field shows what was refused, marked, and the words under it what was kept.
        harness.get(field(typed));
        assert!(harness.query(field("-0.1")).is_none(), "typed {typed:.20}");
    }
    // A good value goes through, clears the message, and the field shows it.
    retype(&mut harness, last_typed, "-0.05");
    harness.get(field("-0.05"));
    assert_eq!(
        harness.state().settings().to_m.x,
        -0.05,
        "{:?} {:?}",
        harness.state().message(),
        harness.state().settings()
    );
    assert!(harness.state().message().is_none());
    assert!(
        !harness
            .get_all_by_role(Role::TextInput)
            .collect::<Vec<_>>()
            .is_empty()
    );
}

#[test]
fn a_mangled_url_still_opens_with_a_message() {
    let huge = "x".repeat(50_000);
    let mut harness = harness(&format!("to=abc&duration=-1&from={huge}&leg_kg=nan&zzz"));
    harness.run_steps(4);
    assert_eq!(harness.state().settings(), &Settings::default());
    let message = harness.state().message().unwrap_or_default();
    for key in ["'to'", "'duration'", "'from'", "'leg_kg'", "'zzz'"] {
        assert!(message.contains(key), "{key} not in {message}");
    }
    // An unreachable target on its own: the paper's example instead, and a message.
    let mut harness = self::harness("to=0.3,0.3,0.3");
    harness.run_steps(4);
    assert_eq!(harness.state().settings(), &Settings::default());
    assert!(
        harness
            .state()
            .message()
            .unwrap_or_default()
            .contains("refused")
    );
}

#[test]
fn arrow_keys_nudge_the_target() {
    let mut harness = harness("");
    harness.run_steps(4);
    let before = harness.state().settings().to_m;
    harness.key_press(egui::Key::ArrowRight);
    harness.run_steps(2);
    harness.key_press_modifiers(egui::Modifiers::SHIFT, egui::Key::ArrowUp);
    harness.run_steps(2);
    let after = harness.state().settings().to_m;
    assert!((after.x - (before.x + 0.001)).abs() < 1e-12, "{after:?}");
    assert!((after.y - (before.y + 0.01)).abs() < 1e-12, "{after:?}");
    assert_eq!(after.z, before.z);
}

#[test]
fn a_refusal_is_worded_beside_its_field_and_snapshotted() {
    let mut harness = harness("");
    harness.run_steps(4);
    let ones = harness.query_all(field("1")).count();
    retype(&mut harness, "1", "0");
    let message = harness.state().message().unwrap_or_default().to_string();
    assert_eq!(
        message,
        "\u{201c}0\u{201d} refused: duration must lie in [0.001, 10000] s; kept 1 s"
    );
    // The marked field reads the refused "0", not the kept 1 (which looked like the value at
    // fault, marked red).
    assert_eq!(harness.query_all(field("1")).count(), ones - 1);
    assert_eq!(harness.state().settings(), &Settings::default());
    // The words stand once, under the field in the panel, not again over the 3D view.
    assert_said_once_under(&harness, &message, "duration [s]");
    harness.snapshot_options("app_refusal", &options());
}

#[test]
fn a_refused_profile_parameter_is_worded_under_its_row() {
    // A trapezoid accelerates for at most half the motion: 0.7 is refused beside its field,
    // once, and the kept 0.3 stays.
    let mut harness = harness("case2=com-line/trapezoidal:0.3");
    harness.run_steps(4);
    retype(&mut harness, "0.3", "0.7");
    let message = harness.state().message().unwrap_or_default().to_string();
    assert!(message.contains("0.7"), "{message}");
    assert_said_once_under(&harness, &message, "  accel fraction");
}

/// `message` is on screen once, under the row labelled `row` and starting left of its label's
/// end: in the panel, not also in the status line over the 3D view.
fn assert_said_once_under(harness: &Harness<'static, OrthoglideApp>, message: &str, row: &str) {
    let shown: Vec<egui::Rect> = harness
        .get_all_by_label(message)
        .map(|node| node.rect())
        .collect();
    let row = harness.get_by_label(row).rect();
    assert_eq!(shown.len(), 1, "{shown:?}");
    assert!(
        shown[0].top() >= row.bottom() - 1.0 && shown[0].left() < row.right(),
        "{shown:?} is not under the row at {row:?}"
    );
}

#[test]
fn a_click_in_the_ranking_loads_that_case_as_case_2() {
    let mut harness = harness("");
    harness.run_steps(4);
    harness.get_by_label("Compare all profiles").click();
    harness.run_steps(4);
    harness.get_by_label("platform line · bang-bang").click();
    harness.run_steps(4);
    assert_eq!(
        harness.state().settings().cases[1].to_string(),
        "platform-line/bang-bang"
    );
    // The rows of the current cases carry their marks, on the same line as their names.
    for (mark, case) in [
        ("case 1", "platform line · quintic"),
        ("case 2", "platform line · bang-bang"),
    ] {
        let (mark, name) = (
            harness.get_by_label(mark).rect(),
            harness.get_by_label(case).rect(),
        );
        assert!(
            mark.left() > name.right() && (mark.center().y - name.center().y).abs() < 4.0,
            "{mark:?} does not follow {name:?}"
        );
    }
    // All ten rows on screen at 900 px, the last one included: it used to wait behind a faint
    // scroll bar, 4 pt past the window's edge.
    let last = harness.get_by_label("platform line · cycloidal").rect();
    assert!(
        last.bottom() <= SIZE.1,
        "the last row ends at {}",
        last.bottom()
    );
    harness.snapshot_options("app_ranking", &options());
}

#[test]
fn a_shared_link_gives_the_cli_the_apps_state_and_peaks() {
    let query = "from=0.02,0.01,-0.03&to=0.05,-0.06,0.04&duration=0.8&case1=platform-line/cycloidal&case2=com-line/s-curve:0.3&payload_kg=0.4&gravity=0,-9.81,0";
    let sink = SummarySink::default();
    let mut harness = sized_harness(query, SIZE, Some(sink.clone()));
    harness.run_steps(4);
    let app = summary(&sink);
    let output = common::orthoglide(&["simulate", "--state", query, "--format", "json"]);
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let cli: serde_json::Value = serde_json::from_slice(&output.stdout).unwrap();
    assert_eq!(cli["to_m"], app["to"]);
    assert_eq!(cli["from_m"], app["from"]);
    assert_eq!(cli["duration_s"], app["duration_s"]);
    assert_eq!(cli["parameters"]["masses"]["payload_kg"], 0.4);
    for (cli_case, app_case) in cli["cases"]
        .as_array()
        .unwrap()
        .iter()
        .zip(app["cases"].as_array().unwrap())
    {
        for key in [
            "name",
            "peak_force_n",
            "peak_moment_nm",
            "peak_actuator_force_n",
            "peak_actuator_power_w",
        ] {
            assert_eq!(cli_case[key], app_case[key], "{key}");
        }
    }
}

#[test]
fn a_click_on_the_map_moves_the_target_to_that_cell() {
    let sink = SummarySink::default();
    let mut harness = sized_harness("", SIZE, Some(sink.clone()));
    harness.run_steps(4);
    harness.get_by_label("Map").click();
    harness.run_steps(4);
    let summary_now = summary(&sink);
    let [x, y, w, h] = rect(&summary_now["map_plot_px"]);
    assert!(w > 150.0 && (w - h).abs() < 1.0, "a square plot: {w} x {h}");
    // The live map is 25 x 25 over [-0.15, 0.15] m on the xy slice through the target (the
    // paper's, z = -0.11). A click 30 % of the way across and up from the bottom-left corner
    // falls in column floor(25 * 0.3) = 7 and row 7: -0.15 + 0.3 * 7 / 24 = -0.0625 on both
    // axes, which the grid's arithmetic makes -0.062499999999999986.
    let click = egui::pos2((x + 0.30 * w) as f32, (y + 0.70 * h) as f32);
    harness.hover_at(click);
    harness.run_steps(1);
    harness.drag_at(click);
    harness.run_steps(1);
    harness.drop_at(click);
    harness.run_steps(4);
    let expected = -0.0625;
    let to = harness.state().settings().to_m;
    assert!(
        (to - Vec3::new(expected, expected, -0.11)).amax() < 1e-12,
        "{to:?}"
    );
    // The link writes it as a person would.
    let query = summary(&sink)["query"]
        .as_str()
        .unwrap_or_default()
        .to_owned();
    assert!(query.contains("to=-0.0625,-0.0625,-0.11&"), "{query}");
    assert!(summary(&sink)["map_ms"].as_f64().is_some());
    harness.snapshot_options("app_map", &options());
}
