//! Shared argument parsers and the mapping of physics errors onto the flags that caused them.

use std::path::PathBuf;

use clap::Args;

use crate::physics::{CaseSpec, Comparison, MotionRequest, PhysicsError, RobotParams, Vec3};

use super::CliError;

/// The motion and robot every subcommand needs; the end pose is declared by each subcommand,
/// since `simulate` requires it and the renderers default to the paper's.
#[derive(Args)]
pub struct MotionArgs {
    /// Start platform pose X,Y,Z in metres.
    #[arg(long, value_name = "X,Y,Z", default_value = "0,0,0", value_parser = parse_vector, allow_hyphen_values = true)]
    pub from: Vec3,
    /// Duration of the motion in seconds.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1.0,
        allow_hyphen_values = true
    )]
    pub duration: f64,
    /// Number of samples, both ends included.
    #[arg(
        long,
        value_name = "N",
        default_value_t = 1001,
        allow_hyphen_values = true
    )]
    pub samples: usize,
    /// A case MODE/PROFILE (modes: platform-line, com-line; profiles: quintic, bang-bang,
    /// trapezoidal[:ACCEL_FRACTION], cycloidal, s-curve[:JERK_FRACTION]); repeat to compare.
    /// Default: platform-line/quintic and com-line/bang-bang.
    #[arg(long = "case", value_name = "MODE/PROFILE")]
    pub cases: Vec<CaseSpec>,
    /// Robot parameters (TOML); default: the LS2N prototype.
    #[arg(long, value_name = "FILE")]
    pub config: Option<PathBuf>,
}

impl MotionArgs {
    /// Loads the robot and solves every case, or names what was wrong.
    pub fn solve(&self, to: Vec3) -> Result<(RobotParams, Comparison), CliError> {
        let params = load_params(self.config.as_deref())?;
        let request = MotionRequest {
            from_m: self.from,
            to_m: to,
            duration_s: self.duration,
            samples: self.samples,
        };
        let cases = if self.cases.is_empty() {
            CaseSpec::PAPER.to_vec()
        } else {
            self.cases.clone()
        };
        let comparison = Comparison::run(&params, &request, &cases).map_err(flag_error)?;
        Ok((params, comparison))
    }
}

pub use crate::parse::parse_vector;

/// Loads `--config` or the prototype's defaults.
pub fn load_params(path: Option<&std::path::Path>) -> Result<RobotParams, CliError> {
    let Some(path) = path else {
        return Ok(RobotParams::default());
    };
    let text = std::fs::read_to_string(path)
        .map_err(|err| CliError(format!("--config {}: {err}", path.display())))?;
    RobotParams::from_toml_str(&text)
        .map_err(|err| CliError(format!("--config {}: {err}", path.display())))
}

/// Names the flag behind a physics error, so the message points at what to change.
pub fn flag_error(err: PhysicsError) -> CliError {
    let message = match &err {
        PhysicsError::Pose {
            which: "start",
            source,
        } => format!("--from: {source}"),
        PhysicsError::Pose {
            which: "end",
            source,
        } => format!("--to: {source}"),
        PhysicsError::Param(param) if matches!(param.field, "duration" | "samples") => {
            format!(
                "--{} {}: {}",
                param.field,
                crate::physics::error::shown_number(param.value),
                param.requirement
            )
        }
        _ => err.to_string(),
    };
    CliError(message)
}
