//! The first-look hint over the 3D view: what can be dragged, until dismissed.

use egui::Vec2;

use super::OrthoglideApp;
use super::layout::Layout;

/// The first look: what can be dragged.
const HINT: &str = "Drag the red, green and blue arrows at \u{201c}end\u{201d} to move the target. \
    Drag elsewhere to orbit, right-drag or Shift-drag to pan, scroll or pinch to zoom; the arrow \
    keys nudge the target.";

/// The same on a phone: no right button, no Shift, no wheel, no arrow keys there.
const TOUCH_HINT: &str = "Drag the red, green and blue arrows at \u{201c}end\u{201d} to move the \
    target. Drag elsewhere to orbit, two fingers to pan, pinch to zoom.";

impl OrthoglideApp {
    /// The hint at the view's top left while `hinting`; on a phone, where it spans the view's
    /// width, how far down it reaches, for the camera to frame the robot under it.
    pub(super) fn first_look_hint(&mut self, ctx: &egui::Context, rect: egui::Rect, hinting: bool) {
        self.screen.hint_cover_pt = 0.0;
        if !hinting {
            return;
        }
        let shown = egui::Area::new(egui::Id::unique("first look hint"))
            .fixed_pos(rect.left_top() + Vec2::splat(8.0))
            .order(egui::Order::Foreground)
            .show(ctx, |ui| {
                egui::Frame::popup(ui.style()).show(ui, |ui| {
                    if self.screen.layout == Layout::Narrow {
                        // The button beside the words, not under them: on a phone the
                        // view is short, and every line the hint takes is framed around.
                        let width = (rect.width() - 32.0).max(160.0);
                        ui.set_width(width);
                        ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                            if ui.button("Got it").clicked() {
                                self.screen.show_hint = false;
                            }
                            ui.add(
                                egui::Label::new(TOUCH_HINT)
                                    .wrap()
                                    .halign(egui::Align::LEFT),
                            );
                        });
                    } else {
                        ui.set_max_width((rect.width() - 40.0).clamp(160.0, 420.0));
                        ui.label(HINT);
                        if ui.button("Got it").clicked() {
                            self.screen.show_hint = false;
                        }
                    }
                });
            });
        if self.screen.layout == Layout::Narrow && self.screen.show_hint {
            self.screen.hint_cover_pt = shown.response.rect.bottom() - rect.top() + 4.0;
        }
    }
}
