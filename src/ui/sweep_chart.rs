//! A small chart of a one-dimensional sweep: case 2's change against case 1 at each swept
//! value (a payload, a duration), of the quantity the map shows, with the current value marked.

use egui_plot::{Line, LineStyle, Plot, PlotPoints, VLine};

use super::charts::with_value_ticks;
use super::colour32;
use super::heatmap::MapQuantity;
use crate::physics::sweep::{Status, SweepPoint};
use crate::scene::palette;
use crate::units::DisplayUnit;

/// One curve: the sweep's points under one plan, and how it is drawn.
pub struct Curve<'a> {
    /// Its name (and its id in the plot).
    pub name: &'static str,
    /// One point per swept value.
    pub points: &'a [SweepPoint],
    /// Solid, or dashed for a plan made for another robot.
    pub style: LineStyle,
}

/// What a sweep chart shows: the swept values, the curves over them, and the current value.
pub struct SweepChart<'a> {
    /// The plot's id.
    pub id: &'static str,
    /// The x axis' label with its unit ("carried payload [kg]").
    pub x_label: &'static str,
    /// The swept values, ascending, in the x axis' unit.
    pub xs: &'a [f64],
    /// The curves, each with one point per value.
    pub curves: Vec<Curve<'a>>,
    /// Where the line marking the current value goes, in the x axis' unit.
    pub marked_x: f64,
}

/// How the chart's axis reads `quantity`: a load's reduction as "lower by", the actuators'
/// power, which the balance mostly raises, as "higher by" (the sign turned so that the curve
/// climbs with the cost).
pub fn axis_reading(quantity: MapQuantity) -> (&'static str, f64) {
    match quantity {
        MapQuantity::Force | MapQuantity::Moment => ("lower by [%]", 1.0),
        MapQuantity::ActuatorPower => ("higher by [%]", -1.0),
    }
}

/// `quantity`'s figure as a caption begins a sentence with it: "Peak shaking force reduction",
/// "How much higher case 2's peak actuator power is than case 1's" (a bare "how much higher"
/// left a reader asking: than what?).
pub fn caption_subject(quantity: MapQuantity) -> String {
    let what = match quantity {
        MapQuantity::Force | MapQuantity::Moment => format!("{} reduction", quantity.figure()),
        MapQuantity::ActuatorPower => {
            format!(
                "How much higher case 2's {} is than case 1's,",
                quantity.figure()
            )
        }
    };
    let mut chars = what.chars();
    chars
        .next()
        .map(|first| first.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

/// How many swept values fail in any of `curves` (each one point per value).
pub fn failed_points(curves: &[&[SweepPoint]]) -> usize {
    let values = curves.iter().map(|points| points.len()).max().unwrap_or(0);
    (0..values)
        .filter(|&k| {
            curves
                .iter()
                .any(|points| points.get(k).is_none_or(|p| p.status != Status::Ok))
        })
        .count()
}

/// The runs of solved points of `values` against `xs`: a failed point breaks the line rather
/// than joining its neighbours across it.
fn solved_runs(xs: &[f64], values: &[Option<f64>]) -> Vec<Vec<[f64; 2]>> {
    let mut runs: Vec<Vec<[f64; 2]>> = vec![Vec::new()];
    for (&x, value) in xs.iter().zip(values) {
        match (value, runs.last_mut()) {
            (Some(percent), Some(run)) => run.push([x, *percent]),
            (None, Some(run)) if !run.is_empty() => runs.push(Vec::new()),
            _ => {}
        }
    }
    runs.retain(|run| !run.is_empty());
    runs
}

/// What the user did on a sweep chart, and where it is.
pub struct SweepChartResponse {
    /// The swept value under a click (or where a drag let go), in the x axis' unit and within
    /// the swept range: the
    /// caller sets it, as a click on a map cell sets the target. Not while a drag goes on: each
    /// value is a re-solve and a new map.
    pub clicked: Option<f64>,
    /// The plot's frame on screen, in points.
    pub plot_rect: egui::Rect,
}

/// The value axis's bounds for `values` (in %) and the step they are multiples of: 5 % where
/// the values span up to 10 %, so that curves that change by a few points over the sweep do not
/// look a fall on a span of their own; 10 % beyond, the step a short chart labels at such a span
/// (power 5.1 to 16.0 % higher over the durations, on bounds from 5 %, was labelled at 10 and 20
/// alone, nothing under the curve's low end). Over spans past about 20 % the chart labels every
/// 20 %, and the lowest bound may again be unlabelled.
fn bounds_percent(values: impl Iterator<Item = f64> + Clone) -> (f64, f64, f64) {
    let least = values.clone().fold(f64::INFINITY, f64::min);
    let most = values.fold(f64::NEG_INFINITY, f64::max);
    let step = if most - least > 10.0 { 10.0 } else { 5.0 };
    (
        step * (least / step).floor(),
        step * (most / step).ceil(),
        step,
    )
}

/// The chart of `quantity`, `height_pt` tall, in case 2's colour, a dark line at the marked
/// value; fixed bounds, as a live demo's charts keep.
pub fn show(
    ui: &mut egui::Ui,
    chart: &SweepChart,
    quantity: MapQuantity,
    height_pt: f32,
) -> SweepChartResponse {
    let colour = colour32(palette::case_colour(1));
    let text = colour32(palette::TEXT);
    let (axis_label, sign) = axis_reading(quantity);
    let values: Vec<Vec<Option<f64>>> = chart
        .curves
        .iter()
        .map(|curve| {
            curve
                .points
                .iter()
                .map(|p| quantity.of(p).map(|percent| sign * percent))
                .collect()
        })
        .collect();
    let (low, high, step) = bounds_percent(values.iter().flatten().flatten().copied());
    let plot = with_value_ticks(
        Plot::new(chart.id).height(height_pt),
        (chart.x_label, None),
        (axis_label.to_string(), DisplayUnit::base("%")),
    );
    let plot = if low.is_finite() && high.is_finite() {
        plot.include_y(low.min(high - step)).include_y(high)
    } else {
        plot
    };
    let response = plot
        .allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .show_y(false)
        .show(ui, |plot| {
            for (curve, values) in chart.curves.iter().zip(&values) {
                for (k, run) in solved_runs(chart.xs, values).into_iter().enumerate() {
                    plot.line(
                        Line::new(curve.name, PlotPoints::from(run))
                            .id((curve.name, k))
                            .color(colour)
                            .style(curve.style)
                            .width(2.5)
                            .allow_band(false),
                    );
                }
            }
            plot.vline(
                VLine::new("marked", chart.marked_x)
                    .id((chart.id, "marked"))
                    .color(text)
                    .width(2.0),
            );
            let response = plot.response();
            let chosen = response.clicked() || response.drag_stopped();
            plot.pointer_coordinate()
                .filter(|_| chosen)
                .map(|point| point.x)
        });
    SweepChartResponse {
        clicked: response.inner.and_then(|x| within(chart.xs, x)),
        plot_rect: *response.transform.frame(),
    }
}

/// `x` brought within the swept values' range; None where there are none.
fn within(xs: &[f64], x: f64) -> Option<f64> {
    let (&first, &last) = (xs.first()?, xs.last()?);
    Some(x.clamp(first, last))
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::physics::sweep::CasePeaks;

    /// A point whose baseline's peaks are all 10 and case 2's force and moment `load`, its
    /// power `power`: reductions of 100 (10 - x) / 10 %.
    pub(crate) fn point_against_ten(load: f64, power: f64) -> SweepPoint {
        SweepPoint {
            status: Status::Ok,
            peaks: vec![
                CasePeaks {
                    peak_force_n: 10.0,
                    peak_moment_nm: 10.0,
                    peak_actuator_power_w: Some(10.0),
                },
                CasePeaks {
                    peak_force_n: load,
                    peak_moment_nm: load,
                    peak_actuator_power_w: Some(power),
                },
            ],
            error: None,
        }
    }

    #[test]
    fn a_failed_point_breaks_the_line() {
        let xs = [0.0, 0.5, 1.0, 1.5, 2.0];
        let values = [Some(30.0), Some(31.0), None, Some(29.0), Some(28.0)];
        assert_eq!(
            solved_runs(&xs, &values),
            vec![
                vec![[0.0, 30.0], [0.5, 31.0]],
                vec![[1.5, 29.0], [2.0, 28.0]]
            ]
        );
        assert!(solved_runs(&xs, &[None; 5]).is_empty());
    }

    #[test]
    fn the_value_axis_ends_on_the_step_below_and_above_the_values() {
        // The payload's force reductions: a few points apart, on 5 % steps.
        assert_eq!(
            bounds_percent([29.2, 31.3, 32.1].into_iter()),
            (25.0, 35.0, 5.0)
        );
        // The durations' power increases, 5.1 to 16.0 %: on 10 % steps from 0, so that a tick
        // stands below the curve's low end.
        assert_eq!(
            bounds_percent([16.0, 9.0, 5.1].into_iter()),
            (0.0, 20.0, 10.0)
        );
        // A power that falls: the same rule on the other side of zero.
        assert_eq!(bounds_percent([-11.2, -3.0].into_iter()), (-15.0, 0.0, 5.0));
    }

    #[test]
    fn a_click_left_of_the_curves_is_their_first_value_and_an_empty_sweep_gives_none() {
        let xs = [0.25, 1.0, 3.0];
        assert_eq!(within(&xs, -0.1), Some(0.25));
        assert_eq!(within(&xs, 1.7), Some(1.7));
        assert_eq!(within(&xs, 9.0), Some(3.0));
        assert_eq!(within(&[], 1.0), None);
    }

    #[test]
    fn the_caption_names_the_figure_and_which_way_it_reads() {
        assert_eq!(
            caption_subject(MapQuantity::Force),
            "Peak shaking force reduction"
        );
        // Than what, said; the comma keeps "than case 1's against the payload" apart.
        assert_eq!(
            caption_subject(MapQuantity::ActuatorPower),
            "How much higher case 2's peak actuator power is than case 1's,"
        );
    }
}
