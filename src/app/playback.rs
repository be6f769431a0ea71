//! Playback on the wall clock, and the keyboard: Space plays, Esc leaves presentation, F and M
//! pick presentation's chart, the arrow keys nudge the target.

use super::settings::{Presented, to_millimetres};
use super::{OrthoglideApp, platform};

/// A frame later than this after the last one (a hidden tab, a debugger) does not jump the
/// playback ahead by the whole gap.
const MAX_STEP_S: f64 = 5.0;

/// One arrow-key press moves the target by a millimetre; with Shift, by a centimetre.
const NUDGE_M: f64 = 0.001;
const SHIFT_NUDGE_M: f64 = 0.01;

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
            for presented in Presented::ALL {
                if ctx.input(|i| i.key_pressed(presented.key())) {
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
}
