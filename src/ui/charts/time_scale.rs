//! One time scale for the charts of a row: each labels its time axis by the narrowest plot's
//! scale of the frame before, so that charts sharing a time axis label the same instants.

use super::TimeAxis;

/// The narrowest time axis of the charts drawn in the last frame, and of those drawn so far in
/// this one, in points per second.
#[derive(Debug, Default, Clone, Copy, PartialEq)]
pub struct SharedTimeScale {
    last_frame_pt_per_s: Option<f64>,
    this_frame_pt_per_s: Option<f64>,
}

impl SharedTimeScale {
    /// The scale this frame's charts label their time axes by (`Chart::time_scale_pt_per_s`).
    pub fn pt_per_s(&self) -> Option<f64> {
        self.last_frame_pt_per_s
    }

    /// Counts a chart drawn this frame, whose time axis is `axis`.
    pub fn saw(&mut self, axis: &TimeAxis) {
        let pt_per_s = axis.pt_per_s();
        if pt_per_s.is_finite() && pt_per_s > 0.0 {
            let least = self
                .this_frame_pt_per_s
                .map_or(pt_per_s, |l| l.min(pt_per_s));
            self.this_frame_pt_per_s = Some(least);
        }
    }

    /// Ends the frame: the narrowest seen becomes the next frame's scale. Whether it moved by
    /// more than a thousandth, in which case the next frame must be drawn, or a screen at rest
    /// would keep labels by the old scale.
    pub fn end_frame(&mut self) -> bool {
        let (now, before) = (self.this_frame_pt_per_s.take(), self.last_frame_pt_per_s);
        self.last_frame_pt_per_s = now;
        match (now, before) {
            (Some(now), Some(before)) => (now - before).abs() > 1e-3 * before,
            (now, before) => now.is_some() != before.is_some(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn axis(width_pt: f32, duration_s: f64) -> TimeAxis {
        TimeAxis {
            left_x: 100.0,
            right_x: 100.0 + width_pt,
            middle_y: 50.0,
            plot_height: 100.0,
            start_s: 0.0,
            end_s: duration_s,
        }
    }

    #[test]
    fn the_narrowest_of_a_frame_labels_the_next_and_a_change_asks_for_it() {
        let mut scale = SharedTimeScale::default();
        assert_eq!(scale.pt_per_s(), None);
        // 251 and 263 points over 3 s: the first is the narrowest.
        scale.saw(&axis(263.0, 3.0));
        scale.saw(&axis(251.0, 3.0));
        assert_eq!(scale.pt_per_s(), None, "not before the frame ends");
        assert!(scale.end_frame(), "none before, one now");
        assert!((scale.pt_per_s().unwrap() - 251.0 / 3.0).abs() < 1e-9);
        // The same row again: settled, nothing more to draw.
        scale.saw(&axis(251.0, 3.0));
        scale.saw(&axis(263.0, 3.0));
        assert!(!scale.end_frame());
        // A zoom to the first second: three times the points per second, a frame asked for.
        scale.saw(&axis(251.0, 1.0));
        assert!(scale.end_frame());
        assert!((scale.pt_per_s().unwrap() - 251.0).abs() < 1e-9);
        // A plot of no duration says nothing; a frame with no chart forgets the scale.
        scale.saw(&axis(251.0, 0.0));
        assert!(scale.end_frame());
        assert_eq!(scale.pt_per_s(), None);
    }
}
