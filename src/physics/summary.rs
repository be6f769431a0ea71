//! Per-case figures (peaks, RMS) and the comparison of several cases on one motion.

use super::error::PhysicsError;
use super::kinematics::Vec3;
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, Sample};
use super::sampling;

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
    /// The work the actuators deliver, counting only what they put in (no regeneration):
    /// the sum over actuators of the integral of max(f_i rho_i', 0), the power taken as linear
    /// between samples (exact at its zero crossings).
    pub positive_work_j: f64,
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
    pub fn of_samples(samples: &[Sample]) -> Self {
        let mut summary = CaseSummary::default();
        let mut sum_force_sq = 0.0;
        let mut sum_actuator_force_sq = Vec3::zeros();
        let mut previous_power: Option<(f64, Vec3)> = None;
        for sample in samples {
            let forces = &sample.actuator_forces_n;
            sum_actuator_force_sq += forces.component_mul(forces);
            for (peak, force) in summary.peak_actuator_force_n.iter_mut().zip(forces.iter()) {
                *peak = peak.max(force.abs());
            }
            let powers = sample.actuator_powers_w;
            summary.peak_actuator_power_w = summary.peak_actuator_power_w.max(powers.amax());
            if let Some((t_s, previous)) = previous_power {
                summary.positive_work_j += (0..3)
                    .map(|axis| positive_area(previous[axis], powers[axis], sample.t_s - t_s))
                    .sum::<f64>();
            }
            previous_power = Some((sample.t_s, powers));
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
            sum_force_sq += force * force;
            summary.peak_actuator_speed_mps = summary
                .peak_actuator_speed_mps
                .max(sample.actuator_speed_mps.amax());
            summary.peak_actuator_accel_mps2 = summary
                .peak_actuator_accel_mps2
                .max(sample.actuator_accel_mps2.amax());
            summary.max_solver_residual_m =
                summary.max_solver_residual_m.max(sample.solver_residual_m);
        }
        if !samples.is_empty() {
            let count = samples.len() as f64;
            summary.rms_force_n = (sum_force_sq / count).sqrt();
            let rms = (sum_actuator_force_sq / count).map(f64::sqrt);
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

/// One simulated case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    /// The mode and profile that were simulated.
    pub spec: CaseSpec,
    /// `MODE/PROFILE`, as every front end shows it; formatted once here.
    pub name: String,
    /// Every instant of the motion, in time order.
    pub samples: Vec<Sample>,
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

    /// A case from samples already solved (the live solver reuses its buffers).
    pub fn from_samples(spec: &CaseSpec, samples: Vec<Sample>) -> Self {
        Self {
            spec: *spec,
            name: spec.to_string(),
            summary: CaseSummary::of_samples(&samples),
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
        let cases = specs
            .iter()
            .map(|spec| CaseResult::simulate(params, request, spec))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            params: *params,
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
