//! The duration panel's chart data: the comparison at each duration around the motion's own,
//! with the actuators worked out too.

use super::settings::Settings;
use crate::physics::param_table::{self, ParamId};
use crate::physics::sampling::Detail;
use crate::physics::sweep::{self, SweepAxis};
use crate::physics::{MotionRequest, PhysicsError};
use crate::ui::duration_chart::DurationCurves;

/// Durations charted, both ends included.
const DURATION_POINTS: usize = 23;
/// The span, as fractions of the motion's duration: from four times as fast to three times as
/// slow, where the actuators' cost of the paper's motion goes from about 16 % to 5 %.
const SPAN_OF_DURATION: (f64, f64) = (0.25, 3.0);

/// The span charted around a motion of `duration_s`: from a quarter of it to three times it,
/// within the duration's range, first and last in s.
pub(super) fn span_around(duration_s: f64) -> (f64, f64) {
    let range = param_table::spec(ParamId::Duration).range;
    let clamp = |s: f64| s.clamp(range.low, range.high);
    (
        clamp(SPAN_OF_DURATION.0 * duration_s),
        clamp(SPAN_OF_DURATION.1 * duration_s),
    )
}

/// The curve for `settings`' motion and cases over `span_s` (first and last duration, in s),
/// each motion sampled `samples` times.
pub(super) fn duration_curves(
    settings: &Settings,
    span_s: (f64, f64),
    samples: usize,
) -> Result<DurationCurves, PhysicsError> {
    let durations_s = sweep::linspace(span_s.0, span_s.1, DURATION_POINTS);
    let request = MotionRequest {
        samples,
        ..settings.request()
    };
    let points = sweep::sweep_with(
        &settings.params,
        None,
        &request,
        &settings.cases,
        SweepAxis::Duration,
        &durations_s,
        Detail::Full,
    )?;
    Ok(DurationCurves {
        durations_s,
        points,
        motion_duration_s: settings.duration_s,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::summary::Figure;
    use crate::physics::{CaseSpec, Comparison, RobotParams};
    use crate::ui::heatmap::MapQuantity;

    #[test]
    fn each_point_is_the_paper_comparison_run_for_that_duration() {
        let samples = 101;
        let span_s = span_around(1.0);
        assert_eq!(span_s, (0.25, 3.0));
        let curves =
            duration_curves(&Settings::default(), span_s, samples).expect("the paper's motion");
        assert_eq!(curves.durations_s.len(), DURATION_POINTS);
        assert_eq!(curves.durations_s.first(), Some(&0.25));
        assert_eq!(curves.durations_s.last(), Some(&3.0));
        for (k, &duration_s) in curves.durations_s.iter().enumerate() {
            let request = MotionRequest {
                duration_s,
                samples,
                ..MotionRequest::paper()
            };
            // Every sample stored: another path through the library.
            let simulated = Comparison::run(&RobotParams::default(), &request, &CaseSpec::PAPER)
                .expect("solves");
            for (quantity, figure) in [
                (MapQuantity::Force, Figure::PeakForce),
                (MapQuantity::Moment, Figure::PeakMoment),
                (MapQuantity::ActuatorPower, Figure::PeakActuatorPower),
            ] {
                let charted = quantity.of(&curves.points[k]).expect("ok");
                let expected = simulated.reduction_percent(1, figure).expect("ok");
                assert!(
                    (charted - expected).abs() < 1e-9,
                    "{quantity:?} at {duration_s} s: {charted} against {expected}"
                );
            }
        }
    }

    #[test]
    fn without_gravity_the_actuators_cost_no_more_at_any_speed() {
        // Every force then is inertial, a^-2 in the duration, every speed a^-1: both cases'
        // powers scale alike, and the comparison is the same at every duration.
        let mut settings = Settings::default();
        settings.params.environment.gravity_mps2 = [0.0; 3];
        let curves = duration_curves(&settings, span_around(1.0), 101).expect("solves");
        let powers: Vec<f64> = curves
            .points
            .iter()
            .map(|p| p.actuator_power_reduction_percent().expect("ok"))
            .collect();
        let spread = powers.iter().fold(f64::NEG_INFINITY, |a, &b| a.max(b))
            - powers.iter().fold(f64::INFINITY, |a, &b| a.min(b));
        assert!(spread < 1e-6, "{powers:?}");
        // And a tiny motion's span stays within the duration's range.
        assert_eq!(span_around(2e-3).0, 1e-3);
        // With gravity, the fast end costs the actuators more than the slow one.
        let with_gravity =
            duration_curves(&Settings::default(), span_around(1.0), 101).expect("solves");
        let first = with_gravity.points[0].actuator_power_reduction_percent();
        let last = with_gravity.points[DURATION_POINTS - 1].actuator_power_reduction_percent();
        assert!(
            first.expect("ok") < last.expect("ok") - 5.0,
            "{first:?} {last:?}"
        );
    }
}
