//! The payload panel's chart data: the comparison at each carried payload, under a plan that
//! knows the payload and under the panel's fixed plan, with the actuators worked out too.

use super::settings::Settings;
use crate::physics::sampling::Detail;
use crate::physics::sweep::{self, SweepAxis};
use crate::physics::{MotionRequest, PhysicsError};
use crate::ui::payload_chart::PayloadCurves;

/// Payloads charted, both ends included: a point every 0.1 kg over the default 2 kg.
const PAYLOAD_POINTS: usize = 21;
/// The chart spans at least this much payload, in kg: about twice the platform's mass.
const LEAST_TOP_KG: f64 = 2.0;

/// The curves for `settings`' motion and cases, the fixed plan made for `planned_kg`, each
/// motion sampled `samples` times; the span reaches past both the carried and the planned
/// payload, within `max_kg`.
pub(super) fn payload_curves(
    settings: &Settings,
    planned_kg: f64,
    samples: usize,
    max_kg: f64,
) -> Result<PayloadCurves, PhysicsError> {
    let carried_kg = settings.params.masses.payload_kg;
    let top_kg = (1.5 * carried_kg.max(planned_kg))
        .max(LEAST_TOP_KG)
        .min(max_kg);
    let payloads = sweep::linspace(0.0, top_kg, PAYLOAD_POINTS);
    let request = MotionRequest {
        samples,
        ..settings.request()
    };
    let mut planner = settings.params;
    planner.masses.payload_kg = planned_kg;
    // The actuators too (1.4 times the work of the loads alone, a millisecond at most here), so
    // that the chart switches between the map's quantities without working anything out again.
    let run = |fixed_plan| {
        sweep::sweep_with(
            &settings.params,
            fixed_plan,
            &request,
            &settings.cases,
            SweepAxis::Payload,
            &payloads,
            Detail::Full,
        )
    };
    Ok(PayloadCurves {
        informed: run(None)?,
        fixed_plan: run(Some(&planner))?,
        payloads_kg: payloads,
        carried_kg,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::summary::Figure;
    use crate::physics::{CaseSpec, Comparison, RobotParams};
    use crate::ui::heatmap::MapQuantity;

    fn paper_settings(carried_kg: f64) -> Settings {
        let mut settings = Settings::default();
        settings.params.masses.payload_kg = carried_kg;
        settings
    }

    #[test]
    fn each_point_is_the_comparison_run_with_that_payload() {
        let (samples, planned_kg) = (101, 0.0);
        let settings = paper_settings(0.3);
        let curves =
            payload_curves(&settings, planned_kg, samples, 10.0).expect("the paper's motion");
        assert_eq!(curves.payloads_kg.len(), PAYLOAD_POINTS);
        assert_eq!(curves.payloads_kg.first(), Some(&0.0));
        assert_eq!(curves.payloads_kg.last(), Some(&LEAST_TOP_KG));
        let request = MotionRequest {
            samples,
            ..settings.request()
        };
        let figures = [
            (MapQuantity::Force, Figure::PeakForce),
            (MapQuantity::Moment, Figure::PeakMoment),
            (MapQuantity::ActuatorPower, Figure::PeakActuatorPower),
        ];
        for (k, &payload_kg) in curves.payloads_kg.iter().enumerate().step_by(5) {
            let mut robot = RobotParams::default();
            robot.masses.payload_kg = payload_kg;
            let mut planner = robot;
            planner.masses.payload_kg = planned_kg;
            // The full simulation, every sample stored: another path through the library.
            let informed = Comparison::run(&robot, &request, &CaseSpec::PAPER).expect("solves");
            let fixed = Comparison::run_planned(
                &robot,
                &planner,
                &request,
                &CaseSpec::PAPER,
                crate::physics::Keep::Samples,
            )
            .expect("solves");
            for (quantity, figure) in figures {
                let [charted_informed, charted_fixed] = curves.percents(quantity);
                for (charted, simulated) in [
                    (charted_informed[k], informed.reduction_percent(1, figure)),
                    (charted_fixed[k], fixed.reduction_percent(1, figure)),
                ] {
                    let (charted, simulated) = (charted.expect("ok"), simulated.expect("ok"));
                    assert!(
                        (charted - simulated).abs() < 1e-9,
                        "{quantity:?} at {payload_kg} kg: {charted} against {simulated}"
                    );
                }
            }
        }
    }

    #[test]
    fn the_two_plans_meet_at_the_planned_payload_and_part_away_from_it() {
        let planned_kg = 0.5;
        let curves = payload_curves(&paper_settings(0.5), planned_kg, 101, 10.0)
            .expect("the paper's motion");
        let at = |kg: f64| {
            curves
                .payloads_kg
                .iter()
                .position(|&p| (p - kg).abs() < 1e-9)
                .expect("on the grid")
        };
        // A plan made for the payload carried is the plan that knows it, to the last bit.
        let k = at(planned_kg);
        let [informed_percent, fixed_plan_percent] = curves.percents(MapQuantity::Force);
        assert_eq!(informed_percent[k], fixed_plan_percent[k]);
        // Elsewhere the fixed plan's COM leaves its line, and its reduction differs.
        for kg in [0.0, 1.5] {
            let k = at(kg);
            let (informed, fixed) = (informed_percent[k], fixed_plan_percent[k]);
            assert!(
                (informed.expect("ok") - fixed.expect("ok")).abs() > 0.05,
                "{kg} kg: {informed:?} {fixed:?}"
            );
        }
    }

    #[test]
    fn the_span_reaches_past_the_carried_and_the_planned_payload_within_the_range() {
        let curves = payload_curves(&paper_settings(3.0), 0.0, 51, 10.0).expect("solves");
        assert_eq!(curves.payloads_kg.last(), Some(&4.5));
        let curves = payload_curves(&paper_settings(0.0), 8.0, 51, 10.0).expect("solves");
        assert_eq!(curves.payloads_kg.last(), Some(&10.0));
    }
}
