//! Per-case figures (peaks, RMS) and the comparison of several cases on one motion.

use super::com::ComModel;
use super::error::PhysicsError;
use super::kinematics::Vec3;
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, Sample};
use super::sampling::{self, Detail};

/// The figures a case is judged by.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CaseSummary {
    /// The largest |F| of the shaking force over the samples, in newtons.
    pub peak_force_n: f64,
    /// When that force peak occurs, in seconds.
    pub peak_force_time_s: f64,
    /// The largest |M_O| of the shaking moment over the samples, in N m.
    pub peak_moment_nm: f64,
    /// When that moment peak occurs, in seconds.
    pub peak_moment_time_s: f64,
    /// sqrt of the mean of |F|^2 over the samples.
    pub rms_force_n: f64,
    /// The largest |rho_i'| over actuators and samples.
    pub peak_actuator_speed_mps: f64,
    /// The largest |rho_i''| over actuators and samples.
    pub peak_actuator_accel_mps2: f64,
    /// The worst COM-solver residual over the samples, in metres; zero in platform-line.
    pub max_solver_residual_m: f64,
    /// The largest |f_i| of each actuator.
    pub peak_actuator_force_n: [f64; 3],
    /// sqrt of the mean of f_i^2 per actuator: what heats its motor.
    pub rms_actuator_force_n: [f64; 3],
    /// The largest |f_i rho_i'| over actuators and samples.
    pub peak_actuator_power_w: f64,
    /// When that power peak occurs, in seconds (the first sample that reaches it).
    pub peak_actuator_power_time_s: f64,
    /// The work the actuators deliver, counting only what they put in (no regeneration):
    /// the sum over actuators of the integral of max(f_i rho_i', 0), the power taken as linear
    /// between samples (exact at its zero crossings).
    pub positive_work_j: f64,
    /// The largest distance of the COM from the straight line through its start and end, in
    /// metres: zero up to the solver's tolerance where the COM line was planned for this very
    /// robot, the price of a wrong mass model where it was not.
    pub max_com_deviation_m: f64,
}

impl CaseSummary {
    /// The most loaded actuator's peak force: what sizes the drives.
    pub fn max_peak_actuator_force_n(&self) -> f64 {
        self.peak_actuator_force_n.into_iter().fold(0.0, f64::max)
    }

    /// The most loaded actuator's RMS force.
    pub fn max_rms_actuator_force_n(&self) -> f64 {
        self.rms_actuator_force_n.into_iter().fold(0.0, f64::max)
    }

    /// Peaks, RMS values and positive work over a case's samples; all zero for no samples.
    /// The COM line is taken through the first and last samples' COM.
    pub fn of_samples(samples: &[Sample]) -> Self {
        let (Some(first), Some(last)) = (samples.first(), samples.last()) else {
            return Self::default();
        };
        let mut accumulator = SummaryAccumulator::new(first.com_m, last.com_m);
        samples.iter().for_each(|sample| accumulator.push(sample));
        accumulator.finish()
    }
}

/// Builds a [`CaseSummary`] one sample at a time, so a long motion need not be stored.
#[derive(Debug, Clone)]
pub struct SummaryAccumulator {
    summary: CaseSummary,
    count: usize,
    sum_force_sq: f64,
    sum_actuator_force_sq: Vec3,
    previous_power: Option<(f64, Vec3)>,
    line_start_m: Vec3,
    /// The unit direction of the COM line; zero for a motion that goes nowhere.
    line_direction: Vec3,
}

impl SummaryAccumulator {
    /// Starts a summary whose COM deviation is measured from the line through these points.
    pub fn new(com_start_m: Vec3, com_end_m: Vec3) -> Self {
        let chord = com_end_m - com_start_m;
        let length = chord.norm();
        Self {
            summary: CaseSummary::default(),
            count: 0,
            sum_force_sq: 0.0,
            sum_actuator_force_sq: Vec3::zeros(),
            previous_power: None,
            line_start_m: com_start_m,
            line_direction: if length > 0.0 {
                chord / length
            } else {
                Vec3::zeros()
            },
        }
    }

    /// Takes the next sample, in time order.
    pub fn push(&mut self, sample: &Sample) {
        let summary = &mut self.summary;
        self.count += 1;
        let forces = &sample.actuator_forces_n;
        self.sum_actuator_force_sq += forces.component_mul(forces);
        for (peak, force) in summary.peak_actuator_force_n.iter_mut().zip(forces.iter()) {
            *peak = peak.max(force.abs());
        }
        let powers = sample.actuator_powers_w;
        let power = powers.amax();
        if power > summary.peak_actuator_power_w {
            summary.peak_actuator_power_w = power;
            summary.peak_actuator_power_time_s = sample.t_s;
        }
        if let Some((t_s, previous)) = self.previous_power {
            summary.positive_work_j += (0..3)
                .map(|axis| positive_area(previous[axis], powers[axis], sample.t_s - t_s))
                .sum::<f64>();
        }
        self.previous_power = Some((sample.t_s, powers));
        let force = sample.force_n.norm();
        if force > summary.peak_force_n {
            summary.peak_force_n = force;
            summary.peak_force_time_s = sample.t_s;
        }
        let moment = sample.moment_nm.norm();
        if moment > summary.peak_moment_nm {
            summary.peak_moment_nm = moment;
            summary.peak_moment_time_s = sample.t_s;
        }
        self.sum_force_sq += force * force;
        summary.peak_actuator_speed_mps = summary
            .peak_actuator_speed_mps
            .max(sample.actuator_speed_mps.amax());
        summary.peak_actuator_accel_mps2 = summary
            .peak_actuator_accel_mps2
            .max(sample.actuator_accel_mps2.amax());
        summary.max_solver_residual_m = summary.max_solver_residual_m.max(sample.solver_residual_m);
        let offset = sample.com_m - self.line_start_m;
        let across = offset - self.line_direction * offset.dot(&self.line_direction);
        summary.max_com_deviation_m = summary.max_com_deviation_m.max(across.norm());
    }

    /// The figures over every sample pushed; all zero for none.
    pub fn finish(self) -> CaseSummary {
        let mut summary = self.summary;
        if self.count > 0 {
            let count = self.count as f64;
            summary.rms_force_n = (self.sum_force_sq / count).sqrt();
            let rms = (self.sum_actuator_force_sq / count).map(f64::sqrt);
            summary.rms_actuator_force_n = [rms.x, rms.y, rms.z];
        }
        summary
    }
}

/// The positive part of the area under a straight line from `from` to `to` over `span`: where
/// the power changes sign inside a step, only the stretch above zero counts.
fn positive_area(from: f64, to: f64, span: f64) -> f64 {
    match (from >= 0.0, to >= 0.0) {
        (true, true) => 0.5 * span * (from + to),
        (false, false) => 0.0,
        (true, false) => 0.5 * span * from * from / (from - to),
        (false, true) => 0.5 * span * to * to / (to - from),
    }
}

/// Whether a simulation keeps every sample or only the figures (and the two end instants).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Keep {
    /// Every sample, for charts, JSON and CSV.
    Samples,
    /// The summary and the first and last instants: a table of a long motion in little memory.
    Summary,
}

/// One simulated case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// The mode and profile that were simulated.
    pub spec: CaseSpec,
    /// `MODE/PROFILE`, as the command line, links and exports name it; formatted once here.
    pub name: String,
    /// The case in words, as screens and slides show it (`COM line · bang-bang`).
    pub title: String,
    /// Every instant of the motion, in time order; empty when only the summary was kept.
    pub samples: Vec<Sample>,
    /// The first instant (kept even when the samples are not).
    pub start: Sample,
    /// The last instant.
    pub end: Sample,
    /// The figures computed from those samples.
    pub summary: CaseSummary,
}

impl CaseResult {
    /// Samples and summarises one case of the motion.
    pub fn simulate(
        params: &RobotParams,
        request: &MotionRequest,
        spec: &CaseSpec,
    ) -> Result<Self, PhysicsError> {
        let mut samples = Vec::new();
        sampling::simulate_into(params, request, spec, &mut samples)?;
        Ok(Self::from_samples(spec, samples))
    }

    /// One case planned with `planner`'s model and run on `robot` (see
    /// [`sampling::for_each_sample`]), keeping what `keep` says.
    pub fn run(
        robot: &RobotParams,
        planner: &RobotParams,
        request: &MotionRequest,
        spec: &CaseSpec,
        keep: Keep,
    ) -> Result<Self, PhysicsError> {
        if keep == Keep::Samples && planner == robot {
            return Self::simulate(robot, request, spec);
        }
        // The COM deviation needs the line before the last sample is seen: the actual
        // robot's COM at the two end poses, which the first and last samples reproduce.
        let com = ComModel::new(robot);
        let (line_start, line_end) = match (com.com(&request.from_m), com.com(&request.to_m)) {
            (Ok(a), Ok(b)) => (a, b),
            // An unreachable end pose is refused by the sampler, in its own words.
            _ => (Vec3::zeros(), Vec3::zeros()),
        };
        let mut accumulator = SummaryAccumulator::new(line_start, line_end);
        let mut samples = Vec::new();
        let mut ends: Option<(Sample, Sample)> = None;
        sampling::for_each_sample(robot, planner, request, spec, Detail::Full, |sample| {
            accumulator.push(sample);
            ends = Some(ends.map_or((*sample, *sample), |(first, _)| (first, *sample)));
            if keep == Keep::Samples {
                samples.push(*sample);
            }
        })?;
        let (start, end) = ends.unwrap_or_default();
        Ok(Self {
            spec: *spec,
            name: spec.to_string(),
            title: spec.title(),
            samples,
            start,
            end,
            summary: accumulator.finish(),
        })
    }

    /// A case from samples already solved (the live solver reuses its buffers).
    pub fn from_samples(spec: &CaseSpec, samples: Vec<Sample>) -> Self {
        Self {
            spec: *spec,
            name: spec.to_string(),
            title: spec.title(),
            summary: CaseSummary::of_samples(&samples),
            start: samples.first().copied().unwrap_or_default(),
            end: samples.last().copied().unwrap_or_default(),
            samples,
        }
    }
}

/// 100 (baseline - value) / baseline; None where the baseline is zero.
pub fn reduction_percent(baseline: f64, value: f64) -> Option<f64> {
    (baseline > 0.0).then(|| 100.0 * (baseline - value) / baseline)
}

/// Several cases over the same motion; reductions are relative to the first.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    /// The robot every case ran on.
    pub params: RobotParams,
    /// The motion every case ran.
    pub request: MotionRequest,
    /// The results in the order asked for; the first is the baseline.
    pub cases: Vec<CaseResult>,
}

impl Comparison {
    /// Simulates every case in turn, stopping at the first that fails.
    pub fn run(
        params: &RobotParams,
        request: &MotionRequest,
        specs: &[CaseSpec],
    ) -> Result<Self, PhysicsError> {
        Self::run_planned(params, params, request, specs, Keep::Samples)
    }

    /// Every case planned with `planner`'s mass model and run on `robot`.
    pub fn run_planned(
        robot: &RobotParams,
        planner: &RobotParams,
        request: &MotionRequest,
        specs: &[CaseSpec],
        keep: Keep,
    ) -> Result<Self, PhysicsError> {
        let cases = specs
            .iter()
            .map(|spec| CaseResult::run(robot, planner, request, spec, keep))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            params: *robot,
            request: *request,
            cases,
        })
    }

    /// How much lower case `index`'s figure is than the first case's, in %.
    pub fn reduction_percent(&self, index: usize, figure: Figure) -> Option<f64> {
        let baseline = self.cases.first()?;
        let case = self.cases.get(index)?;
        reduction_percent(figure.of(&baseline.summary), figure.of(&case.summary))
    }

    /// How much lower case `index`'s peak shaking force is than the baseline's, in %.
    pub fn force_reduction_percent(&self, index: usize) -> Option<f64> {
        self.reduction_percent(index, Figure::PeakForce)
    }

    /// How much lower case `index`'s peak shaking moment is than the baseline's, in %.
    pub fn moment_reduction_percent(&self, index: usize) -> Option<f64> {
        self.reduction_percent(index, Figure::PeakMoment)
    }
}

/// The per-case figures that reductions are reported for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Figure {
    /// The peak shaking force |F|, in newtons.
    PeakForce,
    /// The peak shaking moment |M_O|, in N m.
    PeakMoment,
    /// The most loaded actuator's peak force.
    PeakActuatorForce,
    /// The most loaded actuator's RMS force.
    RmsActuatorForce,
    /// The largest actuator power |f_i rho_i'|, in watts.
    PeakActuatorPower,
    /// The work the actuators put in, with nothing regenerated, in joules.
    PositiveWork,
}

impl Figure {
    /// This figure's value in a case's summary, in its SI unit.
    pub fn of(self, summary: &CaseSummary) -> f64 {
        match self {
            Figure::PeakForce => summary.peak_force_n,
            Figure::PeakMoment => summary.peak_moment_nm,
            Figure::PeakActuatorForce => summary.max_peak_actuator_force_n(),
            Figure::RmsActuatorForce => summary.max_rms_actuator_force_n(),
            Figure::PeakActuatorPower => summary.peak_actuator_power_w,
            Figure::PositiveWork => summary.positive_work_j,
        }
    }
}
