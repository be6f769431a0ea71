//! A flat curve's "constant" label: where along the curve, and on which side, no other curve
//! crosses it.

use super::{CursorLabels, label_anchor, label_span_s};
use crate::physics::Sample;
use crate::ui::charts::ChartKind;
use crate::ui::crossings::TimesInside;

/// Which side of its curve a constant curve's label stands on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Side {
    Above,
    Below,
}

/// Where a constant curve's label stands: the time its anchor is at, the anchor's side in
/// time, and the side of the curve.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ConstantPlace {
    pub(super) time_s: f64,
    pub(super) anchor_x: egui::Align,
    pub(super) side: Side,
    /// Its lines of text: one, or two where one found no clear place.
    pub(super) lines: u32,
}

impl ConstantPlace {
    /// The times a label `width_s` wide covers there.
    pub(super) fn span_s(&self, width_s: f64) -> (f64, f64) {
        label_span_s(
            self.time_s,
            egui::Align2([self.anchor_x, egui::Align::Max]),
            width_s,
        )
    }
}

/// A constant curve as its label sees it: its value, a label's height (`height`, the label and
/// its lift are two of them), the x axis (`floor`), and the widest curve's half width in values
/// and its width in seconds.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct ConstantCurve {
    pub(super) value: f64,
    pub(super) height: f64,
    pub(super) floor: f64,
    pub(super) curve_half_width: f64,
    pub(super) stroke_s: f64,
}

/// The room left between the cursor's line (or its labels) and a constant label, as a share of
/// the duration: the cursor's dot on the constant curve is the case's own, and a label beside it
/// read as the cursor's.
const CURSOR_GAP_SHARE: f64 = 0.02;

/// Places tried first, as shares of the duration, each anchored as `label_anchor` says: near
/// the start, the end, the middle, the quarters and the eighths.
const FIRST_SHARES: [f64; 9] = [0.03, 0.97, 0.5, 0.25, 0.75, 0.375, 0.625, 0.125, 0.875];

/// Then a label starting at every fortieth of the duration: with the cursor's labels in the
/// middle, the only clear stretch of a kiosk's chart lay between the places above, and the label
/// went where the quintic's |F| ran through its last letter.
const GRID_STEPS: u32 = 40;

/// The widths of a constant curve's label on one line ("constant 1.314 N") and on two
/// ("constant" over "1.314 N").
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LabelWidths {
    pub(super) one_line_s: f64,
    pub(super) two_lines_s: f64,
}

/// Where along a constant `curve` its label goes, on which side, and on how many lines: of the
/// places above, above the curve and then below it, the first that is clear of the cursor and
/// where the `others` curves run for the least time (`time_inside`) through the label, widened
/// by a curve's half width (a label of a line stands in two label heights of its curve: its
/// lift is the other). Below is tried only where it stays above the floor (the x axis). On one
/// line where some place is clear; otherwise on two lines where that is crossed less: a wide
/// label found no room between a quintic's humps on a projector and was cut by its |F| in
/// every place. Above near the start when no place is clear of the cursor.
pub(super) fn constant_label_place(
    kind: ChartKind,
    others: &[&[Sample]],
    curve: ConstantCurve,
    widths: LabelWidths,
    cursor: Option<CursorLabels>,
    duration_s: f64,
) -> ConstantPlace {
    let one_line = best_place(
        kind,
        others,
        curve,
        (widths.one_line_s, 1),
        cursor,
        duration_s,
    );
    let clear = |(_, covered_s): &(ConstantPlace, f64)| *covered_s <= 0.0;
    let two_lines = || {
        best_place(
            kind,
            others,
            curve,
            (widths.two_lines_s, 2),
            cursor,
            duration_s,
        )
    };
    // On a tie the one-line place wins: `min_by` keeps the first of equal ones.
    let best = match one_line {
        Some(place) if clear(&place) => Some(place),
        one_line => [one_line, two_lines()]
            .into_iter()
            .flatten()
            .min_by(|(_, a), (_, b)| a.total_cmp(b)),
    };
    best.map_or(
        ConstantPlace {
            time_s: 0.03 * duration_s,
            anchor_x: label_anchor(0.03 * duration_s, duration_s).x(),
            side: Side::Above,
            lines: 1,
        },
        |(place, _)| place,
    )
}

/// The place for a label `width_s` wide on `lines` lines that the `others` cross least, with
/// the time they run through it; `None` where no place is clear of the cursor.
fn best_place(
    kind: ChartKind,
    others: &[&[Sample]],
    curve: ConstantCurve,
    (width_s, lines): (f64, u32),
    cursor: Option<CursorLabels>,
    duration_s: f64,
) -> Option<(ConstantPlace, f64)> {
    let ConstantCurve {
        value,
        height,
        floor,
        curve_half_width,
        stroke_s,
    } = curve;
    let reach = f64::from(lines + 1) * height + curve_half_width;
    // Once per side and curve, then asked of every place.
    let all_times = (f64::NEG_INFINITY, f64::INFINITY);
    let inside = |values| -> Vec<TimesInside> {
        others
            .iter()
            .map(|samples| TimesInside::of(kind, samples, all_times, values))
            .collect()
    };
    let below_fits = value - f64::from(lines + 1) * height >= floor;
    let above = inside((value, value + reach));
    let below = if below_fits {
        inside((value - reach, value))
    } else {
        Vec::new()
    };
    let covered_s = |place: &ConstantPlace| {
        let span_s = place.span_s(width_s);
        match place.side {
            Side::Above => &above,
            Side::Below => &below,
        }
        .iter()
        .map(|times| times.within(span_s, stroke_s))
        .sum::<f64>()
    };
    let first = FIRST_SHARES.map(|share| {
        let time_s = share * duration_s;
        (time_s, label_anchor(time_s, duration_s).x())
    });
    let grid = (0..=GRID_STEPS)
        .map(|step| f64::from(step) / f64::from(GRID_STEPS) * duration_s)
        .filter(|time_s| time_s + width_s <= duration_s)
        .map(|time_s| (time_s, egui::Align::Min));
    let places: Vec<(f64, egui::Align)> = first.into_iter().chain(grid).collect();
    [Side::Above, Side::Below]
        .into_iter()
        .filter(|&side| side == Side::Above || below_fits)
        .flat_map(|side| {
            places.iter().map(move |&(time_s, anchor_x)| ConstantPlace {
                time_s,
                anchor_x,
                side,
                lines,
            })
        })
        // Clear of the cursor, its dot and the times its value labels take, at this label's
        // width (a wide label on a narrow chart reached them from a place a fixed share away).
        .filter(|place| {
            let (from_s, to_s) = place.span_s(width_s);
            let gap_s = CURSOR_GAP_SHARE * duration_s;
            cursor.is_none_or(|cursor| {
                let (zone_from, zone_to) = cursor.span_s();
                to_s <= zone_from - gap_s || from_s >= zone_to + gap_s
            })
        })
        .map(|place| (place, covered_s(&place)))
        .min_by(|(_, a), (_, b)| a.total_cmp(b))
}
