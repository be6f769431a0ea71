//! `orthoglide map` and `orthoglide sweep`: the comparison over a slice of targets, or over a
//! range of payloads or durations, as JSON, CSV or a PNG figure.

use std::path::PathBuf;

use clap::{Args, ValueEnum};

use super::args::{MotionArgs, Setup, flag_error, parse_vector};
use super::render::{FrameSize, check_png_path, paper_target, save_png};
use super::{CliError, output};
use crate::export::sweeps::{self as export, SweepContext};
use crate::figure::Figures;
use crate::physics::map::{MapError, MapSpec, Plane, map_plane_with};
use crate::physics::sampling::Detail;
use crate::physics::sweep::{self, SweepAxis};
use crate::physics::{ParamId, Vec3};
use crate::ui::heatmap::MapQuantity;

/// The most values a sweep accepts.
const MAX_SWEEP_POINTS: usize = 1000;

#[derive(Clone, Copy, ValueEnum)]
enum SweepFormat {
    /// Every point with its status, peaks and reductions.
    Json,
    /// One row per point.
    Csv,
    /// A figure (a heatmap for `map`, line charts for `sweep`); needs `--out`.
    Png,
}

#[derive(Clone, Copy, ValueEnum)]
enum Quantity {
    /// The peak shaking force's reduction.
    Force,
    /// The peak shaking moment's reduction.
    Moment,
    /// The peak actuator power's change (worked out only when asked for: the JSON and CSV
    /// gain each case's peak actuator power and its reduction).
    ActuatorPower,
}

#[derive(Args)]
pub(super) struct MapArgs {
    /// The slice of targets: xy, yz or zx.
    #[arg(long, default_value = "xy")]
    plane: Plane,
    /// The slice's coordinate along its normal (z for xy), in metres.
    #[arg(
        long,
        value_name = "C",
        default_value_t = 0.0,
        allow_hyphen_values = true
    )]
    at: f64,
    /// The slice covers [-E, E] on both in-plane axes, in metres.
    #[arg(
        long,
        value_name = "E",
        default_value_t = 0.12,
        allow_hyphen_values = true
    )]
    extent: f64,
    /// Grid points per side, both edges included.
    #[arg(
        long,
        value_name = "N",
        default_value_t = 41,
        allow_hyphen_values = true
    )]
    resolution: usize,
    #[command(flatten)]
    motion: MotionArgs,
    /// What the PNG's colours show; `actuator-power` also adds each case's peak actuator power
    /// and its reduction to the JSON and CSV.
    #[arg(long, value_enum, default_value = "force")]
    quantity: Quantity,
    #[command(flatten)]
    output: SweepOutput,
}

/// Where a map or sweep goes, and in which form.
#[derive(Args)]
struct SweepOutput {
    #[arg(long, value_enum, default_value = "json")]
    format: SweepFormat,
    /// Write here instead of stdout; the file appears only if the run succeeds.
    #[arg(long, value_name = "FILE")]
    out: Option<PathBuf>,
    #[command(flatten)]
    size: FrameSize,
}

impl SweepOutput {
    /// The figure's size, once a PNG is known to have a file to go to.
    fn checked(&self) -> Result<[u32; 2], CliError> {
        match (self.format, &self.out) {
            (SweepFormat::Png, None) => {
                return Err(CliError("--format png: needs --out FILE.png".into()));
            }
            (SweepFormat::Png, Some(path)) => check_png_path("--out", path)?,
            _ => {}
        }
        self.size.checked()
    }

    /// Writes a PNG figure to `--out`.
    fn save_figure(&self, image: &image::RgbaImage) -> Result<(), CliError> {
        let path = self
            .out
            .as_deref()
            .ok_or_else(|| CliError("--format png: needs --out FILE.png".into()))?;
        save_png(path, image)
    }
}

/// `A:B:N`: N evenly spaced values from A to B.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Range {
    first: f64,
    last: f64,
    count: usize,
}

fn parse_range(text: &str) -> Result<Range, String> {
    let parts: Vec<&str> = text.split(':').collect();
    let [first, last, count] = parts.as_slice() else {
        return Err(format!("'{text}' is not A:B:N (e.g. 0:2:21)"));
    };
    let number = |s: &str| {
        s.trim()
            .parse::<f64>()
            .ok()
            .filter(|v| v.is_finite())
            .ok_or_else(|| format!("'{s}' in '{text}' is not a finite number"))
    };
    let count = count
        .trim()
        .parse::<usize>()
        .ok()
        .filter(|n| (1..=MAX_SWEEP_POINTS).contains(n))
        .ok_or_else(|| {
            format!("the count '{count}' in '{text}' must lie in 1..={MAX_SWEEP_POINTS}")
        })?;
    Ok(Range {
        first: number(first)?,
        last: number(last)?,
        count,
    })
}

#[derive(Args)]
pub(super) struct SweepArgs {
    /// Sweep the payload carried at the platform, A:B:N in kilograms. With `--plan-config`
    /// the plan stays made for that robot whatever the payload: what ignoring it costs.
    #[arg(long, value_name = "A:B:N", value_parser = parse_range, required_unless_present = "duration_range", conflicts_with = "duration_range", allow_hyphen_values = true)]
    payload: Option<Range>,
    /// Sweep the duration of the motion, A:B:N in seconds.
    #[arg(long = "durations", id = "duration_range", value_name = "A:B:N", value_parser = parse_range, allow_hyphen_values = true)]
    durations: Option<Range>,
    /// End platform pose X,Y,Z in metres (default: the paper's).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vector, allow_hyphen_values = true)]
    to: Option<Vec3>,
    /// Work out what the balance costs the actuators too: each case's peak actuator power and
    /// its reduction join the JSON and CSV, and the PNG gains its chart.
    #[arg(long)]
    actuators: bool,
    #[command(flatten)]
    motion: MotionArgs,
    #[command(flatten)]
    output: SweepOutput,
}

fn map_error(err: MapError, args: &MapArgs) -> CliError {
    CliError(match err {
        MapError::Extent { .. } => format!("--extent {}: {err}", args.extent),
        MapError::Resolution(_) => format!("--resolution {}: {err}", args.resolution),
        MapError::Offset { .. } => format!("--at {}: {err}", args.at),
        MapError::NoCases => format!("--case: {err}"),
        MapError::Physics(physics) => return flag_error(physics),
    })
}

fn names(setup: &Setup) -> Vec<String> {
    setup.cases.iter().map(ToString::to_string).collect()
}

pub(super) fn run_map(args: &MapArgs) -> Result<(), CliError> {
    let size = args.output.checked()?;
    let setup = args.motion.setup(Vec3::zeros())?;
    let spec = MapSpec {
        plane: args.plane,
        at_m: args.at,
        extent_m: args.extent,
        resolution: args.resolution,
    };
    let quantity = match args.quantity {
        Quantity::Force => MapQuantity::Force,
        Quantity::Moment => MapQuantity::Moment,
        Quantity::ActuatorPower => MapQuantity::ActuatorPower,
    };
    let map = map_plane_with(
        &setup.params,
        &setup.planner,
        &setup.request,
        &setup.cases,
        &spec,
        quantity.detail(),
    )
    .map_err(|err| map_error(err, args))?;
    let cases = names(&setup);
    let context = SweepContext {
        params: &setup.params,
        planner: (setup.planner != setup.params).then_some(&setup.planner),
        request: &setup.request,
        cases: &cases,
        detail: quantity.detail(),
    };
    match args.output.format {
        SweepFormat::Json => output::emit(args.output.out.as_deref(), |out| {
            Ok(export::write_map_json(&context, &map, out)?)
        }),
        SweepFormat::Csv => output::emit(args.output.out.as_deref(), |out| {
            let rows = map.cells.iter().map(|c| {
                (
                    vec![c.target_m.x, c.target_m.y, c.target_m.z],
                    c.point.clone(),
                )
            });
            Ok(export::write_csv(
                &["x_m", "y_m", "z_m"],
                &cases,
                context.detail,
                rows,
                out,
            )?)
        }),
        SweepFormat::Png => {
            let image = Figures::new()?.map_frame(&map, quantity, size)?;
            args.output.save_figure(&image)
        }
    }
}

pub(super) fn run_sweep(args: &SweepArgs) -> Result<(), CliError> {
    let size = args.output.checked()?;
    let setup = args.motion.setup(args.to.unwrap_or_else(paper_target))?;
    let (axis, range, flag, swept, swept_id) = match (args.payload, args.durations) {
        (Some(range), _) => (
            SweepAxis::Payload,
            range,
            "--payload",
            "payload_kg",
            ParamId::Payload,
        ),
        (None, Some(range)) => (
            SweepAxis::Duration,
            range,
            "--durations",
            "duration_s",
            ParamId::Duration,
        ),
        (None, None) => return Err(CliError("give --payload A:B:N or --durations A:B:N".into())),
    };
    let values = sweep::linspace(range.first, range.last, range.count);
    let fixed_plan = args.motion.plan_config.is_some().then_some(&setup.planner);
    let detail = if args.actuators {
        Detail::Full
    } else {
        Detail::Loads
    };
    let points = sweep::sweep_with(
        &setup.params,
        fixed_plan,
        &setup.request,
        &setup.cases,
        axis,
        &values,
        detail,
    )
    .map_err(|err| match err {
        // Only the swept quantity's refusal names the range; any other names its own flag.
        crate::physics::PhysicsError::Param(ref param) if param.id == swept_id => {
            CliError(format!(
                "{flag} {}:{}:{}: {}",
                range.first,
                range.last,
                range.count,
                super::args::param_message(param)
            ))
        }
        other => flag_error(other),
    })?;
    let cases = names(&setup);
    let context = SweepContext {
        params: &setup.params,
        planner: fixed_plan,
        request: &setup.request,
        cases: &cases,
        detail,
    };
    match args.output.format {
        SweepFormat::Json => output::emit(args.output.out.as_deref(), |out| {
            Ok(export::write_sweep_json(
                &context, swept, &values, &points, out,
            )?)
        }),
        SweepFormat::Csv => output::emit(args.output.out.as_deref(), |out| {
            let rows = values
                .iter()
                .zip(&points)
                .map(|(v, p)| (vec![*v], p.clone()));
            Ok(export::write_csv(
                &[swept],
                &cases,
                context.detail,
                rows,
                out,
            )?)
        }),
        SweepFormat::Png => {
            let label = match axis {
                SweepAxis::Payload => "payload [kg]",
                SweepAxis::Duration => "duration [s]",
            };
            let image = Figures::new()?.sweep_frame(label, &cases, &values, &points, size)?;
            args.output.save_figure(&image)
        }
    }
}
