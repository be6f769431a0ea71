//! Tests of the drawn charts: what they paint, measured on egui's shapes.

use egui::{Rect, vec2};

use super::{Chart, ChartKind, case_series};
use crate::ui::test_paint::PaintedWord;
use crate::units::measured;

/// The paper's two cases, their motion taking `duration_s`.
fn paper_motion_over(duration_s: f64) -> crate::physics::Comparison {
    let request = crate::physics::MotionRequest {
        duration_s,
        ..crate::physics::MotionRequest::paper()
    };
    crate::physics::Comparison::run(
        &crate::physics::RobotParams::default(),
        &request,
        &crate::physics::CaseSpec::PAPER,
    )
    .expect("the paper's motion solves")
}

/// The plot's frame, from what the chart reports of its time axis.
fn plot_frame(axis: &super::TimeAxis) -> Rect {
    let half_height = 0.5 * axis.plot_height;
    Rect::from_x_y_ranges(
        axis.left_x..=axis.right_x,
        axis.middle_y - half_height..=axis.middle_y + half_height,
    )
}

/// The plot's frame and every text egui paints, for the paper's comparison over `duration_s`
/// charted `width_pt` wide with the cursor at `cursor_s`.
fn painted_chart(
    kind: ChartKind,
    width_pt: f32,
    cursor_s: f64,
    duration_s: f64,
) -> (Rect, Vec<PaintedWord>) {
    let comparison = paper_motion_over(duration_s);
    let cases = case_series(&comparison);
    let mut frame = Rect::NOTHING;
    let words = crate::ui::test_paint::painted_words(vec2(width_pt, 400.0), 3, |ui| {
        let axis = Chart::new(kind)
            .without_legend()
            .cursor(cursor_s)
            .height(190.0)
            .show(ui, &cases)
            .time_axis;
        frame = plot_frame(&axis);
    });
    (frame, words)
}

/// The plot's frame, and every text egui paints whose middle lies in it (the labels, their
/// halo copies and the curves' letters; the ticks and the axes' titles lie outside), for the
/// paper's comparison charted `width_pt` wide with the cursor at `cursor_s`.
fn words_in_the_plot(kind: ChartKind, width_pt: f32, cursor_s: f64) -> (Rect, Vec<(String, Rect)>) {
    let (frame, words) = painted_chart(kind, width_pt, cursor_s, 1.0);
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

#[test]
fn a_slow_motion_reads_in_smaller_units_on_its_axis_its_ticks_and_its_labels() {
    // The same path over 20 s instead of 1: every acceleration, so every force, is 400 times
    // smaller (s(t) = S(t / T) gives s'' = S'' / T^2), so the 1 s peaks give the 20 s ones.
    let peak_at_1_s = |kind| {
        let (_, words) = painted_chart(kind, 380.0, 0.1, 1.0);
        words
            .iter()
            .find_map(|word| word.text.strip_prefix("peak ").map(str::to_string))
            .expect("a peak label at 1 s")
    };
    // 1.934 N / 400 is 4.835 mN; 0.04135 N m / 400 is 103.4 µN m.
    for (kind, base, (smaller, scale)) in [
        (ChartKind::ForceMagnitude, " N", (" mN", 1e3)),
        (ChartKind::MomentMagnitude, " N m", (" \u{b5}N m", 1e6)),
    ] {
        let at_1_s = peak_at_1_s(kind);
        let figure: f64 = at_1_s
            .strip_suffix(base)
            .and_then(|number| number.parse().ok())
            .unwrap_or_else(|| panic!("{kind:?}: {at_1_s:?} is not in{base}"));
        let (_, words) = painted_chart(kind, 380.0, 0.1 * 20.0, 20.0);
        let texts: Vec<&str> = words.iter().map(|word| word.text.as_str()).collect();
        // Four digits of a figure rounded to four digits, divided by 400: the last digit may
        // differ by one from the exact peak's.
        let expected = scale * figure / 400.0;
        let peak = texts
            .iter()
            .find_map(|text| text.strip_prefix("peak ")?.strip_suffix(smaller))
            .unwrap_or_else(|| panic!("{kind:?}: no peak in{smaller} in {texts:?}"));
        let written: f64 = peak.parse().expect("a number");
        assert!(
            (written - expected).abs() <= 0.002 * expected,
            "{kind:?}: peak {peak} against {expected} from {at_1_s} at 1 s"
        );
        assert_eq!(peak, measured(written), "four significant digits");
        let title = words
            .iter()
            .find(|word| !word.upright && word.text.contains('['))
            .map(|word| word.text.as_str());
        assert!(
            title.is_some_and(|title| title.ends_with(&format!("[{}]", smaller.trim()))),
            "{kind:?}: the y axis says {title:?}"
        );
        // No figure left in the unit's thousandths: the ticks read 0, 2, 4 mN or 0, 50,
        // 100 µN m.
        for text in &texts {
            assert!(!text.contains("0.00"), "{kind:?}: {text:?} in {texts:?}");
        }
    }
}

#[test]
fn charts_side_by_side_label_the_same_instants_on_their_time_axes() {
    // A 3 s motion's force and moment charts in a 1280 px window's row: the moment's value axis
    // ("0.000") is wider than the force's ("0.0"), so the plots differ in width, and by their
    // own widths one labelled 0, 2 and the other 0, 1, 2, 3 (at 237 pt; at 300 pt with labels
    // 80 px apart).
    let comparison = paper_motion_over(3.0);
    let cases = case_series(&comparison);
    let kinds = [ChartKind::ForceMagnitude, ChartKind::MomentMagnitude];
    for width_pt in [200.0_f32, 212.0, 225.0, 237.0, 250.0, 262.0, 300.0] {
        let mut time_scale = super::SharedTimeScale::default();
        let mut frames = [Rect::NOTHING; 2];
        let window = vec2(2.0 * width_pt + 20.0, 400.0);
        let words = crate::ui::test_paint::painted_words(window, 4, |ui| {
            ui.horizontal(|ui| {
                for (index, kind) in kinds.into_iter().enumerate() {
                    ui.vertical(|ui| {
                        ui.set_width(width_pt);
                        let axis = Chart::new(kind)
                            .without_legend()
                            .height(190.0)
                            .time_scale_pt_per_s(time_scale.pt_per_s())
                            .show(ui, &cases)
                            .time_axis;
                        frames[index] = plot_frame(&axis);
                        time_scale.saw(&axis);
                    });
                }
            });
            time_scale.end_frame();
        });
        // The numbers painted under each plot, left to right.
        let time_labels = |frame: Rect| {
            let mut labels: Vec<(f32, String)> = words
                .iter()
                .filter(|word| {
                    word.upright
                        && word.rect.top() >= frame.bottom() - 1.0
                        && word.rect.center().x >= frame.left() - 10.0
                        && word.rect.center().x <= frame.right() + 10.0
                        && word.text.parse::<f64>().is_ok()
                })
                .map(|word| (word.rect.center().x, word.text.clone()))
                .collect();
            labels.sort_by(|a, b| a.0.total_cmp(&b.0));
            labels.into_iter().map(|(_, text)| text).collect::<Vec<_>>()
        };
        let (force, moment) = (time_labels(frames[0]), time_labels(frames[1]));
        assert!(force.len() >= 2, "{width_pt} pt: {force:?}");
        assert_eq!(force, moment, "{width_pt} pt: {frames:?}");
        assert!(frames[0].width() != frames[1].width(), "{frames:?}");
    }
}

/// The force chart's plot frame and the line segments it paints with the pointer resting at
/// `pointer`.
fn force_chart_segments(window: egui::Vec2, pointer: egui::Pos2) -> (Rect, Vec<[egui::Pos2; 2]>) {
    let comparison = paper_motion_over(1.0);
    let cases = case_series(&comparison);
    let mut frame = Rect::NOTHING;
    let segments = crate::ui::test_paint::painted_segments(window, 3, pointer, |ui| {
        let axis = Chart::new(ChartKind::ForceMagnitude)
            .without_legend()
            .cursor(0.5)
            .height(190.0)
            .scrubbable()
            .show(ui, &cases)
            .time_axis;
        frame = plot_frame(&axis);
    });
    (frame, segments)
}

#[test]
fn a_resting_pointer_marks_where_a_click_scrubs_and_draws_no_level_across_the_plot() {
    // A presenter leaves the mouse on the chart: egui_plot's crosshair would add a line across
    // the plot at the pointer's height, which an audience reads as a threshold.
    let window = vec2(400.0, 300.0);
    let (frame, untouched) = force_chart_segments(window, egui::pos2(window.x - 1.0, 1.0));
    // A quarter of the way in, near the top: off the cursor at 0.5 s and above the curves (at
    // most 1.934 N under the plot's headroom) by more than egui's interaction radius.
    let pointer = egui::pos2(
        frame.left() + 0.27 * frame.width(),
        frame.top() + 0.04 * frame.height(),
    );
    let (_, hovered) = force_chart_segments(window, pointer);
    let added: Vec<&[egui::Pos2; 2]> = hovered
        .iter()
        .filter(|segment| !untouched.contains(segment))
        .collect();
    let across = |[a, b]: &[egui::Pos2; 2]| {
        (a.y - b.y).abs() < 0.5 && (a.x - b.x).abs() > 0.9 * frame.width()
    };
    let down = |[a, b]: &[egui::Pos2; 2]| {
        (a.x - b.x).abs() < 0.5
            && (a.x - pointer.x).abs() < 0.5
            && (a.y - b.y).abs() > 0.9 * frame.height()
    };
    assert!(
        added.iter().any(|s| down(s)),
        "no ruler at the pointer: {added:?}"
    );
    assert!(
        !added.iter().any(|s| across(s)),
        "a line across the plot: {added:?}"
    );
}

#[test]
fn the_largest_actuator_power_chart_peaks_where_the_headlines_power_does() {
    let comparison = paper_motion_over(1.0);
    let kind = ChartKind::LargestActuatorPower;
    assert!(!kind.has_components());
    for case in &comparison.cases {
        // Each sample's value, from its actuators' forces and speeds.
        let largest_w = |s: &crate::physics::Sample| {
            (0..3)
                .map(|i| (s.actuator_forces_n[i] * s.actuator_speed_mps[i]).abs())
                .fold(0.0, f64::max)
        };
        for sample in &case.samples {
            let expected = largest_w(sample);
            assert!((kind.magnitude(sample) - expected).abs() <= 1e-12 * expected.max(1.0));
        }
        // Its peak is the largest of them, at the first sample that reaches it.
        let (peak_index, peak_w) =
            case.samples
                .iter()
                .map(largest_w)
                .enumerate()
                .fold(
                    (0, 0.0),
                    |best, (k, w)| if w > best.1 { (k, w) } else { best },
                );
        let (time_s, value_w) = kind.peak(&case.summary).expect("a peak");
        assert!(
            (value_w - peak_w).abs() <= 1e-12 * peak_w,
            "{value_w} {peak_w}"
        );
        assert_eq!(time_s, case.samples[peak_index].t_s);
    }
}
