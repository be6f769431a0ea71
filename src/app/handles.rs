//! The target handles: three axis arrows at the target pose, where they are on screen, which
//! one the pointer grabs, and the coordinate a drag along one asks for.

use egui::{Pos2, Rect, Vec2};
use glam::Vec3;

use super::settings::to_millimetres;
use crate::scene::{Label, Layer, OrbitCamera, Scene, Shape, Solid, palette};

/// A world point's place on screen, inside `rect`.
fn project(camera: &OrbitCamera, rect: Rect, world: Vec3) -> Option<Pos2> {
    camera
        .project(world, rect.width(), rect.height())
        .map(|[x, y]| rect.min + Vec2::new(x, y))
}

/// How close a mouse pointer must come to a handle to grab it.
pub(super) const GRAB_DISTANCE_PT: f32 = 12.0;
/// How close a finger must come: a fingertip covers about 44 pt (Apple's and Material's
/// least touch target), and on a phone a handle's shaft is 3 px wide and 25-34 px long.
pub(super) const TOUCH_GRAB_DISTANCE_PT: f32 = 22.0;
/// Length of a target handle, where that is at least `MIN_HANDLE_PT` on screen.
pub(super) const HANDLE_LENGTH_M: f32 = 0.08;
/// The least screen length of the longest handle: on a phone 0.08 m came to 25-34 pt, under
/// a fingertip's 44, and the arrows hid under the COM ball and the platform.
const MIN_HANDLE_PT: f32 = 40.0;
/// How far the handles grow to keep `MIN_HANDLE_PT`: past it the robot is too small to drag
/// anything on, and the arrows would dwarf it.
const MAX_HANDLE_SCALE: f32 = 3.0;
const HANDLE_RADIUS_M: f32 = 0.0035;
/// The arrow heads: long and wide enough to read as arrows at the default zoom.
const HANDLE_TIP_LENGTH_M: f32 = 0.022;
const HANDLE_TIP_RADIUS_M: f32 = 0.009;
const HANDLE_ORIGIN_RADIUS_M: f32 = 0.008;
/// Between a handle's tip and its letter's anchor.
const HANDLE_NAME_GAP_M: f32 = 0.012;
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
    /// Where handles `length_m` long at `target_m` are on screen.
    pub(super) fn project(camera: &OrbitCamera, rect: Rect, target_m: Vec3, length_m: f32) -> Self {
        Self {
            origin: project(camera, rect, target_m),
            tips: std::array::from_fn(|axis| {
                project(camera, rect, target_m + Vec3::AXES[axis] * length_m)
            }),
        }
    }

    /// The longest handle's screen length, in points (zero where none is on screen).
    fn longest_pt(&self) -> f32 {
        (0..3)
            .filter_map(|axis| self.screen_axis(axis))
            .map(Vec2::length)
            .fold(0.0, f32::max)
    }

    /// The handle nearest a point, if the point is within `reach_pt` of it.
    pub(super) fn at(&self, point: Pos2, reach_pt: f32) -> Option<usize> {
        let origin = self.origin?;
        (0..3)
            .filter_map(|axis| {
                self.tips[axis].map(|tip| (axis, distance_to_segment(point, origin, tip)))
            })
            .filter(|(_, distance)| *distance < reach_pt)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(axis, _)| axis)
    }

    /// The screen direction and length of a handle, origin to tip.
    pub(super) fn screen_axis(&self, axis: usize) -> Option<Vec2> {
        Some(self.tips[axis]? - self.origin?)
    }
}

/// How long the handles at `target_m` are in the world: `HANDLE_LENGTH_M`, or as much more
/// (up to `MAX_HANDLE_SCALE` times) as keeps the longest one `MIN_HANDLE_PT` on screen, as a
/// 3D editor's gizmo keeps its size when the view zooms out.
pub(super) fn handle_length_m(camera: &OrbitCamera, rect: Rect, target_m: Vec3) -> f32 {
    let longest_pt = HandlesOnScreen::project(camera, rect, target_m, HANDLE_LENGTH_M).longest_pt();
    if longest_pt <= 0.0 {
        return HANDLE_LENGTH_M;
    }
    HANDLE_LENGTH_M * (MIN_HANDLE_PT / longest_pt).clamp(1.0, MAX_HANDLE_SCALE)
}

/// The coordinate a handle drag asks for: the pointer's travel along the handle's screen
/// direction, in handle lengths (`length_m` each), added to where the drag started, in
/// millimetre steps (readable numbers, and links that stay short). None while the handle is
/// too short on screen to tell.
pub(super) fn dragged_coordinate_m(
    start_coordinate_m: f64,
    start_pointer: Pos2,
    pointer: Pos2,
    screen_axis: Vec2,
    length_m: f32,
) -> Option<f64> {
    let length = screen_axis.length();
    if length <= 1.0 {
        return None;
    }
    let along = (pointer - start_pointer).dot(screen_axis) / (length * length);
    let moved_m = f64::from(along * length_m);
    Some(to_millimetres(start_coordinate_m + moved_m))
}

const AXIS_COLOURS: [palette::Colour; 3] = [palette::AXIS_X, palette::AXIS_Y, palette::AXIS_Z];

/// The handles' letters, as the corner triad names its axes: without them a newcomer took the
/// blue (z) handle at "end" for the baseline case's blue force arrow.
const HANDLE_NAMES: [&str; 3] = ["+x", "+y", "+z"];

/// The handles, `length_m` long, as solids drawn over everything so they can always be
/// grabbed, their thickness growing with their length, each named beyond its tip.
pub(super) fn add_handles(
    scene: &mut Scene,
    origin: Vec3,
    length_m: f32,
    highlighted: Option<usize>,
    refused: bool,
) {
    let scale = length_m / HANDLE_LENGTH_M;
    for (axis, colour) in AXIS_COLOURS.iter().enumerate() {
        let colour = if refused {
            palette::REFUSED
        } else if highlighted == Some(axis) {
            palette::HIGHLIGHT
        } else {
            *colour
        };
        let tip = origin + Vec3::AXES[axis] * length_m;
        for solid in [
            Solid::segment(
                Shape::Cylinder,
                origin,
                tip,
                HANDLE_RADIUS_M * scale,
                colour,
            ),
            Solid::segment(
                Shape::Cone,
                tip,
                tip + Vec3::AXES[axis] * HANDLE_TIP_LENGTH_M * scale,
                HANDLE_TIP_RADIUS_M * scale,
                colour,
            ),
        ] {
            scene
                .solids
                .push(solid.with_layer(Layer::Overlay).with_emissive(0.3));
        }
        // Past the cone, so the letter sits off the arrow; it gives way to the motion's labels.
        let beyond_m = (HANDLE_TIP_LENGTH_M + HANDLE_NAME_GAP_M) * scale;
        // Red while refused, as the arrow is; under the pointer the arrow's yellow would not
        // read as text, so the name keeps its axis's colour.
        let text_colour = if refused {
            palette::REFUSED
        } else {
            palette::AXIS_TEXTS[axis]
        };
        scene.labels.push(Label {
            anchor: tip + Vec3::AXES[axis] * beyond_m,
            text: HANDLE_NAMES[axis].into(),
            colour: text_colour,
            context: true,
        });
    }
    scene.solids.push(
        Solid::sphere(origin, HANDLE_ORIGIN_RADIUS_M * scale, palette::COM_OUTLINE)
            .with_layer(Layer::Overlay)
            .with_emissive(1.0),
    );
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_handle_is_named_past_its_arrow_head_on_its_own_axis() {
        let mut scene = Scene::default();
        let origin = Vec3::new(-0.1, 0.07, -0.11);
        // Grown to twice the length, as on a phone.
        let length_m = 2.0 * HANDLE_LENGTH_M;
        add_handles(&mut scene, origin, length_m, None, false);
        for (axis, name) in ["+x", "+y", "+z"].into_iter().enumerate() {
            let label = scene
                .labels
                .iter()
                .find(|label| label.text == name)
                .unwrap_or_else(|| panic!("no {name} label"));
            let offset = label.anchor - origin;
            let along = offset.dot(Vec3::AXES[axis]);
            // On the handle's axis, beyond the shaft and its head, both grown with the handle.
            assert!(
                (offset - Vec3::AXES[axis] * along).length() < 1e-6,
                "{offset}"
            );
            assert!(along > length_m + 2.0 * HANDLE_TIP_LENGTH_M, "{along}");
            assert_eq!(label.colour, palette::AXIS_TEXTS[axis]);
            // It gives way to the motion's own labels ("end", "COM").
            assert!(label.context);
        }
    }

    #[test]
    fn a_drag_along_the_handle_moves_the_coordinate_by_handle_lengths() {
        let axis = Vec2::new(40.0, -30.0); // 50 px long on screen
        let start = Pos2::new(100.0, 100.0);
        // Half the handle's screen length along it: half of HANDLE_LENGTH_M, in mm steps.
        let half =
            dragged_coordinate_m(0.1, start, start + axis * 0.5, axis, HANDLE_LENGTH_M).unwrap();
        assert!((half - (0.1 + 0.5 * f64::from(HANDLE_LENGTH_M))).abs() < 5e-4);
        // A handle grown twice as long moves the target twice as far for the same travel
        // along it: its tip follows the pointer.
        let grown = dragged_coordinate_m(0.1, start, start + axis * 0.5, axis, 0.16).unwrap();
        assert!((grown - (0.1 + 0.5 * 0.16)).abs() < 5e-4);
        assert_eq!((half * 1000.0).round() / 1000.0, half);
        // Across the handle: no movement.
        let across = dragged_coordinate_m(
            0.1,
            start,
            start + Vec2::new(30.0, 40.0),
            axis,
            HANDLE_LENGTH_M,
        );
        assert_eq!(across, Some(0.1));
        // A handle seen end-on cannot be dragged.
        assert_eq!(
            dragged_coordinate_m(0.1, start, start, Vec2::new(0.5, 0.0), HANDLE_LENGTH_M),
            None
        );
    }

    #[test]
    fn handles_keep_a_fingers_length_on_screen_as_the_view_zooms_out() {
        let target = Vec3::new(0.0, 0.0, 0.0);
        let camera = |distance_m: f32| OrbitCamera {
            target,
            distance_m,
            ..OrbitCamera::default()
        };
        let rect = Rect::from_min_size(Pos2::ZERO, Vec2::new(390.0, 360.0));
        // The longest arrow's screen length, straight from the camera's projection.
        let longest_pt = |camera: &OrbitCamera, length_m: f32| {
            let origin = camera.project(target, 390.0, 360.0).unwrap();
            (0..3)
                .map(|axis| {
                    let tip = camera
                        .project(target + Vec3::AXES[axis] * length_m, 390.0, 360.0)
                        .unwrap();
                    Vec2::new(tip[0] - origin[0], tip[1] - origin[1]).length()
                })
                .fold(0.0, f32::max)
        };
        // Close up the handles are long enough as they are.
        let near = camera(0.3);
        assert!(longest_pt(&near, HANDLE_LENGTH_M) > MIN_HANDLE_PT);
        assert_eq!(handle_length_m(&near, rect, target), HANDLE_LENGTH_M);
        // Far off they grow until the longest is 40 pt again.
        let far = camera(1.5);
        assert!(longest_pt(&far, HANDLE_LENGTH_M) < 0.9 * MIN_HANDLE_PT);
        let grown = handle_length_m(&far, rect, target);
        assert!((longest_pt(&far, grown) - MIN_HANDLE_PT).abs() < 1.0);
        // No further than three times: a robot that small is zoomed out of use.
        assert_eq!(
            handle_length_m(&camera(19.0), rect, target),
            3.0 * HANDLE_LENGTH_M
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
        let mouse = GRAB_DISTANCE_PT;
        assert_eq!(handles.at(Pos2::new(60.0, 5.0), mouse), Some(0));
        assert_eq!(handles.at(Pos2::new(4.0, 70.0), mouse), Some(1));
        assert_eq!(handles.at(Pos2::new(60.0, 60.0), mouse), None);
        // A finger 18 pt beside the x shaft (its pad's middle, 44 pt across) grabs it; a
        // mouse pointer there orbits.
        let beside = Pos2::new(60.0, 18.0);
        assert_eq!(handles.at(beside, mouse), None);
        assert_eq!(handles.at(beside, TOUCH_GRAB_DISTANCE_PT), Some(0));
        // Between two shafts a finger takes the nearer one.
        assert_eq!(
            handles.at(Pos2::new(15.0, 10.0), TOUCH_GRAB_DISTANCE_PT),
            Some(0)
        );
    }
}
