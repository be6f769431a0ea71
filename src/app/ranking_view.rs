//! *Compare all profiles*: the ranking as a scrollable table with bars, the lesson it holds, and
//! a click on a row that loads that case as case 2.

use egui::RichText;

use super::OrthoglideApp;
use super::bottom::chart_height;
use super::layout::Layout;
use super::ranking::{self, RankRow};
use super::refusal::Cause;
use crate::physics::summary::{Figure, reduction_percent};
use crate::physics::{CaseSpec, CaseSummary};
use crate::scene::palette;
use crate::ui::{colour32, wording};
use crate::units::{DisplayUnit, measured};

/// A measured column: its base unit and the figure it shows.
type MeasuredColumn = (&'static str, fn(&CaseSummary) -> f64);

/// The table's four measured columns, in order.
const MEASURED_COLUMNS: [MeasuredColumn; 4] = [
    ("N", |s| s.peak_force_n),
    ("N m", |s| s.peak_moment_nm),
    ("N", CaseSummary::max_peak_actuator_force_n),
    ("W", |s| s.peak_actuator_power_w),
];

/// Each figure beside its change against case 1, so that a laptop's 1024 px window, which
/// cuts the table off, still shows the reductions: the changes used to come last, off screen
/// there. The long headers take two lines. `units` are the measured columns', in order.
fn headers(units: [String; 4]) -> [String; 8] {
    let [force, moment, actuator_force, actuator_power] = units;
    [
        "#".into(),
        "case (click: use as case 2)".into(),
        format!("peak |F| [{force}]"),
        "F vs case 1".into(),
        format!("peak |M| [{moment}]"),
        "M vs case 1".into(),
        format!("peak actuator\nforce [{actuator_force}]"),
        format!("peak actuator\npower [{actuator_power}]"),
    ]
}

/// The width of a full bar: the worst row's peak force.
const BAR_WIDTH_PT: f32 = 64.0;

impl OrthoglideApp {
    /// The Explain panel's words on this motion: against which baseline, and the lesson. Taken
    /// from the ranking where it is fresh, otherwise from the two bang-bang cases, solved once
    /// per change of the settings.
    pub(super) fn explain_lesson(&mut self) -> Option<(String, String)> {
        let baseline = self.solution.cases.first()?.summary.peak_force_n;
        let fresh = |cached: &super::Settings| *cached == self.settings;
        let lesson = match (&self.bottom.ranking, &self.bottom.lesson) {
            (Some((settings, rows)), _) if fresh(settings) => ranking::lesson(rows, baseline),
            (_, Some((settings, lesson))) if fresh(settings) => *lesson,
            _ => {
                let lesson = ranking::lesson_for(&self.settings, baseline);
                self.bottom.lesson = Some((self.settings.clone(), lesson));
                lesson
            }
        };
        let baseline_case = &self.settings.cases[0];
        Some((
            baseline_case.title(),
            lesson?.sentence_against(baseline_case),
        ))
    }

    pub(super) fn ranking_view(&mut self, ui: &mut egui::Ui) {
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
        let Some(baseline) = self.solution.cases.first().map(|c| c.summary) else {
            return;
        };
        ui.label(format!(
            "Every profile in both planning modes, for this motion and robot, by peak force; \
             percentages against case 1 ({}).",
            self.settings.cases[0].title()
        ));
        if let Some(lesson) = ranking::lesson(rows, baseline.peak_force_n) {
            ui.label(RichText::new(lesson.sentence_against(&self.settings.cases[0])).strong());
        }
        // What the table says of the actuators: the balance's cost is the profile's too.
        if let Some(cost) = ranking::cost_lesson(rows, &baseline) {
            ui.label(cost.sentence());
        }
        // Tall enough for every row where the window allows (at 900 px the charts' height held
        // nine of the ten, the tenth behind a faint scroll bar): a row is a framed button's
        // height, the grid's 4 points and a point to spare.
        let spacing = ui.spacing();
        let row_pt = spacing.interact_size.y + 2.0 * spacing.button_padding.y + 5.0;
        let all_rows_pt = (rows.len() + 1) as f32 * row_pt;
        // Not on a phone, whose panel scrolls as a whole: there the table keeps the charts'
        // height and scrolls inside it.
        let height = if self.screen.layout == Layout::Narrow {
            chart_height(ui)
        } else {
            chart_height(ui).max(all_rows_pt.min(0.4 * ui.ctx().content_rect().height()))
        };
        let chosen = ranking_table(ui, rows, &baseline, &self.settings.cases, height);
        if let Some(case) = chosen {
            self.propose(Cause::Other, |s| s.cases[1] = case);
        }
    }
}

/// The table, with the current cases marked in their colours; returns the case of a clicked row.
fn ranking_table(
    ui: &mut egui::Ui,
    rows: &[RankRow],
    baseline: &CaseSummary,
    current: &[CaseSpec; 2],
    height: f32,
) -> Option<CaseSpec> {
    let versus = |figure: Figure, summary: &CaseSummary| {
        reduction_percent(figure.of(baseline), figure.of(summary))
            .map_or("-".to_string(), |r| wording::signed_change(-r))
    };
    let worst = rows
        .iter()
        .filter_map(|row| row.summary.as_ref().ok())
        .map(|s| s.peak_force_n)
        .fold(0.0, f64::max);
    // One unit per column, prefixed where the whole column is small (a slow motion's forces in
    // mN), as the charts write them.
    let units = MEASURED_COLUMNS.map(|(base, figure)| {
        let figures = rows.iter().filter_map(|row| row.summary.as_ref().ok());
        DisplayUnit::for_values(base, figures.map(figure))
    });
    let headers = headers(units.map(DisplayUnit::name));
    let cell = |column: usize, summary: &CaseSummary| {
        let (_, figure) = MEASURED_COLUMNS[column];
        measured(units[column].of(figure(summary)))
    };
    let mut chosen = None;
    // At least that tall (or all of the table): a scroll area takes the height its panel had
    // in the frame before, so without a least height the panel never grew for the table.
    // Sideways too: on a narrow window the actuator columns are a swipe or a scroll away.
    egui::ScrollArea::both()
        .max_height(height)
        .min_scrolled_height(height)
        .auto_shrink([false, true])
        .show(ui, |ui| {
            // Room between columns: the force cell's value ran into the moment column's.
            egui::Grid::new("ranking")
                .striped(true)
                .spacing([18.0, 4.0])
                .num_columns(headers.len())
                .show(ui, |ui| {
                    for header in &headers {
                        ui.label(RichText::new(header).strong());
                    }
                    ui.end_row();
                    for (rank, row) in rows.iter().enumerate() {
                        ui.label(format!("{}", rank + 1));
                        // Which current case this row is, if any: case 2 is the selected row.
                        let shown_as = current.iter().position(|case| *case == row.case);
                        ui.horizontal(|ui| {
                            if case_button(ui, &row.case, current[1] == row.case)
                                .on_hover_text("Load this case as case 2")
                                .clicked()
                            {
                                chosen = Some(row.case);
                            }
                            for index in (0..current.len()).filter(|&i| current[i] == row.case) {
                                ui.label(
                                    RichText::new(format!("case {}", index + 1))
                                        .small()
                                        .strong()
                                        .color(colour32(palette::case_text_colour(index))),
                                );
                            }
                        });
                        match &row.summary {
                            Ok(summary) => {
                                ui.horizontal(|ui| {
                                    force_bar(
                                        ui,
                                        summary.peak_force_n / worst.max(1e-300),
                                        shown_as,
                                    );
                                    ui.label(cell(0, summary));
                                });
                                ui.label(versus(Figure::PeakForce, summary));
                                ui.label(cell(1, summary));
                                ui.label(versus(Figure::PeakMoment, summary));
                                ui.label(cell(2, summary));
                                ui.label(cell(3, summary));
                            }
                            Err(reason) => {
                                ui.label("not plannable").on_hover_text(reason);
                                for _ in 0..headers.len() - 3 {
                                    ui.label("-").on_hover_text(reason);
                                }
                            }
                        }
                        ui.end_row();
                    }
                });
        });
    chosen
}

/// A row's case name as a framed button, so that it reads as one; case 2's row filled in a tint
/// of case 2's colour (egui's selected blue read as case 1's).
fn case_button(ui: &mut egui::Ui, case: &CaseSpec, is_case_2: bool) -> egui::Response {
    let button = egui::Button::new(case.title()).frame_when_inactive(true);
    ui.add(if is_case_2 {
        button.fill(colour32(palette::case_colour(1)).gamma_multiply(0.45))
    } else {
        button
    })
}

/// A bar as long as `share` of the full width: in the colour of the current case it shows, grey
/// for the rest (one colour for all read as "all of these are case 2").
fn force_bar(ui: &mut egui::Ui, share: f64, shown_as: Option<usize>) {
    let (rect, _) = ui.allocate_exact_size(
        egui::vec2(
            BAR_WIDTH_PT,
            ui.text_style_height(&egui::TextStyle::Body) * 0.7,
        ),
        egui::Sense::hover(),
    );
    let filled = egui::Rect::from_min_size(
        rect.min,
        egui::vec2(rect.width() * share.clamp(0.0, 1.0) as f32, rect.height()),
    );
    let colour = shown_as.map_or(palette::SLIDER, palette::case_colour);
    ui.painter().rect_filled(filled, 2.0, colour32(colour));
}
