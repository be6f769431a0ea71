//! Reduction maps: the comparison for every target on a square grid of a plane slice (or of a
//! stack of slices, a 3D grid), from one start.

use super::error::PhysicsError;
use super::kinematics::Vec3;
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest};
use super::sampling::Detail;
use super::sweep::{self, SweepPoint};

/// The largest grid side a map accepts: 201^2 points is already a minute of work natively.
pub const MAX_RESOLUTION: usize = 201;

/// Where a map looks and how finely.
#[derive(Debug, Clone, PartialEq)]
pub struct MapSpec {
    /// The slice.
    pub plane: Plane,
    /// The coordinate along the plane's normal, in metres.
    pub at_m: f64,
    /// The grid covers [-extent, extent] on both in-plane axes, in metres.
    pub extent_m: f64,
    /// Grid points per side, both edges included; odd sizes have a point on each axis.
    pub resolution: usize,
}

/// Why a map's own settings were refused (the motion's are [`PhysicsError`]s).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum MapError {
    /// The extent is not a positive length no longer than the leg.
    #[error("extent {extent_m} m must lie in (0, {leg_length_m}] m (the leg length)")]
    Extent {
        /// The refused extent.
        extent_m: f64,
        /// The robot's leg length, the largest sensible extent.
        leg_length_m: f64,
    },
    /// The resolution is below 2 or above [`MAX_RESOLUTION`].
    #[error("resolution {0} must lie in [2, {MAX_RESOLUTION}]")]
    Resolution(usize),
    /// The plane offset is not finite or beyond the leg length.
    #[error("plane offset {at_m} m must lie in [-{leg_length_m}, {leg_length_m}] m")]
    Offset {
        /// The refused offset.
        at_m: f64,
        /// The robot's leg length.
        leg_length_m: f64,
    },
    /// No case to compare.
    #[error("a map needs at least one case")]
    NoCases,
    /// The motion or robot was refused.
    #[error(transparent)]
    Physics(#[from] PhysicsError),
}

/// One grid point of a map.
#[derive(Debug, Clone, PartialEq)]
pub struct MapCell {
    /// The platform target of this cell, in metres.
    pub target_m: Vec3,
    /// The comparison to that target.
    pub point: SweepPoint,
}

/// A solved map: `resolution^2` cells, row by row (the second in-plane axis outer).
#[derive(Debug, Clone, PartialEq)]
pub struct ReductionMap {
    /// What was mapped.
    pub spec: MapSpec,
    /// The start every motion leaves from, in metres.
    pub from_m: Vec3,
    /// The cells, `cells[row * resolution + column]`.
    pub cells: Vec<MapCell>,
}

impl MapSpec {
    /// The in-plane coordinates of grid index `k` (0..resolution), in metres.
    pub fn coordinate_m(&self, k: usize) -> f64 {
        -self.extent_m + 2.0 * self.extent_m * k as f64 / (self.resolution - 1) as f64
    }

    /// Every cell's target, row by row.
    pub fn targets(&self) -> Vec<Vec3> {
        (0..self.resolution * self.resolution)
            .map(|n| {
                let (row, column) = (n / self.resolution, n % self.resolution);
                plane_point(
                    self.plane,
                    self.coordinate_m(column),
                    self.coordinate_m(row),
                    self.at_m,
                )
            })
            .collect()
    }

    fn check(&self, robot: &RobotParams) -> Result<(), MapError> {
        let leg_length_m = robot.geometry.leg_length_m;
        if !(self.extent_m > 0.0 && self.extent_m <= leg_length_m) {
            return Err(MapError::Extent {
                extent_m: self.extent_m,
                leg_length_m,
            });
        }
        if !(2..=MAX_RESOLUTION).contains(&self.resolution) {
            return Err(MapError::Resolution(self.resolution));
        }
        // NaN fails this test too.
        if self.at_m.is_nan() || self.at_m.abs() > leg_length_m {
            return Err(MapError::Offset {
                at_m: self.at_m,
                leg_length_m,
            });
        }
        Ok(())
    }
}

/// The comparison from `request.from_m` to every target of the grid (`request.to_m` is
/// ignored). What all cells share is checked first and refused as a whole; what goes wrong at
/// one target is that cell's status.
pub fn map_plane(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    cases: &[CaseSpec],
    spec: &MapSpec,
) -> Result<ReductionMap, MapError> {
    map_plane_with(robot, planner, request, cases, spec, Detail::Loads)
}

/// [`map_plane`] with the figures `detail` asks for: [`Detail::Full`] adds each case's peak
/// actuator power, from the full simulation's samples streamed (none stored); about 1.4 times
/// the time of the loads alone (criterion's `map/`).
pub fn map_plane_with(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    cases: &[CaseSpec],
    spec: &MapSpec,
    detail: Detail,
) -> Result<ReductionMap, MapError> {
    robot.validate().map_err(PhysicsError::from)?;
    spec.check(robot)?;
    if cases.is_empty() {
        return Err(MapError::NoCases);
    }
    sweep::check_common(robot, planner, request, cases)?;
    let targets = spec.targets();
    let points = sweep::run_all(&targets, |target| {
        let to_target = MotionRequest {
            to_m: *target,
            ..*request
        };
        sweep::point_with(robot, planner, &to_target, cases, detail)
    });
    Ok(ReductionMap {
        spec: spec.clone(),
        from_m: request.from_m,
        cells: targets
            .into_iter()
            .zip(points)
            .map(|(target_m, point)| MapCell { target_m, point })
            .collect(),
    })
}

/// A 3D grid: the same square grid on each slice at `offsets_m` along the plane's normal, all
/// cells run in one parallel pass; one map per offset, in order.
pub fn map_volume(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    cases: &[CaseSpec],
    spec: &MapSpec,
    offsets_m: &[f64],
) -> Result<Vec<ReductionMap>, MapError> {
    robot.validate().map_err(PhysicsError::from)?;
    let slices: Vec<MapSpec> = offsets_m
        .iter()
        .map(|&at_m| MapSpec {
            at_m,
            ..spec.clone()
        })
        .collect();
    for slice in &slices {
        slice.check(robot)?;
    }
    if cases.is_empty() {
        return Err(MapError::NoCases);
    }
    sweep::check_common(robot, planner, request, cases)?;
    let targets: Vec<Vec3> = slices.iter().flat_map(MapSpec::targets).collect();
    let mut points = sweep::run_all(&targets, |target| {
        let to_target = MotionRequest {
            to_m: *target,
            ..*request
        };
        sweep::point(robot, planner, &to_target, cases)
    })
    .into_iter();
    let mut targets = targets.into_iter();
    let per_slice = spec.resolution * spec.resolution;
    Ok(slices
        .into_iter()
        .map(|slice| ReductionMap {
            spec: slice,
            from_m: request.from_m,
            cells: targets
                .by_ref()
                .take(per_slice)
                .zip(points.by_ref())
                .map(|(target_m, point)| MapCell { target_m, point })
                .collect(),
        })
        .collect())
}

/// A target on the map grid of `plane` at offset `at_m`: lattice coordinates (u, v) in the
/// plane's first and second axes.
pub fn plane_point(plane: Plane, u_m: f64, v_m: f64, at_m: f64) -> Vec3 {
    let (u, v, normal) = plane.axes();
    let mut target = Vec3::zeros();
    target[u] = u_m;
    target[v] = v_m;
    target[normal] = at_m;
    target
}

/// A slice through the workspace, named by its two in-plane axes.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Plane {
    /// x across, y up; z is fixed.
    Xy,
    /// y across, z up; x is fixed.
    Yz,
    /// z across, x up; y is fixed.
    Zx,
}

impl Plane {
    /// All three, in the order the app offers them.
    pub const ALL: [Plane; 3] = [Plane::Xy, Plane::Yz, Plane::Zx];

    /// (first in-plane axis, second in-plane axis, normal axis), as indices 0..3.
    pub fn axes(self) -> (usize, usize, usize) {
        match self {
            Plane::Xy => (0, 1, 2),
            Plane::Yz => (1, 2, 0),
            Plane::Zx => (2, 0, 1),
        }
    }

    /// `xy`, `yz` or `zx`.
    pub fn name(self) -> &'static str {
        match self {
            Plane::Xy => "xy",
            Plane::Yz => "yz",
            Plane::Zx => "zx",
        }
    }
}

impl std::str::FromStr for Plane {
    type Err = String;

    fn from_str(text: &str) -> Result<Self, Self::Err> {
        Plane::ALL
            .into_iter()
            .find(|plane| plane.name() == text)
            .ok_or_else(|| format!("plane '{text}' is not one of xy, yz, zx"))
    }
}
