//! Tests of the COM line's chord steps and settling in the lanes.

use std::cell::Cell;

use super::*;
use crate::lane_sampler;
use crate::lanes::on_every_level;
use crate::plan::CaseSpec;
use crate::seeded_roots::tests::SQUARE_ROOT_FALLBACKS;

/// A sink that counts the groups.
struct Groups(usize);

impl<S: Simd> LaneSink<S> for Groups {
    #[inline(always)]
    fn take(&mut self, _instants: &Instants<S>) {
        self.0 += 1;
    }
}

#[test]
fn the_seeded_roots_carry_nearly_every_group_of_the_papers_motion() {
    for (level, fallbacks) in on_every_level!(square_root_fallbacks) {
        // At 1001 samples the cubic's seeds are off by about 1e-10, well inside one Newton
        // step's bound; at 201 (a map's motions) 5^4 times as far, inside two steps' except
        // next to the profile's switches, where the cubic's guess is poor.
        let [(groups_1001, at_1001), (groups_201, at_201)] = fallbacks;
        assert_eq!((groups_1001, at_1001), (251, 0), "{level}");
        assert_eq!(groups_201, 51, "{level}");
        assert!(
            at_201 <= 3,
            "{level}: {at_201} evaluations in 51 groups took the square roots"
        );
    }
}

/// The paper's COM-line motion at 1001 and 201 samples: the groups, and how many kinematics
/// evaluations took the square roots instead of the seeds.
fn square_root_fallbacks<S: Simd>(simd: S) -> [(usize, usize); 2] {
    let robot = RobotParams::default();
    [1001, 201].map(|samples| {
        let request = MotionRequest {
            samples,
            ..MotionRequest::paper()
        };
        let mut groups = Groups(0);
        SQUARE_ROOT_FALLBACKS.with(|count| count.set(0));
        lane_sampler::run(
            simd,
            &robot,
            &robot,
            &request,
            &CaseSpec::PAPER[1],
            &mut groups,
        )
        .expect("the lanes run the paper's motion");
        (groups.0, SQUARE_ROOT_FALLBACKS.with(Cell::get))
    })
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
    let targets = Vec3Lanes::from_vectors(simd, &answers.map(|p| plan.com(&p).expect("reachable")));
    let inverse_at = |poses: &[Vec3; LANES]| {
        let ik = lane_kinematics::evaluate(&plan.geometry, &Vec3Lanes::from_vectors(simd, poses))
            .expect("reachable");
        lane_kinematics::com_jacobian(&plan, &ik).inverse_masked().0
    };
    // As in a 1 ms sample of the paper's motion: the guess a tenth of a nanometre off, the
    // inverse from the pose 0.2 mm back.
    let guesses =
        Vec3Lanes::from_vectors(simd, &answers.map(|p| p + Vec3::new(1e-10, -5e-11, 7e-11)));
    let close = inverse_at(&answers.map(|p| p - Vec3::new(2e-4, 1e-4, -1e-4)));
    // Seeds for the legs' 1/root as far off as the cubic's at 1001 samples and at 201, and
    // too far, which the square roots replace: each lands, and only the last takes the roots.
    let exact_roots = lane_kinematics::evaluate(&plan.geometry, &guesses)
        .expect("reachable")
        .inverse_roots_per_m;
    let seeds_off_by = |relative: f64| exact_roots.scale(splat(simd, 1.0 + relative));
    for (relative, fallbacks) in [(1e-9, 0), (-3e-5, 0), (1e-3, 1)] {
        SQUARE_ROOT_FALLBACKS.with(|count| count.set(0));
        let (platform, _, _) = chord_step(
            &plan,
            &targets,
            &guesses,
            &seeds_off_by(relative),
            &close,
            &settings,
        )
        .expect("every lane lands within the chord steps");
        for (pose, answer) in platform.to_vectors().iter().zip(&answers) {
            assert!((pose - answer).amax() < 1e-11, "{pose} vs {answer}");
        }
        // The guess's roots seed the steps' once the far seeds are replaced.
        let taken = SQUARE_ROOT_FALLBACKS.with(Cell::get);
        assert_eq!(taken, fallbacks, "seeds off by {relative}");
    }
    // An inverse twice too large overshoots by the whole error at every step, which then
    // never shrinks: the caller must solve.
    let two = splat(simd, 2.0);
    let overshooting = lanes::Mat3Lanes {
        rows: close.rows.map(|row| row.scale(two)),
    };
    assert!(
        chord_step(
            &plan,
            &targets,
            &guesses,
            &exact_roots,
            &overshooting,
            &settings
        )
        .is_none()
    );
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
        let scalar =
            solver::newton_step_from_close_guess(&plan, &targets[lane], &guesses[lane], &settings)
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
