//! Text over the 3D view: projected labels, the legend and a caption.

use egui::{Color32, FontId, Pos2, Rect, Stroke, Vec2};

use super::colour32;
use crate::scene::{Label, LegendEntry, OrbitCamera, Scene, Swatch, palette};

/// Draws every scene label near its anchor's projection inside `rect` (projection depends only
/// on the aspect ratio, so points and pixels give the same place), none over another. The
/// motion's labels go first, each at its anchor or, where that is taken, just above, below, right
/// or left of it, or by one of its corners (at the anchor if all are taken: a motion label is
/// never dropped); the frame's labels (axis letters, region names) follow, only where one of
/// those places is free.
/// `covered` are the plates drawn over the view (a hint, a key, the axes): no place under one is
/// free, so a frame label is not hidden under a plate, nor cut at its edge, where a place beside
/// it would have shown it whole.
pub fn paint_labels(
    painter: &egui::Painter,
    rect: Rect,
    scene: &Scene,
    camera: &OrbitCamera,
    font_size: f32,
    covered: &[Rect],
) {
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
    for ((label, _, galley), spot) in shown.into_iter().zip(spots) {
        let Some(spot) = spot else {
            continue;
        };
        // A veil and a halo in the background colour keep text readable over the robot's dark
        // parts and over lines ("COM" on the vertical rail read poorly with the halo alone).
        painter.rect_filled(
            spot.expand(1.5),
            3.0,
            colour32(scene.background.with_alpha(150)),
        );
        for offset in [
            Vec2::new(1.0, 0.0),
            Vec2::new(-1.0, 0.0),
            Vec2::new(0.0, 1.0),
            Vec2::new(0.0, -1.0),
        ] {
            painter.galley_with_override_text_color(
                spot.min + offset,
                galley.clone(),
                colour32(scene.background),
            );
        }
        painter.galley(spot.min, galley, colour32(label.colour));
    }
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
mod tests {
    use super::*;

    fn overlap(a: &Rect, b: &Rect) -> bool {
        a.intersects(*b)
    }

    #[test]
    fn labels_at_one_point_move_apart_and_frame_labels_give_way() {
        let at = Pos2::new(100.0, 100.0);
        let size = Vec2::new(30.0, 12.0);
        // COM, start and end on top of each other, then five axis letters and region names.
        let mut labels = vec![(at, size, false); 3];
        labels.extend([(at, size, true); 5]);
        let spots = place_labels(&labels, &[]);
        let placed: Vec<Rect> = spots.iter().flatten().copied().collect();
        for (i, a) in placed.iter().enumerate() {
            for b in &placed[i + 1..] {
                assert!(!overlap(a, b), "{a:?} over {b:?}");
            }
        }
        // Every motion label is drawn, at its anchor or one label's size (and a gap) from it,
        // across, along or both.
        for spot in &spots[..3] {
            let spot = spot.expect("a motion label is never dropped");
            let off = spot.center() - at;
            assert!(
                off.x.abs() <= size.x + 3.0 && off.y.abs() <= size.y + 3.0,
                "{spot:?}"
            );
        }
        // Nine spots around the point: the three motion labels leave six, for the five others.
        assert_eq!(spots[3..].iter().flatten().count(), 5);
        // And a sixth frame label would have the last; a seventh, none.
        let mut crowded = labels.clone();
        crowded.extend([(at, size, true); 2]);
        assert_eq!(place_labels(&crowded, &[]).iter().flatten().count(), 9);
    }

    #[test]
    fn a_sphere_at_the_target_covers_its_perspective_size_on_screen() {
        let camera = OrbitCamera::default();
        let rect = Rect::from_min_size(Pos2::new(10.0, 20.0), Vec2::new(800.0, 600.0));
        let radius_m = 0.02;
        let right = camera.view().inverse().x_axis.truncate();
        let disc = screen_disc(rect, &camera, right, camera.target, radius_m).expect("in front");
        // At the target, distance d from the eye: r / (d tan(fov / 2)) of half the height.
        let half_fov = (camera.fov_y_deg / 2.0).to_radians();
        let expected_px = radius_m / (camera.distance_m * half_fov.tan()) * 300.0;
        assert!(
            (disc.width() / 2.0 - expected_px).abs() < 0.01 * expected_px,
            "{disc:?}"
        );
        assert!((disc.center() - rect.center()).length() < 0.01, "{disc:?}");
    }

    #[test]
    fn a_frame_label_under_a_plate_stands_beside_it_and_a_motion_label_keeps_its_anchor() {
        let camera = OrbitCamera::default();
        let view = Rect::from_min_size(Pos2::ZERO, Vec2::new(800.0, 600.0));
        // Both at the point the camera looks at, the view's middle.
        let label = |text: &str, context| Label {
            anchor: camera.target,
            text: text.into(),
            colour: palette::TEXT,
            context,
        };
        let scene = Scene {
            labels: vec![label("workspace", true)],
            ..Scene::default()
        };
        // A plate over the view's middle, reaching a few points past it on the right.
        let plate = Rect::from_min_max(Pos2::new(200.0, 250.0), Pos2::new(405.0, 350.0));
        let spots = |scene: &Scene, covered: &[Rect]| {
            let covered = covered.to_vec();
            let scene = scene.clone();
            crate::ui::test_paint::painted_words(view.size(), 1, move |ui| {
                paint_labels(ui.painter(), view, &scene, &camera, 14.0, &covered);
            })
        };
        // With nothing over the view, on its anchor: over the plate's place.
        let bare = spots(&scene, &[]);
        assert!(
            bare.iter().all(|word| word.rect.intersects(plate)),
            "{bare:?}"
        );
        // Under the plate it moves to the one free place, right of it, whole.
        let moved = spots(&scene, &[plate]);
        assert!(!moved.is_empty(), "a free place was right of the plate");
        for word in &moved {
            assert!(!word.rect.intersects(plate), "{word:?} under {plate:?}");
            assert!(word.rect.left() > plate.right() - 1.0, "{word:?}");
        }
        // Where every place around it is under the plate, a frame label is left out, and a
        // motion label stays on its anchor.
        let wide = view.shrink(50.0);
        assert!(spots(&scene, &[wide]).is_empty());
        let motion = Scene {
            labels: vec![label("end", false)],
            ..Scene::default()
        };
        let kept = spots(&motion, &[wide]);
        assert!(!kept.is_empty());
        assert!(
            kept.iter()
                .all(|word| (word.rect.center() - view.center()).length() < 3.0),
            "{kept:?}"
        );
    }

    #[test]
    fn labels_step_off_the_com_marker() {
        let size = Vec2::new(30.0, 12.0);
        let marker = Rect::from_center_size(Pos2::new(100.0, 100.0), Vec2::splat(24.0));
        // "start" and an axis letter both anchored on the marker.
        let labels = [
            (Pos2::new(100.0, 100.0), size, false),
            (Pos2::new(104.0, 102.0), size, true),
        ];
        let spots = place_labels(&labels, &[marker]);
        for spot in &spots {
            let spot = spot.expect("both find a free place around the marker");
            assert!(!overlap(&spot, &marker), "{spot:?} covers the marker");
        }
        // Where every place around it is taken, a motion label still goes on its anchor.
        let boxed_in = Rect::from_center_size(Pos2::new(100.0, 100.0), Vec2::splat(200.0));
        let spots = place_labels(&labels, &[boxed_in]);
        assert_eq!(spots[0], Some(Rect::from_center_size(labels[0].0, size)));
        assert_eq!(spots[1], None);
    }

    #[test]
    fn a_motion_label_keeps_its_anchor_when_a_frame_label_came_first() {
        let size = Vec2::new(30.0, 12.0);
        let labels = [
            (Pos2::new(50.0, 50.0), size, true),
            (Pos2::new(52.0, 50.0), size, false),
        ];
        let spots = place_labels(&labels, &[]);
        assert_eq!(spots[1], Some(Rect::from_center_size(labels[1].0, size)));
        assert!(!overlap(
            &spots[0].expect("moved aside"),
            &spots[1].unwrap()
        ));
    }
}
