//! What every end-to-end test needs: the built site served, Chromium's flags per backend, and
//! reading the app's summary.

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::Duration;

use serde_json::Value;

use super::webdriver::{Driver, Session};

pub const WEBGPU_FLAGS: &[&str] = &[
    "--enable-unsafe-webgpu",
    "--enable-features=Vulkan",
    "--use-vulkan=swiftshader",
    "--use-webgpu-adapter=swiftshader",
    // The compositor needs a GL to show the WebGPU canvas in a headless screenshot.
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
];
pub const WEBGL_FLAGS: &[&str] = &["--use-angle=swiftshader", "--enable-unsafe-swiftshader"];
pub const LOAD_TIMEOUT: Duration = Duration::from_secs(60);

/// The built site served and chromedriver running: what most browser tests start with.
pub struct Rig {
    pub server: Server,
    pub driver: Driver,
}

impl Rig {
    pub fn start() -> Self {
        Self {
            server: Server::start(&dist()),
            driver: Driver::start(),
        }
    }

    /// A Chromium session on WebGL2 (SwiftShader), its profile a fresh directory named after
    /// `name`.
    pub fn webgl_session(&self, name: &str) -> Session<'_> {
        self.driver
            .session(WEBGL_FLAGS, &crate::common::scratch_dir(name))
    }
}

pub fn dist() -> PathBuf {
    let dist = Path::new(env!("CARGO_MANIFEST_DIR")).join("dist");
    assert!(
        dist.join("index.html").is_file() && dist.join("orthoglide_bg.wasm").is_file(),
        "dist/ is not built: run web/build.sh (scripts/test.sh does)"
    );
    dist
}

pub fn artifacts() -> PathBuf {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("target/e2e");
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// `orthoglide serve` on a free port, stopped on drop.
pub struct Server {
    process: Child,
    pub url: String,
}

impl Server {
    pub fn start(dist: &Path) -> Self {
        let mut process = Command::new(env!("CARGO_BIN_EXE_orthoglide"))
            .args(["serve", dist.to_str().unwrap(), "--port", "0"])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("the server starts");
        let mut line = String::new();
        BufReader::new(process.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        let url = line
            .split_whitespace()
            .last()
            .filter(|u| u.starts_with("http://127.0.0.1:"))
            .unwrap_or_else(|| panic!("unexpected server banner: {line}"))
            .to_string();
        Self { process, url }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        let _ = self.process.kill();
        let _ = self.process.wait();
    }
}

/// Waits until the app has drawn a few frames and returns its summary.
pub fn wait_until_running(session: &Session) -> Value {
    session.wait_for(
        "const s = window.orthoglide && window.orthoglide.summary(); return s && s.frames >= 1 ? s : null;",
        LOAD_TIMEOUT,
    )
}

/// Waits for the still picture after a drag's release to be drawn at full quality, and checks
/// that its frame was asked for at once instead of waiting for the 1 s heartbeat: the frame
/// that sees the release still draws the drag's quality, and the next must follow it.
///
/// Timed from the release, that frame came 0.43 to 1.03 s later on this 2-core VM with the
/// same build (up to two drag frames and the wait for an animation frame), which made a bound
/// of 1 s flaky; from the frame before's start, 0.03 to 0.60 s (one drag frame). What tells
/// the heartbeat from a frame asked for at once is the wait after the frame before's own work
/// (its painting and the wait for an animation frame): the heartbeat leaves a second there.
/// The app records the frame (`full_quality_restored`), so a poll held up past the next
/// heartbeat still reads it. From the release, 3 s only catch a frame that never comes.
/// Returns the frame's summary and its times.
pub fn wait_for_full_quality(session: &Session) -> (Value, FullQualityTimes) {
    let released_ms = session
        .released_at_ms()
        .expect("the page saw the drag's release");
    let summary = session.wait_for(
        &format!(
            "const s = window.orthoglide.summary(); const r = s.full_quality_restored; \
             return r && r.frame_clock_s * 1e3 >= {released_ms} && s.msaa_samples === 4 \
               && s.mesh_detail === 'fine' && s.render_scale === 1 ? s : null;"
        ),
        Duration::from_secs(10),
    );
    let restored = &summary["full_quality_restored"];
    let figure = |key: &str| {
        restored[key]
            .as_f64()
            .unwrap_or_else(|| panic!("the restored frame has no {key}: {restored}"))
    };
    let after_previous_began_ms = figure("after_previous_frame_ms");
    let times = FullQualityTimes {
        after_release_ms: figure("frame_clock_s") * 1e3 - released_ms,
        after_previous_began_ms,
        after_previous_work_ms: after_previous_began_ms - figure("previous_frame_ms"),
    };
    assert!(
        times.after_previous_work_ms < HEARTBEAT_MS,
        "the full-quality frame waited {:.0} ms after the frame before had done its work: \
         {times:?}",
        times.after_previous_work_ms
    );
    assert!(
        times.after_release_ms < 3.0 * HEARTBEAT_MS,
        "the full-quality frame began {:.0} ms after the release",
        times.after_release_ms
    );
    (summary, times)
}

/// When the frame drawn at full quality again after a drag began, in milliseconds.
#[derive(Debug, Clone, Copy)]
pub struct FullQualityTimes {
    /// From the release, by the page's clock.
    pub after_release_ms: f64,
    /// From the start of the frame before it (the app's own frame interval).
    pub after_previous_began_ms: f64,
    /// From the end of the frame before's own work: its painting and the wait.
    pub after_previous_work_ms: f64,
}

/// The app's heartbeat at rest, in ms.
const HEARTBEAT_MS: f64 = 1000.0;

/// The summary once the handles stop moving between frames and the app says its layout is where
/// it was in the frame before (the first frames lay out panels, and a plot's axes follow the
/// tick labels of the frame before).
pub fn settled_summary(session: &Session) -> Value {
    let mut previous = session.execute("return window.orthoglide.summary();");
    for _ in 0..20 {
        std::thread::sleep(Duration::from_millis(1100));
        let current = session.execute("return window.orthoglide.summary();");
        if current["handles"] == previous["handles"]
            && current["frames"] != previous["frames"]
            && current["layout_settled"] == true
        {
            return current;
        }
        previous = current;
    }
    panic!("the handles never settled: {}", previous["handles"]);
}

/// A summary's array of `N` numbers: a vector, a point or a rectangle (`what`, for the panic).
fn numbers<const N: usize>(value: &Value, what: &str) -> [f64; N] {
    let array = value
        .as_array()
        .filter(|a| a.len() == N)
        .unwrap_or_else(|| panic!("not a {what}: {value}"));
    std::array::from_fn(|i| {
        array[i]
            .as_f64()
            .unwrap_or_else(|| panic!("not a {what}: {value}"))
    })
}

pub fn vec3(value: &Value) -> [f64; 3] {
    numbers(value, "vector")
}

pub fn point(value: &Value) -> [f64; 2] {
    numbers(value, "point")
}

/// A rectangle as the summary writes one: `[x, y, width, height]` in CSS pixels.
pub fn rect(value: &Value) -> [f64; 4] {
    numbers(value, "rectangle")
}

/// Where to grab the target's x handle (CSS px, 60 % along it) and its unit screen direction,
/// from a `summary()`; the handle must be drawn at least 10 px long.
pub fn x_handle_grip(summary: &Value) -> ([f64; 2], [f64; 2]) {
    let handles = &summary["handles"];
    let (origin, tip) = (point(&handles["origin"]), point(&handles["x"]));
    let along = [tip[0] - origin[0], tip[1] - origin[1]];
    let length = (along[0].powi(2) + along[1].powi(2)).sqrt();
    assert!(length > 10.0, "the x handle is {length} px long");
    let grab = [origin[0] + 0.6 * along[0], origin[1] + 0.6 * along[1]];
    (grab, [along[0] / length, along[1] / length])
}

pub fn assert_no_console_errors(session: &Session, context: &str) {
    let errors: Vec<Value> = session
        .console()
        .into_iter()
        .filter(|entry| entry["level"] == "SEVERE")
        .collect();
    assert!(errors.is_empty(), "{context}: console errors: {errors:#?}");
}

/// The peaks `orthoglide simulate` reports for the state in a summary.
pub fn cli_peaks(summary: &Value) -> Vec<(String, f64, f64)> {
    let coords = |v: [f64; 3]| format!("{},{},{}", v[0], v[1], v[2]);
    let mut args = vec![
        "simulate".to_string(),
        "--format".into(),
        "json".into(),
        "--from".into(),
        coords(vec3(&summary["from"])),
        "--to".into(),
        coords(vec3(&summary["to"])),
        "--duration".into(),
        summary["duration_s"].to_string(),
    ];
    for case in summary["cases"].as_array().unwrap() {
        args.push("--case".into());
        args.push(case["name"].as_str().unwrap().to_string());
    }
    let output = Command::new(env!("CARGO_BIN_EXE_orthoglide"))
        .args(&args)
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "{}",
        String::from_utf8_lossy(&output.stderr)
    );
    let doc: Value = serde_json::from_slice(&output.stdout).unwrap();
    doc["cases"]
        .as_array()
        .unwrap()
        .iter()
        .map(|c| {
            (
                c["name"].as_str().unwrap().to_string(),
                c["peak_force_n"].as_f64().unwrap(),
                c["peak_moment_nm"].as_f64().unwrap(),
            )
        })
        .collect()
}

pub fn assert_peaks_match_cli(summary: &Value) {
    let expected = cli_peaks(summary);
    let cases = summary["cases"].as_array().unwrap();
    assert_eq!(cases.len(), expected.len());
    for (case, (name, force, moment)) in cases.iter().zip(&expected) {
        assert_eq!(case["name"].as_str().unwrap(), name);
        let (app_force, app_moment) = (
            case["peak_force_n"].as_f64().unwrap(),
            case["peak_moment_nm"].as_f64().unwrap(),
        );
        assert!(
            (app_force - force).abs() <= 1e-9 * force,
            "{name}: app {app_force} N, CLI {force} N"
        );
        assert!(
            (app_moment - moment).abs() <= 1e-9 * moment,
            "{name}: app {app_moment}, CLI {moment}"
        );
    }
}

/// An X server without a screen (Xvfb) for a browser that needs a display, stopped on drop.
pub struct VirtualDisplay {
    process: Child,
    /// The display's name, e.g. `:99`, for `DISPLAY`.
    pub name: String,
}

impl VirtualDisplay {
    pub fn start() -> Self {
        // -displayfd: Xvfb picks a free display and writes its number once it accepts clients.
        let mut process = Command::new("Xvfb")
            .args([
                "-displayfd",
                "1",
                "-screen",
                "0",
                "1400x900x24",
                "-nolisten",
                "tcp",
            ])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("Xvfb (Debian package xvfb) runs");
        let mut line = String::new();
        BufReader::new(process.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        let number: u32 = line
            .trim()
            .parse()
            .unwrap_or_else(|_| panic!("Xvfb did not say its display: {line:?}"));
        Self {
            process,
            name: format!(":{number}"),
        }
    }
}

impl Drop for VirtualDisplay {
    fn drop(&mut self) {
        let _ = self.process.kill();
        let _ = self.process.wait();
    }
}

/// The page's inner size in CSS pixels.
pub fn page_size(session: &Session) -> (f64, f64) {
    let size = session.execute("return [window.innerWidth, window.innerHeight];");
    (size[0].as_f64().unwrap(), size[1].as_f64().unwrap())
}

/// Sizes the window so that the page gets `size` CSS pixels: the window's size includes what the
/// browser keeps for itself, so it grows by that much.
pub fn set_page_size(session: &Session, size: (u32, u32)) {
    session.set_window_size(size.0, size.1);
    let (inner_width, inner_height) = page_size(session);
    session.set_window_size(
        2 * size.0 - inner_width as u32,
        2 * size.1 - inner_height as u32,
    );
}
