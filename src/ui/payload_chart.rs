//! A small chart of what case 2 changes against case 1 as the carried payload varies: one
//! curve for a plan that knows the payload, one for a plan made for a fixed payload, and the
//! carried payload; of the shaking force, the moment or the actuators' power, as the map shows.

use egui_plot::LineStyle;

use super::heatmap::MapQuantity;
use super::sweep_chart::{self, Curve, SweepChart, SweepChartResponse};
use crate::physics::sweep::SweepPoint;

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
        sweep_chart::failed_points(&[&self.informed, &self.fixed_plan])
    }

    /// `quantity`'s reduction at each payload, in %, under the plan that knows the payload and
    /// under the fixed plan; None where a case fails there (or the figure was not worked out).
    pub fn percents(&self, quantity: MapQuantity) -> [Vec<Option<f64>>; 2] {
        let of = |points: &[SweepPoint]| points.iter().map(|p| quantity.of(p)).collect();
        [of(&self.informed), of(&self.fixed_plan)]
    }
}

/// The chart's caption: what is charted, against what, and which line is which plan.
pub fn caption(quantity: MapQuantity, planned_kg: &str) -> String {
    format!(
        "{} against the payload carried: solid, a plan that knows it; dashed, the plan made \
         for {planned_kg}; the dark line marks the payload carried, and a click sets it",
        sweep_chart::caption_subject(quantity)
    )
}

/// The chart of `quantity`, `height_pt` tall: solid where the plan knows the payload, dashed
/// where it was made for the fixed one; a dark line at the carried payload. Reports the payload
/// clicked, in kg.
pub fn show(
    ui: &mut egui::Ui,
    curves: &PayloadCurves,
    quantity: MapQuantity,
    height_pt: f32,
) -> SweepChartResponse {
    let chart = SweepChart {
        id: "payload chart",
        x_label: "carried payload [kg]",
        xs: &curves.payloads_kg,
        curves: vec![
            Curve {
                name: "plan knows the payload",
                points: &curves.informed,
                style: LineStyle::Solid,
            },
            Curve {
                name: "plan for a fixed payload",
                points: &curves.fixed_plan,
                style: LineStyle::Dashed { length: 8.0 },
            },
        ],
        marked_x: curves.carried_kg,
    };
    sweep_chart::show(ui, &chart, quantity, height_pt)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::sweep::Status;
    use crate::ui::sweep_chart::tests::point_against_ten;

    #[test]
    fn a_payload_fails_where_either_plan_fails_and_each_quantity_is_read_from_the_peaks() {
        let kg = [0.0, 0.5, 1.0, 1.5, 2.0];
        // Case 2 at `value` against a baseline of 10 (a reduction of 100 (10 - value) / 10 %),
        // or a failed point.
        let point = |value: Option<f64>| match value {
            Some(value) => point_against_ten(value, value),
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
    fn the_caption_names_the_figure_charted_and_the_fixed_plan() {
        assert!(
            caption(MapQuantity::Force, "0 kg")
                .starts_with("Peak shaking force reduction against the payload carried")
        );
        assert!(caption(MapQuantity::Moment, "0.5 kg").ends_with(
            "the plan made for 0.5 kg; the dark line marks the payload carried, and a click sets it"
        ));
    }
}
