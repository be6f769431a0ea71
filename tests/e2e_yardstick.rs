//! End to end, a measurement: the app's frame rate in presentation playback against a bare
//! eframe app (examples/minimal_eframe.rs, built by scripts/build-minimal.sh with the same crates
//! and wasm profile), in the same headless Chromium on WebGL2 (SwiftShader), at the same sizes.
//! Also while dragging: the app's target handle, and the bare app's plot (which pans), by the same
//! pointer moves. The figures go to target/e2e/yardstick_figures.json and the README; the issue's
//! aim (80 % of the bare app's rate) is reported, not asserted.

mod common;
mod support;

use std::path::{Path, PathBuf};
use std::time::Duration;

use support::browser::{
    Server, WEBGL_FLAGS, artifacts, assert_no_console_errors, dist, set_page_size,
    wait_until_running, x_handle_grip,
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
        // Released, the still picture is redrawn at full quality by the next frame, not by the
        // 1 s heartbeat (the frame that sees the release still draws the drag's quality).
        session.wait_for(
            "const s = window.orthoglide.summary(); \
             return s.msaa_samples === 4 && s.mesh_detail === 'fine' && s.render_scale === 1;",
            Duration::from_millis(800),
        );
        let dragged = session.execute("return window.orthoglide.summary();");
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
            "app_frame_ms_while_dragging": dragged["frame_ms"],
            "size": format!("{w}x{h}"),
            "bare_eframe_fps": minimal_fps,
            "app_presentation_playback_fps": app_fps,
            "app_over_bare": app_fps / minimal_fps,
            "app_render_scale": summary["render_scale"],
            "app_msaa_samples": summary["msaa_samples"],
            "app_mesh_detail": summary["mesh_detail"],
            "app_frame_ms": summary["frame_ms"],
        }));
    }
    let text = serde_json::to_string_pretty(&figures).unwrap();
    std::fs::write(artifacts().join("yardstick_figures.json"), &text).unwrap();
    eprintln!("yardstick figures: {text}");
}
