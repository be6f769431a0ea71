//! The COM line in the lanes: four consecutive samples a group, each solved from the groups
//! before it by a predictor and chord steps, with the scalar solver where they fall short.

use fearless_simd::prelude::*;

use super::com::ComModel;
use super::kinematics::Vec3;
use super::lane_kinematics::{self, IkLanes};
use super::lane_sampler::{ComMotion, Instants, LaneSink, profile_at};
use super::lanes::{self, LANES, Lanes, Vec3Lanes, bitmask, from_array, splat};
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest};
use super::seeded_roots;
use super::solver::{self, SolverSettings};

/// The COM on its line, four consecutive samples a group, each group warm-started from the one
/// before: the cubic through its four poses, extrapolated one to four samples on, lands within
/// O(dt^4) of each answer, and chord steps with the newest (dS/dp)^-1 nearly always meet the
/// scalar solver's tolerance (`chord_step`). The first group is solved by the full solver,
/// sample after sample from the start pose, as the scalar sampler starts. The samples come in
/// time order, so a sink may stream them; each pose meets the scalar solver's tolerance, so the
/// poses differ from the scalar sampler's by less than it.
#[inline(always)]
pub(super) fn run<S: Simd>(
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
    // The group before's poses, its legs' 1/root and the newest (dS/dp)^-1, at its last sample.
    let mut previous: Option<GroupBefore<S>> = None;
    let last = samples - 1;
    for first in (0..samples).step_by(LANES) {
        let indices = std::array::from_fn(|i| (first + i).min(last));
        let profile = profile_at(simd, request, case, indices);
        let target = start.add(line.scale(profile.s));
        let (platform, ik, residual) = match &previous {
            None => first_group(&plan, request, &target, &settings)?,
            Some(before) => {
                // The last group repeats the last sample: those lanes extrapolate as far as
                // the lane that holds it.
                let weights = if indices[LANES - 1] == first + LANES - 1 {
                    weights
                } else {
                    extrapolation_weights(simd, indices.map(|k| k - first))
                };
                let predicted = extrapolate(simd, &before.poses, &weights);
                let seeds = extrapolate(simd, &before.inverse_roots, &weights);
                let newest = Vec3Lanes::splat(simd, &before.poses[LANES - 1]);
                let inverse = &before.newest_inverse;
                match chord_step(&plan, &target, &predicted, &seeds, inverse, &settings) {
                    Some(stepped) => stepped,
                    None => settle(&plan, &target, &predicted, &newest, &settings)?,
                }
            }
        };
        let target_velocity = line.scale(profile.ds_per_s);
        let target_accel = line.scale(profile.dds_per_s2);
        let (inverse, invertible) = lane_kinematics::com_jacobian(&plan, &ik).inverse_masked();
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
        previous = Some(GroupBefore {
            poses: platform.to_vectors(),
            inverse_roots: ik.inverse_roots_per_m.to_vectors(),
            newest_inverse: inverse.lane(LANES - 1),
        });
    }
    Some(())
}

/// What a group of the COM line takes from the group before it.
struct GroupBefore<S: Simd> {
    poses: [Vec3; LANES],
    /// Each leg's 1/root at those poses: extrapolated as the poses are, they seed the square
    /// roots of the next group's kinematics (`seeded_roots::evaluate_near`).
    inverse_roots: [Vec3; LANES],
    /// (dS/dp)^-1 at the group's last pose, for the next group's chord steps.
    newest_inverse: lanes::Mat3Lanes<S>,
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
    let ik = lane_kinematics::evaluate(&plan.geometry, &platform)?;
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
/// dS/dp and its inverse. The legs' 1/root at the guess is seeded by `seeds` (the cubic's, like
/// the guess), at each step's pose by the pose before's, so the kinematics take no square root
/// and no division where the seeds are close (`seeded_roots::evaluate_near`).
#[inline(always)]
fn chord_step<S: Simd>(
    plan: &ComModel,
    target: &Vec3Lanes<S>,
    guess: &Vec3Lanes<S>,
    seeds: &Vec3Lanes<S>,
    previous_inverse: &lanes::Mat3Lanes<S>,
    settings: &SolverSettings,
) -> Option<(Vec3Lanes<S>, IkLanes<S>, Lanes<S>)> {
    let geometry = &plan.geometry;
    let (guess_ik, reachable) = seeded_roots::evaluate_near(geometry, guess, seeds);
    if !reachable.all_true() {
        return None;
    }
    let tolerance_sq = settings.tolerance_m * settings.tolerance_m;
    let mut residual =
        lane_kinematics::com_of_state(plan, &guess_ik.actuators_m, guess).sub(*target);
    let (mut pose, mut seeds) = (*guess, guess_ik.inverse_roots_per_m);
    for _ in 0..CHORD_STEPS {
        pose = pose.sub(previous_inverse.mul_vec(&residual));
        let (ik, accepted) = seeded_roots::evaluate_near(geometry, &pose, &seeds);
        if !accepted.all_true() {
            return None;
        }
        residual = lane_kinematics::com_of_state(plan, &ik.actuators_m, &pose).sub(*target);
        let norm_sq = residual.norm_squared();
        if norm_sq.simd_lt(tolerance_sq).all_true() {
            return Some((pose, ik, norm_sq.sqrt()));
        }
        seeds = ik.inverse_roots_per_m;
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
    lane_kinematics::com_of_state(plan, &ik.actuators_m, pose)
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
    let (guess_ik, guess_ok) = lane_kinematics::evaluate_masked(geometry, guess);
    let residual = lane_kinematics::com_of_state(plan, &guess_ik.actuators_m, guess).sub(*target);
    let at_guess = guess_ok & residual.norm_squared().sqrt().simd_lt(tolerance);
    let (inverse, invertible) = lane_kinematics::com_jacobian(plan, &guess_ik).inverse_masked();
    let stepped = guess.sub(inverse.mul_vec(&residual));
    let (stepped_ik, stepped_ok) = lane_kinematics::evaluate_masked(geometry, &stepped);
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
    let ik = lane_kinematics::evaluate(geometry, &platform)?;
    let residual = residual_norm(plan, target, &ik, &platform);
    Some((platform, ik, residual))
}

#[cfg(test)]
mod tests;
