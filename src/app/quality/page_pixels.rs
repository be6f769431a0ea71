//! The page's own pixels on a screen of more than one device pixel per CSS pixel: drawn at the
//! screen's resolution, unless playback stays very slow with the 3D view already at its lowest
//! quality; then at one pixel per CSS pixel for the rest of the visit.
//!
//! On a software renderer most of such a frame is the page's pixels, not the 3D view's: in
//! presentation playback at 1280x720 on SwiftShader, 1.0 frames/s at two device pixels per CSS
//! pixel against 4.0 at one, the view at half its pixels in both; the switch roughly tripled the
//! frames there (the browser still composites the screen's pixels). Text drawn at one pixel per
//! CSS pixel and stretched is softer, which beats a demo at one frame a second. The switch is
//! kept for the visit: the machine that needed it once needs it again, and each switch makes
//! egui draw its glyphs anew.

/// Frames of playback slower than this (under 6 frames a second) count towards the switch.
const SWITCH_ABOVE_INTERVAL_S: f64 = 1.0 / 6.0;
/// This many such frames in a row, at the lowest quality, make the switch.
const SWITCH_AFTER_FRAMES: u32 = 4;
/// Screens denser than this switch: below it (a browser zoomed to 110 or 125 %) a switch would
/// save a fifth of the pixels or less and blur every letter.
const SWITCH_FROM_PX_PER_CSS_PX: f32 = 1.5;
/// The ratio the page switches to: a device pixel per CSS pixel.
pub(in crate::app) const SWITCHED_PX_PER_CSS_PX: f32 = 1.0;

/// Decides when the page draws fewer pixels than the screen has.
#[derive(Debug, Clone, Default)]
pub(in crate::app) struct PagePixels {
    slow_frames: u32,
    was_counted: bool,
    /// The switch was asked for (it is asked for once, whatever came of it).
    asked: bool,
    /// The screen's device pixels per CSS pixel when the page switched, once it has.
    switched_from: Option<f32>,
}

/// What one frame tells the decision.
#[derive(Debug, Clone, Copy)]
pub(in crate::app) struct PageFrame {
    /// The interval from the frame before.
    pub interval_s: f64,
    /// A frame of continuous drawing that a switch may follow: playback on a visible page, not
    /// recording. A drag draws only when the pointer moves, so its intervals hold idle time; a
    /// hidden page draws once a second whatever the machine; a switch would change a
    /// recording's size halfway.
    pub counts: bool,
    /// The 3D view is at the lowest quality it will take.
    pub view_at_lowest: bool,
    /// The device pixels per CSS pixel the page is drawn at now.
    pub px_per_css_px: f32,
}

impl PagePixels {
    /// Takes this frame's facts; returns the ratio to draw at from the next frame on, on the
    /// one frame that decides it.
    pub(in crate::app) fn update(&mut self, frame: PageFrame) -> Option<f32> {
        // The interval to the first counted frame after others spans whatever came between.
        let measured = std::mem::replace(&mut self.was_counted, frame.counts) && frame.counts;
        let slow = measured && frame.view_at_lowest && frame.interval_s > SWITCH_ABOVE_INTERVAL_S;
        self.slow_frames = if slow { self.slow_frames + 1 } else { 0 };
        let dense = frame.px_per_css_px >= SWITCH_FROM_PX_PER_CSS_PX;
        if !self.asked && dense && self.slow_frames >= SWITCH_AFTER_FRAMES {
            self.asked = true;
            return Some(SWITCHED_PX_PER_CSS_PX);
        }
        None
    }

    /// Notes that the page now draws fewer pixels than a screen of `px_per_css_px` has.
    pub(in crate::app) fn switched(&mut self, px_per_css_px: f32) {
        self.switched_from = Some(px_per_css_px);
    }

    /// The screen's device pixels per CSS pixel when the page switched to fewer, if it has.
    pub(in crate::app) fn switched_from(&self) -> Option<f32> {
        self.switched_from
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(interval_s: f64, counts: bool, view_at_lowest: bool, ratio: f32) -> PageFrame {
        PageFrame {
            interval_s,
            counts,
            view_at_lowest,
            px_per_css_px: ratio,
        }
    }

    /// Feeds `frames` counted frames at the lowest quality; the ratios asked for.
    fn run(pixels: &mut PagePixels, interval_s: f64, frames: usize, ratio: f32) -> Vec<f32> {
        (0..frames)
            .filter_map(|_| pixels.update(frame(interval_s, true, true, ratio)))
            .collect()
    }

    #[test]
    fn a_dense_screen_switches_after_four_very_slow_frames_and_asks_once_only() {
        let mut pixels = PagePixels::default();
        // The first counted frame follows others: its interval is not a frame of playback's.
        assert_eq!(run(&mut pixels, 1.0, 4, 2.0), Vec::<f32>::new());
        assert_eq!(pixels.update(frame(1.0, true, true, 2.0)), Some(1.0));
        // Still slow, and still dense as far as the screen goes: not asked again, whether or
        // not the switch came off.
        assert_eq!(run(&mut pixels, 1.0, 20, 2.0), Vec::<f32>::new());
        assert_eq!(pixels.switched_from(), None, "noted only once it came off");
        pixels.switched(2.0);
        assert_eq!(pixels.switched_from(), Some(2.0));
    }

    #[test]
    fn a_plain_or_zoomed_screen_never_switches_however_slow() {
        for ratio in [1.0, 1.1, 1.25, 1.49] {
            let mut pixels = PagePixels::default();
            assert!(run(&mut pixels, 2.0, 50, ratio).is_empty(), "{ratio}");
        }
        let mut pixels = PagePixels::default();
        assert_eq!(run(&mut pixels, 2.0, 5, 1.5), [1.0]);
    }

    #[test]
    fn only_very_slow_counted_frames_at_the_lowest_quality_count() {
        // 7 frames a second: slow, not very slow.
        let mut pixels = PagePixels::default();
        assert!(run(&mut pixels, 1.0 / 7.0, 50, 3.0).is_empty());
        // While the 3D view can still step down, it does that first; and frames that do not
        // count (a drag, a hidden page, a recording) never add up.
        for (counts, view_at_lowest) in [(true, false), (false, true)] {
            let mut pixels = PagePixels::default();
            for _ in 0..50 {
                let asked = pixels.update(frame(1.0, counts, view_at_lowest, 3.0));
                assert_eq!(asked, None, "counts {counts}, at lowest {view_at_lowest}");
            }
        }
        // A frame that does not count between slow ones breaks the streak, as a faster one does.
        let mut pixels = PagePixels::default();
        for _ in 0..10 {
            for _ in 0..3 {
                assert_eq!(pixels.update(frame(1.0, true, true, 2.0)), None);
            }
            assert_eq!(pixels.update(frame(1.0, false, true, 2.0)), None);
        }
        let mut pixels = PagePixels::default();
        for _ in 0..10 {
            for interval_s in [1.0, 1.0, 1.0, 1.0 / 30.0] {
                assert_eq!(pixels.update(frame(interval_s, true, true, 2.0)), None);
            }
        }
    }
}
