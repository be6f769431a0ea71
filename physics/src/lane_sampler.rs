//! The sampler in SIMD lanes: a case four instants at a time, each group handed to a sink.
//!
//! Four instants go through the scalar sampler's arithmetic at once: on the platform's line the
//! very same operations, so every quantity is equal to the last bit; on the COM's line the same
//! equations, solved to the same 1e-12 m on the COM by a cheaper step, so the results agree to
//! about 1e-11. Any instant that the scalar sampler would refuse (or that the lanes cannot
//! settle) ends the run with `None`, and the caller goes back to the scalar sampler, which words
//! the refusal: a failed case fails as it does in `simulate`. The sinks are the peaks
//! (`peaks.rs`, for maps and sweeps) and every sample (`lane_samples.rs`, for `simulate`'s
//! platform line).

use super::com::ComModel;
use super::kinematics::Vec3;
use fearless_simd::Level;
use fearless_simd::prelude::*;

use super::lanes::{self, IkLanes, LANES, Lanes, Vec3Lanes, bitmask, from_array, splat};
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, PlanningMode};
use super::profile::{Profile, ProfilePoint};
use super::solver::{self, SolverSettings};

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
        PlanningMode::ComLine => com_line(simd, robot, planner, request, case, sink),
    }
}

/// The profile's (s, s', s'') at four sample indices, with s' and s'' per second, and the times.
struct ProfileLanes<S: Simd> {
    t_s: Lanes<S>,
    s: Lanes<S>,
    ds_per_s: Lanes<S>,
    dds_per_s2: Lanes<S>,
}

// The divisions of `MotionRequest::time_s` and of the rates by t_f are done in the lanes, in the
// same order: sixteen scalar divisions per four samples were a tenth of a COM-line sample.
#[inline(always)]
fn profile_at<S: Simd>(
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
        let ik = lanes::evaluate(geometry, &platform)?;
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

/// Below this many samples the motion is not split: the scalar sampler runs it.
const SHORTEST_SPLIT: usize = 8 * LANES;

/// How far apart two stretches may put the pose of the sample they share, in metres: both meet
/// the solver's 1e-12 m on the COM, so a larger gap means another branch of solutions.
const HANDOVER_M: f64 = 1e-9;

/// The COM on its line. A warm start needs the poses before it, so the lanes take four
/// stretches of the motion, not four neighbouring samples: lane j starts its stretch with a cold
/// solve and then follows it as the scalar sampler follows the whole motion. Neighbouring
/// stretches share a sample, where both must reach the same pose: then every lane tracks the
/// branch of solutions that one pass from the start would. Each pose meets the scalar solver's
/// tolerance, so the poses differ from the scalar sampler's by less than it.
#[inline(always)]
fn com_line<S: Simd>(
    simd: S,
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    sink: &mut impl LaneSink<S>,
) -> Option<()> {
    let samples = request.samples;
    if samples < SHORTEST_SPLIT {
        return None;
    }
    let (stretch, starts) = stretches(samples);
    let plan = ComModel::new(planner);
    let mismatched = planner != robot;
    let geometry = &planner.geometry;
    let settings = SolverSettings::default();
    let start_com = plan.com(&request.from_m).ok()?;
    let displacement = plan.com(&request.to_m).ok()? - start_com;
    let (start, line) = (
        Vec3Lanes::splat(simd, &start_com),
        Vec3Lanes::splat(simd, &displacement),
    );
    let dt = request.time_s(1);
    let zero = Vec3Lanes::splat(simd, &Vec3::zeros());
    let mut history = [zero; 3];
    let mut rates = (zero, zero);
    let mut first_poses = [Vec3::zeros(); LANES];
    // (dS/dp)^-1 at the last poses, for the next sample's chord step.
    let mut previous_inverse = lanes::Mat3Lanes { rows: [zero; 3] };
    for step in 0..stretch {
        let indices = starts.map(|first| first + step);
        let profile = profile_at(simd, request, case, indices);
        let target = start.add(line.scale(profile.s));
        let (platform, ik, residual) = if step == 0 {
            first_poses = cold_starts(&plan, request, &target, &profile, &settings)?;
            let platform = Vec3Lanes::from_vectors(simd, &first_poses);
            let ik = lanes::evaluate(geometry, &platform)?;
            let residual = residual_norm(&plan, &target, &ik, &platform);
            (platform, ik, residual)
        } else {
            let (pose, (velocity, accel)) = (history[0], rates);
            let predicted = if step >= 3 {
                history[0]
                    .sub(history[1])
                    .scale(splat(simd, 3.0))
                    .add(history[2])
            } else {
                pose.add(velocity.scale(splat(simd, dt)))
                    .add(accel.scale(splat(simd, 0.5 * dt * dt)))
            };
            match chord_step(&plan, &target, &predicted, &previous_inverse, &settings) {
                Some(stepped) => stepped,
                None => settle(&plan, &target, &predicted, &pose, &settings)?,
            }
        };
        for lane in 1..LANES {
            if starts[lane - 1] + step == starts[lane] {
                let reached = platform.to_vectors()[lane - 1];
                if (reached - first_poses[lane]).amax() > HANDOVER_M {
                    return None;
                }
            }
        }
        let target_velocity = line.scale(profile.ds_per_s);
        let target_accel = line.scale(profile.dds_per_s2);
        let (inverse, invertible) = lanes::com_jacobian(&plan, &ik).inverse_masked();
        if !invertible.all_true() {
            return None;
        }
        let velocity = inverse.mul_vec(&target_velocity);
        let velocity_term = ik.velocity_term(geometry, &platform, &velocity);
        let accel = inverse
            .mul_vec(&target_accel.sub(velocity_term.scale(splat(simd, plan.actuator_share()))));
        let actuator_accel = ik.jacobian.mul_vec(&accel).add(velocity_term);
        // As in the scalar sampler: the commanded COM motion on the planner's own robot, the
        // actual robot's COM otherwise.
        let commanded = (!mismatched).then_some(ComMotion {
            com_m: target,
            velocity_mps: target_velocity,
            accel_mps2: target_accel,
        });
        sink.take(&Instants {
            indices,
            t_s: profile.t_s,
            platform_m: platform,
            velocity_mps: velocity,
            accel_mps2: accel,
            ik,
            actuator_accel_mps2: actuator_accel,
            solver_residual_m: residual,
            commanded,
        });
        history = [platform, history[0], history[1]];
        rates = (velocity, accel);
        previous_inverse = inverse;
    }
    Some(())
}

/// The length of the four stretches and where each starts: the shortest length whose four
/// copies cover the motion with at least one sample shared at each join.
fn stretches(samples: usize) -> (usize, [usize; LANES]) {
    let stretch = (samples + LANES - 1).div_ceil(LANES);
    let starts = std::array::from_fn(|lane| lane * (samples - stretch) / (LANES - 1));
    (stretch, starts)
}

/// Each stretch's first pose by the full solver, from the point as far along the platform's
/// line as its target is along the COM's (the COM map is close to affine, so that point is
/// close).
#[inline(always)]
fn cold_starts<S: Simd>(
    plan: &ComModel,
    request: &MotionRequest,
    target: &Vec3Lanes<S>,
    profile: &ProfileLanes<S>,
    settings: &SolverSettings,
) -> Option<[Vec3; LANES]> {
    let targets = target.to_vectors();
    let fractions = *profile.s;
    let mut poses = [Vec3::zeros(); LANES];
    for lane in 0..LANES {
        // Lane 0's fraction is s(0) = 0: the start pose, where the scalar sampler starts.
        let guess = request.from_m + fractions[lane] * (request.to_m - request.from_m);
        poses[lane] = solver::solve_platform(plan, &targets[lane], &guess, settings)
            .ok()?
            .platform_m;
    }
    Some(poses)
}

/// One chord step from the guess, with (dS/dp)^-1 of the previous sample in place of the
/// guess's own, or `None` unless every lane then meets the tolerance. Gives the pose, its
/// kinematics and its residual on the COM, as `settle` does. The guess is O(dt^3) off
/// and dS/dp moves by O(dt) per sample, so the step lands O(dt^4) off: within the tolerance
/// nearly always, for one evaluation of rho at the guess instead of rho, dS/dp and its inverse.
#[inline(always)]
fn chord_step<S: Simd>(
    plan: &ComModel,
    target: &Vec3Lanes<S>,
    guess: &Vec3Lanes<S>,
    previous_inverse: &lanes::Mat3Lanes<S>,
    settings: &SolverSettings,
) -> Option<(Vec3Lanes<S>, IkLanes<S>, Lanes<S>)> {
    let geometry = &plan.geometry;
    let (actuators, _, reachable) = lanes::actuators_masked(geometry, guess);
    let residual = lanes::com_of_state(plan, &actuators, guess).sub(*target);
    let stepped = guess.sub(previous_inverse.mul_vec(&residual));
    let (ik, accepted) = lanes::evaluate_masked(geometry, &stepped);
    let stepped_residual = residual_norm(plan, target, &ik, &stepped);
    let converged = reachable & accepted & stepped_residual.simd_lt(settings.tolerance_m);
    converged
        .all_true()
        .then_some((stepped, ik, stepped_residual))
}

/// |S(p) - target| in each lane, from the sliders' positions at p.
#[inline(always)]
fn residual_norm<S: Simd>(
    plan: &ComModel,
    target: &Vec3Lanes<S>,
    ik: &IkLanes<S>,
    pose: &Vec3Lanes<S>,
) -> Lanes<S> {
    lanes::com_of_state(plan, &ik.actuators_m, pose)
        .sub(*target)
        .norm_squared()
        .sqrt()
}

/// The warm-started solve of four samples: the one Newton step of
/// `solver::newton_step_from_close_guess` in every lane at once, and the scalar sampler's full
/// solver (from the guess, then from the previous pose) in any lane where that step falls short.
#[inline(always)]
fn settle<S: Simd>(
    plan: &ComModel,
    target: &Vec3Lanes<S>,
    guess: &Vec3Lanes<S>,
    previous: &Vec3Lanes<S>,
    settings: &SolverSettings,
) -> Option<(Vec3Lanes<S>, IkLanes<S>, Lanes<S>)> {
    let (simd, geometry) = (guess.x.simd, &plan.geometry);
    let tolerance = settings.tolerance_m;
    let (guess_ik, guess_ok) = lanes::evaluate_masked(geometry, guess);
    let residual = lanes::com_of_state(plan, &guess_ik.actuators_m, guess).sub(*target);
    let at_guess = guess_ok & residual.norm_squared().sqrt().simd_lt(tolerance);
    let (inverse, invertible) = lanes::com_jacobian(plan, &guess_ik).inverse_masked();
    let stepped = guess.sub(inverse.mul_vec(&residual));
    let (stepped_ik, stepped_ok) = lanes::evaluate_masked(geometry, &stepped);
    let stepped_residual = residual_norm(plan, target, &stepped_ik, &stepped);
    let after_step = guess_ok & invertible & stepped_ok & stepped_residual.simd_lt(tolerance);
    if after_step.all_true() && !at_guess.any_true() {
        return Some((stepped, stepped_ik, stepped_residual));
    }
    // Rare: a lane already at its target, or one whose single step falls short.
    let (at_guess, after_step) = (bitmask(at_guess), bitmask(after_step));
    let (guesses, steps, previous) = (
        guess.to_vectors(),
        stepped.to_vectors(),
        previous.to_vectors(),
    );
    let targets = target.to_vectors();
    let mut poses = [Vec3::zeros(); LANES];
    for lane in 0..LANES {
        let bit = 1 << lane;
        poses[lane] = if at_guess & bit != 0 {
            guesses[lane]
        } else if after_step & bit != 0 {
            steps[lane]
        } else {
            solver::solve_platform(plan, &targets[lane], &guesses[lane], settings)
                .or_else(|_| {
                    solver::solve_platform(plan, &targets[lane], &previous[lane], settings)
                })
                .ok()?
                .platform_m
        };
    }
    let platform = Vec3Lanes::from_vectors(simd, &poses);
    let ik = lanes::evaluate(geometry, &platform)?;
    let residual = residual_norm(plan, target, &ik, &platform);
    Some((platform, ik, residual))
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

    #[test]
    fn the_stretches_cover_the_motion_and_share_a_sample_at_each_join() {
        for samples in SHORTEST_SPLIT..3000 {
            let (stretch, starts) = stretches(samples);
            assert_eq!(starts[0], 0);
            assert_eq!(starts[LANES - 1] + stretch, samples, "{samples}");
            for lane in 1..LANES {
                assert!(starts[lane] > starts[lane - 1], "{samples}: {starts:?}");
                assert!(
                    starts[lane] < starts[lane - 1] + stretch,
                    "{samples}: {starts:?}"
                );
            }
        }
    }

    /// The paper's robot, the solver's settings and four reachable poses, one per lane.
    fn four_poses() -> (ComModel, SolverSettings, [Vec3; LANES]) {
        let answers = [
            Vec3::new(0.01, 0.02, -0.03),
            Vec3::new(-0.05, 0.04, 0.0),
            Vec3::new(0.03, -0.06, 0.02),
            Vec3::new(0.08, -0.02, 0.03),
        ];
        (
            ComModel::new(&RobotParams::default()),
            SolverSettings::default(),
            answers,
        )
    }

    #[test]
    fn a_chord_step_with_a_close_inverse_lands_and_one_from_far_away_declines() {
        on_every_level!(chord_steps);
    }

    fn chord_steps<S: Simd>(simd: S) {
        let (plan, settings, answers) = four_poses();
        let targets =
            Vec3Lanes::from_vectors(simd, &answers.map(|p| plan.com(&p).expect("reachable")));
        let inverse_at = |poses: &[Vec3; LANES]| {
            let ik = lanes::evaluate(&plan.geometry, &Vec3Lanes::from_vectors(simd, poses))
                .expect("reachable");
            lanes::com_jacobian(&plan, &ik).inverse_masked().0
        };
        // As in a 1 ms sample of the paper's motion: the guess a tenth of a nanometre off, the
        // inverse from the pose 0.2 mm back.
        let guesses =
            Vec3Lanes::from_vectors(simd, &answers.map(|p| p + Vec3::new(1e-10, -5e-11, 7e-11)));
        let close = inverse_at(&answers.map(|p| p - Vec3::new(2e-4, 1e-4, -1e-4)));
        let (platform, _, _) = chord_step(&plan, &targets, &guesses, &close, &settings)
            .expect("every lane lands in one step");
        for (pose, answer) in platform.to_vectors().iter().zip(&answers) {
            assert!((pose - answer).amax() < 1e-11, "{pose} vs {answer}");
        }
        // The inverse of a pose 10 cm away is no chord for this step: the caller must solve.
        let far = inverse_at(&answers.map(|p| p * -1.0));
        assert!(chord_step(&plan, &targets, &guesses, &far, &settings).is_none());
    }

    #[test]
    fn each_lane_is_settled_as_the_scalar_sampler_settles_it() {
        on_every_level!(settling);
    }

    fn settling<S: Simd>(simd: S) {
        let (plan, settings, answers) = four_poses();
        let targets = answers.map(|p| plan.com(&p).expect("reachable"));
        // A nanometre off (one step), three centimetres off (the full solver), a micrometre
        // off (one step), and exactly on the answer (no step).
        let offsets = [1e-9, 3e-2, 1e-6, 0.0];
        let guesses: [Vec3; LANES] =
            std::array::from_fn(|lane| answers[lane] + Vec3::new(1.0, -0.5, 0.7) * offsets[lane]);
        let (platform, ik, residual) = settle(
            &plan,
            &Vec3Lanes::from_vectors(simd, &targets),
            &Vec3Lanes::from_vectors(simd, &guesses),
            &Vec3Lanes::from_vectors(simd, &guesses),
            &settings,
        )
        .expect("every lane converges");
        let (poses, residual) = (platform.to_vectors(), *residual);
        let actuators = ik.actuators_m.to_vectors();
        for lane in 0..LANES {
            let scalar = solver::newton_step_from_close_guess(
                &plan,
                &targets[lane],
                &guesses[lane],
                &settings,
            )
            .or_else(|| {
                solver::solve_platform(&plan, &targets[lane], &guesses[lane], &settings).ok()
            })
            .expect("the scalar solver converges");
            assert_eq!(poses[lane], scalar.platform_m, "lane {lane}");
            assert_eq!(actuators[lane], scalar.ik.actuators_m, "lane {lane}");
            assert_eq!(residual[lane], scalar.residual_m, "lane {lane}");
            assert!((poses[lane] - answers[lane]).amax() < 1e-9, "lane {lane}");
        }
        assert_eq!(poses[3], guesses[3]);
    }
}
