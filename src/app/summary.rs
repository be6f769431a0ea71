//! The state a test or tool reads through `window.orthoglide.summary()`.

use serde::Serialize;

use crate::physics::Comparison;

#[derive(Debug, Clone, Serialize)]
pub struct CaseFigures {
    pub name: String,
    pub peak_force_n: f64,
    pub peak_moment_nm: f64,
    pub rms_force_n: f64,
}

/// Handle positions in CSS pixels relative to the canvas, so a test can grab them.
#[derive(Debug, Clone, Default, Serialize)]
pub struct HandlePositions {
    pub origin: Option<[f32; 2]>,
    pub x: Option<[f32; 2]>,
    pub y: Option<[f32; 2]>,
    pub z: Option<[f32; 2]>,
}

#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub from: [f64; 3],
    pub to: [f64; 3],
    pub duration_s: f64,
    pub backend: String,
    pub cases: Vec<CaseFigures>,
    pub force_reduction_percent: Option<f64>,
    pub moment_reduction_percent: Option<f64>,
    /// Mean time to build a frame (solve, scene, charts) over recent frames.
    pub frame_ms: f64,
    /// The last re-solve of both cases.
    pub solve_ms: f64,
    pub frames: u64,
    pub time_s: f64,
    pub playing: bool,
    pub presentation: bool,
    /// The message on screen (a refused input), if any.
    pub message: Option<String>,
    pub handles: HandlePositions,
    /// Milliseconds from the start of page load to the app's first frame (web only).
    pub first_frame_ms: Option<f64>,
    /// The query that reproduces this state.
    pub query: String,
}

impl Summary {
    pub fn cases_of(comparison: &Comparison) -> Vec<CaseFigures> {
        comparison
            .cases
            .iter()
            .map(|case| CaseFigures {
                name: case.name(),
                peak_force_n: case.summary.peak_force_n,
                peak_moment_nm: case.summary.peak_moment_nm,
                rms_force_n: case.summary.rms_force_n,
            })
            .collect()
    }
}
