//! The usable workspace: the largest cube about home whose poses are all well conditioned.

use super::kinematics::{self, Vec3};
use super::params::Geometry;

/// An axis-aligned box of platform poses.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkspaceBox {
    /// The corner with the smallest coordinates, in metres.
    pub min_m: Vec3,
    /// The corner with the largest coordinates, in metres.
    pub max_m: Vec3,
}

impl WorkspaceBox {
    /// Whether a pose lies inside the box, faces included.
    pub fn contains(&self, pose_m: &Vec3) -> bool {
        (0..3).all(|i| pose_m[i] >= self.min_m[i] && pose_m[i] <= self.max_m[i])
    }
}

/// The default bound: with the prototype, a cube of about +-0.114 m, which holds the paper's motion.
pub const DEFAULT_MIN_INVERSE_CONDITION: f64 = 0.1;

/// Poses checked per edge of the cube; the conditioning varies smoothly, so a 9^3 lattice is
/// enough to find the cube's size to the bisection's resolution.
const LATTICE: usize = 9;

fn lattice_is_good(geometry: &Geometry, half_side_m: f64, min_inverse_condition: f64) -> bool {
    let step = 2.0 * half_side_m / (LATTICE - 1) as f64;
    let coordinate = |k: usize| -half_side_m + step * k as f64;
    // The cube's corners first, its extremes: a cube too large often fails there, in a few
    // poses rather than after much of the lattice (10.0 -> 7.0 ms natively for the cube).
    let last = LATTICE - 1;
    let corners = (0..8_usize).map(|c| [c & 1, c >> 1 & 1, c >> 2 & 1].map(|bit| bit * last));
    let lattice = (0..LATTICE * LATTICE * LATTICE)
        .map(|n| [n % LATTICE, n / LATTICE % LATTICE, n / (LATTICE * LATTICE)]);
    corners.chain(lattice).all(|[i, j, k]| {
        let pose = Vec3::new(coordinate(i), coordinate(j), coordinate(k));
        kinematics::inverse_condition_number(geometry, &pose)
            .is_ok_and(|c| c >= min_inverse_condition)
    })
}

/// The largest cube centred at p = 0 on whose lattice every pose is reachable with an inverse
/// condition number of at least `min_inverse_condition` (for the Orthoglide, a "regular" workspace).
pub fn conditioned_cube(geometry: &Geometry, min_inverse_condition: f64) -> WorkspaceBox {
    let (mut good, mut bad) = (0.0, geometry.leg_length_m);
    // L / 2^16: 5 micrometres for the prototype, under a hundredth of a pixel in a frame;
    // 24 steps took 10 ms natively on every change of the geometry, the first frame's included.
    for _ in 0..16 {
        let mid = 0.5 * (good + bad);
        if lattice_is_good(geometry, mid, min_inverse_condition) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    WorkspaceBox {
        min_m: Vec3::repeat(-good),
        max_m: Vec3::repeat(good),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_cube_is_conditioned_inside_and_not_beyond() {
        let g = Geometry::default();
        let cube = conditioned_cube(&g, 0.3);
        let half = cube.max_m.x;
        assert!(half > 0.05 && half < 0.31, "{half}");
        assert!(lattice_is_good(&g, half, 0.3));
        assert!(!lattice_is_good(&g, half * 1.01, 0.3));
        // A stricter threshold gives a smaller cube.
        assert!(conditioned_cube(&g, 0.6).max_m.x < half);
        // The default cube holds the paper's end pose.
        let paper = conditioned_cube(&g, DEFAULT_MIN_INVERSE_CONDITION);
        assert!(paper.contains(&Vec3::new(-0.1, 0.07, -0.11)));
    }

    #[test]
    fn the_cube_is_found_to_the_stated_resolution() {
        // Against a bisection run to the float's end, its lattice checked pose by pose in the
        // plain order (no corners first).
        let g = Geometry::default();
        let plain_is_good = |half: f64| {
            let step = 2.0 * half / (LATTICE - 1) as f64;
            (0..LATTICE).all(|i| {
                (0..LATTICE).all(|j| {
                    (0..LATTICE).all(|k| {
                        let at = |n: usize| -half + step * n as f64;
                        let pose = Vec3::new(at(i), at(j), at(k));
                        kinematics::inverse_condition_number(&g, &pose)
                            .is_ok_and(|c| c >= DEFAULT_MIN_INVERSE_CONDITION)
                    })
                })
            })
        };
        let (mut good, mut bad) = (0.0, g.leg_length_m);
        for _ in 0..50 {
            let mid = 0.5 * (good + bad);
            if plain_is_good(mid) {
                good = mid;
            } else {
                bad = mid;
            }
        }
        let half = conditioned_cube(&g, DEFAULT_MIN_INVERSE_CONDITION).max_m.x;
        assert!(
            half <= good && good - half <= g.leg_length_m / 65536.0,
            "{half} {good}"
        );
    }
}
