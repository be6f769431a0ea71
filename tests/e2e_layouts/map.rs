//! The *Map* tab in headless Chromium: a click on a cell moves the target, the issue's map is
//! timed in the page's wasm, and a shared link opens the duration panel, whose chart a click
//! sets.

use super::*;

#[test]
fn the_map_tab_moves_the_target_and_the_map_is_timed_in_the_browser() {
    let _turn = ONE_AT_A_TIME.lock().unwrap_or_else(|e| e.into_inner());
    let rig = Rig::start();
    let server = &rig.server;
    let session = rig.webgl_session("map-tab");
    let summary = open(&session, server, "&tab=map", (1280, 800), "map_1280x800");
    let plot = rect(&summary["map_plot_px"]);
    assert!(plot[2] > 150.0, "the map is readable: {plot:?}");
    let live_map_ms = summary["map_ms"].as_f64().expect("the map was built");
    // The 25 x 25 live map spans [-0.15, 0.15] m: a click at three quarters across and a quarter
    // up lands in column 18 and row 6, the target (-0.15 + 0.3 * 18 / 24, -0.15 + 0.3 * 6 / 24).
    let click = [plot[0] + 0.74 * plot[2], plot[1] + 0.74 * plot[3]];
    session.drag(click, click, 1);
    let moved = session.wait_for(
        "const s = window.orthoglide.summary(); return s.to[0] > 0.05 ? s : null;",
        Duration::from_secs(20),
    );
    let to = vec3(&moved["to"]);
    let expected = [-0.15 + 0.3 * 18.0 / 24.0, -0.15 + 0.3 * 6.0 / 24.0, -0.11];
    for axis in 0..3 {
        assert!(
            (to[axis] - expected[axis]).abs() < 1e-9,
            "{to:?} vs {expected:?}"
        );
    }
    // The issue's workload, timed in this browser's wasm: 41 x 41 targets x 2 cases x 201.
    // Seven runs: the first ones share the cores with the frames the click set off (25-49 ms
    // over three runs where the least was always 25-29 ms), so the least is the wasm's own time,
    // as criterion's quiet process gives natively.
    let issue_map_ms: Vec<f64> = (0..7)
        .map(|_| {
            session
                .execute("return window.orthoglide.timeMap(41, 201);")
                .as_f64()
                .expect("the map ran")
        })
        .collect();
    // The same with the actuator power (the Map tab's third colouring), the least of three.
    let with_actuators_ms: Vec<f64> = (0..3)
        .map(|_| {
            session
                .execute("return window.orthoglide.timeMapWithActuators(41, 201);")
                .as_f64()
                .expect("the map with the actuators ran")
        })
        .collect();
    assert_no_console_errors(&session, "map tab");
    let least = |times: &[f64]| times.iter().copied().fold(f64::INFINITY, f64::min);
    let figures = serde_json::json!({
        "live_map_25x25x2x101_ms": live_map_ms,
        "map_41x41x2x201_least_ms": least(&issue_map_ms),
        "map_41x41x2x201_ms": issue_map_ms,
        "map_41x41x2x201_actuator_power_least_ms": least(&with_actuators_ms),
    });
    std::fs::write(artifacts().join("map_figures.json"), figures.to_string()).unwrap();
    eprintln!("map figures: {figures}");

    // A link to the actuators' cost against the duration opens that panel; a click on its
    // chart, 80 % across a span of 0.25 to 3 s and the plot's margins, sets between 2.1 and 2.7 s.
    let shared = open(
        &session,
        server,
        "&tab=map&show=actuator-power&vary=duration",
        (1280, 800),
        "map_duration_1280x800",
    );
    let query = shared["query"].as_str().unwrap_or_default();
    assert!(
        query.contains("show=actuator-power&vary=duration"),
        "{query}"
    );
    let chart = rect(&shared["sweep_plot_px"]);
    assert!(
        chart[2] > 200.0 && chart[3] > 80.0,
        "the chart is readable: {chart:?}"
    );
    let click = [chart[0] + 0.8 * chart[2], chart[1] + 0.5 * chart[3]];
    session.drag(click, click, 1);
    let slower = session.wait_for(
        "const s = window.orthoglide.summary(); return s.duration_s > 2 ? s : null;",
        Duration::from_secs(20),
    );
    let duration_s = slower["duration_s"].as_f64().unwrap_or_default();
    assert!((2.1..2.7).contains(&duration_s), "{duration_s}");
    assert_no_console_errors(&session, "the duration panel");
}
