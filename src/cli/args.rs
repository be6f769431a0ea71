//! Shared argument parsers and the mapping of physics errors onto the flags that caused them.

use std::path::PathBuf;

use clap::Args;

use crate::physics::error::shown_number;
use crate::physics::{
    CaseSpec, Comparison, ConfigError, Endpoint, Keep, MotionRequest, ParamError, ParamId,
    PhysicsError, RobotParams, Vec3,
};

use super::CliError;
use crate::app::settings::{Settings, View};
use crate::app::url;

/// The motion and robot every subcommand needs; the end pose is declared by each subcommand,
/// since `simulate` requires it and the renderers default to the paper's.
#[derive(Args)]
pub(super) struct MotionArgs {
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
    /// The robot the COM line is planned for (TOML), e.g. one without the payload: the motion
    /// is planned with its masses and run on `--config`'s robot, whose COM then strays from
    /// the line. Default: the robot itself. Its geometry must match.
    #[arg(long, value_name = "FILE")]
    pub plan_config: Option<PathBuf>,
    /// A shared link, or its query (what the app's *Copy link* gives): start, target, duration,
    /// cases, robot and, for the renderers, camera and time, read exactly as the app reads them.
    #[arg(
        long,
        value_name = "QUERY",
        conflicts_with_all = ["from", "duration", "cases", "config"]
    )]
    pub state: Option<String>,
}

/// What a subcommand solved: the robot, the cases, and the view a shared link asked for.
pub(super) struct Solved {
    pub params: RobotParams,
    /// The robot the plan was made for (`params` unless `--plan-config` gave another).
    pub planner: RobotParams,
    pub comparison: Comparison,
    /// The link's camera, time and toggles, where `--state` gave one.
    pub view: Option<View>,
}

/// Reads `--state` as the app reads its URL; the first refused key is the error.
fn read_state(text: &str) -> Result<(Settings, View), CliError> {
    // A whole link works as well as its query.
    let query = text.split_once('?').map_or(text, |(_, query)| query);
    let (mut settings, mut view) = (Settings::default(), View::default());
    let warnings = url::apply_query(query, &mut settings, &mut view);
    match warnings.first() {
        None => Ok((settings, view)),
        Some(warning) => {
            let reason = warning.trim_start_matches("URL: ");
            let reason = reason.strip_suffix("; ignored").unwrap_or(reason);
            Err(CliError(format!("--state: {reason}")))
        }
    }
}

impl MotionArgs {
    /// Loads the robot and solves every case for the target `to` (or `--state`'s), or names
    /// what was wrong.
    pub(super) fn solve(&self, to: Vec3) -> Result<Solved, CliError> {
        self.solve_keeping(to, Keep::Samples)
    }

    /// As [`Self::solve`], keeping only the summaries where `keep` says so.
    pub(super) fn solve_keeping(&self, to: Vec3, keep: Keep) -> Result<Solved, CliError> {
        let setup = self.setup(to)?;
        let comparison = Comparison::run_planned(
            &setup.params,
            &setup.planner,
            &setup.request,
            &setup.cases,
            keep,
        )
        .map_err(flag_error)?;
        Ok(Solved {
            params: setup.params,
            planner: setup.planner,
            comparison,
            view: setup.view,
        })
    }

    /// The robot, the plan's robot, the motion to `to` and the cases, read and not yet run.
    pub(super) fn setup(&self, to: Vec3) -> Result<Setup, CliError> {
        let (params, request, cases, view) = match &self.state {
            Some(state) => {
                let (settings, view) = read_state(state)?;
                let request = MotionRequest {
                    samples: self.samples,
                    ..settings.request()
                };
                (
                    settings.params,
                    request,
                    settings.cases.to_vec(),
                    Some(view),
                )
            }
            None => {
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
                (load_params(self.config.as_deref())?, request, cases, None)
            }
        };
        let planner = match &self.plan_config {
            Some(path) => load_params_from("--plan-config", path)?,
            None => params,
        };
        Ok(Setup {
            params,
            planner,
            request,
            cases,
            view,
        })
    }
}

/// What the flags describe, before anything is run.
pub(super) struct Setup {
    pub params: RobotParams,
    pub planner: RobotParams,
    pub request: MotionRequest,
    pub cases: Vec<CaseSpec>,
    pub view: Option<View>,
}

pub(super) use crate::parse::parse_vector;

/// Loads `--config` or the prototype's defaults.
pub(super) fn load_params(path: Option<&std::path::Path>) -> Result<RobotParams, CliError> {
    match path {
        Some(path) => load_params_from("--config", path),
        None => Ok(RobotParams::default()),
    }
}

/// Reads a robot file given with `flag`; the message names the flag and the file.
fn load_params_from(flag: &str, path: &std::path::Path) -> Result<RobotParams, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|err| CliError(format!("{flag} {}: {err}", path.display())))?;
    RobotParams::from_toml_str(&text).map_err(|err| {
        let reason = match &err {
            ConfigError::Invalid(param) => param_message(param),
            ConfigError::Syntax(_) => err.to_string(),
        };
        CliError(format!("{flag} {}: {reason}", path.display()))
    })
}

/// A parameter error in the command line's terms: the flag for the motion, the TOML key for the
/// robot.
pub(super) fn param_message(err: &ParamError) -> String {
    let spec = err.spec();
    let value = shown_number(err.value);
    match err.id {
        ParamId::Duration | ParamId::Samples => {
            format!("--{} {value}: {}", spec.key, spec.requirement())
        }
        _ => format!("{} = {value} is invalid: {}", spec.key, spec.requirement()),
    }
}

/// Names the flag behind a physics error, so the message points at what to change.
pub(super) fn flag_error(err: PhysicsError) -> CliError {
    CliError(match &err {
        PhysicsError::Pose {
            which: Endpoint::Start,
            source,
        } => format!("--from: {source}"),
        PhysicsError::Pose {
            which: Endpoint::End,
            source,
        } => format!("--to: {source}"),
        PhysicsError::Param(param) => param_message(param),
        PhysicsError::PlanGeometry => format!("--plan-config: {err}"),
        _ => err.to_string(),
    })
}
