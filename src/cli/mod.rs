//! The command-line front end: argument parsing, dispatch and the exit-status contract.
//!
//! Every user error exits with status 2 and one line on stderr naming the bad value.

mod animation;
mod app;
mod args;
mod output;
mod render;
mod serve;
mod simulate;
mod sweeps;

use clap::{Parser, Subcommand};

/// A user-facing failure, already worded in the command line's terms: one line, exit status 2.
#[derive(Debug)]
pub struct CliError(pub String);

/// A graphics failure says what to install or change on its own.
impl From<crate::render::headless::GpuError> for CliError {
    fn from(err: crate::render::headless::GpuError) -> Self {
        CliError(err.to_string())
    }
}

/// Writing an output failed (a full disk, a closed pipe, a serialiser error).
impl From<std::io::Error> for CliError {
    fn from(err: std::io::Error) -> Self {
        CliError(format!("writing the output: {err}"))
    }
}

impl From<serde_json::Error> for CliError {
    fn from(err: serde_json::Error) -> Self {
        CliError(format!("writing the JSON output: {err}"))
    }
}

impl From<csv::Error> for CliError {
    fn from(err: csv::Error) -> Self {
        CliError(format!("writing the CSV output: {err}"))
    }
}

#[derive(Parser)]
#[command(
    name = "orthoglide",
    version,
    about = "Shaking-force balancing of the Orthoglide"
)]
struct Cli {
    /// Without a subcommand: the interactive app in a window.
    #[command(subcommand)]
    command: Option<Command>,
}

#[derive(Subcommand)]
enum Command {
    /// Plan the cases, solve every sample, and report peaks, reductions and trajectories.
    Simulate(simulate::SimulateArgs),
    /// Draw the robot and the cases' paths to PNG, one frame or an animation, without a window.
    Render(Box<render::RenderArgs>),
    /// Draw the shaking-force and moment comparison charts to PNG.
    Chart(render::ChartArgs),
    /// The reduction for every target on a slice of the workspace, as JSON, CSV or a heatmap.
    Map(Box<sweeps::MapArgs>),
    /// The comparison over a range of payloads or durations, as JSON, CSV or a chart.
    Sweep(Box<sweeps::SweepArgs>),
    /// Open the interactive app in a native window (the default).
    App(app::AppArgs),
    /// Serve the built web app (dist/) on 127.0.0.1.
    Serve(serve::ServeArgs),
}

/// Runs the CLI on the process arguments; returns the exit status.
pub fn main() -> i32 {
    run(std::env::args_os())
}

/// Runs the CLI on the given arguments (the first is the program name).
pub fn run<I, T>(arguments: I) -> i32
where
    I: IntoIterator<Item = T>,
    T: Into<std::ffi::OsString> + Clone,
{
    let cli = match Cli::try_parse_from(arguments) {
        Ok(cli) => cli,
        Err(err) => {
            use clap::error::ErrorKind;
            if matches!(
                err.kind(),
                ErrorKind::DisplayHelp | ErrorKind::DisplayVersion
            ) {
                let _ = err.print();
                return 0;
            }
            // clap adds usage lines after a blank line; the contract is one line.
            let rendered = err.render().to_string();
            let message: Vec<&str> = rendered
                .lines()
                .take_while(|line| !line.trim().is_empty())
                .map(str::trim)
                .collect();
            eprintln!("{}", message.join(" "));
            return 2;
        }
    };
    let result = match cli.command {
        Some(Command::Simulate(args)) => simulate::run(&args),
        Some(Command::Render(args)) => render::run_render(&args),
        Some(Command::Chart(args)) => render::run_chart(&args),
        Some(Command::Map(args)) => sweeps::run_map(&args),
        Some(Command::Sweep(args)) => sweeps::run_sweep(&args),
        Some(Command::App(args)) => app::run(&args),
        Some(Command::Serve(args)) => serve::run(&args),
        None => app::run(&app::AppArgs::default()),
    };
    match result {
        Ok(()) => 0,
        Err(CliError(message)) => {
            eprintln!("error: {message}");
            2
        }
    }
}
