//! The bottom panel: playback, the charts with their linked time cursor, and the ranking.

use egui::RichText;

use super::settings::{MAX_SPEED, MIN_SPEED};
use super::{BottomTab, OrthoglideApp, ranking};
use crate::physics::CaseSummary;
use crate::physics::summary::{Figure, reduction_percent};
use crate::ui::charts::{self, Chart, ChartKind};
use crate::ui::{colour32, wording};

const RANKING_HEADERS: [&str; 8] = [
    "#",
    "case",
    "peak |F| [N]",
    "peak |M| [N m]",
    "peak actuator |f| [N]",
    "peak actuator power [W]",
    "F vs case 1",
    "actuator |f| vs case 1",
];

/// Charts take a share of the window's height.
fn chart_height(ui: &egui::Ui) -> f32 {
    (ui.ctx().content_rect().height() * 0.26).clamp(120.0, 320.0)
}

impl OrthoglideApp {
    pub(super) fn playback_bar(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let label = if self.view.playing { "Pause" } else { "Play" };
            if ui
                .button(label)
                .on_hover_text("Play or pause the motion (space)")
                .clicked()
            {
                self.toggle_play();
            }
            ui.checkbox(&mut self.view.looping, "loop")
                .on_hover_text("Start again at the end");
            ui.label("speed");
            ui.add(
                egui::Slider::new(&mut self.view.speed, MIN_SPEED..=MAX_SPEED)
                    .logarithmic(true)
                    .suffix("x"),
            )
            .on_hover_text("Playback speed relative to real time");
            ui.label("t");
            let duration = self.settings.duration_s;
            let width = (ui.available_width() - 60.0).max(80.0);
            ui.spacing_mut().slider_width = width;
            let scrub = ui
                .add(
                    egui::Slider::new(&mut self.view.time_s, 0.0..=duration)
                        .suffix(" s")
                        .max_decimals(3),
                )
                .on_hover_text("Scrub through the motion");
            if scrub.dragged() {
                self.view.playing = false;
            }
        });
    }

    fn reductions(&self, ui: &mut egui::Ui, size: f32) {
        let (force, moment) = (
            self.solution.force_reduction_percent(1),
            self.solution.moment_reduction_percent(1),
        );
        if let (Some(force), Some(moment)) = (force, moment) {
            let (force_text, force_colour) = wording::reduction("peak force", force);
            let (moment_text, moment_colour) = wording::reduction("peak moment", moment);
            ui.horizontal_wrapped(|ui| {
                ui.label(
                    RichText::new(force_text)
                        .size(size)
                        .strong()
                        .color(colour32(force_colour)),
                )
                .on_hover_text("Peak shaking force of case 2 relative to case 1");
                ui.label(
                    RichText::new(moment_text)
                        .size(size * 0.7)
                        .color(colour32(moment_colour)),
                )
                .on_hover_text("Peak shaking moment of case 2 relative to case 1");
            });
        }
    }

    /// The one chart a projector audience needs: |F|(t) of both cases, with the cursor.
    pub(super) fn presentation_chart(&mut self, ui: &mut egui::Ui) {
        let cases = charts::case_series(&self.solution);
        let height = chart_height(ui);
        let scrubbed = Chart::new(ChartKind::ForceMagnitude)
            .cursor(self.view.time_s)
            .height(height)
            .scrubbable()
            .show(ui, &cases);
        drop(cases);
        if let Some(t) = scrubbed {
            self.view.time_s = t.clamp(0.0, self.settings.duration_s);
        }
    }

    fn charts(&mut self, ui: &mut egui::Ui) {
        self.reductions(ui, 26.0);
        let mut reset = false;
        ui.horizontal_wrapped(|ui| {
            for kind in ChartKind::ALL {
                let mut shown = self.bottom.chart_kinds.contains(&kind);
                if ui
                    .checkbox(&mut shown, kind.short_name())
                    .on_hover_text(format!("Show or hide: {}", kind.title()))
                    .changed()
                {
                    if shown {
                        self.bottom.chart_kinds.push(kind);
                    } else {
                        self.bottom.chart_kinds.retain(|k| *k != kind);
                    }
                }
            }
            reset = ui
                .button("Reset zoom")
                .on_hover_text(
                    "Click or drag in a chart to scrub; Ctrl + wheel zooms; this shows the whole motion again",
                )
                .clicked();
        });
        let cases = charts::case_series(&self.solution);
        let kinds: Vec<ChartKind> = ChartKind::ALL
            .into_iter()
            .filter(|kind| self.bottom.chart_kinds.contains(kind))
            .collect();
        if kinds.is_empty() {
            return;
        }
        // Side by side, sharing the time axis and cursor. The height follows the window, not the
        // panel: a panel sized by charts sized by the panel would feed back on itself.
        let width = ui.available_width() / kinds.len() as f32 - 8.0;
        let height = chart_height(ui);
        let mut scrubbed = None;
        let started = web_time::Instant::now();
        ui.horizontal(|ui| {
            for kind in kinds {
                ui.vertical(|ui| {
                    ui.set_width(width);
                    let chart = Chart::new(kind)
                        .cursor(self.view.time_s)
                        .height(height)
                        .scrubbable()
                        .reset_bounds(reset);
                    if let Some(t) = chart.show(ui, &cases) {
                        scrubbed = Some(t);
                    }
                });
            }
        });
        drop(cases);
        self.telemetry.charts_ms = started.elapsed().as_secs_f64() * 1e3;
        if let Some(t) = scrubbed {
            self.view.time_s = t.clamp(0.0, self.settings.duration_s);
            self.view.playing = false;
        }
    }

    fn ranking(&mut self, ui: &mut egui::Ui) {
        let stale = self
            .bottom
            .ranking
            .as_ref()
            .is_none_or(|(settings, _)| *settings != self.settings);
        if stale {
            self.bottom.ranking = Some((self.settings.clone(), ranking::rank(&self.settings)));
        }
        let Some((_, rows)) = &self.bottom.ranking else {
            return;
        };
        let baseline = self.solution.cases.first().map(|c| c.summary);
        ui.label("Every profile in both planning modes, for this motion and robot, by peak force:");
        let height = chart_height(ui);
        let versus = |figure: Figure, summary: &CaseSummary| {
            baseline
                .and_then(|b| reduction_percent(figure.of(&b), figure.of(summary)))
                .map_or("-".to_string(), |r| wording::signed_change(-r))
        };
        egui::ScrollArea::vertical()
            .max_height(height)
            .show(ui, |ui| {
                egui::Grid::new("ranking")
                    .striped(true)
                    .num_columns(RANKING_HEADERS.len())
                    .show(ui, |ui| {
                        for header in RANKING_HEADERS {
                            ui.label(RichText::new(header).strong());
                        }
                        ui.end_row();
                        for (rank, row) in rows.iter().enumerate() {
                            ui.label(format!("{}", rank + 1));
                            ui.label(row.case.to_string());
                            match &row.summary {
                                Ok(summary) => {
                                    ui.label(format!("{:.4}", summary.peak_force_n));
                                    ui.label(format!("{:.5}", summary.peak_moment_nm));
                                    ui.label(format!("{:.3}", summary.max_peak_actuator_force_n()));
                                    ui.label(format!("{:.3}", summary.peak_actuator_power_w));
                                    ui.label(versus(Figure::PeakForce, summary));
                                    ui.label(versus(Figure::PeakActuatorForce, summary));
                                }
                                Err(reason) => {
                                    for _ in 0..RANKING_HEADERS.len() - 3 {
                                        ui.label("-").on_hover_text(reason);
                                    }
                                    ui.label("not plannable").on_hover_text(reason);
                                }
                            }
                            ui.end_row();
                        }
                    });
            });
    }

    pub(super) fn bottom(&mut self, ui: &mut egui::Ui) {
        self.playback_bar(ui);
        ui.horizontal(|ui| {
            ui.selectable_value(&mut self.bottom.tab, BottomTab::Charts, "Charts")
                .on_hover_text("Shaking force, moment and actuators over time");
            ui.selectable_value(
                &mut self.bottom.tab,
                BottomTab::Ranking,
                "Compare all profiles",
            )
            .on_hover_text("Rank every profile in both planning modes by peak force and moment");
        });
        match self.bottom.tab {
            BottomTab::Charts => self.charts(ui),
            BottomTab::Ranking => self.ranking(ui),
        }
    }

    pub(super) fn presentation_overlay(&self, ui: &mut egui::Ui) {
        self.reductions(ui, 40.0);
    }
}
