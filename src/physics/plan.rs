//! Planned motions: a case is a planning mode and a profile, sampled into per-instant results.

use std::fmt;
use std::str::FromStr;

use super::error::{ParamError, PhysicsError};
use super::kinematics::{self, Vec3};
use super::params::RobotParams;
use super::profile::{Profile, ProfileError};

/// What moves on a straight line.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum PlanningMode {
    /// The platform (the paper's case 1); the COM follows whatever curve results.
    PlatformLine,
    /// The common centre of mass (the paper's case 2); the platform comes from the solver.
    ComLine,
}

impl PlanningMode {
    pub const ALL: [PlanningMode; 2] = [PlanningMode::PlatformLine, PlanningMode::ComLine];

    pub fn name(self) -> &'static str {
        match self {
            PlanningMode::PlatformLine => "platform-line",
            PlanningMode::ComLine => "com-line",
        }
    }
}

/// `MODE/PROFILE`, e.g. `com-line/bang-bang`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseSpec {
    pub mode: PlanningMode,
    pub profile: Profile,
}

impl CaseSpec {
    /// The paper's comparison: `platform-line/quintic` against `com-line/bang-bang`.
    pub const PAPER: [CaseSpec; 2] = [
        CaseSpec {
            mode: PlanningMode::PlatformLine,
            profile: Profile::Quintic,
        },
        CaseSpec {
            mode: PlanningMode::ComLine,
            profile: Profile::BangBang,
        },
    ];
}

impl fmt::Display for CaseSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.mode.name(), self.profile)
    }
}

/// Why a case name could not be parsed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseParseError {
    #[error("case '{0}' is not MODE/PROFILE (e.g. com-line/bang-bang)")]
    Shape(String),
    #[error("case '{0}': unknown mode (expected platform-line or com-line)")]
    Mode(String),
    #[error("case '{case}': {source}")]
    Profile { case: String, source: ProfileError },
}

impl FromStr for CaseSpec {
    type Err = CaseParseError;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        let (mode, profile) = text
            .split_once('/')
            .ok_or_else(|| CaseParseError::Shape(text.to_string()))?;
        let mode = PlanningMode::ALL
            .into_iter()
            .find(|m| m.name() == mode.trim())
            .ok_or_else(|| CaseParseError::Mode(text.to_string()))?;
        let profile = profile.parse().map_err(|source| CaseParseError::Profile {
            case: text.to_string(),
            source,
        })?;
        Ok(CaseSpec { mode, profile })
    }
}

/// Below a millisecond the accelerations of a robot this size stop being physical numbers.
pub const MIN_DURATION_S: f64 = 1e-3;
pub const MAX_DURATION_S: f64 = 1e4;
/// Two cases of this many samples take about 1.3 GB; more is a typo, not a study.
pub const MAX_SAMPLES: usize = 2_000_000;

/// Where from, where to, how long, how finely.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionRequest {
    pub from_m: Vec3,
    pub to_m: Vec3,
    pub duration_s: f64,
    pub samples: usize,
}

impl MotionRequest {
    /// The paper's example: home to (-0.1, 0.07, -0.11) m in 1 s, 1001 samples.
    pub fn paper() -> Self {
        Self {
            from_m: Vec3::zeros(),
            to_m: Vec3::new(-0.1, 0.07, -0.11),
            duration_s: 1.0,
            samples: 1001,
        }
    }

    pub fn validate(&self, params: &RobotParams) -> Result<(), PhysicsError> {
        params.validate()?;
        if !(MIN_DURATION_S..=MAX_DURATION_S).contains(&self.duration_s) {
            return Err(ParamError {
                field: "duration",
                value: self.duration_s,
                requirement: "must lie in [0.001, 10000] s",
            }
            .into());
        }
        if !(2..=MAX_SAMPLES).contains(&self.samples) {
            return Err(ParamError {
                field: "samples",
                value: self.samples as f64,
                requirement: "must lie in 2..=2000000",
            }
            .into());
        }
        for (which, pose) in [("start", &self.from_m), ("end", &self.to_m)] {
            kinematics::evaluate(&params.geometry, pose)
                .map_err(|source| PhysicsError::Pose { which, source })?;
        }
        Ok(())
    }

    /// t_k = k t_f / (N - 1).
    pub fn time_s(&self, index: usize) -> f64 {
        self.duration_s * index as f64 / (self.samples - 1) as f64
    }
}

/// Everything known about one instant of a case.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Sample {
    pub t_s: f64,
    pub platform_m: Vec3,
    pub platform_velocity_mps: Vec3,
    pub platform_accel_mps2: Vec3,
    pub actuators_m: Vec3,
    pub actuator_speed_mps: Vec3,
    pub actuator_accel_mps2: Vec3,
    pub com_m: Vec3,
    pub com_velocity_mps: Vec3,
    pub com_accel_mps2: Vec3,
    /// F = M s'' (the frame receives -F).
    pub force_n: Vec3,
    /// About O, exerted by the moving links on the frame.
    pub moment_nm: Vec3,
    /// |S(p) - S_target| of the COM solver; zero where the platform is commanded directly.
    pub solver_residual_m: f64,
}
