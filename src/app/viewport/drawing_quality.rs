//! How the view and the page are drawn this frame: the 3D view's quality steps, and the page's
//! pixels on a dense screen, both chosen from the frames before.

use super::Viewport;
use crate::app::quality::page_pixels::{PageDensity, PageFrame};

impl Viewport {
    /// Chooses this frame's 3D quality from the last frame's interval (`moving`: a frame of
    /// motion for the view).
    pub(in crate::app) fn update_view_quality(&mut self, interval_s: f64, moving: bool) {
        self.quality = self.control.update(interval_s, moving);
    }

    /// The 3D view is at the lowest quality it will take, as this frame's step left it.
    pub(in crate::app) fn view_at_lowest(&self) -> bool {
        self.control.at_lowest()
    }

    /// Chooses the page's pixels from `page`: returns the pixels the page should be drawn at
    /// from now on, on a frame that changes them.
    pub(in crate::app) fn update_page_pixels(&mut self, page: PageFrame) -> Option<PageDensity> {
        self.page_pixels.update(page)
    }

    /// How long from `now_s` until the page, still and drawn at fewer pixels than the screen
    /// has, is due back at the screen's.
    pub(in crate::app) fn page_pixels_restore_due_in_s(&self, now_s: f64) -> Option<f64> {
        self.page_pixels.restore_due_in_s(now_s)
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
