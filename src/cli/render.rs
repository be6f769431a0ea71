//! `orthoglide render` and `orthoglide chart`: PNG frames and charts without a window.

use std::path::{Path, PathBuf};

use clap::Args;
use image::RgbaImage;

use super::animation::Format;
use super::args::{MotionArgs, parse_vector};
use super::{CliError, animation, output};
use crate::figure::{Caption, Figures};
use crate::physics::reachable::{RadialSurface, Region};
use crate::physics::workspace;
use crate::physics::{Comparison, Vec3};
use crate::scene::{self, OrbitCamera};
use crate::ui::wording;
use crate::units::DisplayUnit;

/// The paper's end pose, the default target of the renderers.
pub(super) fn paper_target() -> Vec3 {
    crate::physics::MotionRequest::paper().to_m
}
const MAX_FRAMES: usize = 10_000;
/// A GIF slower than a twentieth of real time, or faster than 20 times, is a typo.
const MIN_SPEED: f64 = 0.05;
const MAX_SPEED: f64 = 20.0;
/// Checked before a device exists; the device may allow less.
const MAX_SIDE_PX: u32 = 8192;

#[derive(Args)]
pub(super) struct FrameSize {
    /// Image width in pixels.
    #[arg(
        long,
        value_name = "W",
        default_value_t = 1280,
        allow_hyphen_values = true
    )]
    width: u32,
    /// Image height in pixels.
    #[arg(
        long,
        value_name = "H",
        default_value_t = 720,
        allow_hyphen_values = true
    )]
    height: u32,
}

impl FrameSize {
    pub(super) fn checked(&self) -> Result<[u32; 2], CliError> {
        for (flag, value) in [("--width", self.width), ("--height", self.height)] {
            if !(16..=MAX_SIDE_PX).contains(&value) {
                return Err(CliError(format!(
                    "{flag} {value}: must lie in 16..={MAX_SIDE_PX} px"
                )));
            }
        }
        Ok([self.width, self.height])
    }
}

#[derive(Args)]
pub(super) struct RenderArgs {
    /// End platform pose X,Y,Z in metres (default: the paper's, -0.1,0.07,-0.11).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vector, allow_hyphen_values = true, conflicts_with = "state")]
    to: Option<Vec3>,
    #[command(flatten)]
    motion: MotionArgs,
    /// The instant drawn, in seconds (default: mid-motion).
    #[arg(long, value_name = "S", allow_hyphen_values = true)]
    time: Option<f64>,
    #[command(flatten)]
    size: FrameSize,
    /// Camera azimuth about +z, from +x, in degrees.
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    azimuth: Option<f32>,
    /// Camera elevation above the x-y plane, in degrees.
    #[arg(long, value_name = "DEG", allow_hyphen_values = true)]
    elevation: Option<f32>,
    /// Camera distance from its target, in metres.
    #[arg(long, value_name = "M", allow_hyphen_values = true)]
    distance: Option<f32>,
    /// Leave out the workspace box.
    #[arg(long)]
    no_workspace: bool,
    /// Draw the exact reachable set of the working mode as a wire surface.
    #[arg(long)]
    reachable: bool,
    /// The PNG to write (one frame).
    #[arg(long, value_name = "FILE.png", required_unless_present = "frames")]
    out: Option<PathBuf>,
    /// Render an animation of N frames evenly spaced over the motion, into --out-dir as PNGs
    /// and/or into --gif.
    #[arg(long, value_name = "N", conflicts_with = "time")]
    frames: Option<usize>,
    /// Write the --frames as one looping GIF whose frame delays add up to the motion's duration
    /// at --speed.
    #[arg(long, value_name = "FILE.gif", requires = "frames")]
    gif: Option<PathBuf>,
    /// Write the --frames as one looping APNG (full colour, delays in milliseconds) that plays
    /// the motion at --speed.
    #[arg(long, value_name = "FILE.png", requires = "frames")]
    apng: Option<PathBuf>,
    /// Playback speed of the GIF or APNG relative to real time.
    #[arg(
        long,
        value_name = "X",
        default_value_t = 1.0,
        allow_hyphen_values = true
    )]
    speed: f64,
    /// Where the frames go, as frame_0000.png, frame_0001.png, ...
    #[arg(long, value_name = "DIR")]
    out_dir: Option<PathBuf>,
    /// Also write the shaking-force and moment charts to this PNG.
    #[arg(long, value_name = "FILE.png")]
    chart: Option<PathBuf>,
}

#[derive(Args)]
pub(super) struct ChartArgs {
    /// End platform pose X,Y,Z in metres (default: the paper's, -0.1,0.07,-0.11).
    #[arg(long, value_name = "X,Y,Z", value_parser = parse_vector, allow_hyphen_values = true, conflicts_with = "state")]
    to: Option<Vec3>,
    #[command(flatten)]
    motion: MotionArgs,
    #[command(flatten)]
    size: FrameSize,
    /// The PNG to write.
    #[arg(long, value_name = "FILE.png")]
    out: PathBuf,
}

pub(super) fn check_png_path(flag: &str, path: &Path) -> Result<(), CliError> {
    let is_png = path
        .extension()
        .and_then(|e| e.to_str())
        .is_some_and(|e| e.eq_ignore_ascii_case("png"));
    if is_png {
        Ok(())
    } else {
        Err(CliError(format!(
            "{flag} {}: the file name must end in .png",
            path.display()
        )))
    }
}

/// The camera: the flags over the link's camera over the default.
fn camera(args: &RenderArgs, link: Option<OrbitCamera>) -> Result<OrbitCamera, CliError> {
    let default = link.unwrap_or_default();
    OrbitCamera {
        azimuth_deg: args.azimuth.unwrap_or(default.azimuth_deg),
        elevation_deg: args.elevation.unwrap_or(default.elevation_deg),
        distance_m: args.distance.unwrap_or(default.distance_m),
        ..default
    }
    .validated()
    .map_err(|message| CliError(format!("--azimuth/--elevation/--distance: {message}")))
}

/// Writes a PNG so that it appears whole or not at all.
pub(super) fn save_png(path: &Path, image: &RgbaImage) -> Result<(), CliError> {
    output::write_atomically(path, |out| {
        crate::figure::encode_png(image, out)
            .map_err(|err| CliError(format!("PNG encoding failed: {err}")))
    })
}

fn caption(comparison: &Comparison, time_s: f64) -> Caption {
    // The unit the app's force chart would write these peaks in.
    let peaks_n = comparison
        .cases
        .iter()
        .map(|case| case.summary.peak_force_n);
    let unit = DisplayUnit::for_values("N", peaks_n);
    let lines = vec![format!(
        "t = {time_s:.3} s of {} s; peak |F|: {}",
        comparison.request.duration_s,
        comparison
            .cases
            .iter()
            .map(|case| format!("{} {}", case.title, unit.write(case.summary.peak_force_n)))
            .collect::<Vec<_>>()
            .join(", ")
    )];
    // In the app's words and colour: a frame on a slide beside the app's screenshot said
    // "reduced by 32.1 %" where the app says "32.1 % lower", and would have written a worse
    // result as "reduced by -5.0 %".
    let result = comparison
        .force_reduction_percent(1)
        .map(|reduction| wording::reduction(wording::PEAK_FORCE, reduction));
    Caption { result, lines }
}

/// The instants drawn: one (`--time`, the link's time, or mid-motion) or `--frames` of them.
fn frame_times(
    args: &RenderArgs,
    duration: f64,
    link_time_s: Option<f64>,
) -> Result<Vec<f64>, CliError> {
    match args.frames {
        Some(0) => Err(CliError("--frames 0: must be at least 1".into())),
        Some(n) if n > MAX_FRAMES => Err(CliError(format!("--frames {n}: at most {MAX_FRAMES}"))),
        Some(_) if args.out_dir.is_none() && args.gif.is_none() && args.apng.is_none() => {
            Err(CliError(
                "--frames: say where they go with --out-dir DIR, --gif FILE.gif or --apng FILE.png"
                    .into(),
            ))
        }
        Some(1) => Ok(vec![0.5 * duration]),
        Some(n) => Ok((0..n)
            .map(|k| duration * k as f64 / (n - 1) as f64)
            .collect()),
        None => {
            let time = args
                .time
                .or(link_time_s.map(|t| t.min(duration)))
                .unwrap_or(0.5 * duration);
            if !(time.is_finite() && (0.0..=duration).contains(&time)) {
                return Err(CliError(format!(
                    "--time {time}: must lie in [0, {duration}] s"
                )));
            }
            Ok(vec![time])
        }
    }
}

fn check_outputs(args: &RenderArgs) -> Result<(), CliError> {
    if let Some(path) = &args.out {
        check_png_path("--out", path)?;
    }
    if let Some(path) = &args.chart {
        check_png_path("--chart", path)?;
    }
    if let Some(path) = &args.gif {
        let is_gif = path
            .extension()
            .and_then(|e| e.to_str())
            .is_some_and(|e| e.eq_ignore_ascii_case("gif"));
        if !is_gif {
            return Err(CliError(format!(
                "--gif {}: the file name must end in .gif",
                path.display()
            )));
        }
    }
    if let Some(path) = &args.apng {
        check_png_path("--apng", path)?;
    }
    let animated = args.gif.is_some() || args.apng.is_some();
    if animated && !(args.speed.is_finite() && (MIN_SPEED..=MAX_SPEED).contains(&args.speed)) {
        return Err(CliError(format!(
            "--speed {}: must lie in [{MIN_SPEED}, {MAX_SPEED}]",
            args.speed
        )));
    }
    Ok(())
}

pub(super) fn run_render(args: &RenderArgs) -> Result<(), CliError> {
    let solved = args.motion.solve(args.to.unwrap_or_else(paper_target))?;
    let (params, comparison) = (&solved.params, &solved.comparison);
    let duration = comparison.request.duration_s;
    let times = frame_times(args, duration, solved.view.as_ref().map(|v| v.time_s))?;
    let camera = camera(args, solved.view.as_ref().map(|v| v.camera))?;
    check_outputs(args)?;
    let size = args.size.checked()?;
    let formats: Vec<(Format, &PathBuf)> = [(Format::Gif, &args.gif), (Format::Apng, &args.apng)]
        .into_iter()
        .filter_map(|(format, path)| Some((format, path.as_ref()?)))
        .collect();
    for (format, _) in &formats {
        animation::check(*format, times.len(), duration, args.speed, size)?;
    }
    let mut figures = Figures::new()?;
    figures
        .check_size(size)
        .map_err(|err| CliError(format!("--width/--height: {err}")))?;
    if let Some(dir) = &args.out_dir {
        std::fs::create_dir_all(dir)
            .map_err(|err| CliError(format!("--out-dir {}: {err}", dir.display())))?;
    }
    let show_workspace =
        !args.no_workspace && solved.view.as_ref().is_none_or(|v| v.show_workspace);
    let workspace = show_workspace.then(|| {
        workspace::conditioned_cube(&params.geometry, workspace::DEFAULT_MIN_INVERSE_CONDITION)
    });
    let show_reachable = args.reachable || solved.view.as_ref().is_some_and(|v| v.show_reachable);
    let reachable = show_reachable.then(|| {
        std::sync::Arc::new(RadialSurface::of(
            &params.geometry,
            Region::Reachable,
            17,
            32,
        ))
    });
    let mut animation = Vec::new();
    for (index, &time_s) in times.iter().enumerate() {
        let options = scene::SceneOptions {
            workspace,
            reachable: reachable.clone(),
            ..scene::SceneOptions::for_cases(comparison.cases.len(), time_s)
        };
        let scene = scene::comparison_scene_with(params, comparison, &options);
        let image = figures.scene_frame(&scene, &camera, size, &caption(comparison, time_s))?;
        match (&args.out_dir, args.frames) {
            (Some(dir), Some(_)) => save_png(&dir.join(format!("frame_{index:04}.png")), &image)?,
            (None, Some(_)) => {}
            _ => save_png(
                args.out.as_deref().unwrap_or(Path::new("frame.png")),
                &image,
            )?,
        }
        if !formats.is_empty() {
            animation.push(image);
        }
    }
    for (format, path) in formats {
        let delays = animation::frame_delays_ms(format, duration, args.speed, animation.len());
        match format {
            Format::Gif => animation::save_gif(path, &animation, &delays)?,
            Format::Apng => animation::save_apng(path, &animation, &delays)?,
        }
    }
    if let Some(path) = &args.chart {
        let image = figures.chart_frame(comparison, size)?;
        save_png(path, &image)?;
    }
    Ok(())
}

pub(super) fn run_chart(args: &ChartArgs) -> Result<(), CliError> {
    check_png_path("--out", &args.out)?;
    let size = args.size.checked()?;
    let comparison = args
        .motion
        .solve(args.to.unwrap_or_else(paper_target))?
        .comparison;
    let mut figures = Figures::new()?;
    figures
        .check_size(size)
        .map_err(|err| CliError(format!("--width/--height: {err}")))?;
    let image = figures.chart_frame(&comparison, size)?;
    save_png(&args.out, &image)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{CaseSpec, MotionRequest, RobotParams};
    use crate::scene::palette;

    fn paper_with(cases: [CaseSpec; 2]) -> Comparison {
        Comparison::run(&RobotParams::default(), &MotionRequest::paper(), &cases).expect("solves")
    }

    #[test]
    fn a_frames_result_is_worded_and_coloured_as_the_apps_headline() {
        let comparison = paper_with(CaseSpec::PAPER);
        let [baseline_n, balanced_n] =
            [0, 1].map(|index| comparison.cases[index].summary.peak_force_n);
        let lower_percent = 100.0 * (1.0 - balanced_n / baseline_n);
        let frame_caption = caption(&comparison, 0.3);
        assert_eq!(
            frame_caption.result,
            Some((
                format!("peak shaking force {lower_percent:.1} % lower"),
                palette::TEXT
            ))
        );
        assert!(frame_caption.lines[0].starts_with("t = 0.300 s of 1 s; peak |F|: "));
        // The other way round the balanced case is the baseline, and the result is worse.
        let swapped = paper_with([CaseSpec::PAPER[1], CaseSpec::PAPER[0]]);
        let worse_percent = 100.0 * (baseline_n / balanced_n - 1.0);
        assert_eq!(
            caption(&swapped, 0.0).result,
            Some((
                format!("peak shaking force +{worse_percent:.1} % (worse than the baseline)"),
                palette::REFUSED
            ))
        );
    }
}
