//! One Orthoglide at one pose, as solids: rails, sliders, parallelogram legs, platform, COM.

use glam::{Mat3, Vec3};

use super::palette::{self, Colour};
use super::{Layer, Scene, Shape, Solid};

/// How a robot is drawn.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum RobotLook {
    /// Opaque and with every joint: the case the picture is about.
    Solid,
    /// Translucent and without joints: a second case, or a start/end pose.
    Ghost,
}

/// A robot's joint positions, already in scene (f32) coordinates.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RobotPose {
    /// The platform tool point P, in metres.
    pub platform: Vec3,
    /// The slider positions rho along the x, y, z axes, in metres.
    pub actuators: Vec3,
    /// The common centre of mass S, in metres.
    pub com: Vec3,
}

const SLIDER_HALF_EXTENTS: Vec3 = Vec3::new(0.034, 0.026, 0.026);
const PARALLELOGRAM_HALF_WIDTH_M: f32 = 0.022;
const BAR_RADIUS_M: f32 = 0.0045;
const CROSSBAR_RADIUS_M: f32 = 0.004;
const JOINT_RADIUS_M: f32 = 0.0068;
pub(super) const PLATFORM_HALF_SIDE_M: f32 = 0.024;
/// The radius of the COM marker's disc, in metres.
pub const COM_RADIUS_M: f32 = 0.017;
pub(crate) const COM_OUTLINE_RADIUS_M: f32 = 0.0215;
const GHOST_ALPHA: u8 = 110;
/// A ghost's parts are thinner than the solid robot's by this factor. Where the two robots
/// stand in the same place (they start and end together), the see-through ghost's bars lay
/// over the solid robot's and tinted them in the baseline's blue, and a newcomer took the solid
/// robot for the blue case. Thinner, the ghost hides inside the solid robot there and shows
/// only where its pose differs, which is what it is drawn for.
const GHOST_THICKNESS: f32 = 0.7;

/// How thick `look`'s parts are against the solid robot's.
pub(super) fn thickness(look: RobotLook) -> f32 {
    match look {
        RobotLook::Solid => 1.0,
        RobotLook::Ghost => GHOST_THICKNESS,
    }
}

fn unit(axis: usize) -> Vec3 {
    Vec3::AXES[axis]
}

/// The direction of a leg's crossbars: fixed per leg, across the leg at home.
fn crossbar_direction(axis: usize) -> Vec3 {
    unit((axis + 1) % 3)
}

/// A part's colour: its own on the solid robot; the case's colour, see-through, on a ghost. In
/// the parts' own greys a ghost beside the solid robot was grey on grey and hard to see, and
/// in its case's colour it matches that case's curves.
pub(super) fn tint(part: Colour, look: RobotLook, accent: Colour) -> Colour {
    match look {
        RobotLook::Solid => part,
        RobotLook::Ghost => accent.with_alpha(GHOST_ALPHA),
    }
}

/// Adds the moving parts of one robot (rails are shared and added once by the builder).
pub fn add_robot(scene: &mut Scene, pose: &RobotPose, accent: Colour, look: RobotLook) {
    let p = pose.platform;
    let scale = thickness(look);
    for axis in 0..3 {
        let b = unit(axis) * pose.actuators[axis];
        scene.solids.push(Solid::cuboid(
            b,
            Mat3::IDENTITY,
            swizzle_half_extents(axis) * scale,
            tint(palette::SLIDER, look, accent),
        ));
        let w = crossbar_direction(axis) * PARALLELOGRAM_HALF_WIDTH_M;
        for side in [-1.0, 1.0] {
            scene.solids.push(Solid::segment(
                Shape::Cylinder,
                b + side * w,
                p + side * w,
                BAR_RADIUS_M * scale,
                tint(palette::LEG, look, accent),
            ));
        }
        for end in [b, p] {
            scene.solids.push(Solid::segment(
                Shape::Cylinder,
                end - w,
                end + w,
                CROSSBAR_RADIUS_M * scale,
                tint(palette::LEG, look, accent),
            ));
            if look == RobotLook::Solid {
                for side in [-1.0, 1.0] {
                    scene.solids.push(Solid::sphere(
                        end + side * w,
                        JOINT_RADIUS_M,
                        palette::JOINT,
                    ));
                }
            }
        }
    }
    scene.solids.push(Solid::cuboid(
        p,
        Mat3::IDENTITY,
        Vec3::splat(PLATFORM_HALF_SIDE_M * scale),
        tint(accent, look, accent),
    ));
    add_com_marker(scene, pose.com, (accent, look));
}

fn swizzle_half_extents(axis: usize) -> Vec3 {
    let e = SLIDER_HALF_EXTENTS;
    match axis {
        0 => e,
        1 => Vec3::new(e.y, e.x, e.z),
        _ => Vec3::new(e.y, e.z, e.x),
    }
}

/// The radius of the translucent robot's COM halo: wider than the solid robot's ball, which
/// is drawn over it.
const COM_HALO_RADIUS_M: f32 = 1.4 * COM_OUTLINE_RADIUS_M;
const COM_HALO_ALPHA: u8 = 160;

/// The COM: a large outlined marker drawn over everything, so it reads from the back of a room;
/// a translucent robot's is a halo in its case's colour. The two robots' COMs stay within a
/// ball's width of each other, and a smaller see-through ball of the translucent robot's own
/// lay hidden inside the solid robot's: a key that said "each robot's COM" showed one ball.
/// Drawn first (the translucent robot is added first), the halo rings the solid ball where
/// they meet and stands beside it where they part.
fn add_com_marker(scene: &mut Scene, com: Vec3, (accent, look): (Colour, RobotLook)) {
    match look {
        RobotLook::Solid => {
            scene.solids.push(
                Solid::sphere(com, COM_OUTLINE_RADIUS_M, palette::COM_OUTLINE)
                    .with_layer(Layer::Overlay)
                    .with_emissive(1.0),
            );
            scene.solids.push(
                Solid::sphere(com, COM_RADIUS_M, palette::COM)
                    .with_layer(Layer::Overlay)
                    .with_emissive(0.45),
            );
        }
        RobotLook::Ghost => {
            scene.solids.push(
                Solid::sphere(com, COM_HALO_RADIUS_M, accent.with_alpha(COM_HALO_ALPHA))
                    .with_layer(Layer::Overlay)
                    .with_emissive(0.35),
            );
            scene.label_keep_clear.push((com, COM_HALO_RADIUS_M));
        }
    }
}

/// Thin lines for a start or end pose: legs and a platform outline, no clutter.
pub fn add_pose_outline(scene: &mut Scene, pose: &RobotPose, colour: Colour) {
    let p = pose.platform;
    for axis in 0..3 {
        scene.line(unit(axis) * pose.actuators[axis], p, colour);
    }
    scene.solids.push(Solid::cuboid(
        p,
        Mat3::IDENTITY,
        Vec3::splat(PLATFORM_HALF_SIDE_M),
        colour.with_alpha(GHOST_ALPHA),
    ));
}
