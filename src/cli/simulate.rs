//! `orthoglide simulate`: the physics of the chosen cases, as a table, JSON or CSV.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::args::{MotionArgs, flag_error, parse_vector};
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
    // No format keeps the samples: the run is checked (every case solved, its figures kept),
    // then JSON and CSV sample the cases again as they write, so a failure can never leave half
    // a file and two million samples need a few MB.
    let to = args.to.unwrap_or_else(Vec3::zeros);
    let solved = args.motion.solve_keeping(to, Keep::Summary)?;
    let (comparison, planner) = (solved.comparison, solved.planner);
    output::emit(args.out.as_deref(), |out| match args.format {
        OutputFormat::Table => Ok(out.write_all(export::table::render(&comparison).as_bytes())?),
        OutputFormat::Json => Ok(export::json::write_replayed(&comparison, &planner, out)?),
        OutputFormat::Csv => {
            let specs: Vec<_> = comparison.cases.iter().map(|case| case.spec).collect();
            export::csv::write_streaming(
                &comparison.params,
                &planner,
                &comparison.request,
                &specs,
                out,
            )
            .map_err(|err| match err {
                export::csv::StreamError::Physics(physics) => flag_error(physics),
                export::csv::StreamError::Csv(csv) => csv.into(),
            })
        }
    })
}
