//! A chart's labels kept off each other, off the cursor's value labels and off the peak
//! markers: each one that covers another is moved beside its marker or lifted, or left out.

use super::{CursorLabels, PeakLabel};
use crate::physics::Sample;
use crate::ui::charts::ChartKind;
use crate::ui::crossings::{Rectangle, time_inside};

/// Moves each label that would cover an earlier case's (their times overlap and they stand
/// less than a label's height apart: two peaks close together wrote "peak 1.240 N" over "peak
/// 1.533 N"), or that `room` does not hold (the cursor's value labels, the peak markers, the
/// plot's time range).
/// It goes beside its marker, on its other side; otherwise a label's height above what it covers,
/// or above the cursor's labels; and where none of those stays under `top` (the plot's upper
/// bound less the legend), covers nothing and is held, it is left out: even with its halo, a label
/// half under another read as "0365 N m". The markers give way last: where no place clears
/// them, a label is placed as if they were not there and drawn over them (`over_markers`),
/// since a crowded chart otherwise lost the compared case's peak moment.
pub(super) fn stack_labels(
    labels: &mut [Option<PeakLabel>],
    height: f64,
    top: f64,
    room: LabelRoom<'_>,
) {
    let without_markers = LabelRoom {
        markers: &[],
        ..room
    };
    for index in 0..labels.len() {
        let (earlier, rest) = labels.split_at_mut(index);
        let Some(label) = rest[0].clone() else {
            continue;
        };
        let earlier = Earlier {
            labels: earlier,
            height,
        };
        rest[0] = place(&label, index, &earlier, top, &room).or_else(|| {
            place(&label, index, &earlier, top, &without_markers).map(|placed| PeakLabel {
                over_markers: true,
                ..placed
            })
        });
    }
}

/// The labels already placed, `height` tall a line.
struct Earlier<'a> {
    labels: &'a [Option<PeakLabel>],
    height: f64,
}

impl Earlier<'_> {
    /// The first of them that `label` covers: their times overlap, and so do their values. A
    /// thousandth of a height of overlap still counts as apart: a label just lifted a height
    /// above another must not count as covering it again when rounding leaves them closer
    /// (2.291 + 0.186 - 2.291 < 0.186), which once kept a frame lifting the same label for ever.
    fn covered_by(&self, label: &PeakLabel) -> Option<&PeakLabel> {
        let height = self.height;
        self.labels.iter().flatten().find(|other| {
            let ((a0, a1), (b0, b1)) = (label.span_s(), other.span_s());
            a0 < b1
                && b0 < a1
                && label.bottom(height) < other.top(height) - 1e-3 * height
                && other.bottom(height) < label.top(height) - 1e-3 * height
        })
    }
}

/// Where `label` (case `case`'s) goes among the `earlier` ones (and as tall) in `room` under
/// `top`: where it stands, beside its marker, lifted over what it covers, or over the cursor's
/// labels, the first of those that holds and that the other cases' curves run through least;
/// `None` where none holds. (Placed where it held, "peak 0.03282 N m" stood on the baseline's
/// curve on a laptop's moment chart.)
fn place(
    label: &PeakLabel,
    case: usize,
    earlier: &Earlier<'_>,
    top: f64,
    room: &LabelRoom<'_>,
) -> Option<PeakLabel> {
    let height = earlier.height;
    let crossed_s = |candidate: &PeakLabel| room.curves.through(candidate, case, height);
    let as_it_stands =
        (room.holds(label, height) && earlier.covered_by(label).is_none()).then(|| label.clone());
    if let Some(standing) = &as_it_stands
        && crossed_s(standing) <= 0.0
    {
        return as_it_stands;
    }
    let fits = |moved: &PeakLabel| {
        room.holds(moved, height) && earlier.covered_by(moved).is_none() && moved.top(height) <= top
    };
    let beside = [egui::Align::Max, egui::Align::Min, egui::Align::Center].map(|x| PeakLabel {
        anchor: egui::Align2([x, label.anchor.y()]),
        ..label.clone()
    });
    // Lifting past one label or marker can bring it onto another: at most one lift per earlier
    // label and marker, each a strict rise.
    let mut lifted = label.clone();
    for _ in 0..earlier.labels.len() + room.markers.len() {
        let covered_top = earlier
            .covered_by(&lifted)
            .map(|other| other.top(height))
            .or_else(|| {
                room.markers
                    .iter()
                    .find(|marker| marker.under(&lifted, height))
                    .map(|marker| marker.value + marker.half_value)
            });
        let Some(covered_top) = covered_top else {
            break;
        };
        let rise = covered_top - lifted.bottom(height);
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
    // `min_by` keeps the first of equals: where every place is crossed alike, the order above.
    as_it_stands
        .into_iter()
        .chain(
            beside
                .into_iter()
                .chain([lifted])
                .chain(over_cursor)
                .filter(|moved| fits(moved)),
        )
        .map(|candidate| (crossed_s(&candidate), candidate))
        .min_by(|(a, _), (b, _)| a.total_cmp(b))
        .map(|(_, candidate)| candidate)
}

/// The cases' curves as the labels keep off them: each label off every case's curve but its
/// own, which a peak label stands above.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Curves<'a> {
    pub(super) kind: ChartKind,
    /// Every case's samples, in case order: a label's index among the chart's is its case's.
    pub(super) samples: &'a [&'a [Sample]],
    /// Half the widest curve's width, in values, and its width in seconds.
    pub(super) half_width: f64,
    pub(super) stroke_s: f64,
}

impl Curves<'_> {
    /// No curves to keep off.
    #[cfg(test)]
    pub(super) const NONE: Curves<'static> = Curves {
        kind: ChartKind::ForceMagnitude,
        samples: &[],
        half_width: 0.0,
        stroke_s: 0.0,
    };

    /// How long, in seconds, the curves of cases other than `case` run through `label`, lines
    /// `height` tall, widened by a curve's half width (`crossings::time_inside`).
    fn through(&self, label: &PeakLabel, case: usize, height: f64) -> f64 {
        let rectangle = Rectangle {
            time_s: label.span_s(),
            values: (
                label.bottom(height) - self.half_width,
                label.top(height) + self.half_width,
            ),
        };
        self.samples
            .iter()
            .enumerate()
            .filter(|&(other, _)| other != case)
            .map(|(_, samples)| time_inside(self.kind, samples, rectangle, self.stroke_s))
            .sum()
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

/// A peak marker as a box in plot units: its centre and its half width and half height.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct MarkerBox {
    pub(super) time_s: f64,
    pub(super) value: f64,
    pub(super) half_s: f64,
    pub(super) half_value: f64,
}

impl MarkerBox {
    /// Whether `label`, `height` tall, covers any of the marker. A label lifted to the marker's
    /// top may land a rounding under it: a thousandth of a height counts as clear, as a hair
    /// under a height counts as apart between labels.
    fn under(&self, label: &PeakLabel, height: f64) -> bool {
        let (from_s, to_s) = label.span_s();
        let bottom = label.bottom(height);
        let slack = 1e-3 * height;
        from_s < self.time_s + self.half_s
            && to_s > self.time_s - self.half_s
            && bottom < self.value + self.half_value - slack
            && label.top(height) > self.value - self.half_value + slack
    }
}

/// Where a label may go: inside the plot's time range `time_s`, off the cursor's labels, and
/// off every case's peak marker (the markers are drawn over the labels, and a diamond drawn on
/// "peak 0.00365 N m" hid a digit).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LabelRoom<'a> {
    pub(super) time_s: (f64, f64),
    pub(super) cursor: Option<CursorZone>,
    pub(super) markers: &'a [MarkerBox],
    /// What a label is placed off where it can be, but may cross where no place clears it.
    pub(super) curves: Curves<'a>,
}

impl LabelRoom<'_> {
    fn holds(&self, label: &PeakLabel, height: f64) -> bool {
        let (from_s, to_s) = label.span_s();
        let clear_of_markers = !self
            .markers
            .iter()
            .any(|marker| marker.under(label, height));
        let clear_of_cursor = self.cursor.is_none_or(|cursor| {
            let (zone_from, zone_to) = cursor.labels.span_s();
            let bottom = label.bottom(height);
            let apart_in_time = to_s <= zone_from || from_s >= zone_to;
            let apart_in_value =
                bottom >= cursor.high + height || label.top(height) <= cursor.low - height;
            apart_in_time || apart_in_value
        });
        from_s >= self.time_s.0 && to_s <= self.time_s.1 && clear_of_cursor && clear_of_markers
    }
}
