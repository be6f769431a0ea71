//! How the view and the page are drawn this frame: the 3D view's quality steps, and the page's
//! pixels on a dense screen, both chosen from the frames before.

use super::Viewport;
use crate::app::quality::page_pixels::PageFrame;

impl Viewport {
    /// Chooses this frame's quality from the last frame's interval. On a page drawn at
    /// `px_per_css_px`, in a frame that `counts` towards it (`PageFrame::counts`), returns the
    /// fewer it should be drawn at from now on, if it should.
    pub(in crate::app) fn update_quality(
        &mut self,
        interval_s: f64,
        moving: bool,
        counts: bool,
        px_per_css_px: f32,
    ) -> Option<f32> {
        self.quality = self.control.update(interval_s, moving);
        self.page_pixels.update(PageFrame {
            interval_s,
            counts,
            view_at_lowest: self.control.at_lowest(),
            px_per_css_px,
        })
    }

    /// Notes that the page now draws fewer pixels than a screen of `px_per_css_px` has.
    pub(in crate::app) fn page_pixels_switched(&mut self, px_per_css_px: f32) {
        self.page_pixels.switched(px_per_css_px);
    }

    /// The screen's device pixels per CSS pixel when the page switched to fewer, if it has.
    pub(in crate::app) fn page_pixels_switched_from(&self) -> Option<f32> {
        self.page_pixels.switched_from()
    }

    /// The latest try of each step down in render scale.
    pub(in crate::app) fn quality_trials(&self) -> Vec<crate::app::StepTrial> {
        self.control.trials().collect()
    }
}
