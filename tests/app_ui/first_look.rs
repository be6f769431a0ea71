//! The first-look hint outside a phone: beside the robot, not over it.

use egui_kittest::kittest::Queryable;
use orthoglide::app::SummarySink;

use super::{rect, sized_harness, summary};

#[test]
fn a_laptops_hint_leaves_the_robots_upright_slider_in_sight() {
    // The default camera stands the z slider over the robot's middle; at 420 pt wide on a
    // 1024 px laptop the hint reached past it, and the robot looked two-legged.
    for size in [
        (880.0, 700.0),
        (1024.0, 768.0),
        (1280.0, 800.0),
        (1400.0, 900.0),
    ] {
        let sink = SummarySink::default();
        let mut harness = sized_harness("", size, Some(sink.clone()));
        harness.run_steps(6);
        let hint = harness.get_by_label_contains("Drag the red").rect();
        let [robot_x, _, robot_w, _] = rect(&summary(&sink)["robot_px"]);
        let robot_middle = robot_x + 0.5 * robot_w;
        assert!(
            f64::from(hint.right()) < robot_middle - 20.0,
            "at {size:?} the hint ends at {:.0} px, the robot's middle is at {robot_middle:.0} px",
            hint.right()
        );
    }
}
