//! The cursor's labels placed against curves of closed form: each result is checked by
//! evaluating the curves themselves over the label's rectangle, not by the placing's own
//! crossing count.

use super::*;
use crate::ui::test_curves::force_curve;

const KIND: ChartKind = ChartKind::ForceMagnitude;

/// A plot from 0 to 1 s and from 0 to 5 N, with labels 0.1 N tall.
const ROOM: LabelRoom = LabelRoom {
    height: 0.1,
    lift: 0.03,
    clearance_s: 0.01,
    curve_half_width: 0.0,
    stroke_s: 0.0,
    time_s: (0.0, 1.0),
    values: (0.0, 5.0),
};

/// The rectangle of a label as the chart draws it (`draw_cursor_values`), worked out here from
/// the placement's side and the room.
fn rectangle(placement: &Placement, label: ValueLabel, above: bool) -> ((f64, f64), (f64, f64)) {
    let (from_s, to_s) = placement.labels.span_s();
    let times = if placement.labels.right {
        (
            from_s + ROOM.clearance_s,
            from_s + ROOM.clearance_s + label.width_s,
        )
    } else {
        (
            to_s - ROOM.clearance_s - label.width_s,
            to_s - ROOM.clearance_s,
        )
    };
    let values = if above {
        (
            label.value + ROOM.lift,
            label.value + ROOM.lift + ROOM.height,
        )
    } else {
        (
            label.value - ROOM.lift - ROOM.height,
            label.value - ROOM.lift,
        )
    };
    (times, values)
}

/// Whether the curve `f` enters the rectangle, on a grid a hundred times finer than the samples.
fn enters(f: &dyn Fn(f64) -> f64, ((from_s, to_s), (low, high)): ((f64, f64), (f64, f64))) -> bool {
    (0..=1000).any(|k| {
        let t_s = from_s + (to_s - from_s) * f64::from(k) / 1000.0;
        (low..=high).contains(&f(t_s))
    })
}

fn label(value: f64, width_s: f64, above_by_default: bool) -> ValueLabel {
    ValueLabel {
        value,
        width_s,
        above_by_default,
    }
}

#[test]
fn a_label_beside_a_sloping_curve_goes_to_the_side_of_its_point_the_curve_leaves_free() {
    let falling = |t_s: f64| 3.0 - 2.0 * t_s;
    let rising = |t_s: f64| 2.0 * t_s;
    for (f, cursor_s, name) in [
        (&falling as &dyn Fn(f64) -> f64, 0.7, "falling, labels left"),
        (&falling, 0.3, "falling, labels right"),
        (&rising, 0.7, "rising, labels left"),
        (&rising, 0.3, "rising, labels right"),
    ] {
        let samples = force_curve(f);
        let value = label(f(cursor_s), 0.2, true);
        let placement = place_beside(KIND, &[&samples], &[value], (cursor_s, 1.0), ROOM);
        let above = placement.above[0];
        assert!(
            !enters(f, rectangle(&placement, value, above)),
            "{name}: the curve runs through the label"
        );
        // Left of a falling curve's point the curve is higher: the label hangs below. Where the
        // default is already clear, it stays: the side the cursor's half says, above.
        let left = cursor_s > 0.5;
        let falls = f(1.0) < f(0.0);
        assert_eq!(placement.labels.right, !left, "{name}");
        assert_eq!(above, left != falls, "{name}");
    }
}

#[test]
fn labels_crossed_on_both_heights_on_one_side_move_to_the_other() {
    // A constant 1 N, and a steep line that crosses it at 0.6 s: 2 N at the cursor, 0.7 s.
    let constant = |_: f64| 1.0;
    let steep = |t_s: f64| 1.0 + 10.0 * (t_s - 0.6);
    let curves = [force_curve(constant), force_curve(steep)];
    let curve_refs: Vec<&[Sample]> = curves.iter().map(Vec::as_slice).collect();
    let labels = [label(1.0, 0.25, false), label(2.0, 0.2, true)];
    let placement = place_beside(KIND, &curve_refs, &labels, (0.7, 1.0), ROOM);
    // Left of the cursor the steep line crosses the constant's label above and below alike.
    assert!(placement.labels.right);
    for (value, &above) in labels.iter().zip(&placement.above) {
        let place = rectangle(&placement, *value, above);
        assert!(!enters(&constant, place), "{value:?}");
        assert!(!enters(&steep, place), "{value:?}");
    }
    // The steep line's own label hangs below its point: right of it the line climbs.
    assert!(!placement.above[1]);
}

#[test]
fn close_values_keep_their_labels_apart_and_inside_the_plot() {
    let flat = |v: f64| force_curve(move |_| v);
    for (low, high) in [(1.0, 1.02), (0.05, 0.3), (4.85, 4.9)] {
        let curves = [flat(low), flat(high)];
        let curve_refs: Vec<&[Sample]> = curves.iter().map(Vec::as_slice).collect();
        let labels = [label(low, 0.2, false), label(high, 0.2, true)];
        let placement = place_beside(KIND, &curve_refs, &labels, (0.4, 1.0), ROOM);
        let [a, b] = [0, 1].map(|i| rectangle(&placement, labels[i], placement.above[i]).1);
        assert!(
            a.1 <= b.0 || b.1 <= a.0,
            "{low}, {high}: {a:?} and {b:?} overlap"
        );
        for (from, to) in [a, b] {
            // At the plot's top the labels cannot both fit: the default stands there.
            if high < 4.8 {
                assert!(
                    from >= ROOM.values.0 && to <= ROOM.values.1,
                    "{low}, {high}"
                );
            }
        }
    }
}

#[test]
fn with_nothing_in_the_way_the_labels_stand_where_they_always_did() {
    let curves = [force_curve(|_| 1.0), force_curve(|_| 3.0)];
    let curve_refs: Vec<&[Sample]> = curves.iter().map(Vec::as_slice).collect();
    let labels = [label(1.0, 0.2, false), label(3.0, 0.2, true)];
    for cursor_s in [0.2, 0.5, 0.8] {
        let placement = place_beside(KIND, &curve_refs, &labels, (cursor_s, 1.0), ROOM);
        let width_s = ROOM.clearance_s + 0.2;
        let default = CursorLabels::beside(cursor_s, 1.0, width_s, ROOM.time_s);
        assert_eq!(placement.labels, default, "{cursor_s}");
        assert_eq!(placement.above, vec![false, true], "{cursor_s}");
    }
}
