//! A chart's labels kept off each other and off the cursor's value labels: each one that covers
//! another is moved beside its marker or lifted, or left out.

use super::{CursorLabels, PeakLabel};

/// Moves each label that would cover an earlier case's (their times overlap and they stand
/// less than a label's height apart: two peaks close together wrote "peak 1.240 N" over "peak
/// 1.533 N"), or that `room` does not hold (the cursor's value labels, the plot's time range).
/// It goes beside its marker, on its other side; otherwise a label's height above what it covers,
/// or above the cursor's labels; and where none of those stays under `top` (the plot's upper
/// bound less the legend), covers nothing and is held, it is left out: on a plate, a label
/// half under another read as "0365 N m".
pub(super) fn stack_labels(
    labels: &mut [Option<PeakLabel>],
    height: f64,
    top: f64,
    room: LabelRoom,
) {
    // A hair under a height apart still counts as apart: a label just lifted a height above
    // another must not count as covering it again when rounding leaves them closer (2.291 +
    // 0.186 - 2.291 < 0.186), which once kept a frame lifting the same label for ever.
    let apart = 0.999 * height;
    let covers = |label: &PeakLabel, other: &PeakLabel| {
        let ((a0, a1), (b0, b1)) = (label.span_s(), other.span_s());
        a0 < b1 && b0 < a1 && (label.bottom(height) - other.bottom(height)).abs() < apart
    };
    for index in 0..labels.len() {
        let (earlier, rest) = labels.split_at_mut(index);
        let Some(label) = rest[0].clone() else {
            continue;
        };
        let covers_any = |label: &PeakLabel| earlier.iter().flatten().any(|o| covers(label, o));
        if room.holds(&label, height) && !covers_any(&label) {
            continue;
        }
        let fits = |moved: &PeakLabel| {
            room.holds(moved, height) && !covers_any(moved) && moved.bottom(height) + height <= top
        };
        let beside = [egui::Align::Max, egui::Align::Min, egui::Align::Center].map(|x| PeakLabel {
            anchor: egui::Align2([x, label.anchor.y()]),
            ..label.clone()
        });
        // Lifting past one label can bring it onto another: at most one lift per earlier
        // label, each a strict rise.
        let mut lifted = label.clone();
        for _ in 0..earlier.len() {
            let Some(covered) = earlier
                .iter()
                .flatten()
                .find(|other| covers(&lifted, other))
            else {
                break;
            };
            let rise = covered.bottom(height) + height - lifted.bottom(height);
            if rise.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                break;
            }
            lifted.value += rise;
        }
        let over_cursor = room.cursor.map(|cursor| {
            let mut over = label.clone();
            over.value += cursor.high + height - label.bottom(height);
            over
        });
        rest[0] = beside
            .into_iter()
            .chain([lifted])
            .chain(over_cursor)
            .find(|moved| fits(moved));
    }
}

/// Where the cursor's value labels stand: beside the cursor (`labels`), from a label's height
/// under the `low`er value at the cursor to a label's height over the `high`er one.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct CursorZone {
    pub(super) labels: CursorLabels,
    low: f64,
    high: f64,
}

impl CursorZone {
    /// The zone of labels placed as `labels` for the cursor's `values`; none without a value.
    pub(super) fn around(
        labels: CursorLabels,
        values: impl IntoIterator<Item = f64>,
    ) -> Option<Self> {
        let (low, high) = values
            .into_iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), v| {
                (lo.min(v), hi.max(v))
            });
        (low <= high).then_some(Self { labels, low, high })
    }
}

/// Where a label may go: inside the plot's time range `time_s`, and off the cursor's labels.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LabelRoom {
    pub(super) time_s: (f64, f64),
    pub(super) cursor: Option<CursorZone>,
}

impl LabelRoom {
    fn holds(&self, label: &PeakLabel, height: f64) -> bool {
        let (from_s, to_s) = label.span_s();
        let clear_of_cursor = self.cursor.is_none_or(|cursor| {
            let (zone_from, zone_to) = cursor.labels.span_s();
            let bottom = label.bottom(height);
            let apart_in_time = to_s <= zone_from || from_s >= zone_to;
            let apart_in_value =
                bottom >= cursor.high + height || bottom + height <= cursor.low - height;
            apart_in_time || apart_in_value
        });
        from_s >= self.time_s.0 && to_s <= self.time_s.1 && clear_of_cursor
    }
}
