//! The peak shaking force and moment of a case, from the lanes' sampler with no sample stored.
//!
//! Maps, sweeps and the app's live map only need each case's two peaks, so they need neither the
//! stored samples nor the actuator forces: on the platform's line the peaks are equal to the
//! scalar sampler's to the last bit, on the COM's line to about 1e-11 (`lane_com_line.rs`).

use super::com::ComModel;
use super::dynamics::DynamicsModel;
use fearless_simd::dispatch;
use fearless_simd::prelude::*;

use super::lane_kinematics;
use super::lane_sampler::{self, Instants, LaneSink};
use super::lanes::{Lanes, splat};
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest};

/// The squares of the peak |F| and |M_O|, or `None` where the scalar sampler must decide.
pub(crate) fn peak_squares(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
) -> Option<(f64, f64)> {
    dispatch!(lane_sampler::level(), simd => peaks_on(simd, robot, planner, request, case))
}

/// `peak_squares` on one instruction set.
#[inline(always)]
fn peaks_on<S: Simd>(
    simd: S,
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
) -> Option<(f64, f64)> {
    let mut maxima = Maxima::new(simd, robot);
    lane_sampler::run(simd, robot, planner, request, case, &mut maxima)?;
    Some(maxima.reduce())
}

/// The running maxima of |F|^2 and |M_O|^2, lane by lane, on the robot the motion runs on.
struct Maxima<S: Simd> {
    com: ComModel,
    dynamics: DynamicsModel,
    force_sq: Lanes<S>,
    moment_sq: Lanes<S>,
}

impl<S: Simd> Maxima<S> {
    #[inline(always)]
    fn new(simd: S, robot: &RobotParams) -> Self {
        Self {
            com: ComModel::new(robot),
            dynamics: DynamicsModel::new(robot),
            force_sq: splat(simd, 0.0),
            moment_sq: splat(simd, 0.0),
        }
    }

    #[inline(always)]
    fn reduce(&self) -> (f64, f64) {
        let largest = |lanes: Lanes<S>| lanes.into_iter().fold(0.0, f64::max);
        (largest(self.force_sq), largest(self.moment_sq))
    }
}

impl<S: Simd> LaneSink<S> for Maxima<S> {
    /// Adds four instants' loads, as the scalar sampler's `fill` works them out: F = M S'' with
    /// S'' the commanded one where given, else the robot's own from the sliders' and platform's
    /// accelerations; the moment from the link motion. A repeated sample leaves the maxima as
    /// they are.
    #[inline(always)]
    fn take(&mut self, instants: &Instants<S>) {
        let simd = instants.t_s.simd;
        let (com, accel) = (&self.com, &instants.accel_mps2);
        let actuator_accel = &instants.actuator_accel_mps2;
        // A match, not `map_or_else`: a closure may run without the SIMD target features.
        let com_accel = match &instants.commanded {
            Some(commanded) => commanded.accel_mps2,
            None => actuator_accel
                .scale(splat(simd, com.actuator_share()))
                .add(accel.scale(splat(simd, com.platform_share()))),
        };
        let force = com_accel.scale(splat(simd, com.total_mass_kg));
        let moment = lane_kinematics::shaking_moment_nm(
            &self.dynamics,
            &instants.platform_m,
            accel,
            &instants.ik.actuators_m,
            actuator_accel,
        );
        self.force_sq = self.force_sq.max(force.norm_squared());
        self.moment_sq = self.moment_sq.max(moment.norm_squared());
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::on_every_level;

    /// The paper's motion and its two cases, and a mismatched payload on the COM line, through
    /// the lanes on one instruction set.
    fn paper_peaks<S: Simd>(simd: S) -> [Option<(f64, f64)>; 3] {
        let robot = RobotParams::default();
        let mut carrying = robot;
        carrying.masses.payload_kg = 0.8;
        let request = MotionRequest::paper();
        let [quintic, bang_bang] = CaseSpec::PAPER;
        [
            peaks_on(simd, &robot, &robot, &request, &quintic),
            peaks_on(simd, &robot, &robot, &request, &bang_bang),
            peaks_on(simd, &carrying, &robot, &request, &bang_bang),
        ]
    }

    #[test]
    fn every_instruction_set_gives_the_peaks_of_the_fallback_and_of_the_scalar_sampler() {
        let results = on_every_level!(paper_peaks);
        // The fallback is plain scalar arithmetic per lane; IEEE operations round the same
        // whatever the register width, so every set must give its bits.
        let (_, fallback) = results[0];
        for (set, peaks) in &results {
            assert_eq!(*peaks, fallback, "{set}");
        }
        let robot = RobotParams::default();
        let request = MotionRequest::paper();
        let (quintic, bang_bang) = (CaseSpec::PAPER[0], CaseSpec::PAPER[1]);
        let mut scalar = (0.0_f64, 0.0_f64);
        crate::sampling::for_each_sample(
            &robot,
            &robot,
            &request,
            &quintic,
            crate::sampling::Detail::Loads,
            |sample| {
                scalar.0 = scalar.0.max(sample.force_n.norm_squared());
                scalar.1 = scalar.1.max(sample.moment_nm.norm_squared());
            },
        )
        .expect("the paper's motion is reachable");
        assert_eq!(fallback[0], Some(scalar), "platform-line/quintic");
        // The COM line's force is the commanded M S'': the bang-bang peak is M a_max |dS|, with
        // a_max = 4 / t_f^2 for s(tau) = 2 tau^2 on the first half.
        let com = ComModel::new(&robot);
        let displacement = com.com(&request.to_m).expect("reachable")
            - com.com(&request.from_m).expect("reachable");
        let expected_force_n =
            com.total_mass_kg * 4.0 / request.duration_s.powi(2) * displacement.norm();
        let (force_sq, _) = fallback[1].expect("the lanes settle the paper's COM line");
        assert!(
            (force_sq.sqrt() - expected_force_n).abs() <= 1e-12 * expected_force_n,
            "{bang_bang}: {} vs {expected_force_n}",
            force_sq.sqrt()
        );
        assert!(fallback[2].is_some(), "an unplanned payload still settles");
    }
}
