//! Per-case figures (peaks, RMS) and the comparison of several cases on one motion.

use super::error::PhysicsError;
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, Sample};
use super::sampling;

/// The figures a case is judged by.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct CaseSummary {
    pub peak_force_n: f64,
    pub peak_force_time_s: f64,
    pub peak_moment_nm: f64,
    pub peak_moment_time_s: f64,
    /// sqrt of the mean of |F|^2 over the samples.
    pub rms_force_n: f64,
    /// The largest |rho_i'| over actuators and samples.
    pub peak_actuator_speed_mps: f64,
    /// The largest |rho_i''| over actuators and samples.
    pub peak_actuator_accel_mps2: f64,
    pub max_solver_residual_m: f64,
}

impl CaseSummary {
    pub fn of_samples(samples: &[Sample]) -> Self {
        let mut summary = CaseSummary::default();
        let mut sum_force_sq = 0.0;
        for sample in samples {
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
            summary.rms_force_n = (sum_force_sq / samples.len() as f64).sqrt();
        }
        summary
    }
}

/// One simulated case.
#[derive(Debug, Clone, PartialEq)]
pub struct CaseResult {
    pub spec: CaseSpec,
    pub samples: Vec<Sample>,
    pub summary: CaseSummary,
}

impl CaseResult {
    pub fn simulate(
        params: &RobotParams,
        request: &MotionRequest,
        spec: &CaseSpec,
    ) -> Result<Self, PhysicsError> {
        let mut samples = Vec::new();
        sampling::simulate_into(params, request, spec, &mut samples)?;
        let summary = CaseSummary::of_samples(&samples);
        Ok(Self {
            spec: *spec,
            samples,
            summary,
        })
    }

    pub fn name(&self) -> String {
        self.spec.to_string()
    }
}

/// 100 (baseline - value) / baseline; None where the baseline is zero.
pub fn reduction_percent(baseline: f64, value: f64) -> Option<f64> {
    (baseline > 0.0).then(|| 100.0 * (baseline - value) / baseline)
}

/// Several cases over the same motion; reductions are relative to the first.
#[derive(Debug, Clone, PartialEq)]
pub struct Comparison {
    pub params: RobotParams,
    pub request: MotionRequest,
    pub cases: Vec<CaseResult>,
}

impl Comparison {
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

    pub fn force_reduction_percent(&self, index: usize) -> Option<f64> {
        let baseline = self.cases.first()?;
        let case = self.cases.get(index)?;
        reduction_percent(baseline.summary.peak_force_n, case.summary.peak_force_n)
    }

    pub fn moment_reduction_percent(&self, index: usize) -> Option<f64> {
        let baseline = self.cases.first()?;
        let case = self.cases.get(index)?;
        reduction_percent(baseline.summary.peak_moment_nm, case.summary.peak_moment_nm)
    }
}
