//! The bottom panel: playback, the charts with their linked time cursor, and the ranking.

use egui::RichText;

use super::settings::{MAX_SPEED, MIN_SPEED};
use super::{BottomTab, OrthoglideApp, ranking};
use crate::scene::palette;
use crate::ui::charts::{self, ChartKind};
use crate::ui::colour32;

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
            ui.horizontal_wrapped(|ui| {
                ui.label(
                    RichText::new(format!("peak force {:+.1} %", -force))
                        .size(size)
                        .strong()
                        .color(colour32(palette::TEXT)),
                )
                .on_hover_text("Peak shaking force of case 2 relative to case 1");
                ui.label(RichText::new(format!("peak moment {:+.1} %", -moment)).size(size * 0.7))
                    .on_hover_text("Peak shaking moment of case 2 relative to case 1");
            });
        }
    }

    /// The one chart a projector audience needs: |F|(t) of both cases, with the cursor.
    pub(super) fn presentation_chart(&mut self, ui: &mut egui::Ui) {
        let names: Vec<String> = self.solution.cases.iter().map(|c| c.name()).collect();
        let cases = charts::case_series(&self.solution, &names);
        let height = chart_height(ui);
        let scrubbed = charts::chart(
            ui,
            "presentation force",
            ChartKind::ForceMagnitude,
            &cases,
            Some(self.view.time_s),
            height,
            false,
        );
        drop(cases);
        if let Some(t) = scrubbed {
            self.view.time_s = t.clamp(0.0, self.settings.duration_s);
        }
    }

    fn charts(&mut self, ui: &mut egui::Ui) {
        self.reductions(ui, 26.0);
        ui.horizontal_wrapped(|ui| {
            for kind in ChartKind::ALL {
                let mut shown = self.chart_kinds.contains(&kind);
                if ui
                    .checkbox(&mut shown, kind.title())
                    .on_hover_text("Show or hide this chart")
                    .changed()
                {
                    if shown {
                        self.chart_kinds.push(kind);
                    } else {
                        self.chart_kinds.retain(|k| *k != kind);
                    }
                }
            }
        });
        let names: Vec<String> = self.solution.cases.iter().map(|c| c.name()).collect();
        let cases = charts::case_series(&self.solution, &names);
        let kinds: Vec<ChartKind> = ChartKind::ALL
            .into_iter()
            .filter(|kind| self.chart_kinds.contains(kind))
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
                    let id = format!("chart {}", kind.title());
                    if let Some(t) =
                        charts::chart(ui, &id, kind, &cases, Some(self.view.time_s), height, true)
                    {
                        scrubbed = Some(t);
                    }
                });
            }
        });
        drop(cases);
        self.charts_ms = started.elapsed().as_secs_f64() * 1e3;
        if let Some(t) = scrubbed {
            self.view.time_s = t.clamp(0.0, self.settings.duration_s);
            self.view.playing = false;
        }
    }

    fn ranking(&mut self, ui: &mut egui::Ui) {
        let stale = self
            .ranking
            .as_ref()
            .is_none_or(|(settings, _)| *settings != self.settings);
        if stale {
            self.ranking = Some((self.settings.clone(), ranking::rank(&self.settings)));
        }
        let Some((_, rows)) = &self.ranking else {
            return;
        };
        let baseline = self.solution.cases.first().map(|c| c.summary.peak_force_n);
        ui.label("Every profile in both planning modes, for this motion and robot, by peak force:");
        let height = chart_height(ui);
        egui::ScrollArea::vertical()
            .max_height(height)
            .show(ui, |ui| {
                egui::Grid::new("ranking")
                    .striped(true)
                    .num_columns(5)
                    .show(ui, |ui| {
                        for header in ["#", "case", "peak |F| [N]", "peak |M| [N m]", "F vs case 1"]
                        {
                            ui.label(RichText::new(header).strong());
                        }
                        ui.end_row();
                        for (rank, row) in rows.iter().enumerate() {
                            ui.label(format!("{}", rank + 1));
                            ui.label(row.case.to_string());
                            match &row.peaks {
                                Ok((force, moment)) => {
                                    ui.label(format!("{force:.4}"));
                                    ui.label(format!("{moment:.5}"));
                                    let versus = baseline
                                        .and_then(|b| {
                                            crate::physics::summary::reduction_percent(b, *force)
                                        })
                                        .map_or("-".to_string(), |r| format!("{:+.1} %", -r));
                                    ui.label(versus);
                                }
                                Err(reason) => {
                                    ui.label("-").on_hover_text(reason);
                                    ui.label("-");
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
            ui.selectable_value(&mut self.bottom_tab, BottomTab::Charts, "Charts")
                .on_hover_text("Shaking force, moment and actuators over time");
            ui.selectable_value(
                &mut self.bottom_tab,
                BottomTab::Ranking,
                "Compare all profiles",
            )
            .on_hover_text("Rank every profile in both planning modes by peak force and moment");
        });
        match self.bottom_tab {
            BottomTab::Charts => self.charts(ui),
            BottomTab::Ranking => self.ranking(ui),
        }
    }

    pub(super) fn presentation_overlay(&self, ui: &mut egui::Ui) {
        self.reductions(ui, 40.0);
    }
}
