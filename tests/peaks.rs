//! The peaks that maps and sweeps use (worked out four samples at a time) against the full
//! scalar simulation, over random motions, sample counts, profiles and mismatched payloads.

use orthoglide::physics::sweep::case_peaks;
use orthoglide::physics::{
    CaseResult, CaseSpec, Keep, MotionRequest, PlanningMode, Profile, RobotParams, Vec3,
};
use proptest::prelude::*;

fn pose() -> impl Strategy<Value = Vec3> {
    // Wide enough that some paths leave the reachable set.
    (-0.2..0.2f64, -0.2..0.2f64, -0.2..0.2f64).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

fn case() -> impl Strategy<Value = CaseSpec> {
    let mode = prop_oneof![
        Just(PlanningMode::PlatformLine),
        Just(PlanningMode::ComLine)
    ];
    let profile = prop_oneof![
        Just(Profile::Quintic),
        Just(Profile::BangBang),
        Just(Profile::Cycloidal),
        (0.05..0.5f64).prop_map(|accel_fraction| Profile::Trapezoidal { accel_fraction }),
    ];
    (mode, profile).prop_map(|(mode, profile)| CaseSpec { mode, profile })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(160))]
    #[test]
    fn the_peaks_are_those_of_the_full_simulation(
        from in pose(),
        to in pose(),
        case in case(),
        // Below 32 samples the motion is not split; 33 and 1002 leave a ragged last group.
        samples in prop_oneof![Just(2usize), Just(7), Just(31), Just(32), Just(33), Just(201), Just(1002)],
        duration_s in 0.3..2.0f64,
        carried_kg in prop_oneof![Just(0.0), 0.1..3.0f64],
    ) {
        let planner = RobotParams::default();
        let mut robot = planner;
        robot.masses.payload_kg = carried_kg;
        let request = MotionRequest { from_m: from, to_m: to, duration_s, samples };
        let full = CaseResult::run(&robot, &planner, &request, &case, Keep::Summary);
        match (case_peaks(&robot, &planner, &request, &case), full) {
            (Ok(peaks), Ok(full)) => {
                let summary = full.summary;
                // The same arithmetic on the same samples, except that the COM line's lanes
                // restart the solver on three stretches: their poses differ by the solver's
                // 1e-12 m tolerance, a relative change near 1e-11 in the loads (1e-9 allowed).
                // Where the plan knows the payload, the force is the commanded M S'': exact.
                let exact = case.mode == PlanningMode::PlatformLine;
                for (got, want) in [
                    (peaks.peak_force_n, summary.peak_force_n),
                    (peaks.peak_moment_nm, summary.peak_moment_nm),
                ] {
                    let allowed = if exact { 0.0 } else { 1e-9 * want };
                    prop_assert!((got - want).abs() <= allowed, "{case}: {got} vs {want}");
                }
                if carried_kg == 0.0 {
                    prop_assert_eq!(peaks.peak_force_n, summary.peak_force_n);
                }
            }
            (Err(lanes), Err(full)) => prop_assert_eq!(lanes.to_string(), full.to_string()),
            (lanes, full) => prop_assert!(
                false,
                "{case}: peaks {:?} but the simulation {:?}",
                lanes,
                full.map(|f| f.summary.peak_force_n)
            ),
        }
    }
}
