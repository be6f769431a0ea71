//! *Record*: what is on screen as WebM, for a number of loops of the motion from its start,
//! downloaded under a name that says the state.

use super::platform::Recorder;
use super::settings::Settings;
use super::{OrthoglideApp, platform};

/// A recording in progress and when it ends, on egui's clock (seconds).
pub(crate) struct Recording {
    recorder: Recorder,
    /// How long the loops last, counted from when the browser has begun recording.
    length_s: f64,
    /// When the recording ends; `None` until the browser has begun.
    ends_at_s: Option<f64>,
    /// Past this without the browser beginning, the recording is given up.
    give_up_at_s: f64,
}

/// How long the browser may take to begin recording.
const START_TIMEOUT_S: f64 = 30.0;

/// The *Record* control's state.
pub(crate) struct RecordPanel {
    /// The recording under way, if any.
    active: Option<Recording>,
    /// How many loops of the motion a recording holds.
    loops: u32,
}

impl Default for RecordPanel {
    fn default() -> Self {
        Self {
            active: None,
            loops: 1,
        }
    }
}

impl RecordPanel {
    /// Whether a recording is under way.
    pub(crate) fn is_recording(&self) -> bool {
        self.active.is_some()
    }
}

/// `orthoglide_<case 1>_vs_<case 2>_to_<x>_<y>_<z>mm_<duration>s.webm`, from the start when it is
/// not home: what a slide's file needs to say to be found again.
pub fn recording_file_name(settings: &Settings) -> String {
    let case = |i: usize| settings.cases[i].to_string().replace(['/', ':'], "-");
    // `+ 0.0` turns a rounded -0 into 0, so a coordinate a hair below zero reads "0".
    let whole_mm = |m: f64| (m * 1e3).round() + 0.0;
    let mm = |v: &crate::physics::Vec3| {
        format!("{}_{}_{}mm", whole_mm(v.x), whole_mm(v.y), whole_mm(v.z))
    };
    let from = if settings.from_m == crate::physics::Vec3::zeros() {
        String::new()
    } else {
        format!("_from_{}", mm(&settings.from_m))
    };
    format!(
        "orthoglide_{}_vs_{}{from}_to_{}_{}s.webm",
        case(0),
        case(1),
        mm(&settings.to_m),
        settings.duration_s
    )
}

/// Whether *Record* comes with its drop-down of loops.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum RecordingLength {
    /// Beside the button, as in a laptop's or a projector's bar.
    Offered,
    /// One loop, no choice shown: a phone's bar, where the count wrapped to the start of a row
    /// of its own, away from its button, and inside a menu, where its drop-down closed the menu
    /// before a choice could be made.
    OneLoop,
}

impl OrthoglideApp {
    /// The *Record* button (and the loop count beside it where `length` is `Offered`), or *Stop*
    /// while recording; nothing in a kiosk.
    pub(super) fn record_control(&mut self, ui: &mut egui::Ui, length: RecordingLength) {
        if !self.offers_downloads() && !self.record.is_recording() {
            return;
        }
        let now_s = ui.input(|i| i.time);
        if let Some(recording) = &self.record.active {
            let left_s = recording
                .ends_at_s
                .map_or(recording.length_s, |end| (end - now_s).max(0.0));
            if ui
                .button(format!("Stop recording ({left_s:.0} s left)"))
                .on_hover_text("End the recording now and download what it holds")
                .clicked()
            {
                self.stop_recording();
            }
            return;
        }
        let button = ui.button("Record").on_hover_text(
            "Record the screen as WebM from the start of the motion, for the loops chosen \
             beside (one where no choice is shown); the file is named after the state",
        );
        self.screen.report.record_button_px =
            Some(super::layout::css_rect(button.rect, ui.ctx().zoom_factor()));
        let clicked = button.clicked();
        if length == RecordingLength::Offered {
            // A drop-down, whose arrow says "choose": as a drag value, "for 1 loop" read as a
            // fragment of a sentence, and "1 loop" alone as a button of its own.
            let chosen = loops_label(self.record.loops);
            // "length": "1 loop" alone read as the playback's *loop* setting.
            let response = egui::ComboBox::from_id_salt("record loops")
                .selected_text(format!("length: {chosen}"))
                .width(0.0)
                .show_ui(ui, |ui| {
                    for loops in LOOP_CHOICES {
                        ui.selectable_value(&mut self.record.loops, loops, loops_label(loops));
                    }
                })
                .response;
            // Named for a screen reader, which otherwise heard "1 loop" with nothing to say of
            // what.
            response.widget_info(|| {
                let mut info = egui::WidgetInfo::new(egui::accesskit::Role::ComboBox);
                info.label = Some("recording length".to_string());
                info.current_text_value = Some(chosen.clone());
                info
            });
            response.on_hover_text("How many loops of the motion a recording holds");
        }
        if clicked {
            self.start_recording(now_s, length);
        }
    }

    fn start_recording(&mut self, now_s: f64, length: RecordingLength) {
        let name = recording_file_name(&self.settings);
        match Recorder::start(&name) {
            Ok(recorder) => {
                self.view.time_s = 0.0;
                self.view.playing = true;
                self.view.looping = true;
                // Playback follows the wall clock, so the loops take this long on any machine.
                // A bar with no count records one loop.
                let loops = match length {
                    RecordingLength::Offered => self.record.loops,
                    RecordingLength::OneLoop => 1,
                };
                let length_s = f64::from(loops) * self.settings.duration_s / self.view.speed;
                self.record.active = Some(Recording {
                    recorder,
                    length_s,
                    ends_at_s: None,
                    give_up_at_s: now_s + START_TIMEOUT_S,
                });
                self.inform(format!("recording {name}"));
            }
            Err(reason) => self.inform(reason),
        }
    }

    fn stop_recording(&mut self) {
        if let Some(recording) = self.record.active.take() {
            recording.recorder.stop();
            self.inform(format!("recorded {}", recording_file_name(&self.settings)));
            platform::announce("recording finished");
        }
    }

    /// Starts the loops' clock when the browser has begun recording (from the motion's start),
    /// and ends the recording once they have played.
    pub(super) fn update_recording(&mut self, ctx: &egui::Context) {
        let now_s = ctx.input(|i| i.time);
        let Some(recording) = &mut self.record.active else {
            return;
        };
        match recording.ends_at_s {
            None if recording.recorder.has_started() => {
                recording.ends_at_s = Some(now_s + recording.length_s);
                self.view.time_s = 0.0;
            }
            None if now_s >= recording.give_up_at_s => {
                if let Some(recording) = self.record.active.take() {
                    recording.recorder.stop();
                }
                self.inform("the browser did not begin recording".into());
                return;
            }
            Some(end) if now_s >= end => {
                self.stop_recording();
                return;
            }
            _ => {}
        }
        ctx.request_repaint();
    }
}

/// The recording lengths offered, in loops of the motion.
const LOOP_CHOICES: [u32; 5] = [1, 2, 3, 5, 10];

/// "1 loop", "3 loops": the recording's length beside its button.
fn loops_label(loops: u32) -> String {
    if loops == 1 {
        "1 loop".to_string()
    } else {
        format!("{loops} loops")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_file_name_says_the_cases_target_and_duration() {
        let mut settings = Settings {
            to_m: crate::physics::Vec3::new(-0.1, 0.07, -0.11),
            duration_s: 0.8,
            ..Settings::default()
        };
        settings.cases[1] = "com-line/s-curve:0.3".parse().unwrap();
        assert_eq!(
            recording_file_name(&settings),
            "orthoglide_platform-line-quintic_vs_com-line-s-curve-0.3_to_-100_70_-110mm_0.8s.webm"
        );
        settings.from_m = crate::physics::Vec3::new(0.02, -0.0001, 0.0);
        assert!(recording_file_name(&settings).contains("_from_20_0_0mm_to_"));
    }

    #[test]
    fn the_loop_count_reads_as_words() {
        assert_eq!(loops_label(1), "1 loop");
        assert_eq!(loops_label(3), "3 loops");
    }
}
