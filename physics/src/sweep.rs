//! Sweeps: the same comparison over many targets (a map), payloads or durations, each point
//! with its status, never a hole.

use super::error::{Endpoint, KinematicsError, PhysicsError, SolveFailure};
use super::params::RobotParams;
use super::peaks;
use super::plan::{CaseSpec, MotionRequest};
use super::sampling::{self, Detail};
use super::summary::reduction_percent;

/// What became of one point of a sweep.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "kebab-case")]
pub enum Status {
    /// Every case ran; the peaks are valid.
    Ok,
    /// The target pose itself is out of the robot's reach.
    Unreachable,
    /// The target is reachable but a case's path (the platform's line, or the platform that
    /// keeps the COM on its line) leaves the reachable set on the way.
    LeavesReachableSet,
    /// A case's path meets a singularity of the legs or of the COM map.
    Singular,
}

impl Status {
    /// The status a case's refusal stands for. Only the failures a sweep point can cause
    /// map here; a bad parameter is refused before any sweep starts.
    pub fn of_error(err: &PhysicsError) -> Status {
        match err {
            PhysicsError::Pose { source, .. } => match source {
                KinematicsError::ParallelSingularity { .. } => Status::Singular,
                _ => Status::Unreachable,
            },
            PhysicsError::Sample { source, .. } => match source {
                KinematicsError::ParallelSingularity { .. } => Status::Singular,
                _ => Status::LeavesReachableSet,
            },
            PhysicsError::Solve { source, .. } => match source.reason {
                SolveFailure::SingularJacobian { .. } => Status::Singular,
                // Newton stalls where no reachable pose near the path has the target COM: in
                // practice the COM line has left the image of the reachable set.
                SolveFailure::NotConverged { .. } | SolveFailure::LeftReachableSet { .. } => {
                    Status::LeavesReachableSet
                }
                SolveFailure::NotFinite => Status::Unreachable,
            },
            PhysicsError::Param(_) | PhysicsError::Profile(_) | PhysicsError::PlanGeometry => {
                Status::Unreachable
            }
        }
    }

    /// The name in JSON, CSV and the app, e.g. `leaves-reachable-set`.
    pub fn name(self) -> &'static str {
        match self {
            Status::Ok => "ok",
            Status::Unreachable => "unreachable",
            Status::LeavesReachableSet => "leaves-reachable-set",
            Status::Singular => "singular",
        }
    }
}

/// The figures a sweep keeps of each case.
#[derive(Debug, Clone, Copy, PartialEq, Default, serde::Serialize)]
pub struct CasePeaks {
    /// The largest |F| over the samples, in newtons.
    pub peak_force_n: f64,
    /// The largest |M_O| over the samples, in N m.
    pub peak_moment_nm: f64,
    /// The largest |f_i rho_i'| of any actuator over the samples, in watts, as the case's
    /// summary has it; only where the sweep was asked for the actuators ([`Detail::Full`]).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub peak_actuator_power_w: Option<f64>,
}

/// One point of a sweep: its status and, where every case ran, the cases' peaks.
#[derive(Debug, Clone, PartialEq)]
pub struct SweepPoint {
    /// What became of the point.
    pub status: Status,
    /// One entry per case, in the order asked for; empty unless the status is ok.
    pub peaks: Vec<CasePeaks>,
    /// The refusal behind a failed status, worded as `simulate` words it.
    pub error: Option<String>,
}

impl SweepPoint {
    /// How much lower the last case's peak force is than the first's, in %.
    pub fn force_reduction_percent(&self) -> Option<f64> {
        let (first, last) = (self.peaks.first()?, self.peaks.last()?);
        reduction_percent(first.peak_force_n, last.peak_force_n)
    }

    /// How much lower the last case's peak moment is than the first's, in %.
    pub fn moment_reduction_percent(&self) -> Option<f64> {
        let (first, last) = (self.peaks.first()?, self.peaks.last()?);
        reduction_percent(first.peak_moment_nm, last.peak_moment_nm)
    }

    /// How much lower the last case's peak actuator power is than the first's, in % (negative:
    /// higher, what the balance costs the actuators); `None` unless the sweep computed it.
    pub fn actuator_power_reduction_percent(&self) -> Option<f64> {
        let (first, last) = (self.peaks.first()?, self.peaks.last()?);
        reduction_percent(first.peak_actuator_power_w?, last.peak_actuator_power_w?)
    }
}

/// The peaks of one case, sampled without storing a sample and without the actuator forces,
/// four samples at a time (`peaks.rs`, `lane_sampler.rs`): the full simulation samples in the
/// same lanes, so the peaks equal its own to the last bit on either line.
pub fn case_peaks(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
) -> Result<CasePeaks, PhysicsError> {
    case_peaks_with(robot, planner, request, case, Detail::Loads)
}

/// [`case_peaks`], and with [`Detail::Full`] the peak actuator power too, from the streamed
/// samples of the full simulation (none stored): its force and moment peaks are those of the
/// same samples.
pub fn case_peaks_with(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    detail: Detail,
) -> Result<CasePeaks, PhysicsError> {
    // The square root is monotonic and correctly rounded, so the root of the largest square is
    // bit for bit the largest root: two square roots per case instead of two per sample. The
    // lanes' peaks work out no actuator forces, so only the loads are taken from them.
    let from_lanes = (detail == Detail::Loads)
        .then(|| peaks::peak_squares(robot, planner, request, case))
        .flatten();
    if let Some((force_sq, moment_sq)) = from_lanes {
        return Ok(CasePeaks {
            peak_force_n: force_sq.sqrt(),
            peak_moment_nm: moment_sq.sqrt(),
            peak_actuator_power_w: None,
        });
    }
    let (mut force_sq, mut moment_sq, mut power_w) = (0.0_f64, 0.0_f64, 0.0_f64);
    sampling::for_each_sample(robot, planner, request, case, detail, |sample| {
        force_sq = force_sq.max(sample.force_n.norm_squared());
        moment_sq = moment_sq.max(sample.moment_nm.norm_squared());
        // Zero where the loads alone were asked for (`Detail::Loads` leaves the powers at 0).
        power_w = power_w.max(sample.actuator_powers_w.amax());
    })?;
    Ok(CasePeaks {
        peak_force_n: force_sq.sqrt(),
        peak_moment_nm: moment_sq.sqrt(),
        peak_actuator_power_w: (detail == Detail::Full).then_some(power_w),
    })
}

/// Every case on one motion, as a sweep point: a failure of any case is the point's status.
pub fn point(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    cases: &[CaseSpec],
) -> SweepPoint {
    point_with(robot, planner, request, cases, Detail::Loads)
}

/// [`point`] with the figures `detail` asks for ([`case_peaks_with`]).
pub fn point_with(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    cases: &[CaseSpec],
    detail: Detail,
) -> SweepPoint {
    let peaks: Result<Vec<_>, _> = cases
        .iter()
        .map(|case| case_peaks_with(robot, planner, request, case, detail))
        .collect();
    match peaks {
        Ok(peaks) => SweepPoint {
            status: Status::Ok,
            peaks,
            error: None,
        },
        Err(err) => SweepPoint {
            status: Status::of_error(&err),
            peaks: Vec::new(),
            error: Some(err.to_string()),
        },
    }
}

/// Checks what every point of a sweep shares, so that a point's failure is about the point:
/// the robots, the profiles, the duration and sample count (`request`), and the start pose.
pub fn check_common(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    cases: &[CaseSpec],
) -> Result<(), PhysicsError> {
    robot.validate()?;
    planner.validate()?;
    if planner.geometry != robot.geometry {
        return Err(PhysicsError::PlanGeometry);
    }
    for case in cases {
        case.profile.validate()?;
    }
    let at_start = MotionRequest {
        to_m: request.from_m,
        ..*request
    };
    at_start.validate(robot).map_err(|err| match err {
        // The end of this probe is the start pose: name it so.
        PhysicsError::Pose { source, .. } => PhysicsError::Pose {
            which: Endpoint::Start,
            source,
        },
        other => other,
    })
}

/// Runs `point` for each input, on every core natively and in order on the web (whose main
/// thread is the only one); the results keep the inputs' order.
pub fn run_all<T: Sync, F>(inputs: &[T], point_of: F) -> Vec<SweepPoint>
where
    F: Fn(&T) -> SweepPoint + Sync + Send,
{
    #[cfg(not(target_arch = "wasm32"))]
    {
        use rayon::prelude::*;
        inputs.par_iter().map(point_of).collect()
    }
    #[cfg(target_arch = "wasm32")]
    {
        inputs.iter().map(point_of).collect()
    }
}

/// What a one-dimensional sweep varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SweepAxis {
    /// The payload the robot carries, in kilograms; the planner carries it too unless the plan
    /// is fixed to another model.
    Payload,
    /// The duration of the motion, in seconds.
    Duration,
}

/// `count` evenly spaced values from `first` to `last`, both included (one value: `first`).
pub fn linspace(first: f64, last: f64, count: usize) -> Vec<f64> {
    match count {
        0 => Vec::new(),
        1 => vec![first],
        _ => (0..count)
            .map(|k| first + (last - first) * k as f64 / (count - 1) as f64)
            .collect(),
    }
}

/// The comparison at each value of `axis`. With `fixed_plan`, the COM line is always planned
/// for that robot (e.g. one without payload) whatever the robot carries.
pub fn sweep(
    robot: &RobotParams,
    fixed_plan: Option<&RobotParams>,
    request: &MotionRequest,
    cases: &[CaseSpec],
    axis: SweepAxis,
    values: &[f64],
) -> Result<Vec<SweepPoint>, PhysicsError> {
    sweep_with(
        robot,
        fixed_plan,
        request,
        cases,
        axis,
        values,
        Detail::Loads,
    )
}

/// [`sweep`] with the figures `detail` asks for at each point ([`case_peaks_with`]): with
/// [`Detail::Full`], what the balance costs the actuators at each payload or duration.
pub fn sweep_with(
    robot: &RobotParams,
    fixed_plan: Option<&RobotParams>,
    request: &MotionRequest,
    cases: &[CaseSpec],
    axis: SweepAxis,
    values: &[f64],
    detail: Detail,
) -> Result<Vec<SweepPoint>, PhysicsError> {
    let variant = |value: f64| {
        let (mut robot, mut request) = (*robot, *request);
        match axis {
            SweepAxis::Payload => robot.masses.payload_kg = value,
            SweepAxis::Duration => request.duration_s = value,
        }
        (robot, request)
    };
    // Every value is checked up front: a bad range is the caller's error, not a point's.
    for &value in values {
        let (robot, request) = variant(value);
        check_common(&robot, fixed_plan.unwrap_or(&robot), &request, cases)?;
    }
    Ok(run_all(values, |&value| {
        let (robot, request) = variant(value);
        point_with(
            &robot,
            fixed_plan.unwrap_or(&robot),
            &request,
            cases,
            detail,
        )
    }))
}
