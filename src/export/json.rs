//! JSON writer: summary figures per case plus the samples as columns of vectors.

use std::io::Write;

use serde::ser::{Serialize, SerializeStruct, Serializer};

use super::triple;
use crate::physics::sampling::{Detail, for_each_sample};
use crate::physics::summary::Figure;
use crate::physics::{CaseResult, CaseSpec, Comparison, MotionRequest, RobotParams, Sample, Vec3};

#[derive(serde::Serialize)]
struct Document<'a> {
    parameters: &'a RobotParams,
    from_m: [f64; 3],
    to_m: [f64; 3],
    duration_s: f64,
    sample_count: usize,
    cases: Vec<CaseDocument<'a>>,
    /// The second case against the first (the paper's comparison); null with one case.
    force_reduction_percent: Option<f64>,
    moment_reduction_percent: Option<f64>,
}

#[derive(serde::Serialize)]
struct Endpoint {
    platform_m: [f64; 3],
    actuators_m: [f64; 3],
    com_m: [f64; 3],
}

impl Endpoint {
    fn of(sample: &Sample) -> Self {
        Self {
            platform_m: triple(&sample.platform_m),
            actuators_m: triple(&sample.actuators_m),
            com_m: triple(&sample.com_m),
        }
    }
}

#[derive(serde::Serialize)]
struct CaseDocument<'a> {
    name: String,
    peak_force_n: f64,
    peak_force_time_s: f64,
    peak_moment_nm: f64,
    peak_moment_time_s: f64,
    rms_force_n: f64,
    peak_actuator_speed_mps: f64,
    peak_actuator_accel_mps2: f64,
    max_solver_residual_m: f64,
    peak_actuator_force_n: [f64; 3],
    rms_actuator_force_n: [f64; 3],
    peak_actuator_power_w: f64,
    positive_work_j: f64,
    max_com_deviation_m: f64,
    force_reduction_percent: Option<f64>,
    moment_reduction_percent: Option<f64>,
    /// Of the most loaded actuator's peak force.
    actuator_force_reduction_percent: Option<f64>,
    /// Of the most loaded actuator's RMS force.
    rms_actuator_force_reduction_percent: Option<f64>,
    actuator_power_reduction_percent: Option<f64>,
    positive_work_reduction_percent: Option<f64>,
    start: Endpoint,
    end: Endpoint,
    samples: Columns<'a>,
}

/// Where a case's samples come from: kept in memory, or sampled again for each column, so that
/// a two-million-sample document needs the memory of one sample (at twelve times the solving,
/// which is still cheaper than formatting the numbers).
#[derive(Clone, Copy)]
enum Samples<'a> {
    Stored(&'a [Sample]),
    Replayed {
        robot: &'a RobotParams,
        planner: &'a RobotParams,
        request: &'a MotionRequest,
        spec: &'a CaseSpec,
    },
}

/// The samples, one array per quantity, so a reader can plot a column without reshaping.
struct Columns<'a>(Samples<'a>);

struct Column<'a, F>(Samples<'a>, F);

impl<T: Serialize, F: Fn(&Sample) -> T> Serialize for Column<'_, F> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self.0 {
            Samples::Stored(samples) => serializer.collect_seq(samples.iter().map(&self.1)),
            Samples::Replayed {
                robot,
                planner,
                request,
                spec,
            } => {
                use serde::ser::{Error, SerializeSeq};
                let mut seq = serializer.serialize_seq(Some(request.samples))?;
                let mut failed = None;
                for_each_sample(robot, planner, request, spec, Detail::Full, |sample| {
                    if failed.is_none() {
                        failed = seq.serialize_element(&(self.1)(sample)).err();
                    }
                })
                .map_err(S::Error::custom)?;
                if let Some(err) = failed {
                    return Err(err);
                }
                seq.end()
            }
        }
    }
}

/// Which vector of a sample a column holds.
type VectorOf = fn(&Sample) -> &Vec3;

/// The vector columns, in the order a reader sees them.
const VECTOR_COLUMNS: [(&str, VectorOf); 10] = [
    ("platform_m", |x| &x.platform_m),
    ("actuators_m", |x| &x.actuators_m),
    ("actuator_speeds_mps", |x| &x.actuator_speed_mps),
    ("actuator_accels_mps2", |x| &x.actuator_accel_mps2),
    ("com_m", |x| &x.com_m),
    ("com_accel_mps2", |x| &x.com_accel_mps2),
    ("force_n", |x| &x.force_n),
    ("moment_nm", |x| &x.moment_nm),
    ("actuator_forces_n", |x| &x.actuator_forces_n),
    ("actuator_powers_w", |x| &x.actuator_powers_w),
];

impl Serialize for Columns<'_> {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        let s = self.0;
        let mut doc = serializer.serialize_struct("samples", VECTOR_COLUMNS.len() + 2)?;
        doc.serialize_field("t_s", &Column(s, |x: &Sample| x.t_s))?;
        for (name, column) in VECTOR_COLUMNS {
            doc.serialize_field(name, &Column(s, |x: &Sample| triple(column(x))))?;
        }
        doc.serialize_field(
            "solver_residual_m",
            &Column(s, |x: &Sample| x.solver_residual_m),
        )?;
        doc.end()
    }
}

fn case_document<'a>(
    comparison: &Comparison,
    index: usize,
    case: &'a CaseResult,
    samples: Samples<'a>,
) -> CaseDocument<'a> {
    let summary = &case.summary;
    let reduction = |figure| comparison.reduction_percent(index, figure);
    CaseDocument {
        name: case.name.clone(),
        peak_force_n: summary.peak_force_n,
        peak_force_time_s: summary.peak_force_time_s,
        peak_moment_nm: summary.peak_moment_nm,
        peak_moment_time_s: summary.peak_moment_time_s,
        rms_force_n: summary.rms_force_n,
        peak_actuator_speed_mps: summary.peak_actuator_speed_mps,
        peak_actuator_accel_mps2: summary.peak_actuator_accel_mps2,
        max_solver_residual_m: summary.max_solver_residual_m,
        peak_actuator_force_n: summary.peak_actuator_force_n,
        rms_actuator_force_n: summary.rms_actuator_force_n,
        peak_actuator_power_w: summary.peak_actuator_power_w,
        positive_work_j: summary.positive_work_j,
        max_com_deviation_m: summary.max_com_deviation_m,
        force_reduction_percent: reduction(Figure::PeakForce),
        moment_reduction_percent: reduction(Figure::PeakMoment),
        actuator_force_reduction_percent: reduction(Figure::PeakActuatorForce),
        rms_actuator_force_reduction_percent: reduction(Figure::RmsActuatorForce),
        actuator_power_reduction_percent: reduction(Figure::PeakActuatorPower),
        positive_work_reduction_percent: reduction(Figure::PositiveWork),
        start: Endpoint::of(&case.start),
        end: Endpoint::of(&case.end),
        samples: Columns(samples),
    }
}

/// Writes the comparison: parameters, per-case figures and every sample.
pub fn write(comparison: &Comparison, out: impl Write) -> serde_json::Result<()> {
    write_with(comparison, |case| Samples::Stored(&case.samples), out)
}

/// The same document as [`write`] for a comparison whose samples were not kept
/// ([`crate::physics::Keep::Summary`]): each column samples its case again, planned with
/// `planner` and run on the comparison's robot, so nothing but one sample is held.
pub fn write_replayed(
    comparison: &Comparison,
    planner: &RobotParams,
    out: impl Write,
) -> serde_json::Result<()> {
    write_with(
        comparison,
        |case| Samples::Replayed {
            robot: &comparison.params,
            planner,
            request: &comparison.request,
            spec: &case.spec,
        },
        out,
    )
}

fn write_with<'a>(
    comparison: &'a Comparison,
    samples_of: impl Fn(&'a CaseResult) -> Samples<'a>,
    out: impl Write,
) -> serde_json::Result<()> {
    let document = Document {
        parameters: &comparison.params,
        from_m: triple(&comparison.request.from_m),
        to_m: triple(&comparison.request.to_m),
        duration_s: comparison.request.duration_s,
        sample_count: comparison.request.samples,
        cases: comparison
            .cases
            .iter()
            .enumerate()
            .map(|(index, case)| case_document(comparison, index, case, samples_of(case)))
            .collect(),
        force_reduction_percent: comparison.force_reduction_percent(1),
        moment_reduction_percent: comparison.moment_reduction_percent(1),
    };
    // serde_json writes punctuation a byte at a time: buffer here, monomorphised, so that a
    // `dyn Write` underneath sees large writes only.
    let mut buffered = std::io::BufWriter::with_capacity(1 << 16, out);
    serde_json::to_writer(&mut buffered, &document)?;
    buffered.flush().map_err(serde_json::Error::io)
}
