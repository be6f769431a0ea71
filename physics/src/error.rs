//! Error types of the physics layer: each says what went wrong and where.

use std::fmt;

use super::param_table::{self, ParamId, ParamSpec};
use super::plan::CaseSpec;

/// One of the three actuated axes (and the leg that hangs from it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    /// The x axis, with the slider that runs along it and that slider's leg.
    X,
    /// The y axis, with its slider and leg.
    Y,
    /// The z axis (up in every picture), with its slider and leg.
    Z,
}

impl Axis {
    /// The three axes in x, y, z order, the order of every per-axis array.
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

    /// This axis's position in a per-axis array or vector: 0, 1 or 2.
    pub fn index(self) -> usize {
        match self {
            Axis::X => 0,
            Axis::Y => 1,
            Axis::Z => 2,
        }
    }

    /// The sum of squares under eq. (1)-(3)'s square root for this leg.
    pub fn others_squared(self) -> &'static str {
        match self {
            Axis::X => "y^2 - z^2",
            Axis::Y => "x^2 - z^2",
            Axis::Z => "x^2 - y^2",
        }
    }

    /// The axis's lower-case letter, as messages and labels show it.
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
            Axis::Z => "z",
        }
    }
}

impl fmt::Display for Axis {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// A number as a message shows it: plain where that is short, scientific otherwise.
pub fn shown_number(value: f64) -> String {
    if value == 0.0 || (1e-4..1e9).contains(&value.abs()) || !value.is_finite() {
        value.to_string()
    } else {
        format!("{value:e}")
    }
}

/// A parameter that is out of its physical range. Its Display uses the neutral label; a front
/// end words it in its own terms through `spec()` (TOML key, flag or field).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{} = {} is invalid: {}", self.spec().label, shown_number(*value), self.spec().requirement())]
pub struct ParamError {
    /// Which parameter was refused.
    pub id: ParamId,
    /// The refused value, in the parameter's own unit.
    pub value: f64,
}

impl ParamError {
    /// The declaration of the parameter at fault.
    pub fn spec(&self) -> &'static ParamSpec {
        param_table::spec(self.id)
    }
}

/// Why a kinematic evaluation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KinematicsError {
    /// A leg cannot reach the pose: its square-root argument in eq. (1)-(3) is not positive.
    #[error(
        "pose ({:.6}, {:.6}, {:.6}) m is out of reach of the {axis} leg: \
         L^2 - {} = {sqrt_arg_m2:.3e} m^2 must be > 0",
        pose_m[0], pose_m[1], pose_m[2], axis.others_squared()
    )]
    Unreachable {
        /// The platform pose p that was asked for, in metres.
        pose_m: [f64; 3],
        /// The first leg found out of reach.
        axis: Axis,
        /// That leg's L^2 - p_j^2 - p_k^2, in square metres: zero or negative.
        sqrt_arg_m2: f64,
    },
    /// The pose is reachable but on the far side of det J = 0, outside the working assembly mode.
    #[error(
        "pose ({:.6}, {:.6}, {:.6}) m lies beyond the parallel singularity \
         (det of d rho / d p = {jacobian_det:.3e} <= 0): the robot cannot reach it in its working mode",
        pose_m[0], pose_m[1], pose_m[2]
    )]
    ParallelSingularity {
        /// The platform pose p that was asked for, in metres.
        pose_m: [f64; 3],
        /// det J there, with J = d rho / d p: zero or negative.
        jacobian_det: f64,
    },
    /// A pose or slider coordinate is NaN or infinite.
    #[error("a coordinate of {values:?} is not a finite number")]
    NotFinite {
        /// The three coordinates as given, in metres; at least one is not finite.
        values: [f64; 3],
    },
    /// The forward kinematics found no platform pose in the working mode for these sliders.
    #[error(
        "actuators ({:.6}, {:.6}, {:.6}) m admit no platform pose in the working mode ({reason})",
        actuators_m[0], actuators_m[1], actuators_m[2]
    )]
    NoAssembly {
        /// The slider positions rho that were given, in metres.
        actuators_m: [f64; 3],
        /// Which step of the closed-form solution failed, in words.
        reason: &'static str,
    },
}

/// Why the COM-space solver gave up on one target.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveFailure {
    /// Newton's method stopped descending, or ran out of iterations, above the tolerance.
    #[error(
        "no reachable pose near the path has this COM (Newton stalled after {iterations} steps at \
         residual {residual_m:.3e} m): the target leaves the reachable set or meets a singularity"
    )]
    NotConverged {
        /// The Newton steps taken before it gave up.
        iterations: usize,
        /// The COM residual |S(p) - S_target| it was left with, in metres.
        residual_m: f64,
    },
    /// dS/dp cannot be inverted at the current pose (|det| at most 1e-14, or NaN).
    #[error("the COM Jacobian is singular (det {determinant:.3e})")]
    SingularJacobian {
        /// det dS/dp at that pose (dimensionless).
        determinant: f64,
    },
    /// Every halving of a Newton step leaves the working-mode reachable set, or the guess does.
    #[error("every Newton step leaves the reachable set (COM residual {residual_m:.3e} m)")]
    LeftReachableSet {
        /// The COM residual at the last reachable pose, in metres; infinite if the guess was not.
        residual_m: f64,
    },
    /// The target COM has a NaN or infinite coordinate.
    #[error("the target COM is not a finite point")]
    NotFinite,
}

/// A failed sample of a planned motion: which sample, when, and why.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "sample {sample_index} (t = {t_s:.6} s, target COM ({:.6}, {:.6}, {:.6}) m): {reason}",
    target_com_m[0], target_com_m[1], target_com_m[2]
)]
pub struct SolveError {
    /// The index of the failed sample, counting from 0.
    pub sample_index: usize,
    /// The sample's time from the start of the motion, in seconds.
    pub t_s: f64,
    /// The COM the sample commanded, in metres.
    pub target_com_m: [f64; 3],
    /// Why the solver gave up on it.
    pub reason: SolveFailure,
}

/// Which end of a motion a pose error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Endpoint {
    /// The start pose P_0.
    Start,
    /// The end pose P_f.
    End,
}

impl fmt::Display for Endpoint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(match self {
            Endpoint::Start => "start",
            Endpoint::End => "end",
        })
    }
}

/// Every way a simulation request can fail.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PhysicsError {
    /// A robot or motion parameter is out of its range.
    #[error(transparent)]
    Param(#[from] ParamError),
    /// The profile is unknown or its parameter is refused.
    #[error(transparent)]
    Profile(#[from] super::profile::ProfileError),
    /// The start or end pose is out of reach in the working mode.
    #[error("{which} pose: {source}")]
    Pose {
        /// Which end of the motion.
        which: Endpoint,
        /// Why the kinematics refused that pose.
        source: KinematicsError,
    },
    /// The COM-space solver failed on a sample of a com-line case.
    #[error("case {case}: {source}")]
    Solve {
        /// The case (written `MODE/PROFILE`).
        case: CaseSpec,
        /// Which sample failed, and why.
        source: SolveError,
    },
    /// A plan made for a robot of another geometry: a plan may get the masses wrong, not the
    /// legs, or the platform would not follow it.
    #[error(
        "the planner's geometry (leg length, slider offset, assembly mode) differs from the robot's; \
         a plan may differ in its masses only"
    )]
    PlanGeometry,
    /// A platform-line sample's pose leaves the reachable set between the two end poses.
    #[error("case {case}: sample {sample_index}: {source}")]
    Sample {
        /// The case (written `MODE/PROFILE`).
        case: CaseSpec,
        /// The index of the refused sample, counting from 0.
        sample_index: usize,
        /// Why the kinematics refused that sample's pose.
        source: KinematicsError,
    },
}
