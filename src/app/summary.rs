//! The state a test or tool reads through `window.orthoglide.summary()`.

use serde::Serialize;
use web_time::Instant;

use super::{FRAME_WINDOW, OrthoglideApp, platform, url};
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
    /// Mean time of the recent re-solves of both cases.
    pub solve_ms: f64,
    /// Building the charts in the last frame.
    pub charts_ms: f64,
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

fn mean(values: &std::collections::VecDeque<f64>) -> f64 {
    values.iter().sum::<f64>() / values.len().max(1) as f64
}

impl OrthoglideApp {
    /// Ends a frame: timing, the address bar, and the summary for `window.orthoglide`.
    pub(super) fn publish(&mut self, started: Instant) {
        self.frames += 1;
        if self.first_frame_ms.is_none() {
            self.first_frame_ms = platform::page_time_ms();
        }
        if self.frame_ms.len() == FRAME_WINDOW {
            self.frame_ms.pop_front();
        }
        self.frame_ms
            .push_back(started.elapsed().as_secs_f64() * 1e3);
        let query = url::to_query(&self.settings, &self.view);
        // The address bar follows the state, but not every animation frame.
        if !self.view.playing && query != self.published_query {
            platform::replace_query(&query);
            self.published_query = query.clone();
        }
        let Some(sink) = &self.summary_sink else {
            return;
        };
        let request = &self.solution.request;
        let summary = Summary {
            from: [request.from_m.x, request.from_m.y, request.from_m.z],
            to: [request.to_m.x, request.to_m.y, request.to_m.z],
            duration_s: request.duration_s,
            backend: self.backend.clone(),
            cases: Summary::cases_of(&self.solution),
            force_reduction_percent: self.solution.force_reduction_percent(1),
            moment_reduction_percent: self.solution.moment_reduction_percent(1),
            frame_ms: mean(&self.frame_ms),
            solve_ms: mean(&self.solve_ms),
            charts_ms: self.charts_ms,
            frames: self.frames,
            time_s: self.view.time_s,
            playing: self.view.playing,
            presentation: self.view.presentation,
            message: self.message.clone(),
            handles: self.handles.clone(),
            first_frame_ms: self.first_frame_ms,
            query,
        };
        if let Ok(json) = serde_json::to_string(&summary) {
            *sink.borrow_mut() = json;
        }
    }
}
