//! Tests of the drawn charts: what they paint, measured on egui's shapes.

use egui::{Rect, vec2};

use super::{Chart, ChartKind, case_series};

/// The plot's frame, and every text egui paints whose middle lies in it (the labels, their
/// halo copies and the curves' letters; the ticks and the axes' titles lie outside), for the
/// paper's comparison charted `width_pt` wide with the cursor at `cursor_s`.
fn words_in_the_plot(kind: ChartKind, width_pt: f32, cursor_s: f64) -> (Rect, Vec<(String, Rect)>) {
    let comparison = crate::physics::Comparison::run(
        &crate::physics::RobotParams::default(),
        &crate::physics::MotionRequest::paper(),
        &crate::physics::CaseSpec::PAPER,
    )
    .expect("the paper's motion solves");
    let cases = case_series(&comparison);
    let mut frame = Rect::NOTHING;
    let words = crate::ui::test_paint::painted_words(vec2(width_pt, 400.0), 3, |ui| {
        let axis = Chart::new(kind)
            .without_legend()
            .cursor(cursor_s)
            .height(190.0)
            .show(ui, &cases)
            .time_axis;
        let half_height = 0.5 * axis.plot_height;
        frame = Rect::from_x_y_ranges(
            axis.left_x..=axis.right_x,
            axis.middle_y - half_height..=axis.middle_y + half_height,
        );
    });
    let words = words
        .into_iter()
        .filter(|word| word.upright && frame.contains(word.rect.center()))
        .map(|word| (word.text, word.rect))
        .collect();
    (frame, words)
}

#[test]
fn the_cursor_and_peak_labels_stay_inside_the_plot_halo_and_all() {
    // A laptop's three charts in a row, a phone's one, a wide window's; the cursor where its
    // labels go right, in the middle where the bang-bang moment's jump puts "peak" on them, and
    // where they go left.
    for kind in [ChartKind::ForceMagnitude, ChartKind::MomentMagnitude] {
        for width_pt in [200.0, 215.0, 230.0, 290.0, 380.0] {
            for cursor_s in [0.1, 0.5, 0.9] {
                let (frame, words) = words_in_the_plot(kind, width_pt, cursor_s);
                assert!(
                    words.iter().any(|(text, _)| text.contains("peak")),
                    "{kind:?} {width_pt} pt at {cursor_s} s: no peak label in {words:?}"
                );
                for (text, rect) in &words {
                    assert!(
                        frame.expand(0.25).contains_rect(*rect),
                        "{kind:?} {width_pt} pt at {cursor_s} s: {text:?} at {rect:?} leaves {frame:?}"
                    );
                }
            }
        }
    }
}
