//! Actuator forces against formulations written here from scratch: Lagrange's equations from
//! the energy of every link (derivatives by finite differences), the energy balance along each
//! case, and the static forces from the links' weights by virtual work.

mod common;

use common::{assert_close, link_centres};
use orthoglide::physics::{
    CaseResult, CaseSpec, Mat3, MotionRequest, RobotParams, Sample, Vec3, kinematics,
};

/// A robot unlike the paper's in every mass property, with gravity off every axis.
fn unusual_robot() -> RobotParams {
    let mut params = RobotParams::default();
    params.masses.payload_kg = 0.4;
    params.mass_centres.leg_fraction = 0.3;
    params.mass_centres.slider_fraction = 0.7;
    params.inertia.leg_transverse_kgm2 = Some(0.0041);
    params.environment.gravity_mps2 = [1.5, -2.0, -9.0];
    params
}

fn leg_inertia(params: &RobotParams) -> f64 {
    let l = params.geometry.leg_length_m;
    params
        .inertia
        .leg_transverse_kgm2
        .unwrap_or(params.masses.leg_kg * l * l / 12.0)
}

/// Eq. (1)-(3) and their time derivative, written out for any configuration signs.
fn actuators_and_speeds(params: &RobotParams, p: &Vec3, v: &Vec3) -> (Vec3, Vec3) {
    let l = params.geometry.leg_length_m;
    let s = params.geometry.configuration_signs;
    let mut rho = Vec3::zeros();
    let mut rho_dot = Vec3::zeros();
    for i in 0..3 {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let root = (l * l - p[j] * p[j] - p[k] * p[k]).sqrt();
        rho[i] = p[i] + s[i] * root;
        rho_dot[i] = v[i] - s[i] * (p[j] * v[j] + p[k] * v[k]) / root;
    }
    (rho, rho_dot)
}

fn axis(i: usize) -> Vec3 {
    let mut e = Vec3::zeros();
    e[i] = 1.0;
    e
}

/// T: sliders and platform translate; each leg is a rod with translation and spin |u'|^2.
fn kinetic_energy(params: &RobotParams, p: &Vec3, v: &Vec3) -> f64 {
    let (_, rho_dot) = actuators_and_speeds(params, p, v);
    let m = &params.masses;
    let lambda = params.mass_centres.leg_fraction;
    let l = params.geometry.leg_length_m;
    let mut energy = 0.5 * (m.platform_kg + m.payload_kg) * v.norm_squared();
    for i in 0..3 {
        let slider_velocity = rho_dot[i] * axis(i);
        energy += 0.5 * m.slider_kg * slider_velocity.norm_squared();
        let leg_centre_velocity = slider_velocity + lambda * (v - slider_velocity);
        let direction_rate = (v - slider_velocity) / l;
        energy += 0.5 * m.leg_kg * leg_centre_velocity.norm_squared()
            + 0.5 * leg_inertia(params) * direction_rate.norm_squared();
    }
    energy
}

/// V = -sum m g . r over the link mass centres.
fn potential_energy(params: &RobotParams, p: &Vec3) -> f64 {
    let (rho, _) = actuators_and_speeds(params, p, &Vec3::zeros());
    let g = Vec3::from(params.environment.gravity_mps2);
    link_centres(params, rho, *p)
        .iter()
        .map(|(mass, centre)| -mass * g.dot(centre))
        .sum()
}

/// d f / d x along `direction`, by a central difference.
fn directional(f: impl Fn(f64) -> f64, h: f64) -> f64 {
    (f(h) - f(-h)) / (2.0 * h)
}

fn gradient(f: impl Fn(&Vec3) -> f64, at: &Vec3, h: f64) -> Vec3 {
    Vec3::from_fn(|i, _| directional(|d| f(&(at + d * axis(i))), h))
}

/// d rho / d p by central differences of eq. (1)-(3).
fn jacobian(params: &RobotParams, p: &Vec3) -> Mat3 {
    let h = 1e-7;
    let ik = |q: &Vec3| actuators_and_speeds(params, q, &Vec3::zeros()).0;
    let mut j = Mat3::zeros();
    for c in 0..3 {
        let column = (ik(&(p + h * axis(c))) - ik(&(p - h * axis(c)))) / (2.0 * h);
        j.set_column(c, &column);
    }
    j
}

/// Lagrange in the platform coordinates: Q_p = d/dt dT/dv - dT/dp + dV/dp, and the actuator
/// forces from Q_p = J^T f (virtual work of the actuators).
fn lagrange_forces(params: &RobotParams, p: &Vec3, v: &Vec3, a: &Vec3) -> Vec3 {
    // T is quadratic in v, so its central difference in v is exact but for rounding.
    let momentum = |q: &Vec3, w: &Vec3| gradient(|x| kinetic_energy(params, q, x), w, 1e-3);
    // The time derivative along the motion's tangent (v, a) in state space.
    let h = 1e-5;
    let momentum_rate =
        (momentum(&(p + h * v), &(v + h * a)) - momentum(&(p - h * v), &(v - h * a))) / (2.0 * h);
    let kinetic_gradient = gradient(|q| kinetic_energy(params, q, v), p, 1e-6);
    let potential_gradient = gradient(|q| potential_energy(params, q), p, 1e-6);
    let generalised = momentum_rate - kinetic_gradient + potential_gradient;
    jacobian(params, p)
        .transpose()
        .try_inverse()
        .expect("a regular pose")
        * generalised
}

fn cases() -> Vec<CaseSpec> {
    [
        "platform-line/quintic",
        "platform-line/bang-bang",
        "platform-line/s-curve:0.3",
        "com-line/bang-bang",
        "com-line/cycloidal",
        "com-line/trapezoidal:0.25",
    ]
    .iter()
    .map(|name| name.parse().expect("a case"))
    .collect()
}

fn motion(samples: usize) -> MotionRequest {
    MotionRequest {
        from_m: Vec3::new(0.03, -0.02, 0.05),
        to_m: Vec3::new(-0.1, 0.07, -0.11),
        duration_s: 0.6,
        samples,
    }
}

#[test]
fn forces_equal_lagrange_from_the_link_energies() {
    for params in [RobotParams::default(), unusual_robot()] {
        for spec in cases() {
            let case = CaseResult::simulate(&params, &motion(201), &spec).expect("solves");
            for sample in case.samples.iter().step_by(17) {
                let expected = lagrange_forces(
                    &params,
                    &sample.platform_m,
                    &sample.platform_velocity_mps,
                    &sample.platform_accel_mps2,
                );
                let gap = (sample.actuator_forces_n - expected).amax();
                assert!(
                    gap < 2e-6 * (1.0 + expected.amax()),
                    "{spec} t = {}: {:?} vs Lagrange {expected:?}",
                    sample.t_s,
                    sample.actuator_forces_n
                );
            }
        }
    }
}

fn energy(params: &RobotParams, sample: &Sample) -> f64 {
    kinetic_energy(params, &sample.platform_m, &sample.platform_velocity_mps)
        + potential_energy(params, &sample.platform_m)
}

#[test]
fn actuator_power_is_the_rate_of_the_robots_energy() {
    let params = unusual_robot();
    let request = motion(4001);
    let dt = request.duration_s / (request.samples - 1) as f64;
    for spec in cases() {
        let case = CaseResult::simulate(&params, &request, &spec).expect("solves");
        let samples = &case.samples;
        let scale = samples
            .iter()
            .map(|s| s.actuator_powers_w.abs().sum())
            .fold(0.0, f64::max);
        for k in (1..samples.len() - 1).step_by(37) {
            // The bang-bang and trapezoid accelerations jump; a difference across a jump is no rate.
            let near_a_switch = samples[k - 1..=k + 1]
                .windows(2)
                .any(|w| (w[1].platform_accel_mps2 - w[0].platform_accel_mps2).amax() > 0.05);
            if near_a_switch {
                continue;
            }
            let rate =
                (energy(&params, &samples[k + 1]) - energy(&params, &samples[k - 1])) / (2.0 * dt);
            let power = samples[k].actuator_powers_w.sum();
            assert_close(
                power,
                rate,
                1e-4 * scale,
                &format!("{spec} dE/dt, sample {k}"),
            );
        }
        // Rest to rest: the actuators' net work is the change of potential energy.
        let net_work: f64 = samples
            .windows(2)
            .map(|w| 0.5 * dt * (w[0].actuator_powers_w.sum() + w[1].actuator_powers_w.sum()))
            .sum();
        let lifted =
            potential_energy(&params, &request.to_m) - potential_energy(&params, &request.from_m);
        assert_close(net_work, lifted, 1e-4 * scale, &format!("{spec} net work"));
    }
}

/// -sum_k (d r_k / d rho)^T m_k g: each link weight's virtual work on the actuators, with the
/// link centres as functions of rho through the forward kinematics.
fn static_forces_from_weights(params: &RobotParams, platform_m: &Vec3) -> Vec3 {
    let (rho, _) = actuators_and_speeds(params, platform_m, &Vec3::zeros());
    let g = Vec3::from(params.environment.gravity_mps2);
    let weight_work = |actuators: &Vec3| {
        let p = kinematics::forward_kinematics(&params.geometry, actuators).expect("assembles");
        link_centres(params, *actuators, p)
            .iter()
            .map(|(mass, centre)| mass * g.dot(centre))
            .sum::<f64>()
    };
    -gradient(weight_work, &rho, 1e-6)
}

#[test]
fn at_rest_the_actuators_hold_the_weight_only() {
    for params in [RobotParams::default(), unusual_robot()] {
        for pose in [
            Vec3::zeros(),
            Vec3::new(-0.1, 0.07, -0.11),
            Vec3::new(0.08, 0.05, -0.04),
        ] {
            let standstill = MotionRequest {
                from_m: pose,
                to_m: pose,
                duration_s: 1.0,
                samples: 11,
            };
            let expected = static_forces_from_weights(&params, &pose);
            for spec in CaseSpec::PAPER {
                let case = CaseResult::simulate(&params, &standstill, &spec).expect("solves");
                for sample in &case.samples {
                    let gap = (sample.actuator_forces_n - expected).amax();
                    assert!(
                        gap < 1e-6,
                        "{spec} at {pose:?}: {:?} vs {expected:?}",
                        sample
                    );
                    assert_eq!(sample.actuator_powers_w, Vec3::zeros());
                }
            }
            // At home J = I: the z actuator carries everything but what the x and y rails hold
            // (their sliders and their legs' slider-side shares); the others carry nothing.
            if pose == Vec3::zeros() && params == RobotParams::default() {
                let m = &params.masses;
                let lifted = 3.0 * m.leg_kg * 0.5 + m.leg_kg * 0.5 + m.slider_kg + m.platform_kg;
                assert_close(expected.z, 9.81 * lifted, 1e-6, "home f_z");
                assert!(expected.x.abs() < 1e-6 && expected.y.abs() < 1e-6);
            }
        }
    }
}

#[test]
fn without_gravity_a_robot_at_rest_needs_no_force() {
    let mut params = unusual_robot();
    params.environment.gravity_mps2 = [0.0; 3];
    let pose = Vec3::new(0.05, -0.03, 0.02);
    let standstill = MotionRequest {
        from_m: pose,
        to_m: pose,
        duration_s: 1.0,
        samples: 5,
    };
    for spec in CaseSpec::PAPER {
        let case = CaseResult::simulate(&params, &standstill, &spec).expect("solves");
        for sample in &case.samples {
            assert!(
                sample.actuator_forces_n.amax() < 1e-12,
                "{spec}: {sample:?}"
            );
        }
    }
}

#[test]
fn summary_figures_match_closed_forms_on_made_up_samples() {
    use orthoglide::physics::CaseSummary;
    // Two periods of a sine over 2 s, sampled every millisecond.
    let omega = 2.0 * std::f64::consts::PI;
    let samples: Vec<Sample> = (0..=2000)
        .map(|k| {
            let t_s = k as f64 * 1e-3;
            Sample {
                t_s,
                actuator_forces_n: Vec3::new(3.0 * (omega * t_s).sin() + 1.0, -2.0, 0.0),
                actuator_powers_w: Vec3::new((omega * t_s).sin(), -1.5, 0.0),
                ..Sample::default()
            }
        })
        .collect();
    let s = CaseSummary::of_samples(&samples);
    assert_close(s.peak_actuator_force_n[0], 4.0, 1e-9, "peak f_x = 3 + 1");
    assert_close(s.peak_actuator_force_n[1], 2.0, 1e-12, "peak |f_y|");
    assert_eq!(s.peak_actuator_force_n[2], 0.0);
    // The mean of (3 sin + 1)^2 over whole periods is 9/2 + 1.
    assert_close(s.rms_actuator_force_n[0], 5.5_f64.sqrt(), 2e-3, "RMS f_x");
    assert_close(s.rms_actuator_force_n[1], 2.0, 1e-12, "RMS f_y");
    assert_close(
        s.peak_actuator_power_w,
        1.5,
        1e-12,
        "the largest |P| is the y actuator's",
    );
    // Only the positive half-periods of the x power count: two of them, 1/pi each; the y
    // actuator only ever absorbs. The straight lines between samples fall short of the sine by
    // the trapezoidal rule's dt^2 omega^2 / 12 of the area, 2.1e-6 J here.
    let exact = 2.0 / std::f64::consts::PI;
    let trapezoid_error = 1e-6 * omega * omega / 12.0 * exact;
    assert_close(
        s.positive_work_j,
        exact - trapezoid_error,
        1e-8,
        "positive work",
    );
}

#[test]
fn the_power_peak_is_timed_at_the_sample_that_reaches_it() {
    use orthoglide::physics::CaseSummary;
    // The z actuator absorbs a pulse of 3 W centred on 1.3 s; the x one delivers 1 W at most.
    let samples: Vec<Sample> = (0..=2000)
        .map(|k| {
            let t_s = k as f64 * 1e-3;
            let pulse = -3.0 * (-(t_s - 1.3).powi(2) / 0.01).exp();
            Sample {
                t_s,
                actuator_powers_w: Vec3::new((6.0 * t_s).sin(), 0.0, pulse),
                ..Sample::default()
            }
        })
        .collect();
    let s = CaseSummary::of_samples(&samples);
    assert_close(s.peak_actuator_power_w, 3.0, 1e-12, "the pulse's |P|");
    assert_close(s.peak_actuator_power_time_s, 1.3, 1e-12, "the pulse's time");
}
