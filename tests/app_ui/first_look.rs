//! The first-look hint outside a phone: beside the robot, not over it.

use egui_kittest::kittest::Queryable;
use orthoglide::app::SummarySink;

use super::{painted, rect, sized_harness, summary};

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

#[test]
fn the_views_labels_stand_clear_of_the_hint_and_the_axes() {
    // On the Map tab at 1280 x 800 the view is short, and "workspace" stood at the hint's right
    // edge, cut to "kspace": it was placed before the hint was drawn over it.
    let sink = SummarySink::default();
    let mut harness = sized_harness("tab=map", (1280.0, 800.0), Some(sink.clone()));
    harness.run_steps(6);
    let text = harness.get_by_label_contains("Drag the red").rect();
    let button = harness.get_by_label("Got it").rect();
    // The popup's frame reaches a little past its words and its button.
    let hint = text.union(button).expand(4.0);
    let [x, y, w, h] = rect(&summary(&sink)["viewport_px"]);
    let view = egui::Rect::from_min_size(
        egui::pos2(x as f32, y as f32),
        egui::vec2(w as f32, h as f32),
    );
    // The axes gizmo: its letters in the view's top right corner, within 130 pt of its edges
    // (the handles have their own "+x", "+y", "+z" by the robot), and the square they span.
    let top_right = egui::Rect::from_min_max(
        egui::pos2(view.right() - 130.0, view.top()),
        egui::pos2(view.right(), view.top() + 130.0),
    );
    let letters: Vec<egui::Rect> = ["+x", "+y", "+z"]
        .iter()
        .flat_map(|letter| painted(&harness, letter))
        .filter(|spot| top_right.contains_rect(*spot))
        .collect();
    assert!(letters.len() >= 3, "the axes are drawn: {letters:?}");
    let axes_corner = letters
        .iter()
        .fold(letters[0], |square, letter| square.union(*letter));
    // Drawn at all (five times: four times in a halo, once in its colour).
    assert!(
        !painted(&harness, "workspace").is_empty(),
        "the workspace is named"
    );
    for label in ["workspace", "start", "end", "COM"] {
        for spot in painted(&harness, label) {
            assert!(
                view.contains_rect(spot),
                "{label} at {spot:?} lies in the view"
            );
            assert!(
                !spot.intersects(hint),
                "{label} at {spot:?} under the hint {hint:?}"
            );
            assert!(
                !spot.intersects(axes_corner),
                "{label} at {spot:?} on the axes"
            );
        }
    }
}
