//! The kiosk soak: `?kiosk=1` left running in headless Chromium (WebGL2 on SwiftShader). The
//! README's test command runs it for a few minutes; `scripts/soak.sh HOURS` for as long as asked
//! (`SOAK_SECONDS`). After a warm-up the wasm memory must not grow at all, and the bytes the app
//! holds in it (its allocator's count) and the JS heap must stay within 10 %; the tour must keep
//! moving; no console error. Figures go to target/e2e/soak_figures.json.

mod common;
mod support;

use std::time::{Duration, Instant};

use serde_json::Value;
use support::browser::{
    Server, WEBGL_FLAGS, artifacts, assert_no_console_errors, dist, wait_until_running,
};
use support::webdriver::{Driver, Session};

/// What the README's test command spends on the soak.
const DEFAULT_SOAK_S: u64 = 120;

/// The wasm memory, the bytes the app holds in it, and the JS heap, in bytes.
fn memory(session: &Session) -> (f64, f64, f64) {
    // Collect first, so the heap figure is what stays alive, not what waits for a collection.
    let all = session.execute(
        "window.gc(); \
         return [window.orthoglide.wasmMemoryBytes(), window.orthoglide.heapLiveBytes(), \
                 performance.memory.usedJSHeapSize];",
    );
    (
        all[0].as_f64().unwrap(),
        all[1].as_f64().unwrap(),
        all[2].as_f64().unwrap(),
    )
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

#[test]
fn a_kiosk_runs_all_day_without_growing() {
    let soak_s: u64 = std::env::var("SOAK_SECONDS")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(DEFAULT_SOAK_S);
    let server = Server::start(&dist());
    let driver = Driver::start();
    let profile = common::scratch_dir("kiosk");
    let mut flags = WEBGL_FLAGS.to_vec();
    // Exact heap figures rather than Chromium's rounded buckets.
    flags.push("--enable-precise-memory-info");
    flags.push("--js-flags=--expose-gc");
    let session = driver.session(&flags, &profile);
    session.navigate(&format!("{}?backend=webgl&kiosk=1", server.url));
    let first = wait_until_running(&session);
    assert_eq!(first["presentation"], true, "a kiosk presents");

    let started = Instant::now();
    let warm_up = Duration::from_secs((soak_s / 5).clamp(20, 600));
    let sample_every = Duration::from_secs((soak_s / 30).clamp(3, 300));
    let mut targets: Vec<Value> = Vec::new();
    // (live bytes, JS heap) samples in the first and last thirds after the warm-up.
    let (mut warm, mut late) = (Vec::new(), Vec::new());
    let mut warm_wasm = None;
    while started.elapsed() < Duration::from_secs(soak_s) {
        std::thread::sleep(sample_every);
        let summary = session.execute("return window.orthoglide.summary();");
        assert!(summary["message"].is_null(), "{}", summary["message"]);
        assert_eq!(summary["kiosk_visitor"], false);
        if !targets.contains(&summary["to"]) {
            targets.push(summary["to"].clone());
        }
        let (wasm, live, heap) = memory(&session);
        if started.elapsed() < warm_up {
            continue;
        }
        // The first third after the warm-up against the last third.
        let after_warm_up = started.elapsed() - warm_up;
        let remaining = Duration::from_secs(soak_s).saturating_sub(warm_up);
        if after_warm_up < remaining / 3 {
            warm.push((live, heap));
            warm_wasm.get_or_insert(wasm);
        } else if after_warm_up > remaining * 2 / 3 {
            late.push((live, heap));
        }
        if let Some(warm_wasm) = warm_wasm {
            assert_eq!(wasm, warm_wasm, "the wasm memory grew after the warm-up");
        }
        assert_no_console_errors(&session, "kiosk");
    }
    assert!(targets.len() >= 3, "the tour visited {targets:?}");
    assert!(
        !warm.is_empty() && !late.is_empty(),
        "the soak is too short to compare"
    );
    let medians = |samples: &[(f64, f64)]| {
        let (mut live, mut heap): (Vec<f64>, Vec<f64>) = samples.iter().copied().unzip();
        (median(&mut live), median(&mut heap))
    };
    let ((warm_live, warm_heap), (late_live, late_heap)) = (medians(&warm), medians(&late));
    assert!(
        (late_live - warm_live).abs() <= 0.1 * warm_live,
        "the app's live bytes went from {warm_live} to {late_live}"
    );
    assert!(
        (late_heap - warm_heap).abs() <= 0.1 * warm_heap,
        "the JS heap went from {warm_heap} to {late_heap} bytes"
    );
    let last = session.execute("return window.orthoglide.summary();");
    let figures = serde_json::json!({
        "soak_s": soak_s,
        "wasm_memory_bytes": warm_wasm,
        "live_bytes_after_warm_up": warm_live,
        "live_bytes_at_the_end": late_live,
        "js_heap_bytes_after_warm_up": warm_heap,
        "js_heap_bytes_at_the_end": late_heap,
        "targets_visited": targets.len(),
        "frames": last["frames"],
        "frames_per_second": last["frames_per_second"],
    });
    let text = serde_json::to_string_pretty(&figures).unwrap();
    std::fs::write(artifacts().join("soak_figures.json"), &text).unwrap();
    eprintln!("soak figures: {text}");
}
