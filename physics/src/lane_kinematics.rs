//! The robot's kinematics, COM and shaking moment for four instants at once, each lane the
//! scalar code's result to the last bit (see `lanes`).

use fearless_simd::prelude::*;

use super::com::ComModel;
use super::dynamics::DynamicsModel;
use super::lanes::{Lanes, Mask, Mat3Lanes, Vec3Lanes, configuration_signs, splat};
use super::params::Geometry;

/// `kinematics::IkPoint` for four poses.
#[derive(Clone, Copy)]
pub(crate) struct IkLanes<S: Simd> {
    pub(crate) actuators_m: Vec3Lanes<S>,
    pub(crate) inverse_roots_per_m: Vec3Lanes<S>,
    pub(crate) jacobian: Mat3Lanes<S>,
}

/// Each leg's L^2 minus the squares across its axis: what its root is taken of.
#[inline(always)]
pub(crate) fn root_arguments<S: Simd>(geometry: &Geometry, p: &Vec3Lanes<S>) -> Vec3Lanes<S> {
    let l2 = splat(p.x.simd, geometry.leg_length_m * geometry.leg_length_m);
    let (sx, sy, sz) = (p.x * p.x, p.y * p.y, p.z * p.z);
    Vec3Lanes {
        x: l2 - sy - sz,
        y: l2 - sx - sz,
        z: l2 - sx - sy,
    }
}

/// The sliders' positions rho(p) alone (no Jacobian), with the mask of the lanes whose legs
/// reach; a refused lane's numbers are meaningless.
#[inline(always)]
pub(crate) fn actuators_masked<S: Simd>(
    geometry: &Geometry,
    p: &Vec3Lanes<S>,
) -> (Vec3Lanes<S>, Vec3Lanes<S>, Mask<S>) {
    let simd = p.x.simd;
    let args = root_arguments(geometry, p);
    // simd_gt is false for NaN, as the scalar test's `<= 0.0 || is_nan` refuses it.
    let reachable = args.x.simd_gt(0.0) & args.y.simd_gt(0.0) & args.z.simd_gt(0.0);
    let roots = Vec3Lanes {
        x: args.x.sqrt(),
        y: args.y.sqrt(),
        z: args.z.sqrt(),
    };
    let [s0, s1, s2] = configuration_signs(simd, geometry);
    let actuators = Vec3Lanes {
        x: p.x + s0 * roots.x,
        y: p.y + s1 * roots.y,
        z: p.z + s2 * roots.z,
    };
    (actuators, roots, reachable)
}

/// `kinematics::evaluate` for four poses, with the mask of the lanes it accepts (all bits set)
/// and refuses (none set); a refused lane's numbers are meaningless.
#[inline(always)]
pub(crate) fn evaluate_masked<S: Simd>(
    geometry: &Geometry,
    p: &Vec3Lanes<S>,
) -> (IkLanes<S>, Mask<S>) {
    let one = splat(p.x.simd, 1.0);
    let (actuators, roots, reachable) = actuators_masked(geometry, p);
    let inverse_roots = Vec3Lanes {
        x: one / roots.x,
        y: one / roots.y,
        z: one / roots.z,
    };
    assemble(geometry, p, actuators, inverse_roots, reachable)
}

/// The legs' Jacobian from 1/root, and the acceptance mask: reachable, and short of the
/// parallel singularity.
#[inline(always)]
pub(crate) fn assemble<S: Simd>(
    geometry: &Geometry,
    p: &Vec3Lanes<S>,
    actuators: Vec3Lanes<S>,
    inverse_roots: Vec3Lanes<S>,
    reachable: Mask<S>,
) -> (IkLanes<S>, Mask<S>) {
    let simd = p.x.simd;
    let [s0, s1, s2] = configuration_signs(simd, geometry);
    let one = splat(simd, 1.0);
    let (gx, gy, gz) = (
        s0 * inverse_roots.x,
        s1 * inverse_roots.y,
        s2 * inverse_roots.z,
    );
    let jacobian = Mat3Lanes {
        rows: [
            Vec3Lanes {
                x: one,
                y: -gx * p.y,
                z: -gx * p.z,
            },
            Vec3Lanes {
                x: -gy * p.x,
                y: one,
                z: -gy * p.z,
            },
            Vec3Lanes {
                x: -gz * p.x,
                y: -gz * p.y,
                z: one,
            },
        ],
    };
    // Past the parallel singularity det J <= 0; NaN fails simd_gt as well.
    let accepted = reachable & jacobian.determinant().simd_gt(0.0);
    (
        IkLanes {
            actuators_m: actuators,
            inverse_roots_per_m: inverse_roots,
            jacobian,
        },
        accepted,
    )
}

/// `kinematics::evaluate` for four poses, or `None` where any of them is refused.
#[inline(always)]
pub(crate) fn evaluate<S: Simd>(geometry: &Geometry, p: &Vec3Lanes<S>) -> Option<IkLanes<S>> {
    let (ik, accepted) = evaluate_masked(geometry, p);
    accepted.all_true().then_some(ik)
}

impl<S: Simd> IkLanes<S> {
    /// `IkPoint::velocity_term` for four instants.
    #[inline(always)]
    pub(crate) fn velocity_term(
        &self,
        geometry: &Geometry,
        p: &Vec3Lanes<S>,
        v: &Vec3Lanes<S>,
    ) -> Vec3Lanes<S> {
        let simd = p.x.simd;
        let [s0, s1, s2] = configuration_signs(simd, geometry);
        let inv = &self.inverse_roots_per_m;
        Vec3Lanes {
            x: leg_velocity_term(s0, inv.x, v.y * v.y + v.z * v.z, p.y * v.y + p.z * v.z),
            y: leg_velocity_term(s1, inv.y, v.x * v.x + v.z * v.z, p.x * v.x + p.z * v.z),
            z: leg_velocity_term(s2, inv.z, v.x * v.x + v.y * v.y, p.x * v.x + p.y * v.y),
        }
    }
}

/// One leg's velocity term from its sign, 1/root, the squared speed across the leg's axis (v2)
/// and the matching p . v (w).
#[inline(always)]
fn leg_velocity_term<S: Simd>(
    sign: Lanes<S>,
    inv: Lanes<S>,
    v2: Lanes<S>,
    w: Lanes<S>,
) -> Lanes<S> {
    -sign * inv * (v2 + w * w * inv * inv)
}

/// `ComModel::jacobian` for four poses: a/M J + b/M I.
#[inline(always)]
pub(crate) fn com_jacobian<S: Simd>(com: &ComModel, ik: &IkLanes<S>) -> Mat3Lanes<S> {
    let simd = ik.actuators_m.x.simd;
    let (a, b) = (
        splat(simd, com.actuator_share()),
        splat(simd, com.platform_share()),
    );
    let zero = splat(simd, 0.0);
    let [r0, r1, r2] = ik.jacobian.rows;
    // The zeros are added as the scalar sum with the diagonal matrix adds them.
    Mat3Lanes {
        rows: [
            Vec3Lanes {
                x: a * r0.x + b,
                y: a * r0.y + zero,
                z: a * r0.z + zero,
            },
            Vec3Lanes {
                x: a * r1.x + zero,
                y: a * r1.y + b,
                z: a * r1.z + zero,
            },
            Vec3Lanes {
                x: a * r2.x + zero,
                y: a * r2.y + zero,
                z: a * r2.z + b,
            },
        ],
    }
}

/// `ComModel::com_of_state` for four instants.
#[inline(always)]
pub(crate) fn com_of_state<S: Simd>(
    com: &ComModel,
    actuators_m: &Vec3Lanes<S>,
    platform_m: &Vec3Lanes<S>,
) -> Vec3Lanes<S> {
    let simd = platform_m.x.simd;
    let offset = splat(simd, com.offset_share());
    let sum = actuators_m
        .scale(splat(simd, com.actuator_share()))
        .add(platform_m.scale(splat(simd, com.platform_share())));
    Vec3Lanes {
        x: sum.x + offset,
        y: sum.y + offset,
        z: sum.z + offset,
    }
}

/// `DynamicsModel::shaking_moment_nm` for four instants.
#[inline(always)]
pub(crate) fn shaking_moment_nm<S: Simd>(
    dynamics: &DynamicsModel,
    p: &Vec3Lanes<S>,
    p_acc: &Vec3Lanes<S>,
    rho: &Vec3Lanes<S>,
    rho_acc: &Vec3Lanes<S>,
) -> Vec3Lanes<S> {
    let simd = p.x.simd;
    let (platform, cross, offset) = dynamics.moment_coefficients();
    let rate = p
        .cross(*p_acc)
        .scale(splat(simd, platform))
        .add(
            rho.cross(*p_acc)
                .add(p.cross(*rho_acc))
                .scale(splat(simd, cross)),
        )
        .add(
            Vec3Lanes {
                x: rho_acc.z,
                y: rho_acc.x,
                z: rho_acc.y,
            }
            .scale(splat(simd, offset)),
        );
    Vec3Lanes {
        x: -rate.x,
        y: -rate.y,
        z: -rate.z,
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::dynamics::LinkMotion;
    use crate::kinematics::{self, Vec3};
    use crate::lanes::{LANES, bitmask, on_every_level};
    use crate::params::RobotParams;
    use crate::solver;

    /// Three reachable poses and, in lane 3, one the x leg cannot reach (y^2 + z^2 > L^2); the
    /// seeded roots' tests take them too.
    pub(crate) fn poses() -> [Vec3; LANES] {
        [
            [0.01, 0.02, -0.03],
            [-0.1, 0.07, -0.11],
            [0.12, -0.05, 0.08],
            [0.0, 0.3, 0.3],
        ]
        .map(Vec3::from)
    }

    #[test]
    fn each_lane_is_the_scalar_kinematics_to_the_last_bit_and_a_refusal_is_masked() {
        on_every_level!(kinematics_match);
    }

    fn kinematics_match<S: Simd>(simd: S) {
        let params = RobotParams::default();
        let lanes = Vec3Lanes::from_vectors(simd, &poses());
        let (ik, accepted) = evaluate_masked(&params.geometry, &lanes);
        assert_eq!(bitmask(accepted), 0b0111);
        assert!(evaluate(&params.geometry, &lanes).is_none());
        let actuators = ik.actuators_m.to_vectors();
        let rows = ik.jacobian.rows.map(Vec3Lanes::to_vectors);
        let com = ComModel::new(&params);
        let (inverse, invertible) = com_jacobian(&com, &ik).inverse_masked();
        let inverse_rows = inverse.rows.map(Vec3Lanes::to_vectors);
        for (lane, pose) in poses().iter().enumerate().take(3) {
            let scalar = kinematics::evaluate(&params.geometry, pose).expect("reachable");
            assert_eq!(actuators[lane], scalar.actuators_m, "lane {lane}");
            for (r, row) in rows.iter().enumerate() {
                assert_eq!(row[lane], scalar.jacobian.row(r).transpose(), "lane {lane}");
            }
            let scalar_inverse =
                solver::invert_com_jacobian(&com.jacobian(&scalar)).expect("invertible");
            assert_ne!(bitmask(invertible) & (1 << lane), 0);
            for (r, row) in inverse_rows.iter().enumerate() {
                assert_eq!(row[lane], scalar_inverse.row(r).transpose(), "lane {lane}");
            }
        }
    }

    #[test]
    fn each_lane_is_the_scalar_moment_and_velocity_term_to_the_last_bit() {
        on_every_level!(loads_match);
    }

    fn loads_match<S: Simd>(simd: S) {
        let params = RobotParams::default();
        let dynamics = DynamicsModel::new(&params);
        let p = poses().map(|p| p * 0.5);
        let ik = evaluate(&params.geometry, &Vec3Lanes::from_vectors(simd, &p)).expect("reachable");
        let velocity = [0.3, -0.2, 0.1, 0.05].map(|v| Vec3::new(v, 2.0 * v, -v));
        let accel = [1.5, -0.7, 2.2, -3.1].map(|a| Vec3::new(-a, 0.5 * a, a));
        let rho_accel = [0.4, 1.1, -0.9, 2.5].map(|a| Vec3::new(a, -a, 0.3 * a));
        let lanes_term = ik
            .velocity_term(
                &params.geometry,
                &Vec3Lanes::from_vectors(simd, &p),
                &Vec3Lanes::from_vectors(simd, &velocity),
            )
            .to_vectors();
        let lanes_moment = shaking_moment_nm(
            &dynamics,
            &Vec3Lanes::from_vectors(simd, &p),
            &Vec3Lanes::from_vectors(simd, &accel),
            &ik.actuators_m,
            &Vec3Lanes::from_vectors(simd, &rho_accel),
        )
        .to_vectors();
        for lane in 0..LANES {
            let scalar = kinematics::evaluate(&params.geometry, &p[lane]).expect("reachable");
            let term = scalar.velocity_term(&params.geometry, &p[lane], &velocity[lane]);
            assert_eq!(lanes_term[lane], term, "lane {lane}");
            let moment = dynamics.shaking_moment_nm(&LinkMotion {
                platform_m: p[lane],
                platform_accel_mps2: accel[lane],
                actuators_m: scalar.actuators_m,
                actuator_accel_mps2: rho_accel[lane],
            });
            assert_eq!(lanes_moment[lane], moment, "lane {lane}");
        }
    }
}
