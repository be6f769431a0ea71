//! The kiosk soak: `?kiosk=1` left running in headless Chromium (WebGL2 on SwiftShader). The
//! README's test command runs it for a few minutes; `scripts/soak.sh HOURS` for as long as asked
//! (`SOAK_SECONDS`). After a warm-up the wasm memory must not grow at all, and the bytes the app
//! holds in it (its allocator's count, less egui's glyph atlas: a cache) and the JS heap must not
//! grow by more than 10 %; the tour must keep moving; no console error. Figures go to
//! target/e2e/soak_figures.json.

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

/// The wasm memory, the bytes the app holds in it less egui's glyph atlas, the atlas, and the JS
/// heap, in bytes.
///
/// The atlas is a cache of four bytes a pixel that doubles its height when new glyphs fill it
/// (the same glyph takes up to four slots, one per sub-pixel position, so when it fills depends
/// on the frame times) and is emptied at 80 % full: one doubling at an 8192-pixel width is 2 MiB,
/// two thirds of the rest. A leak would grow the rest.
fn memory(session: &Session) -> Memory {
    // Read while the tour shows a motion, so every sample holds the same kind of state.
    // Collect first, so the heap figure is what stays alive, not what waits for a collection.
    // One command that waits in the page: a command every 50 ms, as `wait_for` polls, grew the
    // JS heap more than twice as fast as the page alone does.
    let all = session.execute_async(
        "const done = arguments[arguments.length - 1]; \
         const read = () => { \
           const s = window.orthoglide.summary(); \
           if (s.kiosk_phase === 'visitor') return done(null); \
           if (s.kiosk_phase !== 'show') return setTimeout(read, 100); \
           window.gc(); \
           done([window.orthoglide.wasmMemoryBytes(), window.orthoglide.heapLiveBytes(), \
                 s.font_atlas_px, performance.memory.usedJSHeapSize, s]); \
         }; \
         read();",
    );
    assert!(
        !all.is_null(),
        "a visitor took the kiosk over, with no one there"
    );
    let number = |v: &Value| v.as_f64().unwrap();
    let atlas_bytes = 4.0 * number(&all[2][0]) * number(&all[2][1]);
    Memory {
        wasm_bytes: number(&all[0]),
        live_bytes_less_atlas: number(&all[1]) - atlas_bytes,
        atlas_bytes,
        js_heap_bytes: number(&all[3]),
        summary: all[4].clone(),
    }
}

struct Memory {
    wasm_bytes: f64,
    live_bytes_less_atlas: f64,
    atlas_bytes: f64,
    js_heap_bytes: f64,
    /// The summary of the frame the figures were read after.
    summary: Value,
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
    // Often enough that each window holds a dozen samples or more.
    let sample_every = Duration::from_secs((soak_s / 60).clamp(2, 300));
    let mut targets: Vec<Value> = Vec::new();
    let mut atlas_max_bytes: f64 = 0.0;
    // (live bytes, JS heap) samples in the first and last thirds after the warm-up.
    let (mut warm, mut late) = (Vec::new(), Vec::new());
    let mut warm_wasm = None;
    // Every sample, for the figures: a leak shows as a slope, a cache as a step.
    let mut trace = Vec::new();
    while started.elapsed() < Duration::from_secs(soak_s) {
        std::thread::sleep(sample_every);
        let Memory {
            wasm_bytes: wasm,
            live_bytes_less_atlas: live,
            atlas_bytes,
            js_heap_bytes: heap,
            summary,
        } = memory(&session);
        assert!(summary["message"].is_null(), "{}", summary["message"]);
        if !targets.contains(&summary["to"]) {
            targets.push(summary["to"].clone());
        }
        trace.push(serde_json::json!([
            started.elapsed().as_secs(),
            live,
            atlas_bytes,
            heap
        ]));
        atlas_max_bytes = atlas_max_bytes.max(atlas_bytes);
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
    // A leak lifts every sample, the lowest too, so the check asks the last third's lowest
    // sample to stay within 10 % above the first third's median. Samples also catch what a frame
    // leaves for the next: about 0.3 MB more or not, at random (10 % of the rest), now and then
    // 0.3 MB less, and just after the atlas grew a copy of its new image. The median of a window
    // stands above either outlier, and the lowest of a dozen samples lies in the lower of the two
    // usual levels; a drop is no leak.
    let median = |mut values: Vec<f64>| {
        values.sort_by(f64::total_cmp);
        values[values.len() / 2]
    };
    let lowest = |values: Vec<f64>| values.into_iter().fold(f64::INFINITY, f64::min);
    let (warm_live, warm_heap): (Vec<f64>, Vec<f64>) = warm.into_iter().unzip();
    let (late_live, late_heap): (Vec<f64>, Vec<f64>) = late.into_iter().unzip();
    let (warm_live, warm_heap) = (median(warm_live), median(warm_heap));
    let (late_live, late_heap) = (lowest(late_live), lowest(late_heap));
    // Written before the checks, so a failed soak leaves its trace.
    let last = session.execute("return window.orthoglide.summary();");
    let figures = serde_json::json!({
        "soak_s": soak_s,
        "wasm_memory_bytes": warm_wasm,
        "live_bytes_less_atlas_after_warm_up_median": warm_live,
        "live_bytes_less_atlas_at_the_end_lowest": late_live,
        "glyph_atlas_max_bytes": atlas_max_bytes,
        "js_heap_bytes_after_warm_up_median": warm_heap,
        "js_heap_bytes_at_the_end_lowest": late_heap,
        "targets_visited": targets.len(),
        "frames": last["frames"],
        "frames_per_second": last["frames_per_second"],
        "seconds_live_bytes_less_atlas_atlas_bytes_js_heap": trace,
    });
    let text = serde_json::to_string_pretty(&figures).unwrap();
    std::fs::write(artifacts().join("soak_figures.json"), &text).unwrap();
    eprintln!("soak figures: {text}");
    assert!(
        late_live <= 1.1 * warm_live,
        "the app's live bytes (less the glyph atlas) went from {warm_live} to {late_live}"
    );
    assert!(
        late_heap <= 1.1 * warm_heap,
        "the JS heap went from {warm_heap} to {late_heap} bytes"
    );
}
