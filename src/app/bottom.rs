//! The bottom panel: playback, the charts with their linked time cursor, and the ranking.

use super::buttons::choice;
use super::layout::{Layout, css_rect};
use super::{BottomTab, OrthoglideApp};
use crate::ui::charts::{self, Chart, ChartKind, TimeAxis};

/// A chart's time axis in CSS pixels: a point is `zoom` of them.
pub(super) fn css_axis(axis: TimeAxis, zoom: f32) -> TimeAxis {
    TimeAxis {
        left_x: axis.left_x * zoom,
        right_x: axis.right_x * zoom,
        middle_y: axis.middle_y * zoom,
        plot_height: axis.plot_height * zoom,
        ..axis
    }
}

/// The least height of a chart on a phone, in points.
const NARROW_CHART_MIN_PT: f32 = 110.0;

/// A narrow screen's headline takes a point of type for this many points of the panel's width:
/// 18 pt (its least) on a phone, 26 pt (the desktop's) from about 730 points, a tablet upright.
const NARROW_HEADLINE_WIDTH_PER_PT: f32 = 28.0;

/// The charts' headline size over a panel `width_pt` wide: on a narrow screen as large as the
/// width allows, from a phone's 18 pt up to the desktop's 26 pt (at 18 pt a tablet held upright
/// read its headline as a footnote).
fn headline_pt(narrow: bool, width_pt: f32) -> f32 {
    if narrow {
        (width_pt / NARROW_HEADLINE_WIDTH_PER_PT).clamp(18.0, 26.0)
    } else {
        26.0
    }
}

/// The room a phone's charts keep for their scroll handle, in points.
const NARROW_CHARTS_SCROLL_ROOM_PT: f32 = 6.0;

/// Room above a phone's charts, in points: the top tick's label stands half above its plot, and
/// the charts' scroll area cut it in half.
const NARROW_CHART_TOP_ROOM_PT: f32 = 6.0;

/// Charts take a share of the window's height.
pub(super) fn chart_height(ui: &egui::Ui) -> f32 {
    (ui.ctx().content_rect().height() * 0.26).clamp(120.0, 320.0)
}

/// A phone's charts, as tall as what its panel shows below the controls (`shown_below_pt`),
/// from `NARROW_CHART_MIN_PT` to a fifth of the screen held upright; beside the view, on a
/// phone on its side, the first chart takes all of it: at a fifth of 390 px it was a 70 px plot
/// with two ticks.
fn narrow_chart_height_pt(ui: &egui::Ui, shown_below_pt: f32) -> f32 {
    // The choice goes by the window's aspect: points or CSS pixels alike.
    let window = ui.ctx().content_rect();
    let tallest = if Layout::chart_fits_beside((window.width(), window.height())) {
        f32::INFINITY
    } else {
        (window.height() * 0.2).max(NARROW_CHART_MIN_PT)
    };
    shown_below_pt.clamp(NARROW_CHART_MIN_PT, tallest) - NARROW_CHART_TOP_ROOM_PT
}

impl OrthoglideApp {
    /// The charts, with `reset` (the tab row's *Reset zoom* clicked) showing the whole motion
    /// again.
    fn charts(&mut self, ui: &mut egui::Ui, mut reset: bool) {
        let narrow = self.screen.layout == Layout::Narrow;
        self.reductions(ui, headline_pt(narrow, ui.available_width()), false);
        ui.horizontal_wrapped(|ui| {
            // On a phone the seven checkboxes took three rows of finger-sized controls and
            // pushed the first chart below the panel's fold: there they wait in a menu, and
            // *Reset zoom* follows it (the tab row has no room left for it).
            if narrow {
                let (shown, all) = (self.bottom.chart_kinds.len(), ChartKind::IN_PANEL.len());
                ui.menu_button(format!("Choose charts ({shown} of {all})"), |ui| {
                    self.chart_checkboxes(ui);
                });
                reset |= reset_zoom_button(ui);
            } else {
                self.chart_checkboxes(ui);
            }
        });
        let cases = charts::case_series(&self.solution);
        let kinds: Vec<ChartKind> = ChartKind::IN_PANEL
            .into_iter()
            .filter(|kind| self.bottom.chart_kinds.contains(kind))
            .collect();
        if kinds.is_empty() {
            return;
        }
        // Side by side (stacked on a phone), sharing the time axis and cursor. The height follows
        // the window, not the panel: a panel sized by charts sized by the panel would feed back
        // on itself.
        let width = if narrow {
            ui.available_width() - NARROW_CHARTS_SCROLL_ROOM_PT
        } else {
            ui.available_width() / kinds.len() as f32 - 8.0
        };
        // On a phone the charts scroll inside what the panel shows below the controls (when
        // scrolled to its top): one chart is seen whole unless the controls leave under 110
        // points. Measured in the panel's content, from its top, so that scrolling it changes
        // nothing (the clip rect stays while the content moves).
        let used_pt = ui.cursor().top() - ui.max_rect().top();
        let shown_below_pt = Some(ui.clip_rect().height() - used_pt)
            .filter(|pt| pt.is_finite())
            .unwrap_or(NARROW_CHART_MIN_PT);
        let height = if narrow {
            narrow_chart_height_pt(ui, shown_below_pt)
        } else {
            chart_height(ui)
        };
        let mut scrubbed = None;
        let started = web_time::Instant::now();
        let mut force_axis = None;
        let mut time_scale = self.bottom.time_scale;
        let shared_time_pt_per_s = time_scale.pt_per_s();
        let mut show = |ui: &mut egui::Ui, kind: ChartKind| {
            ui.set_width(width);
            let chart = Chart::new(kind)
                .cursor(self.view.time_s)
                .height(height)
                .scrubbable()
                .reset_bounds(reset)
                .time_scale_pt_per_s(shared_time_pt_per_s)
                // No legend: the line above names the cases in their colours. A legend covered
                // a third to half of a narrow chart's curves, on a wide one it held a third of
                // the plot's height above the data for itself, and its dot for each case matched
                // only the dotted z curves.
                .without_legend()
                .show(ui, &cases);
            if kind == ChartKind::ForceMagnitude {
                force_axis = Some(chart.time_axis);
            }
            time_scale.saw(&chart.time_axis);
            chart.scrubbed_s
        };
        let area = if narrow {
            ui.scope(|ui| {
                // Room for the handle beside the charts: at rest in sight on a touch screen, it
                // stood over the plots' right edge.
                ui.spacing_mut().scroll.floating_allocated_width = NARROW_CHARTS_SCROLL_ROOM_PT;
                egui::ScrollArea::vertical()
                    .max_height(shown_below_pt.max(height))
                    .show(ui, |ui| {
                        ui.add_space(NARROW_CHART_TOP_ROOM_PT);
                        for kind in kinds {
                            scrubbed = show(ui, kind).or(scrubbed);
                        }
                    })
                    .inner_rect
            })
            .inner
        } else {
            ui.horizontal(|ui| {
                for kind in kinds {
                    ui.vertical(|ui| scrubbed = show(ui, kind).or(scrubbed));
                }
            })
            .response
            .rect
        };
        self.screen.report.charts_px = Some(css_rect(area, ui.ctx().zoom_factor()));
        self.screen.report.chart_time_axis =
            force_axis.map(|axis| css_axis(axis, ui.ctx().zoom_factor()));
        // Charts side by side differ in width by their value axes' labels ("0.0" against
        // "0.000"): by their own widths, a 3 s motion's time axis read 0, 2 on one and 0, 1, 2, 3
        // on the next. The next frame labels all of them by the narrowest.
        if time_scale.end_frame() {
            ui.ctx().request_repaint();
        }
        self.bottom.time_scale = time_scale;
        drop(cases);
        self.telemetry
            .charts_ms
            .push(started.elapsed().as_secs_f64() * 1e3);
        if let Some(t) = scrubbed {
            self.view.time_s = t.clamp(0.0, self.settings.duration_s);
            self.view.playing = false;
        }
    }

    /// A checkbox per chart kind, each showing or hiding its chart.
    fn chart_checkboxes(&mut self, ui: &mut egui::Ui) {
        for kind in ChartKind::IN_PANEL {
            let mut shown = self.bottom.chart_kinds.contains(&kind);
            if ui
                .checkbox(&mut shown, kind.short_name())
                .on_hover_text(format!("Show or hide: {}", kind.quantity()))
                .changed()
            {
                if shown {
                    self.bottom.chart_kinds.push(kind);
                } else {
                    self.bottom.chart_kinds.retain(|k| *k != kind);
                }
            }
        }
    }

    pub(super) fn bottom(&mut self, ui: &mut egui::Ui) {
        self.playback_bar(ui);
        let mut reset_zoom = false;
        ui.horizontal(|ui| {
            // At the row's far end, where the tabs leave room: under the checkboxes, at 1024 px
            // it took a row of its own from the charts.
            if self.view.tab == BottomTab::Charts && self.screen.layout != Layout::Narrow {
                ui.with_layout(egui::Layout::right_to_left(egui::Align::Center), |ui| {
                    reset_zoom = reset_zoom_button(ui);
                    ui.with_layout(egui::Layout::left_to_right(egui::Align::Center), |ui| {
                        self.tabs(ui);
                    });
                });
            } else {
                self.tabs(ui);
            }
        });
        match self.view.tab {
            BottomTab::Charts => self.charts(ui, reset_zoom),
            BottomTab::Ranking => self.ranking_view(ui),
            BottomTab::Map => self.map_view(ui),
        }
    }

    /// The bottom panel's tabs.
    fn tabs(&mut self, ui: &mut egui::Ui) {
        let tab = &mut self.view.tab;
        choice(ui, tab, BottomTab::Charts, "Charts")
            .on_hover_text("Shaking force, moment and actuators over time");
        choice(ui, tab, BottomTab::Ranking, "Compare all profiles")
            .on_hover_text("Rank every profile in both planning modes by peak force and moment");
        choice(ui, tab, BottomTab::Map, "Map").on_hover_text(
            "Where in the workspace balancing pays off, and what an unplanned payload costs",
        );
    }
}

/// The size at which text `width_pt` wide at `wanted_pt` fits `room_pt`, not under `least_pt`.
pub(super) fn shrunk_to(wanted_pt: f32, width_pt: f32, room_pt: f32, least_pt: f32) -> f32 {
    if width_pt <= room_pt || width_pt <= 0.0 {
        wanted_pt
    } else {
        // A hair under the exact ratio: glyph advances round, and a row a pixel short wraps.
        (wanted_pt * room_pt / width_pt * 0.98).max(least_pt)
    }
}

/// `text`'s width on one line at `size_pt`, in points.
pub(super) fn text_width_pt(ui: &egui::Ui, text: &str, size_pt: f32) -> f32 {
    ui.painter()
        .layout_no_wrap(
            text.to_owned(),
            egui::FontId::proportional(size_pt),
            egui::Color32::PLACEHOLDER,
        )
        .size()
        .x
}

/// The rest of the current row, in points (a wrapping layout offers the next row's whole width
/// as available).
pub(super) fn room_pt(ui: &egui::Ui) -> f32 {
    ui.max_rect().right() - ui.cursor().left()
}

/// *Reset zoom*, which shows the whole motion again in every chart; whether it was clicked.
fn reset_zoom_button(ui: &mut egui::Ui) -> bool {
    ui.button("Reset zoom")
        .on_hover_text(
            "Click or drag in a chart to scrub; Ctrl + wheel zooms; this shows the whole motion again",
        )
        .clicked()
}
