//! The whole app under egui_kittest on the software adapter: snapshots at fixed states, and bad
//! input through the fields and the URL.
//!
//! Regenerate the snapshots with `UPDATE_SNAPSHOTS=1 cargo test --test app_ui`.

use egui::accesskit::Role;
use egui_kittest::kittest::{By, Queryable};
use egui_kittest::{Harness, SnapshotOptions};
use orthoglide::app::OrthoglideApp;
use orthoglide::app::settings::Settings;
use orthoglide::physics::Vec3;

const SIZE: (f32, f32) = (1400.0, 900.0);

fn harness(query: &str) -> Harness<'static, OrthoglideApp> {
    let query = query.to_string();
    Harness::builder()
        .with_size(egui::vec2(SIZE.0, SIZE.1))
        .wgpu()
        .build_eframe(move |cc| OrthoglideApp::new(cc, &query, None))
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
    for (typed, mentions) in [
        ("abc", "not a number"),
        ("NaN", "not a finite number"),
        (huge.as_str(), "not a finite number"),
        // (0.3, 0.07, -0.11): x^2 + z^2 > L^2, beyond the y leg's reach.
        ("0.3", "refused"),
    ] {
        retype(&mut harness, "-0.1", typed);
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
        // The field shows the accepted value again.
        harness.get(field("-0.1"));
    }
    // A good value goes through and clears the message.
    retype(&mut harness, "-0.1", "-0.05");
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
