//! Planned motions: a case is a planning mode and a profile, sampled into per-instant results.

use std::fmt;
use std::str::FromStr;

use super::error::{Endpoint, PhysicsError};
use super::kinematics::{self, Vec3};
use super::param_table::{DURATION, SAMPLES};
use super::params::{self, RobotParams};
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
    /// Both modes, the paper's baseline (platform-line) first.
    pub const ALL: [PlanningMode; 2] = [PlanningMode::PlatformLine, PlanningMode::ComLine];

    /// The mode's name in case names and on the command line, e.g. `com-line`.
    pub fn name(self) -> &'static str {
        match self {
            PlanningMode::PlatformLine => "platform-line",
            PlanningMode::ComLine => "com-line",
        }
    }

    /// The mode as a screen or a slide writes it, e.g. `COM line`: words, where
    /// [`name`](Self::name) is what a command line and a link take.
    pub fn title(self) -> &'static str {
        match self {
            PlanningMode::PlatformLine => "platform line",
            PlanningMode::ComLine => "COM line",
        }
    }
}

/// `MODE/PROFILE`, e.g. `com-line/bang-bang`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CaseSpec {
    /// What moves on a straight line.
    pub mode: PlanningMode,
    /// The timing law s(tau) along that line.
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

    /// The paper's profile on the baseline's line, `platform-line/bang-bang`: the case that
    /// tells the profile's share of the paper's reduction from the COM line's.
    pub const PLATFORM_BANG_BANG: CaseSpec = CaseSpec {
        mode: PlanningMode::PlatformLine,
        profile: Profile::BangBang,
    };
}

impl CaseSpec {
    /// The case as a screen or a slide writes it, e.g. `COM line · bang-bang`; its
    /// [`Display`](fmt::Display) form `com-line/bang-bang` stays what links and the command
    /// line take.
    pub fn title(&self) -> String {
        format!("{} · {}", self.mode.title(), self.profile.title())
    }
}

impl fmt::Display for CaseSpec {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{}/{}", self.mode.name(), self.profile)
    }
}

/// Why a case name could not be parsed.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseParseError {
    /// The text has no `/` between mode and profile; holds the text.
    #[error("case '{0}' is not MODE/PROFILE (e.g. com-line/bang-bang)")]
    Shape(String),
    /// The part before the `/` is not a known mode; holds the whole case text.
    #[error("case '{0}': unknown mode (expected platform-line or com-line)")]
    Mode(String),
    /// The part after the `/` is not a valid profile.
    #[error("case '{case}': {source}")]
    Profile {
        /// The whole case text.
        case: String,
        /// Why the profile was refused.
        source: ProfileError,
    },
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

/// Where from, where to, how long, how finely.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionRequest {
    /// The platform's start pose P_0, in metres.
    pub from_m: Vec3,
    /// The platform's end pose P_f, in metres.
    pub to_m: Vec3,
    /// The duration t_f, in seconds.
    pub duration_s: f64,
    /// The number of samples N, both ends included.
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

    /// Checks the robot, the duration, the sample count, and that both end poses are reachable.
    pub fn validate(&self, params: &RobotParams) -> Result<(), PhysicsError> {
        params.validate()?;
        params::check(&DURATION, self.duration_s)?;
        params::check(&SAMPLES, self.samples as f64)?;
        for (which, pose) in [(Endpoint::Start, &self.from_m), (Endpoint::End, &self.to_m)] {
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
///
/// Laid out as its 41 numbers in the order below (`repr(C)`, no padding), which is how the lanes'
/// sampler writes it.
#[derive(Debug, Clone, Copy, PartialEq, Default, bytemuck::Pod, bytemuck::Zeroable)]
#[repr(C)]
pub struct Sample {
    /// Time from the start of the motion, in seconds.
    pub t_s: f64,
    /// The platform tool point p, in metres.
    pub platform_m: Vec3,
    /// The platform's velocity p', in m/s.
    pub platform_velocity_mps: Vec3,
    /// The platform's acceleration p'', in m/s^2.
    pub platform_accel_mps2: Vec3,
    /// The slider positions rho along the x, y, z axes, in metres.
    pub actuators_m: Vec3,
    /// The slider speeds rho', in m/s.
    pub actuator_speed_mps: Vec3,
    /// The slider accelerations rho'', in m/s^2.
    pub actuator_accel_mps2: Vec3,
    /// The common centre of mass S, in metres.
    pub com_m: Vec3,
    /// The COM's velocity S', in m/s.
    pub com_velocity_mps: Vec3,
    /// The COM's acceleration S'', in m/s^2.
    pub com_accel_mps2: Vec3,
    /// F = M s'' (the frame receives -F).
    pub force_n: Vec3,
    /// About O, exerted by the moving links on the frame.
    pub moment_nm: Vec3,
    /// What each actuator exerts on its slider along its axis, gravity included.
    pub actuator_forces_n: Vec3,
    /// f_i rho_i': positive where the actuator delivers work.
    pub actuator_powers_w: Vec3,
    /// |S(p) - S_target| of the COM solver; zero where the platform is commanded directly.
    pub solver_residual_m: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_case_is_titled_in_words_and_named_in_code() {
        let [baseline, balanced] = CaseSpec::PAPER;
        assert_eq!(baseline.title(), "platform line · quintic");
        assert_eq!(balanced.title(), "COM line · bang-bang");
        // The code name stays what links and the command line take back.
        assert_eq!(balanced.to_string().parse::<CaseSpec>(), Ok(balanced));
        let default_ramp: CaseSpec = "platform-line/trapezoidal".parse().expect("a case");
        assert_eq!(default_ramp.title(), "platform line · trapezoidal");
        // A parameter other than the default is said, as the field beside the profile names it.
        let slow_ramp: CaseSpec = "com-line/s-curve:0.3".parse().expect("a case");
        assert_eq!(slow_ramp.title(), "COM line · S-curve (jerk fraction 0.3)");
    }
}
