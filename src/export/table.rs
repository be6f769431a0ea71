//! Plain-text summary: start and end poses, per-case peaks and the reductions.

use std::fmt::Write as _;

use crate::physics::summary::Figure;
use crate::physics::{CaseSummary, Comparison, Vec3};
use crate::units::{DisplayUnit, fixed, measured};

fn vector(v: &Vec3) -> String {
    format!("({:>10.6}, {:>10.6}, {:>10.6})", v.x, v.y, v.z)
}

/// A reduction to a tenth of a percent; one that rounds to zero carries no sign ("-0.0 %" read
/// as a loss).
fn percent(value: Option<f64>) -> String {
    value.map_or_else(|| "-".to_string(), |p| format!("{} %", fixed(p, 1)))
}

/// A column of figures: its name, its base unit and the figure of a case.
type Column = (&'static str, &'static str, fn(&CaseSummary) -> f64);

/// A column with the unit its cases' figures read in, as the app writes them: "peak|F| [mN]"
/// over a slow motion, whose four decimals of newtons kept two digits.
struct InUnit {
    header: String,
    unit: DisplayUnit,
    figure: fn(&CaseSummary) -> f64,
}

impl InUnit {
    fn cell(&self, summary: &CaseSummary) -> String {
        measured(self.unit.of((self.figure)(summary)))
    }
}

fn in_unit((name, base, figure): Column, summaries: &[&CaseSummary]) -> InUnit {
    let unit = DisplayUnit::for_values(base, summaries.iter().map(|s| figure(s)));
    InUnit {
        header: format!("{name} [{}]", unit.name()),
        unit,
        figure,
    }
}

/// The summary as lines of text, ready to print.
pub fn render(comparison: &Comparison) -> String {
    let mut out = String::new();
    let request = &comparison.request;
    let params = &comparison.params;
    // Writing to a String cannot fail.
    let _ = writeln!(
        out,
        "Orthoglide, {} samples over {} s; M = {:.3} kg, L = {} m, l = {} m",
        request.samples,
        request.duration_s,
        params.total_mass_kg(),
        params.geometry.leg_length_m,
        params.geometry.slider_offset_m
    );
    let (start, end) = comparison
        .cases
        .first()
        .map(|case| (case.start, case.end))
        .unwrap_or_default();
    let _ = writeln!(out, "{:<18} {:<38} end", "", "start");
    for (label, a, b) in [
        ("platform p [m]", start.platform_m, end.platform_m),
        ("actuators rho [m]", start.actuators_m, end.actuators_m),
        ("COM S [m]", start.com_m, end.com_m),
    ] {
        let _ = writeln!(out, "{label:<18} {:<38} {}", vector(&a), vector(&b));
    }
    let _ = writeln!(out);
    loads_block(&mut out, comparison);
    let _ = writeln!(out);
    effort_block(&mut out, comparison);
    out
}

/// A case's reduction of `figure` against case 1 ("-" for case 1 itself).
fn reduction(comparison: &Comparison, index: usize, figure: Figure) -> String {
    percent(
        (index > 0)
            .then(|| comparison.reduction_percent(index, figure))
            .flatten(),
    )
}

/// The shaking loads and the actuators' motion, a row per case.
fn loads_block(out: &mut String, comparison: &Comparison) {
    let summaries: Vec<&CaseSummary> = comparison.cases.iter().map(|c| &c.summary).collect();
    let loads: [Column; 5] = [
        ("peak|F|", "N", |s| s.peak_force_n),
        ("peak|M|", "N m", |s| s.peak_moment_nm),
        ("RMS|F|", "N", |s| s.rms_force_n),
        ("peak rho'", "m/s", |s| s.peak_actuator_speed_mps),
        ("peak rho''", "m/s2", |s| s.peak_actuator_accel_mps2),
    ];
    let loads = loads.map(|column| in_unit(column, &summaries));
    let _ = writeln!(
        out,
        "{:<26} {:>13} {:>15} {:>12} {:>16} {:>19} {:>11} {:>11}",
        "case",
        loads[0].header,
        loads[1].header,
        loads[2].header,
        loads[3].header,
        loads[4].header,
        "F reduced",
        "M reduced"
    );
    for (index, case) in comparison.cases.iter().enumerate() {
        let s = &case.summary;
        let _ = writeln!(
            out,
            "{:<26} {:>13} {:>15} {:>12} {:>16} {:>19} {:>11} {:>11}",
            case.name,
            loads[0].cell(s),
            loads[1].cell(s),
            loads[2].cell(s),
            loads[3].cell(s),
            loads[4].cell(s),
            reduction(comparison, index, Figure::PeakForce),
            reduction(comparison, index, Figure::PeakMoment),
        );
    }
}

/// What the actuators exert, gravity included, a row per case.
fn effort_block(out: &mut String, comparison: &Comparison) {
    let summaries: Vec<&CaseSummary> = comparison.cases.iter().map(|c| &c.summary).collect();
    let g = &comparison.params.environment.gravity_mps2;
    let _ = writeln!(
        out,
        "actuator effort, gravity ({}, {}, {}) m/s2, no friction",
        g[0], g[1], g[2]
    );
    let effort: [Column; 4] = [
        (
            "peak|f| x, y, z",
            "N",
            CaseSummary::max_peak_actuator_force_n,
        ),
        // The largest of the three actuators' RMS forces, as the peak power is the largest power.
        ("max RMS f", "N", CaseSummary::max_rms_actuator_force_n),
        ("peak power", "W", |s| s.peak_actuator_power_w),
        ("work+", "J", |s| s.positive_work_j),
    ];
    let effort = effort.map(|column| in_unit(column, &summaries));
    let _ = writeln!(
        out,
        "{:<26} {:>26} {:>14} {:>15} {:>10} {:>11} {:>11} {:>11}",
        "case",
        effort[0].header,
        effort[1].header,
        effort[2].header,
        effort[3].header,
        "f reduced",
        "P reduced",
        "W reduced"
    );
    // A component left at round-off (1e-17 N beside gravity's 19.08 N on an axis that does
    // not move) is a zero, written as the exact zeros of the other rows are.
    let round_off_n = 1e-9
        * summaries
            .iter()
            .flat_map(|s| s.peak_actuator_force_n)
            .map(f64::abs)
            .fold(0.0, f64::max);
    for (index, case) in comparison.cases.iter().enumerate() {
        let s = &case.summary;
        let forces = s.peak_actuator_force_n.map(|force_n| {
            let force_n = if force_n.abs() <= round_off_n {
                0.0
            } else {
                force_n
            };
            measured(effort[0].unit.of(force_n))
        });
        let _ = writeln!(
            out,
            "{:<26} {:>26} {:>14} {:>15} {:>10} {:>11} {:>11} {:>11}",
            case.name,
            forces.join(", "),
            effort[1].cell(s),
            effort[2].cell(s),
            effort[3].cell(s),
            reduction(comparison, index, Figure::PeakActuatorForce),
            reduction(comparison, index, Figure::PeakActuatorPower),
            reduction(comparison, index, Figure::PositiveWork),
        );
    }
}
