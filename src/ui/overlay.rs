//! Text over the 3D view: projected labels, the legend and a caption.

use egui::{Color32, FontId, Pos2, Rect, Shape, Stroke, Vec2};

use super::colour32;
use crate::scene::{Label, LegendEntry, OrbitCamera, Scene, Swatch, palette};

/// Every scene label near its anchor's projection inside `rect` (projection depends only on the
/// aspect ratio, so points and pixels give the same place), none over another, as shapes laid
/// out with `painter`'s fonts. The motion's labels go first, each at its anchor or, where that is
/// taken, just above, below, right or left of it, or by one of its corners (at the anchor if all
/// are taken: a motion label is never dropped); the frame's labels (axis letters, region names)
/// follow, only where one of those places is free. `covered` are the plates drawn over the view
/// (a hint, a key, the axes): no place under one is free, so a frame label is not hidden under a
/// plate, nor cut at its edge, where a place beside it would have shown it whole. The caller puts
/// the shapes under the plates (a slot reserved in the paint order before them), so a motion
/// label left on its anchor under a plate does not cover the plate's words.
pub fn label_shapes(
    painter: &egui::Painter,
    rect: Rect,
    scene: &Scene,
    camera: &OrbitCamera,
    font_size: f32,
    covered: &[Rect],
) -> Vec<Shape> {
    let font = FontId::proportional(font_size);
    let shown: Vec<(&Label, Pos2, std::sync::Arc<egui::Galley>)> = scene
        .labels
        .iter()
        .filter_map(|label| {
            let [x, y] = camera.project(label.anchor, rect.width(), rect.height())?;
            let anchor = rect.min + Vec2::new(x, y);
            rect.contains(anchor).then(|| {
                let galley =
                    painter.layout_no_wrap(label.text.clone(), font.clone(), Color32::PLACEHOLDER);
                (label, anchor, galley)
            })
        })
        .collect();
    let mut keep_clear = screen_discs(rect, camera, &scene.label_keep_clear);
    keep_clear.extend_from_slice(covered);
    let spots = place_labels(
        &shown
            .iter()
            .map(|(label, anchor, galley)| (*anchor, galley.size(), label.context))
            .collect::<Vec<_>>(),
        &keep_clear,
    );
    let mut shapes = Vec::new();
    for ((label, _, galley), spot) in shown.into_iter().zip(spots) {
        let Some(spot) = spot else {
            continue;
        };
        // A veil and a halo in the background colour keep text readable over the robot's dark
        // parts and over lines ("COM" on the vertical rail read poorly with the halo alone).
        shapes.push(Shape::rect_filled(
            spot.expand(1.5),
            3.0,
            colour32(scene.background.with_alpha(150)),
        ));
        for offset in [
            Vec2::new(1.0, 0.0),
            Vec2::new(-1.0, 0.0),
            Vec2::new(0.0, 1.0),
            Vec2::new(0.0, -1.0),
        ] {
            shapes.push(Shape::galley_with_override_text_color(
                spot.min + offset,
                galley.clone(),
                colour32(scene.background),
            ));
        }
        shapes.push(Shape::galley(spot.min, galley, colour32(label.colour)));
    }
    shapes
}

/// The squares on screen around world spheres (centre, radius in m) inside `rect`'s picture,
/// leaving out those behind the camera.
pub fn screen_discs(rect: Rect, camera: &OrbitCamera, spheres: &[(glam::Vec3, f32)]) -> Vec<Rect> {
    // Across the view: the camera's right vector, from the inverse of its view matrix (once,
    // not once a sphere).
    let right = camera.view().inverse().x_axis.truncate();
    spheres
        .iter()
        .filter_map(|&(centre, radius_m)| screen_disc(rect, camera, right, centre, radius_m))
        .collect()
}

/// The square on screen around a world sphere of `radius_m` at `centre`, inside `rect`'s
/// picture; `None` behind the camera. `right` is the camera's right vector in the world.
fn screen_disc(
    rect: Rect,
    camera: &OrbitCamera,
    right: glam::Vec3,
    centre: glam::Vec3,
    radius_m: f32,
) -> Option<Rect> {
    let (width, height) = (rect.width(), rect.height());
    let [x, y] = camera.project(centre, width, height)?;
    let [edge_x, edge_y] = camera.project(centre + right * radius_m, width, height)?;
    let radius_px = Vec2::new(edge_x - x, edge_y - y).length();
    Some(Rect::from_center_size(
        rect.min + Vec2::new(x, y),
        Vec2::splat(2.0 * radius_px),
    ))
}

/// Where each label (anchor, size, whether it is a frame label) goes, in the order given: the
/// motion's labels first, each at the first free one of nine spots (on the anchor, above,
/// below, right, left, then the four corners round it), or on the anchor if none is free; then
/// the frame's labels, at a free spot or nowhere (`None`). A spot over one of `keep_clear` is
/// not free.
fn place_labels(labels: &[(Pos2, Vec2, bool)], keep_clear: &[Rect]) -> Vec<Option<Rect>> {
    let mut spots = vec![None; labels.len()];
    let mut taken: Vec<Rect> = keep_clear.to_vec();
    let order = (0..labels.len())
        .filter(|&i| !labels[i].2)
        .chain((0..labels.len()).filter(|&i| labels[i].2));
    for index in order {
        let (anchor, size, context) = labels[index];
        // A full label's size plus the 1 pt kept around each placed label, so that a label
        // moved aside clears one of its own size at the anchor.
        let (across, along) = (size.x + 2.5, size.y + 2.5);
        // The corners last: a label there still touches its anchor's corner, and they gave
        // "workspace" a place where a plate over the view and the robot's labels took the rest.
        let candidates = [
            Vec2::ZERO,
            Vec2::new(0.0, -along),
            Vec2::new(0.0, along),
            Vec2::new(across, 0.0),
            Vec2::new(-across, 0.0),
            Vec2::new(across, -along),
            Vec2::new(-across, -along),
            Vec2::new(across, along),
            Vec2::new(-across, along),
        ]
        .map(|offset| Rect::from_center_size(anchor + offset, size));
        let free = candidates
            .iter()
            .find(|spot| !taken.iter().any(|other| other.intersects(**spot)));
        let spot = match (free, context) {
            (Some(spot), _) => *spot,
            (None, false) => candidates[0],
            (None, true) => continue,
        };
        taken.push(spot.expand(1.0));
        spots[index] = Some(spot);
    }
    spots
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
        Swatch::Block => {
            let side = rect.height() * 0.7;
            painter.rect_filled(
                Rect::from_center_size(centre, Vec2::splat(side)),
                1.0,
                colour,
            );
        }
        Swatch::Marker => {
            let radius = rect.height() * 0.38;
            painter.circle_filled(centre, radius * 1.25, colour32(palette::COM_OUTLINE));
            painter.circle_filled(centre, radius, colour);
        }
        Swatch::Arrows(second) => {
            let second = colour32(second);
            // One arrow per case; a scene of one case has one.
            let rows: &[(f32, Color32)] = if second == colour {
                &[(0.5, colour)]
            } else {
                &[(0.22, colour), (0.78, second)]
            };
            for &(height_share, colour) in rows {
                let y = rect.top() + rect.height() * height_share;
                paint_arrow(
                    painter,
                    rect.left()..=rect.right(),
                    y,
                    rect.height() * 0.3,
                    colour,
                );
            }
        }
    }
}

/// A rightward arrow from `x.start()` to `x.end()` at height `y`, its head `head` long.
fn paint_arrow(
    painter: &egui::Painter,
    x: std::ops::RangeInclusive<f32>,
    y: f32,
    head: f32,
    colour: Color32,
) {
    let (tail, tip) = (Pos2::new(*x.start(), y), Pos2::new(*x.end(), y));
    painter.line_segment(
        [tail, tip - Vec2::new(head, 0.0)],
        Stroke::new(head * 0.5, colour),
    );
    painter.add(egui::Shape::convex_polygon(
        vec![
            tip,
            tip + Vec2::new(-head * 1.3, -head * 0.75),
            tip + Vec2::new(-head * 1.3, head * 0.75),
        ],
        colour,
        Stroke::NONE,
    ));
}

/// The legend rows as a framed block, as the 3D view and the headless frames show them.
pub fn legend(ui: &mut egui::Ui, scene: &Scene, font_size: f32) {
    egui::Frame::new()
        .fill(Color32::from_rgba_unmultiplied(255, 255, 255, 225))
        .stroke(Stroke::new(1.0, Color32::from_gray(200)))
        .corner_radius(6.0)
        .inner_margin(egui::Margin::same((font_size * 0.6) as i8))
        .show(ui, |ui| legend_rows(ui, &scene.legend, font_size, false));
}

/// Each legend row: its swatch, then its words, wrapped to the width `ui` offers where `wrap`
/// (a side panel's; an area over the view has no width to wrap to, and keeps each on a line).
pub fn legend_rows(ui: &mut egui::Ui, rows: &[LegendEntry], font_size: f32, wrap: bool) {
    for entry in rows {
        let row = |ui: &mut egui::Ui| {
            let (rect, _) =
                ui.allocate_exact_size(Vec2::new(font_size * 2.2, font_size), egui::Sense::hover());
            paint_swatch(ui.painter(), rect, entry.swatch, colour32(entry.colour));
            let words = egui::Label::new(
                egui::RichText::new(&entry.text)
                    .font(FontId::proportional(font_size))
                    .color(colour32(palette::TEXT)),
            );
            ui.add(if wrap { words.wrap() } else { words.extend() });
        };
        // A wrapped row's swatch stands by its first line.
        if wrap {
            ui.horizontal_top(row);
        } else {
            ui.horizontal(row);
        }
    }
}

#[cfg(test)]
mod tests;
