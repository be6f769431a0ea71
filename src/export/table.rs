//! Plain-text summary: start and end poses, per-case peaks and the reductions.

use std::fmt::Write as _;

use crate::physics::summary::Figure;
use crate::physics::{Comparison, Vec3};

fn vector(v: &Vec3) -> String {
    format!("({:>10.6}, {:>10.6}, {:>10.6})", v.x, v.y, v.z)
}

fn percent(value: Option<f64>) -> String {
    value.map_or_else(|| "-".to_string(), |p| format!("{p:.1} %"))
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
    let _ = writeln!(
        out,
        "{:<26} {:>12} {:>14} {:>11} {:>15} {:>18} {:>11} {:>11}",
        "case",
        "peak|F| [N]",
        "peak|M| [N m]",
        "RMS|F| [N]",
        "peak rho' [m/s]",
        "peak rho'' [m/s2]",
        "F reduced",
        "M reduced"
    );
    let reduction = |index: usize, figure| {
        percent(
            (index > 0)
                .then(|| comparison.reduction_percent(index, figure))
                .flatten(),
        )
    };
    for (index, case) in comparison.cases.iter().enumerate() {
        let s = &case.summary;
        let _ = writeln!(
            out,
            "{:<26} {:>12.4} {:>14.5} {:>11.4} {:>15.4} {:>18.4} {:>11} {:>11}",
            case.name,
            s.peak_force_n,
            s.peak_moment_nm,
            s.rms_force_n,
            s.peak_actuator_speed_mps,
            s.peak_actuator_accel_mps2,
            reduction(index, Figure::PeakForce),
            reduction(index, Figure::PeakMoment),
        );
    }
    let g = &params.environment.gravity_mps2;
    let _ = writeln!(out);
    let _ = writeln!(
        out,
        "actuator effort, gravity ({}, {}, {}) m/s2, no friction",
        g[0], g[1], g[2]
    );
    let _ = writeln!(
        out,
        "{:<26} {:>26} {:>12} {:>15} {:>10} {:>11} {:>11} {:>11}",
        "case",
        "peak|f| x, y, z [N]",
        "RMS f [N]",
        "peak power [W]",
        "work+ [J]",
        "f reduced",
        "P reduced",
        "W reduced"
    );
    for (index, case) in comparison.cases.iter().enumerate() {
        let s = &case.summary;
        let [fx, fy, fz] = s.peak_actuator_force_n;
        let _ = writeln!(
            out,
            "{:<26} {:>26} {:>12.4} {:>15.4} {:>10.4} {:>11} {:>11} {:>11}",
            case.name,
            format!("{fx:.3}, {fy:.3}, {fz:.3}"),
            s.max_rms_actuator_force_n(),
            s.peak_actuator_power_w,
            s.positive_work_j,
            reduction(index, Figure::PeakActuatorForce),
            reduction(index, Figure::PeakActuatorPower),
            reduction(index, Figure::PositiveWork),
        );
    }
    out
}
