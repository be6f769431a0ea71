//! The COM-space solver: residuals along paths, commanded COM reproduced, failures named.

mod common;

use orthoglide::physics::solver::{SolverSettings, newton_step_from_close_guess, solve_platform};
use orthoglide::physics::{
    CaseResult, CaseSpec, ComModel, MotionRequest, PhysicsError, Profile, RobotParams,
    SolveFailure, Vec3,
};
use proptest::prelude::*;

fn com_line(profile: Profile) -> CaseSpec {
    CaseSpec {
        mode: orthoglide::physics::PlanningMode::ComLine,
        profile,
    }
}

fn pose() -> impl Strategy<Value = Vec3> {
    (-0.12..0.12f64, -0.12..0.12f64, -0.12..0.12f64).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]
    #[test]
    fn residual_below_1e12_and_commanded_com_reproduced(from in pose(), to in pose()) {
        let params = RobotParams::default();
        let request = MotionRequest { from_m: from, to_m: to, duration_s: 0.8, samples: 201 };
        prop_assume!(request.validate(&params).is_ok());
        let case = CaseResult::simulate(&params, &request, &com_line(Profile::BangBang)).unwrap();
        let start = common::com_of_links(&params, common::ik(from), from);
        let end = common::com_of_links(&params, common::ik(to), to);
        for (k, sample) in case.samples.iter().enumerate() {
            prop_assert!(sample.solver_residual_m < 1e-12, "sample {k}: {}", sample.solver_residual_m);
            // Recompute the COM of the solved platform independently (eq. 1-3 and 7).
            let recomputed = common::com_of_links(&params, common::ik(sample.platform_m), sample.platform_m);
            let tau = sample.t_s / 0.8;
            let s = if tau < 0.5 { 2.0 * tau * tau } else { -1.0 + 4.0 * tau - 2.0 * tau * tau };
            let commanded = start + s * (end - start);
            prop_assert!((recomputed - commanded).norm() < 2e-12, "sample {k}");
        }
        // The solver lands on the requested end pose (the COM map is one-to-one along the path).
        prop_assert!((case.samples.last().unwrap().platform_m - to).amax() < 1e-9);
    }
}

#[test]
fn every_profile_in_com_line_mode_converges_on_the_paper_path() {
    let params = RobotParams::default();
    for profile in Profile::catalogue() {
        let case =
            CaseResult::simulate(&params, &MotionRequest::paper(), &com_line(profile)).unwrap();
        assert!(case.summary.max_solver_residual_m < 1e-12, "{profile}");
    }
}

#[test]
fn cold_start_from_far_away_still_converges() {
    let params = RobotParams::default();
    let model = ComModel::new(&params);
    let target_pose = Vec3::new(0.1, -0.1, 0.05);
    let target = model.com(&target_pose).unwrap();
    let solution = solve_platform(
        &model,
        &target,
        &Vec3::new(-0.1, 0.1, -0.1),
        &SolverSettings::default(),
    )
    .unwrap();
    assert!((solution.platform_m - target_pose).amax() < 1e-10);
    assert!(solution.iterations > 1);
}

#[test]
fn a_target_com_outside_the_reachable_set_is_an_error_not_a_clamp() {
    let params = RobotParams::default();
    let model = ComModel::new(&params);
    let far = Vec3::new(1.0, 1.0, 1.0);
    let failure =
        solve_platform(&model, &far, &Vec3::zeros(), &SolverSettings::default()).unwrap_err();
    assert!(
        matches!(
            failure,
            SolveFailure::LeftReachableSet { .. } | SolveFailure::NotConverged { .. }
        ),
        "{failure:?}"
    );
    assert_eq!(
        solve_platform(
            &model,
            &Vec3::new(f64::NAN, 0.0, 0.0),
            &Vec3::zeros(),
            &SolverSettings::default()
        ),
        Err(SolveFailure::NotFinite)
    );
}

#[test]
fn a_path_whose_com_line_leaves_the_workspace_names_the_sample() {
    // Both ends are reachable, but near this corner of the workspace (legs close to
    // perpendicular to their axes) the straight COM line leaves the image of the reachable set.
    let params = RobotParams::default();
    let request = MotionRequest {
        from_m: Vec3::new(-0.219, -0.176, -0.215),
        to_m: Vec3::new(-0.216, 0.043, -0.197),
        duration_s: 1.0,
        samples: 101,
    };
    request.validate(&params).unwrap();
    // The platform line between the same ends is fine: the reachable set is convex.
    CaseResult::simulate(&params, &request, &CaseSpec::PAPER[0]).unwrap();
    match CaseResult::simulate(&params, &request, &CaseSpec::PAPER[1]) {
        Err(PhysicsError::Solve { case, source }) => {
            assert_eq!(case.to_string(), "com-line/bang-bang");
            assert!(
                source.sample_index > 0 && source.sample_index < 100,
                "{source}"
            );
            assert!(
                source
                    .to_string()
                    .contains(&format!("sample {}", source.sample_index))
            );
        }
        other => panic!(
            "expected a solver failure, got {:?}",
            other.map(|c| c.summary)
        ),
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]
    /// The sampler's inlined step stands in for the full solver only where they agree exactly,
    /// and declines (so the full solver runs) where one step is not enough.
    #[test]
    fn the_one_step_fast_path_agrees_with_the_full_solver_or_declines(
        answer in pose(),
        offset in (-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64),
        scale_m in prop_oneof![Just(1e-9), Just(1e-7), Just(1e-5), Just(3e-2)],
    ) {
        let params = RobotParams::default();
        let model = ComModel::new(&params);
        let target = common::com_of_links(&params, common::ik(answer), answer);
        let guess = answer + scale_m * Vec3::new(offset.0, offset.1, offset.2);
        prop_assume!(orthoglide::physics::kinematics::evaluate(&params.geometry, &guess).is_ok());
        let settings = SolverSettings::default();
        let full = solve_platform(&model, &target, &guess, &settings);
        match newton_step_from_close_guess(&model, &target, &guess, &settings) {
            Some(fast) => {
                let full = full.expect("the full solver converges where one step does");
                prop_assert_eq!(fast, full);
                prop_assert!(fast.iterations <= 1);
                prop_assert!((fast.platform_m - answer).norm() < 1e-9);
            }
            None => {
                // Declining is right only where the full solver needs more than one step.
                if let Ok(full) = full {
                    prop_assert!(full.iterations > 1, "declined a one-step solve: {full:?}");
                }
            }
        }
    }
}

#[test]
fn a_guess_a_nanometre_off_is_solved_in_one_step() {
    let params = RobotParams::default();
    let model = ComModel::new(&params);
    let answer = Vec3::new(0.05, -0.03, 0.02);
    let target = common::com_of_links(&params, common::ik(answer), answer);
    let guess = answer + Vec3::new(1e-9, -2e-9, 5e-10);
    let fast = newton_step_from_close_guess(&model, &target, &guess, &SolverSettings::default())
        .expect("one step from 2 nm away");
    assert_eq!(fast.iterations, 1);
    assert!(fast.residual_m < 1e-12);
    assert!((fast.platform_m - answer).norm() < 1e-12);
}
