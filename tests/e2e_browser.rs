//! End to end: the built site (dist/, from web/build.sh) in Debian's headless Chromium, on
//! WebGPU and on WebGL2, driven over WebDriver. Screenshots and the measured figures go to
//! target/e2e/.

mod common;
mod support;

use std::time::Duration;

use serde_json::Value;
use support::browser::{
    FullQualityTimes, Server, WEBGL_FLAGS, WEBGPU_FLAGS, artifacts, assert_no_console_errors,
    assert_peaks_match_cli, dist, settled_summary, vec3, wait_for_full_quality, wait_until_running,
    x_handle_grip,
};
use support::webdriver::{Driver, Session};

fn distinct_colours(image: &image::RgbaImage, region: (u32, u32, u32, u32)) -> usize {
    let (x0, y0, w, h) = region;
    let mut colours: Vec<[u8; 4]> = (y0..y0 + h)
        .flat_map(|y| (x0..x0 + w).map(move |x| (x, y)))
        .map(|(x, y)| image.get_pixel(x, y).0)
        .collect();
    colours.sort_unstable();
    colours.dedup();
    colours.len()
}

/// Drags the x handle of the target 80 px along its screen direction (read where the handles
/// are once the layout has settled) and returns the summary once the target has moved, with how
/// long after the release and after the frame before it the full-quality frame began (ms). Checks
/// that the drag built no shaders or pipelines and rewrote the address bar at most twice, that
/// the released picture is drawn at full quality again, and that the address bar holds the new
/// target after the release.
fn drag_the_x_handle(session: &Session, name: &str) -> (Value, FullQualityTimes) {
    let settled = settled_summary(session);
    let (grab, direction) = x_handle_grip(&settled);
    let drop = [grab[0] + direction[0] * 80.0, grab[1] + direction[1] * 80.0];
    // Count the address bar's rewrites during the drag (one per frame made drags a fifth
    // slower), and the shaders and pipelines built (the lowered quality's renderer, built on
    // first need, stalled the first drag for half a second on SwiftShader).
    session.execute(
        "window.addressWrites = 0; const replace = history.replaceState.bind(history); \
         history.replaceState = (...args) => { window.addressWrites += 1; replace(...args); }; \
         window.buildsDuringDrag = 0; \
         const count = (proto, name) => { if (!proto || !proto[name]) return; const f = proto[name]; \
           proto[name] = function (...args) { window.buildsDuringDrag += 1; return f.apply(this, args); }; }; \
         count(window.WebGL2RenderingContext && WebGL2RenderingContext.prototype, 'compileShader'); \
         count(window.GPUDevice && GPUDevice.prototype, 'createRenderPipeline'); \
         count(window.GPUDevice && GPUDevice.prototype, 'createShaderModule'); \
         return true;",
    );
    session.drag(grab, drop, 30);
    let (_, full_quality_after) = wait_for_full_quality(session);
    let after = session.wait_for(
        "const s = window.orthoglide.summary(); return s.to[0] != -0.1 ? s : null;",
        Duration::from_secs(20),
    );
    // Once released, the address bar holds the new target (as written, to the millimetre).
    let address_x = session.wait_for(
        &format!(
            "const x = Number(new URLSearchParams(location.search).get('to').split(',')[0]); \
             return Math.abs(x - {}) < 1e-3 ? [x, window.addressWrites] : null;",
            after["to"][0]
        ),
        Duration::from_secs(5),
    );
    let builds = session.execute("return window.buildsDuringDrag;");
    assert_eq!(
        builds, 0,
        "{name}: shaders or pipelines were built during the drag"
    );
    assert!(
        address_x[1].as_f64().unwrap() <= 2.0,
        "{name}: the address bar was rewritten {} times during one drag of 30 moves",
        address_x[1]
    );
    (after, full_quality_after)
}

struct BackendRun {
    name: &'static str,
    screenshot: image::RgbaImage,
    first_frame_ms: f64,
    /// What the first frame waited for: entry point, app set-up began and ended (page clock).
    startup_ms: [f64; 3],
    drag_frame_ms: f64,
    full_quality_after: FullQualityTimes,
    solve_ms: f64,
    charts_ms: f64,
}

fn run_backend(driver: &Driver, server: &Server, name: &'static str, flags: &[&str]) -> BackendRun {
    let profile = common::scratch_dir(name);
    let session = driver.session(flags, &profile);
    let param = if name == "webgpu" { "webgpu" } else { "webgl" };
    session.navigate(&format!("{}?backend={param}", server.url));
    let before = wait_until_running(&session);

    assert_eq!(
        before["backend"], name,
        "the app runs on {}",
        before["backend"]
    );
    assert_eq!(
        vec3(&before["to"]),
        [-0.1, 0.07, -0.11],
        "the paper's target by default"
    );
    assert_peaks_match_cli(&before);
    // The page loads the WebGPU build where it gets a WebGPU adapter and the WebGL2 one
    // elsewhere; it fetches that wasm ahead (a preload) and the glue takes that response: one
    // fetch, and none of the other build.
    let (wanted, other) = if name == "webgpu" {
        ("orthoglide-webgpu_bg.wasm", "orthoglide_bg.wasm")
    } else {
        ("orthoglide_bg.wasm", "orthoglide-webgpu_bg.wasm")
    };
    let fetches = |file: &str| {
        session.execute(&format!(
            "return performance.getEntriesByType('resource') \
               .filter((entry) => entry.name.endsWith('/{file}')).length;"
        ))
    };
    assert_eq!(fetches(wanted), 1, "{name}: {wanted} fetched once");
    assert_eq!(fetches(other), 0, "{name}: {other} not fetched");
    // Chromium takes brotli: the wasm crossed the wire as its .br twin's bytes and was decoded
    // to the file itself.
    let body_sizes = session.execute(&format!(
        "const entry = performance.getEntriesByType('resource')            .find((entry) => entry.name.endsWith('/{wanted}'));          return [entry.encodedBodySize, entry.decodedBodySize];"
    ));
    let file_size = |file: &str| {
        std::fs::metadata(support::browser::dist().join(file))
            .unwrap()
            .len()
    };
    assert_eq!(
        body_sizes,
        serde_json::json!([file_size(&format!("{wanted}.br")), file_size(wanted)]),
        "{name}: {wanted} sent as its brotli twin"
    );
    // Let a few more frames land before the screenshot.
    std::thread::sleep(Duration::from_millis(500));
    let png = session.screenshot();
    std::fs::write(artifacts().join(format!("{name}.png")), &png).unwrap();
    let screenshot = image::load_from_memory(&png).unwrap().to_rgba8();
    // The 3D viewport (right of the controls, above the charts) is drawn, not blank.
    let viewport = (420, 80, 800, 400);
    assert!(
        distinct_colours(&screenshot, viewport) > 300,
        "{name}: the 3D viewport looks blank"
    );

    let (after, full_quality_after) = drag_the_x_handle(&session, name);
    let (to_before, to_after) = (vec3(&before["to"]), vec3(&after["to"]));
    assert!(
        to_after[0] > to_before[0] + 0.005,
        "{name}: x moved {to_before:?} -> {to_after:?}"
    );
    assert_eq!(
        to_after[1], to_before[1],
        "{name}: only x moves when dragging the x handle"
    );
    assert_eq!(to_after[2], to_before[2]);
    let force = |s: &Value| s["cases"][1]["peak_force_n"].as_f64().unwrap();
    assert!(
        (force(&after) - force(&before)).abs() > 1e-6,
        "{name}: the charts' peaks did not change"
    );
    assert_peaks_match_cli(&after);
    let drag_frame_ms = after["frame_ms"].as_f64().unwrap();
    assert_no_console_errors(&session, name);
    let mark = |key: &str| before["startup_ms"][key].as_f64().unwrap_or(f64::NAN);
    let startup_ms = [mark("entry"), mark("app_new_began"), mark("app_new_ended")];
    let first_frame_ms = before["first_frame_ms"].as_f64().unwrap_or(f64::NAN);
    // Each step comes after the one before it, and all of them before the first frame.
    let steps = [
        0.0,
        startup_ms[0],
        startup_ms[1],
        startup_ms[2],
        first_frame_ms,
    ];
    assert!(
        steps.windows(2).all(|pair| pair[0] <= pair[1]),
        "{name}: start-up steps out of order: {steps:?}"
    );
    BackendRun {
        name,
        screenshot,
        first_frame_ms: before["first_frame_ms"].as_f64().unwrap_or(f64::NAN),
        startup_ms,
        drag_frame_ms,
        full_quality_after,
        solve_ms: after["solve_ms"].as_f64().unwrap(),
        charts_ms: after["charts_ms"].as_f64().unwrap(),
    }
}

#[test]
fn the_app_in_headless_chromium() {
    let dist = dist();
    let server = Server::start(&dist);
    let driver = Driver::start();
    let runs = [
        run_backend(&driver, &server, "webgpu", WEBGPU_FLAGS),
        run_backend(&driver, &server, "webgl2", WEBGL_FLAGS),
    ];

    // sRGB handled alike: the same UI and scene pixels on both backends.
    for (x, y, what) in [
        (20, 600, "controls panel"),
        (1250, 120, "viewport background"),
        (700, 20, "top bar"),
    ] {
        let (a, b) = (
            runs[0].screenshot.get_pixel(x, y).0,
            runs[1].screenshot.get_pixel(x, y).0,
        );
        let gap = (0..3).map(|c| a[c].abs_diff(b[c])).max().unwrap();
        assert!(
            gap <= 3,
            "{what} at ({x}, {y}): webgpu {a:?} vs webgl2 {b:?}"
        );
    }
    let background = orthoglide::scene::palette::BACKGROUND;
    let pixel = runs[1].screenshot.get_pixel(1250, 120).0;
    let gap = [background.r, background.g, background.b]
        .iter()
        .zip(pixel)
        .map(|(a, b)| a.abs_diff(b))
        .max()
        .unwrap();
    assert!(
        gap <= 3,
        "viewport background {pixel:?} is not the palette's {background:?}"
    );

    let profile = common::scratch_dir("state");
    let session = driver.session(WEBGL_FLAGS, &profile);
    // A shared link sets the state.
    let shared = "?backend=webgl&from=0.02,0.01,-0.03&to=0.05,-0.06,0.04&duration=0.8&case2=com-line/s-curve:0.3";
    session.navigate(&format!("{}{shared}", server.url));
    let state = wait_until_running(&session);
    assert_eq!(vec3(&state["from"]), [0.02, 0.01, -0.03]);
    assert_eq!(vec3(&state["to"]), [0.05, -0.06, 0.04]);
    assert_eq!(state["duration_s"], 0.8);
    assert_eq!(state["cases"][1]["name"], "com-line/s-curve:0.3");
    assert!(state["message"].is_null(), "{}", state["message"]);
    assert_peaks_match_cli(&state);
    assert_no_console_errors(&session, "shared link");

    // Garbage in the URL: the app runs with the defaults and says what it ignored.
    let huge = "9".repeat(20_000);
    let garbage =
        format!("?backend=webgl&to=abc&duration=NaN&from=1e400,0,0&case1={huge}&leg_kg=-1&t=%zz");
    session.navigate(&format!("{}{garbage}", server.url));
    let state = wait_until_running(&session);
    assert_eq!(vec3(&state["to"]), [-0.1, 0.07, -0.11]);
    let message = state["message"].as_str().unwrap_or_default();
    assert!(
        message.contains("'to'") && message.contains("'duration'"),
        "{message}"
    );
    // An unreachable target in the URL is refused the same way.
    session.navigate(&format!("{}?backend=webgl&to=0.3,0.3,0.3", server.url));
    let state = wait_until_running(&session);
    assert_eq!(vec3(&state["to"]), [-0.1, 0.07, -0.11]);
    assert!(
        state["message"]
            .as_str()
            .unwrap_or_default()
            .contains("refused")
    );
    let frames = state["frames"].as_u64().unwrap();
    session.wait_for(
        &format!("return window.orthoglide.summary().frames > {frames};"),
        Duration::from_secs(10),
    );
    assert_no_console_errors(&session, "bad URLs");

    // A panic is shown on the page, not left as a frozen canvas.
    session.execute("try { window.orthoglide.panicForTests(); } catch (e) {} return null;");
    let status = session.wait_for(
        "const s = document.getElementById('status'); return s.className == 'error' ? s.textContent : null;",
        Duration::from_secs(10),
    );
    assert!(
        status
            .as_str()
            .unwrap_or_default()
            .contains("The app stopped"),
        "{status}"
    );

    write_figures(&runs);
}

/// The timings of each backend's run, for the README.
fn write_figures(runs: &[BackendRun]) {
    let figures: Vec<Value> = runs
        .iter()
        .map(|run| {
            serde_json::json!({
                "backend": run.name,
                "first_frame_ms": run.first_frame_ms,
                "entry_ms": run.startup_ms[0],
                "app_new_began_ms": run.startup_ms[1],
                "app_new_ended_ms": run.startup_ms[2],
                "frame_ms_while_dragging": run.drag_frame_ms,
                "full_quality_after_release_ms": run.full_quality_after.after_release_ms,
                "full_quality_after_previous_frame_began_ms": run.full_quality_after.after_previous_began_ms,
                "full_quality_after_previous_work_ms": run.full_quality_after.after_previous_work_ms,
                "solve_ms_both_cases": run.solve_ms,
                "charts_ms": run.charts_ms,
            })
        })
        .collect();
    let text = serde_json::to_string_pretty(&figures).unwrap();
    std::fs::write(artifacts().join("figures.json"), &text).unwrap();
    eprintln!("e2e figures: {text}");
}
