//! Sampling a case: platform or COM on its line, the solver where needed, and every derived rate.

use super::com::ComModel;
use super::dynamics::{DynamicsModel, LinkMotion};
use super::error::{Endpoint, PhysicsError, SolveError};
use super::kinematics::{self, IkPoint, Vec3};
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, PlanningMode, Sample};
use super::solver::{self, SolverSettings};

/// What the sampler knows of one instant before the derived quantities.
struct Instant {
    t_s: f64,
    platform_m: Vec3,
    velocity_mps: Vec3,
    accel_mps2: Vec3,
}

/// Fills one sample in place from the platform motion; `com_motion` (S, S', S'') is given
/// where it was commanded, so that the exact profile values are kept rather than their image.
fn fill(
    out: &mut Sample,
    params: &RobotParams,
    com: &ComModel,
    dynamics: &DynamicsModel,
    ik: &IkPoint,
    instant: &Instant,
    com_motion: Option<(Vec3, Vec3, Vec3)>,
) {
    let (p, v, a) = (
        &instant.platform_m,
        &instant.velocity_mps,
        &instant.accel_mps2,
    );
    let (actuator_speed, actuator_accel) = ik.actuator_rates(&params.geometry, p, v, a);
    let (com_m, com_velocity, com_accel) = com_motion.unwrap_or_else(|| {
        let total = com.total_mass_kg;
        (
            com.com_of_state(&ik.actuators_m, p),
            (com.actuator_weight_kg * actuator_speed + com.platform_weight_kg * v) / total,
            (com.actuator_weight_kg * actuator_accel + com.platform_weight_kg * a) / total,
        )
    });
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
    out.actuator_forces_n = dynamics.actuator_forces_n(&motion, &ik.jacobian);
    out.actuator_powers_w = out.actuator_forces_n.component_mul(&actuator_speed);
    out.solver_residual_m = 0.0;
}

/// Fills `samples` with one case; reuses its allocation so live re-solves do not allocate.
/// On error `samples` is left empty.
pub fn simulate_into(
    params: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    samples: &mut Vec<Sample>,
) -> Result<(), PhysicsError> {
    let checked = request
        .validate(params)
        .and_then(|()| Ok(case.profile.validate()?));
    if let Err(err) = checked {
        samples.clear();
        return Err(err);
    }
    // Every field of every sample is overwritten below, so a reused buffer is only resized.
    samples.resize(request.samples, Sample::default());
    let com = ComModel::new(params);
    let dynamics = DynamicsModel::new(params);
    let duration = request.duration_s;
    let result = match case.mode {
        PlanningMode::PlatformLine => {
            let displacement = request.to_m - request.from_m;
            (0..request.samples).try_for_each(|k| {
                let t_s = request.time_s(k);
                let point = case.profile.eval(t_s / duration);
                let platform = request.from_m + point.s * displacement;
                // The three cylinders' intersection is convex, but the working-mode region need
                // not be: every sample is checked.
                let ik = kinematics::evaluate(&params.geometry, &platform).map_err(|source| {
                    PhysicsError::Sample {
                        case: case.to_string(),
                        sample_index: k,
                        source,
                    }
                })?;
                let instant = Instant {
                    t_s,
                    platform_m: platform,
                    velocity_mps: displacement * (point.ds / duration),
                    accel_mps2: displacement * (point.dds / (duration * duration)),
                };
                fill(
                    &mut samples[k],
                    params,
                    &com,
                    &dynamics,
                    &ik,
                    &instant,
                    None,
                );
                Ok(())
            })
        }
        PlanningMode::ComLine => com_line(params, request, case, &com, &dynamics, samples),
    };
    if result.is_err() {
        // Never hand out a half-filled buffer as if it were a motion.
        samples.clear();
    }
    result
}

fn com_line(
    params: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    com: &ComModel,
    dynamics: &DynamicsModel,
    samples: &mut [Sample],
) -> Result<(), PhysicsError> {
    let pose_error = |which| move |source| PhysicsError::Pose { which, source };
    let start_com = com
        .com(&request.from_m)
        .map_err(pose_error(Endpoint::Start))?;
    let end_com = com.com(&request.to_m).map_err(pose_error(Endpoint::End))?;
    let displacement = end_com - start_com;
    let duration = request.duration_s;
    let settings = SolverSettings::default();
    let dt = request.time_s(1);
    let mass_ratio = com.actuator_weight_kg / com.total_mass_kg;
    for k in 0..request.samples {
        let t_s = request.time_s(k);
        let point = case.profile.eval(t_s / duration);
        let target = start_com + point.s * displacement;
        let target_velocity = displacement * (point.ds / duration);
        let target_accel = displacement * (point.dds / (duration * duration));
        let fail = |reason| PhysicsError::Solve {
            case: case.to_string(),
            source: SolveError {
                sample_index: k,
                t_s,
                target_com_m: [target.x, target.y, target.z],
                reason,
            },
        };
        // Warm start: a second-order Taylor step from the previous sample lands within O(dt^3)
        // of the answer, so Newton needs about one step; should that guess fail (off the
        // reachable set near its edge), the previous pose itself is the fallback.
        let solution = if k == 0 {
            solver::solve_platform(com, &target, &request.from_m, &settings)
        } else {
            let prev = &samples[k - 1];
            let predicted = prev.platform_m
                + prev.platform_velocity_mps * dt
                + prev.platform_accel_mps2 * (0.5 * dt * dt);
            solver::solve_platform(com, &target, &predicted, &settings)
                .or_else(|_| solver::solve_platform(com, &target, &prev.platform_m, &settings))
        }
        .map_err(fail)?;
        let ik = solution.ik;
        let platform = solution.platform_m;
        // dS/dp p' = S'; dS/dp p'' = S'' - (a / M) h(p, p').
        let inverse = solver::invert_com_jacobian(&com.jacobian(&ik)).map_err(fail)?;
        let velocity = inverse * target_velocity;
        let velocity_term = ik.velocity_term(&params.geometry, &platform, &velocity);
        let instant = Instant {
            t_s,
            platform_m: platform,
            velocity_mps: velocity,
            accel_mps2: inverse * (target_accel - velocity_term * mass_ratio),
        };
        let sample = &mut samples[k];
        fill(
            sample,
            params,
            com,
            dynamics,
            &ik,
            &instant,
            Some((target, target_velocity, target_accel)),
        );
        sample.solver_residual_m = solution.residual_m;
    }
    Ok(())
}
