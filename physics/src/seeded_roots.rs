//! The legs' square roots without a square root or a division, from a close seed of each
//! 1/root: for the COM line's samples, whose neighbours' roots are known.

use fearless_simd::prelude::*;

use super::lane_kinematics::{self, IkLanes, assemble, root_arguments};
use super::lanes::{Mask, Vec3Lanes, configuration_signs, splat};
use super::params::Geometry;

/// How far a seed's x y^2 may be from 1 (x the root's argument, y the seed for 1/sqrt x) for
/// one Newton step: a seed y (1 + e) leaves x y^2 - 1 = 2e + e^2, and a step leaves a relative
/// error of 3/2 e^2, so |e| < 1e-8 leaves 1.5e-16, below an ulp. The cubic's seeds meet it at
/// the paper's 1001 samples.
const ONE_STEP_CHECK: f64 = 2e-8;

/// The same bound for two steps, which leave 3.4 e^4: |e| < 5e-5 leaves 2.1e-17. The seeds of
/// a map's 201 samples need them.
const TWO_STEP_CHECK: f64 = 1e-4;

/// One Newton step towards 1/sqrt x from y in each coordinate, given x y^2 - 1.
#[inline(always)]
fn step<S: Simd>(y: &Vec3Lanes<S>, check: &Vec3Lanes<S>) -> Vec3Lanes<S> {
    let half = splat(y.x.simd, 0.5);
    Vec3Lanes {
        x: y.x - half * y.x * check.x,
        y: y.y - half * y.y * check.y,
        z: y.z - half * y.z * check.z,
    }
}

/// x y^2 - 1 in each coordinate.
#[inline(always)]
fn seed_check<S: Simd>(args: &Vec3Lanes<S>, y: &Vec3Lanes<S>) -> Vec3Lanes<S> {
    let one = splat(y.x.simd, 1.0);
    Vec3Lanes {
        x: args.x * y.x * y.x - one,
        y: args.y * y.y * y.y - one,
        z: args.z * y.z * y.z - one,
    }
}

/// Where every coordinate's |x y^2 - 1| is below the bound; false for NaN.
#[inline(always)]
fn within<S: Simd>(check: &Vec3Lanes<S>, bound: f64) -> Mask<S> {
    check.x.abs().simd_lt(bound) & check.y.abs().simd_lt(bound) & check.z.abs().simd_lt(bound)
}

/// `actuators_masked` without a square root or a division, for a pose whose 1/root each leg
/// knows closely (a neighbouring sample's): one or two Newton steps for the reciprocal square
/// root, y (1 - (x y^2 - 1) / 2), then root = x y. Gives the sliders' positions, 1/root, and
/// the mask of the lanes that reach and whose seed was close enough (`TWO_STEP_CHECK`);
/// elsewhere the caller takes the exact square roots. Within a few ulps of them, not to the
/// last bit.
#[inline(always)]
fn actuators_seeded<S: Simd>(
    geometry: &Geometry,
    p: &Vec3Lanes<S>,
    seed_inverse_roots: &Vec3Lanes<S>,
) -> (Vec3Lanes<S>, Vec3Lanes<S>, Mask<S>) {
    let simd = p.x.simd;
    let args = root_arguments(geometry, p);
    let check = seed_check(&args, seed_inverse_roots);
    let mut inverse_roots = step(seed_inverse_roots, &check);
    // A negative or NaN argument leaves check < -1 or NaN, which fails both bounds. x y^2 is
    // even in y: a seed near -1/sqrt x would pass them and give root = -sqrt x, so its sign is
    // tested too.
    let seed = seed_inverse_roots;
    let reachable = args.x.simd_gt(0.0)
        & args.y.simd_gt(0.0)
        & args.z.simd_gt(0.0)
        & seed.x.simd_gt(0.0)
        & seed.y.simd_gt(0.0)
        & seed.z.simd_gt(0.0);
    let usable = if within(&check, ONE_STEP_CHECK).all_true() {
        reachable
    } else {
        inverse_roots = step(&inverse_roots, &seed_check(&args, &inverse_roots));
        reachable & within(&check, TWO_STEP_CHECK)
    };
    let [s0, s1, s2] = configuration_signs(simd, geometry);
    let actuators = Vec3Lanes {
        x: p.x + s0 * (args.x * inverse_roots.x),
        y: p.y + s1 * (args.y * inverse_roots.y),
        z: p.z + s2 * (args.z * inverse_roots.z),
    };
    (actuators, inverse_roots, usable)
}

/// `evaluate_masked` from a close seed of each leg's 1/root (see `actuators_seeded`), with the
/// mask of the lanes it accepts and whose seed was close enough.
#[inline(always)]
fn evaluate_seeded<S: Simd>(
    geometry: &Geometry,
    p: &Vec3Lanes<S>,
    seed_inverse_roots: &Vec3Lanes<S>,
) -> (IkLanes<S>, Mask<S>) {
    let (actuators, inverse_roots, usable) = actuators_seeded(geometry, p, seed_inverse_roots);
    assemble(geometry, p, actuators, inverse_roots, usable)
}

/// `evaluate_masked`'s result: from the seeds where every lane's is close enough, from the
/// square roots otherwise (a lane out of reach fails the seeds' check too, and the square roots
/// then refuse it as `evaluate_masked` does).
#[inline(always)]
pub(crate) fn evaluate_near<S: Simd>(
    geometry: &Geometry,
    p: &Vec3Lanes<S>,
    seed_inverse_roots: &Vec3Lanes<S>,
) -> (IkLanes<S>, Mask<S>) {
    let (ik, accepted) = evaluate_seeded(geometry, p, seed_inverse_roots);
    if accepted.all_true() {
        return (ik, accepted);
    }
    #[cfg(test)]
    tests::SQUARE_ROOT_FALLBACKS.with(|count| count.set(count.get() + 1));
    lane_kinematics::evaluate_masked(geometry, p)
}

#[cfg(test)]
pub(crate) mod tests {
    use std::cell::Cell;

    use super::*;
    use crate::kinematics::Vec3;
    use crate::lane_kinematics::tests::poses;
    use crate::lanes::{LANES, bitmask, on_every_level};
    use crate::params::RobotParams;

    thread_local! {
        /// How many of this thread's evaluations `evaluate_near` took from the square roots.
        pub(crate) static SQUARE_ROOT_FALLBACKS: Cell<usize> = const { Cell::new(0) };
    }

    #[test]
    fn seeded_roots_are_within_ulps_of_the_square_roots_and_a_far_seed_is_refused() {
        on_every_level!(seeded_roots);
    }

    fn seeded_roots<S: Simd>(simd: S) {
        // With lane 3 out of the x leg's reach (so every group takes the second Newton step),
        // and with a reachable pose there.
        let mut reachable = poses();
        reachable[3] = Vec3::new(0.05, -0.04, 0.06);
        for (poses, reach) in [(poses(), 0b0111), (reachable, 0b1111)] {
            seeded_roots_at(simd, &poses, reach);
        }
    }

    fn seeded_roots_at<S: Simd>(simd: S, poses: &[Vec3; LANES], reach: u8) {
        let geometry = RobotParams::default().geometry;
        let l2 = geometry.leg_length_m * geometry.leg_length_m;
        // Each leg's root by f64::sqrt, as the test works it out (NaN out of reach).
        let roots = poses.map(|p| {
            Vec3::new(
                (l2 - p.y * p.y - p.z * p.z).sqrt(),
                (l2 - p.x * p.x - p.z * p.z).sqrt(),
                (l2 - p.x * p.x - p.y * p.y).sqrt(),
            )
        });
        let lanes = Vec3Lanes::from_vectors(simd, poses);
        let close_to = |expected: f64, actual: f64| {
            (actual - expected).abs() <= 4.0 * f64::EPSILON * expected.abs()
        };
        // Where every lane's seeds are close, one off by 1e-9 or 9e-9 takes one Newton step,
        // one off by 3e-8 (just past the one-step bound, where one step would leave 6 ulps)
        // and one off by 4e-5 two, one off by 2e-4 is refused; so is a seed of the wrong sign,
        // which passes the check on x y^2. Where a lane is out of reach, every group takes two.
        let cases = [
            (1e-9, reach),
            (9e-9, reach),
            (3e-8, reach),
            (-4e-5, reach),
            (2e-4, 0),
            (-2.0, 0),
        ];
        for (relative, expected_mask) in cases {
            let seeds = roots.map(|r| r.map(|root| (1.0 + relative) / root));
            let seeds = Vec3Lanes::from_vectors(simd, &seeds);
            let (ik, usable) = evaluate_seeded(&geometry, &lanes, &seeds);
            assert_eq!(bitmask(usable), expected_mask, "seeds off by {relative}");
            let (actuators, inverse) = (
                ik.actuators_m.to_vectors(),
                ik.inverse_roots_per_m.to_vectors(),
            );
            for lane in (0..LANES).filter(|lane| expected_mask & (1 << lane) != 0) {
                let (p, root) = (poses[lane], roots[lane]);
                for axis in 0..3 {
                    let sign = geometry.configuration_signs[axis];
                    let rho = p[axis] + sign * root[axis];
                    let at = format!("lane {lane}, axis {axis}, seeds off by {relative}");
                    assert!(close_to(rho, actuators[lane][axis]), "{at}");
                    assert!(close_to(1.0 / root[axis], inverse[lane][axis]), "{at}");
                }
            }
        }
    }
}
