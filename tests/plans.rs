//! Sweeps over payload and duration against the full simulation, and plans made for another
//! robot: identical models give today's results, and a payload the plan ignores moves the COM
//! off its line by the displacement worked out here by hand.

mod common;

use common::paper_request;
use orthoglide::physics::sampling::Detail;
use orthoglide::physics::sweep::{self, Status, SweepAxis};
use orthoglide::physics::{CaseResult, CaseSpec, ComModel, Comparison, Keep, RobotParams, Vec3};

#[test]
fn identical_models_give_todays_results_through_the_plan_path() {
    let robot = RobotParams::default();
    let motion = paper_request(1001);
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
    let motion = paper_request(401);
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
    let motion = paper_request(201);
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
    let motion = paper_request(201);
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
