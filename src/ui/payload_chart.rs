//! A small chart of what case 2 changes against case 1 as the carried payload varies: one
//! curve for a plan that knows the payload, one for a plan made for a fixed payload, and the
//! carried payload; of the shaking force, the moment or the actuators' power, as the map shows.

use egui_plot::{Line, LineStyle, Plot, PlotPoints, VLine};

use super::charts::with_value_ticks;
use super::colour32;
use super::heatmap::MapQuantity;
use crate::physics::sweep::{Status, SweepPoint};
use crate::scene::palette;
use crate::units::DisplayUnit;

/// The comparison at each payload under two plans, each point with every case's peaks (the
/// actuator power among them), so that switching the quantity charted works nothing out again.
#[derive(Debug, Clone, PartialEq)]
pub struct PayloadCurves {
    /// The payloads charted, in kg, ascending.
    pub payloads_kg: Vec<f64>,
    /// With the COM line planned for the payload carried, one point per payload.
    pub informed: Vec<SweepPoint>,
    /// With the COM line planned for the fixed plan's payload whatever is carried.
    pub fixed_plan: Vec<SweepPoint>,
    /// What the robot carries now, in kg.
    pub carried_kg: f64,
}

impl PayloadCurves {
    /// How many payloads fail under either plan.
    pub fn failed_points(&self) -> usize {
        self.informed
            .iter()
            .zip(&self.fixed_plan)
            .filter(|(a, b)| a.status != Status::Ok || b.status != Status::Ok)
            .count()
    }

    /// `quantity`'s reduction at each payload, in %, under the plan that knows the payload and
    /// under the fixed plan; None where a case fails there (or the figure was not worked out).
    pub fn percents(&self, quantity: MapQuantity) -> [Vec<Option<f64>>; 2] {
        let of = |points: &[SweepPoint]| points.iter().map(|p| quantity.of(p)).collect();
        [of(&self.informed), of(&self.fixed_plan)]
    }
}

/// How the chart's axis reads `quantity`: a load's reduction as "lower by", the actuators'
/// power, which the balance mostly raises, as "higher by" (the sign turned so that the curve
/// climbs with the cost).
fn axis_reading(quantity: MapQuantity) -> (&'static str, f64) {
    match quantity {
        MapQuantity::Force | MapQuantity::Moment => ("lower by [%]", 1.0),
        MapQuantity::ActuatorPower => ("higher by [%]", -1.0),
    }
}

/// The chart's caption: what is charted, against what, and which line is which plan.
pub fn caption(quantity: MapQuantity, planned_kg: &str) -> String {
    let what = match quantity {
        MapQuantity::Force | MapQuantity::Moment => format!("{} reduction", quantity.figure()),
        MapQuantity::ActuatorPower => {
            format!("How much higher the {} is", quantity.figure())
        }
    };
    let mut chars = what.chars();
    let what: String = chars
        .next()
        .map(|first| first.to_uppercase().chain(chars).collect())
        .unwrap_or_default();
    format!(
        "{what} against the payload carried: solid, a plan that knows it; dashed, the plan \
         made for {planned_kg}"
    )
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

/// The chart of `quantity`, `height_pt` tall, in case 2's colour: solid where the plan knows
/// the payload, dashed where it was made for the fixed one; a dark line at the carried payload.
pub fn show(ui: &mut egui::Ui, curves: &PayloadCurves, quantity: MapQuantity, height_pt: f32) {
    let colour = colour32(palette::case_colour(1));
    let text = colour32(palette::TEXT);
    let (axis_label, sign) = axis_reading(quantity);
    let [informed, fixed_plan] = curves.percents(quantity).map(|values| {
        values
            .into_iter()
            .map(|v| v.map(|p| sign * p))
            .collect::<Vec<_>>()
    });
    // Bounds on multiples of 5 %: a short chart has room for three labels, and the curves part
    // by a few points over a kilogram, which a span of their own would have made look a fall.
    let solved = || informed.iter().chain(&fixed_plan).flatten().copied();
    let low = 5.0 * (solved().fold(f64::INFINITY, f64::min) / 5.0).floor();
    let high = 5.0 * (solved().fold(f64::NEG_INFINITY, f64::max) / 5.0).ceil();
    let plot = with_value_ticks(
        Plot::new("payload chart").height(height_pt),
        ("carried payload [kg]", None),
        (axis_label.to_string(), DisplayUnit::base("%")),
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
                ("plan knows the payload", &informed, LineStyle::Solid),
                (
                    "plan for a fixed payload",
                    &fixed_plan,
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
    use crate::physics::sweep::CasePeaks;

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
        // A point's peaks for a baseline of 10 and case 2 at `value`: a reduction of
        // 100 (10 - value) / 10 %.
        let point = |value: Option<f64>| match value {
            Some(value) => SweepPoint {
                status: Status::Ok,
                peaks: [10.0, value]
                    .map(|peak| CasePeaks {
                        peak_force_n: peak,
                        peak_moment_nm: peak,
                        peak_actuator_power_w: Some(peak),
                    })
                    .to_vec(),
                error: None,
            },
            None => SweepPoint {
                status: Status::Unreachable,
                peaks: Vec::new(),
                error: Some("unreachable".into()),
            },
        };
        let curves = PayloadCurves {
            payloads_kg: kg.to_vec(),
            informed: [Some(7.0), Some(6.9), None, Some(7.1), Some(7.2)]
                .map(point)
                .to_vec(),
            fixed_plan: [Some(9.0), None, Some(9.0), Some(9.0), Some(11.0)]
                .map(point)
                .to_vec(),
            carried_kg: 0.5,
        };
        assert_eq!(curves.failed_points(), 2);
        let [informed, fixed_plan] = curves.percents(MapQuantity::ActuatorPower);
        let close = |a: Option<f64>, b: Option<f64>| match (a, b) {
            (Some(a), Some(b)) => (a - b).abs() < 1e-9,
            (a, b) => a == b,
        };
        let expected_informed = [Some(30.0), Some(31.0), None, Some(29.0), Some(28.0)];
        let expected_fixed = [Some(10.0), None, Some(10.0), Some(10.0), Some(-10.0)];
        for (got, expected) in informed.iter().zip(expected_informed) {
            assert!(close(*got, expected), "{got:?} against {expected:?}");
        }
        for (got, expected) in fixed_plan.iter().zip(expected_fixed) {
            assert!(close(*got, expected), "{got:?} against {expected:?}");
        }
    }

    #[test]
    fn the_caption_names_the_figure_charted_and_which_way_it_reads() {
        assert!(
            caption(MapQuantity::Force, "0 kg")
                .starts_with("Peak shaking force reduction against the payload carried")
        );
        assert!(
            caption(MapQuantity::ActuatorPower, "0.5 kg").starts_with(
                "How much higher the peak actuator power is against the payload carried"
            )
        );
        assert!(caption(MapQuantity::Moment, "0.5 kg").ends_with("the plan made for 0.5 kg"));
        assert_eq!(axis_reading(MapQuantity::ActuatorPower).0, "higher by [%]");
    }
}
