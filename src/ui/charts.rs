//! egui_plot charts of a comparison: force, moment and actuators against a shared time axis.

use egui_plot::{Legend, Plot};

pub use super::chart_marks::value_at;

use super::{chart_labels, chart_marks, component_labels};
use crate::units::DisplayUnit;

mod kind;
mod layout;
mod time_scale;

pub use kind::ChartKind;
pub(crate) use layout::with_ticks as with_value_ticks;
pub use time_scale::SharedTimeScale;

use crate::physics::{CaseSummary, Sample};
use crate::scene::Colour;
use layout::{headroom_share, legend_height_pt, with_ticks, x_axis_label, y_axis_label};

/// One case as the charts see it.
#[derive(Debug, Clone, Copy)]
pub struct CaseSeries<'a> {
    /// The case in words (`COM line · bang-bang`), the legend entry.
    pub name: &'a str,
    /// The case's palette colour.
    pub colour: Colour,
    /// Its colour for text (darker where the palette colour is light).
    pub text_colour: Colour,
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
            name: &case.title,
            colour: crate::scene::palette::case_colour(index),
            text_colour: crate::scene::palette::case_text_colour(index),
            samples: &case.samples,
            summary: &case.summary,
        })
        .collect()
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
    legend: bool,
    time_scale_pt_per_s: Option<f64>,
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
            legend: true,
            time_scale_pt_per_s: None,
        }
    }

    /// No legend: for a chart whose cases are named in their colours beside it (a projector's
    /// headline, the line over the app's charts), so that a short or narrow plot keeps the top
    /// right for the peak labels and the curves.
    pub fn without_legend(self) -> Self {
        Self {
            legend: false,
            ..self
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

    /// Labels the time axis as a time axis `pt_per_s` points per second would be (none: by
    /// this chart's own), so that charts side by side, sharing their time axis, label the same
    /// instants; give the narrowest's, so that no label comes closer to the next than allowed.
    pub fn time_scale_pt_per_s(self, pt_per_s: Option<f64>) -> Self {
        Self {
            time_scale_pt_per_s: pt_per_s,
            ..self
        }
    }

    /// Forgets any zoom this frame.
    pub fn reset_bounds(self, reset: bool) -> Self {
        Self { reset, ..self }
    }

    /// Draws the chart; reports the time under a click or drag when it is scrubbable.
    pub fn show(self, ui: &mut egui::Ui, cases: &[CaseSeries]) -> ChartResponse {
        let kind = self.kind;
        let (low, high) = data_range(kind, cases);
        let unit = unit_for_range(kind, low, high);
        let duration_s = cases
            .iter()
            .filter_map(|case| case.samples.last())
            .map(|s| s.t_s)
            .fold(0.0, f64::max);
        let legend_rows = if self.legend { cases.len() } else { 0 };
        let legend_pt = if self.legend {
            legend_height_pt(legend_rows)
        } else {
            0.0
        };
        let mut plot = Plot::new(kind.quantity()).height(self.height);
        if self.legend {
            // Case order, as the headline's readout and the key list them (egui_plot sorts by
            // name, which put com-line/... first).
            plot = plot.legend(Legend::default().follow_insertion_order(true));
        }
        let mut plot = with_ticks(
            plot,
            (x_axis_label(ui, kind), self.time_scale_pt_per_s),
            (y_axis_label(ui, kind, unit, self.height), unit),
        )
        .link_axis(egui::Id::unique("orthoglide time axis"), [true, false])
        .link_cursor(egui::Id::unique("orthoglide time cursor"), [true, false])
        // The crosshair's vertical half shows where a click would scrub; its horizontal half
        // would stay across the plot wherever a presenter leaves the mouse, read as a threshold.
        .show_y(false)
        .allow_drag(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .allow_zoom(self.scrub)
        .include_y(low)
        .include_y(high + headroom_share(self.height, legend_rows) * (high - low));
        if self.reset {
            plot = plot.reset();
        }
        let extremes = chart_marks::extremes(kind, cases);
        let response = plot.show(ui, |plot| {
            let cursor = self.cursor_s.map(|t_s| {
                let mut values =
                    chart_marks::cursor_values((kind, unit), cases, &extremes, t_s, duration_s);
                let labels =
                    chart_marks::cursor_labels(plot, (kind, cases), &mut values, t_s, duration_s);
                (values, labels)
            });
            let labels = chart_labels::peak_labels(
                plot,
                (kind, unit, legend_pt),
                cases,
                &extremes,
                duration_s,
                cursor
                    .as_ref()
                    .map(|(values, labels)| (values.as_slice(), *labels)),
            );
            for (order, case) in cases.iter().enumerate() {
                let width_pt = chart_marks::curve_width_pt(kind, order, cases.len());
                chart_marks::draw_case(plot, kind, case, width_pt);
            }
            if let Some(t_s) = self.cursor_s {
                chart_marks::draw_cursor_line(plot, t_s);
            }
            component_labels::draw_letters(plot, kind, cases, legend_pt);
            // After every curve and the cursor's line, so that none runs through a label; the
            // cursor's values last.
            draw_labels_and_markers(plot, cases, labels, &extremes);
            if let Some((values, labels)) = &cursor {
                chart_marks::draw_cursor_values(plot, values, *labels);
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
                plot_height: frame.height(),
                start_s: bounds.min()[0],
                end_s: bounds.max()[0],
            },
        }
    }
}

/// The lowest and highest value a chart of `kind` plots (0 among them), for the headroom and
/// the unit.
fn data_range(kind: ChartKind, cases: &[CaseSeries]) -> (f64, f64) {
    cases
        .iter()
        .flat_map(|case| case.samples.iter())
        .fold((0.0_f64, 0.0_f64), |(lo, hi), s| match kind.components(s) {
            Some(v) => (lo.min(v.min()), hi.max(v.max())),
            None => (lo, hi.max(kind.magnitude(s))),
        })
}

fn unit_for_range(kind: ChartKind, low: f64, high: f64) -> DisplayUnit {
    DisplayUnit::for_values(kind.base_unit(), [low, high])
}

/// The unit a chart of `kind` writes its axis and values in for `cases`: prefixed where its
/// values are small (`DisplayUnit::for_largest`), so that a readout beside the chart can write
/// its figures as the chart does.
pub fn chart_unit(kind: ChartKind, cases: &[CaseSeries]) -> DisplayUnit {
    let (low, high) = data_range(kind, cases);
    unit_for_range(kind, low, high)
}

/// The cases' peak labels and markers. A label that found no place clear of the markers is
/// drawn over them, so that no diamond hides its digits; the others under them, whose halos
/// would otherwise hide another case's diamond on a crowded chart.
fn draw_labels_and_markers(
    plot: &mut egui_plot::PlotUi,
    cases: &[CaseSeries],
    labels: Vec<Option<chart_labels::PeakLabel>>,
    extremes: &[Option<chart_marks::Extreme>],
) {
    let (over_markers, under_markers): (Vec<_>, Vec<_>) = cases
        .iter()
        .zip(labels)
        .filter_map(|(case, label)| label.map(|label| (case, label)))
        .partition(|(_, label)| label.over_markers());
    for (case, label) in under_markers {
        chart_labels::draw_label(plot, case, label);
    }
    for (case, extreme) in cases.iter().zip(extremes) {
        chart_marks::draw_peak_marker(plot, case, *extreme);
    }
    for (case, label) in over_markers {
        chart_labels::draw_label(plot, case, label);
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
    /// The plot's height, without the axes' labels.
    pub plot_height: f32,
    /// The time at the plot's left edge.
    pub start_s: f64,
    /// The time at the plot's right edge.
    pub end_s: f64,
}

impl TimeAxis {
    /// How many points a second of time takes across the plot.
    pub fn pt_per_s(&self) -> f64 {
        f64::from(self.right_x - self.left_x) / (self.end_s - self.start_s)
    }
}

/// What a drawn chart reports.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChartResponse {
    /// The time under a click or drag, for a scrubbable chart.
    pub scrubbed_s: Option<f64>,
    /// The chart's time axis on screen.
    pub time_axis: TimeAxis,
}

#[cfg(test)]
mod tests;
