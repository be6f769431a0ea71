//! What is drawn inside a chart: the curves, the peak markers, and the time cursor with each
//! case's value. Where the peak and constant labels go is `chart_labels`.

use egui_plot::{Line, LineStyle, MarkerShape, PlotPoint, PlotPoints, Points, VLine};

use super::chart_labels::{CursorLabels, label_height, label_width_s, near_cursor};
use super::charts::{CaseSeries, ChartKind};
use super::colour32;
use super::halo_label::HaloLabel;
use crate::physics::Sample;
use crate::units::DisplayUnit;

mod cursor_sides;

use cursor_sides::{LabelRoom, ValueLabel, place_beside};

/// Points drawn per line: more than a chart is pixels wide buys nothing but frame time.
const MAX_POINTS_PER_LINE: usize = 500;

/// How many samples apart the drawn points of `count` samples are.
pub(super) fn thinning_stride(count: usize) -> usize {
    count.div_ceil(MAX_POINTS_PER_LINE).max(1)
}

/// Every k-th sample and the last one, so a line never has more than `MAX_POINTS_PER_LINE`.
fn thinned(samples: &[Sample]) -> impl Iterator<Item = &Sample> {
    let stride = thinning_stride(samples.len());
    let last = samples.len().checked_sub(1).filter(|&i| i % stride != 0);
    samples
        .iter()
        .step_by(stride)
        .chain(last.and_then(|i| samples.get(i)))
}

const COMPONENT_STYLES: [(LineStyle, &str); 3] = [
    (LineStyle::Solid, "x"),
    (LineStyle::Dashed { length: 8.0 }, "y"),
    (LineStyle::Dotted { spacing: 6.0 }, "z"),
];

/// The peak's diamond, in points.
pub(super) const PEAK_MARKER_RADIUS_PT: f64 = 6.0;

/// A magnitude whose spread is below this share of its size is drawn as "constant".
const CONSTANT_SPREAD: f64 = 1e-6;

/// How a magnitude curve is labelled: its peak, or its value when it does not vary (bang-bang
/// in COM space has |F| constant, and marking its "peak" at t = 0 would mislead).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) enum Extreme {
    Peak { time_s: f64, value: f64 },
    Constant { value: f64 },
}

/// Each case's extreme on a magnitude chart (`None` on a component chart, or for a case without
/// a peak there), worked out once per chart: the marker, the peak label and the cursor use it.
pub(super) fn extremes(kind: ChartKind, cases: &[CaseSeries]) -> Vec<Option<Extreme>> {
    cases
        .iter()
        .map(|case| {
            let (time_s, value) = kind.peak(case.summary).filter(|_| !kind.has_components())?;
            Some(Extreme::of(case.samples, kind, (time_s, value)))
        })
        .collect()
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

/// How far a cursor value's label starts from the cursor, in points: the dot's 5 pt radius and a
/// little room.
const CURSOR_LABEL_CLEARANCE_PT: f64 = 8.0;

/// How far a cursor value's label stands above (or hangs below) its value, in points.
const CURSOR_LABEL_LIFT_PT: f64 = 3.0;

/// The value a magnitude chart shows at time `t_s`: on the drawn line, which joins the samples
/// straight, so the cursor's dot sits on the curve and the presentation readout says what the
/// dot marks (None before the first sample; the last sample's value after it).
pub fn value_at(samples: &[Sample], kind: ChartKind, t_s: f64) -> Option<f64> {
    let after = samples.partition_point(|s| s.t_s <= t_s);
    let before = samples.get(after.checked_sub(1)?)?;
    let Some(next) = samples.get(after) else {
        return Some(kind.magnitude(before));
    };
    let span_s = next.t_s - before.t_s;
    let fraction = if span_s > 0.0 {
        (t_s - before.t_s) / span_s
    } else {
        0.0
    };
    let (from, to) = (kind.magnitude(before), kind.magnitude(next));
    Some(from + (to - from) * fraction)
}

/// The width of the curves of the case drawn `order`-th of `count`: each drawn before the last
/// is wider than the one drawn over it, so that where two cases' curves coincide (the actuator
/// forces often do) the one below still shows as an edge on both sides.
pub(super) fn curve_width_pt(kind: ChartKind, order: usize, count: usize) -> f32 {
    let top_pt = if kind.has_components() { 2.0 } else { 2.5 };
    top_pt + 2.0 * count.saturating_sub(order + 1) as f32
}

/// The widest curve (the first drawn) at `plot`'s scale: its half width in values and its width
/// in seconds, which a label keeps clear of so that no curve grazes it.
pub(super) fn widest_curve_extent(
    plot: &egui_plot::PlotUi,
    kind: ChartKind,
    count: usize,
) -> (f64, f64) {
    let [per_pt_s, per_pt_value] = plot.transform().dvalue_dpos().map(f64::abs);
    let widest_pt = f64::from(curve_width_pt(kind, 0, count));
    (0.5 * widest_pt * per_pt_value, widest_pt * per_pt_s)
}

/// A case's curves, `width_pt` wide. Drawn as lines, not as egui_plot's bands: where a curve
/// has more than a sample per point of width, egui_plot draws each point's column as one
/// vertical bar from its lowest to its highest sample, widened by the line width, so a steep
/// stretch came out a hairline beside a flat one's full width.
pub(super) fn draw_case(
    plot: &mut egui_plot::PlotUi,
    kind: ChartKind,
    case: &CaseSeries,
    width_pt: f32,
) {
    let colour = colour32(case.colour);
    if kind.has_components() {
        for (axis, (style, suffix)) in COMPONENT_STYLES.iter().enumerate() {
            let points: PlotPoints = thinned(case.samples)
                .filter_map(|s| kind.components(s).map(|v| [s.t_s, v[axis]]))
                .collect();
            // egui_plot makes a dot's radius the line's width: at full width the dots of the
            // case below, 8 pt wide every 5 pt, ran into one chain of beads over the other's.
            let line_width_pt = if matches!(style, LineStyle::Dotted { .. }) {
                0.7 * width_pt
            } else {
                width_pt
            };
            // One legend entry per case: lines of the same name share it, and the axis label says
            // which style is which axis.
            plot.line(
                Line::new(case.name, points)
                    .id((case.name, *suffix))
                    .color(colour)
                    .style(*style)
                    .width(line_width_pt)
                    .allow_band(false),
            );
        }
        return;
    }
    let points: PlotPoints = case
        .samples
        .iter()
        .map(|s| [s.t_s, kind.magnitude(s)])
        .collect();
    plot.line(
        Line::new(case.name, points)
            .color(colour)
            .width(width_pt)
            .allow_band(false),
    );
}

/// A case's peak marker, drawn over the labels that have a place clear of the markers
/// (`charts::draw_labels_and_markers`).
pub(super) fn draw_peak_marker(
    plot: &mut egui_plot::PlotUi,
    case: &CaseSeries,
    extreme: Option<Extreme>,
) {
    if let Some(Extreme::Peak { time_s, value }) = extreme {
        plot.points(
            // Unnamed items stay out of the legend.
            Points::new("", vec![[time_s, value]])
                .id(("peak", case.name))
                .shape(MarkerShape::Diamond)
                .radius(PEAK_MARKER_RADIUS_PT as f32)
                .color(colour32(case.colour)),
        );
    }
}

/// The time cursor: thick and dark, so it does not read as a grid line. Drawn before the labels,
/// whose halos then interrupt the line rather than the line their words.
pub(super) fn draw_cursor_line(plot: &mut egui_plot::PlotUi, t_s: f64) {
    plot.vline(
        VLine::new("", t_s)
            .id("time cursor")
            .color(colour32(crate::scene::palette::TEXT))
            .width(3.0),
    );
}

/// One case's value at the cursor and the words of its label, if it has one.
pub(super) struct CursorValue<'a> {
    case: &'a CaseSeries<'a>,
    /// The case's place among the chart's cases.
    pub(super) case_index: usize,
    pub(super) value: f64,
    /// Whether the label says "peak", as the chart's own label of this case would where the
    /// cursor reads the peak (`cursor_reads_peak`): that label is then left out.
    pub(super) reads_peak: bool,
    /// None on a constant curve: its value is the same all along, and its "constant" label
    /// says it where no other curve crosses. Written beside the cursor, it had to stand where
    /// the cursor was, and a steep curve ran through "constant 1.314 N" there.
    text: Option<String>,
    /// Whether its label stands above its point (`cursor_labels` decides).
    above: bool,
}

impl CursorValue<'_> {
    /// Whether a label is written beside its dot.
    pub(super) fn labelled(&self) -> bool {
        self.text.is_some()
    }
}

/// Each case's value at the cursor at `t_s` on a magnitude chart (none on a chart of
/// components), its label in `unit` saying "peak" where the cursor reads the peak, and none on
/// a constant curve.
pub(super) fn cursor_values<'a>(
    (kind, unit): (ChartKind, DisplayUnit),
    cases: &'a [CaseSeries<'a>],
    extremes: &[Option<Extreme>],
    t_s: f64,
    duration_s: f64,
) -> Vec<CursorValue<'a>> {
    if kind.has_components() {
        return Vec::new();
    }
    cases
        .iter()
        .zip(extremes)
        .enumerate()
        .filter_map(|(case_index, (case, extreme))| {
            let value = value_at(case.samples, kind, t_s)?;
            let constant = matches!(extreme, Some(Extreme::Constant { .. }));
            let reads_peak = extreme.is_some_and(|peak| {
                cursor_reads_peak(case.samples, (kind, unit), peak, Some(t_s), duration_s)
            });
            let word = if reads_peak { "peak " } else { "" };
            let text = (!constant).then(|| format!("{word}{}", unit.write(value)));
            Some(CursorValue {
                case,
                case_index,
                value,
                reads_peak,
                text,
                above: true,
            })
        })
        .collect()
}

/// Where `values`' labels go beside the cursor at `t_s`: clear of the line, on a side where
/// they fit inside the plot, each above or below its point, where the curves cross them least
/// (`cursor_sides::place_beside`); each value's `above` is set here.
pub(super) fn cursor_labels(
    plot: &egui_plot::PlotUi,
    (kind, cases): (ChartKind, &[CaseSeries]),
    values: &mut [CursorValue],
    t_s: f64,
    duration_s: f64,
) -> CursorLabels {
    let [per_pt_s, per_pt_value] = plot.transform().dvalue_dpos().map(f64::abs);
    let bounds = plot.plot_bounds();
    let height = label_height(plot);
    let floor = bounds.min()[1].max(0.0);
    let highest = values
        .iter()
        .filter(|v| v.labelled())
        .map(|v| v.value)
        .fold(f64::NEG_INFINITY, f64::max);
    let labels: Vec<ValueLabel> = values
        .iter()
        .filter_map(|v| Some((v, v.text.as_ref()?)))
        .map(|(v, text)| {
            // Measured with every digit as 0 (a text face's digits are about one width): the
            // value changes every frame of a playback, and laying out a new text each frame only
            // to measure it cost 8.5 MB of wasm memory in the kiosk soak (13.1 MB before, 21.6
            // MB after).
            let template: String = text
                .chars()
                .map(|c| if c.is_ascii_digit() { '0' } else { c })
                .collect();
            ValueLabel {
                value: v.value,
                width_s: label_width_s(plot, &template),
                above_by_default: label_goes_above(v.value, highest, floor, height),
            }
        })
        .collect();
    let (curve_half_width, stroke_s) = widest_curve_extent(plot, kind, cases.len());
    let room = LabelRoom {
        height,
        lift: CURSOR_LABEL_LIFT_PT * per_pt_value,
        clearance_s: CURSOR_LABEL_CLEARANCE_PT * per_pt_s,
        curve_half_width,
        stroke_s,
        time_s: (bounds.min()[0], bounds.max()[0]),
        values: (floor, bounds.max()[1]),
    };
    let curves: Vec<&[Sample]> = cases.iter().map(|case| case.samples).collect();
    let placement = place_beside(kind, &curves, &labels, (t_s, duration_s), room);
    let labelled = values.iter_mut().filter(|v| v.labelled());
    for (value, above) in labelled.zip(placement.above) {
        value.above = above;
    }
    placement.labels
}

/// Each case's value at the cursor: a dot on its curve and its label on `labels`' side, above
/// or below its point as `cursor_labels` set.
pub(super) fn draw_cursor_values(
    plot: &mut egui_plot::PlotUi,
    values: &[CursorValue],
    labels: CursorLabels,
) {
    let t_s = labels.t_s;
    // Clear of the cursor's dot and of the thick cursor line, by screen points: a label
    // anchored at the point had its first digit under the dot.
    let clearance_s = CURSOR_LABEL_CLEARANCE_PT * plot.transform().dvalue_dpos()[0].abs();
    // And off its own curve: standing on the value, the text sat on the line (on the flat
    // bang-bang curve, all along it).
    let clear_y = CURSOR_LABEL_LIFT_PT * plot.transform().dvalue_dpos()[1].abs();
    let (from_s, to_s) = labels.span_s();
    let label_s = if labels.right {
        from_s + clearance_s
    } else {
        to_s - clearance_s
    };
    for CursorValue {
        case,
        value,
        text,
        above,
        ..
    } in values
    {
        plot.points(
            Points::new("", vec![[t_s, *value]])
                .id(("cursor value", case.name))
                .radius(5.0)
                .color(colour32(case.colour)),
        );
        let Some(text) = text else { continue };
        plot.add(HaloLabel::new(
            ("cursor label", case.name),
            PlotPoint::new(
                label_s,
                if *above {
                    value + clear_y
                } else {
                    value - clear_y
                },
            ),
            text.clone(),
            colour32(case.text_colour),
            cursor_label_anchor(labels, *above),
        ));
    }
}

/// Whether the cursor is at the peak of a curve with one (not a constant curve): near its
/// marker, where the peak label would be moved aside, and reading the same value to the digits
/// written. Its label then says "peak", and the peak's own label is not drawn: moved aside from
/// the cursor, it sat on the other case's curve. On a plateau far from the marker the cursor's
/// value may read as the peak too; there it stays a plain value, the peak labelled at its marker.
pub(super) fn cursor_reads_peak(
    samples: &[Sample],
    (kind, unit): (ChartKind, DisplayUnit),
    extreme: Extreme,
    cursor_s: Option<f64>,
    duration_s: f64,
) -> bool {
    let Extreme::Peak { time_s, value } = extreme else {
        return false;
    };
    near_cursor(time_s, cursor_s, duration_s)
        && cursor_s
            .and_then(|t_s| value_at(samples, kind, t_s))
            .is_some_and(|at_cursor| unit.write(at_cursor) == unit.write(value))
}

/// Whether a cursor value's label stands above its point by default: the highest value's does,
/// the others hang below so that two close values never write over each other, unless hanging
/// below would reach `floor` (the x axis) and the highest value is far enough above to leave
/// room: the highest's label starts above its own point, so a label of `label_height` above
/// `value` stays under it while the two values are a label's height apart.
fn label_goes_above(value: f64, highest: f64, floor: f64, label_height: f64) -> bool {
    value >= highest || (value - floor < label_height && highest - value >= label_height)
}

/// A cursor value's label: beside the cursor on `labels`' side, above or below its point.
pub(super) fn cursor_label_anchor(labels: CursorLabels, above: bool) -> egui::Align2 {
    match (!labels.right, above) {
        (false, true) => egui::Align2::LEFT_BOTTOM,
        (false, false) => egui::Align2::LEFT_TOP,
        (true, true) => egui::Align2::RIGHT_BOTTOM,
        (true, false) => egui::Align2::RIGHT_TOP,
    }
}

#[cfg(test)]
mod tests;
