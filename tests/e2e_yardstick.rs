//! End to end, a measurement: the app's frame rate in presentation playback against a bare
//! eframe app (examples/minimal_eframe.rs, built by scripts/build-minimal.sh with the same crates
//! and wasm profile), in the same headless Chromium on WebGL2 (SwiftShader), at the same sizes.
//! The figures go to target/e2e/yardstick_figures.json and the README; the aim (80 % of
//! the bare app's rate) is reported, not asserted.

mod common;
mod support;

use std::path::{Path, PathBuf};
use std::time::Duration;

use support::browser::{
    Server, WEBGL_FLAGS, artifacts, assert_no_console_errors, dist, set_page_size,
    wait_until_running,
};
use support::webdriver::{Driver, Session};

fn minimal_site() -> PathBuf {
    let site = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/minimal-site");
    assert!(
        site.join("minimal_bg.wasm").is_file(),
        "the yardstick is not built: run scripts/build-minimal.sh (scripts/test.sh does)"
    );
    site
}

/// Browser frames per second over `window_s`, counted the same way on both pages: one
/// requestAnimationFrame callback per frame the page draws (both repaint continuously, so a
/// slow frame delays the next callback).
fn frames_per_second(session: &Session, window_s: f64) -> f64 {
    session.execute(
        "window.rafFrames = 0; \
         const tick = () => { window.rafFrames += 1; requestAnimationFrame(tick); }; \
         requestAnimationFrame(tick); return true;",
    );
    // One frame in, so the count starts on a frame boundary.
    session.wait_for("return window.rafFrames >= 1;", Duration::from_secs(20));
    let read = || session.execute("return [window.rafFrames, performance.now()];");
    let start = read();
    std::thread::sleep(Duration::from_secs_f64(window_s));
    let end = read();
    let count = |v: &serde_json::Value, i: usize| v[i].as_f64().unwrap();
    (count(&end, 0) - count(&start, 0)) / ((count(&end, 1) - count(&start, 1)) / 1000.0)
}

#[test]
fn the_app_against_a_bare_eframe_app() {
    let app_server = Server::start(&dist());
    let minimal_server = Server::start(&minimal_site());
    let driver = Driver::start();
    let profile = common::scratch_dir("yardstick");
    let session = driver.session(WEBGL_FLAGS, &profile);
    let mut figures = Vec::new();
    for (w, h) in [(640, 360), (1280, 720)] {
        set_page_size(&session, (w, h));
        session.navigate(&minimal_server.url);
        session.wait_for(
            "const c = document.getElementById('minimal_canvas'); return c && c.width > 0;",
            Duration::from_secs(60),
        );
        std::thread::sleep(Duration::from_secs(2));
        let minimal_fps = frames_per_second(&session, 5.0);
        assert_no_console_errors(&session, "the bare eframe app");

        // A 20 s motion does not wrap around during the measurement.
        session.navigate(&format!(
            "{}?backend=webgl&present=1&duration=20&t=0",
            app_server.url
        ));
        wait_until_running(&session);
        // Long enough for the adaptive quality to settle (a step per four slow frames).
        std::thread::sleep(Duration::from_secs(6));
        let app_fps = frames_per_second(&session, 5.0);
        let summary = session.execute("return window.orthoglide.summary();");
        // What the lowered quality looks like, to be judged by eye.
        std::fs::write(
            artifacts().join(format!("yardstick_app_{w}x{h}.png")),
            session.screenshot(),
        )
        .unwrap();
        assert_no_console_errors(&session, "the app in presentation playback");
        assert!(
            minimal_fps > 0.0 && app_fps > 0.0,
            "{minimal_fps} {app_fps}"
        );
        figures.push(serde_json::json!({
            "size": format!("{w}x{h}"),
            "bare_eframe_fps": minimal_fps,
            "app_presentation_playback_fps": app_fps,
            "app_over_bare": app_fps / minimal_fps,
            "app_render_scale": summary["render_scale"],
            "app_msaa_samples": summary["msaa_samples"],
            "app_frame_ms": summary["frame_ms"],
        }));
    }
    let text = serde_json::to_string_pretty(&figures).unwrap();
    std::fs::write(artifacts().join("yardstick_figures.json"), &text).unwrap();
    eprintln!("yardstick figures: {text}");
}
