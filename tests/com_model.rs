//! The COM map against eq. (8) written out, the link sum of eq. (7), and finite differences.

mod common;

use common::assert_vec_close;
use orthoglide::physics::kinematics::{evaluate, inverse_kinematics};
use orthoglide::physics::params::MassCentres;
use orthoglide::physics::{ComModel, RobotParams, Vec3};
use proptest::prelude::*;

#[test]
fn home_com_follows_eq8_not_the_printed_figure() {
    // docs/model.md, "Errata": eq. (8) gives 0.0574762 on every axis at p = 0.
    let s = ComModel::new(&RobotParams::default())
        .com(&Vec3::zeros())
        .unwrap();
    assert_vec_close(&s, &Vec3::repeat(0.0574762), 1e-7, "home COM");
}

fn pose() -> impl Strategy<Value = Vec3> {
    (-0.15..0.15f64, -0.15..0.15f64, -0.15..0.15f64).prop_map(|(x, y, z)| Vec3::new(x, y, z))
}

proptest! {
    #[test]
    fn com_equals_eq8(p in pose()) {
        let params = RobotParams::default();
        let Ok(s) = ComModel::new(&params).com(&p) else { return Err(TestCaseError::reject("unreachable")) };
        let expected = common::eq8(common::ik(p), p);
        prop_assert!((s - expected).amax() < 1e-15);
    }

    #[test]
    fn general_model_equals_the_link_sum(p in pose(), lambda in 0.0..=1.0f64, mu in 0.0..=1.0f64, payload in 0.0..2.0f64) {
        let mut params = RobotParams {
            mass_centres: MassCentres { leg_fraction: lambda, slider_fraction: mu },
            ..RobotParams::default()
        };
        params.masses.payload_kg = payload;
        let model = ComModel::new(&params);
        let Ok(s) = model.com(&p) else { return Err(TestCaseError::reject("unreachable")) };
        let rho = inverse_kinematics(&params.geometry, &p).unwrap();
        prop_assert!((s - common::com_of_links(&params, rho, p)).amax() < 1e-15);
    }

    #[test]
    fn jacobian_and_hessians_match_finite_differences(p in pose(), lambda in 0.0..=1.0f64) {
        let mut params = RobotParams::default();
        params.mass_centres.leg_fraction = lambda;
        let model = ComModel::new(&params);
        let Ok(ik) = evaluate(&params.geometry, &p) else { return Err(TestCaseError::reject("unreachable")) };
        prop_assume!(ik.roots_m.min() > 0.05);
        let jacobian = model.jacobian(&ik);
        let hessians = model.hessians(&p).unwrap();
        let h = 1e-5;
        let com = |q: Vec3| common::com_of_links(&params, common::ik(q), q);
        for j in 0..3 {
            let mut dj = Vec3::zeros();
            dj[j] = h;
            let column = (com(p + dj) - com(p - dj)) / (2.0 * h);
            prop_assert!((jacobian.column(j) - column).amax() < 1e-8);
            for m in 0..3 {
                let mut dm = Vec3::zeros();
                dm[m] = h;
                let second = (com(p + dj + dm) - com(p + dj - dm) - com(p - dj + dm) + com(p - dj - dm)) / (4.0 * h * h);
                for k in 0..3 {
                    prop_assert!((hessians[k][(j, m)] - second[k]).abs() < 1e-4, "d2S_{k}/dp_{j}dp_{m}");
                }
            }
        }
    }
}
