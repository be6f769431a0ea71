//! Values under a hundredth of their unit, as a slow motion's are, in the unit that reads them.

use egui_kittest::kittest::Queryable;
use orthoglide::physics::{CaseSpec, Comparison, MotionRequest, RobotParams};

use super::harness;

#[test]
fn a_slow_motion_ranks_its_profiles_and_reads_its_force_in_smaller_units() {
    let peaks = |duration_s| {
        let request = MotionRequest {
            duration_s,
            ..MotionRequest::paper()
        };
        let comparison = Comparison::run(&RobotParams::default(), &request, &CaseSpec::PAPER)
            .expect("the paper's motion solves");
        comparison
            .cases
            .iter()
            .map(|case| case.summary.peak_force_n)
            .collect::<Vec<_>>()
    };
    // Over 20 s every acceleration is 400 times smaller than over 1 s.
    let (at_1_s, at_20_s) = (peaks(1.0), peaks(20.0));
    for (fast, slow) in at_1_s.iter().zip(&at_20_s) {
        assert!(
            (slow * 400.0 - fast).abs() < 1e-9 * fast,
            "{slow} against {fast}"
        );
    }
    let mut table = harness("duration=20&tab=ranking");
    table.run_steps(4);
    // The quintic's 1.934 N / 400 = 4.835 mN and the moment's 0.04135 N m / 400 = 103.4 µN m.
    table.get_by_label("peak |F| [mN]");
    table.get_by_label("peak |M| [\u{b5}N m]");
    // The actuators still hold the robot up against gravity: their forces stay in newtons.
    table.get_by_label("peak actuator\nforce [N]");
    for peak_n in &at_20_s {
        table.get_by_label(&orthoglide::units::measured(1000.0 * peak_n));
    }
    // The presentation's readout beside its chart in the chart's unit: the bang-bang COM's
    // force is its peak all along (|s''| is constant), wherever playback has got to.
    let mut presentation = harness("duration=20&present=1");
    presentation.run_steps(4);
    let bang_bang = format!(
        "COM line · bang-bang {} mN",
        orthoglide::units::measured(1000.0 * at_20_s[1])
    );
    presentation.get_by_label(&bang_bang);
}
