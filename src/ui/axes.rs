//! The frame's axes as a small gizmo in a corner of the 3D view, turning with the camera.
//!
//! At the world origin the axes sat on the robot's home pose, where the platform, the COM ball,
//! "start" and the target handles crowd; in a corner they show the directions and cover nothing.

use egui::{Align2, FontId, Pos2, Rect, Stroke, Vec2};

use super::colour32;
use crate::scene::{Colour, OrbitCamera, palette};

/// The axes as the camera shows them: for each of +x, +y, +z the direction on screen (y down,
/// length 1 when the axis lies in the picture plane) and its depth towards the eye.
pub fn screen_axes(camera: &OrbitCamera) -> [(Vec2, f32); 3] {
    let view = camera.view();
    glam::Vec3::AXES.map(|axis| {
        let in_view = view.transform_vector3(axis);
        (Vec2::new(in_view.x, -in_view.y), in_view.z)
    })
}

/// The length of the gizmo's axes in `rect`, labelled at `font_size`: smaller in a small view,
/// where a corner is part of the robot's picture.
fn axis_length_pt(rect: Rect, font_size: f32) -> f32 {
    (2.2 * font_size).min(0.1 * rect.width().min(rect.height()))
}

/// The square the gizmo takes in `rect`'s top-right corner, its letters included.
pub fn axes_square(rect: Rect, font_size: f32) -> Rect {
    // Room for a label beyond an axis pointing straight up or sideways: 0.8 font sizes to its
    // centre, half its height or width (about 0.7) beyond, and a little air.
    let margin = axis_length_pt(rect, font_size) + 1.7 * font_size;
    Rect::from_min_max(
        Pos2::new(rect.right() - 2.0 * margin, rect.top()),
        Pos2::new(rect.right(), rect.top() + 2.0 * margin),
    )
}

/// Draws the gizmo in `rect`'s top-right corner (`axes_square`), its labels at `font_size`: the
/// camera looks down on the robot, so above it and right of the vertical rail is the emptiest
/// part of a view. Returns the square it covers.
pub fn paint_axes(
    painter: &egui::Painter,
    rect: Rect,
    camera: &OrbitCamera,
    font_size: f32,
    background: Colour,
) -> Rect {
    let length_pt = axis_length_pt(rect, font_size);
    let square = axes_square(rect, font_size);
    let centre = square.center();
    let named = [
        (palette::AXIS_X, "+x"),
        (palette::AXIS_Y, "+y"),
        (palette::AXIS_Z, "+z"),
    ];
    let texts = palette::AXIS_TEXTS;
    let on_screen = screen_axes(camera);
    // The axis pointing away is drawn first, so the nearer ones cross over it.
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| on_screen[a].1.total_cmp(&on_screen[b].1));
    let font = FontId::proportional(font_size);
    let halo = colour32(background);
    // A veil of the background keeps the gizmo legible where the robot reaches the corner.
    painter.circle_filled(
        centre,
        length_pt + 1.1 * font_size,
        colour32(background.with_alpha(170)),
    );
    for axis in order {
        let ((direction, _), (colour, name)) = (on_screen[axis], named[axis]);
        let tip = centre + direction * length_pt;
        painter.line_segment([centre, tip], Stroke::new(2.0, colour32(colour)));
        // Beyond the tip along the axis; an axis seen end-on keeps its label by the centre.
        let label_at = centre + direction * length_pt + direction.normalized() * 0.8 * font_size;
        for offset in [Vec2::X, -Vec2::X, Vec2::Y, -Vec2::Y] {
            painter.text(
                label_at + offset,
                Align2::CENTER_CENTER,
                name,
                font.clone(),
                halo,
            );
        }
        painter.text(
            label_at,
            Align2::CENTER_CENTER,
            name,
            font.clone(),
            colour32(texts[axis]),
        );
    }
    square
}

/// Draws the gizmo as `paint_axes` does unless one of `covered` (the plates already drawn over
/// the view) reaches into its square: a label or a key over the axes hides a letter, and the
/// gizmo is the least needed of them. Returns the square it covers when drawn.
pub fn paint_axes_clear_of(
    painter: &egui::Painter,
    rect: Rect,
    camera: &OrbitCamera,
    font_size: f32,
    background: Colour,
    covered: &[Rect],
) -> Option<Rect> {
    let square = axes_square(rect, font_size);
    let free = !covered.iter().any(|plate| plate.intersects(square));
    free.then(|| paint_axes(painter, rect, camera, font_size, background))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The direction from the projection of the target to that of a point a little along
    /// `axis`: what the perspective picture shows there, worked out apart from the view matrix.
    fn projected_direction(camera: &OrbitCamera, axis: glam::Vec3) -> Vec2 {
        let (w, h) = (800.0, 600.0);
        let [x0, y0] = camera.project(camera.target, w, h).unwrap();
        let [x1, y1] = camera.project(camera.target + axis * 1e-3, w, h).unwrap();
        Vec2::new(x1 - x0, y1 - y0).normalized()
    }

    #[test]
    fn each_axis_points_where_the_picture_shows_it() {
        for (azimuth_deg, elevation_deg) in [(50.0, 20.0), (-130.0, 45.0), (10.0, -30.0)] {
            let camera = OrbitCamera {
                azimuth_deg,
                elevation_deg,
                ..OrbitCamera::default()
            };
            for (axis, (direction, _)) in glam::Vec3::AXES.into_iter().zip(screen_axes(&camera)) {
                let expected = projected_direction(&camera, axis);
                assert!(
                    direction.normalized().dot(expected) > 0.999,
                    "{axis} at {azimuth_deg}/{elevation_deg} deg: {direction:?} vs {expected:?}"
                );
            }
        }
    }

    #[test]
    fn z_is_up_and_foreshortened_by_the_elevation() {
        let camera = OrbitCamera {
            elevation_deg: 30.0,
            ..OrbitCamera::default()
        };
        let [_, _, (z_direction, z_depth)] = screen_axes(&camera);
        // Seen from 30 deg above the xy plane, +z points straight up at cos 30 deg of its length
        // and leans towards the eye by sin 30 deg.
        assert!(z_direction.x.abs() < 1e-6, "{z_direction:?}");
        assert!((z_direction.y + 30f32.to_radians().cos()).abs() < 1e-6);
        assert!((z_depth - 30f32.to_radians().sin()).abs() < 1e-6);
    }
}
