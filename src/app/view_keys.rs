//! The keys to the 3D view: the short one (a projector's corner, a phone's folding one) and the
//! key folded behind a button at the view's bottom left.

use egui::{Align2, Vec2};

use super::OrthoglideApp;
use crate::scene::{Scene, palette};
use crate::ui::colour32;

/// The phone's short key, in points: egui's body text, as the rest of the phone's words.
const NARROW_KEY_PT: f32 = 14.0;

impl OrthoglideApp {
    /// The short key to the picture (a projector's, a phone's), one line per thing shown, each
    /// case's name in its colour: the robots themselves are grey, so the names tie each to its
    /// curve and arrow. `stacked`: each name on a line of its own under what it names, the
    /// other lines broken in two, for a key that must be narrow and keep the names whole.
    pub(super) fn short_key(
        &self,
        scene: &Scene,
        font_pt: f32,
        stacked: bool,
    ) -> egui::text::LayoutJob {
        // Where a stacked key breaks a line: after a label, or between two things.
        let gap = if stacked { "\n" } else { " " };
        let font = egui::FontId::proportional(font_pt);
        let mut job = egui::text::LayoutJob::default();
        let mut add = |text: &str, colour: palette::Colour| {
            job.append(
                text,
                0.0,
                egui::TextFormat::simple(font.clone(), colour32(colour)),
            );
        };
        let names: Vec<&str> = self
            .solution
            .cases
            .iter()
            .map(|c| c.title.as_str())
            .collect();
        // The arrows' scale changes with the motion (the largest peak gets the longest arrow):
        // without it a 20 s motion's milli-newtons looked as large as a 1 s motion's newtons.
        let scale = scene
            .force_arrow_scale_text()
            .map_or(String::new(), |scale| format!(",{gap}{scale}"));
        match (self.view.show_both, names.as_slice()) {
            (true, [baseline, balanced, ..]) => {
                // In the parameters' words (case 1, the baseline; case 2, compared): a projector
                // showed only the cases' names, and the back row asked which was the usual way.
                add(&format!("solid, compared:{gap}"), palette::TEXT);
                add(balanced, palette::case_text_colour(1));
                add(&format!("\ntranslucent, baseline:{gap}"), palette::TEXT);
                add(baseline, palette::case_text_colour(0));
                // Each robot carries its own COM mark (the translucent one's a halo): "the COM"
                // left a newcomer asking whose, and "magenta balls" showed one ball.
                add(
                    &format!(
                        "\nmagenta ball: the COM;{gap}halo: the baseline's COM\narrows: shaking \
                         force{scale}"
                    ),
                    palette::TEXT,
                );
            }
            _ => add(
                &format!("magenta ball: the COM\narrow: the shaking force{scale}"),
                palette::TEXT,
            ),
        }
        // A payload the audience is told about has its block under the platform.
        let payload_kg = self.settings.params.masses.payload_kg;
        if payload_kg > 0.0 {
            add(
                &format!(
                    "\ndark block:{gap}{} kg payload",
                    crate::units::three_figures(payload_kg)
                ),
                palette::TEXT,
            );
        }
        job
    }

    /// A phone's key: a button at the view's bottom left that opens the short key above it.
    /// Returns what the button and the key cover.
    pub(super) fn narrow_key(
        &mut self,
        ctx: &egui::Context,
        rect: egui::Rect,
        scene: &Scene,
    ) -> egui::Rect {
        let open = self.screen.legend_open.unwrap_or(false);
        let button = FoldingKey {
            id: "phone key",
            corner: rect.left_bottom() + Vec2::new(6.0, -6.0),
            closed_label: "Key",
            hover: "Show or hide which robot is which case",
            // A finger's button, as the phone's other controls.
            small: false,
        };
        let (toggled, shown) = button.show(ctx, open, |ui| {
            let key = self.short_key(scene, NARROW_KEY_PT, false);
            egui::Frame::new()
                .fill(egui::Color32::from_white_alpha(220))
                .corner_radius(4.0)
                .inner_margin(4.0)
                .show(ui, |ui| {
                    // One line per thing: wrapped to the area's first guess at its width, the
                    // key came out a word per line.
                    ui.add(egui::Label::new(key).wrap_mode(egui::TextWrapMode::Extend))
                });
        });
        if toggled {
            self.screen.legend_open = Some(!open);
        }
        shown
    }
}

/// A key to the 3D view folded behind a button at its bottom left, the key above the button
/// while open.
pub(super) struct FoldingKey {
    pub(super) id: &'static str,
    pub(super) corner: egui::Pos2,
    pub(super) closed_label: &'static str,
    pub(super) hover: &'static str,
    pub(super) small: bool,
}

impl FoldingKey {
    /// Draws the button, and `key` above it when `open`; whether the button was pressed, and
    /// what the two cover.
    pub(super) fn show(
        self,
        ctx: &egui::Context,
        open: bool,
        key: impl FnOnce(&mut egui::Ui),
    ) -> (bool, egui::Rect) {
        let shown = egui::Area::new(egui::Id::unique(self.id))
            .pivot(Align2::LEFT_BOTTOM)
            .fixed_pos(self.corner)
            .order(egui::Order::Middle)
            .show(ctx, |ui| {
                if open {
                    key(ui);
                }
                let label = if open { "Hide key" } else { self.closed_label };
                let button = egui::Button::new(label);
                let button = if self.small { button.small() } else { button };
                ui.add(button).on_hover_text(self.hover).clicked()
            });
        (shown.inner, shown.response.rect)
    }
}
