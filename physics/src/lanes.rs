//! Four instants at once in SIMD lanes: the vector and matrix types of the lanes' sampler.
//!
//! Each lane computes what the scalar code computes for its instant, operation for operation
//! (the same formulas in the same order, IEEE arithmetic without fused multiply-adds), so a lane
//! gives the scalar result to the last bit; the one exception is `seeded_roots`, whose square
//! roots come from a neighbouring sample's and are a few ulps off. Only what succeeds in every
//! lane is handed on: where any lane fails, the caller goes back to the scalar code, which words
//! the refusal.
//!
//! The types are generic over `fearless_simd`'s instruction set: the caller picks the best one
//! the CPU has at run time (AVX2 takes the four lanes in one instruction, SSE4.2 in two, the
//! WebAssembly build uses its SIMD128), so one build runs on any x86-64 and is fast on a new one.

use fearless_simd::prelude::*;
use fearless_simd::{f64x4, mask64x4};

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
/// reason the hot paths of the lanes' modules call `#[inline(always)]` functions, not closures,
/// except for closures called in place, which LLVM inlines.
#[inline(always)]
pub(crate) fn configuration_signs<S: Simd>(simd: S, geometry: &Geometry) -> [Lanes<S>; 3] {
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
