//! Playback on the wall clock, its bar (play, loop, speed, time), and the keyboard: Space plays,
//! Esc leaves presentation, F and M pick presentation's chart, the arrow keys nudge the target.

use super::layout::Layout;
use super::settings::{MAX_SPEED, MIN_SPEED, Presented, to_millimetres};
use super::{OrthoglideApp, platform};

/// A frame later than this after the last one (a hidden tab, a debugger) does not jump the
/// playback ahead by the whole gap.
const MAX_STEP_S: f64 = 5.0;

/// One arrow-key press moves the target by a millimetre; with Shift, by a centimetre.
const NUDGE_M: f64 = 0.001;
const SHIFT_NUDGE_M: f64 = 0.01;

/// The least width of presentation's playback bar on one row, in points: with the chart's
/// choice in it.
const PRESENTATION_ONE_ROW_PT: f32 = 600.0;

/// The share of a one-row bar the speed's slider takes, from `SPEED_SLIDER_LEAST_PT` up to
/// egui's 100 pt: the speed is set once a talk and the time scrubbed all through it, and at
/// 640 pt the scrubber was left 70 pt beside a 100 pt speed slider.
const SPEED_SLIDER_SHARE: f32 = 1.0 / 12.0;
const SPEED_SLIDER_LEAST_PT: f32 = 50.0;

impl OrthoglideApp {
    pub(super) fn toggle_play(&mut self) {
        if !self.view.playing && self.view.time_s >= self.settings.duration_s {
            self.view.time_s = 0.0;
        }
        self.view.playing = !self.view.playing;
    }

    /// Advances by the wall-clock time since the last frame times the speed, so "1.00×" is real
    /// time however slowly the machine draws.
    pub(super) fn advance_time(&mut self, ctx: &egui::Context) {
        let now_s = ctx.input(|i| i.time);
        let since_last_s = self
            .telemetry
            .last_frame_time_s
            .replace(now_s)
            .map(|last| now_s - last);
        if let Some(interval) = since_last_s {
            self.telemetry.frame_interval_s.push(interval);
        }
        let elapsed_s = since_last_s.map_or(0.0, |s| s.clamp(0.0, MAX_STEP_S));
        if !self.view.playing {
            return;
        }
        let duration = self.settings.duration_s;
        self.view.time_s += elapsed_s * self.view.speed;
        if self.view.time_s > duration {
            if self.view.looping || self.view.presentation {
                self.view.time_s %= duration;
            } else {
                self.view.time_s = duration;
                self.view.playing = false;
            }
        }
        ctx.request_repaint();
    }

    /// Leaves presentation where the page left full screen: a browser keeps for itself the Esc
    /// that leaves its full screen, so `keyboard` never sees it. Not a kiosk's presentation,
    /// whose tour comes back on its own.
    pub(super) fn follow_full_screen(&mut self) {
        if platform::fullscreen_left() && self.view.presentation && !self.view.kiosk {
            self.view.presentation = false;
        }
    }

    /// Keys act only when no text field has the focus.
    pub(super) fn keyboard(&mut self, ctx: &egui::Context) {
        if ctx.memory(|m| m.focused().is_some()) {
            return;
        }
        if ctx.input(|i| i.key_pressed(egui::Key::Space)) {
            self.toggle_play();
        }
        if self.view.presentation && ctx.input(|i| i.key_pressed(egui::Key::Escape)) {
            self.view.presentation = false;
            platform::set_fullscreen(ctx, false);
        }
        if self.view.presentation {
            // Bare keys only: Ctrl+F is the browser's find. Not in a kiosk, whose tour is about
            // the force and which offers no way back by touch.
            for presented in Presented::ALL {
                if !self.view.kiosk
                    && ctx.input_mut(|i| i.consume_key(egui::Modifiers::NONE, presented.key()))
                {
                    self.view.presented = presented;
                }
            }
            return;
        }
        let step = if ctx.input(|i| i.modifiers.shift) {
            SHIFT_NUDGE_M
        } else {
            NUDGE_M
        };
        // Left/right: x; up/down: y; Page Up/Down: z.
        let nudges = [
            (egui::Key::ArrowRight, 0, step),
            (egui::Key::ArrowLeft, 0, -step),
            (egui::Key::ArrowUp, 1, step),
            (egui::Key::ArrowDown, 1, -step),
            (egui::Key::PageUp, 2, step),
            (egui::Key::PageDown, 2, -step),
        ];
        for (key, axis, delta) in nudges {
            if ctx.input(|i| i.key_pressed(key)) {
                let mut target = self.settings.to_m;
                target[axis] = to_millimetres(target[axis] + delta);
                self.propose_target(target);
            }
        }
    }

    /// The bar under the view: play, loop, speed, presentation's chart and the time.
    pub(super) fn playback_bar(&mut self, ui: &mut egui::Ui) {
        // On a phone the time slider (and in presentation the chart's choice) gets a row of its
        // own, as in presentation where the row would not fit.
        let two_rows = self.screen.layout == Layout::Narrow
            || (self.view.presentation && ui.available_width() < PRESENTATION_ONE_ROW_PT);
        let row_pt = ui.available_width();
        ui.horizontal(|ui| {
            let label = if self.view.playing { "Pause" } else { "Play" };
            if ui
                .button(label)
                .on_hover_text("Play or pause the motion (space)")
                .clicked()
            {
                self.toggle_play();
            }
            ui.checkbox(&mut self.view.looping, "loop")
                .on_hover_text("Start again at the end");
            ui.label("speed");
            if !two_rows {
                let most_pt = egui::style::Spacing::default().slider_width;
                ui.spacing_mut().slider_width =
                    (SPEED_SLIDER_SHARE * row_pt).clamp(SPEED_SLIDER_LEAST_PT, most_pt);
            }
            ui.add(
                egui::Slider::new(&mut self.view.speed, MIN_SPEED..=MAX_SPEED)
                    .logarithmic(true)
                    .fixed_decimals(2)
                    .suffix("×"),
            )
            .on_hover_text("Playback speed relative to real time");
            if !two_rows {
                self.presented_selector(ui);
                self.time_slider(ui);
            }
        });
        if two_rows {
            ui.horizontal(|ui| {
                self.presented_selector(ui);
                self.time_slider(ui);
            });
        }
    }

    /// The scrubber, as wide as what is left of its row.
    fn time_slider(&mut self, ui: &mut egui::Ui) {
        ui.label("t");
        let duration = self.settings.duration_s;
        ui.spacing_mut().slider_width = (ui.available_width() - 70.0).max(80.0);
        let scrub = ui
            .add(
                egui::Slider::new(&mut self.view.time_s, 0.0..=duration)
                    .suffix(" s")
                    .max_decimals(3),
            )
            .on_hover_text("Scrub through the motion");
        if scrub.dragged() {
            self.view.playing = false;
        }
    }
}
