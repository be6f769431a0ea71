//! Where a chart's peak and "constant" labels go: above their marker, clear of the cursor's
//! value labels, of each other (`stacking`) and of the legend, inside the plot; and a flat
//! curve's label where no other curve crosses it (`constant`).

use egui_plot::PlotPoint;

use super::chart_marks::{self, CursorValue, Extreme, PEAK_MARKER_RADIUS_PT};
use super::charts::{CaseSeries, ChartKind};
use super::colour32;
use super::halo_label::HaloLabel;
use crate::physics::Sample;
use crate::units::DisplayUnit;

mod constant;
mod cursor_labels;
mod stacking;

pub(super) use cursor_labels::CursorLabels;

use constant::{ConstantCurve, LabelWidths, Side, constant_label_place};
use stacking::{CursorZone, Curves, LabelRoom, MarkerBox, stack_labels};

/// A label's width in plot units, as egui_plot lays out its text (in the small text style), with
/// its halo each side (as `label_height` counts it): a fixed share of the duration was too
/// little on a narrow chart, where a constant label then counted no crossing under text that a
/// curve did cross; without the halo, "peak 0.03282 N m" at the middle of a laptop's moment
/// chart ran 2 points past its edge.
pub(super) fn label_width_s(plot: &egui_plot::PlotUi, text: &str) -> f64 {
    let ctx = plot.ctx();
    let font = egui::TextStyle::Small.resolve(&ctx.global_style());
    let width_pt = ctx.fonts_mut(|fonts| {
        fonts
            .layout_no_wrap(text.to_owned(), font, egui::Color32::PLACEHOLDER)
            .size()
            .x
    }) + 2.0 * super::halo_label::HALO_PT;
    f64::from(width_pt) * plot.transform().dvalue_dpos()[0].abs()
}

/// A label's height in plot units: the small text the labels write, with its line spacing and
/// the halo. (Measured on body text, a larger size, a low cursor value's label found
/// no room above and hung below the plot's edge.)
pub(super) fn label_height(plot: &egui_plot::PlotUi) -> f64 {
    let small_pt = plot
        .ctx()
        .global_style()
        .text_styles
        .get(&egui::TextStyle::Small)
        .map_or(10.5, |font| font.size);
    let height_pt = 1.3 * small_pt + 2.0 * super::halo_label::HALO_PT;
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

/// The share of the plot's width a label is assumed to need (as `label_anchor` does).
const LABEL_WIDTH_SHARE: f64 = 0.2;

/// Whether the cursor at `cursor_s` is close enough to `marker_s` to cover a label there.
pub(super) fn near_cursor(marker_s: f64, cursor_s: Option<f64>, duration_s: f64) -> bool {
    cursor_s.is_some_and(|t| (marker_s - t).abs() < NEAR_CURSOR_SHARE * duration_s)
}

/// Where a peak label goes: above its marker and inside the plot, or, with the cursor near, on
/// the cursor's other side so the cursor's value label cannot cover it. Where that side has no
/// room inside the plot, over its marker after all: `stack_labels` then lifts it over the
/// cursor's labels or leaves it out. (Left out at once, a projector lost "peak 1.934 N" with
/// the cursor 0.07 s past it, reading 1.774 N.)
fn peak_label_place(
    marker_s: f64,
    cursor: Option<CursorLabels>,
    duration_s: f64,
) -> (f64, egui::Align2) {
    let over_marker = (marker_s, label_anchor(marker_s, duration_s));
    let Some(cursor) = cursor.filter(|c| near_cursor(marker_s, Some(c.t_s), duration_s)) else {
        return over_marker;
    };
    let t_s = cursor.t_s;
    let gap = CURSOR_GAP_SHARE * duration_s;
    let room = LABEL_WIDTH_SHARE * duration_s;
    let beside = if cursor.right {
        let x = marker_s.min(t_s - gap);
        (x >= room).then_some((x, egui::Align2::RIGHT_BOTTOM))
    } else {
        let x = marker_s.max(t_s + gap);
        (x <= duration_s - room).then_some((x, egui::Align2::LEFT_BOTTOM))
    };
    beside.unwrap_or(over_marker)
}

/// A case's peak (or constant) label, with its halo: drawn after every case's curves, so that no
/// curve runs through its words.
pub(super) fn draw_label(plot: &mut egui_plot::PlotUi, case: &CaseSeries, label: PeakLabel) {
    plot.add(HaloLabel::new(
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
    /// Whether it was placed with the peak markers left out of account (no place cleared
    /// them), and is drawn over them.
    over_markers: bool,
    /// Its lines of text: two for a constant curve's label that no other curve left room for on
    /// one.
    lines: u32,
}

impl PeakLabel {
    /// Whether it was placed without regard to the peak markers, and so is drawn after them
    /// to stay legible where it covers one.
    pub(super) fn over_markers(&self) -> bool {
        self.over_markers
    }

    /// The times it covers.
    fn span_s(&self) -> (f64, f64) {
        label_span_s(self.time_s, self.anchor, self.width_s)
    }

    /// Its lower edge, for lines `height` tall: its anchor's value, or its height under it for
    /// a label that hangs below its curve.
    fn bottom(&self, height: f64) -> f64 {
        match self.anchor.y() {
            egui::Align::Min => self.value - self.height(height),
            _ => self.value,
        }
    }

    /// Its upper edge, for lines `height` tall.
    fn top(&self, height: f64) -> f64 {
        self.bottom(height) + self.height(height)
    }

    /// Its height, for lines `height` tall (each with its halo: a little more than two lines
    /// take).
    fn height(&self, height: f64) -> f64 {
        f64::from(self.lines) * height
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
/// chart and frame, not once per case drawn. A case whose cursor value reads its peak gets none:
/// the cursor's label says "peak" for it.
pub(super) fn peak_labels(
    plot: &egui_plot::PlotUi,
    (kind, unit, legend_pt): (ChartKind, DisplayUnit, f32),
    cases: &[CaseSeries],
    extremes: &[Option<Extreme>],
    duration_s: f64,
    cursor_values: Option<(&[CursorValue], CursorLabels)>,
) -> Vec<Option<PeakLabel>> {
    let cursor = cursor_values.and_then(|(values, labels)| {
        let labelled = values.iter().filter(|v| v.labelled());
        CursorZone::around(labels, labelled.map(|v| v.value))
    });
    let read_at_cursor: Vec<usize> = cursor_values
        .iter()
        .flat_map(|(values, _)| values.iter().filter(|v| v.reads_peak).map(|v| v.case_index))
        .collect();
    let (curve_half_width, stroke_s) = chart_marks::widest_curve_extent(plot, kind, cases.len());
    let placing = Placing {
        kind,
        unit,
        duration_s,
        cursor: cursor.map(|zone| zone.labels),
        curve_half_width,
        stroke_s,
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
    let [per_pt_s, per_pt_value] = plot.transform().dvalue_dpos().map(f64::abs);
    let legend = f64::from(legend_pt) * per_pt_value;
    // A point's margin round each diamond.
    let marker_half_pt = PEAK_MARKER_RADIUS_PT + 1.0;
    let markers: Vec<MarkerBox> = extremes
        .iter()
        .flatten()
        .filter_map(|extreme| match *extreme {
            Extreme::Peak { time_s, value } => Some(MarkerBox {
                time_s,
                value,
                half_s: marker_half_pt * per_pt_s,
                half_value: marker_half_pt * per_pt_value,
            }),
            Extreme::Constant { .. } => None,
        })
        .collect();
    let samples: Vec<&[Sample]> = cases.iter().map(|case| case.samples).collect();
    stack_labels(
        &mut labels,
        label_height(plot),
        bounds.max()[1] - legend,
        LabelRoom {
            time_s: (bounds.min()[0], bounds.max()[0]),
            cursor,
            markers: &markers,
            curves: Curves {
                kind,
                samples: &samples,
                half_width: curve_half_width,
                stroke_s,
            },
        },
    );
    labels
}

/// What every label of a chart is placed against.
struct Placing {
    kind: ChartKind,
    /// The unit the labels write their values in.
    unit: DisplayUnit,
    duration_s: f64,
    cursor: Option<CursorLabels>,
    /// Half the widest curve's width, in values, and its width in seconds.
    curve_half_width: f64,
    stroke_s: f64,
}

/// A case's peak label above its marker (a constant curve's where no other curve crosses it),
/// or `None`: no peak on this chart.
fn peak_label(
    plot: &egui_plot::PlotUi,
    placing: &Placing,
    case: &CaseSeries,
    extreme: Extreme,
    others: &[&[Sample]],
) -> Option<PeakLabel> {
    let Placing {
        kind,
        unit,
        duration_s,
        cursor,
        ..
    } = *placing;
    // Only a magnitude chart has peaks to label.
    let (_, value) = kind.peak(case.summary)?;
    let (label_s, anchor, text, width_s, side, lines) = match extreme {
        Extreme::Peak { time_s, value } => {
            let text = format!("peak {}", unit.write(value));
            let width_s = label_width_s(plot, &text);
            let (label_s, anchor) = peak_label_place(time_s, cursor, duration_s);
            (label_s, anchor, text, width_s, Side::Above, 1)
        }
        // No point is the peak of a flat curve: the label goes where no other curve crosses it
        // and the cursor is not (so it is not moved from the cursor's way as a peak's is).
        Extreme::Constant { value } => {
            let (word, figure) = ("constant", unit.write(value));
            let widths = LabelWidths {
                one_line_s: label_width_s(plot, &format!("{word} {figure}")),
                two_lines_s: label_width_s(plot, word).max(label_width_s(plot, &figure)),
            };
            let curve = ConstantCurve {
                value,
                height: label_height(plot),
                floor: plot.plot_bounds().min()[1].max(0.0),
                curve_half_width: placing.curve_half_width,
                stroke_s: placing.stroke_s,
            };
            let place = constant_label_place(kind, others, curve, widths, cursor, duration_s);
            let anchor = egui::Align2([place.anchor_x, egui::Align::Max]);
            let (text, width_s) = if place.lines == 2 {
                (format!("{word}\n{figure}"), widths.two_lines_s)
            } else {
                (format!("{word} {figure}"), widths.one_line_s)
            };
            (place.time_s, anchor, text, width_s, place.side, place.lines)
        }
    };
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
        over_markers: false,
        lines,
    })
}

#[cfg(test)]
mod tests;
