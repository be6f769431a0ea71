//! Shaking force and moment against closed forms, link-by-link sums and finite differences.

mod common;

use common::{assert_close, assert_vec_close};
use orthoglide::physics::{
    CaseResult, CaseSpec, Comparison, MotionRequest, PlanningMode, Profile, RobotParams, Sample,
    Vec3,
};

fn unit(i: usize) -> Vec3 {
    let mut e = Vec3::zeros();
    e[i] = 1.0;
    e
}

/// Sum of m a over every link, from the joint accelerations (section 2.2's joints, docs/model.md's centres).
fn sum_of_link_forces(params: &RobotParams, sample: &Sample) -> Vec3 {
    let lambda = params.mass_centres.leg_fraction;
    let p_acc = sample.platform_accel_mps2;
    let mut total = (params.masses.platform_kg + params.masses.payload_kg) * p_acc;
    for i in 0..3 {
        let b_acc = sample.actuator_accel_mps2[i] * unit(i);
        total += params.masses.slider_kg * b_acc; // A_i - B_i is fixed on the slider
        total += params.masses.leg_kg * ((1.0 - lambda) * b_acc + lambda * p_acc);
    }
    total
}

/// Angular momentum about O of every link, from positions and velocities (rods: I u x u').
fn angular_momentum(params: &RobotParams, sample: &Sample) -> Vec3 {
    let (l, lambda, mu) = (
        params.geometry.slider_offset_m,
        params.mass_centres.leg_fraction,
        params.mass_centres.slider_fraction,
    );
    let leg_length = params.geometry.leg_length_m;
    let inertia = params.masses.leg_kg * leg_length * leg_length / 12.0;
    let offsets = [
        Vec3::new(l, 0.0, l),
        Vec3::new(l, l, 0.0),
        Vec3::new(0.0, l, l),
    ];
    let (p, v) = (sample.platform_m, sample.platform_velocity_mps);
    let mut h = (params.masses.platform_kg + params.masses.payload_kg) * p.cross(&v);
    for (i, offset) in offsets.iter().enumerate() {
        let b = sample.actuators_m[i] * unit(i);
        let b_vel = sample.actuator_speed_mps[i] * unit(i);
        h += params.masses.slider_kg * (b + mu * offset).cross(&b_vel);
        let centre = b + lambda * (p - b);
        let centre_vel = b_vel + lambda * (v - b_vel);
        let u = (p - b) / leg_length;
        let u_vel = (v - b_vel) / leg_length;
        h += params.masses.leg_kg * centre.cross(&centre_vel) + inertia * u.cross(&u_vel);
    }
    h
}

fn general_params() -> RobotParams {
    let mut params = RobotParams::default();
    params.mass_centres.leg_fraction = 0.3;
    params.mass_centres.slider_fraction = 0.8;
    params.masses.payload_kg = 0.4;
    params
}

fn fine_request(samples: usize) -> MotionRequest {
    MotionRequest {
        samples,
        ..MotionRequest::paper()
    }
}

#[test]
fn com_line_bang_bang_peak_is_4_m_d_over_tf_squared() {
    for params in [RobotParams::default(), general_params()] {
        let request = MotionRequest {
            duration_s: 0.7,
            ..MotionRequest::paper()
        };
        let case = CaseResult::simulate(&params, &request, &CaseSpec::PAPER[1]).unwrap();
        let start = common::com_of_links(&params, common::ik(request.from_m), request.from_m);
        let end = common::com_of_links(&params, common::ik(request.to_m), request.to_m);
        let mass = params.total_mass_kg();
        let expected = 4.0 * mass * (end - start).norm() / (0.7 * 0.7);
        assert_close(
            case.summary.peak_force_n,
            expected,
            1e-12 * expected,
            "peak |F|",
        );
        // |s''| is constant, so the RMS equals the peak.
        assert_close(
            case.summary.rms_force_n,
            expected,
            1e-12 * expected,
            "RMS |F|",
        );
    }
}

#[test]
fn paper_example_com_with_the_printed_masses() {
    // D from eq. (8) with the paper's masses (docs/model.md: not the printed COM figures).
    let params = RobotParams::default();
    let to = Vec3::new(-0.1, 0.07, -0.11);
    let d = common::eq8(common::ik(to), to) - common::eq8(common::ik(Vec3::zeros()), Vec3::zeros());
    let case = CaseResult::simulate(&params, &MotionRequest::paper(), &CaseSpec::PAPER[1]).unwrap();
    assert_close(
        case.summary.peak_force_n,
        4.0 * common::total_mass() * d.norm(),
        1e-12,
        "paper peak",
    );
}

#[test]
fn force_equals_the_sum_of_link_forces_in_every_case() {
    for params in [RobotParams::default(), general_params()] {
        for mode in PlanningMode::ALL {
            for profile in Profile::catalogue() {
                let spec = CaseSpec { mode, profile };
                let case = CaseResult::simulate(&params, &MotionRequest::paper(), &spec).unwrap();
                for sample in &case.samples {
                    let links = sum_of_link_forces(&params, sample);
                    assert_vec_close(
                        &sample.force_n,
                        &links,
                        1e-9,
                        &format!("{spec} at {}", sample.t_s),
                    );
                }
            }
        }
    }
}

#[test]
fn force_matches_second_differences_of_the_link_com() {
    let params = general_params();
    for spec in CaseSpec::PAPER {
        // Coarse enough that the solver's 1e-12 m residual, divided by dt^2, stays small.
        let case = CaseResult::simulate(&params, &fine_request(2001), &spec).unwrap();
        let dt = case.samples[1].t_s - case.samples[0].t_s;
        let com = |s: &Sample| common::com_of_links(&params, s.actuators_m, s.platform_m);
        for window in case.samples.windows(3).step_by(7) {
            let [before, here, after] = window else {
                unreachable!()
            };
            // Skip the bang-bang switch, where s'' jumps.
            if (before.com_accel_mps2 - after.com_accel_mps2).amax() > 1e-3 {
                continue;
            }
            let accel = (com(after) - 2.0 * com(here) + com(before)) / (dt * dt);
            assert_vec_close(
                &(params.total_mass_kg() * accel),
                &here.force_n,
                5e-5,
                &format!("{spec}"),
            );
        }
    }
}

#[test]
fn moment_is_minus_the_rate_of_angular_momentum() {
    let params = general_params();
    for spec in CaseSpec::PAPER {
        let case = CaseResult::simulate(&params, &fine_request(20_001), &spec).unwrap();
        let dt = case.samples[1].t_s - case.samples[0].t_s;
        for window in case.samples.windows(3).step_by(89) {
            let [before, here, after] = window else {
                unreachable!()
            };
            if (before.com_accel_mps2 - after.com_accel_mps2).amax() > 1e-3 {
                continue;
            }
            let rate =
                (angular_momentum(&params, after) - angular_momentum(&params, before)) / (2.0 * dt);
            assert_vec_close(
                &here.moment_nm,
                &(-rate),
                1e-6,
                &format!("{spec} at {}", here.t_s),
            );
        }
    }
}

#[test]
fn reductions_are_relative_to_the_first_case() {
    let comparison = Comparison::run(
        &RobotParams::default(),
        &MotionRequest::paper(),
        &CaseSpec::PAPER,
    )
    .unwrap();
    let (quintic, bang) = (&comparison.cases[0].summary, &comparison.cases[1].summary);
    let expected = 100.0 * (1.0 - bang.peak_force_n / quintic.peak_force_n);
    assert_close(
        comparison.force_reduction_percent(1).unwrap(),
        expected,
        1e-12,
        "force reduction",
    );
    assert_eq!(comparison.force_reduction_percent(0), Some(0.0));
    // The paper reports "up to 31 %"; with a curved COM path in case 1 it is near that.
    assert!((25.0..40.0).contains(&expected), "{expected}");
}

#[test]
fn platform_line_moves_the_platform_on_the_segment() {
    let request = MotionRequest::paper();
    let case =
        CaseResult::simulate(&RobotParams::default(), &request, &CaseSpec::PAPER[0]).unwrap();
    for sample in &case.samples {
        let tau: f64 = sample.t_s / request.duration_s;
        let s = tau.powi(3) * (10.0 - 15.0 * tau + 6.0 * tau * tau);
        assert_vec_close(
            &sample.platform_m,
            &(request.to_m * s),
            1e-15,
            "on the line",
        );
    }
}
