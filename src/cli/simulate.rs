//! `orthoglide simulate`: the physics of the chosen cases, as a table, JSON or CSV.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::args::{flag_error, load_params, parse_vector};
use super::{CliError, output};
use crate::export;
use crate::physics::{CaseSpec, Comparison, MotionRequest, Vec3};

#[derive(Clone, Copy, ValueEnum)]
enum OutputFormat {
    /// The summary only: start and end poses, peaks and reductions.
    Table,
    /// Summary and every sample (the contract for other tools).
    Json,
    /// One row per sample and case.
    Csv,
}

#[derive(Args)]
pub struct SimulateArgs {
    /// Start platform pose X,Y,Z in metres.
    #[arg(long, value_name = "X,Y,Z", default_value = "0,0,0", value_parser = parse_vector, allow_hyphen_values = true)]
    from: Vec3,
    /// End platform pose X,Y,Z in metres (the paper: -0.1,0.07,-0.11).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vector, allow_hyphen_values = true)]
    to: Vec3,
    /// Duration of the motion in seconds.
    #[arg(
        long,
        value_name = "S",
        default_value_t = 1.0,
        allow_hyphen_values = true
    )]
    duration: f64,
    /// Number of samples, both ends included.
    #[arg(
        long,
        value_name = "N",
        default_value_t = 1001,
        allow_hyphen_values = true
    )]
    samples: usize,
    /// A case MODE/PROFILE (modes: platform-line, com-line; profiles: quintic, bang-bang,
    /// trapezoidal[:ACCEL_FRACTION], cycloidal, s-curve[:JERK_FRACTION]); repeat to compare.
    /// Default: platform-line/quintic and com-line/bang-bang.
    #[arg(long = "case", value_name = "MODE/PROFILE")]
    cases: Vec<CaseSpec>,
    /// Robot parameters (TOML); default: the LS2N prototype.
    #[arg(long, value_name = "FILE")]
    config: Option<PathBuf>,
    #[arg(long, value_enum, default_value = "table")]
    format: OutputFormat,
    /// Write here instead of stdout; the file appears only if the run succeeds.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

pub fn run(args: &SimulateArgs) -> Result<(), CliError> {
    let params = load_params(args.config.as_deref())?;
    let request = MotionRequest {
        from_m: args.from,
        to_m: args.to,
        duration_s: args.duration,
        samples: args.samples,
    };
    let cases = if args.cases.is_empty() {
        CaseSpec::PAPER.to_vec()
    } else {
        args.cases.clone()
    };
    let comparison = Comparison::run(&params, &request, &cases).map_err(flag_error)?;
    output::emit(args.out.as_deref(), |out| match args.format {
        OutputFormat::Table => Ok(out.write_all(export::table::render(&comparison).as_bytes())?),
        OutputFormat::Json => Ok(export::json::write(&comparison, true, out)?),
        OutputFormat::Csv => Ok(export::csv::write(&comparison, out)?),
    })
}
