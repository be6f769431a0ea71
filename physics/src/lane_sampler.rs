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

/// The COM on its line, four consecutive samples a group, each group warm-started from the one
/// before: the cubic through its four poses, extrapolated one to four samples on, lands within
/// O(dt^4) of each answer, and chord steps with the newest (dS/dp)^-1 nearly always meet the
/// scalar solver's tolerance (`chord_step`). The first group is solved by the full solver,
/// sample after sample from the start pose, as the scalar sampler starts. The samples come in
/// time order, so a sink may stream them; each pose meets the scalar solver's tolerance, so the
/// poses differ from the scalar sampler's by less than it.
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
    // The cubic's weights for a whole group, one to four samples past the group before.
    let weights = extrapolation_weights(simd, [0, 1, 2, 3]);
    // The group before's poses and the newest (dS/dp)^-1, at its last sample.
    let mut previous: Option<([Vec3; LANES], lanes::Mat3Lanes<S>)> = None;
    let last = samples - 1;
    for first in (0..samples).step_by(LANES) {
        let indices = std::array::from_fn(|i| (first + i).min(last));
        let profile = profile_at(simd, request, case, indices);
        let target = start.add(line.scale(profile.s));
        let (platform, ik, residual) = match &previous {
            None => first_group(&plan, request, &target, &settings)?,
            Some((poses, newest_inverse)) => {
                // The last group repeats the last sample: those lanes extrapolate as far as
                // the lane that holds it.
                let weights = if indices[LANES - 1] == first + LANES - 1 {
                    weights
                } else {
                    extrapolation_weights(simd, indices.map(|k| k - first))
                };
                let predicted = extrapolate(simd, poses, &weights);
                let newest = Vec3Lanes::splat(simd, &poses[LANES - 1]);
                match chord_step(&plan, &target, &predicted, newest_inverse, &settings) {
                    Some(stepped) => stepped,
                    None => settle(&plan, &target, &predicted, &newest, &settings)?,
                }
            }
        };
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
        previous = Some((platform.to_vectors(), inverse.lane(LANES - 1)));
    }
    Some(())
}

/// The first group's poses by the full solver, each from the pose before (the first from the
/// start pose, as the scalar sampler solves it), with their kinematics and residuals.
#[inline(always)]
fn first_group<S: Simd>(
    plan: &ComModel,
    request: &MotionRequest,
    target: &Vec3Lanes<S>,
    settings: &SolverSettings,
) -> Option<(Vec3Lanes<S>, IkLanes<S>, Lanes<S>)> {
    let simd = target.x.simd;
    let targets = target.to_vectors();
    let mut poses = [Vec3::zeros(); LANES];
    let mut guess = request.from_m;
    for lane in 0..LANES {
        poses[lane] = solver::solve_platform(plan, &targets[lane], &guess, settings)
            .ok()?
            .platform_m;
        guess = poses[lane];
    }
    let platform = Vec3Lanes::from_vectors(simd, &poses);
    let ik = lanes::evaluate(&plan.geometry, &platform)?;
    let residual = residual_norm(plan, target, &ik, &platform);
    Some((platform, ik, residual))
}

/// Lagrange's weights of the cubic through samples 0..=3 at sample 4 + offset, for each lane's
/// offset: integers, so exact in floating point.
fn extrapolation_weights<S: Simd>(simd: S, offsets: [usize; LANES]) -> [Lanes<S>; LANES] {
    let at = offsets.map(|offset| (LANES + offset) as f64);
    let weight = |node: usize| {
        from_array(
            simd,
            at.map(|x| {
                let (mut numerator, mut denominator) = (1.0, 1.0);
                for other in (0..LANES).filter(|&other| other != node) {
                    numerator *= x - other as f64;
                    denominator *= node as f64 - other as f64;
                }
                numerator / denominator
            }),
        )
    };
    std::array::from_fn(weight)
}

/// The cubic through the four poses, at each lane's weights.
#[inline(always)]
fn extrapolate<S: Simd>(
    simd: S,
    poses: &[Vec3; LANES],
    weights: &[Lanes<S>; LANES],
) -> Vec3Lanes<S> {
    let [w0, w1, w2, w3] = *weights;
    Vec3Lanes::splat(simd, &poses[0])
        .scale(w0)
        .add(Vec3Lanes::splat(simd, &poses[1]).scale(w1))
        .add(Vec3Lanes::splat(simd, &poses[2]).scale(w2))
        .add(Vec3Lanes::splat(simd, &poses[3]).scale(w3))
}

/// How many chord steps a group may take before the caller solves it: at 1001 samples of the
/// paper's motion one nearly always meets the tolerance, at 201 (a map's motions) one fell
/// short in 49 groups of 51, two or three do not.
const CHORD_STEPS: usize = 3;

/// Chord steps from the guess, with a recent (dS/dp)^-1 in place of each pose's own, or `None`
/// unless every lane meets the tolerance within `CHORD_STEPS`. Gives the pose, its kinematics
/// and its residual on the COM, as `settle` does. Each step shrinks the error by the change of
/// dS/dp since that inverse, O(dt) per sample: for one evaluation of rho a step instead of rho,
/// dS/dp and its inverse.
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
    if !reachable.all_true() {
        return None;
    }
    let mut residual = lanes::com_of_state(plan, &actuators, guess).sub(*target);
    let mut pose = *guess;
    for _ in 0..CHORD_STEPS {
        pose = pose.sub(previous_inverse.mul_vec(&residual));
        let (ik, accepted) = lanes::evaluate_masked(geometry, &pose);
        if !accepted.all_true() {
            return None;
        }
        residual = lanes::com_of_state(plan, &ik.actuators_m, &pose).sub(*target);
        let norm = residual.norm_squared().sqrt();
        if norm.simd_lt(settings.tolerance_m).all_true() {
            return Some((pose, ik, norm));
        }
    }
    None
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
    fn chord_steps_with_a_close_inverse_land_and_with_a_wrong_one_decline() {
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
            .expect("every lane lands within the chord steps");
        for (pose, answer) in platform.to_vectors().iter().zip(&answers) {
            assert!((pose - answer).amax() < 1e-11, "{pose} vs {answer}");
        }
        // An inverse twice too large overshoots by the whole error at every step, which then
        // never shrinks: the caller must solve.
        let two = splat(simd, 2.0);
        let overshooting = lanes::Mat3Lanes {
            rows: close.rows.map(|row| row.scale(two)),
        };
        assert!(chord_step(&plan, &targets, &guesses, &overshooting, &settings).is_none());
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
