//! A small chart of the force reduction against the carried payload: one curve for a plan
//! that knows the payload, one for a plan made for a fixed payload, and the carried payload.

use egui_plot::{Line, LineStyle, Plot, PlotPoints, VLine};

use super::charts::with_value_ticks;
use super::colour32;
use crate::scene::palette;
use crate::units::DisplayUnit;

/// The peak force reduction of case 2 against case 1 at each payload, in %, under two plans;
/// None where a case does not solve at that payload.
#[derive(Debug, Clone, PartialEq)]
pub struct PayloadCurves {
    /// The payloads charted, in kg, ascending.
    pub payloads_kg: Vec<f64>,
    /// With the COM line planned for the payload carried.
    pub informed_percent: Vec<Option<f64>>,
    /// With the COM line planned for the fixed plan's payload whatever is carried.
    pub fixed_plan_percent: Vec<Option<f64>>,
    /// What the robot carries now, in kg.
    pub carried_kg: f64,
}

impl PayloadCurves {
    /// How many payloads fail under either plan.
    pub fn failed_points(&self) -> usize {
        self.informed_percent
            .iter()
            .zip(&self.fixed_plan_percent)
            .filter(|(a, b)| a.is_none() || b.is_none())
            .count()
    }
}

/// The runs of solved points of `values` against `payloads_kg`: a failed payload breaks the
/// line rather than joining its neighbours across it.
fn solved_runs(payloads_kg: &[f64], values: &[Option<f64>]) -> Vec<Vec<[f64; 2]>> {
    let mut runs: Vec<Vec<[f64; 2]>> = vec![Vec::new()];
    for (&kg, value) in payloads_kg.iter().zip(values) {
        match (value, runs.last_mut()) {
            (Some(percent), Some(run)) => run.push([kg, *percent]),
            (None, Some(run)) if !run.is_empty() => runs.push(Vec::new()),
            _ => {}
        }
    }
    runs.retain(|run| !run.is_empty());
    runs
}

/// The chart, `height_pt` tall, in case 2's colour: solid where the plan knows the payload,
/// dashed where it was made for the fixed one; a dark line at the carried payload.
pub fn show(ui: &mut egui::Ui, curves: &PayloadCurves, height_pt: f32) {
    let colour = colour32(palette::case_colour(1));
    let text = colour32(palette::TEXT);
    // Bounds on multiples of 5 %: a short chart has room for three labels, and the curves part
    // by a few points over a kilogram, which a span of their own would have made look a fall.
    let solved = || {
        curves
            .informed_percent
            .iter()
            .chain(&curves.fixed_plan_percent)
            .flatten()
            .copied()
    };
    let low = 5.0 * (solved().fold(f64::INFINITY, f64::min) / 5.0).floor();
    let high = 5.0 * (solved().fold(f64::NEG_INFINITY, f64::max) / 5.0).ceil();
    let plot = with_value_ticks(
        Plot::new("payload chart").height(height_pt),
        ("carried payload [kg]", None),
        ("lower by [%]".to_string(), DisplayUnit::base("%")),
    );
    let plot = if low.is_finite() && high.is_finite() {
        plot.include_y(low.min(high - 5.0)).include_y(high)
    } else {
        plot
    };
    plot.allow_drag(false)
        .allow_zoom(false)
        .allow_scroll(false)
        .allow_boxed_zoom(false)
        .show_y(false)
        .include_x(0.0)
        .show(ui, |plot| {
            for (name, values, style) in [
                (
                    "plan knows the payload",
                    &curves.informed_percent,
                    LineStyle::Solid,
                ),
                (
                    "plan for a fixed payload",
                    &curves.fixed_plan_percent,
                    LineStyle::Dashed { length: 8.0 },
                ),
            ] {
                for (k, run) in solved_runs(&curves.payloads_kg, values)
                    .into_iter()
                    .enumerate()
                {
                    plot.line(
                        Line::new(name, PlotPoints::from(run))
                            .id((name, k))
                            .color(colour)
                            .style(style)
                            .width(2.5)
                            .allow_band(false),
                    );
                }
            }
            plot.vline(
                VLine::new("carried", curves.carried_kg)
                    .id("carried payload")
                    .color(text)
                    .width(2.0),
            );
        });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_payload_breaks_the_line() {
        let kg = [0.0, 0.5, 1.0, 1.5, 2.0];
        let values = [Some(30.0), Some(31.0), None, Some(29.0), Some(28.0)];
        assert_eq!(
            solved_runs(&kg, &values),
            vec![
                vec![[0.0, 30.0], [0.5, 31.0]],
                vec![[1.5, 29.0], [2.0, 28.0]]
            ]
        );
        assert!(solved_runs(&kg, &[None; 5]).is_empty());
        let curves = PayloadCurves {
            payloads_kg: kg.to_vec(),
            informed_percent: values.to_vec(),
            fixed_plan_percent: vec![Some(1.0), None, Some(1.0), Some(1.0), Some(1.0)],
            carried_kg: 0.5,
        };
        assert_eq!(curves.failed_points(), 2);
    }
}
