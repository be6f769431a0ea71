//! Every sample of a case from the lanes' sampler, four instants at a time: `simulate`'s buffer,
//! and the stream the CLI's summaries and exports read.
//!
//! Each lane works out what the scalar sampler's `fill` does for its instant, in the same order,
//! so on the platform's line every field is the scalar one to the last bit. On the COM's line
//! the poses meet the same solver tolerance by a cheaper step (`lane_com_line.rs`) and the
//! commanded COM motion is kept exactly. A stored motion and a streamed one are the same
//! run, so the app's figures and the CLI's agree to the last digit.

use fearless_simd::dispatch;
use fearless_simd::prelude::*;

use super::com::ComModel;
use super::dynamics::DynamicsModel;
use super::kinematics::Vec3;
use super::lane_kinematics;
use super::lane_sampler::{self, Instants, LaneSink};
use super::lanes::{LANES, Lanes, Mat3Lanes, Vec3Lanes, splat};
use super::params::RobotParams;
use super::plan::{CaseSpec, MotionRequest, Sample};

/// Fills `samples` (one slot per sample of `request`) with the case run on `params`. `Err(n)`
/// where the lanes gave up: the first `n` samples are written, and the scalar sampler must
/// decide the rest (`sampling::simulate_into`).
pub(crate) fn fill_samples(
    params: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    samples: &mut [Sample],
) -> Result<(), usize> {
    if samples.len() != request.samples {
        return Err(0);
    }
    write(params, params, request, case, Store::Slice(samples))
}

/// Hands each sample of the case, planned with `planner` and run on `robot`, to `visit` in time
/// order, storing none. `Err(n)` where the lanes gave up: `visit` has seen the first `n`
/// samples, and the scalar sampler must decide the rest (`sampling::for_each_sample`).
pub(crate) fn stream_samples(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    visit: &mut dyn FnMut(&Sample),
) -> Result<(), usize> {
    let store = Store::Stream {
        group: Box::new([Sample::default(); LANES]),
        visit,
    };
    write(robot, planner, request, case, store)
}

/// Runs the case through the lanes on the best instruction set into `store`; `Err(n)` where
/// they gave up after the first `n` samples.
fn write(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    case: &CaseSpec,
    store: Store<'_>,
) -> Result<(), usize> {
    let mut writer = SampleWriter::new(robot, store);
    let done = dispatch!(lane_sampler::level(), simd => lane_sampler::run(simd, robot, planner, request, case, &mut writer));
    done.ok_or(writer.written)
}

/// Where the writer puts a group's samples. One type for both, and the visitor behind a
/// pointer: each instance of the writer is a copy of the whole sampler (for each instruction
/// set), and one per visitor type made the WebGL2 wasm 38 KiB (gzipped) larger.
enum Store<'a> {
    /// Into the caller's buffer, one slot per sample.
    Slice(&'a mut [Sample]),
    /// Into one group's slots, handed to a visitor sample by sample.
    Stream {
        group: Box<[Sample; LANES]>,
        visit: &'a mut dyn FnMut(&Sample),
    },
}

impl Store<'_> {
    /// The slot of sample `index`, in the group whose first sample is `first`.
    #[inline(always)]
    fn slot(&mut self, first: usize, index: usize) -> &mut Sample {
        match self {
            Store::Slice(samples) => &mut samples[index],
            Store::Stream { group, .. } => &mut group[index - first],
        }
    }

    /// The group of `indices` is written (a lane may repeat the sample of the lane before).
    #[inline(always)]
    fn written(&mut self, indices: &[usize; LANES]) {
        if let Store::Stream { group, visit } = self {
            for lane in 0..LANES {
                if lane == 0 || indices[lane] != indices[lane - 1] {
                    visit(&group[lane]);
                }
            }
        }
    }
}

/// Works out each lane's sample on the robot the motion runs on and puts it in the store.
struct SampleWriter<'a> {
    com: ComModel,
    dynamics: DynamicsModel,
    store: Store<'a>,
    /// How many samples are written: the groups come in time order.
    written: usize,
}

impl<'a> SampleWriter<'a> {
    fn new(robot: &RobotParams, store: Store<'a>) -> Self {
        Self {
            com: ComModel::new(robot),
            dynamics: DynamicsModel::new(robot),
            store,
            written: 0,
        }
    }
}

impl<S: Simd> LaneSink<S> for SampleWriter<'_> {
    #[inline(always)]
    fn take(&mut self, instants: &Instants<S>) {
        let simd = instants.t_s.simd;
        let (com, ik) = (&self.com, &instants.ik);
        let (p, v, a) = (
            &instants.platform_m,
            &instants.velocity_mps,
            &instants.accel_mps2,
        );
        let actuator_accel = instants.actuator_accel_mps2;
        let actuator_speed = ik.jacobian.mul_vec(v);
        // A match, not `map_or_else`: a closure may run without the SIMD target features.
        let (com_m, com_velocity, com_accel) = match &instants.commanded {
            Some(commanded) => (
                commanded.com_m,
                commanded.velocity_mps,
                commanded.accel_mps2,
            ),
            None => {
                let (actuator_share, platform_share) = (
                    splat(simd, com.actuator_share()),
                    splat(simd, com.platform_share()),
                );
                (
                    lane_kinematics::com_of_state(com, &ik.actuators_m, p),
                    actuator_speed
                        .scale(actuator_share)
                        .add(v.scale(platform_share)),
                    actuator_accel
                        .scale(actuator_share)
                        .add(a.scale(platform_share)),
                )
            }
        };
        let force = com_accel.scale(splat(simd, com.total_mass_kg));
        let moment = lane_kinematics::shaking_moment_nm(
            &self.dynamics,
            p,
            a,
            &ik.actuators_m,
            &actuator_accel,
        );
        let actuator_forces = actuator_forces_n(&self.dynamics, a, &actuator_accel, &ik.jacobian);
        let actuator_powers = Vec3Lanes {
            x: actuator_forces.x * actuator_speed.x,
            y: actuator_forces.y * actuator_speed.y,
            z: actuator_forces.z * actuator_speed.z,
        };
        let words = [
            instants.t_s,
            p.x,
            p.y,
            p.z,
            v.x,
            v.y,
            v.z,
            a.x,
            a.y,
            a.z,
            ik.actuators_m.x,
            ik.actuators_m.y,
            ik.actuators_m.z,
            actuator_speed.x,
            actuator_speed.y,
            actuator_speed.z,
            actuator_accel.x,
            actuator_accel.y,
            actuator_accel.z,
            com_m.x,
            com_m.y,
            com_m.z,
            com_velocity.x,
            com_velocity.y,
            com_velocity.z,
            com_accel.x,
            com_accel.y,
            com_accel.z,
            force.x,
            force.y,
            force.z,
            moment.x,
            moment.y,
            moment.z,
            actuator_forces.x,
            actuator_forces.y,
            actuator_forces.z,
            actuator_powers.x,
            actuator_powers.y,
            actuator_powers.z,
            instants.solver_residual_m,
        ];
        self.put(simd, &instants.indices, &words);
        self.store.written(&instants.indices);
        self.written = instants.indices[LANES - 1] + 1;
    }
}

/// The numbers of a sample, in the order of its fields.
const WORDS: usize = std::mem::size_of::<Sample>() / std::mem::size_of::<f64>();

impl SampleWriter<'_> {
    /// Writes word w of lane i's sample from `words[w]`, four words of a sample per store: the
    /// lanes hold one word of four samples, so each group of four is transposed first (5 % of a
    /// platform-line sample saved against storing a number at a time; storing at all is a
    /// third of it). `fill_samples` checked that every index is a slot.
    #[inline(always)]
    fn put<S: Simd>(&mut self, simd: S, indices: &[usize; LANES], words: &[Lanes<S>; WORDS]) {
        let first = indices[0];
        let (groups, last) = words.as_chunks::<LANES>();
        for (group, &[a, b, c, d]) in groups.iter().enumerate() {
            let rows = transpose(a, b, c, d);
            for (row, &index) in rows.into_iter().zip(indices) {
                let slot = self.store.slot(first, index);
                let (chunks, _) =
                    bytemuck::cast_mut::<Sample, [f64; WORDS]>(slot).as_chunks_mut::<LANES>();
                simd.store_array_f64x4(row, &mut chunks[group]);
            }
        }
        for (offset, word) in last.iter().enumerate() {
            let w = groups.len() * LANES + offset;
            for (lane, &index) in indices.iter().enumerate() {
                bytemuck::cast_mut::<Sample, [f64; WORDS]>(self.store.slot(first, index))[w] =
                    word[lane];
            }
        }
    }
}

/// Row i holds lane i of a, b, c and d.
#[inline(always)]
fn transpose<S: Simd>(a: Lanes<S>, b: Lanes<S>, c: Lanes<S>, d: Lanes<S>) -> [Lanes<S>; LANES] {
    // [a0 b0 a1 b1], [a2 b2 a3 b3], and the same of c and d.
    let (ab_low, ab_high) = (a.zip_low(b), a.zip_high(b));
    let (cd_low, cd_high) = (c.zip_low(d), c.zip_high(d));
    let ((ab0, ab1), (ab2, ab3)) = (ab_low.split(), ab_high.split());
    let ((cd0, cd1), (cd2, cd3)) = (cd_low.split(), cd_high.split());
    [
        ab0.combine(cd0),
        ab1.combine(cd1),
        ab2.combine(cd2),
        ab3.combine(cd3),
    ]
}

/// `DynamicsModel::actuator_forces_n` for four instants, sum for sum: f = q_rho + J^-T q_P.
#[inline(always)]
fn actuator_forces_n<S: Simd>(
    dynamics: &DynamicsModel,
    p_acc: &Vec3Lanes<S>,
    rho_acc: &Vec3Lanes<S>,
    jacobian: &Mat3Lanes<S>,
) -> Vec3Lanes<S> {
    let simd = p_acc.x.simd;
    let weight = |w: &Vec3| Vec3Lanes::splat(simd, w);
    let cross = splat(simd, dynamics.cross_coefficient_kg);
    let along_sliders = rho_acc
        .scale(splat(simd, dynamics.actuator_coefficient_kg))
        .add(p_acc.scale(cross))
        .sub(weight(&dynamics.actuator_weight_n));
    let along_platform = p_acc
        .scale(splat(simd, dynamics.platform_coefficient_kg))
        .add(rho_acc.scale(cross))
        .sub(weight(&dynamics.platform_weight_n));
    along_sliders.add(solve_transposed(jacobian, &along_platform))
}

/// `dynamics::solve_transposed` for four matrices: y with J^T y = b by Cramer's rule on J's rows.
#[inline(always)]
fn solve_transposed<S: Simd>(jacobian: &Mat3Lanes<S>, b: &Vec3Lanes<S>) -> Vec3Lanes<S> {
    let [r0, r1, r2] = jacobian.rows;
    let (c0, c1, c2) = (r1.cross(r2), r2.cross(r0), r0.cross(r1));
    let determinant: Lanes<S> = r0.dot(&c0);
    Vec3Lanes {
        x: b.dot(&c0) / determinant,
        y: b.dot(&c1) / determinant,
        z: b.dot(&c2) / determinant,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::on_every_level;
    use crate::plan::PlanningMode;
    use crate::sampling;

    /// The scalar sampler's samples of a case (the lanes not taken).
    fn scalar_samples(
        params: &RobotParams,
        request: &MotionRequest,
        case: &CaseSpec,
    ) -> Vec<Sample> {
        let mut samples = Vec::with_capacity(request.samples);
        sampling::for_each_scalar_sample(params, params, request, case, |s| samples.push(*s))
            .expect("the motion is reachable");
        samples
    }

    /// `fill_samples` on one instruction set.
    fn fill_on<S: Simd>(
        simd: S,
        params: &RobotParams,
        request: &MotionRequest,
        case: &CaseSpec,
        samples: &mut [Sample],
    ) -> Option<()> {
        let mut writer = SampleWriter::new(params, Store::Slice(samples));
        lane_sampler::run(simd, params, params, request, case, &mut writer)
    }

    /// Both paper cases and a diagonal motion with the quintic on the COM line, through the lanes
    /// on one instruction set.
    fn lane_runs<S: Simd>(simd: S) -> Vec<(CaseSpec, MotionRequest, Option<Vec<Sample>>)> {
        let params = RobotParams::default();
        let paper = MotionRequest::paper();
        let diagonal = MotionRequest {
            from_m: Vec3::new(-0.05, 0.03, 0.02),
            to_m: Vec3::new(0.06, -0.04, 0.07),
            samples: 333,
            ..paper
        };
        let [quintic, bang_bang] = CaseSpec::PAPER;
        let com_quintic = CaseSpec {
            mode: PlanningMode::ComLine,
            ..quintic
        };
        let com_bang_bang = CaseSpec {
            mode: PlanningMode::ComLine,
            ..bang_bang
        };
        [
            (quintic, paper),
            (bang_bang, paper),
            (quintic, diagonal),
            (com_quintic, diagonal),
            (com_bang_bang, paper),
        ]
        .into_iter()
        .map(|(case, request)| {
            let mut samples = vec![Sample::default(); request.samples];
            let filled = fill_on(simd, &params, &request, &case, &mut samples);
            (case, request, filled.map(|()| samples))
        })
        .collect()
    }

    #[test]
    fn on_the_platform_line_every_field_is_the_scalar_samplers_to_the_last_bit() {
        let params = RobotParams::default();
        for (set, runs) in on_every_level!(lane_runs) {
            for (case, request, samples) in runs {
                if case.mode != PlanningMode::PlatformLine {
                    continue;
                }
                let samples = samples.unwrap_or_else(|| panic!("{set} {case}: the lanes ran"));
                assert_eq!(
                    samples,
                    scalar_samples(&params, &request, &case),
                    "{set} {case}"
                );
            }
        }
    }

    #[test]
    fn on_the_com_line_the_samples_meet_the_scalar_ones_within_the_solver_tolerance() {
        let params = RobotParams::default();
        for (set, runs) in on_every_level!(lane_runs) {
            for (case, request, samples) in runs {
                if case.mode != PlanningMode::ComLine {
                    continue;
                }
                let samples = samples.unwrap_or_else(|| panic!("{set} {case}: the lanes ran"));
                let scalar = scalar_samples(&params, &request, &case);
                for (k, (lane, scalar)) in samples.iter().zip(&scalar).enumerate() {
                    let at = format!("{set} {case} sample {k}");
                    // The commanded motion is computed the same way in both: bit for bit.
                    assert_eq!(lane.t_s, scalar.t_s, "{at}");
                    assert_eq!(lane.com_m, scalar.com_m, "{at}");
                    assert_eq!(lane.com_velocity_mps, scalar.com_velocity_mps, "{at}");
                    assert_eq!(lane.force_n, scalar.force_n, "{at}");
                    // Both poses are within 1e-12 m of the same COM target through a map whose
                    // inverse is a few times unity: they agree to a few 1e-12 m.
                    assert!((lane.platform_m - scalar.platform_m).amax() < 1e-11, "{at}");
                    assert!(
                        (lane.actuators_m - scalar.actuators_m).amax() < 1e-11,
                        "{at}"
                    );
                    assert!(lane.solver_residual_m < 1e-12, "{at}");
                    // The rates follow from the pose through smooth maps: relative 1e-9.
                    let close = |a: Vec3, b: Vec3, what: &str| {
                        let scale = b.amax().max(1e-3);
                        assert!((a - b).amax() < 1e-9 * scale, "{at} {what}: {a} vs {b}");
                    };
                    close(
                        lane.platform_velocity_mps,
                        scalar.platform_velocity_mps,
                        "p'",
                    );
                    close(lane.platform_accel_mps2, scalar.platform_accel_mps2, "p''");
                    close(lane.actuator_speed_mps, scalar.actuator_speed_mps, "rho'");
                    close(
                        lane.actuator_accel_mps2,
                        scalar.actuator_accel_mps2,
                        "rho''",
                    );
                    close(lane.moment_nm, scalar.moment_nm, "M");
                    close(lane.actuator_forces_n, scalar.actuator_forces_n, "f");
                    close(lane.actuator_powers_w, scalar.actuator_powers_w, "P");
                }
            }
        }
    }

    #[test]
    fn simulate_stores_on_the_platform_line_what_the_scalar_sampler_streams() {
        // Through the public entry and the run-time choice of instruction set, with a profile
        // the lanes evaluate lane by lane and a sample count that leaves a partial last group.
        let params = RobotParams::default();
        let request = MotionRequest {
            samples: 57,
            ..MotionRequest::paper()
        };
        let case = CaseSpec {
            profile: crate::profile::Profile::Cycloidal,
            ..CaseSpec::PAPER[0]
        };
        let mut stored = Vec::new();
        sampling::simulate_into(&params, &request, &case, &mut stored).expect("reachable");
        assert_eq!(stored, scalar_samples(&params, &request, &case));
        assert_eq!(fill_samples(&params, &request, &case, &mut stored), Ok(()));
    }

    /// Every sample `for_each_sample` hands out, in order.
    fn streamed(
        robot: &RobotParams,
        planner: &RobotParams,
        request: &MotionRequest,
        case: &CaseSpec,
    ) -> (Vec<Sample>, Result<(), crate::error::PhysicsError>) {
        let mut samples = Vec::new();
        let result =
            sampling::for_each_sample(robot, planner, request, case, sampling::Detail::Full, |s| {
                samples.push(*s)
            });
        (samples, result)
    }

    #[test]
    fn on_the_com_line_a_stored_motion_is_the_streamed_one_to_the_last_bit() {
        // The app stores its motions and the CLI streams its own: their figures must agree.
        let params = RobotParams::default();
        let diagonal = MotionRequest {
            from_m: Vec3::new(-0.05, 0.03, 0.02),
            to_m: Vec3::new(0.06, -0.04, 0.07),
            // A partial last group: the stream must hand out the last sample once.
            samples: 1002,
            ..MotionRequest::paper()
        };
        for request in [MotionRequest::paper(), diagonal] {
            for profile in [
                crate::profile::Profile::BangBang,
                crate::profile::Profile::Quintic,
                crate::profile::Profile::Cycloidal,
            ] {
                let case = CaseSpec {
                    mode: PlanningMode::ComLine,
                    profile,
                };
                let mut stored = Vec::new();
                sampling::simulate_into(&params, &request, &case, &mut stored).expect("reachable");
                let (streamed, result) = streamed(&params, &params, &request, &case);
                assert!(result.is_ok(), "{case}: {result:?}");
                assert_eq!(stored.len(), request.samples, "{case}");
                assert_eq!(streamed, stored, "{case}");
            }
        }
    }

    #[test]
    fn a_motion_the_lanes_cannot_run_or_do_not_take_is_left_to_the_scalar_sampler() {
        let params = RobotParams::default();
        let [quintic, bang_bang] = CaseSpec::PAPER;
        // The end lies beyond the x leg's reach (y^2 + z^2 > L^2 there).
        let unreachable = MotionRequest {
            to_m: Vec3::new(0.0, 0.25, 0.25),
            ..MotionRequest::paper()
        };
        let com_bang_bang = CaseSpec {
            mode: PlanningMode::ComLine,
            ..bang_bang
        };
        for case in [quintic, com_bang_bang] {
            let mut samples = vec![Sample::default(); unreachable.samples];
            assert_eq!(
                fill_samples(&params, &unreachable, &case, &mut samples),
                Err(0),
                "{case}"
            );
        }
        let mut wrong_length = vec![Sample::default(); 10];
        assert!(
            fill_samples(
                &params,
                &MotionRequest::paper(),
                &quintic,
                &mut wrong_length
            )
            .is_err()
        );
    }
}
