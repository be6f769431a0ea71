//! Sampling a case: platform or COM on its line, the solver where needed, and every derived rate.

use super::com::ComModel;
use super::dynamics::{DynamicsModel, LinkMotion};
use super::error::{Endpoint, PhysicsError, SolveError};
use super::kinematics::{self, IkPoint, Vec3};
use super::lane_samples;
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, PlanningMode, Sample};
use super::sample_slots::{After, Buffer, Slots, Visitor};
use super::solver::{self, SolverSettings};

/// What the sampler knows of one instant before the derived quantities.
struct Instant {
    t_s: f64,
    platform_m: Vec3,
    velocity_mps: Vec3,
    accel_mps2: Vec3,
    /// The part of rho'' that p'' does not make (`IkPoint::velocity_term`): the COM line needs it
    /// before the acceleration is known, so it is worked out once per sample.
    velocity_term_mps2: Vec3,
}

/// Fills one sample in place from the platform motion; `com_motion` (S, S', S'') is given
/// where it was commanded, so that the exact profile values are kept rather than their image.
// Inlined into each case's loop: as a call, with the IK point passed through memory, it cost a
// fifth of a platform-line sample.
#[inline(always)]
fn fill(
    out: &mut Sample,
    robot: &Robot,
    ik: &IkPoint,
    instant: &Instant,
    com_motion: Option<(Vec3, Vec3, Vec3)>,
) {
    let (com, dynamics) = (&robot.com, &robot.dynamics);
    let (p, v, a) = (
        &instant.platform_m,
        &instant.velocity_mps,
        &instant.accel_mps2,
    );
    let actuator_speed = ik.jacobian * v;
    let actuator_accel = ik.jacobian * a + instant.velocity_term_mps2;
    let com_motion = com_motion.unwrap_or_else(|| {
        let (actuator_share, platform_share) = (com.actuator_share(), com.platform_share());
        (
            com.com_of_state(&ik.actuators_m, p),
            actuator_share * actuator_speed + platform_share * v,
            actuator_share * actuator_accel + platform_share * a,
        )
    });
    let (com_m, com_velocity, com_accel) = com_motion;
    out.t_s = instant.t_s;
    out.platform_m = *p;
    out.platform_velocity_mps = *v;
    out.platform_accel_mps2 = *a;
    out.actuators_m = ik.actuators_m;
    out.actuator_speed_mps = actuator_speed;
    out.actuator_accel_mps2 = actuator_accel;
    out.com_m = com_m;
    out.com_velocity_mps = com_velocity;
    out.com_accel_mps2 = com_accel;
    out.force_n = com.total_mass_kg * com_accel;
    let motion = LinkMotion {
        platform_m: *p,
        platform_accel_mps2: *a,
        actuators_m: ik.actuators_m,
        actuator_accel_mps2: actuator_accel,
    };
    out.moment_nm = dynamics.shaking_moment_nm(&motion);
    if robot.detail == Detail::Full {
        out.actuator_forces_n = dynamics.actuator_forces_n(&motion, &ik.jacobian);
        out.actuator_powers_w = out.actuator_forces_n.component_mul(&actuator_speed);
    }
    out.solver_residual_m = 0.0;
}

/// How much of each sample the sampler works out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Detail {
    /// Everything, the actuator forces and powers included.
    Full,
    /// The motion and the shaking force and moment only (what maps and sweeps of the loads
    /// need); the actuator forces and powers are left at zero.
    Loads,
}

/// The robot a motion runs on, with the models derived from it once per case.
struct Robot {
    com: ComModel,
    dynamics: DynamicsModel,
    detail: Detail,
}

impl Robot {
    fn new(params: &RobotParams, detail: Detail) -> Self {
        Self {
            com: ComModel::new(params),
            dynamics: DynamicsModel::new(params),
            detail,
        }
    }
}

/// Fills `samples` with one case; reuses its allocation so live re-solves do not allocate.
/// On error `samples` is left empty.
pub fn simulate_into(
    params: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    samples: &mut Vec<Sample>,
) -> Result<(), PhysicsError> {
    // Checked before the buffer grows to the requested size.
    let checked = request
        .validate(params)
        .and_then(|()| Ok(case.profile.validate()?));
    if let Err(err) = checked {
        samples.clear();
        return Err(err);
    }
    // Written in place: a copy per sample through a visitor costs a fifth of the sampler.
    samples.resize(request.samples, Sample::default());
    // Four instants at a time where the lanes run; where they give up, the scalar sampler
    // decides the rest (and words any refusal), as `for_each_sample` does, so a stored motion
    // and a streamed one stay the same motion.
    let written = match lane_samples::fill_samples(params, request, case, samples) {
        Ok(()) => return Ok(()),
        Err(written) => written,
    };
    let result = run(
        params,
        params,
        request,
        case,
        Detail::Full,
        &mut After::new(written, Buffer(samples)),
    );
    if result.is_err() {
        // Never hand out a half-filled buffer as if it were a motion.
        samples.clear();
    }
    result
}

/// Runs one case sample by sample and hands each to `visit` in time order, storing none: the
/// table of a two-million-sample motion needs no more memory than that of a short one.
///
/// The motion is planned with `planner` (the COM line is the planner's COM) and then run on
/// `robot`: the platform follows the planned trajectory, and every sample reports what the
/// actual robot does there. With `planner == robot` this is the ordinary simulation. Their
/// geometry must agree: only the mass model of a plan may be wrong. On error `visit` may have
/// seen the samples before the failing one.
pub fn for_each_sample(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    detail: Detail,
    mut visit: impl FnMut(&Sample),
) -> Result<(), PhysicsError> {
    // The lanes work out every field, so they stream only where every field is asked for.
    let streamed = if detail == Detail::Full {
        match lane_samples::stream_samples(robot, planner, request, case, &mut visit) {
            Ok(()) => return Ok(()),
            Err(streamed) => streamed,
        }
    } else {
        0
    };
    let visitor = Visitor {
        sample: Sample::default(),
        visit,
    };
    run(
        robot,
        planner,
        request,
        case,
        detail,
        &mut After::new(streamed, visitor),
    )
}

/// `for_each_sample` by the scalar sampler alone, for tests of the lanes against it.
#[cfg(test)]
pub(crate) fn for_each_scalar_sample(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    visit: impl FnMut(&Sample),
) -> Result<(), PhysicsError> {
    let mut visitor = Visitor {
        sample: Sample::default(),
        visit,
    };
    run(robot, planner, request, case, Detail::Full, &mut visitor)
}

fn run(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    detail: Detail,
    slots: &mut impl Slots,
) -> Result<(), PhysicsError> {
    request.validate(robot)?;
    case.profile.validate()?;
    let mismatched = planner != robot;
    if mismatched {
        planner.validate()?;
        if planner.geometry != robot.geometry {
            return Err(PhysicsError::PlanGeometry);
        }
    }
    let actual = Robot::new(robot, detail);
    let duration = request.duration_s;
    match case.mode {
        PlanningMode::PlatformLine => {
            let displacement = request.to_m - request.from_m;
            for k in 0..request.samples {
                let t_s = request.time_s(k);
                let point = case.profile.eval(t_s / duration);
                let platform = request.from_m + point.s * displacement;
                // The three cylinders' intersection is convex, but the working-mode region need
                // not be: every sample is checked.
                let ik = kinematics::evaluate(&robot.geometry, &platform).map_err(|source| {
                    PhysicsError::Sample {
                        case: *case,
                        sample_index: k,
                        source,
                    }
                })?;
                let velocity = displacement * (point.ds / duration);
                let instant = Instant {
                    t_s,
                    platform_m: platform,
                    velocity_mps: velocity,
                    accel_mps2: displacement * (point.dds / (duration * duration)),
                    velocity_term_mps2: ik.velocity_term(&robot.geometry, &platform, &velocity),
                };
                fill(slots.slot(k), &actual, &ik, &instant, None);
                slots.filled(k);
            }
            Ok(())
        }
        PlanningMode::ComLine => {
            let plan = ComModel::new(planner);
            com_line(request, case, &plan, &actual, mismatched, slots)
        }
    }
}

/// The COM line of the planner's model, solved sample by sample.
fn com_line(
    request: &MotionRequest,
    case: &CaseSpec,
    com: &ComModel,
    actual: &Robot,
    mismatched: bool,
    slots: &mut impl Slots,
) -> Result<(), PhysicsError> {
    // The last three platform poses (newest first) and the last sample's velocity and
    // acceleration, for the warm start.
    let mut history = [Vec3::zeros(); 3];
    let mut previous_rates = (Vec3::zeros(), Vec3::zeros());
    let pose_error = |which| move |source| PhysicsError::Pose { which, source };
    let start_com = com
        .com(&request.from_m)
        .map_err(pose_error(Endpoint::Start))?;
    let end_com = com.com(&request.to_m).map_err(pose_error(Endpoint::End))?;
    let displacement = end_com - start_com;
    let duration = request.duration_s;
    let settings = SolverSettings::default();
    let dt = request.time_s(1);
    let mass_ratio = com.actuator_share();
    for k in 0..request.samples {
        let t_s = request.time_s(k);
        let point = case.profile.eval(t_s / duration);
        let target = start_com + point.s * displacement;
        let target_velocity = displacement * (point.ds / duration);
        let target_accel = displacement * (point.dds / (duration * duration));
        let fail = |reason| PhysicsError::Solve {
            case: *case,
            source: SolveError {
                sample_index: k,
                t_s,
                target_com_m: [target.x, target.y, target.z],
                reason,
            },
        };
        // Warm start: from the fourth sample on, the parabola through the three previous poses
        // (3 p1 - 3 p2 + p3), before that a second-order Taylor step; either lands within
        // O(dt^3) of the answer, so one Newton step (inlined) meets the tolerance. The parabola
        // needs poses only, so this sample need not wait for the last one's rates. Should the
        // step fall short, the full solver runs from the guess and then from the previous pose.
        let solution = if k == 0 {
            solver::solve_platform(com, &target, &request.from_m, &settings)
        } else {
            let (pose, (velocity, accel)) = (history[0], previous_rates);
            let predicted = if k >= 3 {
                3.0 * (history[0] - history[1]) + history[2]
            } else {
                pose + velocity * dt + accel * (0.5 * dt * dt)
            };
            solver::newton_step_from_close_guess(com, &target, &predicted, &settings).map_or_else(
                || {
                    solver::solve_platform(com, &target, &predicted, &settings)
                        .or_else(|_| solver::solve_platform(com, &target, &pose, &settings))
                },
                Ok,
            )
        }
        .map_err(fail)?;
        let ik = solution.ik;
        let platform = solution.platform_m;
        // dS/dp p' = S'; dS/dp p'' = S'' - (a / M) h(p, p').
        let inverse = solver::invert_com_jacobian(&com.jacobian(&ik)).map_err(fail)?;
        let velocity = inverse * target_velocity;
        let velocity_term = ik.velocity_term(&com.geometry, &platform, &velocity);
        let instant = Instant {
            t_s,
            platform_m: platform,
            velocity_mps: velocity,
            accel_mps2: inverse * (target_accel - velocity_term * mass_ratio),
            velocity_term_mps2: velocity_term,
        };
        // On the planner's own robot the commanded COM motion is kept exactly; on another
        // robot the COM is whatever that robot's masses make of the planned platform motion.
        let commanded = (!mismatched).then_some((target, target_velocity, target_accel));
        previous_rates = (instant.velocity_mps, instant.accel_mps2);
        history = [platform, history[0], history[1]];
        let sample = slots.slot(k);
        fill(sample, actual, &ik, &instant, commanded);
        sample.solver_residual_m = solution.residual_m;
        slots.filled(k);
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::profile::Profile;

    #[test]
    fn after_the_lanes_give_up_the_scalar_sampler_hands_out_only_the_samples_after_theirs() {
        // Where the lanes give up after n samples, the scalar sampler runs the motion from the
        // start (its warm start needs the poses before) but hands out only samples n on, once
        // each: the stream holds no sample twice and none is missing.
        let params = RobotParams::default();
        let request = MotionRequest {
            samples: 41,
            ..MotionRequest::paper()
        };
        let case = CaseSpec {
            mode: PlanningMode::ComLine,
            profile: Profile::BangBang,
        };
        let mut whole = Vec::new();
        for_each_scalar_sample(&params, &params, &request, &case, |s| whole.push(*s))
            .expect("reachable");
        for given_up_after in [0, 8, 40, 41] {
            let mut rest = Vec::new();
            let visitor = Visitor {
                sample: Sample::default(),
                visit: |s: &Sample| rest.push(*s),
            };
            let mut after = After::new(given_up_after, visitor);
            run(&params, &params, &request, &case, Detail::Full, &mut after).expect("reachable");
            assert_eq!(rest, whole[given_up_after..], "after {given_up_after}");
            let mut buffer = vec![Sample::default(); request.samples];
            let mut after = After::new(given_up_after, Buffer(&mut buffer));
            run(&params, &params, &request, &case, Detail::Full, &mut after).expect("reachable");
            // The slots before are left as they were.
            assert!(
                buffer[..given_up_after]
                    .iter()
                    .all(|s| *s == Sample::default())
            );
            assert_eq!(buffer[given_up_after..], whole[given_up_after..]);
        }
    }
}
