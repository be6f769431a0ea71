//! Where the cursor's value labels stand: on which side of the cursor, and each above or below
//! its point, so that the fewest stretches of curve run through their words.

use crate::physics::Sample;
use crate::ui::chart_labels::CursorLabels;
use crate::ui::charts::ChartKind;
use crate::ui::crossings::{Rectangle, time_inside};

/// The plot as the cursor's labels see it, in plot units.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LabelRoom {
    /// A label's height, its halo included.
    pub(super) height: f64,
    /// How far a label stands above (or hangs below) its point.
    pub(super) lift: f64,
    /// How far the labels start from the cursor's line.
    pub(super) clearance_s: f64,
    /// Half the widest curve's width, in values: a curve that grazes a label's edge with its
    /// stroke runs through its letters.
    pub(super) curve_half_width: f64,
    /// The widest curve's width, in seconds.
    pub(super) stroke_s: f64,
    /// The plot's time range.
    pub(super) time_s: (f64, f64),
    /// The lowest and highest value a label may reach: the x axis (or the plot's lower edge) and
    /// the plot's upper edge.
    pub(super) values: (f64, f64),
}

/// One cursor value's label as it is placed: its point's value, its text's width, and where it
/// stands by default (`super::label_goes_above`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ValueLabel {
    pub(super) value: f64,
    pub(super) width_s: f64,
    pub(super) above_by_default: bool,
}

/// The side the labels take and, for each, whether it stands above its point.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Placement {
    pub(super) labels: CursorLabels,
    pub(super) above: Vec<bool>,
}

/// Where `values`' labels go beside the cursor at `t_s`: of both sides (where the labels fit
/// inside the plot) and each label above or below its point, the place where the `curves` run
/// through the labels for the least time (`time_inside`), among those where no two labels overlap and all stay inside the plot's
/// values; on a tie, the one nearest the default (the side `CursorLabels::beside` picks, each
/// label where `above_by_default` says), so that a playback's labels do not hop for nothing.
/// A label left of a falling curve's point stood in the curve's way above it: at 0.87 s,
/// "1.705 N" sat on the quintic's |F| coming down from its 1.934 N peak.
pub(super) fn place_beside(
    kind: ChartKind,
    curves: &[&[Sample]],
    values: &[ValueLabel],
    (t_s, duration_s): (f64, f64),
    room: LabelRoom,
) -> Placement {
    let widest_s = values.iter().map(|v| v.width_s).fold(0.0, f64::max);
    let width_s = room.clearance_s + widest_s;
    let default_labels = CursorLabels::beside(t_s, duration_s, width_s, room.time_s);
    let default_above: Vec<bool> = values.iter().map(|v| v.above_by_default).collect();
    let default = Placement {
        labels: default_labels,
        above: default_above.clone(),
    };
    // Two cases are the rule; past a few, the choices grow as 2^n and the default stands.
    if values.is_empty() || values.len() > 4 {
        return default;
    }
    let sides = [Some(default_labels), {
        let other = !default_labels.right;
        CursorLabels::on_side(t_s, other, width_s, room.time_s)
    }];
    let mut best: Option<((f64, u32), Placement)> = None;
    for (flipped_side, labels) in sides.into_iter().enumerate() {
        let Some(labels) = labels else { continue };
        for choice in 0..1_u32 << values.len() {
            // Bit i flips label i from its default.
            let above: Vec<bool> = default_above
                .iter()
                .enumerate()
                .map(|(i, &by_default)| by_default ^ (choice >> i & 1 == 1))
                .collect();
            let boxes: Vec<LabelBox> = values
                .iter()
                .zip(&above)
                .map(|(value, &above)| LabelBox::of(labels, *value, above, room))
                .collect();
            if !fits(&boxes, room) {
                continue;
            }
            let covered_s: f64 = boxes
                .iter()
                .flat_map(|label| {
                    let rectangle = Rectangle {
                        time_s: label.time_s,
                        values: label.reach(room.curve_half_width),
                    };
                    curves
                        .iter()
                        .map(move |samples| time_inside(kind, samples, rectangle, room.stroke_s))
                })
                .sum();
            let moves = 2 * u32::from(flipped_side == 1) + choice.count_ones();
            let better = best.as_ref().is_none_or(|((best_s, best_moves), _)| {
                covered_s < *best_s || (covered_s == *best_s && moves < *best_moves)
            });
            if better {
                best = Some(((covered_s, moves), Placement { labels, above }));
            }
        }
    }
    best.map_or(default, |(_, placement)| placement)
}

/// A label's rectangle in plot units.
#[derive(Debug, Clone, Copy, PartialEq)]
struct LabelBox {
    time_s: (f64, f64),
    values: (f64, f64),
}

impl LabelBox {
    /// Where the label of `value` stands beside the cursor as `labels` say: its near edge a
    /// clearance from the line, above or below its point.
    fn of(labels: CursorLabels, value: ValueLabel, above: bool, room: LabelRoom) -> Self {
        let (from_s, to_s) = labels.span_s();
        let time_s = if labels.right {
            let start = from_s + room.clearance_s;
            (start, start + value.width_s)
        } else {
            let end = to_s - room.clearance_s;
            (end - value.width_s, end)
        };
        let values = if above {
            let bottom = value.value + room.lift;
            (bottom, bottom + room.height)
        } else {
            let top = value.value - room.lift;
            (top - room.height, top)
        };
        Self { time_s, values }
    }

    /// The rectangle's values widened by a curve's half width: a curve whose centre line passes
    /// that close already covers the label with its stroke.
    fn reach(self, curve_half_width: f64) -> (f64, f64) {
        (
            self.values.0 - curve_half_width,
            self.values.1 + curve_half_width,
        )
    }
}

/// Whether the labels stay inside the plot's values and apart from one another (they share
/// their times, so their values must not overlap).
fn fits(boxes: &[LabelBox], room: LabelRoom) -> bool {
    let inside = boxes
        .iter()
        .all(|b| b.values.0 >= room.values.0 && b.values.1 <= room.values.1);
    let apart = boxes.iter().enumerate().all(|(i, a)| {
        boxes[i + 1..]
            .iter()
            .all(|b| a.values.1 <= b.values.0 || b.values.1 <= a.values.0)
    });
    inside && apart
}

#[cfg(test)]
mod tests;
