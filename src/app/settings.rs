//! What the app shows: the motion and robot (solved) and the view (not solved), both shareable.

use crate::physics::{CaseSpec, MotionRequest, RobotParams, Vec3};
use crate::scene::OrbitCamera;

/// Everything the physics depends on.
#[derive(Debug, Clone, PartialEq)]
pub struct Settings {
    pub from_m: Vec3,
    pub to_m: Vec3,
    pub duration_s: f64,
    /// The baseline first, the balanced case second (the reductions compare them).
    pub cases: [CaseSpec; 2],
    pub params: RobotParams,
}

/// Samples per case: the paper's resolution, and what the live re-solve budget is sized for.
pub const SAMPLES: usize = 1001;

impl Default for Settings {
    fn default() -> Self {
        let paper = MotionRequest::paper();
        Self {
            from_m: paper.from_m,
            to_m: paper.to_m,
            duration_s: paper.duration_s,
            cases: CaseSpec::PAPER,
            params: RobotParams::default(),
        }
    }
}

impl Settings {
    pub fn request(&self) -> MotionRequest {
        MotionRequest {
            from_m: self.from_m,
            to_m: self.to_m,
            duration_s: self.duration_s,
            samples: SAMPLES,
        }
    }
}

/// How it is shown; never changes the physics.
#[derive(Debug, Clone, PartialEq)]
pub struct View {
    pub time_s: f64,
    pub playing: bool,
    pub speed: f64,
    pub looping: bool,
    /// Both cases' robots, the baseline translucent; otherwise only the selected one.
    pub show_both: bool,
    /// Which case's robot is animated when only one is shown.
    pub selected_case: usize,
    pub show_workspace: bool,
    pub presentation: bool,
    pub camera: OrbitCamera,
}

impl Default for View {
    fn default() -> Self {
        Self {
            time_s: 0.5,
            playing: false,
            speed: 1.0,
            looping: true,
            show_both: true,
            selected_case: 1,
            show_workspace: true,
            presentation: false,
            camera: OrbitCamera::default(),
        }
    }
}

pub const MIN_SPEED: f64 = 0.05;
pub const MAX_SPEED: f64 = 8.0;
