//! The COM-space solver: residuals along paths, commanded COM reproduced, failures named.

mod common;

use orthoglide::physics::solver::{SolverSettings, solve_platform};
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
            assert_eq!(case, "com-line/bang-bang");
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
