//! Independent reference formulas for the tests, written from the paper and docs/model.md, and
//! the helpers that run the binary.
#![allow(dead_code, missing_docs, unreachable_pub)]

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use orthoglide::physics::{MotionRequest, RobotParams, Vec3};

pub const L: f64 = 0.31;
pub const OFFSET: f64 = 0.1;
pub const M1: f64 = 0.396;
pub const M2: f64 = 0.248;
pub const M3: f64 = 0.905;

/// The paper's motion, sampled `samples` times.
pub fn paper_request(samples: usize) -> MotionRequest {
    MotionRequest {
        samples,
        ..MotionRequest::paper()
    }
}

pub fn total_mass() -> f64 {
    3.0 * (M1 + M2) + M3
}

/// Eq. (1)-(3) with s = +1, written out.
pub fn ik(p: Vec3) -> Vec3 {
    Vec3::new(
        p.x + (L * L - p.y * p.y - p.z * p.z).sqrt(),
        p.y + (L * L - p.x * p.x - p.z * p.z).sqrt(),
        p.z + (L * L - p.x * p.x - p.y * p.y).sqrt(),
    )
}

/// Eq. (8) of the paper, literally (lambda = mu = 1/2).
pub fn eq8(rho: Vec3, p: Vec3) -> Vec3 {
    let m = total_mass();
    let axis = |r: f64, q: f64| (M1 * (r + 3.0 * q) / 2.0 + M2 * (r + OFFSET) + M3 * q) / m;
    Vec3::new(axis(rho.x, p.x), axis(rho.y, p.y), axis(rho.z, p.z))
}

/// Positions of every moving link's mass centre, with masses, straight from section 2.2's joints.
pub fn link_centres(params: &RobotParams, rho: Vec3, p: Vec3) -> Vec<(f64, Vec3)> {
    let l = params.geometry.slider_offset_m;
    let lambda = params.mass_centres.leg_fraction;
    let mu = params.mass_centres.slider_fraction;
    let b = [
        Vec3::new(rho.x, 0.0, 0.0),
        Vec3::new(0.0, rho.y, 0.0),
        Vec3::new(0.0, 0.0, rho.z),
    ];
    let a = [
        Vec3::new(rho.x + l, 0.0, l),
        Vec3::new(l, rho.y + l, 0.0),
        Vec3::new(0.0, l, rho.z + l),
    ];
    let mut links = vec![(params.masses.platform_kg + params.masses.payload_kg, p)];
    for i in 0..3 {
        links.push((params.masses.leg_kg, b[i] + lambda * (p - b[i])));
        links.push((params.masses.slider_kg, b[i] + mu * (a[i] - b[i])));
    }
    links
}

/// Eq. (7): the mass-weighted mean of the link centres.
pub fn com_of_links(params: &RobotParams, rho: Vec3, p: Vec3) -> Vec3 {
    let links = link_centres(params, rho, p);
    let mass: f64 = links.iter().map(|(m, _)| m).sum();
    links.iter().fold(Vec3::zeros(), |acc, (m, r)| acc + *m * r) / mass
}

pub fn assert_close(actual: f64, expected: f64, tolerance: f64, what: &str) {
    assert!(
        (actual - expected).abs() <= tolerance,
        "{what}: {actual} differs from {expected} by {:e} > {tolerance:e}",
        (actual - expected).abs()
    );
}

pub fn assert_vec_close(actual: &Vec3, expected: &Vec3, tolerance: f64, what: &str) {
    let gap = (actual - expected).amax();
    assert!(
        gap <= tolerance,
        "{what}: {actual:?} vs {expected:?}, gap {gap:e} > {tolerance:e}"
    );
}

/// Runs the `orthoglide` binary built for these tests.
pub fn orthoglide(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_orthoglide"))
        .args(args)
        .output()
        .expect("the binary runs")
}

/// An empty folder of this test process's own.
pub fn scratch_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("orthoglide-test-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs the binary and parses its stdout as JSON, failing with its stderr if it did not succeed.
pub fn json_of(args: &[&str]) -> serde_json::Value {
    let output = orthoglide(args);
    assert!(
        output.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    serde_json::from_slice(&output.stdout).expect("valid JSON")
}

/// The bad-input contract: exit status 2, one line on stderr naming `mentions`, no panic, and
/// no `out` file left behind. The Vulkan loader's complaint about a missing XDG runtime
/// directory is not ours and is not counted.
pub fn expect_refusal(args: &[&str], mentions: &str, out: &Path) {
    let output = orthoglide(args);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(2), "{args:?}: {stderr}");
    let lines: Vec<&str> = stderr
        .lines()
        .filter(|line| !line.contains("XDG_RUNTIME_DIR"))
        .collect();
    assert_eq!(lines.len(), 1, "{args:?}: one line, got\n{stderr}");
    assert!(
        stderr.contains(mentions),
        "{args:?}: '{mentions}' not in {stderr}"
    );
    assert!(!stderr.contains("panicked"), "{args:?}");
    assert!(!out.exists(), "{args:?} left {}", out.display());
}
