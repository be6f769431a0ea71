//! What the app measures of itself for `summary()`: frame, re-solve and chart times.

use std::collections::VecDeque;

/// The mean of the most recent values, so that one slow frame does not swing a figure.
#[derive(Debug, Clone)]
pub(super) struct RollingMean {
    values: VecDeque<f64>,
    window: usize,
}

impl RollingMean {
    pub(super) fn new(window: usize) -> Self {
        Self {
            values: VecDeque::with_capacity(window),
            window: window.max(1),
        }
    }

    pub(super) fn push(&mut self, value: f64) {
        if self.values.len() == self.window {
            self.values.pop_front();
        }
        self.values.push_back(value);
    }

    /// The most recent value; zero before the first.
    pub(super) fn last(&self) -> f64 {
        self.values.back().copied().unwrap_or(0.0)
    }

    /// Zero before the first value.
    pub(super) fn mean(&self) -> f64 {
        self.values.iter().sum::<f64>() / self.values.len().max(1) as f64
    }

    /// The middle value (the mean of the middle two for an even count); zero before the first.
    pub(super) fn median(&self) -> f64 {
        median(self.values.iter().copied().collect())
    }
}

/// The middle of `values` (the mean of the middle two for an even count); zero for none.
pub(super) fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    match values.len() {
        0 => 0.0,
        n if n % 2 == 1 => values[n / 2],
        n => (values[n / 2 - 1] + values[n / 2]) / 2.0,
    }
}

/// Values averaged for the frame, re-solve and chart means.
const WINDOW: usize = 60;

/// The app's timings.
#[derive(Debug, Clone)]
pub(super) struct Telemetry {
    /// Whole app frames: solve, scene, charts and egui layout.
    pub frame_ms: RollingMean,
    /// Re-solves of both cases.
    pub solve_ms: RollingMean,
    /// Builds of the charts (one frame's reading ran from 0.7 to 5.8 ms across runs of the
    /// same drag: a garbage collection or a hot-code compile lands in one frame).
    pub charts_ms: RollingMean,
    /// Wall-clock time between frames.
    pub frame_interval_s: RollingMean,
    /// egui's input time at the last frame: playback follows the wall clock, not frame counts.
    pub last_frame_time_s: Option<f64>,
    pub frames: u64,
    /// From the start of the page load to the end of the first frame (browser only).
    pub first_frame_ms: Option<f64>,
    /// The latest frame drawn at full quality again after lowered ones.
    pub full_quality_restored: Option<super::summary::QualityRestored>,
    /// The same clock when `OrthoglideApp::new` began and ended (browser only): what the first
    /// frame waits for, split into loading, the graphics set-up, our own set-up and the frame.
    pub app_created_ms: (Option<f64>, Option<f64>),
}

impl Default for Telemetry {
    fn default() -> Self {
        Self {
            frame_ms: RollingMean::new(WINDOW),
            solve_ms: RollingMean::new(WINDOW),
            charts_ms: RollingMean::new(WINDOW),
            frame_interval_s: RollingMean::new(WINDOW),
            last_frame_time_s: None,
            frames: 0,
            first_frame_ms: None,
            full_quality_restored: None,
            app_created_ms: (None, None),
        }
    }
}

impl Telemetry {
    /// Frames per second over the recent frames; zero before two frames.
    pub(super) fn frames_per_second(&self) -> f64 {
        let interval = self.frame_interval_s.mean();
        if interval > 0.0 { 1.0 / interval } else { 0.0 }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_mean_covers_the_last_window_only() {
        let mut mean = RollingMean::new(3);
        assert_eq!(mean.mean(), 0.0);
        for value in [100.0, 1.0, 2.0, 3.0] {
            mean.push(value);
        }
        assert_eq!(mean.mean(), 2.0);
    }

    #[test]
    fn the_median_ignores_a_few_outliers() {
        assert_eq!(median(vec![]), 0.0);
        assert_eq!(median(vec![0.4, 0.2, 0.9]), 0.4);
        assert_eq!(median(vec![0.9, 0.2, 0.2, 0.3]), 0.25);
        let mut window = RollingMean::new(4);
        for value in [5.0, 0.1, 0.3, 0.2, 3.0] {
            window.push(value);
        }
        // The window holds 0.1, 0.3, 0.2 and 3.0.
        assert_eq!(window.median(), 0.25);
    }
}
