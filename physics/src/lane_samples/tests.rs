//! Tests of the lanes' samples against the scalar sampler's, stored against streamed.

use super::*;
use crate::lanes::on_every_level;
use crate::plan::PlanningMode;
use crate::sampling;

/// The scalar sampler's samples of a case (the lanes not taken).
fn scalar_samples(params: &RobotParams, request: &MotionRequest, case: &CaseSpec) -> Vec<Sample> {
    let mut samples = Vec::with_capacity(request.samples);
    sampling::for_each_scalar_sample(params, params, request, case, |s| samples.push(*s))
        .expect("the motion is reachable");
    samples
}

/// `fill_samples` on one instruction set.
fn fill_on<S: Simd>(
    simd: S,
    params: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    samples: &mut [Sample],
) -> Option<()> {
    let mut writer = SampleWriter::new(params, Store::Slice(samples));
    lane_sampler::run(simd, params, params, request, case, &mut writer)
}

/// Both paper cases and a diagonal motion with the quintic on the COM line, through the lanes
/// on one instruction set.
fn lane_runs<S: Simd>(simd: S) -> Vec<(CaseSpec, MotionRequest, Option<Vec<Sample>>)> {
    let params = RobotParams::default();
    let paper = MotionRequest::paper();
    let diagonal = MotionRequest {
        from_m: Vec3::new(-0.05, 0.03, 0.02),
        to_m: Vec3::new(0.06, -0.04, 0.07),
        samples: 333,
        ..paper
    };
    let [quintic, bang_bang] = CaseSpec::PAPER;
    let com_quintic = CaseSpec {
        mode: PlanningMode::ComLine,
        ..quintic
    };
    let com_bang_bang = CaseSpec {
        mode: PlanningMode::ComLine,
        ..bang_bang
    };
    [
        (quintic, paper),
        (bang_bang, paper),
        (quintic, diagonal),
        (com_quintic, diagonal),
        (com_bang_bang, paper),
    ]
    .into_iter()
    .map(|(case, request)| {
        let mut samples = vec![Sample::default(); request.samples];
        let filled = fill_on(simd, &params, &request, &case, &mut samples);
        (case, request, filled.map(|()| samples))
    })
    .collect()
}

#[test]
fn on_the_platform_line_every_field_is_the_scalar_samplers_to_the_last_bit() {
    let params = RobotParams::default();
    for (set, runs) in on_every_level!(lane_runs) {
        for (case, request, samples) in runs {
            if case.mode != PlanningMode::PlatformLine {
                continue;
            }
            let samples = samples.unwrap_or_else(|| panic!("{set} {case}: the lanes ran"));
            assert_eq!(
                samples,
                scalar_samples(&params, &request, &case),
                "{set} {case}"
            );
        }
    }
}

#[test]
fn on_the_com_line_the_samples_meet_the_scalar_ones_within_the_solver_tolerance() {
    let params = RobotParams::default();
    for (set, runs) in on_every_level!(lane_runs) {
        for (case, request, samples) in runs {
            if case.mode != PlanningMode::ComLine {
                continue;
            }
            let samples = samples.unwrap_or_else(|| panic!("{set} {case}: the lanes ran"));
            let scalar = scalar_samples(&params, &request, &case);
            for (k, (lane, scalar)) in samples.iter().zip(&scalar).enumerate() {
                let at = format!("{set} {case} sample {k}");
                // The commanded motion is computed the same way in both: bit for bit.
                assert_eq!(lane.t_s, scalar.t_s, "{at}");
                assert_eq!(lane.com_m, scalar.com_m, "{at}");
                assert_eq!(lane.com_velocity_mps, scalar.com_velocity_mps, "{at}");
                assert_eq!(lane.force_n, scalar.force_n, "{at}");
                // Both poses are within 1e-12 m of the same COM target through a map whose
                // inverse is a few times unity: they agree to a few 1e-12 m.
                assert!((lane.platform_m - scalar.platform_m).amax() < 1e-11, "{at}");
                assert!(
                    (lane.actuators_m - scalar.actuators_m).amax() < 1e-11,
                    "{at}"
                );
                assert!(lane.solver_residual_m < 1e-12, "{at}");
                // The rates follow from the pose through smooth maps: relative 1e-9.
                let close = |a: Vec3, b: Vec3, what: &str| {
                    let scale = b.amax().max(1e-3);
                    assert!((a - b).amax() < 1e-9 * scale, "{at} {what}: {a} vs {b}");
                };
                close(
                    lane.platform_velocity_mps,
                    scalar.platform_velocity_mps,
                    "p'",
                );
                close(lane.platform_accel_mps2, scalar.platform_accel_mps2, "p''");
                close(lane.actuator_speed_mps, scalar.actuator_speed_mps, "rho'");
                close(
                    lane.actuator_accel_mps2,
                    scalar.actuator_accel_mps2,
                    "rho''",
                );
                close(lane.moment_nm, scalar.moment_nm, "M");
                close(lane.actuator_forces_n, scalar.actuator_forces_n, "f");
                close(lane.actuator_powers_w, scalar.actuator_powers_w, "P");
            }
        }
    }
}

#[test]
fn simulate_stores_on_the_platform_line_what_the_scalar_sampler_streams() {
    // Through the public entry and the run-time choice of instruction set, with a profile
    // the lanes evaluate lane by lane and sample counts that leave a partial last group, or
    // make the first group the last (fewer samples than lanes, or one more).
    let params = RobotParams::default();
    let case = CaseSpec {
        profile: crate::profile::Profile::Cycloidal,
        ..CaseSpec::PAPER[0]
    };
    for samples in [2, 3, 5, 6, 57] {
        let request = MotionRequest {
            samples,
            ..MotionRequest::paper()
        };
        let mut stored = Vec::new();
        sampling::simulate_into(&params, &request, &case, &mut stored).expect("reachable");
        assert_eq!(
            stored,
            scalar_samples(&params, &request, &case),
            "{samples}"
        );
        assert_eq!(
            fill_samples(&params, &request, &case, &mut stored),
            Ok(()),
            "{samples}: the lanes ran"
        );
    }
}

/// Every sample `for_each_sample` hands out, in order.
fn streamed(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
) -> (Vec<Sample>, Result<(), crate::error::PhysicsError>) {
    let mut samples = Vec::new();
    let result =
        sampling::for_each_sample(robot, planner, request, case, sampling::Detail::Full, |s| {
            samples.push(*s)
        });
    (samples, result)
}

#[test]
fn on_the_com_line_a_stored_motion_is_the_streamed_one_to_the_last_bit() {
    // The app stores its motions and the CLI streams its own: their figures must agree.
    let params = RobotParams::default();
    let diagonal = MotionRequest {
        from_m: Vec3::new(-0.05, 0.03, 0.02),
        to_m: Vec3::new(0.06, -0.04, 0.07),
        // A partial last group: the stream must hand out the last sample once.
        samples: 1002,
        ..MotionRequest::paper()
    };
    for request in [MotionRequest::paper(), diagonal] {
        for profile in [
            crate::profile::Profile::BangBang,
            crate::profile::Profile::Quintic,
            crate::profile::Profile::Cycloidal,
        ] {
            let case = CaseSpec {
                mode: PlanningMode::ComLine,
                profile,
            };
            let mut stored = Vec::new();
            sampling::simulate_into(&params, &request, &case, &mut stored).expect("reachable");
            let (streamed, result) = streamed(&params, &params, &request, &case);
            assert!(result.is_ok(), "{case}: {result:?}");
            assert_eq!(stored.len(), request.samples, "{case}");
            assert_eq!(streamed, stored, "{case}");
        }
    }
}

#[test]
fn a_motion_the_lanes_cannot_run_or_do_not_take_is_left_to_the_scalar_sampler() {
    let params = RobotParams::default();
    let [quintic, bang_bang] = CaseSpec::PAPER;
    // The end lies beyond the x leg's reach (y^2 + z^2 > L^2 there).
    let unreachable = MotionRequest {
        to_m: Vec3::new(0.0, 0.25, 0.25),
        ..MotionRequest::paper()
    };
    let com_bang_bang = CaseSpec {
        mode: PlanningMode::ComLine,
        ..bang_bang
    };
    for case in [quintic, com_bang_bang] {
        let mut samples = vec![Sample::default(); unreachable.samples];
        assert_eq!(
            fill_samples(&params, &unreachable, &case, &mut samples),
            Err(0),
            "{case}"
        );
    }
    let mut wrong_length = vec![Sample::default(); 10];
    assert!(
        fill_samples(
            &params,
            &MotionRequest::paper(),
            &quintic,
            &mut wrong_length
        )
        .is_err()
    );
}
