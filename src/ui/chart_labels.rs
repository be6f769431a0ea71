//! Where a chart's peak and "constant" labels go: above their marker, clear of the cursor's
//! value labels, of each other and of the legend, inside the plot; and a flat curve's label where
//! no other curve crosses it.

use egui_plot::PlotPoint;

use super::chart_marks::{CursorValue, Extreme, PEAK_MARKER_RADIUS_PT};
use super::charts::{CaseSeries, ChartKind};
use super::plate_label::PlateLabel;
use super::{colour32, wording};
use crate::physics::Sample;

/// Which side of its curve a constant curve's label stands on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Above,
    Below,
}

/// Where along a constant curve at `value` its label goes (the time `peak_label_place` anchors
/// it at), and on which side: of a few places, near the start, the end, the middle, the quarters
/// and the eighths, above the curve and then below it, the first that is clear of the cursor and
/// that the fewest samples of the `others` curves cross. A sample crosses where it lies in the
/// label's time span (`width_s` wide) and within two label heights (`height`, the label and its
/// lift) of the curve on that side. Below is tried only where it stays above `floor` (the x
/// axis). Above near the start when nothing is clear: a quintic's two humps cross every place
/// above a bang-bang's constant force on a narrow chart, where below, under a hump, can be clear.
fn constant_label_place(
    kind: ChartKind,
    others: &[&[Sample]],
    (value, height, floor): (f64, f64, f64),
    width_s: f64,
    cursor: Option<CursorLabels>,
    duration_s: f64,
) -> (f64, Side) {
    let crossings = |(at_s, side): (f64, Side)| {
        let (from_s, to_s) = label_span_s(at_s, label_anchor(at_s, duration_s), width_s);
        let band = match side {
            Side::Above => value..=value + 2.0 * height,
            Side::Below => value - 2.0 * height..=value,
        };
        // Samples are in time order: only the label's span is looked at (this runs every frame).
        others
            .iter()
            .flat_map(|samples| {
                let first = samples.partition_point(|s| s.t_s < from_s);
                let end = samples.partition_point(|s| s.t_s <= to_s);
                &samples[first..end.max(first)]
            })
            .filter(|s| band.contains(&kind.magnitude(s)))
            .count()
    };
    let below_fits = value - 2.0 * height >= floor;
    [Side::Above, Side::Below]
        .into_iter()
        .filter(|&side| side == Side::Above || below_fits)
        .flat_map(|side| {
            [0.03, 0.97, 0.5, 0.25, 0.75, 0.375, 0.625, 0.125, 0.875]
                .map(|share| (share * duration_s, side))
        })
        // Clear of the cursor and of the times its value labels take, at this label's width (a
        // wide label on a narrow chart reached them from a place a fixed share away).
        .filter(|&(at_s, _)| {
            let (from_s, to_s) = label_span_s(at_s, label_anchor(at_s, duration_s), width_s);
            cursor.is_none_or(|cursor| {
                let (zone_from, zone_to) = cursor.span_s();
                !near_cursor(at_s, Some(cursor.t_s), duration_s)
                    && (to_s <= zone_from || from_s >= zone_to)
            })
        })
        .min_by_key(|&place| crossings(place))
        .unwrap_or((0.03 * duration_s, Side::Above))
}

/// A label's width in plot units, as egui_plot lays out its text (in the small text style): a
/// fixed share of the duration was too little on a narrow chart, where a constant label then
/// counted no crossing under text that a curve did cross.
pub(super) fn label_width_s(plot: &egui_plot::PlotUi, text: &str) -> f64 {
    let ctx = plot.ctx();
    let font = egui::TextStyle::Small.resolve(&ctx.global_style());
    let width_pt = ctx.fonts_mut(|fonts| {
        fonts
            .layout_no_wrap(text.to_owned(), font, egui::Color32::PLACEHOLDER)
            .size()
            .x
    });
    f64::from(width_pt) * plot.transform().dvalue_dpos()[0].abs()
}

/// A label's height in plot units: the small text the plates write, with its line spacing and
/// the plate's margin. (Measured on body text, a larger size, a low cursor value's label found
/// no room above and hung below the plot's edge.)
pub(super) fn label_height(plot: &egui_plot::PlotUi) -> f64 {
    let small_pt = plot
        .ctx()
        .global_style()
        .text_styles
        .get(&egui::TextStyle::Small)
        .map_or(10.5, |font| font.size);
    let height_pt = 1.3 * small_pt + 2.0 * super::plate_label::PLATE_PAD_PT;
    f64::from(height_pt) * plot.transform().dvalue_dpos()[1].abs()
}

/// `anchor` for a label `width_s` wide at `time_s`, turned to its left or right side where the
/// label would otherwise run out of `time_s_range` (the plot's): `label_anchor`'s fixed fifths
/// assume a label a fifth of the plot wide, and on a 1024 px screen's narrow chart a centred
/// "peak 0.04135 N m" lost its last letters at the right edge.
fn kept_inside(
    time_s: f64,
    anchor: egui::Align2,
    width_s: f64,
    time_s_range: (f64, f64),
) -> egui::Align2 {
    let (from_s, to_s) = label_span_s(time_s, anchor, width_s);
    let x = if to_s > time_s_range.1 {
        egui::Align::Max
    } else if from_s < time_s_range.0 {
        egui::Align::Min
    } else {
        return anchor;
    };
    egui::Align2([x, anchor.y()])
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

/// A peak this close to the cursor (as a share of the duration) would have its label written over
/// by the cursor's value.
const NEAR_CURSOR_SHARE: f64 = 0.15;
/// The room left between the cursor and a peak label moved out of its way.
const CURSOR_GAP_SHARE: f64 = 0.01;

/// Where the cursor's value labels stand in time: beside the cursor at `t_s`, to its right or
/// left, `width_s` wide (the widest of them, with its clearance from the line), from `from_s`.
/// The labels and everything kept off them (`peak_label_place`, `constant_label_place`,
/// `LabelRoom`) read their place from here.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct CursorLabels {
    pub(super) t_s: f64,
    pub(super) right: bool,
    width_s: f64,
    from_s: f64,
}

impl CursorLabels {
    /// Right of the cursor in the first half of the motion and left in the second, unless
    /// they would run past the plot's edge (`time_s`) there and fit on the other side: at the
    /// middle of a narrow chart, "peak 0.03282 N m" lost its unit at the right edge. Where they
    /// fit on neither, on the side with more room, moved in to end at the plot's edge (over the
    /// cursor's line, which the plates hide less than a cut unit would).
    pub(super) fn beside(t_s: f64, duration_s: f64, width_s: f64, time_s: (f64, f64)) -> Self {
        let (room_left, room_right) = (t_s - time_s.0, time_s.1 - t_s);
        let right = match (room_right >= width_s, room_left >= width_s) {
            (true, true) => t_s <= 0.5 * duration_s,
            (false, false) => room_right >= room_left,
            (fits_right, _) => fits_right,
        };
        let from_s = if right {
            t_s.min(time_s.1 - width_s)
        } else {
            (t_s - width_s).max(time_s.0)
        };
        Self {
            t_s,
            right,
            width_s,
            from_s,
        }
    }

    /// The times they take.
    pub(super) fn span_s(&self) -> (f64, f64) {
        (self.from_s, self.from_s + self.width_s)
    }
}

/// The share of the plot's width a label is assumed to need (as `label_anchor` does).
const LABEL_WIDTH_SHARE: f64 = 0.2;

/// Whether the cursor at `cursor_s` is close enough to `marker_s` to cover a label there.
pub(super) fn near_cursor(marker_s: f64, cursor_s: Option<f64>, duration_s: f64) -> bool {
    cursor_s.is_some_and(|t| (marker_s - t).abs() < NEAR_CURSOR_SHARE * duration_s)
}

/// Where a peak label goes: above its marker and inside the plot, or, with the cursor near, on
/// the cursor's other side so the cursor's value label cannot cover it. `None` when that side
/// has no room inside the plot: the cursor's own label then shows about the same value.
fn peak_label_place(
    marker_s: f64,
    cursor: Option<CursorLabels>,
    duration_s: f64,
) -> Option<(f64, egui::Align2)> {
    let Some(cursor) = cursor.filter(|c| near_cursor(marker_s, Some(c.t_s), duration_s)) else {
        return Some((marker_s, label_anchor(marker_s, duration_s)));
    };
    let t_s = cursor.t_s;
    let gap = CURSOR_GAP_SHARE * duration_s;
    let room = LABEL_WIDTH_SHARE * duration_s;
    if cursor.right {
        let x = marker_s.min(t_s - gap);
        (x >= room).then_some((x, egui::Align2::RIGHT_BOTTOM))
    } else {
        let x = marker_s.max(t_s + gap);
        (x <= duration_s - room).then_some((x, egui::Align2::LEFT_BOTTOM))
    }
}

/// A case's peak (or constant) label, on its plate: drawn after every case's curves, so that no
/// curve runs through its words.
pub(super) fn draw_label(plot: &mut egui_plot::PlotUi, case: &CaseSeries, label: PeakLabel) {
    plot.add(PlateLabel::new(
        ("peak label", case.name),
        PlotPoint::new(label.time_s, label.value),
        label.text,
        colour32(case.text_colour),
        label.anchor,
    ));
}

/// A case's peak (or constant) label and where it stands: its text, the time and value of its
/// anchor point, and the anchor.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct PeakLabel {
    text: String,
    time_s: f64,
    value: f64,
    anchor: egui::Align2,
    /// Its text's width in plot units.
    width_s: f64,
}

impl PeakLabel {
    /// The times it covers.
    fn span_s(&self) -> (f64, f64) {
        label_span_s(self.time_s, self.anchor, self.width_s)
    }

    /// Its lower edge, for a label `height` tall: its anchor's value, or a height under it for a
    /// label that hangs below its curve.
    fn bottom(&self, height: f64) -> f64 {
        match self.anchor.y() {
            egui::Align::Min => self.value - height,
            _ => self.value,
        }
    }
}

/// The times a label `width_s` wide covers when anchored at `time_s` by `anchor`.
fn label_span_s(time_s: f64, anchor: egui::Align2, width_s: f64) -> (f64, f64) {
    let left = match anchor.x() {
        egui::Align::Min => time_s,
        egui::Align::Center => time_s - 0.5 * width_s,
        egui::Align::Max => time_s - width_s,
    };
    (left, left + width_s)
}

/// Every case's peak (or constant) label on one chart, kept clear of the cursor's labels, of
/// each other and of the legend, `legend_pt` tall at the plot's top (`stack_labels`): once per
/// chart and frame, not once per case drawn. A case whose cursor value reads its peak gets
/// none: the cursor's label says "peak" for it.
pub(super) fn peak_labels(
    plot: &egui_plot::PlotUi,
    (kind, legend_pt): (ChartKind, f32),
    cases: &[CaseSeries],
    extremes: &[Option<Extreme>],
    duration_s: f64,
    cursor_values: Option<(&[CursorValue], CursorLabels)>,
) -> Vec<Option<PeakLabel>> {
    let cursor = cursor_values
        .and_then(|(values, labels)| CursorZone::around(labels, values.iter().map(|v| v.value)));
    let read_at_cursor: Vec<usize> = cursor_values
        .iter()
        .flat_map(|(values, _)| values.iter().filter(|v| v.reads_peak).map(|v| v.case_index))
        .collect();
    let placing = Placing {
        kind,
        duration_s,
        cursor: cursor.map(|zone| zone.labels),
    };
    let mut labels: Vec<Option<PeakLabel>> = cases
        .iter()
        .zip(extremes)
        .enumerate()
        .map(|(index, (case, extreme))| {
            if read_at_cursor.contains(&index) {
                // The cursor's label says it; moved aside, this one sat on the other curve.
                return None;
            }
            let others: Vec<&[Sample]> = cases
                .iter()
                .enumerate()
                .filter(|&(other, _)| other != index)
                .map(|(_, other)| other.samples)
                .collect();
            peak_label(plot, &placing, case, (*extreme)?, &others)
        })
        .collect();
    let bounds = plot.plot_bounds();
    let legend = f64::from(legend_pt) * plot.transform().dvalue_dpos()[1].abs();
    stack_labels(
        &mut labels,
        label_height(plot),
        bounds.max()[1] - legend,
        LabelRoom {
            time_s: (bounds.min()[0], bounds.max()[0]),
            cursor,
            duration_s,
        },
    );
    labels
}

/// What every label of a chart is placed against.
struct Placing {
    kind: ChartKind,
    duration_s: f64,
    cursor: Option<CursorLabels>,
}

/// A case's peak label above its marker (a constant curve's where no other curve crosses it),
/// or `None`: no peak on this chart, or no room beside the cursor.
fn peak_label(
    plot: &egui_plot::PlotUi,
    placing: &Placing,
    case: &CaseSeries,
    extreme: Extreme,
    others: &[&[Sample]],
) -> Option<PeakLabel> {
    let Placing {
        kind,
        duration_s,
        cursor,
    } = *placing;
    let (_, value, unit) = kind.peak(case.summary)?;
    let (marker_s, text, width_s, side) = match extreme {
        Extreme::Peak { time_s, value } => {
            let text = format!("peak {} {unit}", wording::measured(value));
            let width_s = label_width_s(plot, &text);
            (time_s, text, width_s, Side::Above)
        }
        // No point is the peak of a flat curve: the label goes where no other curve crosses it
        // and the cursor is not.
        Extreme::Constant { value } => {
            let text = format!("constant {} {unit}", wording::measured(value));
            let width_s = label_width_s(plot, &text);
            let floor = plot.plot_bounds().min()[1].max(0.0);
            let curve = (value, label_height(plot), floor);
            let (place, side) =
                constant_label_place(kind, others, curve, width_s, cursor, duration_s);
            (place, text, width_s, side)
        }
    };
    let (label_s, anchor) = peak_label_place(marker_s, cursor, duration_s)?;
    let bounds = plot.plot_bounds();
    let anchor = kept_inside(label_s, anchor, width_s, (bounds.min()[0], bounds.max()[0]));
    // Clear of the marker by screen points, not by a share of the value: the larger type of a
    // projector would otherwise sit on the diamond.
    let lift = (PEAK_MARKER_RADIUS_PT + 3.0) * plot.transform().dvalue_dpos()[1].abs();
    let (value, anchor) = match side {
        Side::Above => (value + lift, anchor),
        Side::Below => (value - lift, egui::Align2([anchor.x(), egui::Align::Min])),
    };
    Some(PeakLabel {
        width_s,
        text,
        time_s: label_s,
        value,
        anchor,
    })
}

/// Moves each label that would cover an earlier case's (their times overlap and they stand
/// less than a label's height apart: two peaks close together wrote "peak 1.240 N" over "peak
/// 1.533 N"), or that `room` does not hold (the cursor's value labels, the plot's time range).
/// It goes beside its marker, on its other side; otherwise a label's height above what it covers,
/// or above the cursor's labels; and where none of those stays under `top` (the plot's upper
/// bound less the legend), covers nothing and is held, it is left out: on a plate, a label
/// half under another read as "0365 N m".
fn stack_labels(labels: &mut [Option<PeakLabel>], height: f64, top: f64, room: LabelRoom) {
    // A hair under a height apart still counts as apart: a label just lifted a height above
    // another must not count as covering it again when rounding leaves them closer (2.291 +
    // 0.186 - 2.291 < 0.186), which once kept a frame lifting the same label for ever.
    let apart = 0.999 * height;
    let covers = |label: &PeakLabel, other: &PeakLabel| {
        let ((a0, a1), (b0, b1)) = (label.span_s(), other.span_s());
        a0 < b1 && b0 < a1 && (label.bottom(height) - other.bottom(height)).abs() < apart
    };
    for index in 0..labels.len() {
        let (earlier, rest) = labels.split_at_mut(index);
        let Some(label) = rest[0].clone() else {
            continue;
        };
        let covers_any = |label: &PeakLabel| earlier.iter().flatten().any(|o| covers(label, o));
        if room.holds(&label, height) && !covers_any(&label) {
            continue;
        }
        let fits = |moved: &PeakLabel| {
            room.holds(moved, height) && !covers_any(moved) && moved.bottom(height) + height <= top
        };
        let beside = [egui::Align::Max, egui::Align::Min, egui::Align::Center].map(|x| PeakLabel {
            anchor: egui::Align2([x, label.anchor.y()]),
            ..label.clone()
        });
        // Lifting past one label can bring it onto another: at most one lift per earlier
        // label, each a strict rise.
        let mut lifted = label.clone();
        for _ in 0..earlier.len() {
            let Some(covered) = earlier
                .iter()
                .flatten()
                .find(|other| covers(&lifted, other))
            else {
                break;
            };
            let rise = covered.bottom(height) + height - lifted.bottom(height);
            if rise.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                break;
            }
            lifted.value += rise;
        }
        let over_cursor = room.cursor.map(|cursor| {
            let mut over = label.clone();
            over.value += cursor.high + height - label.bottom(height);
            over
        });
        rest[0] = beside
            .into_iter()
            .chain([lifted])
            .chain(over_cursor)
            .find(|moved| fits(moved));
    }
}

/// Where the cursor's value labels stand: beside the cursor (`labels`), from a label's height
/// under the `low`er value at the cursor to a label's height over the `high`er one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct CursorZone {
    labels: CursorLabels,
    low: f64,
    high: f64,
}

impl CursorZone {
    /// The zone of labels placed as `labels` for the cursor's `values`; none without a value.
    pub(super) fn around(
        labels: CursorLabels,
        values: impl IntoIterator<Item = f64>,
    ) -> Option<Self> {
        let (low, high) = values
            .into_iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        (low <= high).then_some(Self { labels, low, high })
    }
}

/// Where a label may go: inside the plot's time range `time_s`, and off the cursor's labels.
#[derive(Debug, Clone, Copy, PartialEq)]
struct LabelRoom {
    time_s: (f64, f64),
    cursor: Option<CursorZone>,
    duration_s: f64,
}

impl LabelRoom {
    fn holds(&self, label: &PeakLabel, height: f64) -> bool {
        let (from_s, to_s) = label.span_s();
        let clear_of_cursor = self.cursor.is_none_or(|cursor| {
            let (zone_from, zone_to) = cursor.labels.span_s();
            let bottom = label.bottom(height);
            let apart_in_time = to_s <= zone_from || from_s >= zone_to;
            let apart_in_value =
                bottom >= cursor.high + height || bottom + height <= cursor.low - height;
            apart_in_time || apart_in_value
        });
        from_s >= self.time_s.0 && to_s <= self.time_s.1 && clear_of_cursor
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::chart_marks::cursor_label_anchor;
    use crate::ui::test_curves::force_curve;

    #[test]
    fn a_constant_curves_label_goes_where_no_other_curve_crosses_it() {
        // The other case's |F| humps as the quintic's does (1.86 N at t = 0.25 and 0.75), so it
        // crosses the band above a constant 1.314 N near the start and the end, not mid-way.
        let other = force_curve(|t_s| 1.86 * (2.0 * std::f64::consts::PI * t_s).sin().abs());
        // A constant 1.314 N, labels 0.143 N tall: the band above is 1.314..1.6 N, below
        // 1.028..1.314 N.
        let curve = (1.314, 0.143, 0.0);
        let kind = ChartKind::ForceMagnitude;
        // The cursor's labels as wide as this one, as in the reasoning below.
        let place = |others: &[&[Sample]], width_s, cursor_s: Option<f64>| {
            let cursor = cursor_s.map(|t_s| CursorLabels::beside(t_s, 1.0, width_s, (-0.1, 1.1)));
            constant_label_place(kind, others, curve, width_s, cursor, 1.0)
        };
        assert_eq!(place(&[&other], 0.2, None), (0.5, Side::Above));
        // Alone, it keeps its place near the start; with the cursor there, it moves on.
        assert_eq!(place(&[], 0.2, None), (0.03, Side::Above));
        assert_eq!(place(&[], 0.2, Some(0.05)), (0.97, Side::Above));
        // A label 0.3 s wide near the start (0.03..0.33) would reach the cursor's value labels
        // (0.3..0.6 with the cursor at 0.3 s), though its place is 0.27 s from the cursor.
        assert_eq!(place(&[], 0.3, Some(0.3)), (0.97, Side::Above));
        // The hump lies in the band above for t in [0.125, 0.164] and [0.336, 0.375] (sin(2 pi
        // t) in [0.706, 0.860]) and mirrored about 0.5, so a label 0.3 s wide is crossed above
        // at every place (centred mid-way it spans 0.35..0.65), by four samples or more. Below,
        // the band holds t in [0.093, 0.125] (sin in [0.553, 0.706]): near the start, 0.03..0.33,
        // three samples (t = 0.10, 0.11, 0.12) cross it, as few as anywhere.
        assert_eq!(place(&[&other], 0.3, None), (0.03, Side::Below));
        // Another curve at 1.5 N all along crosses every place above and none below.
        let level = force_curve(|_| 1.5);
        assert_eq!(place(&[&level], 0.2, None), (0.03, Side::Below));
        // Unless below would reach the x axis: a constant 0.2 N keeps its label above.
        let low = constant_label_place(kind, &[&level], (0.2, 0.143, 0.0), 0.2, None, 1.0);
        assert_eq!(low.1, Side::Above);
    }

    /// A plot of a 1 s motion, with egui_plot's margins on either side, and no cursor.
    const ROOM: LabelRoom = LabelRoom {
        time_s: (-0.1, 1.1),
        cursor: None,
        duration_s: 1.0,
    };

    /// The cursor at `t_s` with both cases' values at 1.0, its labels 0.2 s wide.
    fn cursor_at(t_s: f64) -> LabelRoom {
        LabelRoom {
            cursor: Some(CursorZone {
                labels: CursorLabels::beside(t_s, 1.0, 0.2, ROOM.time_s),
                low: 1.0,
                high: 1.0,
            }),
            ..ROOM
        }
    }

    #[test]
    fn a_label_that_would_cover_an_earlier_cases_is_lifted_above_it() {
        let label = |time_s: f64, value: f64| {
            Some(PeakLabel {
                text: "peak".to_string(),
                time_s,
                value,
                anchor: egui::Align2::CENTER_BOTTOM,
                width_s: 0.2,
            })
        };
        let height = 0.1;
        // As in the presentation snapshot: peaks of 1.533 N at 0.17 s and 1.240 N at 0.06 s
        // (0.11 s apart, closer than a label's width) and far enough down to overlap.
        let mut labels = vec![label(0.17, 1.55), label(0.06, 1.50), label(0.8, 1.5)];
        stack_labels(&mut labels, height, 3.0, ROOM);
        let values: Vec<f64> = labels.iter().flatten().map(|l| l.value).collect();
        assert_eq!(values[0], 1.55, "the first case's label stays");
        assert!(
            (values[1] - 1.65).abs() < 1e-12,
            "lifted above it: {}",
            values[1]
        );
        assert_eq!(values[2], 1.5, "a label elsewhere in time stays");
        // Beside before above: a label centred at 0.62 (0.52..0.72) covers one centred at 0.5
        // (0.4..0.6); anchored on its left it spans 0.62..0.82, clear of it, at its height.
        let mut labels = vec![label(0.5, 1.0), label(0.62, 1.0)];
        stack_labels(&mut labels, height, 3.0, ROOM);
        let moved = labels[1].clone().expect("kept");
        assert_eq!(
            (moved.anchor, moved.value, moved.time_s),
            (egui::Align2::LEFT_BOTTOM, 1.0, 0.62)
        );
        // Not where that leaves the plot: ending at 0.8 s it would cut 0.62..0.82 (and on its
        // right, 0.42..0.62, it covers the first), so it goes a height above instead.
        let mut labels = vec![label(0.5, 1.0), label(0.62, 1.0)];
        stack_labels(
            &mut labels,
            height,
            3.0,
            LabelRoom {
                time_s: (0.0, 0.8),
                ..ROOM
            },
        );
        let lifted = labels[1].clone().expect("kept");
        assert_eq!(lifted.anchor, egui::Align2::CENTER_BOTTOM);
        assert!((lifted.value - 1.1).abs() < 1e-12, "{}", lifted.value);
        // Nor into the cursor's value labels: with the cursor at 0.8 s (second half, so they
        // extend left of it over 0.6..0.8, from 0.9 to 1.1), 0.62..0.82 is taken and it goes a
        // height above the first label, to 1.1, clear of them.
        let mut labels = vec![label(0.5, 1.0), label(0.62, 1.0)];
        stack_labels(&mut labels, height, 3.0, cursor_at(0.8));
        let lifted = labels[1].clone().expect("kept");
        assert_eq!(lifted.anchor, egui::Align2::CENTER_BOTTOM);
        assert!((lifted.value - 1.1).abs() < 1e-12, "{}", lifted.value);
        // With it at 0.2 s instead (labels over 0.2..0.4), the left-anchored place is free.
        let mut labels = vec![label(0.5, 1.0), label(0.62, 1.0)];
        stack_labels(&mut labels, height, 3.0, cursor_at(0.2));
        assert_eq!(
            labels[1].as_ref().map(|l| l.anchor),
            Some(egui::Align2::LEFT_BOTTOM)
        );
        // A label alone that the cursor's labels would cover moves too: centred at 0.3 (0.2..0.4)
        // with the cursor at 0.25 (its labels over 0.25..0.45), it goes on its marker's left,
        // 0.1..0.3, still crossing them; on its right, 0.3..0.5, too; so above them, to 1.1.
        let mut labels = vec![label(0.3, 1.0)];
        stack_labels(&mut labels, height, 3.0, cursor_at(0.25));
        let moved = labels[0].clone().expect("kept");
        assert!((moved.value - 1.1).abs() < 1e-12, "{moved:?}");
        // And under a plot top at 1.15 there is no room above them: left out.
        let mut labels = vec![label(0.3, 1.0)];
        stack_labels(&mut labels, height, 1.15, cursor_at(0.25));
        assert_eq!(labels[0], None);
        // Three at one place stack up; a missing label is skipped.
        let mut labels = vec![label(0.5, 1.0), None, label(0.5, 1.0), label(0.52, 1.05)];
        stack_labels(&mut labels, height, 3.0, ROOM);
        let values: Vec<f64> = labels.iter().flatten().map(|l| l.value).collect();
        assert!(
            (values[1] - 1.1).abs() < 1e-12 && (values[2] - 1.2).abs() < 1e-12,
            "{values:?}"
        );
        // Rounding: 2.291 + 0.186 lies a hair under 0.186 above 2.291; the lift ends there.
        let mut labels = vec![label(0.5, 2.291), label(0.5, 2.291)];
        stack_labels(&mut labels, 0.186, 10.0, ROOM);
        assert_eq!(labels[1].as_ref().map(|l| l.value), Some(2.291 + 0.186));
        // Without room under the plot's top (and none beside), the label is left out rather than
        // cut or drawn half under the other.
        let mut labels = vec![label(0.17, 1.55), label(0.06, 1.50)];
        stack_labels(&mut labels, height, 1.7, ROOM);
        assert_eq!(labels[1], None);
        assert_eq!(labels[0].as_ref().map(|l| l.value), Some(1.55));
        // A constant label hung below its curve at 1.35 covers 1.25..1.35: a peak label standing
        // on 1.3 overlaps it and goes a height above its lower edge, to 1.35.
        let hung = label(0.5, 1.35).map(|l| PeakLabel {
            anchor: egui::Align2::CENTER_TOP,
            ..l
        });
        let mut labels = vec![hung, label(0.55, 1.3)];
        stack_labels(&mut labels, height, 3.0, ROOM);
        let lifted = labels[1].as_ref().map_or(0.0, |l| l.value);
        assert!((lifted - 1.35).abs() < 1e-12, "{lifted}");
    }

    #[test]
    fn a_label_that_would_run_out_of_the_plot_turns_to_its_other_side() {
        let centred = egui::Align2::CENTER_BOTTOM;
        // 0.4 wide centred at 0.79 would reach 0.99 > 0.95: anchored on its right instead.
        assert_eq!(
            kept_inside(0.79, centred, 0.4, (-0.05, 0.95)),
            egui::Align2::RIGHT_BOTTOM
        );
        assert_eq!(
            kept_inside(0.15, centred, 0.4, (-0.05, 1.05)),
            egui::Align2::LEFT_BOTTOM
        );
        assert_eq!(kept_inside(0.5, centred, 0.4, (0.0, 1.0)), centred);
        // The vertical side stays.
        assert_eq!(
            kept_inside(0.95, egui::Align2::CENTER_TOP, 0.2, (0.0, 1.0)),
            egui::Align2::RIGHT_TOP
        );
    }

    #[test]
    fn a_peak_label_near_the_cursor_moves_to_the_side_its_value_label_leaves_free() {
        let duration = 2.0;
        for cursor in [0.2, 0.7, 1.0, 1.3, 1.8] {
            let labels = CursorLabels::beside(cursor, duration, 0.1, (0.0, duration));
            let cursor_right = cursor_label_anchor(labels, true).x() == egui::Align::Min;
            for offset in [-0.25, -0.1, -0.02, 0.0, 0.02, 0.1, 0.25] {
                let marker = cursor + offset;
                let Some((x, anchor)) = peak_label_place(marker, Some(labels), duration) else {
                    // Left out only where the free side has no room for a label in the plot.
                    let free_side = if cursor_right {
                        cursor
                    } else {
                        duration - cursor
                    };
                    assert!(
                        free_side < 0.2 * duration + 0.15 * duration,
                        "{cursor} {marker}"
                    );
                    continue;
                };
                // Left-anchored text runs to the right of x, right-anchored text to its left.
                let label_runs_right = anchor.x() == egui::Align::Min;
                let near = (marker - cursor).abs() < 0.15 * duration;
                if near && cursor_right {
                    assert!(
                        !label_runs_right && x < cursor,
                        "{cursor} {marker}: {x} {anchor:?}"
                    );
                    assert!(x >= 0.2 * duration, "inside the plot");
                } else if near {
                    assert!(
                        label_runs_right && x > cursor,
                        "{cursor} {marker}: {x} {anchor:?}"
                    );
                    assert!(x <= 0.8 * duration, "inside the plot");
                } else {
                    assert_eq!(x, marker);
                }
            }
        }
        // Far from the cursor, or with none, a label stays over its marker.
        for cursor in [None, Some(1.9)] {
            let cursor = cursor.map(|t_s| CursorLabels::beside(t_s, duration, 0.1, (0.0, 2.0)));
            let place = peak_label_place(1.0, cursor, duration);
            assert_eq!(place, Some((1.0, egui::Align2::CENTER_BOTTOM)));
        }
    }

    #[test]
    fn the_cursors_labels_take_the_side_where_they_fit() {
        let plot = (-0.05, 1.05);
        // Room on both sides: right in the first half, left in the second.
        assert!(CursorLabels::beside(0.3, 1.0, 0.2, plot).right);
        assert!(!CursorLabels::beside(0.7, 1.0, 0.2, plot).right);
        // At the middle of a narrow chart a label 0.56 s wide has 0.55 s to the right and
        // 0.55 s to the left: neither fits, and the right has no less room. It ends at the
        // plot's edge, over the cursor by 0.01 s.
        let squeezed = CursorLabels::beside(0.5, 1.0, 0.56, plot);
        assert!(squeezed.right);
        let (from_s, to_s) = squeezed.span_s();
        assert!((from_s - 0.49).abs() < 1e-12 && (to_s - 1.05).abs() < 1e-12);
        // Just fitting on both sides (0.5 s left and 0.6 s right of 0.45): the half rule.
        assert!(CursorLabels::beside(0.45, 1.0, 0.5, plot).right);
        // At 0.52, 0.55 s wide: 0.53 s to the right does not hold it, 0.57 s to the left does.
        assert!(!CursorLabels::beside(0.52, 1.0, 0.55, plot).right);
        // In the first half but too wide for the right (0.4 s left there): left, where it fits.
        let turned = CursorLabels::beside(0.45, 1.0, 0.7, (-0.3, 0.85));
        assert!(!turned.right);
        assert_eq!(turned.span_s(), (0.45 - 0.7, 0.45));
        // In the second half but too wide for the left: right, from the cursor.
        let turned = CursorLabels::beside(0.6, 1.0, 0.7, (0.0, 1.4));
        assert!(turned.right);
        assert_eq!(turned.span_s().0, 0.6);
    }

    #[test]
    fn labels_near_the_ends_grow_inwards() {
        assert_eq!(label_anchor(0.0, 1.0), egui::Align2::LEFT_BOTTOM);
        assert_eq!(label_anchor(0.5, 1.0), egui::Align2::CENTER_BOTTOM);
        assert_eq!(label_anchor(0.97, 1.0), egui::Align2::RIGHT_BOTTOM);
    }
}
