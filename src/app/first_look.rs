//! The first-look hint over the 3D view: what can be dragged, until dismissed.

use egui::Vec2;

use super::OrthoglideApp;
use super::bottom::text_width_pt;
use super::layout::Layout;

/// The first look: what can be dragged.
const HINT: &str = "Drag the red, green and blue arrows at \u{201c}end\u{201d} to move the target. \
    Drag elsewhere to orbit, right-drag or Shift-drag to pan, scroll or pinch to zoom; the arrow \
    keys nudge the target.";

/// How much of the view's width the hint may take outside a phone's.
const HINT_SHARE_OF_VIEW: f32 = 0.4;

/// The button that dismisses the hint.
const GOT_IT: &str = "Got it";

/// The same on a phone: no right button, no Shift, no wheel, no arrow keys there.
const TOUCH_HINT: &str = "Drag the red, green and blue arrows at \u{201c}end\u{201d} to move the \
    target. Drag elsewhere to orbit, two fingers to pan, pinch to zoom.";

impl OrthoglideApp {
    /// The hint at the view's top left while `hinting`; returns the rectangle it covers. On a
    /// phone, where it spans the view's width, it also keeps how far down it reaches
    /// (`hint_cover_pt`), for the camera to frame the robot under it.
    pub(super) fn first_look_hint(
        &mut self,
        ctx: &egui::Context,
        rect: egui::Rect,
        hinting: bool,
    ) -> Option<egui::Rect> {
        self.screen.hint_cover_pt = 0.0;
        if !hinting {
            return None;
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
                        // The words from the row's left edge, wrapped short of the button: laid
                        // out from the right, they stood right of a gap as wide as their lines
                        // were short of the row (40 px on a tablet).
                        let body_pt = egui::TextStyle::Button.resolve(ui.style()).size;
                        let button_pt = text_width_pt(ui, GOT_IT, body_pt)
                            + 2.0 * ui.spacing().button_padding.x;
                        let words_pt = width - button_pt - ui.spacing().item_spacing.x;
                        ui.horizontal_top(|ui| {
                            ui.allocate_ui(egui::vec2(words_pt.max(80.0), 0.0), |ui| {
                                ui.add(egui::Label::new(TOUCH_HINT).wrap());
                            });
                            // At the row's right end, however short the words' lines came.
                            let to_the_end = egui::Layout::right_to_left(egui::Align::Center);
                            ui.with_layout(to_the_end, |ui| {
                                if ui.button(GOT_IT).clicked() {
                                    self.screen.show_hint = false;
                                }
                            });
                        });
                    } else {
                        // The left two fifths of the view at most: the camera centres the
                        // robot, and at 420 pt wide on a 1024 px laptop the hint hid its upright
                        // slider, the robot looking two-legged. At the bottom it hid the handles
                        // it speaks of, in a short view.
                        let width_pt = (HINT_SHARE_OF_VIEW * rect.width()).clamp(160.0, 420.0);
                        ui.set_max_width(width_pt);
                        ui.label(HINT);
                        if ui.button(GOT_IT).clicked() {
                            self.screen.show_hint = false;
                        }
                    }
                });
            });
        if self.screen.layout == Layout::Narrow && self.screen.show_hint {
            self.screen.hint_cover_pt = shown.response.rect.bottom() - rect.top() + 4.0;
        }
        // Dismissed this frame, it covers nothing.
        self.screen.show_hint.then_some(shown.response.rect)
    }
}
