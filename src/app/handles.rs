//! The target handles: three axis arrows at the target pose, where they are on screen, which
//! one the pointer grabs, and the coordinate a drag along one asks for.

use egui::{Pos2, Rect, Vec2};
use glam::Vec3;

use super::settings::to_millimetres;
use crate::scene::{Layer, OrbitCamera, Scene, Shape, Solid, palette};

/// A world point's place on screen, inside `rect`.
fn project(camera: &OrbitCamera, rect: Rect, world: Vec3) -> Option<Pos2> {
    camera
        .project(world, rect.width(), rect.height())
        .map(|[x, y]| rect.min + Vec2::new(x, y))
}

/// How close the pointer must come to a handle to grab it.
const GRAB_DISTANCE_PT: f32 = 12.0;
/// Length of a target handle.
pub(super) const HANDLE_LENGTH_M: f32 = 0.08;
const HANDLE_RADIUS_M: f32 = 0.0035;
/// The arrow heads: long and wide enough to read as arrows at the default zoom.
const HANDLE_TIP_LENGTH_M: f32 = 0.022;
const HANDLE_TIP_RADIUS_M: f32 = 0.009;
const HANDLE_ORIGIN_RADIUS_M: f32 = 0.008;
fn distance_to_segment(point: Pos2, a: Pos2, b: Pos2) -> f32 {
    let ab = b - a;
    let t = ((point - a).dot(ab) / ab.length_sq().max(1e-6)).clamp(0.0, 1.0);
    (a + ab * t - point).length()
}

/// Where the handles are on screen this frame.
#[derive(Debug, Clone, Copy)]
pub(super) struct HandlesOnScreen {
    pub(super) origin: Option<Pos2>,
    pub(super) tips: [Option<Pos2>; 3],
}

impl HandlesOnScreen {
    pub(super) fn project(camera: &OrbitCamera, rect: Rect, target_m: Vec3) -> Self {
        Self {
            origin: project(camera, rect, target_m),
            tips: std::array::from_fn(|axis| {
                project(camera, rect, target_m + Vec3::AXES[axis] * HANDLE_LENGTH_M)
            }),
        }
    }

    /// The handle nearest a point, if the point is close enough to grab it.
    pub(super) fn at(&self, point: Pos2) -> Option<usize> {
        let origin = self.origin?;
        (0..3)
            .filter_map(|axis| {
                self.tips[axis].map(|tip| (axis, distance_to_segment(point, origin, tip)))
            })
            .filter(|(_, distance)| *distance < GRAB_DISTANCE_PT)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(axis, _)| axis)
    }

    /// The screen direction and length of a handle, origin to tip.
    pub(super) fn screen_axis(&self, axis: usize) -> Option<Vec2> {
        Some(self.tips[axis]? - self.origin?)
    }
}

/// The coordinate a handle drag asks for: the pointer's travel along the handle's screen
/// direction, in handle lengths, added to where the drag started, in millimetre steps (readable
/// numbers, and links that stay short). None while the handle is too short on screen to tell.
pub(super) fn dragged_coordinate_m(
    start_coordinate_m: f64,
    start_pointer: Pos2,
    pointer: Pos2,
    screen_axis: Vec2,
) -> Option<f64> {
    let length = screen_axis.length();
    if length <= 1.0 {
        return None;
    }
    let along = (pointer - start_pointer).dot(screen_axis) / (length * length);
    let moved_m = f64::from(along * HANDLE_LENGTH_M);
    Some(to_millimetres(start_coordinate_m + moved_m))
}

const AXIS_COLOURS: [palette::Colour; 3] = [palette::AXIS_X, palette::AXIS_Y, palette::AXIS_Z];

/// The handles as solids, drawn over everything so they can always be grabbed.
pub(super) fn add_handles(
    scene: &mut Scene,
    origin: Vec3,
    highlighted: Option<usize>,
    refused: bool,
) {
    for (axis, colour) in AXIS_COLOURS.iter().enumerate() {
        let colour = if refused {
            palette::REFUSED
        } else if highlighted == Some(axis) {
            palette::HIGHLIGHT
        } else {
            *colour
        };
        let tip = origin + Vec3::AXES[axis] * HANDLE_LENGTH_M;
        for solid in [
            Solid::segment(Shape::Cylinder, origin, tip, HANDLE_RADIUS_M, colour),
            Solid::segment(
                Shape::Cone,
                tip,
                tip + Vec3::AXES[axis] * HANDLE_TIP_LENGTH_M,
                HANDLE_TIP_RADIUS_M,
                colour,
            ),
        ] {
            scene
                .solids
                .push(solid.with_layer(Layer::Overlay).with_emissive(0.3));
        }
    }
    scene.solids.push(
        Solid::sphere(origin, HANDLE_ORIGIN_RADIUS_M, palette::COM_OUTLINE)
            .with_layer(Layer::Overlay)
            .with_emissive(1.0),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drag_along_the_handle_moves_the_coordinate_by_handle_lengths() {
        let axis = Vec2::new(40.0, -30.0); // 50 px long on screen
        let start = Pos2::new(100.0, 100.0);
        // Half the handle's screen length along it: half of HANDLE_LENGTH_M, in mm steps.
        let half = dragged_coordinate_m(0.1, start, start + axis * 0.5, axis).unwrap();
        assert!((half - (0.1 + 0.5 * f64::from(HANDLE_LENGTH_M))).abs() < 5e-4);
        assert_eq!((half * 1000.0).round() / 1000.0, half);
        // Across the handle: no movement.
        let across = dragged_coordinate_m(0.1, start, start + Vec2::new(30.0, 40.0), axis);
        assert_eq!(across, Some(0.1));
        // A handle seen end-on cannot be dragged.
        assert_eq!(
            dragged_coordinate_m(0.1, start, start, Vec2::new(0.5, 0.0)),
            None
        );
    }

    #[test]
    fn the_nearest_handle_within_reach_is_grabbed() {
        let handles = HandlesOnScreen {
            origin: Some(Pos2::new(0.0, 0.0)),
            tips: [
                Some(Pos2::new(100.0, 0.0)),
                Some(Pos2::new(0.0, 100.0)),
                None,
            ],
        };
        assert_eq!(handles.at(Pos2::new(60.0, 5.0)), Some(0));
        assert_eq!(handles.at(Pos2::new(4.0, 70.0)), Some(1));
        assert_eq!(handles.at(Pos2::new(60.0, 60.0)), None);
    }
}
