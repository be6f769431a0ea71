//! CSV writer: one row per sample and case, the header naming each column and its unit.

use std::io::Write;

use crate::physics::sampling::{Detail, for_each_sample};
use crate::physics::{CaseSpec, Comparison, MotionRequest, PhysicsError, RobotParams, Sample};

#[derive(serde::Serialize)]
struct Row<'a> {
    case: &'a str,
    t_s: f64,
    platform_x_m: f64,
    platform_y_m: f64,
    platform_z_m: f64,
    actuator_x_m: f64,
    actuator_y_m: f64,
    actuator_z_m: f64,
    actuator_speed_x_mps: f64,
    actuator_speed_y_mps: f64,
    actuator_speed_z_mps: f64,
    actuator_accel_x_mps2: f64,
    actuator_accel_y_mps2: f64,
    actuator_accel_z_mps2: f64,
    com_x_m: f64,
    com_y_m: f64,
    com_z_m: f64,
    com_accel_x_mps2: f64,
    com_accel_y_mps2: f64,
    com_accel_z_mps2: f64,
    force_x_n: f64,
    force_y_n: f64,
    force_z_n: f64,
    moment_x_nm: f64,
    moment_y_nm: f64,
    moment_z_nm: f64,
    actuator_force_x_n: f64,
    actuator_force_y_n: f64,
    actuator_force_z_n: f64,
    actuator_power_x_w: f64,
    actuator_power_y_w: f64,
    actuator_power_z_w: f64,
}

impl<'a> Row<'a> {
    fn new(case: &'a str, s: &Sample) -> Self {
        Self {
            case,
            t_s: s.t_s,
            platform_x_m: s.platform_m.x,
            platform_y_m: s.platform_m.y,
            platform_z_m: s.platform_m.z,
            actuator_x_m: s.actuators_m.x,
            actuator_y_m: s.actuators_m.y,
            actuator_z_m: s.actuators_m.z,
            actuator_speed_x_mps: s.actuator_speed_mps.x,
            actuator_speed_y_mps: s.actuator_speed_mps.y,
            actuator_speed_z_mps: s.actuator_speed_mps.z,
            actuator_accel_x_mps2: s.actuator_accel_mps2.x,
            actuator_accel_y_mps2: s.actuator_accel_mps2.y,
            actuator_accel_z_mps2: s.actuator_accel_mps2.z,
            com_x_m: s.com_m.x,
            com_y_m: s.com_m.y,
            com_z_m: s.com_m.z,
            com_accel_x_mps2: s.com_accel_mps2.x,
            com_accel_y_mps2: s.com_accel_mps2.y,
            com_accel_z_mps2: s.com_accel_mps2.z,
            force_x_n: s.force_n.x,
            force_y_n: s.force_n.y,
            force_z_n: s.force_n.z,
            moment_x_nm: s.moment_nm.x,
            moment_y_nm: s.moment_nm.y,
            moment_z_nm: s.moment_nm.z,
            actuator_force_x_n: s.actuator_forces_n.x,
            actuator_force_y_n: s.actuator_forces_n.y,
            actuator_force_z_n: s.actuator_forces_n.z,
            actuator_power_x_w: s.actuator_powers_w.x,
            actuator_power_y_w: s.actuator_powers_w.y,
            actuator_power_z_w: s.actuator_powers_w.z,
        }
    }
}

/// Writes every sample of every case.
pub fn write(comparison: &Comparison, out: impl Write) -> csv::Result<()> {
    let mut writer = csv::Writer::from_writer(out);
    for case in &comparison.cases {
        for sample in &case.samples {
            writer.serialize(Row::new(&case.name, sample))?;
        }
    }
    writer.flush()?;
    Ok(())
}

/// Why writing a run as it is sampled stopped.
#[derive(Debug, thiserror::Error)]
pub enum StreamError {
    /// A case failed to solve (checking the run first avoids this).
    #[error(transparent)]
    Physics(#[from] PhysicsError),
    /// The output could not be written.
    #[error(transparent)]
    Csv(#[from] csv::Error),
}

/// The same rows as [`write`], written while each case is sampled, so that no sample is kept:
/// a two-million-sample motion needs the memory of one row. The motion is planned with
/// `planner` and run on `robot` (see [`for_each_sample`]).
pub fn write_streaming(
    robot: &RobotParams,
    planner: &RobotParams,
    request: &MotionRequest,
    specs: &[CaseSpec],
    out: impl Write,
) -> Result<(), StreamError> {
    let mut writer = csv::Writer::from_writer(out);
    for spec in specs {
        let name = spec.to_string();
        let mut failed: Option<csv::Error> = None;
        for_each_sample(robot, planner, request, spec, Detail::Full, |sample| {
            if failed.is_none() {
                failed = writer.serialize(Row::new(&name, sample)).err();
            }
        })?;
        if let Some(err) = failed {
            return Err(err.into());
        }
    }
    writer.flush().map_err(csv::Error::from)?;
    Ok(())
}
