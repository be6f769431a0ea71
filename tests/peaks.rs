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
        // 2 and 7 make a single or a partial second group; 33 and 1002 a ragged last group.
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
                // The peaks' lanes and the full simulation's sample the same way, by the same
                // arithmetic: equal to the last bit, a payload the plan ignores or not.
                prop_assert_eq!(peaks.peak_force_n, summary.peak_force_n, "{}", case);
                prop_assert_eq!(peaks.peak_moment_nm, summary.peak_moment_nm, "{}", case);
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
