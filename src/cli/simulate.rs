//! `orthoglide simulate`: the physics of the chosen cases, as a table, JSON or CSV.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::args::{MotionArgs, parse_vector};
use super::{CliError, output};
use crate::export;
use crate::physics::{Keep, Vec3};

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
pub(super) struct SimulateArgs {
    /// End platform pose X,Y,Z in metres (the paper: -0.1,0.07,-0.11).
    #[arg(
        long,
        value_name = "X,Y,Z",
        value_parser = parse_vector,
        allow_hyphen_values = true,
        required_unless_present = "state",
        conflicts_with = "state"
    )]
    to: Option<Vec3>,
    #[command(flatten)]
    motion: MotionArgs,
    #[arg(long, value_enum, default_value = "table")]
    format: OutputFormat,
    /// Write here instead of stdout; the file appears only if the run succeeds.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
}

pub(super) fn run(args: &SimulateArgs) -> Result<(), CliError> {
    // The table prints figures only: nothing is stored, so two million samples fit in a few MB.
    let keep = match args.format {
        OutputFormat::Table => Keep::Summary,
        OutputFormat::Json | OutputFormat::Csv => Keep::Samples,
    };
    let comparison = args
        .motion
        .solve_keeping(args.to.unwrap_or_else(Vec3::zeros), keep)?
        .comparison;
    output::emit(args.out.as_deref(), |out| match args.format {
        OutputFormat::Table => Ok(out.write_all(export::table::render(&comparison).as_bytes())?),
        OutputFormat::Json => Ok(export::json::write(&comparison, out)?),
        OutputFormat::Csv => Ok(export::csv::write(&comparison, out)?),
    })
}
