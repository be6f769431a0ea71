//! The page's own pixels on a screen of more than one device pixel per CSS pixel: drawn at the
//! screen's resolution, unless playback stays very slow with the 3D view already at its lowest
//! quality; from then on at one pixel per CSS pixel while the picture moves, and at the
//! screen's pixels again once it has been still for a moment.
//!
//! On a software renderer most of such a frame is the page's pixels, not the 3D view's: in
//! presentation playback at 1280x720 on SwiftShader, 1.0 frames/s at two device pixels per CSS
//! pixel against 4.0 at one, the view at half its pixels in both; the switch roughly tripled the
//! frames there (the browser still composites the screen's pixels). Text drawn at one pixel per
//! CSS pixel and stretched is softer, which beats a demo at one frame a second, but not a
//! paused picture that a lecturer talks over: a still frame is drawn once, so it may take its
//! time. The machine that was too slow once is taken to be too slow again: the next playback
//! or drag switches at once, without the four slow frames. Each switch makes egui draw its
//! glyphs anew and costs a slow frame, so the picture must be still for `RESTORE_AFTER_STILL_S`
//! first.

/// Frames of playback slower than this (under 6 frames a second) count towards the switch.
const SWITCH_ABOVE_INTERVAL_S: f64 = 1.0 / 6.0;
/// This many such frames in a row, at the lowest quality, make the switch.
const SWITCH_AFTER_FRAMES: u32 = 4;
/// Screens denser than this switch: below it (a browser zoomed to 110 or 125 %) a switch would
/// save a fifth of the pixels or less and blur every letter.
const SWITCH_FROM_PX_PER_CSS_PX: f32 = 1.5;
/// The ratio the page switches to: a device pixel per CSS pixel.
const SWITCHED_PX_PER_CSS_PX: f32 = 1.0;
/// A picture still this long is drawn at the screen's pixels again: much longer than the pause
/// between two drags of a handle or a pause and a play, since the first frame of motion after
/// it is drawn at the screen's pixels (2.4 s of two frames in the e2e test on SwiftShader);
/// about what a lecturer takes to talk over a paused picture.
const RESTORE_AFTER_STILL_S: f64 = 10.0;
/// A change asked for is not asked for again sooner than this: it comes after the frame is
/// painted, and a page that refused it would otherwise be asked on every frame.
const ASK_AGAIN_AFTER_S: f64 = 2.0;

/// The pixels the page is to be drawn at from the next frame on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(in crate::app) enum PageDensity {
    /// Fewer than the screen has: this many device pixels per CSS pixel.
    Fewer(f32),
    /// The screen's own.
    Screen,
}

/// Decides when the page draws fewer pixels than the screen has.
#[derive(Debug, Clone, Default)]
pub(in crate::app) struct PagePixels {
    slow_frames: u32,
    was_counted: bool,
    /// The screen's device pixels per CSS pixel when the first switch was asked for (it is
    /// asked for once, whatever came of it).
    asked_from: Option<f32>,
    /// The same, once the page has been seen drawn at fewer pixels.
    switched_from: Option<f32>,
    /// Since when the picture has been still (on the frame clock), while it is.
    still_since_s: Option<f64>,
    /// The latest change asked for, and when.
    last_asked: Option<(PageDensity, f64)>,
    /// The latest frame's `at_fewer` and `may_change`, for `restore_due_in_s`.
    at_fewer: bool,
    may_change: bool,
}

/// What one frame tells the decision.
#[derive(Debug, Clone, Copy)]
pub(in crate::app) struct PageFrame {
    /// The interval from the frame before.
    pub interval_s: f64,
    /// A frame of continuous drawing that the first switch may follow: playback on a visible
    /// page, not recording. A drag draws only when the pointer moves, so its intervals hold
    /// idle time; a hidden page draws once a second whatever the machine.
    pub counts: bool,
    /// The 3D view is at the lowest quality it will take.
    pub view_at_lowest: bool,
    /// The device pixels per CSS pixel the page is drawn at now.
    pub px_per_css_px: f32,
    /// The page is drawn at fewer pixels than the screen has, as the platform reports it (not
    /// from the ratio: the screen's own may have changed since, with the window moved to
    /// another screen or the browser zoomed).
    pub at_fewer: bool,
    /// The frame clock.
    pub now_s: f64,
    /// The picture moves: playback, a drag of anything (a handle, the camera, the chart's
    /// time, a slider), a scroll or a pinch.
    pub moving: bool,
    /// A pointer is down: a press that may become a drag keeps the pixels as they are.
    pub pressed: bool,
    /// The page may change its pixels now: it is visible and not recording (a change would
    /// change a recording's size halfway).
    pub may_change: bool,
}

impl PagePixels {
    /// Takes this frame's facts; returns the pixels to draw at from the next frame on, on a
    /// frame that decides a change.
    pub(in crate::app) fn update(&mut self, frame: PageFrame) -> Option<PageDensity> {
        // The interval to the first counted frame after others spans whatever came between.
        let measured = std::mem::replace(&mut self.was_counted, frame.counts) && frame.counts;
        let slow = measured && frame.view_at_lowest && frame.interval_s > SWITCH_ABOVE_INTERVAL_S;
        self.slow_frames = if slow { self.slow_frames + 1 } else { 0 };
        self.still_since_s = if frame.moving || frame.pressed {
            None
        } else {
            Some(self.still_since_s.unwrap_or(frame.now_s))
        };
        (self.at_fewer, self.may_change) = (frame.at_fewer, frame.may_change);
        if frame.at_fewer && self.switched_from.is_none() {
            self.switched_from = self.asked_from;
        }
        if self.switched_from.is_none() {
            let dense = frame.px_per_css_px >= SWITCH_FROM_PX_PER_CSS_PX;
            if self.asked_from.is_none() && dense && self.slow_frames >= SWITCH_AFTER_FRAMES {
                self.asked_from = Some(frame.px_per_css_px);
                let change = PageDensity::Fewer(SWITCHED_PX_PER_CSS_PX);
                self.last_asked = Some((change, frame.now_s));
                return Some(change);
            }
            return None;
        }
        if !frame.may_change {
            return None;
        }
        let change = if frame.at_fewer {
            let still_s = frame.now_s - self.still_since_s?;
            (still_s >= RESTORE_AFTER_STILL_S).then_some(PageDensity::Screen)?
        } else if frame.moving {
            PageDensity::Fewer(SWITCHED_PX_PER_CSS_PX)
        } else {
            return None;
        };
        let asked_lately = self
            .last_asked
            .is_some_and(|(asked, at_s)| asked == change && frame.now_s - at_s < ASK_AGAIN_AFTER_S);
        if asked_lately {
            return None;
        }
        self.last_asked = Some((change, frame.now_s));
        Some(change)
    }

    /// The screen's device pixels per CSS pixel when the page first switched to fewer, if it
    /// has.
    pub(in crate::app) fn switched_from(&self) -> Option<f32> {
        self.switched_from
    }

    /// How long from `now_s` until a still picture drawn at fewer pixels is due back at the
    /// screen's, as of the latest frame: for a frame to come then. `None` where none is due
    /// (moving, at the screen's pixels, or not to be changed now).
    pub(in crate::app) fn restore_due_in_s(&self, now_s: f64) -> Option<f64> {
        self.switched_from?;
        let still_s = now_s - self.still_since_s?;
        // A restore asked for and not come waits its turn to be asked again.
        let again_in_s = match self.last_asked {
            Some((PageDensity::Screen, at_s)) => ASK_AGAIN_AFTER_S - (now_s - at_s),
            _ => 0.0,
        };
        let due_in_s = (RESTORE_AFTER_STILL_S - still_s).max(again_in_s);
        (self.at_fewer && self.may_change).then_some(due_in_s.max(0.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A frame of playback (or not) at the lowest quality or not, at the screen's pixels.
    fn frame(interval_s: f64, counts: bool, view_at_lowest: bool, ratio: f32) -> PageFrame {
        PageFrame {
            interval_s,
            counts,
            view_at_lowest,
            px_per_css_px: ratio,
            at_fewer: false,
            now_s: 0.0,
            moving: counts,
            pressed: false,
            may_change: true,
        }
    }

    /// Feeds `frames` counted frames at the lowest quality; the changes asked for.
    fn run(pixels: &mut PagePixels, interval_s: f64, frames: usize, ratio: f32) -> Vec<f32> {
        (0..frames)
            .filter_map(|_| pixels.update(frame(interval_s, true, true, ratio)))
            .map(|change| match change {
                PageDensity::Fewer(ratio) => ratio,
                PageDensity::Screen => f32::NAN,
            })
            .collect()
    }

    #[test]
    fn a_dense_screen_switches_after_four_very_slow_frames_and_asks_once_only() {
        let mut pixels = PagePixels::default();
        // The first counted frame follows others: its interval is not a frame of playback's.
        assert_eq!(run(&mut pixels, 1.0, 4, 2.0), Vec::<f32>::new());
        assert_eq!(
            pixels.update(frame(1.0, true, true, 2.0)),
            Some(PageDensity::Fewer(1.0))
        );
        // The switch did not come off: still slow and dense, but not asked again, and not
        // noted.
        assert_eq!(run(&mut pixels, 1.0, 20, 2.0), Vec::<f32>::new());
        assert_eq!(pixels.switched_from(), None, "noted only once it came off");
        // Once the page is seen at fewer pixels, the screen's ratio when it was asked is noted.
        let switched = PageFrame {
            px_per_css_px: 1.0,
            at_fewer: true,
            ..frame(1.0, true, true, 2.0)
        };
        assert_eq!(pixels.update(switched), None);
        assert_eq!(
            pixels.switched_from(),
            Some(2.0),
            "the screen's, not the page's"
        );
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

    /// A frame of a page that switched from a 2x screen, drawn at fewer pixels or not.
    fn after_switch(now_s: f64, at_fewer: bool, moving: bool, pressed: bool) -> PageFrame {
        PageFrame {
            now_s,
            moving,
            pressed,
            at_fewer,
            px_per_css_px: if at_fewer { 1.0 } else { 2.0 },
            ..frame(0.05, false, true, 2.0)
        }
    }

    /// A page seen at fewer pixels after its first switch, at 0 s.
    fn switched_page() -> PagePixels {
        let mut pixels = PagePixels::default();
        assert_eq!(run(&mut pixels, 1.0, 5, 2.0), [1.0]);
        assert_eq!(pixels.update(after_switch(0.0, true, true, false)), None);
        assert_eq!(pixels.switched_from(), Some(2.0));
        pixels
    }

    const STILL_S: f64 = RESTORE_AFTER_STILL_S;

    #[test]
    fn a_switched_page_takes_the_screens_pixels_back_once_still_and_leaves_them_when_moving() {
        let mut pixels = switched_page();
        // Playing at fewer pixels: nothing to change, nothing due.
        for step in 0..20 {
            let now_s = 0.25 * f64::from(step);
            assert_eq!(pixels.update(after_switch(now_s, true, true, false)), None);
            assert_eq!(pixels.restore_due_in_s(now_s), None);
        }
        // Paused at 5 s: still, but not yet for long enough.
        let paused_s = 5.0;
        for still_s in [0.0, 0.5, 1.0, STILL_S - 0.01] {
            let now_s = paused_s + still_s;
            assert_eq!(pixels.update(after_switch(now_s, true, false, false)), None);
            let due_s = pixels.restore_due_in_s(now_s).expect("due");
            assert!(
                (due_s - (STILL_S - still_s)).abs() < 1e-9,
                "{now_s}: {due_s}"
            );
        }
        let restored_s = paused_s + STILL_S;
        assert_eq!(
            pixels.update(after_switch(restored_s, true, false, false)),
            Some(PageDensity::Screen)
        );
        // Not asked again while the change comes, nor due once it has.
        let coming = after_switch(restored_s + 0.1, true, false, false);
        assert_eq!(pixels.update(coming), None);
        let come_s = restored_s + 1.0;
        assert_eq!(
            pixels.update(after_switch(come_s, false, false, false)),
            None
        );
        assert_eq!(pixels.restore_due_in_s(come_s), None);
        // A press alone (a click on a button) keeps the screen's pixels; a drag or playback
        // goes back to fewer at once, without four slow frames.
        let pressed_s = restored_s + 1.5;
        assert_eq!(
            pixels.update(after_switch(pressed_s, false, false, true)),
            None
        );
        assert_eq!(
            pixels.update(after_switch(pressed_s + 0.1, false, true, true)),
            Some(PageDensity::Fewer(1.0))
        );
        let coming = after_switch(pressed_s + 0.2, false, true, true);
        assert_eq!(pixels.update(coming), None);
        // Released: still from then on, back at the screen's pixels a still moment later.
        let released_s = pressed_s + 0.5;
        assert_eq!(
            pixels.update(after_switch(released_s, true, false, false)),
            None
        );
        let almost_s = released_s + STILL_S - 0.1;
        assert_eq!(
            pixels.update(after_switch(almost_s, true, false, false)),
            None
        );
        assert_eq!(
            pixels.update(after_switch(released_s + STILL_S, true, false, false)),
            Some(PageDensity::Screen)
        );
    }

    #[test]
    fn a_press_a_hidden_page_or_a_recording_holds_the_pixels_as_they_are() {
        let mut pixels = switched_page();
        // Held down for minutes (a press that never became a drag): no restore.
        for step in 0..100 {
            let now_s = f64::from(step);
            assert_eq!(pixels.update(after_switch(now_s, true, false, true)), None);
            assert_eq!(pixels.restore_due_in_s(now_s), None);
        }
        // Released at 100 s, then still past the restore's time, but hidden or recording:
        // nothing asked and no frame due, where the same frames on a page that may change ask
        // for the screen's pixels.
        let at_fewer_still = |now_s, may_change| PageFrame {
            may_change,
            ..after_switch(now_s, true, false, false)
        };
        let mut held = pixels.clone();
        for (now_s, asked) in [
            (100.0, None),
            (100.0 + STILL_S + 1.0, Some(PageDensity::Screen)),
        ] {
            assert_eq!(pixels.update(at_fewer_still(now_s, true)), asked, "{now_s}");
            assert_eq!(held.update(at_fewer_still(now_s, false)), None, "{now_s}");
            assert_eq!(held.restore_due_in_s(now_s), None, "no frame loop: {now_s}");
        }
        // Nor does playback there take the page to fewer pixels.
        let mut held = switched_page();
        let restored = PageFrame {
            may_change: false,
            ..after_switch(300.0, false, true, false)
        };
        assert_eq!(held.update(restored), None);
        let mut free = switched_page();
        let restored = after_switch(300.0, false, true, false);
        assert_eq!(free.update(restored), Some(PageDensity::Fewer(1.0)));
        // A page that never switched never restores, however still.
        let mut pixels = PagePixels::default();
        for step in 0..10 {
            let now_s = 10.0 * f64::from(step);
            assert_eq!(
                pixels.update(after_switch(now_s, false, false, false)),
                None
            );
            assert_eq!(pixels.restore_due_in_s(now_s), None);
        }
    }

    #[test]
    fn a_refused_change_is_asked_again_every_two_seconds_not_every_frame() {
        let mut pixels = switched_page();
        // The page stays at fewer pixels whatever is asked: the still picture's restore is
        // asked once it is due, then every two seconds, not on the frames between.
        let asked: Vec<f64> = (0..=(4.0 * (STILL_S + 5.0)) as u32)
            .map(|step| 0.25 * f64::from(step))
            .filter(|&now_s| {
                pixels
                    .update(after_switch(now_s, true, false, false))
                    .is_some()
            })
            .collect();
        assert_eq!(asked, [STILL_S, STILL_S + 2.0, STILL_S + 4.0]);
        // A frame is asked for when the next try is due, not before (no frame loop).
        let due_s = pixels.restore_due_in_s(STILL_S + 5.0).expect("still due");
        assert!((due_s - 1.0).abs() < 1e-9, "{due_s}");
    }

    #[test]
    fn a_screen_whose_ratio_changed_is_not_asked_to_restore_once_restored() {
        // Switched on a 2x screen, then moved to a 1x one and restored there: the page's
        // ratio is below the one noted, but it is at the screen's pixels, and stays there.
        let mut pixels = switched_page();
        let on_plain_screen = |now_s| PageFrame {
            px_per_css_px: 1.0,
            ..after_switch(now_s, false, false, false)
        };
        for step in 0..100 {
            let now_s = 1.0 + f64::from(step);
            assert_eq!(pixels.update(on_plain_screen(now_s)), None, "{now_s}");
            assert_eq!(pixels.restore_due_in_s(now_s), None, "{now_s}");
        }
    }
}
