//! The sampler in SIMD lanes: a case four instants at a time, each group handed to a sink.
//!
//! Four instants go through the scalar sampler's arithmetic at once: on the platform's line the
//! very same operations, so every quantity is equal to the last bit; on the COM's line the same
//! equations, solved to the same 1e-12 m on the COM by a cheaper step, so the results agree to
//! about 1e-11. Any instant that the scalar sampler would refuse (or that the lanes cannot
//! settle) ends the run with `None`, and the caller goes back to the scalar sampler, which words
//! the refusal: a failed case fails as it does in `simulate`. The groups come in time order.
//! The sinks are the peaks (`peaks.rs`, for maps and sweeps) and every sample
//! (`lane_samples.rs`, for `simulate`'s stored and streamed runs).

use fearless_simd::Level;
use fearless_simd::prelude::*;

use super::lane_com_line;
use super::lane_kinematics::{self, IkLanes};
use super::lanes::{LANES, Lanes, Vec3Lanes, from_array, splat};
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, PlanningMode};
use super::profile::{Profile, ProfilePoint};

/// The best instruction set this CPU has, detected once per process.
pub(crate) fn level() -> Level {
    static LEVEL: std::sync::OnceLock<Level> = std::sync::OnceLock::new();
    *LEVEL.get_or_init(Level::new)
}

/// The COM's commanded motion (S, S', S'') at four instants.
#[derive(Clone, Copy)]
pub(crate) struct ComMotion<S: Simd> {
    pub(crate) com_m: Vec3Lanes<S>,
    pub(crate) velocity_mps: Vec3Lanes<S>,
    pub(crate) accel_mps2: Vec3Lanes<S>,
}

/// What the sampler knows of four instants before the loads: the lanes' `sampling::Instant`.
pub(crate) struct Instants<S: Simd> {
    /// The sample each lane holds (a lane may repeat another's sample).
    pub(crate) indices: [usize; LANES],
    pub(crate) t_s: Lanes<S>,
    pub(crate) platform_m: Vec3Lanes<S>,
    pub(crate) velocity_mps: Vec3Lanes<S>,
    pub(crate) accel_mps2: Vec3Lanes<S>,
    pub(crate) ik: IkLanes<S>,
    pub(crate) actuator_accel_mps2: Vec3Lanes<S>,
    /// |S(p) - S_target| on the planner's COM at the pose the solver settled on, as the scalar
    /// solver reports it; zero where the platform is commanded directly.
    pub(crate) solver_residual_m: Lanes<S>,
    /// Where the COM's motion is commanded on the planner's own robot; `None` where the COM is
    /// whatever the robot's masses make of the platform's motion.
    pub(crate) commanded: Option<ComMotion<S>>,
}

/// Where each group of four instants goes. Its method must be `#[inline(always)]`: it runs
/// inside the caller's SIMD target features only if it is inlined.
pub(crate) trait LaneSink<S: Simd> {
    fn take(&mut self, instants: &Instants<S>);
}

/// Runs one case through the lanes into `sink`, or `None` where the scalar sampler must decide
/// (the sink may then hold part of the motion). `robot` is the robot the motion runs on and
/// `planner` the model its COM line is planned with; their geometry must agree.
#[inline(always)]
pub(crate) fn run<S: Simd>(
    simd: S,
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    sink: &mut impl LaneSink<S>,
) -> Option<()> {
    request.validate(robot).ok()?;
    case.profile.validate().ok()?;
    if planner != robot && (planner.validate().is_err() || planner.geometry != robot.geometry) {
        return None;
    }
    match case.mode {
        PlanningMode::PlatformLine => platform_line(simd, robot, request, case, sink),
        PlanningMode::ComLine => lane_com_line::run(simd, robot, planner, request, case, sink),
    }
}

/// The profile's (s, s', s'') at four sample indices, with s' and s'' per second, and the times.
pub(super) struct ProfileLanes<S: Simd> {
    pub(super) t_s: Lanes<S>,
    pub(super) s: Lanes<S>,
    pub(super) ds_per_s: Lanes<S>,
    pub(super) dds_per_s2: Lanes<S>,
}

// The divisions of `MotionRequest::time_s` and of the rates by t_f are done in the lanes, in the
// same order: sixteen scalar divisions per four samples were a tenth of a COM-line sample.
#[inline(always)]
pub(super) fn profile_at<S: Simd>(
    simd: S,
    request: &MotionRequest,
    case: &CaseSpec,
    indices: [usize; LANES],
) -> ProfileLanes<S> {
    let duration = splat(simd, request.duration_s);
    let index = from_array(simd, indices.map(|k| k as f64));
    let t_s = duration * index / splat(simd, (request.samples - 1) as f64);
    let tau = t_s / duration;
    let (s, ds, dds) = match case.profile {
        Profile::Quintic => quintic(tau),
        Profile::BangBang => bang_bang(tau),
        // The other profiles are evaluated lane by lane (they branch more, or call sin).
        profile => {
            let points: [ProfilePoint; LANES] = (*tau).map(|tau| profile.eval(tau));
            (
                from_array(simd, points.map(|p| p.s)),
                from_array(simd, points.map(|p| p.ds)),
                from_array(simd, points.map(|p| p.dds)),
            )
        }
    };
    ProfileLanes {
        t_s,
        s,
        ds_per_s: ds / duration,
        dds_per_s2: dds / (duration * duration),
    }
}

/// `Profile::Quintic.eval` in four lanes, operation for operation: (s, s', s''). The clamp
/// differs from `f64::clamp` only for a NaN, which a validated motion's tau never is.
#[inline(always)]
fn quintic<S: Simd>(tau: Lanes<S>) -> (Lanes<S>, Lanes<S>, Lanes<S>) {
    let simd = tau.simd;
    let tau = tau.max(splat(simd, 0.0)).min(splat(simd, 1.0));
    let c = |value| splat(simd, value);
    let t2 = tau * tau;
    let t3 = t2 * tau;
    (
        t3 * (c(10.0) + tau * (c(-15.0) + c(6.0) * tau)),
        t2 * (c(30.0) + tau * (c(-60.0) + c(30.0) * tau)),
        tau * (c(60.0) + tau * (c(-180.0) + c(120.0) * tau)),
    )
}

/// `Profile::BangBang.eval` in four lanes: both branches, each lane taking its own.
#[inline(always)]
fn bang_bang<S: Simd>(tau: Lanes<S>) -> (Lanes<S>, Lanes<S>, Lanes<S>) {
    let simd = tau.simd;
    let tau = tau.max(splat(simd, 0.0)).min(splat(simd, 1.0));
    let c = |value| splat(simd, value);
    let first_half = tau.simd_lt(0.5);
    (
        first_half.select(
            c(2.0) * tau * tau,
            c(-1.0) + c(4.0) * tau - c(2.0) * tau * tau,
        ),
        first_half.select(c(4.0) * tau, c(4.0) - c(4.0) * tau),
        first_half.select(c(4.0), c(-4.0)),
    )
}

/// The platform on its line: every sample is independent, so lane i takes sample 4 j + i (the
/// last group repeats the last sample).
#[inline(always)]
fn platform_line<S: Simd>(
    simd: S,
    robot: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    sink: &mut impl LaneSink<S>,
) -> Option<()> {
    let geometry = &robot.geometry;
    let from = Vec3Lanes::splat(simd, &request.from_m);
    let displacement = Vec3Lanes::splat(simd, &(request.to_m - request.from_m));
    let last = request.samples - 1;
    for first in (0..request.samples).step_by(LANES) {
        let indices = std::array::from_fn(|i| (first + i).min(last));
        let profile = profile_at(simd, request, case, indices);
        let platform = from.add(displacement.scale(profile.s));
        let velocity = displacement.scale(profile.ds_per_s);
        let accel = displacement.scale(profile.dds_per_s2);
        let ik = lane_kinematics::evaluate(geometry, &platform)?;
        let actuator_accel = ik
            .jacobian
            .mul_vec(&accel)
            .add(ik.velocity_term(geometry, &platform, &velocity));
        sink.take(&Instants {
            indices,
            t_s: profile.t_s,
            platform_m: platform,
            velocity_mps: velocity,
            accel_mps2: accel,
            ik,
            actuator_accel_mps2: actuator_accel,
            solver_residual_m: splat(simd, 0.0),
            commanded: None,
        });
    }
    Some(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::on_every_level;

    #[test]
    fn the_paper_profiles_in_lanes_are_their_scalar_values_to_the_last_bit() {
        on_every_level!(profiles_match);
    }

    fn profiles_match<S: Simd>(simd: S) {
        // Both ends, the switch of the bang-bang at 1/2 and a value either side of it, and two
        // outside [0, 1], which the profile clamps.
        let taus = [
            0.0,
            1.0,
            0.5,
            0.5 - 1e-12,
            0.3713,
            0.5 + 1e-12,
            0.977,
            -0.25,
            1.5,
        ];
        for chunk in taus.chunks(LANES) {
            let tau: [f64; LANES] = std::array::from_fn(|i| chunk.get(i).copied().unwrap_or(0.7));
            for (profile, lanes) in [
                (Profile::Quintic, quintic(from_array(simd, tau))),
                (Profile::BangBang, bang_bang(from_array(simd, tau))),
            ] {
                let (s, ds, dds) = (*lanes.0, *lanes.1, *lanes.2);
                for lane in 0..LANES {
                    let scalar = profile.eval(tau[lane]);
                    assert_eq!(
                        (s[lane], ds[lane], dds[lane]),
                        (scalar.s, scalar.ds, scalar.dds),
                        "{profile:?} at {}",
                        tau[lane]
                    );
                }
            }
        }
    }
}
