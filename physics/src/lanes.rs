//! Four instants at once in SIMD lanes: the vector and kinematics types of the loads-only sampler.
//!
//! Each lane computes what the scalar code computes for its instant, operation for operation
//! (the same formulas in the same order, IEEE arithmetic without fused multiply-adds), so a lane
//! gives the scalar result to the last bit. Only what succeeds in every lane is handed on: where
//! any lane fails, the caller goes back to the scalar code, which words the refusal.

use wide::f64x4;

use super::com::ComModel;
use super::dynamics::DynamicsModel;
use super::kinematics::Vec3;
use super::params::Geometry;
use super::solver;

/// One f64 per lane.
pub(crate) type Lanes = f64x4;

/// The number of instants worked on at once.
pub(crate) const LANES: usize = 4;

/// A 3-vector per lane, stored as three lane vectors (x of every lane, then y, then z).
#[derive(Debug, Clone, Copy)]
pub(crate) struct Vec3Lanes {
    pub(crate) x: Lanes,
    pub(crate) y: Lanes,
    pub(crate) z: Lanes,
}

impl Vec3Lanes {
    /// The same vector in every lane.
    #[inline(always)]
    pub(crate) fn splat(v: &Vec3) -> Self {
        Self {
            x: Lanes::splat(v.x),
            y: Lanes::splat(v.y),
            z: Lanes::splat(v.z),
        }
    }

    /// Lane i holds `vectors[i]`.
    #[inline(always)]
    pub(crate) fn from_vectors(vectors: &[Vec3; LANES]) -> Self {
        Self {
            x: Lanes::new(vectors.map(|v| v.x)),
            y: Lanes::new(vectors.map(|v| v.y)),
            z: Lanes::new(vectors.map(|v| v.z)),
        }
    }

    /// The vector in each lane.
    #[inline(always)]
    pub(crate) fn to_vectors(self) -> [Vec3; LANES] {
        let (x, y, z) = (self.x.to_array(), self.y.to_array(), self.z.to_array());
        std::array::from_fn(|i| Vec3::new(x[i], y[i], z[i]))
    }

    /// Every lane's vector times that lane's factor.
    #[inline(always)]
    pub(crate) fn scale(self, factor: Lanes) -> Self {
        Self {
            x: self.x * factor,
            y: self.y * factor,
            z: self.z * factor,
        }
    }

    #[inline(always)]
    pub(crate) fn add(self, other: Self) -> Self {
        Self {
            x: self.x + other.x,
            y: self.y + other.y,
            z: self.z + other.z,
        }
    }

    #[inline(always)]
    pub(crate) fn sub(self, other: Self) -> Self {
        Self {
            x: self.x - other.x,
            y: self.y - other.y,
            z: self.z - other.z,
        }
    }

    /// As nalgebra's `cross`, component for component.
    #[inline(always)]
    pub(crate) fn cross(self, b: Self) -> Self {
        Self {
            x: self.y * b.z - self.z * b.y,
            y: self.z * b.x - self.x * b.z,
            z: self.x * b.y - self.y * b.x,
        }
    }

    /// As nalgebra's `norm_squared`: x^2 + y^2 + z^2, summed in that order.
    #[inline(always)]
    pub(crate) fn norm_squared(self) -> Lanes {
        self.x * self.x + self.y * self.y + self.z * self.z
    }
}

/// A 3 x 3 matrix per lane, by rows.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Mat3Lanes {
    pub(crate) rows: [Vec3Lanes; 3],
}

impl Mat3Lanes {
    /// The entry at row r, column c.
    #[inline(always)]
    fn at(&self, r: usize, c: usize) -> Lanes {
        let row = &self.rows[r];
        match c {
            0 => row.x,
            1 => row.y,
            _ => row.z,
        }
    }

    /// `solver::invert_com_jacobian` for four matrices, with the mask of the lanes it could
    /// invert; a refused lane's numbers are meaningless.
    #[inline(always)]
    pub(crate) fn inverse_masked(&self) -> (Mat3Lanes, Lanes) {
        let cofactor = |r0: usize, r1: usize, c0: usize, c1: usize| {
            self.at(r0, c0) * self.at(r1, c1) - self.at(r0, c1) * self.at(r1, c0)
        };
        let adjugate = [
            [
                cofactor(1, 2, 1, 2),
                -cofactor(0, 2, 1, 2),
                cofactor(0, 1, 1, 2),
            ],
            [
                -cofactor(1, 2, 0, 2),
                cofactor(0, 2, 0, 2),
                -cofactor(0, 1, 0, 2),
            ],
            [
                cofactor(1, 2, 0, 1),
                -cofactor(0, 2, 0, 1),
                cofactor(0, 1, 0, 1),
            ],
        ];
        let determinant = self.at(0, 0) * adjugate[0][0]
            + self.at(0, 1) * adjugate[1][0]
            + self.at(0, 2) * adjugate[2][0];
        let invertible = determinant
            .abs()
            .simd_gt(Lanes::splat(solver::SINGULAR_DETERMINANT));
        let scale = Lanes::splat(1.0) / determinant;
        let row = |r: [Lanes; 3]| Vec3Lanes {
            x: r[0] * scale,
            y: r[1] * scale,
            z: r[2] * scale,
        };
        (
            Mat3Lanes {
                rows: adjugate.map(row),
            },
            invertible,
        )
    }

    /// nalgebra's 3 x 3 determinant, term for term.
    #[inline(always)]
    pub(crate) fn determinant(&self) -> Lanes {
        let [r1, r2, r3] = self.rows;
        let minor_23 = r2.y * r3.z - r3.y * r2.z;
        let minor_13 = r2.x * r3.z - r3.x * r2.z;
        let minor_12 = r2.x * r3.y - r3.x * r2.y;
        r1.x * minor_23 - r1.y * minor_13 + r1.z * minor_12
    }

    /// M v, each component summed over the columns in order, as nalgebra's product does.
    #[inline(always)]
    pub(crate) fn mul_vec(&self, v: &Vec3Lanes) -> Vec3Lanes {
        let row = |r: &Vec3Lanes| r.x * v.x + r.y * v.y + r.z * v.z;
        Vec3Lanes {
            x: row(&self.rows[0]),
            y: row(&self.rows[1]),
            z: row(&self.rows[2]),
        }
    }
}

/// `kinematics::IkPoint` for four poses.
#[derive(Debug, Clone, Copy)]
pub(crate) struct IkLanes {
    pub(crate) actuators_m: Vec3Lanes,
    pub(crate) inverse_roots_per_m: Vec3Lanes,
    pub(crate) jacobian: Mat3Lanes,
}

/// The sliders' positions rho(p) alone (no Jacobian), with the mask of the lanes whose legs
/// reach; a refused lane's numbers are meaningless.
#[inline(always)]
pub(crate) fn actuators_masked(
    geometry: &Geometry,
    p: &Vec3Lanes,
) -> (Vec3Lanes, Vec3Lanes, Lanes) {
    let l2 = Lanes::splat(geometry.leg_length_m * geometry.leg_length_m);
    let (sx, sy, sz) = (p.x * p.x, p.y * p.y, p.z * p.z);
    let args = Vec3Lanes {
        x: l2 - sy - sz,
        y: l2 - sx - sz,
        z: l2 - sx - sy,
    };
    let zero = Lanes::splat(0.0);
    // simd_gt is false for NaN, as the scalar test's `<= 0.0 || is_nan` refuses it.
    let reachable = args.x.simd_gt(zero) & args.y.simd_gt(zero) & args.z.simd_gt(zero);
    let roots = Vec3Lanes {
        x: args.x.sqrt(),
        y: args.y.sqrt(),
        z: args.z.sqrt(),
    };
    let [s0, s1, s2] = geometry.configuration_signs.map(Lanes::splat);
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
pub(crate) fn evaluate_masked(geometry: &Geometry, p: &Vec3Lanes) -> (IkLanes, Lanes) {
    let (actuators, roots, reachable) = actuators_masked(geometry, p);
    let [s0, s1, s2] = geometry.configuration_signs.map(Lanes::splat);
    let zero = Lanes::splat(0.0);
    let one = Lanes::splat(1.0);
    let inverse_roots = Vec3Lanes {
        x: one / roots.x,
        y: one / roots.y,
        z: one / roots.z,
    };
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
    let accepted = reachable & jacobian.determinant().simd_gt(zero);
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
pub(crate) fn evaluate(geometry: &Geometry, p: &Vec3Lanes) -> Option<IkLanes> {
    let (ik, accepted) = evaluate_masked(geometry, p);
    accepted.all().then_some(ik)
}

impl IkLanes {
    /// `IkPoint::velocity_term` for four instants.
    #[inline(always)]
    pub(crate) fn velocity_term(
        &self,
        geometry: &Geometry,
        p: &Vec3Lanes,
        v: &Vec3Lanes,
    ) -> Vec3Lanes {
        let [s0, s1, s2] = geometry.configuration_signs.map(Lanes::splat);
        let inv = &self.inverse_roots_per_m;
        let term =
            |sign: Lanes, inv: Lanes, v2: Lanes, w: Lanes| -sign * inv * (v2 + w * w * inv * inv);
        Vec3Lanes {
            x: term(s0, inv.x, v.y * v.y + v.z * v.z, p.y * v.y + p.z * v.z),
            y: term(s1, inv.y, v.x * v.x + v.z * v.z, p.x * v.x + p.z * v.z),
            z: term(s2, inv.z, v.x * v.x + v.y * v.y, p.x * v.x + p.y * v.y),
        }
    }
}

/// `ComModel::jacobian` for four poses: a/M J + b/M I.
#[inline(always)]
pub(crate) fn com_jacobian(com: &ComModel, ik: &IkLanes) -> Mat3Lanes {
    let (a, b) = (
        Lanes::splat(com.actuator_share()),
        Lanes::splat(com.platform_share()),
    );
    let zero = Lanes::splat(0.0);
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
pub(crate) fn com_of_state(
    com: &ComModel,
    actuators_m: &Vec3Lanes,
    platform_m: &Vec3Lanes,
) -> Vec3Lanes {
    let offset = Lanes::splat(com.offset_share());
    let with_offset = |v: Lanes| v + offset;
    let sum = actuators_m
        .scale(Lanes::splat(com.actuator_share()))
        .add(platform_m.scale(Lanes::splat(com.platform_share())));
    Vec3Lanes {
        x: with_offset(sum.x),
        y: with_offset(sum.y),
        z: with_offset(sum.z),
    }
}

/// `DynamicsModel::shaking_moment_nm` for four instants.
#[inline(always)]
pub(crate) fn shaking_moment_nm(
    dynamics: &DynamicsModel,
    p: &Vec3Lanes,
    p_acc: &Vec3Lanes,
    rho: &Vec3Lanes,
    rho_acc: &Vec3Lanes,
) -> Vec3Lanes {
    let (platform, cross, offset) = dynamics.moment_coefficients();
    let rate = p
        .cross(*p_acc)
        .scale(Lanes::splat(platform))
        .add(
            rho.cross(*p_acc)
                .add(p.cross(*rho_acc))
                .scale(Lanes::splat(cross)),
        )
        .add(
            Vec3Lanes {
                x: rho_acc.z,
                y: rho_acc.x,
                z: rho_acc.y,
            }
            .scale(Lanes::splat(offset)),
        );
    Vec3Lanes {
        x: -rate.x,
        y: -rate.y,
        z: -rate.z,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::dynamics::LinkMotion;
    use crate::kinematics;
    use crate::params::RobotParams;

    /// Three reachable poses and, in lane 3, one the x leg cannot reach (y^2 + z^2 > L^2).
    const POSES: [[f64; 3]; LANES] = [
        [0.01, 0.02, -0.03],
        [-0.1, 0.07, -0.11],
        [0.12, -0.05, 0.08],
        [0.0, 0.3, 0.3],
    ];

    fn poses() -> [Vec3; LANES] {
        POSES.map(Vec3::from)
    }

    #[test]
    fn each_lane_is_the_scalar_kinematics_to_the_last_bit_and_a_refusal_is_masked() {
        let params = RobotParams::default();
        let (ik, accepted) = evaluate_masked(&params.geometry, &Vec3Lanes::from_vectors(&poses()));
        assert_eq!(accepted.to_bitmask(), 0b0111);
        assert!(evaluate(&params.geometry, &Vec3Lanes::from_vectors(&poses())).is_none());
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
            assert_ne!(invertible.to_bitmask() & (1 << lane), 0);
            for (r, row) in inverse_rows.iter().enumerate() {
                assert_eq!(row[lane], scalar_inverse.row(r).transpose(), "lane {lane}");
            }
        }
    }

    #[test]
    fn each_lane_is_the_scalar_moment_and_velocity_term_to_the_last_bit() {
        let params = RobotParams::default();
        let dynamics = DynamicsModel::new(&params);
        let p = poses().map(|p| p * 0.5);
        let ik = evaluate(&params.geometry, &Vec3Lanes::from_vectors(&p)).expect("reachable");
        let velocity = [0.3, -0.2, 0.1, 0.05].map(|v| Vec3::new(v, 2.0 * v, -v));
        let accel = [1.5, -0.7, 2.2, -3.1].map(|a| Vec3::new(-a, 0.5 * a, a));
        let rho_accel = [0.4, 1.1, -0.9, 2.5].map(|a| Vec3::new(a, -a, 0.3 * a));
        let lanes_term = ik
            .velocity_term(
                &params.geometry,
                &Vec3Lanes::from_vectors(&p),
                &Vec3Lanes::from_vectors(&velocity),
            )
            .to_vectors();
        let lanes_moment = shaking_moment_nm(
            &dynamics,
            &Vec3Lanes::from_vectors(&p),
            &Vec3Lanes::from_vectors(&accel),
            &ik.actuators_m,
            &Vec3Lanes::from_vectors(&rho_accel),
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
