//! Labels kept off each other, off the peak markers and off the other cases' curves.

use super::*;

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
