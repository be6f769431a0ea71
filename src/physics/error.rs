//! Error types of the physics layer: each says what went wrong and where.

use std::fmt;

/// One of the three actuated axes (and the leg that hangs from it).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Axis {
    X,
    Y,
    Z,
}

impl Axis {
    pub const ALL: [Axis; 3] = [Axis::X, Axis::Y, Axis::Z];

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

/// A parameter that is out of its physical range.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{field} = {} is invalid: {requirement}", shown_number(*value))]
pub struct ParamError {
    /// The parameter's name as the user spells it (TOML key or CLI flag).
    pub field: &'static str,
    pub value: f64,
    pub requirement: &'static str,
}

/// Why a kinematic evaluation failed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum KinematicsError {
    #[error(
        "pose ({:.6}, {:.6}, {:.6}) m is out of reach of the {axis} leg: \
         L^2 - {} = {sqrt_arg_m2:.3e} m^2 must be > 0",
        pose_m[0], pose_m[1], pose_m[2], axis.others_squared()
    )]
    Unreachable {
        pose_m: [f64; 3],
        axis: Axis,
        sqrt_arg_m2: f64,
    },
    #[error(
        "pose ({:.6}, {:.6}, {:.6}) m lies beyond the parallel singularity \
         (det of d rho / d p = {jacobian_det:.3e} <= 0): the robot cannot reach it in its working mode",
        pose_m[0], pose_m[1], pose_m[2]
    )]
    ParallelSingularity { pose_m: [f64; 3], jacobian_det: f64 },
    #[error("a coordinate of {values:?} is not a finite number")]
    NotFinite { values: [f64; 3] },
    #[error(
        "actuators ({:.6}, {:.6}, {:.6}) m admit no platform pose in the working mode ({reason})",
        actuators_m[0], actuators_m[1], actuators_m[2]
    )]
    NoAssembly {
        actuators_m: [f64; 3],
        reason: &'static str,
    },
}

/// Why the COM-space solver gave up on one target.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SolveFailure {
    #[error(
        "no reachable pose near the path has this COM (Newton stalled after {iterations} steps at \
         residual {residual_m:.3e} m): the target leaves the reachable set or meets a singularity"
    )]
    NotConverged { iterations: usize, residual_m: f64 },
    #[error("the COM Jacobian is singular (det {determinant:.3e})")]
    SingularJacobian { determinant: f64 },
    #[error("every Newton step leaves the reachable set (COM residual {residual_m:.3e} m)")]
    LeftReachableSet { residual_m: f64 },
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
    pub sample_index: usize,
    pub t_s: f64,
    pub target_com_m: [f64; 3],
    pub reason: SolveFailure,
}

/// Every way a simulation request can fail.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum PhysicsError {
    #[error(transparent)]
    Param(#[from] ParamError),
    #[error(transparent)]
    Profile(#[from] super::profile::ProfileError),
    #[error("{which} pose: {source}")]
    Pose {
        which: &'static str,
        source: KinematicsError,
    },
    #[error("case {case}: {source}")]
    Solve { case: String, source: SolveError },
    #[error("case {case}: sample {sample_index}: {source}")]
    Sample {
        case: String,
        sample_index: usize,
        source: KinematicsError,
    },
}
