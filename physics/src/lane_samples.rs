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
    let store = Store::Stream { visit };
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
    /// Into the writer's scratch group, handed to a visitor sample by sample.
    Stream { visit: &'a mut dyn FnMut(&Sample) },
}

impl Store<'_> {
    /// Whether the group of `indices` is four samples in a row of the caller's buffer, to be
    /// written in its own slots (the buffer's last group repeats its last sample, and a stream
    /// has no slots).
    #[inline(always)]
    fn in_place(&self, indices: &[usize; LANES]) -> bool {
        match self {
            Store::Slice(samples) => {
                (1..LANES).all(|lane| indices[lane] == indices[0] + lane)
                    && indices[LANES - 1] < samples.len()
            }
            Store::Stream { .. } => false,
        }
    }

    /// The four slots the group of `indices` is written to: the buffer's own where `in_place`,
    /// else `scratch`.
    ///
    /// One borrow per group, not one per sample: through a slot looked up per store the
    /// compiler had to assume that each store might move the buffer, and reloaded it, tested
    /// the variant and checked the bounds for every four numbers written.
    #[inline(always)]
    fn group<'s>(
        &'s mut self,
        indices: &[usize; LANES],
        in_place: bool,
        scratch: &'s mut [Sample; LANES],
    ) -> &'s mut [Sample; LANES] {
        match self {
            // `in_place` checked that the buffer holds the four slots.
            Store::Slice(samples) if in_place => samples[indices[0]..]
                .first_chunk_mut::<LANES>()
                .unwrap_or(scratch),
            Store::Slice(_) | Store::Stream { .. } => scratch,
        }
    }

    /// The group of `indices` is written, in the slots `group` gave for the same `in_place`:
    /// each sample goes from `scratch` to its slot, or to the visitor once (a lane may repeat
    /// the sample of the lane before).
    #[inline(always)]
    fn written(&mut self, indices: &[usize; LANES], in_place: bool, scratch: &[Sample; LANES]) {
        match self {
            Store::Slice(_) if in_place => {}
            Store::Slice(samples) => {
                // `fill_samples` checked that every index is a slot.
                for (&index, sample) in indices.iter().zip(scratch) {
                    if let Some(slot) = samples.get_mut(index) {
                        *slot = *sample;
                    }
                }
            }
            Store::Stream { visit } => {
                for lane in 0..LANES {
                    if lane == 0 || indices[lane] != indices[lane - 1] {
                        visit(&scratch[lane]);
                    }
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
    /// Where a group goes that is not four samples in a row of the buffer: a stream's every
    /// group, the buffer's last.
    scratch: [Sample; LANES],
    /// How many samples are written: the groups come in time order.
    written: usize,
}

impl<'a> SampleWriter<'a> {
    fn new(robot: &RobotParams, store: Store<'a>) -> Self {
        Self {
            com: ComModel::new(robot),
            dynamics: DynamicsModel::new(robot),
            store,
            scratch: [Sample::default(); LANES],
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
        let in_place = self.store.in_place(&instants.indices);
        let slots = self
            .store
            .group(&instants.indices, in_place, &mut self.scratch);
        put(simd, slots, &words);
        self.store
            .written(&instants.indices, in_place, &self.scratch);
        self.written = instants.indices[LANES - 1] + 1;
    }
}

/// The numbers of a sample, in the order of its fields.
const WORDS: usize = std::mem::size_of::<Sample>() / std::mem::size_of::<f64>();

/// Writes word w of lane i's sample from `words[w]`, four words of a sample per store: the
/// lanes hold one word of four samples, so each group of four is transposed first (5 % of a
/// platform-line sample saved against storing a number at a time).
#[inline(always)]
fn put<S: Simd>(simd: S, group: &mut [Sample; LANES], words: &[Lanes<S>; WORDS]) {
    let rows = bytemuck::cast_mut::<[Sample; LANES], [[f64; WORDS]; LANES]>(group);
    let (groups, last) = words.as_chunks::<LANES>();
    for (chunk, &[a, b, c, d]) in groups.iter().enumerate() {
        for (row, lanes) in rows.iter_mut().zip(transpose(a, b, c, d)) {
            simd.store_array_f64x4(lanes, &mut row.as_chunks_mut::<LANES>().0[chunk]);
        }
    }
    for (offset, word) in last.iter().enumerate() {
        let w = groups.len() * LANES + offset;
        for (lane, row) in rows.iter_mut().enumerate() {
            row[w] = word[lane];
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
    // As the scalar solve: 1/det once (each division costs as much as a dozen products).
    let inverse_determinant = splat(r0.x.simd, 1.0) / r0.dot(&c0);
    Vec3Lanes {
        x: b.dot(&c0) * inverse_determinant,
        y: b.dot(&c1) * inverse_determinant,
        z: b.dot(&c2) * inverse_determinant,
    }
}

#[cfg(test)]
mod tests;
