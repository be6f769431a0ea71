//! The state a test or tool reads through `window.orthoglide.summary()`.

use serde::Serialize;
use web_time::Instant;

use super::{OrthoglideApp, platform, url};
use crate::physics::Comparison;
use crate::ui::charts::TimeAxis;

/// One case's headline figures, as `simulate`'s JSON names them.
#[derive(Debug, Clone, Serialize)]
pub struct CaseFigures {
    /// `MODE/PROFILE`.
    pub name: String,
    /// The largest |F| over the motion.
    pub peak_force_n: f64,
    /// The largest |M| about O over the motion.
    pub peak_moment_nm: f64,
    /// The root mean square of |F|.
    pub rms_force_n: f64,
    /// Each actuator's largest |f_i|.
    pub peak_actuator_force_n: [f64; 3],
    /// The largest |f_i rho_i'| over actuators and samples.
    pub peak_actuator_power_w: f64,
}

/// Milliseconds from the start of page load to each step before the first frame (web only).
#[derive(Debug, Clone, Copy, Default, Serialize)]
pub struct StartupMarks {
    /// The wasm's entry point ran: the page, the glue and the wasm are loaded and compiled.
    pub entry: Option<f64>,
    /// eframe called `OrthoglideApp::new`: the canvas's WebGPU or WebGL2 context and egui's
    /// painter are ready.
    pub app_new_began: Option<f64>,
    /// `OrthoglideApp::new` returned: our renderer's pipelines are made and both cases solved.
    pub app_new_ended: Option<f64>,
}

/// Handle positions in CSS pixels relative to the canvas, so a test can grab them.
#[derive(Debug, Clone, Default, Serialize)]
pub struct HandlePositions {
    /// Where the three handles meet: the target pose.
    pub origin: Option<[f32; 2]>,
    /// The tip of the x handle; None where it projects off screen.
    pub x: Option<[f32; 2]>,
    /// The tip of the y handle.
    pub y: Option<[f32; 2]>,
    /// The tip of the z handle.
    pub z: Option<[f32; 2]>,
}

/// The latest frame drawn at full quality again after frames at a lowered one (a drag's or a
/// playback's end): when it began, and how long after the frame before it, so that a test can
/// tell a frame that followed at once from one that waited for the heartbeat, however late it
/// reads the summary.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct QualityRestored {
    /// The frame's clock (egui's input time; on the web `performance.now()` in seconds).
    pub frame_clock_s: f64,
    /// From the frame before's clock to this one's.
    pub after_previous_frame_ms: f64,
    /// How long the frame before's own work took (solve, scene, charts and layout, not its
    /// painting): what of `after_previous_frame_ms` was that frame rather than a wait.
    pub previous_frame_ms: f64,
}

/// The app's state and figures, as JSON for `window.orthoglide.summary()`.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    /// The start pose of the solved motion, in metres.
    pub from: [f64; 3],
    /// The target pose of the solved motion, in metres.
    pub to: [f64; 3],
    /// The duration of the solved motion.
    pub duration_s: f64,
    /// The graphics backend: `webgpu`, `webgl2`, `vulkan`, ... or `none`.
    pub backend: String,
    /// Both cases, the baseline first.
    pub cases: Vec<CaseFigures>,
    /// Case 2's peak force against case 1's.
    pub force_reduction_percent: Option<f64>,
    /// Case 2's peak moment against case 1's.
    pub moment_reduction_percent: Option<f64>,
    /// Mean time to build a frame (solve, scene, charts) over recent frames.
    pub frame_ms: f64,
    /// Mean time of the recent re-solves of both cases.
    pub solve_ms: f64,
    /// Mean time to build the charts over recent frames.
    pub charts_ms: f64,
    /// Frames drawn since the start.
    pub frames: u64,
    /// The playback time.
    pub time_s: f64,
    /// Building the last reduction map of the *Map* tab, in milliseconds.
    pub map_ms: Option<f64>,
    /// The clock of the frame that set `time_s` (egui's input time; on the web the page's
    /// `performance.now()` in seconds), so a test can compare playback with the wall clock
    /// without the up-to-one-frame lag of reading it between frames.
    pub frame_clock_s: Option<f64>,
    /// The latest frame drawn at full quality again after lowered ones.
    pub full_quality_restored: Option<QualityRestored>,
    /// Whether the playback runs.
    pub playing: bool,
    /// Whether presentation mode is on.
    pub presentation: bool,
    /// Whether *Record* is recording.
    pub recording: bool,
    /// The message on screen (a refused input), if any.
    pub message: Option<String>,
    /// Where the target handles are on the canvas.
    pub handles: HandlePositions,
    /// Milliseconds from the start of page load to the app's first frame (web only).
    pub first_frame_ms: Option<f64>,
    /// The same clock at the steps before it (web only).
    pub startup_ms: StartupMarks,
    /// The query that reproduces this state.
    pub query: String,
    /// The 3D view, `[x, y, width, height]` in CSS pixels.
    pub viewport_px: Option<[f32; 4]>,
    /// The charts, where shown.
    pub charts_px: Option<[f32; 4]>,
    /// The *Map* tab's plot square, `[x, y, width, height]` in CSS pixels, when shown.
    pub map_plot_px: Option<[f32; 4]>,
    /// The *Map* tab's payload or duration chart's plot frame, `[x, y, width, height]` in CSS
    /// pixels, when shown.
    pub sweep_plot_px: Option<[f32; 4]>,
    /// The *Record* button, `[x, y, width, height]` in CSS pixels, when shown.
    pub record_button_px: Option<[f32; 4]>,
    /// The *Presentation* button, `[x, y, width, height]` in CSS pixels, when in the bar.
    pub presentation_button_px: Option<[f32; 4]>,
    /// The moving robot's screen bounding box.
    pub robot_px: Option<[f32; 4]>,
    /// Frames per second over the recent frames, wall clock.
    pub frames_per_second: f64,
    /// In kiosk mode: `glide` (to the tour's next pose), `show` (its motion) or `visitor` (a
    /// visitor has the app and the tour waits); None outside kiosk mode.
    pub kiosk_phase: Option<&'static str>,
    /// The 3D view's render scale this frame (below 1 while slow frames move).
    pub render_scale: f32,
    /// The 3D view's samples per pixel this frame: 4, or 1 while slow frames move.
    pub msaa_samples: u32,
    /// How finely the 3D view's round shapes are drawn this frame: "fine", or "coarse" while
    /// slow frames move.
    pub mesh_detail: &'static str,
    /// The latest try of each step down in render scale, with the median frame intervals before
    /// and at it: a step that does not make the frames faster is not kept.
    pub quality_trials: Vec<super::StepTrial>,
    /// The device pixels per CSS pixel the page is drawn at: the screen's own, or 1 while it
    /// draws fewer (after its first switch, while anything moves).
    pub page_pixels_per_css_px: f32,
    /// The screen's device pixels per CSS pixel when the page first switched to one per CSS
    /// pixel (frames very slow with the 3D view at its lowest quality), if it has.
    pub page_pixels_switched_from: Option<f32>,
    /// The time axis of the |F| chart, or of the one chart presentation shows (|F| or |M|), in
    /// CSS pixels (`left_x` etc. are CSS pixels here): where a click or a drag scrubs.
    pub chart_time_axis: Option<TimeAxis>,
    /// The view, the charts and that time axis are where they were in the frame before:
    /// what a tool reads now is what the screen keeps showing.
    pub layout_settled: bool,
    /// egui's glyph atlas, `[width, height]` in pixels of 4 bytes, held in the app's memory: a
    /// cache that doubles its height when new glyphs fill it and is emptied at 80 % full, so a
    /// soak counts it apart from the rest.
    pub font_atlas_px: [usize; 2],
}

impl Summary {
    /// The headline figures of every case of a comparison.
    pub fn cases_of(comparison: &Comparison) -> Vec<CaseFigures> {
        comparison
            .cases
            .iter()
            .map(|case| CaseFigures {
                name: case.name.clone(),
                peak_force_n: case.summary.peak_force_n,
                peak_moment_nm: case.summary.peak_moment_nm,
                rms_force_n: case.summary.rms_force_n,
                peak_actuator_force_n: case.summary.peak_actuator_force_n,
                peak_actuator_power_w: case.summary.peak_actuator_power_w,
            })
            .collect()
    }
}

/// How long the state must hold before the live region says it.
const ANNOUNCE_AFTER: std::time::Duration = std::time::Duration::from_millis(700);

impl OrthoglideApp {
    /// The state in one sentence, for the page's live region (screen readers).
    fn announcement(&self) -> String {
        let t = &self.settings.to_m;
        let mut text = format!("Target {:.3}, {:.3}, {:.3} metres.", t.x, t.y, t.z);
        for (what, reduction) in [
            (
                crate::ui::wording::PEAK_FORCE,
                self.solution.force_reduction_percent(1),
            ),
            (
                "peak shaking moment",
                self.solution.moment_reduction_percent(1),
            ),
        ] {
            if let Some(reduction) = reduction {
                text.push(' ');
                text.push_str(&crate::ui::wording::reduction(what, reduction).0);
                text.push('.');
            }
        }
        if let Some(refusal) = self.status.refusal() {
            text.push_str(&format!(" Refused: {}.", refusal.shown()));
        }
        text
    }

    /// Ends a frame: timing, the address bar, and the summary for `window.orthoglide`.
    pub(super) fn publish(&mut self, ctx: &egui::Context, started: Instant, pressed: bool) {
        let telemetry = &mut self.telemetry;
        telemetry.frames += 1;
        if telemetry.first_frame_ms.is_none() {
            telemetry.first_frame_ms = platform::page_time_ms();
            platform::first_frame_done();
        }
        telemetry
            .frame_ms
            .push(started.elapsed().as_secs_f64() * 1e3);
        let query = url::to_query(&self.settings, &self.view);
        // The address bar follows the state, but not every animation frame: not while playing,
        // and not while the pointer is down (a drag or a scrub), where Chromium's
        // history.replaceState on every frame cost a fifth of the drag's frame rate. The frame
        // that sees the release writes it.
        if !self.view.playing && !pressed && query != self.published_query {
            platform::replace_query(&query);
            self.published_query = query.clone();
        }
        // Said once the state has held for a moment: a glide or a drag would otherwise rewrite
        // the live region every frame.
        let announcement = self.announcement();
        if announcement != self.announced.0 {
            self.announced = (announcement, Instant::now(), false);
        } else if !self.announced.2 && self.announced.1.elapsed() >= ANNOUNCE_AFTER {
            platform::announce(&self.announced.0);
            self.announced.2 = true;
        }
        // egui sizes a panel by the content of the frame before, and egui_plot its axes by the
        // tick labels of the frame before: a frame whose layout moved is not yet what the next
        // one shows. At rest the next one would wait a second for the heartbeat, with the plot
        // under a scrubbing pointer about to shift by a tick label's width.
        let layout_settled = self
            .screen
            .report
            .same_places_as(&self.screen.report_before);
        if !layout_settled {
            ctx.request_repaint();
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
            frame_ms: self.telemetry.frame_ms.mean(),
            solve_ms: self.telemetry.solve_ms.mean(),
            charts_ms: self.telemetry.charts_ms.mean(),
            frames: self.telemetry.frames,
            time_s: self.view.time_s,
            map_ms: self.map.last_map_ms,
            frame_clock_s: self.telemetry.last_frame_time_s,
            full_quality_restored: self.telemetry.full_quality_restored,
            playing: self.view.playing,
            presentation: self.view.presentation,
            recording: self.record.is_recording(),
            message: self.status.message(),
            handles: self.screen.report.handles.clone(),
            first_frame_ms: self.telemetry.first_frame_ms,
            startup_ms: StartupMarks {
                entry: platform::entry_time_ms(),
                app_new_began: self.telemetry.app_created_ms.0,
                app_new_ended: self.telemetry.app_created_ms.1,
            },
            query,
            viewport_px: self.screen.report.viewport_px,
            charts_px: self.screen.report.charts_px,
            map_plot_px: self.screen.report.map_plot_px,
            sweep_plot_px: self.screen.report.sweep_plot_px,
            record_button_px: self.screen.report.record_button_px,
            presentation_button_px: self.screen.report.presentation_button_px,
            robot_px: self.screen.report.robot_px,
            frames_per_second: self.telemetry.frames_per_second(),
            chart_time_axis: self.screen.report.chart_time_axis,
            layout_settled,
            render_scale: self.viewport.quality.render_scale,
            msaa_samples: self.viewport.quality.msaa_samples(),
            mesh_detail: match self.viewport.quality.mesh_detail {
                crate::render::MeshDetail::Fine => "fine",
                crate::render::MeshDetail::Coarse => "coarse",
            },
            quality_trials: self.viewport.quality_trials(),
            page_pixels_per_css_px: ctx
                .input(|i| i.viewport().native_pixels_per_point)
                .unwrap_or(1.0),
            page_pixels_switched_from: self.viewport.page_pixels_switched_from(),
            kiosk_phase: self.kiosk.as_ref().map(|k| k.phase_name()),
            font_atlas_px: ctx.fonts(|fonts| fonts.font_image_size()),
        };
        if let Ok(json) = serde_json::to_string(&summary) {
            *sink.borrow_mut() = json;
        }
    }
}
