//! Text over the 3D view: projected labels, the legend and a caption.

use egui::{Align2, Color32, FontId, Pos2, Rect, Stroke, Vec2};

use super::colour32;
use crate::scene::{OrbitCamera, Scene, Swatch, palette};

/// Draws every scene label at its anchor's projection inside `rect` (projection depends only on
/// the aspect ratio, so points and pixels give the same place).
pub fn paint_labels(
    painter: &egui::Painter,
    rect: Rect,
    scene: &Scene,
    camera: &OrbitCamera,
    font_size: f32,
) {
    for label in &scene.labels {
        let Some([x, y]) = camera.project(label.anchor, rect.width(), rect.height()) else {
            continue;
        };
        let position = rect.min + Vec2::new(x, y);
        if !rect.contains(position) {
            continue;
        }
        let font = FontId::proportional(font_size);
        // A halo in the background colour keeps text readable over lines.
        for offset in [
            Vec2::new(1.0, 0.0),
            Vec2::new(-1.0, 0.0),
            Vec2::new(0.0, 1.0),
            Vec2::new(0.0, -1.0),
        ] {
            painter.text(
                position + offset,
                Align2::CENTER_CENTER,
                &label.text,
                font.clone(),
                colour32(scene.background),
            );
        }
        painter.text(
            position,
            Align2::CENTER_CENTER,
            &label.text,
            font,
            colour32(label.colour),
        );
    }
}

fn paint_swatch(painter: &egui::Painter, rect: Rect, swatch: Swatch, colour: Color32) {
    let centre = rect.center();
    match swatch {
        Swatch::Line => {
            painter.line_segment(
                [
                    Pos2::new(rect.left(), centre.y),
                    Pos2::new(rect.right(), centre.y),
                ],
                Stroke::new(rect.height() * 0.28, colour),
            );
        }
        Swatch::Dots => {
            for k in 0..4 {
                let x = rect.left() + rect.width() * (0.125 + 0.25 * k as f32);
                painter.circle_filled(Pos2::new(x, centre.y), rect.height() * 0.16, colour);
            }
        }
        Swatch::Marker => {
            let radius = rect.height() * 0.38;
            painter.circle_filled(centre, radius * 1.25, colour32(palette::COM_OUTLINE));
            painter.circle_filled(centre, radius, colour);
        }
    }
}

/// The legend rows as a framed block.
pub fn legend(ui: &mut egui::Ui, scene: &Scene, font_size: f32) {
    egui::Frame::new()
        .fill(Color32::from_rgba_unmultiplied(255, 255, 255, 225))
        .stroke(Stroke::new(1.0, Color32::from_gray(200)))
        .corner_radius(6.0)
        .inner_margin(egui::Margin::same((font_size * 0.6) as i8))
        .show(ui, |ui| {
            for entry in &scene.legend {
                ui.horizontal(|ui| {
                    let (rect, _) = ui.allocate_exact_size(
                        Vec2::new(font_size * 2.2, font_size),
                        egui::Sense::hover(),
                    );
                    paint_swatch(ui.painter(), rect, entry.swatch, colour32(entry.colour));
                    ui.label(
                        egui::RichText::new(&entry.text)
                            .font(FontId::proportional(font_size))
                            .color(colour32(palette::TEXT)),
                    );
                });
            }
        });
}
