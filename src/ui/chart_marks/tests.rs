//! The chart's marks: curve widths, extremes, the cursor's values and their labels, and the
//! thinned curves, on curves whose peaks the tests work out themselves.

use super::*;
use crate::physics::Vec3;
use crate::ui::test_curves::force_curve;

#[test]
fn a_curve_drawn_under_another_shows_an_edge_of_at_least_a_point_each_side() {
    for kind in [ChartKind::ForceMagnitude, ChartKind::ActuatorForces] {
        for count in 1..=4 {
            let widths: Vec<f32> = (0..count)
                .map(|order| curve_width_pt(kind, order, count))
                .collect();
            // The last drawn keeps the chart's own width; the one on top of two coinciding
            // curves leaves half the difference visible on either side.
            assert_eq!(widths[count - 1], curve_width_pt(kind, 0, 1));
            for pair in widths.windows(2) {
                assert!((pair[0] - pair[1]) / 2.0 >= 1.0, "{kind:?}: {widths:?}");
            }
        }
    }
}

#[test]
fn the_cursor_at_a_peak_says_peak_and_elsewhere_or_on_a_constant_curve_does_not() {
    // |F| = 2 - 8 (t - 0.5)^2: a peak of 2 N at t = 0.5, 1.68 N at t = 0.3.
    let humped = force_curve(|t_s| 2.0 - 8.0 * (t_s - 0.5).powi(2));
    let kind = ChartKind::ForceMagnitude;
    let reads = |samples: &[Sample], peak, cursor_s| {
        cursor_reads_peak(
            samples,
            (kind, DisplayUnit::base("N")),
            Extreme::of(samples, kind, peak),
            cursor_s,
            1.0,
        )
    };
    assert!(reads(&humped, (0.5, 2.0), Some(0.5)));
    // 2 - 8 * 0.005^2 = 1.9998 also reads "2.000": the cursor is at the peak to the digits.
    assert!(reads(&humped, (0.5, 2.0), Some(0.505)));
    assert!(!reads(&humped, (0.5, 2.0), Some(0.3)));
    assert!(!reads(&humped, (0.5, 2.0), None));
    // A plateau at 1.24 N from t = 0.05 to 0.35 and from 0.45 to 0.75, zero elsewhere, its
    // peak marked at its first sample: at t = 0.55 the value reads as the peak, but the
    // marker is 0.5 s away, where its own label stands.
    let plateau = force_curve(|t_s| {
        let on = (0.05..=0.35).contains(&t_s) || (0.45..=0.75).contains(&t_s);
        if on { 1.24 } else { 0.0 }
    });
    assert!(!reads(&plateau, (0.05, 1.24), Some(0.55)));
    assert!(reads(&plateau, (0.05, 1.24), Some(0.1)));
    let flat = force_curve(|_| 1.314);
    assert!(!reads(&flat, (0.0, 1.314), Some(0.5)));
}

#[test]
fn the_cursor_labels_a_humped_curve_with_its_value_and_leaves_a_constant_one_to_its_own_label() {
    // The paper's cases: com-line/bang-bang's |F| is M s'' with |s''| constant, the quintic's
    // rises and falls; at t = 0.3 s neither is at its peak.
    let comparison = crate::physics::Comparison::run(
        &crate::physics::RobotParams::default(),
        &crate::physics::MotionRequest::paper(),
        &crate::physics::CaseSpec::PAPER,
    )
    .unwrap();
    let cases = crate::ui::charts::case_series(&comparison);
    let kind = ChartKind::ForceMagnitude;
    let extremes = extremes(kind, &cases);
    let values = cursor_values((kind, DisplayUnit::base("N")), &cases, &extremes, 0.3, 1.0);
    let [quintic, bang_bang] = values.as_slice() else {
        panic!("two cursor values");
    };
    assert!(!quintic.reads_peak);
    let text = quintic.text.as_deref().unwrap_or_default();
    assert!(text.ends_with(" N") && !text.contains("peak"), "{text}");
    // The bang-bang case's dot is drawn, with its value, but no label: the chart's "constant"
    // label says it.
    assert!(!bang_bang.reads_peak && !bang_bang.labelled());
    assert!(matches!(extremes[1], Some(Extreme::Constant { .. })));
    assert!((bang_bang.value - comparison.cases[1].summary.peak_force_n).abs() < 1e-9);
}

#[test]
fn a_low_value_label_stands_above_its_point_only_where_there_is_room() {
    let height = 0.1;
    // The highest always above; a middling one below.
    assert!(label_goes_above(1.3, 1.3, 0.0, height));
    assert!(!label_goes_above(0.9, 1.3, 0.0, height));
    // Near the axis: above, as the highest is far off.
    assert!(label_goes_above(0.05, 1.3, 0.0, height));
    // Near the axis, the highest a label's height and a half above: above too. Both labels
    // start the same lift above their points, so this one spans [0.05, 0.15] past the lift
    // and the highest's starts at 0.2.
    assert!(label_goes_above(0.05, 0.2, 0.0, height));
    // Near the axis but the highest closer than a label's height: below, or the two labels
    // would meet.
    assert!(!label_goes_above(0.05, 0.12, 0.0, height));
}

#[test]
fn thinning_keeps_both_ends_and_bounds_the_count() {
    for n in [0usize, 1, 2, 499, 500, 501, 1001, 100_000] {
        let samples: Vec<Sample> = (0..n)
            .map(|k| Sample {
                t_s: k as f64,
                ..Sample::default()
            })
            .collect();
        let kept: Vec<f64> = thinned(&samples).map(|s| s.t_s).collect();
        assert!(kept.len() <= MAX_POINTS_PER_LINE + 1, "{n}: {}", kept.len());
        if n > 0 {
            assert_eq!(kept.first(), Some(&0.0));
            assert_eq!(kept.last(), Some(&((n - 1) as f64)));
            assert!(kept.windows(2).all(|w| w[0] < w[1]));
        }
    }
}

fn flat_samples(values: &[f64]) -> Vec<Sample> {
    values
        .iter()
        .enumerate()
        .map(|(k, &v)| Sample {
            t_s: k as f64 * 0.1,
            force_n: Vec3::new(v, 0.0, 0.0),
            ..Sample::default()
        })
        .collect()
}

#[test]
fn a_flat_curve_is_constant_and_a_varying_one_has_a_peak() {
    let kind = ChartKind::ForceMagnitude;
    let flat = flat_samples(&[1.314; 11]);
    assert_eq!(
        Extreme::of(&flat, kind, (0.0, 1.314)),
        Extreme::Constant { value: 1.314 }
    );
    let varying = flat_samples(&[0.0, 1.0, 1.9, 1.0, 0.0]);
    assert_eq!(
        Extreme::of(&varying, kind, (0.2, 1.9)),
        Extreme::Peak {
            time_s: 0.2,
            value: 1.9
        }
    );
}

#[test]
fn close_cursor_values_are_labelled_apart() {
    let beside = |t_s| CursorLabels::beside(t_s, 1.0, 0.2, (0.0, 1.0));
    let (high, low) = (
        cursor_label_anchor(beside(0.3), true),
        cursor_label_anchor(beside(0.3), false),
    );
    assert_eq!(high, egui::Align2::LEFT_BOTTOM);
    assert_eq!(low, egui::Align2::LEFT_TOP);
    assert_eq!(
        cursor_label_anchor(beside(0.7), true),
        egui::Align2::RIGHT_BOTTOM
    );
}

#[test]
fn the_cursor_reads_the_drawn_line() {
    // |F| = 0, 1, 4, 9 N at t = 0, 0.1, 0.2, 0.3 s: straight between the samples.
    let samples = flat_samples(&[0.0, 1.0, 4.0, 9.0]);
    let kind = ChartKind::ForceMagnitude;
    let near = |t_s: f64, expected: f64| {
        let value = value_at(&samples, kind, t_s).unwrap();
        assert!(
            (value - expected).abs() < 1e-12,
            "at {t_s} s: {value} != {expected}"
        );
    };
    near(0.0, 0.0);
    near(0.15, 2.5);
    near(0.275, 7.75);
    near(0.3, 9.0);
    near(0.35, 9.0);
    assert_eq!(value_at(&samples, kind, -1.0), None);
}
