//! Four instants at once in SIMD lanes: the vector and kinematics types of the lanes' sampler.
//!
//! Each lane computes what the scalar code computes for its instant, operation for operation
//! (the same formulas in the same order, IEEE arithmetic without fused multiply-adds), so a lane
//! gives the scalar result to the last bit. Only what succeeds in every lane is handed on: where
//! any lane fails, the caller goes back to the scalar code, which words the refusal.
//!
//! The types are generic over `fearless_simd`'s instruction set: the caller picks the best one
//! the CPU has at run time (AVX2 takes the four lanes in one instruction, SSE4.2 in two, the
//! WebAssembly build uses its SIMD128), so one build runs on any x86-64 and is fast on a new one.

use fearless_simd::prelude::*;
use fearless_simd::{f64x4, mask64x4};

use super::com::ComModel;
use super::dynamics::DynamicsModel;
use super::kinematics::Vec3;
use super::params::Geometry;
use super::solver;

/// One f64 per lane.
pub(crate) type Lanes<S> = f64x4<S>;

/// One flag per lane, as a comparison leaves it (all bits set where true).
pub(crate) type Mask<S> = mask64x4<S>;

/// The number of instants worked on at once.
pub(crate) const LANES: usize = 4;

/// The same number in every lane.
#[inline(always)]
pub(crate) fn splat<S: Simd>(simd: S, value: f64) -> Lanes<S> {
    f64x4::splat(simd, value)
}

/// Lane i holds `values[i]`.
#[inline(always)]
pub(crate) fn from_array<S: Simd>(simd: S, values: [f64; LANES]) -> Lanes<S> {
    f64x4::simd_from(simd, values)
}

/// The legs' configuration signs, one lane vector each. Written out rather than through
/// `array::map`: a closure that is not inlined runs without the caller's target features, and
/// then every SIMD operation in it is a function call (measured: 2-3x slower). For the same
/// reason the hot paths here and in `lane_sampler` call `#[inline(always)]` functions, not closures,
/// except for closures called in place, which LLVM inlines.
#[inline(always)]
fn configuration_signs<S: Simd>(simd: S, geometry: &Geometry) -> [Lanes<S>; 3] {
    let [s0, s1, s2] = geometry.configuration_signs;
    [splat(simd, s0), splat(simd, s1), splat(simd, s2)]
}

/// Bit i set where lane i's flag is.
#[inline(always)]
pub(crate) fn bitmask<S: Simd>(mask: Mask<S>) -> u8 {
    mask.iter().enumerate().fold(0, |bits, (lane, &flag)| {
        bits | (u8::from(flag != 0) << lane)
    })
}

/// A 3-vector per lane, stored as three lane vectors (x of every lane, then y, then z).
#[derive(Clone, Copy)]
pub(crate) struct Vec3Lanes<S: Simd> {
    pub(crate) x: Lanes<S>,
    pub(crate) y: Lanes<S>,
    pub(crate) z: Lanes<S>,
}

impl<S: Simd> Vec3Lanes<S> {
    /// The same vector in every lane.
    #[inline(always)]
    pub(crate) fn splat(simd: S, v: &Vec3) -> Self {
        Self {
            x: splat(simd, v.x),
            y: splat(simd, v.y),
            z: splat(simd, v.z),
        }
    }

    /// Lane i holds `vectors[i]`.
    #[inline(always)]
    pub(crate) fn from_vectors(simd: S, vectors: &[Vec3; LANES]) -> Self {
        Self {
            x: from_array(simd, vectors.map(|v| v.x)),
            y: from_array(simd, vectors.map(|v| v.y)),
            z: from_array(simd, vectors.map(|v| v.z)),
        }
    }

    /// The vector in each lane.
    #[inline(always)]
    pub(crate) fn to_vectors(self) -> [Vec3; LANES] {
        let (x, y, z) = (*self.x, *self.y, *self.z);
        std::array::from_fn(|i| Vec3::new(x[i], y[i], z[i]))
    }
    /// Every lane's vector times that lane's factor.
    #[inline(always)]
    pub(crate) fn scale(self, factor: Lanes<S>) -> Self {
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

    /// x x' + y y' + z z', summed in that order, as a row of nalgebra's matrix product.
    #[inline(always)]
    pub(crate) fn dot(self, other: &Self) -> Lanes<S> {
        self.x * other.x + self.y * other.y + self.z * other.z
    }

    /// As nalgebra's `norm_squared`: x^2 + y^2 + z^2, summed in that order.
    #[inline(always)]
    pub(crate) fn norm_squared(self) -> Lanes<S> {
        self.x * self.x + self.y * self.y + self.z * self.z
    }
}

/// A 3 x 3 matrix per lane, by rows.
#[derive(Clone, Copy)]
pub(crate) struct Mat3Lanes<S: Simd> {
    pub(crate) rows: [Vec3Lanes<S>; 3],
}

impl<S: Simd> Mat3Lanes<S> {
    /// Lane `lane`'s matrix in every lane.
    #[inline(always)]
    pub(crate) fn lane(&self, lane: usize) -> Self {
        let simd = self.rows[0].x.simd;
        let [r0, r1, r2] = self.rows;
        Self {
            rows: [
                Vec3Lanes::splat(simd, &r0.to_vectors()[lane]),
                Vec3Lanes::splat(simd, &r1.to_vectors()[lane]),
                Vec3Lanes::splat(simd, &r2.to_vectors()[lane]),
            ],
        }
    }

    /// The entry at row r, column c.
    #[inline(always)]
    fn at(&self, r: usize, c: usize) -> Lanes<S> {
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
    pub(crate) fn inverse_masked(&self) -> (Self, Mask<S>) {
        let cofactor = |r0, r1, c0, c1| self.minor(r0, r1, c0, c1);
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
        let invertible = determinant.abs().simd_gt(solver::SINGULAR_DETERMINANT);
        let scale = splat(determinant.simd, 1.0) / determinant;
        let row = |[x, y, z]: [Lanes<S>; 3]| Vec3Lanes { x, y, z }.scale(scale);
        (
            Mat3Lanes {
                rows: [row(adjugate[0]), row(adjugate[1]), row(adjugate[2])],
            },
            invertible,
        )
    }

    /// The 2 x 2 minor of rows r0, r1 and columns c0, c1.
    #[inline(always)]
    fn minor(&self, r0: usize, r1: usize, c0: usize, c1: usize) -> Lanes<S> {
        self.at(r0, c0) * self.at(r1, c1) - self.at(r0, c1) * self.at(r1, c0)
    }

    /// nalgebra's 3 x 3 determinant, term for term.
    #[inline(always)]
    pub(crate) fn determinant(&self) -> Lanes<S> {
        let [r1, r2, r3] = self.rows;
        let minor_23 = r2.y * r3.z - r3.y * r2.z;
        let minor_13 = r2.x * r3.z - r3.x * r2.z;
        let minor_12 = r2.x * r3.y - r3.x * r2.y;
        r1.x * minor_23 - r1.y * minor_13 + r1.z * minor_12
    }

    /// M v, each component summed over the columns in order, as nalgebra's product does.
    #[inline(always)]
    pub(crate) fn mul_vec(&self, v: &Vec3Lanes<S>) -> Vec3Lanes<S> {
        Vec3Lanes {
            x: self.rows[0].dot(v),
            y: self.rows[1].dot(v),
            z: self.rows[2].dot(v),
        }
    }
}

/// `kinematics::IkPoint` for four poses.
#[derive(Clone, Copy)]
pub(crate) struct IkLanes<S: Simd> {
    pub(crate) actuators_m: Vec3Lanes<S>,
    pub(crate) inverse_roots_per_m: Vec3Lanes<S>,
    pub(crate) jacobian: Mat3Lanes<S>,
}

/// The sliders' positions rho(p) alone (no Jacobian), with the mask of the lanes whose legs
/// reach; a refused lane's numbers are meaningless.
#[inline(always)]
pub(crate) fn actuators_masked<S: Simd>(
    geometry: &Geometry,
    p: &Vec3Lanes<S>,
) -> (Vec3Lanes<S>, Vec3Lanes<S>, Mask<S>) {
    let simd = p.x.simd;
    let l2 = splat(simd, geometry.leg_length_m * geometry.leg_length_m);
    let (sx, sy, sz) = (p.x * p.x, p.y * p.y, p.z * p.z);
    let args = Vec3Lanes {
        x: l2 - sy - sz,
        y: l2 - sx - sz,
        z: l2 - sx - sy,
    };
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
    let simd = p.x.simd;
    let (actuators, roots, reachable) = actuators_masked(geometry, p);
    let [s0, s1, s2] = configuration_signs(simd, geometry);
    let one = splat(simd, 1.0);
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

/// In tests: runs a check generic over the instruction set on the plain fallback and on each x86
/// set this CPU has, inside that set's target features as `fearless_simd::dispatch!` would, and
/// gives each run's result with the set's name.
#[cfg(test)]
macro_rules! on_every_level {
    ($check:ident) => {{
        // On a thread with a large stack: unoptimised, the sampler's inlined generic code keeps
        // every temporary apart and overflowed a test thread's 2 MiB.
        std::thread::Builder::new()
            .stack_size(64 << 20)
            .spawn(|| {
                #[allow(unused_mut, reason = "only x86 adds to the fallback's result")]
                let mut results = vec![("fallback", $check(fearless_simd::Fallback::new()))];
                #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
                {
                    let level = fearless_simd::Level::new();
                    if let Some(sse) = level.as_sse4_2() {
                        results.push(("sse4.2", sse.vectorize(|| $check(sse))));
                    }
                    if let Some(avx) = level.as_avx2() {
                        results.push(("avx2", avx.vectorize(|| $check(avx))));
                    }
                }
                results
            })
            .expect("a test thread starts")
            .join()
            // The check's thread has printed a failure's message; the test fails with it.
            .unwrap_or_else(|panic| std::panic::resume_unwind(panic))
    }};
}
#[cfg(test)]
pub(crate) use on_every_level;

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
