//! The exact reachable workspace of the working assembly mode, and the part of it where the
//! legs stay well conditioned, as radial surfaces about home.
//!
//! Every pose on the segment from home to a boundary point is in the set (the radius is the
//! first exit along its ray, found by marching and then bisection), so the surface is exact
//! for a set that is star-shaped about home, which both sets are for the Orthoglide: the
//! three cylinders L^2 - p_j^2 - p_k^2 > 0 meet in a convex set, and the parallel singularity
//! and the conditioning threshold cut it along surfaces that each ray from home crosses once
//! (a surface where det J only touches zero is not a boundary: see `boundary_radius_m`).

use super::kinematics::{self, Vec3};
use super::params::Geometry;

/// Which set a surface bounds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Region {
    /// Every pose the working mode reaches: all three legs reach, short of the parallel
    /// singularity.
    Reachable,
    /// The reachable poses whose inverse condition number is at least this.
    Conditioned(f64),
}

impl Region {
    /// Whether a pose belongs to the set.
    pub fn contains(self, geometry: &Geometry, pose_m: &Vec3) -> bool {
        match self {
            Region::Reachable => kinematics::evaluate(geometry, pose_m).is_ok(),
            Region::Conditioned(threshold) => {
                kinematics::inverse_condition_number(geometry, pose_m).is_ok_and(|c| c >= threshold)
            }
        }
    }
}

/// A closed surface given by its radius from home in each direction of a latitude-longitude
/// grid (poles included).
#[derive(Debug, Clone, PartialEq)]
pub struct RadialSurface {
    /// The set it bounds.
    pub region: Region,
    /// Latitude rows, pole to pole, both poles included.
    pub rows: usize,
    /// Longitude columns around the vertical axis.
    pub columns: usize,
    /// `radii_m[row * columns + column]`, in metres.
    pub radii_m: Vec<f64>,
}

/// March steps per leg length before bisecting: fine enough not to step over a thin part.
const MARCH_STEPS: usize = 96;
/// Bisections of the last step: 2^-30 of L/96 is far below a nanometre.
const BISECTIONS: usize = 30;

/// The unit direction of grid point (row, column): latitude from +z (row 0) to -z.
pub fn direction(rows: usize, columns: usize, row: usize, column: usize) -> Vec3 {
    let polar = std::f64::consts::PI * row as f64 / (rows - 1) as f64;
    let azimuth = std::f64::consts::TAU * column as f64 / columns as f64;
    Vec3::new(
        polar.sin() * azimuth.cos(),
        polar.sin() * azimuth.sin(),
        polar.cos(),
    )
}

/// How far from home the set reaches along `direction`: the first exit, to below a nanometre.
pub fn boundary_radius_m(geometry: &Geometry, region: Region, direction: &Vec3) -> f64 {
    // The cylinders alone keep every pose within sqrt(3/2) L of home.
    let limit_m = 1.5 * geometry.leg_length_m;
    let step_m = geometry.leg_length_m / MARCH_STEPS as f64;
    let inside = |r: f64| region.contains(geometry, &(direction * r));
    let mut good = 0.0;
    while good + step_m <= limit_m {
        let next = good + step_m;
        // In the all-negative octant the sphere |p| = L holds poses where every slider sits at
        // O and the three legs coincide: det J touches zero there without changing sign, so
        // the set goes on beyond. A refused pose with accepted ones just past it is such a
        // touch, not the boundary.
        let touch = || (1..=3).any(|k| inside(next + step_m * 0.01 * k as f64));
        if inside(next) || touch() {
            good = next;
        } else {
            break;
        }
    }
    let mut bad = (good + step_m).min(limit_m);
    for _ in 0..BISECTIONS {
        let mid = 0.5 * (good + bad);
        if inside(mid) {
            good = mid;
        } else {
            bad = mid;
        }
    }
    good
}

impl RadialSurface {
    /// The boundary of `region` on a `rows` x `columns` grid of directions (at least 3 x 3).
    pub fn of(geometry: &Geometry, region: Region, rows: usize, columns: usize) -> Self {
        let (rows, columns) = (rows.max(3), columns.max(3));
        let radii_m = (0..rows * columns)
            .map(|n| {
                let d = direction(rows, columns, n / columns, n % columns);
                boundary_radius_m(geometry, region, &d)
            })
            .collect();
        Self {
            region,
            rows,
            columns,
            radii_m,
        }
    }

    /// The boundary point of grid point (row, column), in metres.
    pub fn point(&self, row: usize, column: usize) -> Vec3 {
        let column = column % self.columns;
        direction(self.rows, self.columns, row, column) * self.radii_m[row * self.columns + column]
    }

    /// The grid's edges as segments: the latitude rings and the meridians.
    pub fn edges(&self) -> Vec<[Vec3; 2]> {
        let mut edges = Vec::with_capacity(2 * self.rows * self.columns);
        for row in 0..self.rows {
            for column in 0..self.columns {
                if row > 0 && row + 1 < self.rows {
                    edges.push([self.point(row, column), self.point(row, column + 1)]);
                }
                if row + 1 < self.rows {
                    edges.push([self.point(row, column), self.point(row + 1, column)]);
                }
            }
        }
        edges
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn along_an_axis_the_reach_is_where_a_leg_or_the_singularity_stops_it() {
        let g = Geometry::default();
        // Along +z only the x and y legs' cylinders bound the pose (z^2 < L^2), unless the
        // parallel singularity comes first; the radius is where evaluate stops accepting.
        let r = boundary_radius_m(&g, Region::Reachable, &Vec3::z());
        assert!(kinematics::evaluate(&g, &(Vec3::z() * (r * 0.999))).is_ok());
        assert!(kinematics::evaluate(&g, &(Vec3::z() * (r * 1.001))).is_err());
        assert!(r <= g.leg_length_m + 1e-9, "{r}");
    }
}
