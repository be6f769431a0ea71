//! Which arrangement of panels the window gets, and where things ended up on screen.

use super::summary::HandlePositions;
use crate::ui::charts::TimeAxis;

/// The parameter panel's least width in the wide layout, in points.
pub(super) const CONTROLS_MIN_PT: f32 = 330.0;

/// The explanation panel's width in the wide layout, in points, as it opens.
pub(super) const TEACHING_PT: f32 = 320.0;

/// The narrowest the explanation panel may be dragged, in points.
pub(super) const TEACHING_MIN_PT: f32 = 200.0;

/// The least width of the wide layout's middle (the 3D view, the playback row and three charts
/// side by side), in points. At 420 pt, beside the parameters of a 768 px tablet held upright,
/// the playback row ran 46 pt off the window; at 470 pt its time slider was a stub.
pub(super) const CENTRAL_MIN_PT: f32 = 540.0;

/// Below this width (CSS pixels) the panels fold away and the 3D view and charts stack: where
/// the parameters and the middle do not both fit. Phones and tablets held upright (768 to
/// 834 px) get the stack; a point is a CSS pixel outside presentation mode.
pub(super) const NARROW_BELOW_CSS_PX: f32 = CONTROLS_MIN_PT + CENTRAL_MIN_PT;

/// Below this height (CSS pixels) the panels fold away too, and the charts stand beside the 3D
/// view: a phone on its side. At 932x430 the wide layout left the view a 120 px strip.
pub(super) const SHORT_BELOW_CSS_PX: f32 = 520.0;

/// How visible a scroll handle is at rest on a touch screen's layout (egui's floating bars
/// show only under a hovering pointer).
const NARROW_DORMANT_SCROLL_OPACITY: f32 = 0.6;

/// The least height of a control on a phone on its side, in points, from 416 px of height up
/// (less below, where the charts beside the view would be left too short).
const PHONE_ON_ITS_SIDE_CONTROL_PT: f32 = 32.0;

/// A window (a projector's, a phone's on its side) at least this much wider than tall gets its
/// charts beside the 3D view.
const CHART_BESIDE_ASPECT: f32 = 1.4;

/// The width, in points, that presentation's zoom leaves at the least where it zooms at all: a
/// 4:3 projector's (1024x768 at its zoom of 1.6). A window narrower than this gets no zoom.
const PRESENTATION_ZOOM_LEAST_WIDTH_PT: f32 = 640.0;

/// A projector's small text, in points (`Layout::small_text_pt`).
pub(super) const PRESENTATION_SMALL_TEXT_PT: f32 = 12.5;

/// From this width a narrow window held upright is a tablet's, whose charts span its width.
const TABLET_FROM_CSS_PX: f32 = 600.0;

/// The arrangement of the window.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Layout {
    /// Parameters left, 3D view in the middle, charts below.
    Wide,
    /// A phone or a tablet held upright: the 3D view above the charts, the parameters in a
    /// drawer.
    Narrow,
    /// A projector: large type, the 3D view and one chart (the force, or the moment).
    Presentation,
}

impl Layout {
    /// The layout for a window of `(width, height)` CSS pixels.
    pub(super) fn choose((width_css_px, height_css_px): (f32, f32), presentation: bool) -> Self {
        if presentation {
            Layout::Presentation
        } else if width_css_px < NARROW_BELOW_CSS_PX || height_css_px < SHORT_BELOW_CSS_PX {
            Layout::Narrow
        } else {
            Layout::Wide
        }
    }

    /// egui's small text style, in points, in a window of `(width, height)` CSS pixels. On a
    /// projector it is body-sized, since the charts' peak and cursor labels use it (at egui's
    /// 9 pt they were 20 px at 1080p, 13.5 px at 720p; now 28 px and 19 px). Elsewhere a little
    /// over egui's 9 pt, at which a newcomer found the charts' values too small to read; on a
    /// tablet held upright, whose charts span its width, a little more (a review read its
    /// labels as about 10 px under a 26 pt headline). Not on a phone: there the larger labels
    /// found no place off the curves of its short charts.
    pub(super) fn small_text_pt(self, window_css_px: (f32, f32)) -> f32 {
        let tablet_upright =
            window_css_px.0 >= TABLET_FROM_CSS_PX && !Self::chart_fits_beside(window_css_px);
        match self {
            Layout::Presentation => PRESENTATION_SMALL_TEXT_PT,
            Layout::Narrow if tablet_upright => 12.0,
            Layout::Wide | Layout::Narrow => 10.5,
        }
    }

    /// The least height of a button, field or checkbox row, in points, in a window of
    /// `(width, height)` CSS pixels: on a phone held upright a finger's width (at egui's 20 pt a
    /// newcomer kept missing them), less on a short one, down to egui's own, since 40 pt rows
    /// under the 3D view left it a 90 px strip at 360 px. On its side the phone has the charts
    /// beside the view, whose height the rows no longer take: up to 32 pt there. Presenting on
    /// a phone or a tablet held upright, as tall on screen as its own bar (in points, less the
    /// presentation's zoom): Pause, |F| and |M| were half the height of the phone's Play. (Not
    /// in a small window on its side, which may be a projector's 640x360 as well as a phone's:
    /// there the rows would take the view's height.)
    pub(super) fn control_height_pt(self, (width_css_px, height_css_px): (f32, f32)) -> f32 {
        let default_pt = egui::style::Spacing::default().interact_size.y;
        match self {
            Layout::Presentation
                if height_css_px > width_css_px && width_css_px < NARROW_BELOW_CSS_PX =>
            {
                let window = (width_css_px, height_css_px);
                Layout::Narrow.control_height_pt(window) / self.zoom_factor(window)
            }
            Layout::Narrow if Self::chart_fits_beside((width_css_px, height_css_px)) => {
                (height_css_px / 13.0).clamp(default_pt, PHONE_ON_ITS_SIDE_CONTROL_PT)
            }
            Layout::Narrow => (height_css_px / 21.0).clamp(default_pt, 40.0),
            Layout::Wide | Layout::Presentation => default_pt,
        }
    }

    /// Whether the wide layout has room, in a window `width_pt` wide, for the explanation
    /// beside the parameters; without it the explanation takes the parameters' place while it
    /// is open (at 1024 px, beside both, the middle was 340 pt and its charts ran under it).
    pub(super) fn teaching_fits_beside_controls(width_pt: f32) -> bool {
        width_pt >= CONTROLS_MIN_PT + TEACHING_PT + CENTRAL_MIN_PT
    }

    /// Whether presentation mode puts its chart, and a phone its charts, beside the 3D view
    /// rather than below it, in a window of `(width, height)` (CSS pixels or points: only the
    /// aspect counts): on a wide screen (16:9 projectors, a phone on its side). Below, the chart
    /// left the view a strip about four times as wide as tall (a 95 px one at 640x360), the robot
    /// small in the middle of empty floor.
    pub(super) fn chart_fits_beside((width, height): (f32, f32)) -> bool {
        width > CHART_BESIDE_ASPECT * height
    }

    /// egui's zoom: presentation text grows with the screen's height, so a 1080p projector gets
    /// the type a 720p one does, scaled (body text about 28 px there, nothing under 24 px). But
    /// never so far that the window is left narrower than a 4:3 projector's 640 pt: by its height
    /// alone a phone held upright (390x844) got a zoom of 1.76, 222 pt of width, and the
    /// headline, the 3D view and the chart ran off its right edge.
    pub(super) fn zoom_factor(self, (width_css_px, height_css_px): (f32, f32)) -> f32 {
        match self {
            Layout::Presentation => (1.5 * height_css_px / 720.0)
                .min(width_css_px / PRESENTATION_ZOOM_LEAST_WIDTH_PT)
                .clamp(1.0, 4.0),
            Layout::Wide | Layout::Narrow => 1.0,
        }
    }

    /// Sets egui's small text, least control height, scroll bars and zoom for this layout in a window of
    /// `(width, height)` CSS pixels; called every frame, it writes only what differs.
    pub(super) fn apply_text_and_controls(self, ctx: &egui::Context, window_css_px: (f32, f32)) {
        let small_pt = self.small_text_pt(window_css_px);
        let small = egui::TextStyle::Small;
        let small_now = ctx
            .global_style()
            .text_styles
            .get(&small)
            .map(|font| font.size);
        if small_now != Some(small_pt) {
            ctx.all_styles_mut(|style| {
                style
                    .text_styles
                    .insert(small.clone(), egui::FontId::proportional(small_pt));
            });
        }
        let control_height_pt = self.control_height_pt(window_css_px);
        if ctx.global_style().spacing.interact_size.y != control_height_pt {
            ctx.all_styles_mut(|style| style.spacing.interact_size.y = control_height_pt);
        }
        // A finger never hovers: egui's floating scroll bars, unseen until hovered, left a phone
        // no sign that more charts lie below the first. A faint handle shows where one scrolls.
        let dormant_opacity = match self {
            Layout::Narrow => NARROW_DORMANT_SCROLL_OPACITY,
            Layout::Wide | Layout::Presentation => 0.0,
        };
        if ctx.global_style().spacing.scroll.dormant_handle_opacity != dormant_opacity {
            ctx.all_styles_mut(|style| {
                style.spacing.scroll.dormant_handle_opacity = dormant_opacity
            });
        }
        let zoom = self.zoom_factor(window_css_px);
        if (ctx.zoom_factor() - zoom).abs() > 1e-3 {
            ctx.set_zoom_factor(zoom);
        }
    }
}

/// `[x, y, width, height]` in CSS pixels, as `summary()` reports rectangles.
pub(super) type CssRect = [f32; 4];

/// Converts an egui rectangle (points) to CSS pixels: a point is `zoom` CSS pixels.
pub(super) fn css_rect(rect: egui::Rect, zoom: f32) -> CssRect {
    [
        rect.min.x * zoom,
        rect.min.y * zoom,
        rect.width() * zoom,
        rect.height() * zoom,
    ]
}

/// The window's arrangement, the panels that are open, and where things ended up.
#[derive(Debug, Clone)]
pub(super) struct Screen {
    /// The arrangement this frame, chosen from the window's width and presentation mode.
    pub(super) layout: Layout,
    /// In presentation, the chart is beside the 3D view this frame (else below it).
    pub(super) chart_beside: bool,
    /// The layout the camera was last framed for, and the points the hint covered at the
    /// view's top then (phones are framed on arrival, and again once the hint has gone).
    pub(super) framed_for: Option<(Layout, i32)>,
    /// How far down the view the first-look hint reaches on a phone, in points (0 elsewhere,
    /// or once dismissed), as last drawn.
    pub(super) hint_cover_pt: f32,
    /// Where the parts are, for `summary()`.
    pub(super) report: LayoutReport,
    /// Where they were in the frame before, to tell a layout still moving from one at rest.
    pub(super) report_before: LayoutReport,
    /// The first-look hint over the 3D view, until dismissed.
    pub(super) show_hint: bool,
    /// The 3D key folded or open by the user's choice; `None` follows the view's height.
    pub(super) legend_open: Option<bool>,
    /// This frame's key stands in the parameters panel, under its last row (where the panel
    /// had that much room left), and not over the 3D view.
    pub(super) key_in_panel: bool,
    /// The parameters drawer of the narrow layout.
    pub(super) drawer_open: bool,
    /// The explanation panel.
    pub(super) show_teaching: bool,
    /// This frame's refusal is written under its field, in sight, in the panel.
    pub(super) refusal_beside_field: bool,
}

impl Default for Screen {
    fn default() -> Self {
        Self {
            layout: Layout::Wide,
            chart_beside: false,
            framed_for: None,
            hint_cover_pt: 0.0,
            report: LayoutReport::default(),
            report_before: LayoutReport::default(),
            show_hint: true,
            legend_open: None,
            key_in_panel: false,
            drawer_open: false,
            show_teaching: false,
            refusal_beside_field: false,
        }
    }
}

/// Where the parts of the app are on screen, for tests and tools.
#[derive(Debug, Clone, Default)]
pub(super) struct LayoutReport {
    /// The 3D view.
    pub(super) viewport_px: Option<CssRect>,
    /// The charts (all of them), where shown.
    pub(super) charts_px: Option<CssRect>,
    /// The *Map* tab's plot square, when shown.
    pub(super) map_plot_px: Option<CssRect>,
    /// The *Map* tab's payload or duration chart's plot frame, when shown.
    pub(super) sweep_plot_px: Option<CssRect>,
    /// The *Record* button, when shown.
    pub(super) record_button_px: Option<CssRect>,
    /// The *Presentation* button, when shown in the bar.
    pub(super) presentation_button_px: Option<CssRect>,
    /// The screen bounding box of the moving robot (sliders, legs, platform).
    pub(super) robot_px: Option<CssRect>,
    /// The target handles, in CSS pixels.
    pub(super) handles: HandlePositions,
    /// The |F| chart's time axis, or presentation's one chart's, in CSS pixels.
    pub(super) chart_time_axis: Option<TimeAxis>,
}

impl LayoutReport {
    /// Whether the panels, the view and the charts are where they were in `before`. The robot
    /// and the handles are left out: they move with the playback and the camera, which ask for
    /// their own frames.
    pub(super) fn same_places_as(&self, before: &Self) -> bool {
        self.viewport_px == before.viewport_px
            && self.charts_px == before.charts_px
            && self.map_plot_px == before.map_plot_px
            && self.record_button_px == before.record_button_px
            && self.presentation_button_px == before.presentation_button_px
            && self.chart_time_axis == before.chart_time_axis
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn phones_get_the_narrow_layout_and_projectors_large_type() {
        assert_eq!(Layout::choose((390.0, 844.0), false), Layout::Narrow);
        assert_eq!(Layout::choose((1024.0, 768.0), false), Layout::Wide);
        // Tablets held upright fold too: beside the parameters the middle would be too narrow;
        // and phones on their side, too short for the wide layout's view above its charts.
        assert_eq!(Layout::choose((768.0, 1024.0), false), Layout::Narrow);
        assert_eq!(Layout::choose((834.0, 1112.0), false), Layout::Narrow);
        assert_eq!(Layout::choose((900.0, 700.0), false), Layout::Wide);
        assert_eq!(Layout::choose((932.0, 430.0), false), Layout::Narrow);
        assert_eq!(Layout::choose((1280.0, 590.0), false), Layout::Wide);
        assert!(!Layout::teaching_fits_beside_controls(1024.0));
        assert!(Layout::teaching_fits_beside_controls(1280.0));
        assert_eq!(Layout::choose((390.0, 844.0), true), Layout::Presentation);
        assert_eq!(Layout::Presentation.zoom_factor((1280.0, 720.0)), 1.5);
        assert_eq!(Layout::Presentation.zoom_factor((1920.0, 1080.0)), 2.25);
        // A 4:3 projector keeps the zoom its height gives it; a phone held upright none.
        assert_eq!(Layout::Presentation.zoom_factor((1024.0, 768.0)), 1.6);
        assert_eq!(Layout::Presentation.zoom_factor((390.0, 844.0)), 1.0);
        assert_eq!(Layout::Presentation.zoom_factor((768.0, 1024.0)), 1.2);
        assert_eq!(Layout::Wide.zoom_factor((1920.0, 1080.0)), 1.0);
        // A finger's width on an upright phone, egui's own on a short or a wide screen.
        assert_eq!(Layout::Narrow.control_height_pt((390.0, 844.0)), 40.0);
        assert_eq!(Layout::Narrow.control_height_pt((480.0, 360.0)), 20.0);
        // A phone on its side: rows of 28 pt at least (half a fingertip at 20), the charts
        // beside the view still taller than the 110 pt a phone's chart keeps.
        for window in [(640.0, 360.0), (844.0, 390.0), (932.0, 430.0)] {
            let row_pt = Layout::Narrow.control_height_pt(window);
            assert!((27.5..=32.0).contains(&row_pt), "{window:?}: {row_pt} pt");
        }
        assert_eq!(Layout::Wide.control_height_pt((1024.0, 844.0)), 20.0);
        // Presenting: a finger's width on a phone or tablet held upright, egui's own on any
        // window on its side.
        assert_eq!(Layout::Presentation.control_height_pt((390.0, 844.0)), 40.0);
        // A tablet's: 40 CSS px under its zoom of 1.2.
        let tablet_pt = Layout::Presentation.control_height_pt((768.0, 1024.0));
        assert!((tablet_pt * 1.2 - 40.0).abs() < 1e-4, "{tablet_pt}");
        for window in [
            (640.0, 360.0),
            (844.0, 390.0),
            (1280.0, 720.0),
            (900.0, 1000.0),
        ] {
            assert_eq!(Layout::Presentation.control_height_pt(window), 20.0);
        }
    }

    #[test]
    fn a_plot_axis_that_moved_alone_is_a_layout_still_moving() {
        // In Chromium at 1400x900 the third frame had the |F| plot's left edge at 400.6 px and
        // the fourth at 390.1, with the panels and the charts' area unchanged.
        let axis = TimeAxis {
            left_x: 400.625,
            right_x: 693.34375,
            middle_y: 764.0,
            plot_height: 200.0,
            start_s: -0.05,
            end_s: 1.05,
        };
        let before = LayoutReport {
            viewport_px: Some([340.0, 26.0, 1060.0, 520.0]),
            charts_px: Some([340.0, 640.0, 1060.0, 260.0]),
            chart_time_axis: Some(axis),
            ..LayoutReport::default()
        };
        assert!(before.same_places_as(&before.clone()));
        let moved = LayoutReport {
            chart_time_axis: Some(TimeAxis {
                left_x: 390.09375,
                ..axis
            }),
            ..before.clone()
        };
        assert!(!moved.same_places_as(&before));
        // The robot moves with the playback, which asks for its own frames.
        let playing = LayoutReport {
            robot_px: Some([600.0, 100.0, 300.0, 300.0]),
            ..before.clone()
        };
        assert!(playing.same_places_as(&before));
    }
}
