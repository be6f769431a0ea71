//! The comparison against the motion's duration: the loads' reductions stay, what the balance
//! costs the actuators does not (the weights they hold up do not scale with the speed).

use egui_plot::LineStyle;

use super::heatmap::MapQuantity;
use super::sweep_chart::{self, Curve, SweepChart, SweepChartResponse};
use crate::physics::sweep::SweepPoint;
use crate::units::three_figures;

/// Below this spread, in percentage points, a curve over the durations reads as flat: the
/// headline's own resolution (0.1 %) halved.
const FLAT_SPREAD_POINTS: f64 = 0.05;

/// The comparison at each duration, every case's peaks with the actuators', the COM line
/// planned for the robot as it is.
#[derive(Debug, Clone, PartialEq)]
pub struct DurationCurves {
    /// The durations charted, in s, ascending.
    pub durations_s: Vec<f64>,
    /// One point per duration.
    pub points: Vec<SweepPoint>,
    /// The motion's own duration, in s, which the chart marks.
    pub motion_duration_s: f64,
}

impl DurationCurves {
    /// How many durations fail.
    pub fn failed_points(&self) -> usize {
        sweep_chart::failed_points(&[&self.points])
    }

    /// What the curve of `quantity` says, in one sentence: the same at every duration, or how
    /// it changes from the shortest to the longest; None where nothing solved.
    pub fn lesson(&self, quantity: MapQuantity) -> Option<String> {
        let solved: Vec<(f64, f64)> = self
            .durations_s
            .iter()
            .zip(&self.points)
            .filter_map(|(&t, p)| Some((t, quantity.of(p)?)))
            .collect();
        let (&(first_s, first), &(last_s, last)) = (solved.first()?, solved.last()?);
        let (least, most) = solved
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &(_, v)| {
                (lo.min(v), hi.max(v))
            });
        let (first_s, last_s) = (seconds(first_s), seconds(last_s));
        let figure = quantity.figure();
        if most - least < FLAT_SPREAD_POINTS {
            // "every duration" only where every one ran through.
            let every = if self.failed_points() == 0 {
                "every duration"
            } else {
                "every duration that solves"
            };
            // Why flat, in the loads' own law: they follow the accelerations, 1/T^2. The
            // powers hold to one law only without gravity, so theirs are said to scale alike.
            let law = match quantity {
                MapQuantity::Force | MapQuantity::Moment => "as 1/T\u{b2}, as the accelerations do",
                MapQuantity::ActuatorPower => "alike with the duration",
            };
            return Some(format!(
                "{} at {every} from {first_s} to {last_s} s: both cases' {figure}s scale {law}.",
                quantity.worded(first)
            ));
        }
        let why = match quantity {
            // What does not scale: only gravity's share of the actuator forces.
            MapQuantity::ActuatorPower => {
                ": the inertial forces scale as 1/T\u{b2}, the weights the actuators hold up do not"
            }
            MapQuantity::Force | MapQuantity::Moment => "",
        };
        Some(format!(
            "{} at {first_s} s, {} at {last_s} s{why}.",
            quantity.worded(first),
            quantity.worded_as("", last).trim()
        ))
    }
}

/// A duration as the lesson writes it: three significant figures, as a click sets one ("0.25",
/// "3", "0.000437").
fn seconds(duration_s: f64) -> String {
    three_figures(duration_s)
}

/// The chart's caption.
pub fn caption(quantity: MapQuantity) -> String {
    format!(
        "{} against the motion's duration, the COM line planned for the robot as it is; the \
         dark line marks the motion's duration, and a click sets it",
        sweep_chart::caption_subject(quantity)
    )
}

/// The chart of `quantity`, `height_pt` tall, a dark line at the motion's duration. Reports the
/// duration clicked, in s.
pub fn show(
    ui: &mut egui::Ui,
    curves: &DurationCurves,
    quantity: MapQuantity,
    height_pt: f32,
) -> SweepChartResponse {
    let chart = SweepChart {
        id: "duration chart",
        x_label: "duration [s]",
        xs: &curves.durations_s,
        curves: vec![Curve {
            name: "the comparison",
            points: &curves.points,
            style: LineStyle::Solid,
        }],
        marked_x: curves.motion_duration_s,
    };
    sweep_chart::show(ui, &chart, quantity, height_pt)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::sweep::Status;
    use crate::ui::sweep_chart::tests::point_against_ten as point;

    #[test]
    fn a_flat_curve_is_the_same_at_every_duration_a_changing_one_says_from_what_to_what() {
        let curves = DurationCurves {
            durations_s: vec![0.25, 1.0, 3.0],
            points: vec![point(6.8, 11.6), point(6.8, 10.7), point(6.8, 10.5)],
            motion_duration_s: 1.0,
        };
        assert_eq!(
            curves.lesson(MapQuantity::Force).as_deref(),
            Some(
                "peak shaking force 32.0 % lower at every duration from 0.25 to 3 s: both \
                 cases' peak shaking forces scale as 1/T\u{b2}, as the accelerations do."
            )
        );
        assert_eq!(
            curves.lesson(MapQuantity::ActuatorPower).as_deref(),
            Some(
                "peak actuator power 16.0 % higher at 0.25 s, 5.0 % higher at 3 s: the \
                 inertial forces scale as 1/T\u{b2}, the weights the actuators hold up do not."
            )
        );
        // Without gravity the powers too scale alike, by their own law.
        let flat_power = DurationCurves {
            points: vec![point(6.8, 11.6); 3],
            ..curves.clone()
        };
        assert_eq!(
            flat_power.lesson(MapQuantity::ActuatorPower).as_deref(),
            Some(
                "peak actuator power 16.0 % higher at every duration from 0.25 to 3 s: both \
                 cases' peak actuator powers scale alike with the duration."
            )
        );
        let failed = DurationCurves {
            points: vec![
                SweepPoint {
                    status: Status::Singular,
                    peaks: Vec::new(),
                    error: Some("singular".into()),
                };
                3
            ],
            ..curves
        };
        assert_eq!(failed.failed_points(), 3);
        assert_eq!(failed.lesson(MapQuantity::Force), None);
    }
}
