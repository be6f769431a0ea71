//! A flat curve's "constant" label: where along the curve, and on which side, no other curve
//! crosses it.

use super::{CursorLabels, label_anchor, label_span_s, near_cursor};
use crate::physics::Sample;
use crate::ui::charts::ChartKind;

/// Which side of its curve a constant curve's label stands on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Side {
    Above,
    Below,
}

/// Where along a constant curve at `value` its label goes (the time `peak_label_place` anchors
/// it at), and on which side: of a few places, near the start, the end, the middle, the quarters
/// and the eighths, above the curve and then below it, the first that is clear of the cursor and
/// that the fewest samples of the `others` curves cross. A sample crosses where it lies in the
/// label's time span (`width_s` wide) and within two label heights (`height`, the label and its
/// lift) of the curve on that side. Below is tried only where it stays above `floor` (the x
/// axis). Above near the start when nothing is clear: a quintic's two humps cross every place
/// above a bang-bang's constant force on a narrow chart, where below, under a hump, can be clear.
pub(super) fn constant_label_place(
    kind: ChartKind,
    others: &[&[Sample]],
    (value, height, floor): (f64, f64, f64),
    width_s: f64,
    cursor: Option<CursorLabels>,
    duration_s: f64,
) -> (f64, Side) {
    let crossings = |(at_s, side): (f64, Side)| {
        let (from_s, to_s) = label_span_s(at_s, label_anchor(at_s, duration_s), width_s);
        let band = match side {
            Side::Above => value..=value + 2.0 * height,
            Side::Below => value - 2.0 * height..=value,
        };
        // Samples are in time order: only the label's span is looked at (this runs every frame).
        others
            .iter()
            .flat_map(|samples| {
                let first = samples.partition_point(|s| s.t_s < from_s);
                let end = samples.partition_point(|s| s.t_s <= to_s);
                &samples[first..end.max(first)]
            })
            .filter(|s| band.contains(&kind.magnitude(s)))
            .count()
    };
    let below_fits = value - 2.0 * height >= floor;
    [Side::Above, Side::Below]
        .into_iter()
        .filter(|&side| side == Side::Above || below_fits)
        .flat_map(|side| {
            [0.03, 0.97, 0.5, 0.25, 0.75, 0.375, 0.625, 0.125, 0.875]
                .map(|share| (share * duration_s, side))
        })
        // Clear of the cursor and of the times its value labels take, at this label's width (a
        // wide label on a narrow chart reached them from a place a fixed share away).
        .filter(|&(at_s, _)| {
            let (from_s, to_s) = label_span_s(at_s, label_anchor(at_s, duration_s), width_s);
            cursor.is_none_or(|cursor| {
                let (zone_from, zone_to) = cursor.span_s();
                !near_cursor(at_s, Some(cursor.t_s), duration_s)
                    && (to_s <= zone_from || from_s >= zone_to)
            })
        })
        .min_by_key(|&place| crossings(place))
        .unwrap_or((0.03 * duration_s, Side::Above))
}
