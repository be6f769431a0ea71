//! Presentation mode's panels: the headline with a live |F| (or |M|) readout for the back row,
//! the one chart (force or moment), and the kiosk's line on the method.

use egui::RichText;

use super::OrthoglideApp;
use super::bottom::{chart_height, css_axis, room_pt, shrunk_to, text_width_pt};
use super::layout::css_rect;
use super::settings::Presented;
use crate::scene::palette;
use crate::ui::charts::{self, Chart};
use crate::ui::colour32;

impl OrthoglideApp {
    /// Presentation mode's bottom panel: the playback bar, and the chart unless it sits beside
    /// the 3D view.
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

    /// The one chart a projector audience needs, `height` points tall: |F|(t) of both cases
    /// (or |M|(t), as chosen), with the cursor.
    pub(super) fn presentation_chart(&mut self, ui: &mut egui::Ui, height: f32) {
        let cases = charts::case_series(&self.solution);
        let top = ui.cursor().min;
        // The headline above names both cases in their colours.
        let chart = Chart::new(self.presented_kind())
            .cursor(self.view.time_s)
            .height(height)
            .scrubbable()
            .without_legend()
            .show(ui, &cases);
        self.screen.report.chart_time_axis =
            Some(css_axis(chart.time_axis, ui.ctx().zoom_factor()));
        let scrubbed = chart.scrubbed_s;
        let area = egui::Rect::from_min_max(top, ui.min_rect().max);
        self.screen.report.charts_px = Some(css_rect(area, ui.ctx().zoom_factor()));
        drop(cases);
        if let Some(t) = scrubbed {
            self.view.time_s = t.clamp(0.0, self.settings.duration_s);
        }
    }

    /// The quantity presentation charts and reads out: the chosen one, the force in a kiosk.
    pub(super) fn presented_kind(&self) -> crate::ui::charts::ChartKind {
        if self.view.kiosk {
            Presented::Force.chart_kind()
        } else {
            self.view.presented.chart_kind()
        }
    }

    /// Presentation's choice of chart, in the playback bar: "|F|", "|M|" or "max |P|", as the
    /// chart's title and the readout name them, short enough to leave the bar one row on a 640
    /// pt window; also the F, M and P keys. Not in a kiosk, whose tour is about the force, nor outside
    /// presentation.
    pub(super) fn presented_selector(&mut self, ui: &mut egui::Ui) {
        if !self.view.presentation || self.view.kiosk {
            return;
        }
        for presented in Presented::ALL {
            let kind = presented.chart_kind();
            super::buttons::choice(ui, &mut self.view.presented, presented, kind.short_name())
                .on_hover_text(format!(
                    "Chart the {} of both cases ({})",
                    kind.quantity(),
                    presented.key().name()
                ));
        }
    }

    /// The headline and a live readout of |F| (or |M|) of each case at the playback time, case 2
    /// against case 1 as the headline's percentages read: the chart cursor's value, in the
    /// chart's unit and to its four significant digits (two decimals showed a value near zero as
    /// a bare 0.00). The readout names the cases; the headline does not again.
    pub(super) fn presentation_overlay(&mut self, ui: &mut egui::Ui) {
        self.reductions(ui, 30.0, true);
        const AGAINST: &str = "against";
        let kind = self.presented_kind();
        // In the chart's unit, so that "3.285 mN" here is "3.285 mN" on the chart.
        let unit = charts::chart_unit(kind, &charts::case_series(&self.solution));
        // Each part with its case, where it names one: "|F| now:", case 2's reading, "against",
        // case 1's.
        let mut parts: Vec<(String, Option<usize>)> =
            vec![(format!("{} now:", kind.short_name()), None)];
        for index in [1, 0] {
            let Some(case) = self.solution.cases.get(index) else {
                continue;
            };
            if parts.len() > 1 {
                parts.push((AGAINST.to_string(), None));
            }
            let value = charts::value_at(&case.samples, kind, self.view.time_s).unwrap_or(0.0);
            parts.push((format!("{} {}", case.title, unit.write(value)), Some(index)));
        }
        // One line where it reads at 14 pt or more: smaller type rather than a value wrapped
        // away from its name. Narrower (a phone held upright shrank it to 9 pt), a line per
        // case, each reading still whole on its line.
        let wanted_pt = 20.0;
        let room_width_pt = room_pt(ui);
        let one_line = [parts.as_slice()];
        let per_case = parts.split_at(parts.len().min(2));
        let per_case = [per_case.0, per_case.1];
        let mut lines: &[&[(String, Option<usize>)]] = &one_line;
        let mut size = lines_size_pt(ui, lines, wanted_pt, room_width_pt);
        if size < ONE_LINE_LEAST_PT && parts.len() > 2 {
            lines = &per_case;
            size = lines_size_pt(ui, lines, wanted_pt, room_width_pt);
        }
        for line in lines {
            super::headline::text_rows(ui, |ui| {
                ui.horizontal_wrapped(|ui| {
                    for (text, case) in line.iter() {
                        let text = RichText::new(text.as_str()).size(size);
                        ui.label(match case {
                            Some(index) => text
                                .strong()
                                .color(colour32(palette::case_text_colour(*index))),
                            None => text,
                        });
                    }
                })
            });
        }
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

/// The least type size of the readout on one line, in points; below it, a line per case.
const ONE_LINE_LEAST_PT: f32 = 14.0;

/// The type size at which every line of parts fits `room_pt`, at most `wanted_pt` and at least
/// 9 pt: the widest line decides. The labels' spacing does not shrink with the type.
fn lines_size_pt(
    ui: &egui::Ui,
    lines: &[&[(String, Option<usize>)]],
    wanted_pt: f32,
    room_pt: f32,
) -> f32 {
    lines
        .iter()
        .map(|parts| {
            let texts: Vec<&str> = parts.iter().map(|(text, _)| text.as_str()).collect();
            let spacing_pt = ui.spacing().item_spacing.x * parts.len() as f32;
            let width_pt = text_width_pt(ui, &texts.join(" "), wanted_pt);
            shrunk_to(wanted_pt, width_pt, room_pt - spacing_pt, 9.0)
        })
        .fold(wanted_pt, f32::min)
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
