//! Where a chart's labels go, each place worked out in the test from the spans, heights and
//! shares it sets up.

use super::*;
use crate::ui::chart_marks::cursor_label_anchor;
use crate::ui::test_curves::force_curve;

mod constant;
mod stacking;

/// A plot of a 1 s motion, with egui_plot's margins on either side, and no cursor.
const ROOM: LabelRoom<'static> = LabelRoom {
    time_s: (-0.1, 1.1),
    cursor: None,
    markers: &[],
    curves: Curves::NONE,
};

/// The cursor at `t_s` with both cases' values at 1.0, its labels 0.2 s wide.
fn cursor_at(t_s: f64) -> LabelRoom<'static> {
    LabelRoom {
        cursor: CursorZone::around(CursorLabels::beside(t_s, 1.0, 0.2, ROOM.time_s), [1.0, 1.0]),
        ..ROOM
    }
}

/// A label 0.2 s wide centred over `time_s`, standing on `value`.
fn centred_label(time_s: f64, value: f64) -> PeakLabel {
    PeakLabel {
        text: "peak".to_string(),
        time_s,
        value,
        anchor: egui::Align2::CENTER_BOTTOM,
        width_s: 0.2,
        over_markers: false,
        lines: 1,
    }
}

#[test]
fn a_label_that_would_run_out_of_the_plot_turns_to_its_other_side() {
    let centred = egui::Align2::CENTER_BOTTOM;
    // 0.4 wide centred at 0.79 would reach 0.99 > 0.95: anchored on its right instead.
    assert_eq!(
        kept_inside(0.79, centred, 0.4, (-0.05, 0.95)),
        egui::Align2::RIGHT_BOTTOM
    );
    assert_eq!(
        kept_inside(0.15, centred, 0.4, (-0.05, 1.05)),
        egui::Align2::LEFT_BOTTOM
    );
    assert_eq!(kept_inside(0.5, centred, 0.4, (0.0, 1.0)), centred);
    // The vertical side stays.
    assert_eq!(
        kept_inside(0.95, egui::Align2::CENTER_TOP, 0.2, (0.0, 1.0)),
        egui::Align2::RIGHT_TOP
    );
}

#[test]
fn a_peak_label_near_the_cursor_moves_to_the_side_its_value_label_leaves_free() {
    let duration = 2.0;
    for cursor in [0.2, 0.7, 1.0, 1.3, 1.8] {
        let labels = CursorLabels::beside(cursor, duration, 0.1, (0.0, duration));
        let cursor_right = cursor_label_anchor(labels, true).x() == egui::Align::Min;
        for offset in [-0.25, -0.1, -0.02, 0.0, 0.02, 0.1, 0.25] {
            let marker = cursor + offset;
            let (x, anchor) = peak_label_place(marker, Some(labels), duration);
            // Left-anchored text runs to the right of x, right-anchored text to its left.
            let label_runs_right = anchor.x() == egui::Align::Min;
            let near = (marker - cursor).abs() < 0.15 * duration;
            // The side the cursor's labels leave free, from the cursor to the plot's edge.
            let free_side = if cursor_right {
                cursor
            } else {
                duration - cursor
            };
            let moved_aside = if cursor_right {
                !label_runs_right && x < cursor && x >= 0.2 * duration
            } else {
                label_runs_right && x > cursor && x <= 0.8 * duration
            };
            if near && !moved_aside {
                // No room for it there: it stays over its marker, for the stacking to lift over
                // the cursor's labels or leave out.
                assert!(free_side < 0.35 * duration, "{cursor} {marker}: {x}");
                assert_eq!(x, marker, "{cursor} {marker}");
                continue;
            }
            if near && cursor_right {
                assert!(
                    !label_runs_right && x < cursor,
                    "{cursor} {marker}: {x} {anchor:?}"
                );
                assert!(x >= 0.2 * duration, "inside the plot");
            } else if near {
                assert!(
                    label_runs_right && x > cursor,
                    "{cursor} {marker}: {x} {anchor:?}"
                );
                assert!(x <= 0.8 * duration, "inside the plot");
            } else {
                assert_eq!(x, marker);
            }
        }
    }
    // Worked by hand: the cursor at 0.2 s of 2 s has its labels on its right, and a peak at
    // 0.18 s could only move left of 0.18 s, under the 0.4 s a label needs there: it stays,
    // left-anchored as near the start. At 1.8 s the labels are on the left, and a peak at
    // 1.78 s could only move right of 1.82 s, past 1.6 s: it stays, right-anchored.
    let at = |cursor: f64| Some(CursorLabels::beside(cursor, duration, 0.1, (0.0, 2.0)));
    assert_eq!(
        peak_label_place(0.18, at(0.2), duration),
        (0.18, egui::Align2::LEFT_BOTTOM)
    );
    assert_eq!(
        peak_label_place(1.78, at(1.8), duration),
        (1.78, egui::Align2::RIGHT_BOTTOM)
    );
    // Far from the cursor, or with none, a label stays over its marker.
    for cursor in [None, Some(1.9)] {
        let cursor = cursor.map(|t_s| CursorLabels::beside(t_s, duration, 0.1, (0.0, 2.0)));
        let place = peak_label_place(1.0, cursor, duration);
        assert_eq!(place, (1.0, egui::Align2::CENTER_BOTTOM));
    }
}

#[test]
fn a_peak_just_before_the_cursor_near_the_end_keeps_its_label_above_the_cursors() {
    // As on a 1080p projector: the quintic's peak of 1.934 N at 0.79 s, the cursor at 0.857 s
    // reading 1.774 N and 1.314 N, its labels 0.1 s wide on its left (the second half), labels
    // 0.13 N tall and lifted 0.05 N off their marker.
    let (duration, height, lift) = (1.0, 0.13, 0.05);
    let cursor_labels = CursorLabels::beside(0.857, duration, 0.1, (-0.05, 1.05));
    assert!(!cursor_labels.right);
    // Right of the cursor a label would start at 0.867 s, under a fifth of the plot from the
    // end: it stays over its marker.
    let (time_s, anchor) = peak_label_place(0.79, Some(cursor_labels), duration);
    assert_eq!((time_s, anchor), (0.79, egui::Align2::CENTER_BOTTOM));
    let label = PeakLabel {
        text: "peak 1.934 N".to_string(),
        time_s,
        value: 1.934 + lift,
        anchor,
        width_s: 0.12,
        over_markers: false,
        lines: 1,
    };
    // It spans 0.73..0.85 s, over the cursor's labels in time (0.757..0.857 s); its bottom at
    // 1.984 N stands above theirs, which reach a height over 1.774 N (1.904 N): it stays.
    // Its own diamond at 1.934 N, 7 points of a 0.005 N point (0.035 N) each way, ends under
    // its bottom; the constant curve has none.
    let markers = [MarkerBox {
        time_s: 0.79,
        value: 1.934,
        half_s: 0.007,
        half_value: 0.035,
    }];
    let room = LabelRoom {
        time_s: (-0.05, 1.05),
        cursor: CursorZone::around(cursor_labels, [1.774, 1.314]),
        markers: &markers,
        curves: Curves::NONE,
    };
    let mut labels = vec![Some(label.clone())];
    stack_labels(&mut labels, height, 3.0, room);
    assert_eq!(labels[0], Some(label));
}

#[test]
fn the_cursors_labels_take_the_side_where_they_fit() {
    let plot = (-0.05, 1.05);
    // Room on both sides: right in the first half, left in the second.
    assert!(CursorLabels::beside(0.3, 1.0, 0.2, plot).right);
    assert!(!CursorLabels::beside(0.7, 1.0, 0.2, plot).right);
    // At the middle of a narrow chart a label 0.56 s wide has 0.55 s to the right and
    // 0.55 s to the left: neither fits, and the right has no less room. It ends at the
    // plot's edge, over the cursor by 0.01 s.
    let squeezed = CursorLabels::beside(0.5, 1.0, 0.56, plot);
    assert!(squeezed.right);
    let (from_s, to_s) = squeezed.span_s();
    assert!((from_s - 0.49).abs() < 1e-12 && (to_s - 1.05).abs() < 1e-12);
    // Just fitting on both sides (0.5 s left and 0.6 s right of 0.45): the half rule.
    assert!(CursorLabels::beside(0.45, 1.0, 0.5, plot).right);
    // At 0.52, 0.55 s wide: 0.53 s to the right does not hold it, 0.57 s to the left does.
    assert!(!CursorLabels::beside(0.52, 1.0, 0.55, plot).right);
    // In the first half but too wide for the right (0.4 s left there): left, where it fits.
    let turned = CursorLabels::beside(0.45, 1.0, 0.7, (-0.3, 0.85));
    assert!(!turned.right);
    assert_eq!(turned.span_s(), (0.45 - 0.7, 0.45));
    // In the second half but too wide for the left: right, from the cursor.
    let turned = CursorLabels::beside(0.6, 1.0, 0.7, (0.0, 1.4));
    assert!(turned.right);
    assert_eq!(turned.span_s().0, 0.6);
}

#[test]
fn labels_near_the_ends_grow_inwards() {
    assert_eq!(label_anchor(0.0, 1.0), egui::Align2::LEFT_BOTTOM);
    assert_eq!(label_anchor(0.5, 1.0), egui::Align2::CENTER_BOTTOM);
    assert_eq!(label_anchor(0.97, 1.0), egui::Align2::RIGHT_BOTTOM);
}
