//! Maps and sweeps against the full simulation, the robot's symmetry, and a plan made for the
//! wrong payload against the COM's displacement worked out here by hand.

use std::collections::HashMap;

use orthoglide::physics::map::{MapSpec, Plane, map_plane, map_plane_with, map_volume};
use orthoglide::physics::sampling::Detail;
use orthoglide::physics::sweep::{self, Status, SweepAxis};
use orthoglide::physics::{
    CaseResult, CaseSpec, ComModel, Comparison, Keep, KinematicsError, MotionRequest, RobotParams,
    Vec3, kinematics,
};

fn request(samples: usize) -> MotionRequest {
    MotionRequest {
        samples,
        ..MotionRequest::paper()
    }
}

#[test]
fn every_map_cell_is_what_simulate_says_for_its_target() {
    let robot = RobotParams::default();
    // Wide enough for targets out of reach and paths that leave the reachable set.
    let spec = MapSpec {
        plane: Plane::Zx,
        at_m: 0.05,
        extent_m: 0.3,
        resolution: 13,
    };
    let from = Vec3::new(0.02, 0.05, -0.03);
    let motion = MotionRequest {
        from_m: from,
        ..request(101)
    };
    let cases = [
        CaseSpec::PAPER[0],
        CaseSpec::PAPER[1],
        "com-line/cycloidal".parse().unwrap(),
    ];
    let map = map_plane(&robot, &robot, &motion, &cases, &spec).unwrap();
    assert_eq!(map.cells.len(), 13 * 13);
    // Asked for the actuators too: the same cells, each with its peak actuator power.
    let with_actuators =
        map_plane_with(&robot, &robot, &motion, &cases, &spec, Detail::Full).unwrap();
    let mut seen: HashMap<Status, usize> = HashMap::new();
    for ((n, cell), full) in map.cells.iter().enumerate().zip(&with_actuators.cells) {
        assert_eq!(full.point.status, cell.point.status, "{:?}", cell.target_m);
        // Row-major, z across and x up for the zx plane, the offset on y.
        let (row, column) = (n / 13, n % 13);
        let coordinate = |k: usize| -0.3 + 0.6 * k as f64 / 12.0;
        let expected_target = Vec3::new(coordinate(row), 0.05, coordinate(column));
        assert!((cell.target_m - expected_target).amax() < 1e-15);
        *seen.entry(cell.point.status).or_default() += 1;
        let to_target = MotionRequest {
            to_m: cell.target_m,
            ..motion
        };
        let results: Result<Vec<_>, _> = cases
            .iter()
            .map(|case| CaseResult::simulate(&robot, &to_target, case))
            .collect();
        match results {
            Ok(results) => {
                assert_eq!(cell.point.status, Status::Ok, "{:?}", cell.target_m);
                for ((peaks, result), case) in cell.point.peaks.iter().zip(&results).zip(&cases) {
                    // The same lanes sample both (the peaks and `simulate`'s samples), by the
                    // same arithmetic: equal to the last bit on either line.
                    assert_eq!(peaks.peak_force_n, result.summary.peak_force_n, "{case}");
                    assert_eq!(
                        peaks.peak_moment_nm, result.summary.peak_moment_nm,
                        "{case}"
                    );
                    assert_eq!(peaks.peak_actuator_power_w, None);
                }
                for ((peaks, result), case) in full.point.peaks.iter().zip(&results).zip(&cases) {
                    assert_eq!(peaks.peak_force_n, result.summary.peak_force_n, "{case}");
                    assert_eq!(peaks.peak_moment_nm, result.summary.peak_moment_nm);
                    // The largest |f_i rho_i'| over the stored samples, taken here.
                    let stored_w = result
                        .samples
                        .iter()
                        .map(|s| s.actuator_powers_w.amax())
                        .fold(0.0, f64::max);
                    assert_eq!(peaks.peak_actuator_power_w, Some(stored_w), "{case}");
                }
                let (baseline_w, last_w) = (
                    full.point.peaks[0].peak_actuator_power_w.unwrap(),
                    full.point.peaks[2].peak_actuator_power_w.unwrap(),
                );
                let expected = 100.0 * (baseline_w - last_w) / baseline_w;
                let got = full.point.actuator_power_reduction_percent().unwrap();
                assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
                assert_eq!(cell.point.actuator_power_reduction_percent(), None);
                let baseline = results[0].summary.peak_force_n;
                let last = results[2].summary.peak_force_n;
                if baseline > 0.0 {
                    let expected = 100.0 * (baseline - last) / baseline;
                    let got = cell.point.force_reduction_percent().unwrap();
                    assert!((got - expected).abs() < 1e-12, "{got} vs {expected}");
                }
            }
            Err(err) => {
                assert_eq!(cell.point.status, Status::of_error(&err), "{err}");
                assert!(cell.point.peaks.is_empty());
                assert_eq!(cell.point.error.as_deref(), Some(err.to_string().as_str()));
            }
        }
    }
    // This far out the map meets targets out of reach and paths that fail on the way.
    let count = |status| seen.get(&status).copied().unwrap_or(0);
    assert!(
        count(Status::Ok) > 0 && count(Status::Unreachable) > 0,
        "{seen:?}"
    );
    assert!(
        count(Status::LeavesReachableSet) + count(Status::Singular) > 0,
        "{seen:?}"
    );
}

#[test]
fn a_target_beyond_the_legs_is_unreachable_and_one_past_the_parallel_singularity_singular() {
    let robot = RobotParams::default();
    let l = robot.geometry.leg_length_m;
    let point = |to: Vec3| {
        let motion = MotionRequest {
            to_m: to,
            ..request(51)
        };
        sweep::point(&robot, &robot, &motion, &CaseSpec::PAPER).status
    };
    // y^2 + z^2 > L^2: the x leg cannot reach.
    assert_eq!(point(Vec3::new(0.0, 0.8 * l, 0.8 * l)), Status::Unreachable);
    // Along the diagonal the legs meet the parallel singularity; the kinematics alone find
    // where, and a target just past it is singular.
    let past_singularity = (1..1000)
        .map(|k| Vec3::repeat(0.7 * l * k as f64 / 1000.0))
        .find(|p| {
            matches!(
                kinematics::evaluate(&robot.geometry, p),
                Err(KinematicsError::ParallelSingularity { .. })
            )
        })
        .expect("the diagonal crosses the singularity");
    assert_eq!(point(past_singularity), Status::Singular);
    assert_eq!(point(Vec3::new(-0.05, 0.02, 0.03)), Status::Ok);
}

#[test]
fn from_home_the_map_has_the_robots_symmetry() {
    let robot = RobotParams::default();
    let motion = request(101);
    let spec = |plane| MapSpec {
        plane,
        at_m: -0.04,
        extent_m: 0.14,
        resolution: 9,
    };
    let xy = map_plane(&robot, &robot, &motion, &CaseSpec::PAPER, &spec(Plane::Xy)).unwrap();
    let yz = map_plane(&robot, &robot, &motion, &CaseSpec::PAPER, &spec(Plane::Yz)).unwrap();
    let n = 9;
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-9 * a.abs().max(1e-9);
    let mut compared = 0;
    for row in 0..n {
        for column in 0..n {
            let cell = &xy.cells[row * n + column];
            // Swapping x and y mirrors the robot onto itself: the map is symmetric.
            let mirrored = &xy.cells[column * n + row];
            // A cyclic permutation of the axes turns the xy slice at z = c into the yz slice at
            // x = c, cell for cell.
            let rotated = &yz.cells[row * n + column];
            assert_eq!(cell.point.status, mirrored.point.status);
            assert_eq!(cell.point.status, rotated.point.status);
            for ((a, b), c) in cell
                .point
                .peaks
                .iter()
                .zip(&mirrored.point.peaks)
                .zip(&rotated.point.peaks)
            {
                assert!(close(a.peak_force_n, b.peak_force_n), "{a:?} {b:?}");
                // The sliders' mass centres are offset one way round the axes, which a mirror
                // reverses: the moment keeps only the rotational symmetry.
                assert!(close(a.peak_force_n, c.peak_force_n), "{a:?} {c:?}");
                assert!(close(a.peak_moment_nm, c.peak_moment_nm), "{a:?} {c:?}");
                compared += 1;
            }
        }
    }
    assert!(compared > 100, "{compared}");
}

#[test]
fn identical_models_give_todays_results_through_the_plan_path() {
    let robot = RobotParams::default();
    let motion = request(1001);
    let today = Comparison::run(&robot, &motion, &CaseSpec::PAPER).unwrap();
    // The summary-only path streams the same samples.
    let streamed =
        Comparison::run_planned(&robot, &robot, &motion, &CaseSpec::PAPER, Keep::Summary).unwrap();
    for (a, b) in today.cases.iter().zip(&streamed.cases) {
        assert_eq!(a.summary, b.summary);
        assert_eq!(a.start, b.start);
        assert_eq!(a.end, b.end);
        assert!(b.samples.is_empty());
    }
    // A planner that differs only in gravity plans the same COM line; the run then takes the
    // mismatch path (the COM from the robot's masses, not the command) and must agree.
    let mut planner = robot;
    planner.environment.gravity_mps2 = [0.0, 0.0, 0.0];
    let mismatched =
        Comparison::run_planned(&robot, &planner, &motion, &CaseSpec::PAPER, Keep::Samples)
            .unwrap();
    for (a, b) in today.cases.iter().zip(&mismatched.cases) {
        let relative = |x: f64, y: f64| (x - y).abs() / x.abs().max(1e-12);
        assert!(relative(a.summary.peak_force_n, b.summary.peak_force_n) < 1e-9);
        assert!(relative(a.summary.peak_moment_nm, b.summary.peak_moment_nm) < 1e-9);
        let deviation = |summary: &orthoglide::physics::CaseSummary| summary.max_com_deviation_m;
        assert!((deviation(&a.summary) - deviation(&b.summary)).abs() < 1e-12);
    }
    // Only the platform-line case's COM strays from a straight line.
    assert!(mismatched.cases[0].summary.max_com_deviation_m > 1e-3);
    assert!(mismatched.cases[1].summary.max_com_deviation_m < 1e-10);
}

/// s(tau) of the bang-bang profile, written from its definition: constant acceleration 4 up to
/// the middle, -4 after.
fn bang_bang(tau: f64) -> f64 {
    if tau <= 0.5 {
        2.0 * tau * tau
    } else {
        1.0 - 2.0 * (1.0 - tau) * (1.0 - tau)
    }
}

#[test]
fn a_payload_the_plan_ignores_moves_the_com_off_its_line_as_worked_out_here() {
    let planner = RobotParams::default();
    let mut robot = planner;
    let payload_kg = 0.8;
    robot.masses.payload_kg += payload_kg;
    let motion = request(401);
    let spec = CaseSpec::PAPER[1];
    let run = CaseResult::run(&robot, &planner, &motion, &spec, Keep::Samples).unwrap();
    // The planner's COM line: S_plan(t) = S0 + s(t) (Sf - S0), with the planner's masses.
    let plan_com = ComModel::new(&planner);
    let (s0, sf) = (
        plan_com.com(&motion.from_m).unwrap(),
        plan_com.com(&motion.to_m).unwrap(),
    );
    let total_kg = planner.total_mass_kg();
    // The payload sits at the platform point, so the actual COM is the mass-weighted mean of the
    // planned COM (all of the planner's mass) and the platform point (the payload).
    let actual = |t_s: f64, platform: &Vec3| {
        let planned = s0 + bang_bang(t_s / motion.duration_s) * (sf - s0);
        (total_kg * planned + payload_kg * platform) / (total_kg + payload_kg)
    };
    let a = actual(0.0, &motion.from_m);
    let direction = (actual(motion.duration_s, &motion.to_m) - a).normalize();
    let mut deviation_m: f64 = 0.0;
    for sample in &run.samples {
        let expected = actual(sample.t_s, &sample.platform_m);
        assert!(
            (sample.com_m - expected).amax() < 1e-9,
            "t = {}: {:?} vs {expected:?}",
            sample.t_s,
            sample.com_m
        );
        let offset = expected - a;
        deviation_m = deviation_m.max((offset - direction * offset.dot(&direction)).norm());
    }
    let reported = run.summary.max_com_deviation_m;
    assert!(
        (reported - deviation_m).abs() < 1e-9,
        "{reported} vs {deviation_m}"
    );
    // Millimetres, not nanometres: the mismatch is visible.
    assert!(deviation_m > 1e-4, "{deviation_m}");
    // And the peak force differs from that of a plan that knows the payload.
    let informed = CaseResult::simulate(&robot, &motion, &spec).unwrap();
    assert!(run.summary.peak_force_n > informed.summary.peak_force_n);
}

#[test]
fn a_payload_sweep_runs_each_payload_as_simulate_would() {
    let robot = RobotParams::default();
    let motion = request(201);
    let payloads = sweep::linspace(0.0, 2.0, 5);
    assert_eq!(payloads, vec![0.0, 0.5, 1.0, 1.5, 2.0]);
    let points = sweep::sweep(
        &robot,
        None,
        &motion,
        &CaseSpec::PAPER,
        SweepAxis::Payload,
        &payloads,
    )
    .unwrap();
    for (payload, point) in payloads.iter().zip(&points) {
        let mut carried = robot;
        carried.masses.payload_kg = *payload;
        let expected = Comparison::run(&carried, &motion, &CaseSpec::PAPER).unwrap();
        assert_eq!(point.status, Status::Ok);
        assert_eq!(
            point.peaks[1].peak_force_n,
            expected.cases[1].summary.peak_force_n
        );
    }
    // Duration scales accelerations as 1/T^2: the peaks of a motion twice as long are a quarter.
    let durations = [1.0, 2.0];
    let points = sweep::sweep(
        &robot,
        None,
        &motion,
        &CaseSpec::PAPER,
        SweepAxis::Duration,
        &durations,
    )
    .unwrap();
    for case in 0..2 {
        let ratio = points[1].peaks[case].peak_force_n / points[0].peaks[case].peak_force_n;
        assert!((ratio - 0.25).abs() < 1e-9, "{ratio}");
    }
    // A refused value is the caller's error, not a point's status.
    assert!(
        sweep::sweep(
            &robot,
            None,
            &motion,
            &CaseSpec::PAPER,
            SweepAxis::Payload,
            &[-1.0]
        )
        .is_err()
    );
}

#[test]
fn a_payload_sweep_with_the_actuators_is_simulate_under_a_plan_made_for_no_payload() {
    let robot = RobotParams::default();
    let motion = request(201);
    let planner = robot;
    let payloads = [0.0, 0.7, 2.0];
    let run = |detail| {
        sweep::sweep_with(
            &robot,
            Some(&planner),
            &motion,
            &CaseSpec::PAPER,
            SweepAxis::Payload,
            &payloads,
            detail,
        )
        .unwrap()
    };
    let (loads, full) = (run(Detail::Loads), run(Detail::Full));
    for ((payload, loads), full) in payloads.iter().zip(&loads).zip(&full) {
        let mut carried = robot;
        carried.masses.payload_kg = *payload;
        let expected =
            Comparison::run_planned(&carried, &planner, &motion, &CaseSpec::PAPER, Keep::Samples)
                .unwrap();
        for (case, simulated) in expected.cases.iter().enumerate() {
            let peaks = &full.peaks[case];
            // The largest |f_i rho_i'| over the stored samples, worked out here from them.
            let stored_w = simulated
                .samples
                .iter()
                .map(|s| s.actuator_powers_w.amax())
                .fold(0.0, f64::max);
            assert_eq!(peaks.peak_actuator_power_w, Some(stored_w), "{payload} kg");
            assert_eq!(loads.peaks[case].peak_actuator_power_w, None);
            // The loads are those of the same samples, and of the sweep without the actuators.
            assert_eq!(peaks.peak_force_n, simulated.summary.peak_force_n);
            assert_eq!(peaks.peak_moment_nm, simulated.summary.peak_moment_nm);
            assert_eq!(peaks.peak_force_n, loads.peaks[case].peak_force_n);
        }
        let (baseline_w, balanced_w) = (
            full.peaks[0].peak_actuator_power_w.unwrap(),
            full.peaks[1].peak_actuator_power_w.unwrap(),
        );
        let expected_percent = 100.0 * (baseline_w - balanced_w) / baseline_w;
        let got = full.actuator_power_reduction_percent().unwrap();
        assert!(
            (got - expected_percent).abs() < 1e-12,
            "{got} {expected_percent}"
        );
    }
}

#[test]
fn a_3d_grid_is_the_stack_of_its_slices() {
    let robot = RobotParams::default();
    let motion = request(51);
    let spec = MapSpec {
        plane: Plane::Xy,
        at_m: 0.0,
        extent_m: 0.2,
        resolution: 5,
    };
    let offsets = [-0.2, 0.0, 0.15];
    let volume = map_volume(&robot, &robot, &motion, &CaseSpec::PAPER, &spec, &offsets).unwrap();
    assert_eq!(volume.len(), 3);
    for (slice, at_m) in volume.iter().zip(offsets) {
        let alone = map_plane(
            &robot,
            &robot,
            &motion,
            &CaseSpec::PAPER,
            &MapSpec {
                at_m,
                ..spec.clone()
            },
        )
        .unwrap();
        assert_eq!(slice, &alone);
        assert!(slice.cells.iter().all(|c| c.target_m.z == at_m));
    }
}

#[test]
fn the_streamed_csv_is_the_stored_one_byte_for_byte() {
    let robot = RobotParams::default();
    let motion = request(301);
    let cases = [CaseSpec::PAPER[0], CaseSpec::PAPER[1]];
    let stored = Comparison::run(&robot, &motion, &cases).unwrap();
    let mut expected = Vec::new();
    orthoglide::export::csv::write(&stored, &mut expected).unwrap();
    let mut streamed = Vec::new();
    orthoglide::export::csv::write_streaming(&robot, &robot, &motion, &cases, &mut streamed)
        .unwrap();
    assert_eq!(
        String::from_utf8(streamed).unwrap(),
        String::from_utf8(expected).unwrap()
    );
}

#[test]
fn the_replayed_json_is_the_stored_one_byte_for_byte() {
    let mut robot = RobotParams::default();
    robot.masses.payload_kg = 0.3;
    let planner = RobotParams::default();
    let motion = request(301);
    let cases = [CaseSpec::PAPER[0], CaseSpec::PAPER[1]];
    let stored = Comparison::run_planned(&robot, &planner, &motion, &cases, Keep::Samples).unwrap();
    let summary =
        Comparison::run_planned(&robot, &planner, &motion, &cases, Keep::Summary).unwrap();
    let mut expected = Vec::new();
    orthoglide::export::json::write(&stored, &mut expected).unwrap();
    let mut replayed = Vec::new();
    orthoglide::export::json::write_replayed(&summary, &planner, &mut replayed).unwrap();
    assert_eq!(
        String::from_utf8(replayed).unwrap(),
        String::from_utf8(expected).unwrap()
    );
}
