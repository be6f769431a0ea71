//! A constant curve's label: where along it no other curve crosses it.

use super::*;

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
