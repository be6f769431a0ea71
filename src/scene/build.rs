//! Builds a scene from solved cases: robots at a time, paths, ghosts, grid, workspace (the
//! axes are drawn over the picture, in a corner: `ui::axes`).

use std::sync::Arc;

use glam::Vec3;

use super::arrows;
use super::palette::{self, Colour};
use super::payload;
pub use super::robot::RobotLook;
use super::robot::{self, RobotPose};
use super::stage::{add_grid, add_rails, add_reachable, add_workspace};
use super::{Layer, Scene, Shape, Solid};
use crate::physics::reachable::RadialSurface;
use crate::physics::workspace::WorkspaceBox;
use crate::physics::{ComModel, Comparison, RobotParams, Sample, kinematics};

/// One solved case as the scene sees it.
#[derive(Debug, Clone, Copy)]
pub struct CaseView<'a> {
    /// The case in words, `COM line · bang-bang`, as the key writes it.
    pub name: &'a str,
    /// Its solved samples, in time order.
    pub samples: &'a [Sample],
    /// The colour of its paths, its legend rows and its robot's accent.
    pub colour: Colour,
}

/// What to draw and when.
#[derive(Debug, Clone, PartialEq)]
pub struct SceneOptions {
    /// The instant the robots are shown at, in seconds from the start of the motion.
    pub time_s: f64,
    /// Which cases get a robot, and how it looks.
    pub robots: Vec<(usize, RobotLook)>,
    /// The workspace box to outline, if any.
    pub workspace: Option<WorkspaceBox>,
    /// The exact reachable set to draw as a wire surface, if any (shared: it is computed once
    /// per geometry and drawn every frame).
    pub reachable: Option<Arc<RadialSurface>>,
    /// Whether to draw each case's platform and COM paths.
    pub show_paths: bool,
    /// Whether to outline and label the first case's start and end poses.
    pub show_endpoints: bool,
    /// Whether to draw the ground grid.
    pub show_grid: bool,
    /// Whether to draw each robot's shaking force as an arrow at its COM.
    pub show_force_arrows: bool,
    /// Straight pieces per path at most: `PATH_SEGMENTS` for a still picture; a frame that must
    /// be cheap (each piece is a cylinder, twice with its see-through twin) asks for fewer.
    pub path_segments: usize,
}

impl SceneOptions {
    /// The last case solid and every other as a ghost: with the paper's pair, the balanced
    /// motion in front and the baseline behind it.
    pub fn for_cases(case_count: usize, time_s: f64) -> Self {
        let robots = (0..case_count)
            .map(|i| {
                let look = if i + 1 == case_count {
                    RobotLook::Solid
                } else {
                    RobotLook::Ghost
                };
                (i, look)
            })
            .collect();
        Self {
            time_s,
            robots,
            workspace: None,
            reachable: None,
            show_paths: true,
            show_endpoints: true,
            show_grid: true,
            show_force_arrows: true,
            path_segments: PATH_SEGMENTS,
        }
    }
}

/// The height of the ground grid and of the COM's shadow, in metres (below the robot at home).
pub const GROUND_Z_M: f32 = -0.26;
const PATH_RADIUS_M: f32 = 0.0032;
const BEAD_RADIUS_M: f32 = 0.0042;
/// Straight pieces per path in a still picture.
pub const PATH_SEGMENTS: usize = 160;
const COM_BEADS: usize = 21;

pub(crate) fn to_scene(v: &nalgebra::Vector3<f64>) -> Vec3 {
    Vec3::new(v.x as f32, v.y as f32, v.z as f32)
}

/// Where time t falls among evenly spaced samples: the sample before, the one after, and the
/// fraction of the way between them (clamped to the motion).
pub(crate) fn locate(samples: &[Sample], time_s: f64) -> Option<(usize, usize, f64)> {
    let (first, last) = (samples.first()?, samples.last()?);
    let span = last.t_s - first.t_s;
    let position = if span > 0.0 {
        ((time_s - first.t_s) / span).clamp(0.0, 1.0) * (samples.len() - 1) as f64
    } else {
        0.0
    };
    let index = (position.floor() as usize).min(samples.len() - 1);
    Some((
        index,
        (index + 1).min(samples.len() - 1),
        position - index as f64,
    ))
}

/// The robot at time t: the platform interpolated between samples, the rest recomputed from it
/// so the legs keep length L exactly.
pub fn pose_at(params: &RobotParams, samples: &[Sample], time_s: f64) -> Option<RobotPose> {
    let (index, next, fraction) = locate(samples, time_s)?;
    let platform = samples[index]
        .platform_m
        .lerp(&samples[next].platform_m, fraction);
    let nearest = if fraction < 0.5 {
        &samples[index]
    } else {
        &samples[next]
    };
    let (actuators, com) = match kinematics::inverse_kinematics(&params.geometry, &platform) {
        Ok(actuators) => (
            actuators,
            ComModel::new(params).com_of_state(&actuators, &platform),
        ),
        Err(_) => (nearest.actuators_m, nearest.com_m),
    };
    Some(RobotPose {
        platform: to_scene(&platform),
        actuators: to_scene(&actuators),
        com: to_scene(&com),
    })
}

/// Alpha of the see-through copy of the paths, drawn over the robot where it hides them.
const XRAY_ALPHA: u8 = 90;

/// `thickness` widens the earlier cases' paths, so that a later case drawn on top of a nearly
/// identical path leaves a rim of the earlier colour visible.
fn add_paths(scene: &mut Scene, case: &CaseView, thickness: f32, segments: usize) {
    let samples = case.samples;
    let (path_radius, bead_radius) = (PATH_RADIUS_M * thickness, BEAD_RADIUS_M * thickness);
    if samples.len() < 2 {
        return;
    }
    let mut path = Vec::new();
    let stride = samples.len().div_ceil(segments.max(1)).max(1);
    let mut previous = to_scene(&samples[0].platform_m);
    for sample in samples.iter().step_by(stride).skip(1).chain(samples.last()) {
        let point = to_scene(&sample.platform_m);
        if point.distance(previous) > 1e-5 {
            path.push(Solid::segment(
                Shape::Cylinder,
                previous,
                point,
                path_radius,
                case.colour,
            ));
        }
        previous = point;
    }
    // Beads evenly spaced in time: their spacing shows the COM's speed profile.
    for k in 0..COM_BEADS {
        let index = k * (samples.len() - 1) / (COM_BEADS - 1);
        path.push(Solid::sphere(
            to_scene(&samples[index].com_m),
            bead_radius,
            case.colour,
        ));
    }
    let xray: Vec<Solid> = path
        .iter()
        .map(|solid| {
            let mut ghost = *solid;
            ghost.colour = solid.colour.with_alpha(XRAY_ALPHA);
            ghost.with_layer(Layer::Overlay).with_emissive(0.5)
        })
        .collect();
    scene.solids.extend(path);
    scene.solids.extend(xray);
}

/// What reads the solid robot's COM: its label, a space kept clear of other labels around its
/// marker, and the depth cue.
fn add_com_cues(scene: &mut Scene, com: Vec3) {
    add_com_depth_cue(scene, com);
    scene
        .label_keep_clear
        .push((com, robot::COM_OUTLINE_RADIUS_M));
    scene.label(
        com + Vec3::new(0.0, 0.0, 0.035),
        "COM",
        palette::COM_OUTLINE,
    );
}

fn add_com_depth_cue(scene: &mut Scene, com: Vec3) {
    let ground = Vec3::new(com.x, com.y, GROUND_Z_M);
    scene.solids.push(Solid::segment(
        Shape::Cylinder,
        ground,
        ground + Vec3::Z * 0.0008,
        0.024,
        palette::SHADOW,
    ));
    // A dashed drop line: dashes of 1 cm.
    let height = com.z - GROUND_Z_M;
    let dashes = (height / 0.02).floor().max(0.0) as usize;
    for k in 0..dashes {
        let z0 = GROUND_Z_M + k as f32 * 0.02;
        scene.line(
            Vec3::new(com.x, com.y, z0),
            Vec3::new(com.x, com.y, z0 + 0.01),
            palette::COM_OUTLINE,
        );
    }
}

/// The whole frame for the given cases.
pub fn build_scene(params: &RobotParams, cases: &[CaseView], options: &SceneOptions) -> Scene {
    let mut scene = Scene {
        background: palette::BACKGROUND,
        ..Scene::default()
    };
    if options.show_grid {
        add_grid(&mut scene);
    }
    add_rails(&mut scene);
    if let Some(workspace) = &options.workspace {
        add_workspace(&mut scene, workspace);
    }
    if let Some(surface) = &options.reachable {
        add_reachable(&mut scene, surface);
    }
    if options.show_endpoints
        && let Some(case) = cases.first()
    {
        for (time, text) in [(f64::NEG_INFINITY, "start"), (f64::INFINITY, "end")] {
            if let Some(pose) = pose_at(params, case.samples, time) {
                robot::add_pose_outline(&mut scene, &pose, palette::SLIDER);
                scene.label(
                    pose.platform + Vec3::new(0.0, 0.0, -0.05),
                    text,
                    palette::TEXT,
                );
            }
        }
    }
    if options.show_paths {
        let last = cases.len().saturating_sub(1).max(1) as f32;
        for (index, case) in cases.iter().enumerate() {
            add_paths(
                &mut scene,
                case,
                1.0 + 0.7 * (1.0 - index as f32 / last),
                options.path_segments,
            );
        }
    }
    let arrow_scale = options
        .show_force_arrows
        .then(|| arrows::scale_for(cases, &options.robots))
        .flatten();
    for &(index, look) in &options.robots {
        let Some(case) = cases.get(index) else {
            continue;
        };
        if let Some(pose) = pose_at(params, case.samples, options.time_s) {
            robot::add_robot(&mut scene, &pose, case.colour, look);
            payload::add(
                &mut scene,
                pose.platform,
                (case.colour, look),
                params.masses.payload_kg,
            );
            if look == RobotLook::Solid {
                add_com_cues(&mut scene, pose.com);
            }
            if let (Some(scale), Some(force)) =
                (arrow_scale, arrows::force_at(case.samples, options.time_s))
            {
                arrows::add(&mut scene, pose.com, force, scale, (case.colour, look));
            }
        }
    }
    scene.legend = legend_rows(cases, options, arrow_scale, params.masses.payload_kg);
    scene.force_arrow_scale = arrow_scale;
    scene
}

/// Each case of `comparison` as a frame draws it, coloured by the palette in order.
fn case_views(comparison: &Comparison) -> Vec<CaseView<'_>> {
    comparison
        .cases
        .iter()
        .enumerate()
        .map(|(index, case)| CaseView {
            name: &case.title,
            samples: &case.samples,
            colour: palette::case_colour(index),
        })
        .collect()
}

/// A frame of a comparison with the given options, the cases coloured by the palette in order.
pub fn comparison_scene_with(
    params: &RobotParams,
    comparison: &Comparison,
    options: &SceneOptions,
) -> Scene {
    build_scene(params, &case_views(comparison), options)
}

/// The usual frame of a comparison: every case's paths, the last case's robot solid and the
/// others as ghosts.
pub fn comparison_scene(
    params: &RobotParams,
    comparison: &Comparison,
    time_s: f64,
    workspace: Option<WorkspaceBox>,
) -> Scene {
    let options = SceneOptions {
        workspace,
        ..SceneOptions::for_cases(comparison.cases.len(), time_s)
    };
    comparison_scene_with(params, comparison, &options)
}

mod legend;
#[cfg(test)]
mod tests;

pub use legend::comparison_legend;
use legend::legend_rows;
