//! The app's side of how each frame is drawn: the 3D view's quality and the page's pixels,
//! chosen from the frames before and from what moves.

use super::OrthoglideApp;
use super::quality::FULL;
use super::quality::page_pixels::{PageDensity, PageFrame};

impl OrthoglideApp {
    /// Chooses this frame's 3D quality and the page's pixels, notes a restored full quality,
    /// and asks for the frames the choices need (`pressed`: a pointer is down).
    pub(super) fn update_drawing_quality(&mut self, ctx: &egui::Context, pressed: bool) {
        let interval_s = self.telemetry.frame_interval_s.last();
        // A press counts as motion from its first frame: a drag only starts once the pointer
        // has travelled a few points, and full-quality frames meanwhile would stall it.
        let moving = self.view.playing || self.viewport.is_dragging() || pressed;
        let lowered_before = self.viewport.quality != FULL;
        let px_per_css_px = ctx
            .input(|i| i.viewport().native_pixels_per_point)
            .unwrap_or(1.0);
        let visible = super::platform::page_visible();
        let recording = self.record.is_recording();
        let at_fewer = super::platform::page_at_fewer_pixels();
        let (now_s, input_moves) = ctx.input(|i| {
            let moves = i.pointer.is_decidedly_dragging()
                || i.smooth_scroll_delta != egui::Vec2::ZERO
                || i.zoom_delta() != 1.0;
            (i.time, moves)
        });
        self.viewport.update_view_quality(interval_s, moving);
        let page = PageFrame {
            interval_s,
            counts: self.view.playing && !recording && visible,
            // The page's pixels follow the view's quality, chosen first.
            view_at_lowest: self.viewport.view_at_lowest(),
            px_per_css_px,
            at_fewer,
            now_s,
            moving: self.view.playing || self.viewport.is_dragging() || input_moves,
            pressed,
            may_change: visible && !recording,
        };
        match self.viewport.update_page_pixels(page) {
            Some(PageDensity::Fewer(fewer)) => super::platform::draw_page_at(ctx, fewer),
            Some(PageDensity::Screen) => super::platform::draw_page_at_screen(ctx),
            None => {}
        }
        if at_fewer {
            super::platform::keep_page_at_its_ratio(ctx);
        }
        if let Some(due_s) = self.viewport.page_pixels_restore_due_in_s(now_s) {
            ctx.request_repaint_after(std::time::Duration::from_secs_f64(due_s));
        }
        if lowered_before && self.viewport.quality == FULL {
            let previous_frame_ms = self.telemetry.frame_ms.last();
            self.telemetry.full_quality_restored =
                self.telemetry
                    .last_frame_time_s
                    .map(|clock_s| super::summary::QualityRestored {
                        frame_clock_s: clock_s,
                        after_previous_frame_ms: interval_s * 1e3,
                        previous_frame_ms,
                    });
        }
        if self.viewport.quality != FULL && !pressed {
            // Released (the drag ends in this very frame, at the drag's quality): the next frame
            // must come to draw the still picture at full quality, whatever else asks for one.
            // Not while pressed: a drag draws when the pointer moves, not every frame.
            ctx.request_repaint();
        }
    }
}
