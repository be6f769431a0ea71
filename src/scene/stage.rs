//! The stage the robot stands on: its rails, the ground grid, and the outlines of where it can
//! go (the reachable set, the conditioned workspace cube).

use glam::Vec3;

use super::build::{GROUND_Z_M, to_scene};
use super::{Scene, Solid, palette};
use crate::physics::reachable::RadialSurface;
use crate::physics::workspace::WorkspaceBox;

const RAIL_START_M: f32 = 0.08;
const RAIL_END_M: f32 = 0.5;
const RAIL_HALF_WIDTH_M: f32 = 0.009;

/// The three rails the sliders run on, along the axes.
pub(super) fn add_rails(scene: &mut Scene) {
    for axis in 0..3 {
        let dir = Vec3::AXES[axis];
        let mut half = Vec3::splat(RAIL_HALF_WIDTH_M);
        half[axis] = 0.5 * (RAIL_END_M - RAIL_START_M);
        let centre = dir * 0.5 * (RAIL_START_M + RAIL_END_M);
        scene.solids.push(Solid::cuboid(
            centre,
            glam::Mat3::IDENTITY,
            half,
            palette::RAIL,
        ));
    }
}

/// The ground grid under the robot, every other line darker.
pub(super) fn add_grid(scene: &mut Scene) {
    let (min_m, max_m, step_m) = (-0.35f32, 0.6f32, 0.05f32);
    let count = ((max_m - min_m) / step_m).round() as i32;
    for k in 0..=count {
        let at_m = min_m + k as f32 * step_m;
        let colour = if k % 2 == 1 {
            palette::GRID_MAJOR
        } else {
            palette::GRID
        };
        scene.line(
            Vec3::new(at_m, min_m, GROUND_Z_M),
            Vec3::new(at_m, max_m, GROUND_Z_M),
            colour,
        );
        scene.line(
            Vec3::new(min_m, at_m, GROUND_Z_M),
            Vec3::new(max_m, at_m, GROUND_Z_M),
            colour,
        );
    }
}

/// The reachable set's boundary as rings and meridians, labelled at its top.
pub(super) fn add_reachable(scene: &mut Scene, surface: &RadialSurface) {
    for [from, to] in surface.edges() {
        scene.line(to_scene(&from), to_scene(&to), palette::REACHABLE);
    }
    let top = to_scene(&surface.point(0, 0));
    scene.context_label(
        top + Vec3::new(0.0, 0.0, 0.015),
        "reachable set",
        palette::REACHABLE_TEXT,
    );
}

/// The conditioned workspace cube's twelve edges, labelled at a corner.
pub(super) fn add_workspace(scene: &mut Scene, workspace: &WorkspaceBox) {
    let (lo, hi) = (to_scene(&workspace.min_m), to_scene(&workspace.max_m));
    let corner = |i: usize| {
        Vec3::new(
            if i & 1 == 0 { lo.x } else { hi.x },
            if i & 2 == 0 { lo.y } else { hi.y },
            if i & 4 == 0 { lo.z } else { hi.z },
        )
    };
    for i in 0..8usize {
        for bit in [1usize, 2, 4] {
            if i & bit == 0 {
                scene.line(corner(i), corner(i | bit), palette::WORKSPACE);
            }
        }
    }
    scene.context_label(
        Vec3::new(hi.x, lo.y, hi.z),
        "workspace",
        palette::WORKSPACE_TEXT,
    );
}
