//! Presentation mode's panels: the headline with a live |F| readout for the back row, the one
//! force chart, and the kiosk's line on the method.

use egui::RichText;

use super::OrthoglideApp;
use super::bottom::{chart_height, css_axis, room_pt, shrunk_to, text_width_pt};
use super::layout::css_rect;
use crate::scene::palette;
use crate::ui::charts::{self, Chart, ChartKind};
use crate::ui::colour32;

impl OrthoglideApp {
    /// Presentation mode's bottom panel: the playback bar, and the force chart unless it sits
    /// beside the 3D view.
    pub(super) fn presentation_bottom(&mut self, ui: &mut egui::Ui) {
        let beside = self.screen.chart_beside;
        egui::Panel::bottom("playback").show(ui, |ui| {
            self.playback_bar(ui);
            if !beside {
                let height = chart_height(ui);
                self.presentation_chart(ui, height);
            }
        });
    }

    /// The one chart a projector audience needs, `height` points tall: |F|(t) of both cases,
    /// with the cursor.
    pub(super) fn presentation_chart(&mut self, ui: &mut egui::Ui, height: f32) {
        let cases = charts::case_series(&self.solution);
        let top = ui.cursor().min;
        // The headline above names both cases in their colours.
        let chart = Chart::new(ChartKind::ForceMagnitude)
            .cursor(self.view.time_s)
            .height(height)
            .scrubbable()
            .without_legend()
            .show(ui, &cases);
        self.screen.report.force_time_axis =
            Some(css_axis(chart.time_axis, ui.ctx().zoom_factor()));
        let scrubbed = chart.scrubbed_s;
        let area = egui::Rect::from_min_max(top, ui.min_rect().max);
        self.screen.report.charts_px = Some(css_rect(area, ui.ctx().zoom_factor()));
        drop(cases);
        if let Some(t) = scrubbed {
            self.view.time_s = t.clamp(0.0, self.settings.duration_s);
        }
    }

    /// The headline and a live readout of |F| of each case at the playback time, case 2 against
    /// case 1 as the headline's percentages read: the chart cursor's value, in the chart's unit
    /// and to its four significant digits (two decimals showed a value near zero as a bare
    /// 0.00). The readout names the cases; the headline does not again.
    pub(super) fn presentation_overlay(&self, ui: &mut egui::Ui) {
        self.reductions(ui, 30.0, true);
        // In the chart's unit, so that "3.285 mN" here is "3.285 mN" on the chart.
        let unit = charts::chart_unit(
            ChartKind::ForceMagnitude,
            &charts::case_series(&self.solution),
        );
        let reading = |index: usize| {
            self.solution.cases.get(index).map(|case| {
                let force =
                    charts::value_at(&case.samples, ChartKind::ForceMagnitude, self.view.time_s)
                        .unwrap_or(0.0);
                (index, format!("{} {}", case.name, unit.write(force)))
            })
        };
        let readings: Vec<(usize, String)> =
            [reading(1), reading(0)].into_iter().flatten().collect();
        const AGAINST: &str = "against";
        // One line at any width: smaller type rather than a value wrapped away from its name.
        let texts: Vec<&str> = readings.iter().map(|(_, text)| text.as_str()).collect();
        let line = format!("|F| now: {}", texts.join(&format!(" {AGAINST} ")));
        let wanted_pt = 20.0;
        // The labels' spacing does not shrink with the type.
        let spacing_pt = ui.spacing().item_spacing.x * (2 * readings.len()) as f32;
        let line_pt = text_width_pt(ui, &line, wanted_pt);
        let size = shrunk_to(wanted_pt, line_pt, room_pt(ui) - spacing_pt, 9.0);
        ui.horizontal_wrapped(|ui| {
            ui.label(RichText::new("|F| now:").size(size));
            for (order, (index, reading)) in readings.into_iter().enumerate() {
                if order > 0 {
                    ui.label(RichText::new(AGAINST).size(size));
                }
                ui.label(
                    RichText::new(reading)
                        .size(size)
                        .strong()
                        .color(colour32(palette::case_text_colour(index))),
                );
            }
        });
        // A stand has no one to say what the method is: the kiosk says it in a line, where both
        // robots it speaks of are shown and the line fits (on two lines it took from the view).
        let caption = (self.view.kiosk && self.view.show_both)
            .then(|| kiosk_caption(&self.settings))
            .flatten();
        if let Some(caption) = caption {
            let (wanted_pt, least_pt, room) = (16.0, 10.0, room_pt(ui));
            // One layout: a line's width scales with its type size.
            let width_pt = text_width_pt(ui, caption, wanted_pt);
            if width_pt * least_pt / wanted_pt <= room {
                let size = shrunk_to(wanted_pt, width_pt, room, least_pt);
                ui.label(
                    RichText::new(caption)
                        .size(size)
                        .color(colour32(palette::TEXT)),
                );
            }
        }
    }
}

/// The kiosk's line on the method, where the cases are the paper's two planning modes: the
/// baseline moves its platform on a line, the compared case its centre of mass.
fn kiosk_caption(settings: &super::settings::Settings) -> Option<&'static str> {
    use crate::physics::PlanningMode;
    let [baseline, compared] = &settings.cases;
    (baseline.mode == PlanningMode::PlatformLine && compared.mode == PlanningMode::ComLine)
        .then_some(
            "The solid robot moves its centre of mass (the magenta ball) on a straight line, the \
         translucent one its platform: the lower |F|, the less the robot shakes its base.",
        )
}
