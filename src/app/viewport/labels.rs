//! The view's labels and the refusal beside its handles, painted once the plates over the view
//! are drawn.

use std::sync::Arc;

use egui::{Galley, Pos2, Rect, Vec2};

use super::ViewportOutput;
use crate::scene::{OrbitCamera, palette};
use crate::ui::overlay;

/// The refusal's words laid out right of and below the handles' `origin`, inside the view, and
/// the plate under them.
pub(super) fn refusal_beside(
    ui: &egui::Ui,
    rect: Rect,
    origin: Pos2,
    text: &str,
) -> (Rect, Arc<Galley>) {
    let galley = ui.painter().layout(
        text.to_string(),
        egui::FontId::proportional(15.0),
        crate::ui::colour32(palette::REFUSED),
        (rect.width() * 0.45).max(120.0),
    );
    let size = galley.size() + Vec2::splat(12.0);
    // Right of and below the handles, kept inside the view.
    let mut corner = origin + Vec2::new(18.0, 18.0);
    corner.x = corner.x.min(rect.right() - size.x).max(rect.left());
    corner.y = corner.y.min(rect.bottom() - size.y).max(rect.top());
    (Rect::from_min_size(corner, size), galley)
}

impl ViewportOutput {
    /// The scene's labels in their reserved place, under the plates over the view and clear of
    /// them (`covered`, drawn this frame) and of the refusal; then the refusal, over all: the
    /// words that say why the drag stopped are hidden by nothing.
    pub(in crate::app) fn paint_labels_and_refusal(
        &self,
        ui: &egui::Ui,
        camera: &OrbitCamera,
        covered: &[Rect],
    ) {
        let (Some(rect), Some(scene), Some(slot)) = (self.rect, &self.scene, self.labels_slot)
        else {
            return;
        };
        let painter = ui.painter_at(rect);
        let mut covered = covered.to_vec();
        covered.extend(self.refusal.as_ref().map(|(plate, _)| *plate));
        let shapes = overlay::label_shapes(&painter, rect, scene, camera, 14.0, &covered);
        painter.set(slot, egui::Shape::Vec(shapes));
        if let Some((plate, galley)) = &self.refusal {
            painter.rect_filled(*plate, 6.0, egui::Color32::from_white_alpha(235));
            painter.galley(
                plate.min + Vec2::splat(6.0),
                galley.clone(),
                egui::Color32::PLACEHOLDER,
            );
        }
    }
}
