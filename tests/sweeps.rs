//! Maps against the full simulation and the robot's symmetry, and their streamed outputs
//! against the stored ones (sweeps over payload and duration, and plans made for another
//! robot: `plans.rs`).

mod common;

use common::paper_request;
use std::collections::HashMap;

use orthoglide::physics::map::{MapSpec, Plane, map_plane, map_plane_with, map_volume};
use orthoglide::physics::sampling::Detail;
use orthoglide::physics::sweep::{self, Status};
use orthoglide::physics::{
    CaseResult, CaseSpec, Comparison, Keep, KinematicsError, MotionRequest, RobotParams, Vec3,
    kinematics,
};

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
        ..paper_request(101)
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
            ..paper_request(51)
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
    let motion = paper_request(101);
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
fn a_3d_grid_is_the_stack_of_its_slices() {
    let robot = RobotParams::default();
    let motion = paper_request(51);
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
    let motion = paper_request(301);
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
    let motion = paper_request(301);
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
