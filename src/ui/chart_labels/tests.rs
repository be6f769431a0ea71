//! Where a chart's labels go, each place worked out in the test from the spans, heights and
//! shares it sets up.

use super::*;
use crate::ui::chart_marks::cursor_label_anchor;
use crate::ui::test_curves::force_curve;

/// A constant curve at `value` with labels 0.143 N tall and curves of no width, over the x axis.
fn constant_curve(value: f64) -> ConstantCurve {
    ConstantCurve {
        value,
        height: 0.143,
        floor: 0.0,
        curve_half_width: 0.0,
        stroke_s: 0.0,
    }
}

/// A label as wide on two lines as on one: two lines then never pay.
fn one_width(width_s: f64) -> LabelWidths {
    LabelWidths {
        one_line_s: width_s,
        two_lines_s: width_s,
    }
}

#[test]
fn a_constant_curves_label_goes_where_no_other_curve_crosses_it() {
    // The other case's |F| humps as the quintic's does (1.86 N at t = 0.25 and 0.75), so it
    // crosses the band above a constant 1.314 N near the start and the end, not mid-way.
    let other = force_curve(|t_s| 1.86 * (2.0 * std::f64::consts::PI * t_s).sin().abs());
    // A constant 1.314 N, labels 0.143 N tall: the band above is 1.314..1.6 N, below
    // 1.028..1.314 N.
    let kind = ChartKind::ForceMagnitude;
    // The cursor's labels as wide as this one, as in the reasoning below.
    let place = |others: &[&[Sample]], width_s, cursor_s: Option<f64>| {
        let cursor = cursor_s.map(|t_s| CursorLabels::beside(t_s, 1.0, width_s, (-0.1, 1.1)));
        let place = constant_label_place(
            kind,
            others,
            constant_curve(1.314),
            one_width(width_s),
            cursor,
            1.0,
        );
        assert_eq!(place.lines, 1);
        (place.time_s, place.side)
    };
    assert_eq!(place(&[&other], 0.2, None), (0.5, Side::Above));
    // Alone, it keeps its place near the start; with the cursor there, it moves on.
    assert_eq!(place(&[], 0.2, None), (0.03, Side::Above));
    assert_eq!(place(&[], 0.2, Some(0.05)), (0.97, Side::Above));
    // A label 0.3 s wide near the start (0.03..0.33) would reach the cursor's value labels
    // (0.3..0.6 with the cursor at 0.3 s), though its place is 0.27 s from the cursor.
    assert_eq!(place(&[], 0.3, Some(0.3)), (0.97, Side::Above));
    // Another curve at 1.5 N all along crosses every place above and none below.
    let level = force_curve(|_| 1.5);
    assert_eq!(place(&[&level], 0.2, None), (0.03, Side::Below));
    // Unless below would reach the x axis: a constant 0.2 N keeps its label above.
    let low = constant_label_place(
        kind,
        &[&level],
        constant_curve(0.2),
        one_width(0.2),
        None,
        1.0,
    );
    assert_eq!(low.side, Side::Above);
}

#[test]
fn a_constant_curves_label_finds_the_one_clear_stretch_between_the_usual_places() {
    // Another curve swings through a constant 1.0 N ten times a second, except from 0.395 to
    // 0.665 s, where it drops to 0.2 N: the only stretch where a label 0.22 s wide is clear.
    // With the cursor's labels over 0.15..0.395 s, the middle's usual place (0.39..0.61)
    // reaches them, and the places a quarter either side are crossed.
    let swinging = |t_s: f64| {
        if (0.395..0.665).contains(&t_s) {
            0.2
        } else {
            1.0 + 0.5 * (20.0 * std::f64::consts::PI * t_s).sin()
        }
    };
    let other = force_curve(swinging);
    let cursor = CursorLabels::beside(0.15, 1.0, 0.245, (-0.1, 1.1));
    assert!(cursor.right);
    let width_s = 0.22;
    let place = constant_label_place(
        ChartKind::ForceMagnitude,
        &[&other],
        constant_curve(1.0),
        one_width(width_s),
        Some(cursor),
        1.0,
    );
    let (from_s, to_s) = place.span_s(width_s);
    let band = match place.side {
        Side::Above => 1.0..=1.0 + 2.0 * 0.143,
        Side::Below => 1.0 - 2.0 * 0.143..=1.0,
    };
    // The swinging curve, evaluated on a grid a hundred times finer than its samples, stays out
    // of the label's band over its span; the span is off the cursor's labels and in the plot.
    for k in 0..=1000 {
        let t_s = from_s + (to_s - from_s) * f64::from(k) / 1000.0;
        assert!(!band.contains(&swinging(t_s)), "{place:?} crossed at {t_s}");
    }
    assert!(from_s >= cursor.span_s().1 && to_s <= 1.0, "{place:?}");
}

#[test]
fn a_constant_curves_label_with_no_room_on_one_line_takes_two_where_they_are_clear() {
    // The humps of 1.86 N cross a constant 1.314 N at t = 0.125, 0.375, 0.625 and 0.875
    // (sin(2 pi t) = 0.706), and lie in the band below (1.028..1.314 N) or above (1.314..1.6 N)
    // at least every 0.25 s: a label 0.3 s wide on one line finds no clear place. On two lines,
    // 0.15 s wide, it fits between the humps, above the curve, where the humps stay under
    // 1.314 N for 0.375..0.625 s.
    let hump = |t_s: f64| 1.86 * (2.0 * std::f64::consts::PI * t_s).sin().abs();
    let other = force_curve(hump);
    let widths = LabelWidths {
        one_line_s: 0.3,
        two_lines_s: 0.15,
    };
    let place = constant_label_place(
        ChartKind::ForceMagnitude,
        &[&other],
        constant_curve(1.314),
        widths,
        None,
        1.0,
    );
    assert_eq!(place.lines, 2, "{place:?}");
    let (from_s, to_s) = place.span_s(widths.two_lines_s);
    // Two lines and the lift: three label heights from the curve.
    let band = match place.side {
        Side::Above => 1.314..=1.314 + 3.0 * 0.143,
        Side::Below => 1.314 - 3.0 * 0.143..=1.314,
    };
    for k in 0..=1000 {
        let t_s = from_s + (to_s - from_s) * f64::from(k) / 1000.0;
        assert!(!band.contains(&hump(t_s)), "{place:?} crossed at {t_s}");
    }
}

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
fn a_label_on_two_lines_is_kept_off_what_its_second_line_would_cover() {
    let height = 0.1;
    // A first label over 1.0..1.1 N, and a constant's label on two lines below it at 0.85 N,
    // over the same times: one line (0.85..0.95) would be clear, two (0.85..1.05) reach it.
    let one_line = centred_label(0.5, 0.85);
    let mut labels = vec![Some(centred_label(0.5, 1.0)), Some(one_line.clone())];
    stack_labels(&mut labels, height, 3.0, ROOM);
    assert_eq!(labels[1].as_ref(), Some(&one_line));
    let two_lines = PeakLabel {
        lines: 2,
        ..one_line
    };
    let mut labels = vec![Some(centred_label(0.5, 1.0)), Some(two_lines)];
    stack_labels(&mut labels, height, 3.0, ROOM);
    let moved = labels[1].clone().expect("kept");
    // Beside its place, anchored on its right (0.3..0.5) or its left (0.5..0.7), it still
    // shares times with the first (0.4..0.6): it is lifted onto the first's top, 1.1 N.
    assert_eq!(moved.anchor, egui::Align2::CENTER_BOTTOM);
    assert!((moved.value - 1.1).abs() < 1e-12, "{moved:?}");
    // And hung below its point, a two-line label's lower edge is two heights down.
    let hung = PeakLabel {
        anchor: egui::Align2::CENTER_TOP,
        ..moved
    };
    assert!((hung.top(height) - hung.value).abs() < 1e-12);
    assert!((hung.bottom(height) - (hung.value - 0.2)).abs() < 1e-12);
}

#[test]
fn a_label_that_would_cover_an_earlier_cases_is_lifted_above_it() {
    let label = |time_s: f64, value: f64| Some(centred_label(time_s, value));
    let height = 0.1;
    // As in the presentation snapshot: peaks of 1.533 N at 0.17 s and 1.240 N at 0.06 s
    // (0.11 s apart, closer than a label's width) and far enough down to overlap.
    let mut labels = vec![label(0.17, 1.55), label(0.06, 1.50), label(0.8, 1.5)];
    stack_labels(&mut labels, height, 3.0, ROOM);
    let values: Vec<f64> = labels.iter().flatten().map(|l| l.value).collect();
    assert_eq!(values[0], 1.55, "the first case's label stays");
    assert!(
        (values[1] - 1.65).abs() < 1e-12,
        "lifted above it: {}",
        values[1]
    );
    assert_eq!(values[2], 1.5, "a label elsewhere in time stays");
    // Beside before above: a label centred at 0.62 (0.52..0.72) covers one centred at 0.5
    // (0.4..0.6); anchored on its left it spans 0.62..0.82, clear of it, at its height.
    let mut labels = vec![label(0.5, 1.0), label(0.62, 1.0)];
    stack_labels(&mut labels, height, 3.0, ROOM);
    let moved = labels[1].clone().expect("kept");
    assert_eq!(
        (moved.anchor, moved.value, moved.time_s),
        (egui::Align2::LEFT_BOTTOM, 1.0, 0.62)
    );
    // Not where that leaves the plot: ending at 0.8 s it would cut 0.62..0.82 (and on its
    // right, 0.42..0.62, it covers the first), so it goes a height above instead.
    let mut labels = vec![label(0.5, 1.0), label(0.62, 1.0)];
    stack_labels(
        &mut labels,
        height,
        3.0,
        LabelRoom {
            time_s: (0.0, 0.8),
            ..ROOM
        },
    );
    let lifted = labels[1].clone().expect("kept");
    assert_eq!(lifted.anchor, egui::Align2::CENTER_BOTTOM);
    assert!((lifted.value - 1.1).abs() < 1e-12, "{}", lifted.value);
    // Nor into the cursor's value labels: with the cursor at 0.8 s (second half, so they
    // extend left of it over 0.6..0.8, from 0.9 to 1.1), 0.62..0.82 is taken and it goes a
    // height above the first label, to 1.1, clear of them.
    let mut labels = vec![label(0.5, 1.0), label(0.62, 1.0)];
    stack_labels(&mut labels, height, 3.0, cursor_at(0.8));
    let lifted = labels[1].clone().expect("kept");
    assert_eq!(lifted.anchor, egui::Align2::CENTER_BOTTOM);
    assert!((lifted.value - 1.1).abs() < 1e-12, "{}", lifted.value);
    // With it at 0.2 s instead (labels over 0.2..0.4), the left-anchored place is free.
    let mut labels = vec![label(0.5, 1.0), label(0.62, 1.0)];
    stack_labels(&mut labels, height, 3.0, cursor_at(0.2));
    assert_eq!(
        labels[1].as_ref().map(|l| l.anchor),
        Some(egui::Align2::LEFT_BOTTOM)
    );
    // A label alone that the cursor's labels would cover moves too: centred at 0.3 (0.2..0.4)
    // with the cursor at 0.25 (its labels over 0.25..0.45), it goes on its marker's left,
    // 0.1..0.3, still crossing them; on its right, 0.3..0.5, too; so above them, to 1.1.
    let mut labels = vec![label(0.3, 1.0)];
    stack_labels(&mut labels, height, 3.0, cursor_at(0.25));
    let moved = labels[0].clone().expect("kept");
    assert!((moved.value - 1.1).abs() < 1e-12, "{moved:?}");
    // And under a plot top at 1.15 there is no room above them: left out.
    let mut labels = vec![label(0.3, 1.0)];
    stack_labels(&mut labels, height, 1.15, cursor_at(0.25));
    assert_eq!(labels[0], None);
    // Three at one place stack up; a missing label is skipped.
    let mut labels = vec![label(0.5, 1.0), None, label(0.5, 1.0), label(0.52, 1.05)];
    stack_labels(&mut labels, height, 3.0, ROOM);
    let values: Vec<f64> = labels.iter().flatten().map(|l| l.value).collect();
    assert!(
        (values[1] - 1.1).abs() < 1e-12 && (values[2] - 1.2).abs() < 1e-12,
        "{values:?}"
    );
    // Rounding: 2.291 + 0.186 lies a hair under 0.186 above 2.291; the lift ends there.
    let mut labels = vec![label(0.5, 2.291), label(0.5, 2.291)];
    stack_labels(&mut labels, 0.186, 10.0, ROOM);
    assert_eq!(labels[1].as_ref().map(|l| l.value), Some(2.291 + 0.186));
    // Without room under the plot's top (and none beside), the label is left out rather than
    // cut or drawn half under the other.
    let mut labels = vec![label(0.17, 1.55), label(0.06, 1.50)];
    stack_labels(&mut labels, height, 1.7, ROOM);
    assert_eq!(labels[1], None);
    assert_eq!(labels[0].as_ref().map(|l| l.value), Some(1.55));
    // A constant label hung below its curve at 1.35 covers 1.25..1.35: a peak label standing
    // on 1.3 overlaps it and goes a height above its lower edge, to 1.35.
    let hung = label(0.5, 1.35).map(|l| PeakLabel {
        anchor: egui::Align2::CENTER_TOP,
        ..l
    });
    let mut labels = vec![hung, label(0.55, 1.3)];
    stack_labels(&mut labels, height, 3.0, ROOM);
    let lifted = labels[1].as_ref().map_or(0.0, |l| l.value);
    assert!((lifted - 1.35).abs() < 1e-12, "{lifted}");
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
fn a_label_keeps_off_the_peak_markers() {
    let label = centred_label;
    let marker = |time_s: f64, value: f64| MarkerBox {
        time_s,
        value,
        half_s: 0.01,
        half_value: 0.01,
    };
    let height = 0.1;
    let room = |markers| LabelRoom { markers, ..ROOM };
    // Centred at 0.5 s on 1.0 it covers 0.4..0.6 s and 1.0..1.1: a marker at (0.55, 1.05) is
    // under it. On its marker's left, 0.3..0.5 s, it ends before the marker's 0.54 s.
    let markers = [marker(0.55, 1.05)];
    let mut labels = vec![Some(label(0.5, 1.0))];
    stack_labels(&mut labels, height, 3.0, room(&markers));
    let moved = labels[0].clone().expect("kept");
    assert_eq!(
        (moved.anchor, moved.value),
        (egui::Align2::RIGHT_BOTTOM, 1.0)
    );
    // With markers on both sides and under its middle, it goes up to the top of the highest it
    // covers: the marker at 1.05 reaches 1.06.
    let markers = [marker(0.35, 1.02), marker(0.5, 1.05), marker(0.65, 1.0)];
    let mut labels = vec![Some(label(0.5, 1.0))];
    stack_labels(&mut labels, height, 3.0, room(&markers));
    let lifted = labels[0].clone().expect("kept");
    assert_eq!(lifted.anchor, egui::Align2::CENTER_BOTTOM);
    assert!((lifted.value - 1.06).abs() < 1e-12, "{}", lifted.value);
    // Where no place clears them (lifted to 1.06 it would reach 1.16, over a top at 1.12), it
    // stays where it stood, drawn over the markers, rather than be left out.
    let mut labels = vec![Some(label(0.5, 1.0))];
    stack_labels(&mut labels, height, 1.12, room(&markers));
    let kept = labels[0].clone().expect("kept");
    assert!(kept.over_markers());
    assert_eq!(
        PeakLabel {
            over_markers: false,
            lines: 1,
            ..kept
        },
        label(0.5, 1.0)
    );
    // A marker just under its bottom edge, or just past its end, is clear of it.
    let markers = [marker(0.5, 0.985), marker(0.615, 1.05)];
    let mut labels = vec![Some(label(0.5, 1.0))];
    stack_labels(&mut labels, height, 3.0, room(&markers));
    assert_eq!(labels[0], Some(label(0.5, 1.0)));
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

#[test]
fn a_peak_label_steps_off_the_other_cases_curve_where_a_place_beside_its_marker_is_clear() {
    let height = 0.1;
    // Case 0's |F| runs at 1.05 N until 0.5 s and at 0.2 N after: through the middle of case
    // 1's label centred at 0.5 s (0.4..0.6 s, 1.0..1.1 N) for its first 0.1 s, on the
    // marker's left for the whole label, and clear of it on the right but for the drop.
    let other = force_curve(|t_s| if t_s < 0.5 { 1.05 } else { 0.2 });
    let own = force_curve(|_| 0.5);
    let samples: [&[Sample]; 2] = [&other, &own];
    let curves = Curves {
        kind: ChartKind::ForceMagnitude,
        samples: &samples,
        half_width: 0.0,
        stroke_s: 0.0,
    };
    let room = LabelRoom { curves, ..ROOM };
    let mut labels = vec![None, Some(centred_label(0.5, 1.0))];
    stack_labels(&mut labels, height, 3.0, room);
    let placed = labels[1].clone().expect("kept");
    assert_eq!(placed.anchor, egui::Align2::LEFT_BOTTOM, "{placed:?}");
    assert_eq!(placed.value, 1.0);
    // Its own curve does not count: the same label as case 0's stays centred over a curve of
    // its own running through it.
    let mut labels = vec![Some(centred_label(0.5, 1.0)), None];
    stack_labels(&mut labels, height, 3.0, room);
    assert_eq!(labels[0], Some(centred_label(0.5, 1.0)));
    // Without the curves, where it stands.
    let mut labels = vec![None, Some(centred_label(0.5, 1.0))];
    stack_labels(&mut labels, height, 3.0, ROOM);
    assert_eq!(labels[1], Some(centred_label(0.5, 1.0)));
}

#[test]
fn a_peak_label_that_every_place_crosses_takes_the_least_crossed() {
    let height = 0.1;
    // A level curve at 1.05 N crosses the label wherever it stands beside its marker; lifted
    // over the cursor's labels (whose values reach 1.0) it clears it.
    let other = force_curve(|_| 1.05);
    let samples: [&[Sample]; 2] = [&other, &other];
    let room = LabelRoom {
        curves: Curves {
            kind: ChartKind::ForceMagnitude,
            samples: &samples,
            half_width: 0.0,
            stroke_s: 0.0,
        },
        ..cursor_at(0.2)
    };
    let mut labels = vec![None, Some(centred_label(0.8, 1.0))];
    stack_labels(&mut labels, height, 3.0, room);
    let placed = labels[1].clone().expect("kept");
    assert!(placed.bottom(height) > 1.05, "{placed:?}");
}
