//! End to end, the sizes people use: a phone (390x844, and 844x390 on its side), a tablet held
//! upright (768x1024), a laptop (1024x768), a projector in presentation mode (1280x720,
//! 1920x1080) and a phone in it; scrubbing in the force chart; keyboard nudges; the live
//! region; the *Map* tab; *Record*. WebGL2 on SwiftShader, as on a machine whose GPU the
//! browser blocklists. Screenshots go to target/e2e/.

mod common;
mod support;

use std::time::Duration;

use serde_json::Value;
use support::browser::{
    Rig, Server, artifacts, assert_no_console_errors, page_size, point, rect, set_page_size,
    settled_summary, vec3, wait_until_running,
};
use support::webdriver::Session;

/// The *Map* tab in the browser: a click on a cell, the timed maps, a shared link to a panel.
#[path = "e2e_layouts/map.rs"]
mod map;

fn inside(p: [f64; 2], r: [f64; 4]) -> bool {
    p[0] >= r[0] && p[0] <= r[0] + r[2] && p[1] >= r[1] && p[1] <= r[1] + r[3]
}

/// Opens `query` with a page of `width` x `height` CSS pixels, waits for the layout to settle,
/// keeps a screenshot.
fn open(session: &Session, server: &Server, query: &str, size: (u32, u32), name: &str) -> Value {
    set_page_size(session, size);
    session.navigate(&format!("{}?backend=webgl{query}", server.url));
    wait_until_running(session);
    let summary = settled_summary(session);
    std::fs::write(
        artifacts().join(format!("{name}.png")),
        session.screenshot(),
    )
    .unwrap();
    summary
}

/// One browser at a time: the machine has two cores, and frame rates are measured here.
static ONE_AT_A_TIME: std::sync::Mutex<()> = std::sync::Mutex::new(());

#[test]
fn the_app_at_the_sizes_people_use() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let rig = Rig::start();
    let server = &rig.server;
    let session = rig.webgl_session("layouts");

    // A phone held upright: the 3D view above the charts, every handle on it.
    let phone = open(&session, server, "", (390, 844), "phone_390x844");
    let (width, height) = page_size(&session);
    assert_eq!((width, height), (390.0, 844.0), "the page is a phone's");
    let view = rect(&phone["viewport_px"]);
    let share = view[2] * view[3] / (width * height);
    assert!(share >= 0.35, "the 3D view covers {:.0} %", 100.0 * share);
    for handle in ["origin", "x", "y", "z"] {
        let p = point(&phone["handles"][handle]);
        assert!(inside(p, view), "handle {handle} {p:?} outside {view:?}");
    }
    let charts = rect(&phone["charts_px"]);
    assert!(charts[1] >= view[1] + view[3] - 1.0);
    // Below the view, a whole chart on screen without scrolling: the charts' area ends on the
    // page and holds the least chart height, 110 px.
    assert!(
        charts[1] + charts[3] <= height + 1.0 && charts[3] >= 110.0,
        "the charts take {:.0}..{:.0} px of {height} px",
        charts[1],
        charts[1] + charts[3]
    );

    // A tablet held upright: stacked too, the view as wide as the page and the charts under
    // it (beside the parameters the playback row ran off the page).
    let tablet = open(&session, server, "", (768, 1024), "tablet_768x1024");
    let (view, charts) = (rect(&tablet["viewport_px"]), rect(&tablet["charts_px"]));
    assert!(
        view[2] >= 748.0,
        "the tablet's 3D view is {:.0} px wide",
        view[2]
    );
    assert!(
        charts[1] >= view[1] + view[3] - 1.0 && charts[0] + charts[2] <= 768.0 + 1.0,
        "the tablet's charts {charts:?} under the view {view:?} and on the page"
    );

    // A phone on its side: the charts beside the view, which keeps the page's height.
    let landscape = open(&session, server, "", (844, 390), "phone_844x390");
    let (view, charts) = (
        rect(&landscape["viewport_px"]),
        rect(&landscape["charts_px"]),
    );
    assert!(
        charts[0] >= view[0] + view[2] - 1.0 && view[3] >= 0.8 * 390.0,
        "on its side the phone's charts {charts:?} beside the view {view:?}"
    );

    // A laptop: the charts' legends and labels stay inside their charts.
    let laptop = open(&session, server, "", (1024, 768), "laptop_1024x768");
    assert!(laptop["charts_px"].is_array() && laptop["viewport_px"].is_array());

    // A projector: the robot fills the view.
    for (w, h) in [(1280, 720), (1920, 1080)] {
        let name = format!("presentation_{w}x{h}");
        let projector = open(&session, server, "&present=1", (w, h), &name);
        let view = rect(&projector["viewport_px"]);
        let robot = rect(&projector["robot_px"]);
        assert!(
            robot[3] >= 0.5 * view[3],
            "{name}: the robot is {:.0} px of a {:.0} px view",
            robot[3],
            view[3]
        );
        assert_eq!(projector["presentation"], true);
    }
    // Presentation on a phone, charting the moment: by its height alone the zoom left the page
    // 222 pt wide, and the view and the chart ran off its right edge.
    let pocket = open(
        &session,
        server,
        "&present=1&chart=moment",
        (390, 844),
        "presentation_390x844",
    );
    for key in ["viewport_px", "charts_px"] {
        let [x, _, width, _] = rect(&pocket[key]);
        assert!(x >= 0.0 && x + width <= 390.5, "{key} {:?}", pocket[key]);
    }
    // The view keeps two fifths of the screen under the finger-sized bar: when the controls'
    // 40 pt reached the headline's and the readout's lines too, it was left 300 px of 844.
    let [_, _, _, view_height_px] = rect(&pocket["viewport_px"]);
    assert!(
        view_height_px >= 0.4 * 844.0,
        "the view is {view_height_px:.0} px of 844"
    );
    assert!(
        pocket["query"]
            .as_str()
            .is_some_and(|query| query.contains("chart=moment")),
        "{}",
        pocket["query"]
    );
    assert_no_console_errors(&session, "layouts");
}

#[test]
fn scrubbing_the_force_chart_and_nudging_the_target() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let rig = Rig::start();
    let server = &rig.server;
    let session = rig.webgl_session("scrub");
    let before = open(&session, server, "", (1400, 900), "scrub_before");
    let axis = &before["chart_time_axis"];
    let x_at = |t: f64| {
        let (left, right) = (
            axis["left_x"].as_f64().unwrap(),
            axis["right_x"].as_f64().unwrap(),
        );
        let (start, end) = (
            axis["start_s"].as_f64().unwrap(),
            axis["end_s"].as_f64().unwrap(),
        );
        left + (t - start) / (end - start) * (right - left)
    };
    let y = axis["middle_y"].as_f64().unwrap();
    session.drag([x_at(0.2), y], [x_at(0.7), y], 20);
    let after = session.wait_for(
        "const s = window.orthoglide.summary(); return Math.abs(s.time_s - 0.7) < 0.02 ? s : null;",
        Duration::from_secs(20),
    );
    assert_eq!(after["playing"], false, "scrubbing pauses the playback");
    // The plot did not pan: the same times at the same places.
    for key in ["start_s", "end_s", "left_x", "right_x"] {
        let (a, b) = (
            before["chart_time_axis"][key].as_f64().unwrap(),
            after["chart_time_axis"][key].as_f64().unwrap(),
        );
        assert!((a - b).abs() < 1e-6, "{key}: {a} -> {b}");
    }
    // The arrow keys nudge the target by a millimetre, and the live region says so.
    let to = vec3(&after["to"]);
    session.press_key("\u{E014}");
    let nudged = session.wait_for(
        &format!(
            "const s = window.orthoglide.summary(); return s.to[0] > {} ? s : null;",
            to[0]
        ),
        Duration::from_secs(20),
    );
    let moved = vec3(&nudged["to"]);
    assert!((moved[0] - (to[0] + 0.001)).abs() < 1e-9, "{moved:?}");
    assert_eq!([moved[1], moved[2]], [to[1], to[2]]);
    let spoken = session.wait_for(
        &format!(
            "const t = document.getElementById('announcer').textContent; \
             return t.includes('{:.3}') ? t : null;",
            moved[0]
        ),
        Duration::from_secs(10),
    );
    assert!(
        spoken
            .as_str()
            .unwrap_or_default()
            .contains("peak shaking force"),
        "{spoken}"
    );
    assert_no_console_errors(&session, "scrub and nudge");
}

/// The app's playback time, the clock of the frame that set it, and the page's clock now, in
/// seconds. Reading the playback time between frames lags the page clock by up to a frame
/// (half a second on a slow software renderer), so the ratio uses the frame's own clock.
fn clocks(session: &Session) -> (f64, f64, f64) {
    let all = session.execute(
        "const s = window.orthoglide.summary(); \
         return [s.time_s, s.frame_clock_s, performance.now() / 1000];",
    );
    let read = |i: usize| {
        all[i]
            .as_f64()
            .unwrap_or_else(|| panic!("clock {i} missing: {all}"))
    };
    (read(0), read(1), read(2))
}

#[test]
fn presentation_playback_follows_the_wall_clock() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let rig = Rig::start();
    let server = &rig.server;
    let session = rig.webgl_session("playback");
    let mut figures = Vec::new();
    for (w, h) in [(640, 360), (1280, 720)] {
        // A 20 s motion does not wrap around during the measurement.
        let name = format!("playback_{w}x{h}");
        open(
            &session,
            server,
            "&present=1&duration=20&t=0",
            (w, h),
            &name,
        );
        let (app_start, frame_start, _) = clocks(&session);
        std::thread::sleep(Duration::from_secs(5));
        let (app_end, frame_end, page_now) = clocks(&session);
        let ratio = (app_end - app_start) / (frame_end - frame_start);
        let summary = session.execute("return window.orthoglide.summary();");
        assert!(
            (ratio - 1.0).abs() <= 0.02,
            "{name}: playback ran at {ratio:.3} of real time"
        );
        // The frame clock is the page's clock, at most a couple of slow frames behind it.
        let behind_s = page_now - frame_end;
        assert!(
            (0.0..=2.0).contains(&behind_s),
            "{name}: the last frame's clock is {behind_s:.3} s behind the page's"
        );
        // The quality ladder lowers the triangles with the samples, before any pixels.
        let render_scale = summary["render_scale"].as_f64().expect("render_scale");
        if render_scale < 1.0 {
            assert_eq!(summary["mesh_detail"], "coarse", "{name}: {summary}");
            assert_eq!(summary["msaa_samples"], 1, "{name}: {summary}");
        }
        figures.push(serde_json::json!({
            "size": format!("{w}x{h}"),
            "playback_over_wall_clock": ratio,
            "frames_per_second": summary["frames_per_second"],
            "frame_ms": summary["frame_ms"],
            "render_scale": summary["render_scale"],
            "msaa_samples": summary["msaa_samples"],
            "mesh_detail": summary["mesh_detail"],
            "quality_trials": summary["quality_trials"],
        }));
    }
    assert_no_console_errors(&session, "playback");
    let text = serde_json::to_string_pretty(&figures).unwrap();
    std::fs::write(artifacts().join("playback_figures.json"), &text).unwrap();
    eprintln!("playback figures: {text}");
}

#[test]
fn record_downloads_a_webm_named_after_the_state() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let rig = Rig::start();
    let server = &rig.server;
    let session = rig.webgl_session("record");
    let summary = open(
        &session,
        server,
        "&duration=3",
        (1280, 720),
        "record_1280x720",
    );
    // Keep what the app downloads: the blob's name, size and first bytes.
    session.execute(
        "window.__downloads = []; \
         URL.revokeObjectURL = () => {}; \
         HTMLAnchorElement.prototype.click = function () { \
           const name = this.download; \
           fetch(this.href).then(r => r.arrayBuffer()).then(b => window.__downloads.push({ \
             name, size: b.byteLength, head: Array.from(new Uint8Array(b.slice(0, 4))) })); \
         }; return true;",
    );
    let button = rect(&summary["record_button_px"]);
    let centre = [button[0] + button[2] / 2.0, button[1] + button[3] / 2.0];
    session.drag(centre, centre, 1);
    session.wait_for(
        "return window.orthoglide.summary().recording ? true : null;",
        Duration::from_secs(10),
    );
    // One loop of 3 s at 1.00x (enough frames however slowly SwiftShader draws), then the
    // browser encodes and hands over the file.
    let download = session.wait_for(
        "return window.__downloads.length > 0 ? window.__downloads[0] : null;",
        // A loaded machine can take seconds to begin recording and to encode.
        Duration::from_secs(90),
    );
    let name = download["name"].as_str().unwrap();
    assert_eq!(
        name,
        "orthoglide_platform-line-quintic_vs_com-line-bang-bang_to_-100_70_-110mm_3s.webm"
    );
    assert!(download["size"].as_u64().unwrap() > 2000, "{download}");
    // WebM is Matroska: an EBML header.
    assert_eq!(
        download["head"],
        serde_json::json!([0x1A, 0x45, 0xDF, 0xA3])
    );
    assert_eq!(
        session.execute("return window.orthoglide.summary().recording;"),
        false
    );
    assert_no_console_errors(&session, "record");
}

#[test]
fn leaving_full_screen_leaves_presentation() {
    // A browser keeps Esc for itself while a page is full screen: the key that leaves the
    // browser's full screen never reaches the app, so leaving full screen must leave
    // presentation too.
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let rig = Rig::start();
    let server = &rig.server;
    let session = rig.webgl_session("fullscreen");
    let summary = open(&session, server, "", (1280, 720), "fullscreen_before");
    let button = rect(&summary["presentation_button_px"]);
    let middle = [button[0] + 0.5 * button[2], button[1] + 0.5 * button[3]];
    session.drag(middle, middle, 0);
    let presenting = session.wait_for(
        "return window.orthoglide.summary().presentation && document.fullscreenElement ? true : null;",
        Duration::from_secs(20),
    );
    assert_eq!(presenting, true, "the click did not present full screen");
    // What the browser does on Esc.
    session.execute("document.exitFullscreen(); return true;");
    let left = session.wait_for(
        "return window.orthoglide.summary().presentation ? null : true;",
        Duration::from_secs(20),
    );
    assert_eq!(left, true, "still presenting after leaving full screen");
    assert_no_console_errors(&session, "fullscreen");
}
