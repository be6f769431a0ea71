//! The kiosk soak: `?kiosk=1` left running in headless Chromium (WebGL2 on SwiftShader). The
//! README's test command runs it for a few minutes; `scripts/soak.sh HOURS` for as long as asked
//! (`SOAK_SECONDS`). After a warm-up the wasm memory must not grow at all, and the bytes the app
//! holds in it (its allocator's count, less egui's glyph atlas: a cache) and the JS heap must not
//! grow by more than 10 %; the tour must keep moving; no console error. Figures go to
//! target/e2e/soak_figures.json.

mod common;
mod support;

use std::time::{Duration, Instant};

use support::browser::{
    Server, WEBGL_FLAGS, artifacts, assert_no_console_errors, dist, wait_until_running,
};
use support::webdriver::{Driver, Session};

/// What the README's test command spends on the soak.
const DEFAULT_SOAK_S: u64 = 120;

/// The numbers each sample holds, in the page's record: seconds since the recorder started, the
/// wasm memory, the bytes the app holds in it, the glyph atlas's pixels, the JS heap (bytes),
/// the target (three coordinates, metres), and 1 where a refusal was shown.
const FIELDS: usize = 9;

/// Installs, in the page, a recorder that samples the memory every `every_s` into a record of
/// `capacity` samples allocated up front, so that measuring adds nothing to the heap it measures.
///
/// The figures are read in the page, once at the end, because every value a WebDriver command
/// returns stays in the page's JS heap for good: over a second DevTools connection, 200 scripts
/// returning the app's summary (about 2.2 kB of JSON) added 451 kB that no collection gave back,
/// 200 returning `1` added 35 kB, and 200 reads of the console log nothing. A sample every 120 s
/// read through WebDriver made the JS heap of a two-hour soak grow by 16–21 B/s, four times the
/// page's own rate.
///
/// Each sample is taken while the tour shows a motion, so every sample holds the same kind of
/// state, and after a collection, so the heap figure is what stays alive.
fn install_recorder(session: &Session, every_s: u64, capacity: usize) {
    session.execute(&format!(
        "const every_ms = {every_ms}, capacity = {capacity}, fields = {FIELDS}; \
         const record = new Float64Array(capacity * fields); \
         const soak = {{ record, count: 0, visitor: false }}; \
         window.__soak = soak; \
         const t0 = performance.now(); \
         const sample = () => {{ \
           const s = window.orthoglide.summary(); \
           if (s.kiosk_phase === 'visitor') {{ soak.visitor = true; return; }} \
           if (s.kiosk_phase !== 'show') {{ setTimeout(sample, 100); return; }} \
           if (soak.count >= capacity) return; \
           window.gc(); \
           const at = soak.count * fields; \
           record.set([(performance.now() - t0) / 1000, window.orthoglide.wasmMemoryBytes(), \
             window.orthoglide.heapLiveBytes(), s.font_atlas_px[0] * s.font_atlas_px[1], \
             performance.memory.usedJSHeapSize, s.to[0], s.to[1], s.to[2], \
             s.message === null ? 0 : 1], at); \
           soak.count += 1; \
           setTimeout(sample, every_ms); \
         }}; \
         setTimeout(sample, every_ms); \
         return true;",
        every_ms = every_s * 1000,
    ));
}

/// One sample of the page's record.
struct Memory {
    seconds: f64,
    wasm_bytes: f64,
    /// The bytes the app holds in the wasm memory, less egui's glyph atlas.
    ///
    /// The atlas is a cache of four bytes a pixel that doubles its height when new glyphs fill
    /// it (the same glyph takes up to four slots, one per sub-pixel position, so when it fills
    /// depends on the frame times) and is emptied at 80 % full: one doubling at an 8192-pixel
    /// width is 2 MiB, two thirds of the rest. A leak would grow the rest.
    live_bytes_less_atlas: f64,
    atlas_bytes: f64,
    js_heap_bytes: f64,
    target_m: [f64; 3],
    refused: bool,
}

/// The record, read once (see `install_recorder`).
fn read_record(session: &Session) -> Vec<Memory> {
    let record = session.execute(&format!(
        "const soak = window.__soak; \
         return {{ visitor: soak.visitor, \
                   samples: Array.from(soak.record.subarray(0, soak.count * {FIELDS})) }};"
    ));
    assert_eq!(
        record["visitor"], false,
        "a visitor took the kiosk over, with no one there"
    );
    let numbers: Vec<f64> = record["samples"]
        .as_array()
        .expect("the record's samples")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect();
    numbers
        .chunks_exact(FIELDS)
        .map(|n| {
            let atlas_bytes = 4.0 * n[3];
            Memory {
                seconds: n[0],
                wasm_bytes: n[1],
                live_bytes_less_atlas: n[2] - atlas_bytes,
                atlas_bytes,
                js_heap_bytes: n[4],
                target_m: [n[5], n[6], n[7]],
                refused: n[8] != 0.0,
            }
        })
        .collect()
}

/// Leaves the kiosk running for `soak_s`, reading only its console meanwhile (the log does not
/// grow the page's heap), and returns the page's record of it.
fn soak(session: &Session, soak_s: u64) -> Vec<Memory> {
    // Often enough that each window holds a dozen samples or more.
    let sample_every_s = (soak_s / 60).clamp(2, 300);
    // Room for every sample, and for a tour that waits up to a motion between them.
    let capacity = (soak_s / sample_every_s) as usize + 16;
    install_recorder(session, sample_every_s, capacity);
    let started = Instant::now();
    while started.elapsed() < Duration::from_secs(soak_s) {
        let left = Duration::from_secs(soak_s).saturating_sub(started.elapsed());
        std::thread::sleep(left.min(Duration::from_secs(30)));
        assert_no_console_errors(session, "kiosk");
    }
    read_record(session)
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

    let samples = soak(&session, soak_s);
    let warm_up_s = (soak_s / 5).clamp(20, 600) as f64;
    let last = session.execute("return window.orthoglide.summary();");

    let mut targets: Vec<[f64; 3]> = Vec::new();
    let mut atlas_max_bytes: f64 = 0.0;
    // (live bytes, JS heap) samples in the first and last thirds after the warm-up.
    let (mut warm, mut late) = (Vec::new(), Vec::new());
    let mut warm_wasm = None;
    // Every sample, for the figures: a leak shows as a slope, a cache as a step.
    let mut trace = Vec::new();
    let remaining_s = soak_s as f64 - warm_up_s;
    for sample in &samples {
        assert!(
            !sample.refused,
            "the kiosk showed a refusal at {} s",
            sample.seconds
        );
        if !targets.contains(&sample.target_m) {
            targets.push(sample.target_m);
        }
        let (live, heap) = (sample.live_bytes_less_atlas, sample.js_heap_bytes);
        trace.push(serde_json::json!([
            sample.seconds.round(),
            live,
            sample.atlas_bytes,
            heap
        ]));
        atlas_max_bytes = atlas_max_bytes.max(sample.atlas_bytes);
        if sample.seconds < warm_up_s {
            continue;
        }
        // The first third after the warm-up against the last third.
        let after_warm_up_s = sample.seconds - warm_up_s;
        if after_warm_up_s < remaining_s / 3.0 {
            warm.push((live, heap));
            warm_wasm.get_or_insert(sample.wasm_bytes);
        } else if after_warm_up_s > remaining_s * 2.0 / 3.0 {
            late.push((live, heap));
        }
        if let Some(warm_wasm) = warm_wasm {
            assert_eq!(
                sample.wasm_bytes, warm_wasm,
                "the wasm memory grew after the warm-up, at {} s",
                sample.seconds
            );
        }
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
