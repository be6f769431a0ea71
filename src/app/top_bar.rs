//! The top bar: title, backend, presentation mode, camera reset, explanation, share and export.

use egui::RichText;

use super::buttons::toggle;
use super::layout::Layout;
use super::recording::RecordingLength;
use super::{OrthoglideApp, platform, url};
use crate::export;

/// A download button: label, tooltip, file name, MIME type, and the writer of its bytes.
type Download = (
    &'static str,
    &'static str,
    &'static str,
    &'static str,
    fn(&crate::physics::Comparison, &mut Vec<u8>) -> Result<(), String>,
);

/// The narrow bar's width from which it shows the whole title: with its three buttons it takes
/// about 450 points, and this leaves a margin (a phone upright has 390).
const FULL_TITLE_LEAST_WIDTH_PT: f32 = 520.0;

impl OrthoglideApp {
    pub(super) fn top_bar(&mut self, ui: &mut egui::Ui) {
        let narrow = self.screen.layout == Layout::Narrow;
        ui.horizontal_wrapped(|ui| {
            let phone_wide = ui.available_width() < FULL_TITLE_LEAST_WIDTH_PT;
            // A phone presenting: its bar wrapped to two rows, 30 points of the view.
            let presenting_on_a_phone = self.view.presentation && phone_wide;
            // The backend matters to whoever debugs a slow page, not to the audience: on hover.
            // A phone's bar has room for the short name only, and for one row of buttons; a
            // tablet's has room for the whole name.
            let title = if phone_wide && (narrow || self.view.presentation) {
                "Orthoglide"
            } else {
                "Orthoglide Balance Lab"
            };
            ui.label(RichText::new(title).strong().size(18.0))
                .on_hover_text(format!(
                    "Orthoglide Balance Lab, drawn with {}",
                    self.backend
                ));
            ui.separator();
            if narrow {
                self.narrow_bar(ui);
                return;
            }
            if presenting_on_a_phone {
                self.presenting_phone_bar(ui);
                return;
            }
            self.presentation_toggle(ui);
            self.record_control(ui, RecordingLength::Offered);
            self.reset_view_button(ui);
            if !self.view.presentation {
                self.explain_toggle(ui);
                self.share_menu(ui);
            }
        });
    }

    /// A phone's bar in one row: the parameters and the explanation, and the rest behind
    /// *More*. In two rows it took 44 of the 3D view's 390 points on a 390 x 844 phone. A
    /// recording keeps its *Stop* button in sight.
    fn narrow_bar(&mut self, ui: &mut egui::Ui) {
        if toggle(ui, self.screen.drawer_open, "Parameters")
            .on_hover_text("Start, target, duration, cases and the robot")
            .clicked()
        {
            self.screen.drawer_open = !self.screen.drawer_open;
        }
        self.explain_toggle(ui);
        let recording = self.record.is_recording();
        if recording {
            self.record_control(ui, RecordingLength::OneLoop);
        }
        ui.menu_button("More", |ui| {
            self.presentation_toggle(ui);
            if !recording {
                self.record_control(ui, RecordingLength::OneLoop);
            }
            self.reset_view_button(ui);
            self.share_menu(ui);
        })
        .response
        .on_hover_text("Presentation, recording, the camera's reset, and sharing");
    }

    /// A phone's bar while presenting, in one row: the way out of presentation in sight, and
    /// the recording and the camera's reset behind *More*. A recording shows its *Stop* in
    /// place of *More*: with both the row was wider than a phone.
    fn presenting_phone_bar(&mut self, ui: &mut egui::Ui) {
        self.presentation_toggle(ui);
        if self.record.is_recording() {
            self.record_control(ui, RecordingLength::OneLoop);
            return;
        }
        let can_record = self.offers_downloads();
        ui.menu_button("More", |ui| {
            self.record_control(ui, RecordingLength::OneLoop);
            self.reset_view_button(ui);
        })
        .response
        .on_hover_text(if can_record {
            "Recording, and the camera's reset"
        } else {
            "The camera's reset"
        });
    }

    fn presentation_toggle(&mut self, ui: &mut egui::Ui) {
        let presenting = self.view.presentation;
        // Lit while presenting: the way out says so, as a lit button alone did not.
        let hint = if presenting {
            "Click or press Esc to leave presentation"
        } else {
            "Large type, looping playback, editing panels hidden, full screen"
        };
        let button = toggle(ui, presenting, "Presentation").on_hover_text(hint);
        self.screen.report.presentation_button_px =
            Some(super::layout::css_rect(button.rect, ui.ctx().zoom_factor()));
        if button.clicked() {
            self.view.presentation = !presenting;
            self.view.playing = self.view.presentation || self.view.playing;
            platform::set_fullscreen(ui.ctx(), self.view.presentation);
        }
    }

    fn reset_view_button(&mut self, ui: &mut egui::Ui) {
        if ui
            .button("Reset view")
            .on_hover_text("Back to the default camera")
            .clicked()
        {
            self.view.camera = Default::default();
        }
    }

    fn explain_toggle(&mut self, ui: &mut egui::Ui) {
        if toggle(ui, self.screen.show_teaching, "Explain")
            .on_hover_text(
                "The method in five sentences, its equations, and how to read the charts",
            )
            .clicked()
        {
            self.screen.show_teaching = !self.screen.show_teaching;
        }
    }

    /// One menu for the link and both formats: as three buttons they made a phone's bar wrap
    /// onto a third row.
    fn share_menu(&mut self, ui: &mut egui::Ui) {
        let downloads: [Download; 2] = [
            (
                "Download CSV: both cases' samples",
                "Download both cases' samples as CSV",
                "orthoglide.csv",
                "text/csv",
                |c, out| export::csv::write(c, out).map_err(|e| e.to_string()),
            ),
            (
                "Download JSON: the summary and samples",
                "Download the summary and samples as JSON",
                "orthoglide.json",
                "application/json",
                |c, out| export::json::write(c, out).map_err(|e| e.to_string()),
            ),
        ];
        ui.menu_button("Share", |ui| {
            if ui
                .button("Copy link")
                .on_hover_text("Copy a link that opens exactly this state")
                .clicked()
            {
                let query = url::to_query(&self.settings, &self.view);
                ui.ctx().copy_text(platform::share_link(&query));
                self.inform("link copied".into());
            }
            let offered = if self.offers_downloads() {
                &downloads[..]
            } else {
                &[]
            };
            for &(label, tooltip, file_name, mime, write) in offered {
                if ui.button(label).on_hover_text(tooltip).clicked() {
                    let mut bytes = Vec::new();
                    self.inform(match write(&self.solution, &mut bytes) {
                        Ok(()) => platform::download(file_name, mime, &bytes).unwrap_or_else(|e| e),
                        Err(err) => format!("{file_name} export failed: {err}"),
                    });
                }
            }
        })
        .response
        .on_hover_text(if self.offers_downloads() {
            "A link that opens this state; both cases' samples as CSV, or the summary and \
             samples as JSON"
        } else {
            "A link that opens this state"
        });
    }
}
