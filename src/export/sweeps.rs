//! JSON and CSV of maps and sweeps: one record per point, its status always present.

use std::io::Write;

use crate::physics::map::ReductionMap;
use crate::physics::sampling::Detail;
use crate::physics::sweep::{CasePeaks, Status, SweepPoint};
use crate::physics::{RobotParams, Vec3};

use super::triple;

/// One point's figures; `null` per case where the point did not run through.
#[derive(serde::Serialize)]
struct PointRecord<'a> {
    #[serde(skip_serializing_if = "Option::is_none")]
    target_m: Option<[f64; 3]>,
    #[serde(skip_serializing_if = "Option::is_none")]
    value: Option<f64>,
    status: Status,
    peak_force_n: Vec<Option<f64>>,
    peak_moment_nm: Vec<Option<f64>>,
    force_reduction_percent: Option<f64>,
    moment_reduction_percent: Option<f64>,
    /// Only where the map or sweep worked out the actuators (then on every point, `null` where
    /// a point has none, as the loads' keys are).
    #[serde(skip_serializing_if = "Option::is_none")]
    peak_actuator_power_w: Option<Vec<Option<f64>>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    actuator_power_reduction_percent: Option<Option<f64>>,
    #[serde(skip_serializing_if = "Option::is_none")]
    error: Option<&'a str>,
}

fn record<'a>(
    point: &'a SweepPoint,
    detail: Detail,
    cases: usize,
    target_m: Option<&Vec3>,
    value: Option<f64>,
) -> PointRecord<'a> {
    // A point that failed has no peaks, yet its record keeps the map's keys.
    let with_actuators = detail == Detail::Full;
    let per_case = |pick: fn(&CasePeaks) -> Option<f64>| {
        (0..cases)
            .map(|k| point.peaks.get(k).and_then(pick))
            .collect::<Vec<_>>()
    };
    PointRecord {
        target_m: target_m.map(triple),
        value,
        status: point.status,
        peak_force_n: per_case(|p| Some(p.peak_force_n)),
        peak_moment_nm: per_case(|p| Some(p.peak_moment_nm)),
        force_reduction_percent: point.force_reduction_percent(),
        moment_reduction_percent: point.moment_reduction_percent(),
        peak_actuator_power_w: with_actuators.then(|| per_case(|p| p.peak_actuator_power_w)),
        actuator_power_reduction_percent: with_actuators
            .then(|| point.actuator_power_reduction_percent()),
        error: point.error.as_deref(),
    }
}

/// What every map and sweep says of its motion.
#[derive(serde::Serialize)]
struct Motion<'a> {
    parameters: &'a RobotParams,
    /// Present where the plan was made for another robot.
    #[serde(skip_serializing_if = "Option::is_none")]
    planner_parameters: Option<&'a RobotParams>,
    from_m: [f64; 3],
    duration_s: f64,
    sample_count: usize,
    cases: &'a [String],
}

/// The motion a map or sweep ran, for its header.
pub struct SweepContext<'a> {
    /// The robot the motions ran on.
    pub params: &'a RobotParams,
    /// The robot the plan was made for, where it was another.
    pub planner: Option<&'a RobotParams>,
    /// The request (its target is the map's cells or the sweep's `--to`).
    pub request: &'a crate::physics::MotionRequest,
    /// The cases' names, the baseline first.
    pub cases: &'a [String],
    /// What each point worked out: [`Detail::Full`] adds the peak actuator power.
    pub detail: Detail,
}

impl<'a> SweepContext<'a> {
    fn motion(&self) -> Motion<'a> {
        Motion {
            parameters: self.params,
            planner_parameters: self.planner,
            from_m: triple(&self.request.from_m),
            duration_s: self.request.duration_s,
            sample_count: self.request.samples,
            cases: self.cases,
        }
    }
}

#[derive(serde::Serialize)]
struct MapDocument<'a> {
    plane: &'static str,
    at_m: f64,
    extent_m: f64,
    resolution: usize,
    #[serde(flatten)]
    motion: Motion<'a>,
    cells: Vec<PointRecord<'a>>,
}

/// The map as one JSON document.
pub fn write_map_json(
    context: &SweepContext,
    map: &ReductionMap,
    out: impl Write,
) -> serde_json::Result<()> {
    let cases = context.cases.len();
    let document = MapDocument {
        plane: map.spec.plane.name(),
        at_m: map.spec.at_m,
        extent_m: map.spec.extent_m,
        resolution: map.spec.resolution,
        motion: context.motion(),
        cells: map
            .cells
            .iter()
            .map(|cell| {
                record(
                    &cell.point,
                    context.detail,
                    cases,
                    Some(&cell.target_m),
                    None,
                )
            })
            .collect(),
    };
    serde_json::to_writer(std::io::BufWriter::new(out), &document)
}

#[derive(serde::Serialize)]
struct SweepDocument<'a> {
    swept: &'a str,
    #[serde(flatten)]
    motion: Motion<'a>,
    to_m: [f64; 3],
    points: Vec<PointRecord<'a>>,
}

/// A 1D sweep as one JSON document; `swept` names the varied quantity with its unit.
pub fn write_sweep_json(
    context: &SweepContext,
    swept: &str,
    values: &[f64],
    points: &[SweepPoint],
    out: impl Write,
) -> serde_json::Result<()> {
    let cases = context.cases.len();
    let document = SweepDocument {
        swept,
        motion: context.motion(),
        to_m: triple(&context.request.to_m),
        points: values
            .iter()
            .zip(points)
            .map(|(value, point)| record(point, context.detail, cases, None, Some(*value)))
            .collect(),
    };
    serde_json::to_writer(std::io::BufWriter::new(out), &document)
}

/// One CSV row per point: the leading columns (`x_m, y_m, z_m` or the swept value), the status,
/// each case's peaks, the reductions; empty fields where a point did not run through.
pub fn write_csv(
    leading: &[&str],
    cases: &[String],
    detail: Detail,
    rows: impl Iterator<Item = (Vec<f64>, SweepPoint)>,
    out: impl Write,
) -> csv::Result<()> {
    let with_actuators = detail == Detail::Full;
    let mut writer = csv::Writer::from_writer(out);
    let mut header: Vec<String> = leading.iter().map(|s| s.to_string()).collect();
    header.push("status".into());
    for case in cases {
        header.push(format!("peak_force_n {case}"));
        header.push(format!("peak_moment_nm {case}"));
    }
    header.push("force_reduction_percent".into());
    header.push("moment_reduction_percent".into());
    if with_actuators {
        header.extend(
            cases
                .iter()
                .map(|case| format!("peak_actuator_power_w {case}")),
        );
        header.push("actuator_power_reduction_percent".into());
    }
    writer.write_record(&header)?;
    let number = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
    for (lead, point) in rows {
        let mut row: Vec<String> = lead.iter().map(|v| v.to_string()).collect();
        row.push(point.status.name().to_string());
        for k in 0..cases.len() {
            let peaks = point.peaks.get(k);
            row.push(number(peaks.map(|p| p.peak_force_n)));
            row.push(number(peaks.map(|p| p.peak_moment_nm)));
        }
        row.push(number(point.force_reduction_percent()));
        row.push(number(point.moment_reduction_percent()));
        if with_actuators {
            let power_w = |k: usize| point.peaks.get(k).and_then(|p| p.peak_actuator_power_w);
            row.extend((0..cases.len()).map(|k| number(power_w(k))));
            row.push(number(point.actuator_power_reduction_percent()));
        }
        writer.write_record(&row)?;
    }
    writer.flush()?;
    Ok(())
}
