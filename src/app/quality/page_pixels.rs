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
mod tests;
