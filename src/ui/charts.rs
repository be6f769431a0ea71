//! egui_plot charts of a comparison: force, moment and actuators against a shared time axis.

use egui_plot::{
    Legend, Line, LineStyle, MarkerShape, Plot, PlotPoint, PlotPoints, Points, Text, VLine,
};

use super::colour32;
use crate::physics::{CaseSummary, Sample, Vec3};
use crate::scene::Colour;

/// One case as the charts see it.
#[derive(Debug, Clone, Copy)]
pub struct CaseSeries<'a> {
    /// `MODE/PROFILE`, the legend entry.
    pub name: &'a str,
    /// The case's palette colour.
    pub colour: Colour,
    /// The samples, in time order.
    pub samples: &'a [Sample],
    /// The case's figures (its peaks).
    pub summary: &'a CaseSummary,
}

/// A comparison's cases with their palette colours, in case order.
pub fn case_series(comparison: &crate::physics::Comparison) -> Vec<CaseSeries<'_>> {
    comparison
        .cases
        .iter()
        .enumerate()
        .map(|(index, case)| CaseSeries {
            name: &case.name,
            colour: crate::scene::palette::case_colour(index),
            samples: &case.samples,
            summary: &case.summary,
        })
        .collect()
}

/// What a chart plots.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ChartKind {
    /// |F|(t), peaks marked.
    ForceMagnitude,
    /// F_x, F_y, F_z.
    ForceComponents,
    /// |M|(t), peaks marked.
    MomentMagnitude,
    /// rho_x, rho_y, rho_z.
    ActuatorPositions,
    /// rho_x', rho_y', rho_z'.
    ActuatorSpeeds,
    /// f_x, f_y, f_z: what the actuators exert, gravity included.
    ActuatorForces,
    /// f_i rho_i' per actuator.
    ActuatorPowers,
}

impl ChartKind {
    /// Every chart, in the order the app offers them.
    pub const ALL: [ChartKind; 7] = [
        ChartKind::ForceMagnitude,
        ChartKind::ForceComponents,
        ChartKind::MomentMagnitude,
        ChartKind::ActuatorPositions,
        ChartKind::ActuatorSpeeds,
        ChartKind::ActuatorForces,
        ChartKind::ActuatorPowers,
    ];

    /// What the app's chart toggles say.
    pub fn short_name(self) -> &'static str {
        match self {
            ChartKind::ForceMagnitude => "|F|",
            ChartKind::ForceComponents => "F x, y, z",
            ChartKind::MomentMagnitude => "|M|",
            ChartKind::ActuatorPositions => "actuator positions",
            ChartKind::ActuatorSpeeds => "actuator speeds",
            ChartKind::ActuatorForces => "actuator forces",
            ChartKind::ActuatorPowers => "actuator powers",
        }
    }

    /// The axis label, with its unit; also the chart's id.
    pub fn title(self) -> &'static str {
        match self {
            ChartKind::ForceMagnitude => "shaking force |F| [N]",
            ChartKind::ForceComponents => "force components [N]",
            ChartKind::MomentMagnitude => "shaking moment |M| [N m]",
            ChartKind::ActuatorPositions => "actuators rho [m]",
            ChartKind::ActuatorSpeeds => "actuator speeds [m/s]",
            ChartKind::ActuatorForces => "actuator forces [N]",
            ChartKind::ActuatorPowers => "actuator powers [W]",
        }
    }

    /// x, y and z lines per case rather than one magnitude.
    fn has_components(self) -> bool {
        self.components(&Sample::default()).is_some()
    }

    fn components(self, sample: &Sample) -> Option<Vec3> {
        match self {
            ChartKind::ForceComponents => Some(sample.force_n),
            ChartKind::ActuatorPositions => Some(sample.actuators_m),
            ChartKind::ActuatorSpeeds => Some(sample.actuator_speed_mps),
            ChartKind::ActuatorForces => Some(sample.actuator_forces_n),
            ChartKind::ActuatorPowers => Some(sample.actuator_powers_w),
            ChartKind::ForceMagnitude | ChartKind::MomentMagnitude => None,
        }
    }

    fn magnitude(self, sample: &Sample) -> f64 {
        match self {
            ChartKind::MomentMagnitude => sample.moment_nm.norm(),
            _ => sample.force_n.norm(),
        }
    }

    fn peak(self, summary: &CaseSummary) -> Option<(f64, f64, &'static str)> {
        match self {
            ChartKind::ForceMagnitude => {
                Some((summary.peak_force_time_s, summary.peak_force_n, "N"))
            }
            ChartKind::MomentMagnitude => {
                Some((summary.peak_moment_time_s, summary.peak_moment_nm, "N m"))
            }
            _ => None,
        }
    }
}

/// Points drawn per line: more than a chart is pixels wide buys nothing but frame time.
const MAX_POINTS_PER_LINE: usize = 500;

/// Every k-th sample and the last one, so a line never has more than `MAX_POINTS_PER_LINE`.
fn thinned(samples: &[Sample]) -> impl Iterator<Item = &Sample> {
    let stride = samples.len().div_ceil(MAX_POINTS_PER_LINE).max(1);
    let last = samples.len().checked_sub(1).filter(|&i| i % stride != 0);
    samples
        .iter()
        .step_by(stride)
        .chain(last.and_then(|i| samples.get(i)))
}

const COMPONENT_STYLES: [(LineStyle, &str); 3] = [
    (LineStyle::Solid, "x"),
    (LineStyle::Dashed { length: 8.0 }, "y"),
    (LineStyle::Dotted { spacing: 5.0 }, "z"),
];

/// A magnitude whose spread is below this share of its size is drawn as "constant".
const CONSTANT_SPREAD: f64 = 1e-6;

/// Space above the data, as a share of its range, where the legend and the labels sit clear of
/// the curves.
const HEADROOM: f64 = 0.8;

/// How a magnitude curve is labelled: its peak, or its value when it does not vary (bang-bang
/// in COM space has |F| constant, and marking its "peak" at t = 0 would mislead).
#[derive(Debug, Clone, Copy, PartialEq)]
enum Extreme {
    Peak { time_s: f64, value: f64 },
    Constant { value: f64 },
}

impl Extreme {
    fn of(samples: &[Sample], kind: ChartKind, peak: (f64, f64)) -> Self {
        let (least, most) = samples
            .iter()
            .map(|s| kind.magnitude(s))
            .fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        let (time_s, value) = peak;
        if samples.len() > 1 && most - least <= CONSTANT_SPREAD * most.max(f64::MIN_POSITIVE) {
            Extreme::Constant { value }
        } else {
            Extreme::Peak { time_s, value }
        }
    }
}

/// Where a label goes so that it stays inside the plot: anchored on its left near the start,
/// on its right near the end.
fn label_anchor(time_s: f64, duration_s: f64) -> egui::Align2 {
    let share = if duration_s > 0.0 {
        time_s / duration_s
    } else {
        0.5
    };
    if share < 0.2 {
        egui::Align2::LEFT_BOTTOM
    } else if share > 0.8 {
        egui::Align2::RIGHT_BOTTOM
    } else {
        egui::Align2::CENTER_BOTTOM
    }
}

/// The value a magnitude chart shows at time `t_s` (the sample at or just before it).
fn value_at(samples: &[Sample], kind: ChartKind, t_s: f64) -> Option<f64> {
    let index = samples.partition_point(|s| s.t_s <= t_s).checked_sub(1)?;
    samples.get(index).map(|s| kind.magnitude(s))
}

/// One chart: what it plots, where the cursor is, and whether a click or drag scrubs time.
///
/// The bounds stay where the data puts them: dragging scrubs, the wheel does nothing, and only
/// Ctrl + wheel zooms (undone by `reset` or a double click), so a live demo cannot lose its
/// curves.
#[derive(Debug, Clone, Copy)]
pub struct Chart {
    kind: ChartKind,
    cursor_s: Option<f64>,
    height: f32,
    scrub: bool,
    reset: bool,
}

impl Chart {
    /// A chart of `kind`, 200 points tall, no cursor, not scrubbable.
    pub fn new(kind: ChartKind) -> Self {
        Self {
            kind,
            cursor_s: None,
            height: 200.0,
            scrub: false,
            reset: false,
        }
    }

    /// Draws the linked time cursor at `t_s`, with each case's value there.
    pub fn cursor(self, t_s: f64) -> Self {
        Self {
            cursor_s: Some(t_s),
            ..self
        }
    }

    /// The chart's height in points.
    pub fn height(self, height: f32) -> Self {
        Self { height, ..self }
    }

    /// A click or drag in the chart returns the time under the pointer.
    pub fn scrubbable(self) -> Self {
        Self {
            scrub: true,
            ..self
        }
    }

    /// Forgets any zoom this frame.
    pub fn reset_bounds(self, reset: bool) -> Self {
        Self { reset, ..self }
    }

    /// The lowest and highest value the chart plots, for the headroom.
    fn data_range(&self, cases: &[CaseSeries]) -> (f64, f64) {
        let kind = self.kind;
        cases
            .iter()
            .flat_map(|case| case.samples.iter())
            .fold((0.0_f64, 0.0_f64), |(lo, hi), s| match kind.components(s) {
                Some(v) => (lo.min(v.min()), hi.max(v.max())),
                None => (lo, hi.max(kind.magnitude(s))),
            })
    }

    /// Draws the chart; reports the time under a click or drag when it is scrubbable.
    pub fn show(self, ui: &mut egui::Ui, cases: &[CaseSeries]) -> ChartResponse {
        let kind = self.kind;
        let (low, high) = self.data_range(cases);
        let duration_s = cases
            .iter()
            .filter_map(|case| case.samples.last())
            .map(|s| s.t_s)
            .fold(0.0, f64::max);
        let mut plot = Plot::new(kind.title())
            .height(self.height)
            .legend(Legend::default())
            .x_axis_label(if kind.has_components() {
                "t [s]      lines: x solid, y dashed, z dotted"
            } else {
                "t [s]"
            })
            .y_axis_label(kind.title())
            .link_axis(egui::Id::unique("orthoglide time axis"), [true, false])
            .link_cursor(egui::Id::unique("orthoglide time cursor"), [true, false])
            .allow_drag(false)
            .allow_scroll(false)
            .allow_boxed_zoom(false)
            .allow_zoom(self.scrub)
            .include_y(low)
            .include_y(high + HEADROOM * (high - low));
        if self.reset {
            plot = plot.reset();
        }
        let response = plot.show(ui, |plot| {
            for case in cases {
                draw_case(plot, kind, case, duration_s);
            }
            if let Some(t_s) = self.cursor_s {
                draw_cursor(plot, kind, cases, t_s, duration_s);
            }
            // The release counts too: on a slow frame the last move and the release arrive
            // together, and the time must land where the pointer let go.
            let response = plot.response();
            let active = response.is_pointer_button_down_on()
                || response.drag_stopped()
                || response.clicked();
            plot.pointer_coordinate()
                .filter(|_| active)
                .map(|point| point.x)
        });
        let transform = &response.transform;
        let frame = *transform.frame();
        let bounds = transform.bounds();
        ChartResponse {
            scrubbed_s: if self.scrub { response.inner } else { None },
            time_axis: TimeAxis {
                left_x: transform.position_from_point_x(bounds.min()[0]),
                right_x: transform.position_from_point_x(bounds.max()[0]),
                middle_y: frame.center().y,
                start_s: bounds.min()[0],
                end_s: bounds.max()[0],
            },
        }
    }
}

/// Where a chart's time axis lies on screen: enough for a test to click at a given time.
/// Positions are in egui points here, in CSS pixels in the app's `summary()`.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct TimeAxis {
    /// The screen x of `start_s`.
    pub left_x: f32,
    /// The screen x of `end_s`.
    pub right_x: f32,
    /// A screen y inside the plot.
    pub middle_y: f32,
    /// The time at the plot's left edge.
    pub start_s: f64,
    /// The time at the plot's right edge.
    pub end_s: f64,
}

/// What a drawn chart reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartResponse {
    /// The time under a click or drag, for a scrubbable chart.
    pub scrubbed_s: Option<f64>,
    /// The chart's time axis on screen.
    pub time_axis: TimeAxis,
}

/// A case's curves and its peak (or constant) label.
fn draw_case(plot: &mut egui_plot::PlotUi, kind: ChartKind, case: &CaseSeries, duration_s: f64) {
    let colour = colour32(case.colour);
    if kind.has_components() {
        for (axis, (style, suffix)) in COMPONENT_STYLES.iter().enumerate() {
            let points: PlotPoints = thinned(case.samples)
                .filter_map(|s| kind.components(s).map(|v| [s.t_s, v[axis]]))
                .collect();
            // One legend entry per case: lines of the same name share it, and the axis label says
            // which style is which axis.
            plot.line(
                Line::new(case.name, points)
                    .id((case.name, *suffix))
                    .color(colour)
                    .style(*style)
                    .width(2.0),
            );
        }
        return;
    }
    let points: PlotPoints = case
        .samples
        .iter()
        .map(|s| [s.t_s, kind.magnitude(s)])
        .collect();
    plot.line(Line::new(case.name, points).color(colour).width(2.5));
    let Some((time_s, value, unit)) = kind.peak(case.summary) else {
        return;
    };
    let (marker_s, text) = match Extreme::of(case.samples, kind, (time_s, value)) {
        Extreme::Peak { time_s, value } => {
            plot.points(
                // Unnamed items stay out of the legend.
                Points::new("", vec![[time_s, value]])
                    .id(("peak", case.name))
                    .shape(MarkerShape::Diamond)
                    .radius(6.0)
                    .color(colour),
            );
            (time_s, format!("peak {value:.3} {unit}"))
        }
        // No point is the peak of a flat curve: the label sits near the start, out of the way
        // of the cursor.
        Extreme::Constant { value } => (0.03 * duration_s, format!("constant {value:.3} {unit}")),
    };
    plot.text(
        Text::new(
            "",
            PlotPoint::new(marker_s, value * 1.04),
            egui::RichText::new(text).strong(),
        )
        .id(("peak label", case.name))
        .anchor(label_anchor(marker_s, duration_s))
        .color(colour),
    );
}

/// The time cursor: thick and dark, so it does not read as a grid line, with each case's value
/// at the cursor on magnitude charts.
fn draw_cursor(
    plot: &mut egui_plot::PlotUi,
    kind: ChartKind,
    cases: &[CaseSeries],
    t_s: f64,
    duration_s: f64,
) {
    plot.vline(
        VLine::new("", t_s)
            .id("time cursor")
            .color(colour32(crate::scene::palette::TEXT))
            .width(3.0),
    );
    if kind.has_components() {
        return;
    }
    let values: Vec<(&CaseSeries, f64)> = cases
        .iter()
        .filter_map(|case| value_at(case.samples, kind, t_s).map(|v| (case, v)))
        .collect();
    let highest = values
        .iter()
        .map(|(_, v)| *v)
        .fold(f64::NEG_INFINITY, f64::max);
    for &(case, value) in &values {
        let colour = colour32(case.colour);
        plot.points(
            Points::new("", vec![[t_s, value]])
                .id(("cursor value", case.name))
                .radius(5.0)
                .color(colour),
        );
        let unit = kind.peak(case.summary).map_or("", |(_, _, unit)| unit);
        plot.text(
            Text::new(
                "",
                PlotPoint::new(t_s, value),
                egui::RichText::new(format!(" {value:.3} {unit} ")).strong(),
            )
            .id(("cursor label", case.name))
            .anchor(cursor_label_anchor(t_s, duration_s, value >= highest))
            .color(colour),
        );
    }
}

/// A cursor value's label: beside the cursor on the side with room (right of it in the first
/// half of the motion), the highest value's label above its point and the others below, so two
/// close values never write over each other.
fn cursor_label_anchor(t_s: f64, duration_s: f64, highest: bool) -> egui::Align2 {
    match (t_s > 0.5 * duration_s, highest) {
        (false, true) => egui::Align2::LEFT_BOTTOM,
        (false, false) => egui::Align2::LEFT_TOP,
        (true, true) => egui::Align2::RIGHT_BOTTOM,
        (true, false) => egui::Align2::RIGHT_TOP,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn thinning_keeps_both_ends_and_bounds_the_count() {
        for n in [0usize, 1, 2, 499, 500, 501, 1001, 100_000] {
            let samples: Vec<Sample> = (0..n)
                .map(|k| Sample {
                    t_s: k as f64,
                    ..Sample::default()
                })
                .collect();
            let kept: Vec<f64> = thinned(&samples).map(|s| s.t_s).collect();
            assert!(kept.len() <= MAX_POINTS_PER_LINE + 1, "{n}: {}", kept.len());
            if n > 0 {
                assert_eq!(kept.first(), Some(&0.0));
                assert_eq!(kept.last(), Some(&((n - 1) as f64)));
                assert!(kept.windows(2).all(|w| w[0] < w[1]));
            }
        }
    }

    fn flat_samples(values: &[f64]) -> Vec<Sample> {
        values
            .iter()
            .enumerate()
            .map(|(k, &v)| Sample {
                t_s: k as f64 * 0.1,
                force_n: Vec3::new(v, 0.0, 0.0),
                ..Sample::default()
            })
            .collect()
    }

    #[test]
    fn a_flat_curve_is_constant_and_a_varying_one_has_a_peak() {
        let kind = ChartKind::ForceMagnitude;
        let flat = flat_samples(&[1.314; 11]);
        assert_eq!(
            Extreme::of(&flat, kind, (0.0, 1.314)),
            Extreme::Constant { value: 1.314 }
        );
        let varying = flat_samples(&[0.0, 1.0, 1.9, 1.0, 0.0]);
        assert_eq!(
            Extreme::of(&varying, kind, (0.2, 1.9)),
            Extreme::Peak {
                time_s: 0.2,
                value: 1.9
            }
        );
    }

    #[test]
    fn close_cursor_values_are_labelled_apart() {
        let (high, low) = (
            cursor_label_anchor(0.3, 1.0, true),
            cursor_label_anchor(0.3, 1.0, false),
        );
        assert_eq!(high, egui::Align2::LEFT_BOTTOM);
        assert_eq!(low, egui::Align2::LEFT_TOP);
        assert_eq!(
            cursor_label_anchor(0.7, 1.0, true),
            egui::Align2::RIGHT_BOTTOM
        );
    }

    #[test]
    fn labels_near_the_ends_grow_inwards() {
        assert_eq!(label_anchor(0.0, 1.0), egui::Align2::LEFT_BOTTOM);
        assert_eq!(label_anchor(0.5, 1.0), egui::Align2::CENTER_BOTTOM);
        assert_eq!(label_anchor(0.97, 1.0), egui::Align2::RIGHT_BOTTOM);
    }

    #[test]
    fn the_cursor_reads_the_sample_at_or_before_it() {
        let samples = flat_samples(&[0.0, 1.0, 2.0, 3.0]);
        let kind = ChartKind::ForceMagnitude;
        assert_eq!(value_at(&samples, kind, 0.15), Some(1.0));
        assert_eq!(value_at(&samples, kind, 0.35), Some(3.0));
        assert_eq!(value_at(&samples, kind, -1.0), None);
    }
}
