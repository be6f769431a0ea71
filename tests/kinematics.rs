//! Inverse and forward kinematics against the paper, each other, and finite differences.

mod common;

use common::{assert_close, assert_vec_close};
use orthoglide::physics::kinematics::{self, evaluate, forward_kinematics, inverse_kinematics};
use orthoglide::physics::params::Geometry;
use orthoglide::physics::{KinematicsError, Vec3};
use proptest::prelude::*;

#[test]
fn paper_actuator_values_to_1e7() {
    let g = Geometry::default();
    let home = inverse_kinematics(&g, &Vec3::zeros()).unwrap();
    assert_vec_close(&home, &Vec3::repeat(0.31), 1e-12, "home");
    let end = inverse_kinematics(&g, &Vec3::new(-0.1, 0.07, -0.11)).unwrap();
    // Section 3 of the paper.
    assert_vec_close(
        &end,
        &Vec3::new(0.1812472, 0.3420294, 0.1749561),
        1e-7,
        "paper end pose",
    );
}

#[test]
fn ik_matches_equations_1_to_3_written_out() {
    let g = Geometry::default();
    for p in [Vec3::new(0.05, -0.02, 0.1), Vec3::new(-0.12, 0.1, 0.03)] {
        assert_vec_close(
            &inverse_kinematics(&g, &p).unwrap(),
            &common::ik(p),
            1e-15,
            "ik",
        );
    }
}

#[test]
fn negative_configuration_sign_mirrors_the_slider() {
    let g = Geometry {
        configuration_signs: [-1.0, 1.0, 1.0],
        ..Geometry::default()
    };
    let p = Vec3::new(0.02, 0.03, -0.04);
    let rho = inverse_kinematics(&g, &p).unwrap();
    assert_close(
        rho.x,
        0.02 - (0.31f64.powi(2) - 0.03f64.powi(2) - 0.04f64.powi(2)).sqrt(),
        1e-15,
        "rho_x",
    );
    assert_vec_close(
        &forward_kinematics(&g, &rho).unwrap(),
        &p,
        1e-12,
        "fk with s_x = -1",
    );
}

#[test]
fn unreachable_and_non_finite_poses_are_refused() {
    let g = Geometry::default();
    assert!(matches!(
        evaluate(&g, &Vec3::new(0.0, 0.25, 0.25)),
        Err(KinematicsError::Unreachable { .. })
    ));
    assert!(matches!(
        evaluate(&g, &Vec3::new(f64::NAN, 0.0, 0.0)),
        Err(KinematicsError::NotFinite { .. })
    ));
    assert!(forward_kinematics(&g, &Vec3::new(2.0, 2.0, 2.0)).is_err());
}

#[test]
fn conditioning_falls_towards_a_serial_singularity() {
    let g = Geometry::default();
    // Along y = z the x leg's reach sqrt(L^2 - 2 y^2) tends to zero at y = L / sqrt(2).
    let edge = 0.31 / 2f64.sqrt();
    let good = kinematics::inverse_condition_number(&g, &Vec3::zeros()).unwrap();
    let near = kinematics::inverse_condition_number(&g, &Vec3::new(0.0, 0.98 * edge, 0.0)).unwrap();
    let nearer = kinematics::inverse_condition_number(&g, &Vec3::new(0.0, 0.9999 * edge, 0.0));
    assert_close(good, 1.0, 1e-12, "home");
    assert!(near < 0.5, "near singular {near}");
    // At 0.9999 of the edge the pose is either refused or very badly conditioned.
    assert!(nearer.map_or(true, |c| c < near));
}

fn reachable_pose() -> impl Strategy<Value = Vec3> {
    (-0.16..0.16f64, -0.16..0.16f64, -0.16..0.16f64).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

proptest! {
    #[test]
    fn ik_fk_round_trip(p in reachable_pose()) {
        let g = Geometry::default();
        let Ok(condition) = kinematics::inverse_condition_number(&g, &p) else {
            return Err(TestCaseError::reject("unreachable"));
        };
        prop_assume!(condition > 0.02);
        let rho = inverse_kinematics(&g, &p).unwrap();
        let back = forward_kinematics(&g, &rho).unwrap();
        prop_assert!((back - p).amax() < 1e-10, "{p:?} -> {rho:?} -> {back:?}");
        // Every leg has length L.
        for (i, b) in [Vec3::new(rho.x, 0.0, 0.0), Vec3::new(0.0, rho.y, 0.0), Vec3::new(0.0, 0.0, rho.z)].iter().enumerate() {
            prop_assert!(((back - b).norm() - 0.31).abs() < 1e-12, "leg {i}");
        }
    }

    #[test]
    fn jacobian_matches_central_differences(p in reachable_pose()) {
        let g = Geometry::default();
        let Ok(ik) = evaluate(&g, &p) else { return Err(TestCaseError::reject("unreachable")) };
        prop_assume!(ik.roots_m.min() > 0.05);
        let h = 1e-6;
        for j in 0..3 {
            let mut step = Vec3::zeros();
            step[j] = h;
            let column = (common::ik(p + step) - common::ik(p - step)) / (2.0 * h);
            prop_assert!((ik.jacobian.column(j) - column).amax() < 1e-7);
        }
    }

    #[test]
    fn actuator_acceleration_matches_differences_along_a_curve(p in reachable_pose(), v in reachable_pose(), a in reachable_pose()) {
        let g = Geometry::default();
        let Ok(ik) = evaluate(&g, &p) else { return Err(TestCaseError::reject("unreachable")) };
        prop_assume!(ik.roots_m.min() > 0.05);
        // rho(p(t)) with p(t) = p + v t + a t^2 / 2, differenced at t = 0.
        let h = 1e-4;
        let at = |t: f64| common::ik(p + v * t + a * (0.5 * t * t));
        let speed = (at(h) - at(-h)) / (2.0 * h);
        let accel = (at(h) - 2.0 * at(0.0) + at(-h)) / (h * h);
        let (rho_speed, rho_accel) = ik.actuator_rates(&g, &p, &v, &a);
        prop_assert!((rho_speed - speed).amax() < 1e-6);
        prop_assert!((rho_accel - accel).amax() < 1e-4 * (1.0 + accel.amax()));
    }
}
