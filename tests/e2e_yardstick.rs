//! End to end, a measurement: the app's frame rate in presentation playback against a bare
//! eframe app (examples/minimal_eframe.rs, built by scripts/build-minimal.sh with the same crates
//! and wasm profile), in the same headless Chromium on WebGL2 (SwiftShader), at the same sizes.
//! Also while dragging: the app's target handle, and the bare app's plot (which pans), by the same
//! pointer moves. The figures go to target/e2e/yardstick_figures.json and the README; the issue's
//! aim (80 % of the bare app's rate) is reported, not asserted. And the first frame of each,
//! from a cold cache, to target/e2e/first_frame_figures.json.
//!
//! A benchmark, so not in the test command (whose cold run must stay under 30 minutes; this and
//! the bare app's build were 5 of them): `scripts/yardstick.sh` builds both sites and runs it.

mod common;
mod support;

use std::path::{Path, PathBuf};
use std::time::Duration;

use support::browser::{
    Server, WEBGL_FLAGS, artifacts, assert_no_console_errors, dist, set_page_size,
    wait_for_full_quality, wait_until_running, x_handle_grip,
};
use support::webdriver::{Driver, Session};

fn minimal_site() -> PathBuf {
    let site = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/minimal-site");
    assert!(
        site.join("minimal_bg.wasm").is_file(),
        "the yardstick is not built: run scripts/build-minimal.sh (scripts/yardstick.sh does)"
    );
    site
}

/// Browser frames per second over `window_s`, counted the same way on both pages: one
/// requestAnimationFrame callback per frame the page draws (both repaint continuously, so a
/// slow frame delays the next callback).
fn frames_per_second(session: &Session, window_s: f64) -> f64 {
    raf_fps_during(session, || {
        std::thread::sleep(Duration::from_secs_f64(window_s));
    })
}

/// Pointer moves for a drag there and back along `along` from `grab` (CSS px): long enough to
/// span a few seconds of slow frames.
fn drag_there_and_back(session: &Session, grab: [f64; 2], along: [f64; 2]) {
    let drop = [grab[0] + along[0], grab[1] + along[1]];
    session.drag(grab, drop, 60);
    session.drag(drop, grab, 60);
}

/// Frames per second while `work` runs: requestAnimationFrame callbacks over the page clock.
fn raf_fps_during(session: &Session, work: impl FnOnce()) -> f64 {
    // One counting loop per page: a second loop would count every frame twice.
    session.execute(
        "window.rafFrames = 0; \
         if (!window.rafCounting) { \
           window.rafCounting = true; \
           const tick = () => { window.rafFrames += 1; requestAnimationFrame(tick); }; \
           requestAnimationFrame(tick); \
         } \
         return true;",
    );
    session.wait_for("return window.rafFrames >= 1;", Duration::from_secs(20));
    let read = || session.execute("return [window.rafFrames, performance.now()];");
    let start = read();
    work();
    let end = read();
    let count = |v: &serde_json::Value, i: usize| v[i].as_f64().unwrap();
    (count(&end, 0) - count(&start, 0)) / ((count(&end, 1) - count(&start, 1)) / 1000.0)
}

/// The bare app while the pointer is dragged along its heading: the same input events as the
/// app's drag, on content that stays as it is (dragging its plot would pan the line out of view
/// and make its frames cheaper).
fn bare_fps_while_dragging(session: &Session, size: (u32, u32)) -> f64 {
    let heading = [f64::from(size.0) / 2.0, 18.0];
    raf_fps_during(session, || {
        drag_there_and_back(session, heading, [60.0, 0.0]);
    })
}

/// The app while the target's x handle is dragged 60 px and back (checking that the target
/// moved): frames per second by requestAnimationFrame and by the app's own frame count.
fn app_fps_while_dragging(session: &Session) -> (f64, f64) {
    let read = || {
        session
            .execute("const s = window.orthoglide.summary(); s.now = performance.now(); return s;")
    };
    let before = read();
    let (grab, direction) = x_handle_grip(&before);
    let step = [direction[0] * 60.0, direction[1] * 60.0];
    let mut moved = serde_json::Value::Null;
    let raf_fps = raf_fps_during(session, || {
        session.drag(grab, [grab[0] + step[0], grab[1] + step[1]], 60);
        moved = read();
        session.drag([grab[0] + step[0], grab[1] + step[1]], grab, 60);
    });
    let after = read();
    assert!(
        moved["to"][0].as_f64().unwrap() > before["to"][0].as_f64().unwrap() + 0.002,
        "the drag did not move the target: {} -> {}",
        before["to"],
        moved["to"]
    );
    let number = |v: &serde_json::Value, key: &str| v[key].as_f64().unwrap();
    let app_frames_fps = (number(&after, "frames") - number(&before, "frames"))
        / ((number(&after, "now") - number(&before, "now")) / 1000.0);
    (raf_fps, app_frames_fps)
}

/// Held by each measurement: two at once would share the two cores and halve each other.
static MACHINE: std::sync::Mutex<()> = std::sync::Mutex::new(());

/// Set before each page's own scripts: the page clock when the page first asks for a WebGL2
/// context and when it first submits GPU work. wgpu's GL backend fences each queue submission,
/// so the first `fenceSync` ends the first frame's drawing, on both pages alike.
const FIRST_SUBMIT_SPY: &str = "
  window.firstGl = {};
  const gl = WebGL2RenderingContext.prototype;
  const fenceSync = gl.fenceSync;
  gl.fenceSync = function (...args) {
    if (window.firstGl.submit_ms === undefined) window.firstGl.submit_ms = performance.now();
    return fenceSync.apply(this, args);
  };
  const getContext = HTMLCanvasElement.prototype.getContext;
  HTMLCanvasElement.prototype.getContext = function (...args) {
    if (window.firstGl.context_ms === undefined) window.firstGl.context_ms = performance.now();
    return getContext.apply(this, args);
  };
";

/// Page-clock milliseconds to the first WebGL2 context and to the first frame submitted, for a
/// page opened in a fresh profile (nothing cached), at 1280x720.
fn first_submit(driver: &Driver, url: &str, label: &str) -> (f64, f64) {
    let profile = common::scratch_dir(label);
    let session = driver.session(WEBGL_FLAGS, &profile);
    set_page_size(&session, (1280, 720));
    session.run_before_each_page(FIRST_SUBMIT_SPY);
    session.navigate(url);
    let marks = session.wait_for(
        "const m = window.firstGl; return m && m.submit_ms !== undefined ? m : null;",
        Duration::from_secs(60),
    );
    assert_no_console_errors(&session, label);
    let ms = |key: &str| marks[key].as_f64().unwrap_or(f64::NAN);
    (ms("context_ms"), ms("submit_ms"))
}

/// The machine to itself, a server for each page, and a browser driver.
fn both_pages_alone() -> (std::sync::MutexGuard<'static, ()>, Server, Server, Driver) {
    let alone = MACHINE
        .lock()
        .unwrap_or_else(|poisoned| poisoned.into_inner());
    let app_server = Server::start(&dist());
    let minimal_server = Server::start(&minimal_site());
    (alone, app_server, minimal_server, Driver::start())
}

/// The first frame of each page, three times each, alternating, from a cold cache.
#[test]
#[ignore = "a measurement: scripts/yardstick.sh runs it"]
fn the_first_frame_against_a_bare_eframe_app() {
    let (_alone, app_server, minimal_server, driver) = both_pages_alone();
    let app_url = format!("{}?backend=webgl", app_server.url);
    let mut runs = Vec::new();
    for run in 0..3 {
        let bare = first_submit(&driver, &minimal_server.url, &format!("first-bare-{run}"));
        let app = first_submit(&driver, &app_url, &format!("first-app-{run}"));
        assert!(
            bare.0 < bare.1 && app.0 < app.1,
            "the first frame comes after the context: {bare:?} {app:?}"
        );
        runs.push(serde_json::json!({
            "bare_eframe_context_ms": bare.0,
            "bare_eframe_first_submit_ms": bare.1,
            "app_context_ms": app.0,
            "app_first_submit_ms": app.1,
        }));
    }
    let text = serde_json::to_string_pretty(&runs).unwrap();
    std::fs::write(artifacts().join("first_frame_figures.json"), &text).unwrap();
    eprintln!("first frame figures: {text}");
}

#[test]
#[ignore = "a measurement: scripts/yardstick.sh runs it"]
fn the_app_against_a_bare_eframe_app() {
    let (_alone, app_server, minimal_server, driver) = both_pages_alone();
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
        let minimal_drag_fps = bare_fps_while_dragging(&session, (w, h));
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
        // Dragging, in the ordinary layout (presentation hides nothing the drag needs, but the
        // lecture-hall drag happens in the ordinary one).
        session.navigate(&format!("{}?backend=webgl", app_server.url));
        wait_until_running(&session);
        std::thread::sleep(Duration::from_secs(3));
        let (app_drag_fps, app_drag_frames_fps) = app_fps_while_dragging(&session);
        let (dragged, _) = wait_for_full_quality(&session);
        assert_no_console_errors(&session, "the app while dragging");
        assert!(
            minimal_drag_fps > 0.0 && app_drag_fps > 0.0,
            "{minimal_drag_fps} {app_drag_fps}"
        );
        figures.push(serde_json::json!({
            "bare_eframe_fps_while_dragging": minimal_drag_fps,
            "app_fps_while_dragging": app_drag_fps,
            "app_over_bare_while_dragging": app_drag_fps / minimal_drag_fps,
            "app_own_frames_per_second_while_dragging": app_drag_frames_fps,
            "app_render_scale_after_dragging": dragged["render_scale"],
            "app_msaa_samples_after_dragging": dragged["msaa_samples"],
            "app_mesh_detail_after_dragging": dragged["mesh_detail"],
            "app_quality_trials_after_dragging": dragged["quality_trials"],
            "app_frame_ms_while_dragging": dragged["frame_ms"],
            "size": format!("{w}x{h}"),
            "bare_eframe_fps": minimal_fps,
            "app_presentation_playback_fps": app_fps,
            "app_over_bare": app_fps / minimal_fps,
            "app_render_scale": summary["render_scale"],
            "app_msaa_samples": summary["msaa_samples"],
            "app_mesh_detail": summary["mesh_detail"],
            "app_quality_trials": summary["quality_trials"],
            "app_frame_ms": summary["frame_ms"],
        }));
    }
    let text = serde_json::to_string_pretty(&figures).unwrap();
    std::fs::write(artifacts().join("yardstick_figures.json"), &text).unwrap();
    eprintln!("yardstick figures: {text}");
}
