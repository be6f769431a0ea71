//! The peak shaking force and moment of a case, four samples at a time in SIMD lanes.
//!
//! Maps, sweeps and the app's live map only need each case's two peaks, so they need neither the
//! stored samples nor the actuator forces. Here four samples go through the scalar sampler's
//! arithmetic at once: on the platform's line the very same operations, so the peaks are equal
//! to the last bit; on the COM's line the same equations, solved to the same 1e-12 m on the COM
//! by a cheaper step, so the peaks agree to about 1e-11. Any sample that the scalar sampler would
//! refuse (or that the lanes cannot settle) sends the whole case back to the scalar sampler, which
//! words the refusal: a failed case fails as it does in `simulate`.

use super::com::ComModel;
use super::dynamics::DynamicsModel;
use super::kinematics::Vec3;
use fearless_simd::prelude::*;
use fearless_simd::{Level, dispatch};

use super::lanes::{self, IkLanes, LANES, Lanes, Vec3Lanes, bitmask, from_array, splat};
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, PlanningMode};
use super::profile::ProfilePoint;
use super::solver::{self, SolverSettings};

/// The squares of the peak |F| and |M_O|, or `None` where the scalar sampler must decide.
pub(crate) fn peak_squares(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
) -> Option<(f64, f64)> {
    request.validate(robot).ok()?;
    case.profile.validate().ok()?;
    if planner != robot && (planner.validate().is_err() || planner.geometry != robot.geometry) {
        return None;
    }
    // Each case runs on the best instruction set the CPU has, detected once per process.
    static LEVEL: std::sync::OnceLock<Level> = std::sync::OnceLock::new();
    dispatch!(*LEVEL.get_or_init(Level::new), simd => match case.mode {
        PlanningMode::PlatformLine => platform_line(simd, robot, request, case),
        PlanningMode::ComLine => com_line(simd, robot, planner, request, case),
    })
}

/// The running maxima of |F|^2 and |M_O|^2, lane by lane.
struct Maxima<S: Simd> {
    force_sq: Lanes<S>,
    moment_sq: Lanes<S>,
}

impl<S: Simd> Maxima<S> {
    #[inline(always)]
    fn new(simd: S) -> Self {
        Self {
            force_sq: splat(simd, 0.0),
            moment_sq: splat(simd, 0.0),
        }
    }

    /// Adds four instants' loads, as the scalar sampler's `fill` works them out: F = M S'' with
    /// S'' the commanded one where given, else the robot's own from the sliders' and platform's
    /// accelerations; the moment from the link motion.
    #[inline(always)]
    fn add_instants(
        &mut self,
        (com, dynamics): &(ComModel, DynamicsModel),
        platform: &Vec3Lanes<S>,
        accel: &Vec3Lanes<S>,
        ik: &IkLanes<S>,
        actuator_accel: &Vec3Lanes<S>,
        commanded_com_accel: Option<Vec3Lanes<S>>,
    ) {
        let simd = platform.x.simd;
        // A match, not `unwrap_or_else`: a closure may run without the SIMD target features.
        let com_accel = match commanded_com_accel {
            Some(commanded) => commanded,
            None => actuator_accel
                .scale(splat(simd, com.actuator_share()))
                .add(accel.scale(splat(simd, com.platform_share()))),
        };
        let force = com_accel.scale(splat(simd, com.total_mass_kg));
        let moment =
            lanes::shaking_moment_nm(dynamics, platform, accel, &ik.actuators_m, actuator_accel);
        self.force_sq = self.force_sq.max(force.norm_squared());
        self.moment_sq = self.moment_sq.max(moment.norm_squared());
    }

    #[inline(always)]
    fn reduce(&self) -> (f64, f64) {
        let largest = |lanes: Lanes<S>| lanes.into_iter().fold(0.0, f64::max);
        (largest(self.force_sq), largest(self.moment_sq))
    }
}

/// The profile's (s, s', s'') at four sample indices, with s' and s'' per second.
struct ProfileLanes<S: Simd> {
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
    let points: [ProfilePoint; LANES] = (*(t_s / duration)).map(|tau| case.profile.eval(tau));
    ProfileLanes {
        s: from_array(simd, points.map(|p| p.s)),
        ds_per_s: from_array(simd, points.map(|p| p.ds)) / duration,
        dds_per_s2: from_array(simd, points.map(|p| p.dds)) / (duration * duration),
    }
}

/// The platform on its line: every sample is independent, so lane i takes sample 4 j + i (the
/// last group repeats the last sample, which leaves the maxima as they are).
#[inline(always)]
fn platform_line<S: Simd>(
    simd: S,
    robot: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
) -> Option<(f64, f64)> {
    // The robot the motion runs on, whose loads are reported.
    let actual = (ComModel::new(robot), DynamicsModel::new(robot));
    let geometry = &robot.geometry;
    let from = Vec3Lanes::splat(simd, &request.from_m);
    let displacement = Vec3Lanes::splat(simd, &(request.to_m - request.from_m));
    let last = request.samples - 1;
    let mut maxima = Maxima::new(simd);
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
        maxima.add_instants(&actual, &platform, &accel, &ik, &actuator_accel, None);
    }
    Some(maxima.reduce())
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
) -> Option<(f64, f64)> {
    let samples = request.samples;
    if samples < SHORTEST_SPLIT {
        return None;
    }
    let (stretch, starts) = stretches(samples);
    let plan = ComModel::new(planner);
    // The robot the motion runs on, whose loads are reported.
    let actual = (ComModel::new(robot), DynamicsModel::new(robot));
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
    let mut maxima = Maxima::new(simd);
    for step in 0..stretch {
        let profile = profile_at(simd, request, case, starts.map(|first| first + step));
        let target = start.add(line.scale(profile.s));
        let (platform, ik) = if step == 0 {
            first_poses = cold_starts(&plan, request, &target, &profile, &settings)?;
            let platform = Vec3Lanes::from_vectors(simd, &first_poses);
            (platform, lanes::evaluate(geometry, &platform)?)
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
        let commanded = (!mismatched).then_some(target_accel);
        maxima.add_instants(&actual, &platform, &accel, &ik, &actuator_accel, commanded);
        history = [platform, history[0], history[1]];
        rates = (velocity, accel);
        previous_inverse = inverse;
    }
    Some(maxima.reduce())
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
/// guess's own, or `None` unless every lane then meets the tolerance. The guess is O(dt^3) off
/// and dS/dp moves by O(dt) per sample, so the step lands O(dt^4) off: within the tolerance
/// nearly always, for one evaluation of rho at the guess instead of rho, dS/dp and its inverse.
#[inline(always)]
fn chord_step<S: Simd>(
    plan: &ComModel,
    target: &Vec3Lanes<S>,
    guess: &Vec3Lanes<S>,
    previous_inverse: &lanes::Mat3Lanes<S>,
    settings: &SolverSettings,
) -> Option<(Vec3Lanes<S>, IkLanes<S>)> {
    let geometry = &plan.geometry;
    let (actuators, _, reachable) = lanes::actuators_masked(geometry, guess);
    let residual = lanes::com_of_state(plan, &actuators, guess).sub(*target);
    let stepped = guess.sub(previous_inverse.mul_vec(&residual));
    let (ik, accepted) = lanes::evaluate_masked(geometry, &stepped);
    let converged = reachable
        & accepted
        & residual_norm(plan, target, &ik, &stepped).simd_lt(settings.tolerance_m);
    converged.all_true().then_some((stepped, ik))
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
) -> Option<(Vec3Lanes<S>, IkLanes<S>)> {
    let (simd, geometry) = (guess.x.simd, &plan.geometry);
    let tolerance = settings.tolerance_m;
    let (guess_ik, guess_ok) = lanes::evaluate_masked(geometry, guess);
    let residual = lanes::com_of_state(plan, &guess_ik.actuators_m, guess).sub(*target);
    let at_guess = guess_ok & residual.norm_squared().sqrt().simd_lt(tolerance);
    let (inverse, invertible) = lanes::com_jacobian(plan, &guess_ik).inverse_masked();
    let stepped = guess.sub(inverse.mul_vec(&residual));
    let (stepped_ik, stepped_ok) = lanes::evaluate_masked(geometry, &stepped);
    let after_step = guess_ok
        & invertible
        & stepped_ok
        & residual_norm(plan, target, &stepped_ik, &stepped).simd_lt(tolerance);
    if after_step.all_true() && !at_guess.any_true() {
        return Some((stepped, stepped_ik));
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
    Some((platform, lanes::evaluate(geometry, &platform)?))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::on_every_level;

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
        let (platform, _) = chord_step(&plan, &targets, &guesses, &close, &settings)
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
        let (platform, ik) = settle(
            &plan,
            &Vec3Lanes::from_vectors(simd, &targets),
            &Vec3Lanes::from_vectors(simd, &guesses),
            &Vec3Lanes::from_vectors(simd, &guesses),
            &settings,
        )
        .expect("every lane converges");
        let poses = platform.to_vectors();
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
            assert!((poses[lane] - answers[lane]).amax() < 1e-9, "lane {lane}");
        }
        assert_eq!(poses[3], guesses[3]);
    }

    /// The paper's motion and its two cases, and a mismatched payload on the COM line, through
    /// the lanes on one instruction set.
    fn paper_peaks<S: Simd>(simd: S) -> [Option<(f64, f64)>; 3] {
        let robot = RobotParams::default();
        let mut carrying = robot;
        carrying.masses.payload_kg = 0.8;
        let request = MotionRequest::paper();
        let [quintic, bang_bang] = CaseSpec::PAPER;
        [
            platform_line(simd, &robot, &request, &quintic),
            com_line(simd, &robot, &robot, &request, &bang_bang),
            com_line(simd, &carrying, &robot, &request, &bang_bang),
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
