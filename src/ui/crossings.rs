//! How much of a rectangle of a chart a curve runs through: what keeps a label's words off the
//! curves, and where none can be, puts the curve through as little of them as it can.

use crate::physics::Sample;
use crate::ui::charts::ChartKind;

/// A rectangle of a chart, in plot units: its times and its values.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Rectangle {
    pub(super) time_s: (f64, f64),
    pub(super) values: (f64, f64),
}

/// The times at which a curve's values lie in a band, as intervals in time order, each as long
/// as the curve stays in: worked out once per curve and band, then asked of many places.
#[derive(Debug, Clone, PartialEq, Default)]
pub(super) struct TimesInside {
    intervals: Vec<(f64, f64)>,
}

impl TimesInside {
    /// Where `samples`' curve (as `kind` draws it: straight between samples) lies between
    /// `values`, over `time_s`. Solved on each stretch between two samples, not read at the
    /// samples, so a steep curve that jumps over a band between two samples is in it too.
    pub(super) fn of(
        kind: ChartKind,
        samples: &[Sample],
        time_s: (f64, f64),
        (low, high): (f64, f64),
    ) -> Self {
        let (from_s, to_s) = time_s;
        // Samples are in time order: only the times asked are looked at.
        let first = samples
            .partition_point(|s| s.t_s < from_s)
            .saturating_sub(1);
        let end = (samples.partition_point(|s| s.t_s <= to_s) + 1).min(samples.len());
        let Some(stretches) = samples.get(first..end) else {
            return Self::default();
        };
        let mut intervals: Vec<(f64, f64)> = Vec::new();
        for pair in stretches.windows(2) {
            let (a, b) = (&pair[0], &pair[1]);
            // The stretch's times, cut to those asked: a stretch that only touches them at a
            // sample is the next one's business.
            let (mut start_s, mut stop_s) = (a.t_s.max(from_s), b.t_s.min(to_s));
            let span_s = b.t_s - a.t_s;
            if start_s >= stop_s || span_s <= 0.0 {
                continue;
            }
            let (a_value, b_value) = (kind.magnitude(a), kind.magnitude(b));
            let slope = (b_value - a_value) / span_s;
            if slope == 0.0 {
                if !(low..=high).contains(&a_value) {
                    continue;
                }
            } else {
                let (t_low, t_high) = (
                    a.t_s + (low - a_value) / slope,
                    a.t_s + (high - a_value) / slope,
                );
                start_s = start_s.max(t_low.min(t_high));
                stop_s = stop_s.min(t_low.max(t_high));
                if start_s > stop_s {
                    continue;
                }
            }
            match intervals.last_mut() {
                // Staying in across a sample: one interval.
                Some(last) if start_s <= last.1 => last.1 = last.1.max(stop_s),
                _ => intervals.push((start_s, stop_s)),
            }
        }
        Self { intervals }
    }

    /// How long, in seconds, the curve is in the band within `span_s`, each time it enters
    /// counted at least `stroke_s` (the curve's width in seconds): a steep curve crossing a
    /// label takes its width of the words, not nothing. Zero where it stays out. As a length of
    /// time, a curve that cuts a label's last letter costs less than one lying along its words,
    /// and one that only grazes a label's end costs little.
    pub(super) fn within(&self, (from_s, to_s): (f64, f64), stroke_s: f64) -> f64 {
        let first = self
            .intervals
            .partition_point(|&(_, stop_s)| stop_s < from_s);
        self.intervals[first..]
            .iter()
            .take_while(|&&(start_s, _)| start_s <= to_s)
            .map(|&(start_s, stop_s)| (stop_s.min(to_s) - start_s.max(from_s)).max(stroke_s))
            .sum()
    }
}

/// How long, in seconds, `samples`' curve runs inside `rectangle`, each entry counted at least
/// `stroke_s` (`TimesInside::within`).
pub(super) fn time_inside(
    kind: ChartKind,
    samples: &[Sample],
    rectangle: Rectangle,
    stroke_s: f64,
) -> f64 {
    TimesInside::of(kind, samples, rectangle.time_s, rectangle.values)
        .within(rectangle.time_s, stroke_s)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::test_curves::force_curve;

    const KIND: ChartKind = ChartKind::ForceMagnitude;

    fn rectangle(time_s: (f64, f64), values: (f64, f64)) -> Rectangle {
        Rectangle { time_s, values }
    }

    #[test]
    fn a_steep_line_counts_the_time_it_takes_through_the_values_and_at_least_its_stroke() {
        // |F| = 100 t - 50 from t = 0.5: it crosses 0.2..0.8 N from 0.502 to 0.508 s, between
        // two samples (0.50 and 0.51), none of them inside.
        let steep = force_curve(|t_s| (100.0 * t_s - 50.0).max(0.0));
        let inside =
            |time_s, stroke_s| time_inside(KIND, &steep, rectangle(time_s, (0.2, 0.8)), stroke_s);
        assert!((inside((0.45, 0.55), 0.0) - 0.006).abs() < 1e-9);
        // Cut at 0.505 s, half of it; ending at 0.501 s (0.1 N), none.
        assert!((inside((0.4, 0.505), 0.0) - 0.003).abs() < 1e-9);
        assert_eq!(inside((0.4, 0.501), 0.0), 0.0);
        // A stroke wider than the time inside counts as the stroke.
        assert!((inside((0.45, 0.55), 0.01) - 0.01).abs() < 1e-9);
    }

    #[test]
    fn a_curve_in_and_out_of_a_band_counts_each_entry_once_asked_anywhere() {
        // |F| = 1 + sin(2 pi t) lies in 1.5..2 N for sin(2 pi t) >= 0.5, t in [1/12, 5/12].
        let wave = force_curve(|t_s| 1.0 + (2.0 * std::f64::consts::PI * t_s).sin());
        let inside = TimesInside::of(KIND, &wave, (0.0, 1.0), (1.5, 2.0));
        // Between samples 0.01 apart the drawn line cuts the corners of the sine: within a
        // hundredth of a second at either end.
        let whole = inside.within((0.0, 1.0), 0.0);
        assert!((whole - 1.0 / 3.0).abs() < 0.01, "{whole}");
        // Asked of part of it, the part; of times it never enters, nothing; with a stroke
        // wider than the whole entry, one stroke, not one a stretch.
        let part = inside.within((0.2, 0.3), 0.0);
        assert!((part - 0.1).abs() < 1e-9, "{part}");
        assert_eq!(inside.within((0.5, 0.9), 0.0), 0.0);
        assert!((inside.within((0.0, 1.0), 0.5) - 0.5).abs() < 1e-9);
    }

    #[test]
    fn a_level_line_counts_all_its_time_inside_and_none_outside() {
        let level = force_curve(|_| 1.0);
        let inside = |values| time_inside(KIND, &level, rectangle((0.2, 0.4), values), 0.0);
        assert!((inside((0.9, 1.1)) - 0.2).abs() < 1e-9);
        assert_eq!(inside((1.05, 1.1)), 0.0);
        assert_eq!(
            time_inside(KIND, &[], rectangle((0.2, 0.4), (0.0, 2.0)), 0.0),
            0.0
        );
    }
}
