//! The headline over the charts: case 2's peak force against case 1's and, beside it, the
//! moment (or, on a projector charting it, the actuators' power), with the cases' names.

use egui::RichText;

use super::OrthoglideApp;
use super::bottom::{room_pt, shrunk_to, text_width_pt};
use super::layout::Layout;
use crate::physics::summary::Figure;
use crate::scene::palette;
use crate::ui::charts::ChartKind;
use crate::ui::{colour32, wording};

/// What the headline's actuator power says on hover.
const POWER_HOVER: &str = "What the balance costs the actuators: the largest power |f \u{3c1}'| of \
    any actuator, case 2 relative to case 1 (Compare all profiles lists it for every profile)";

impl OrthoglideApp {
    /// How much of a bang-bang COM line's reduction the profile alone gives, as a sentence of
    /// its own: the Explain panel's lesson, solved once per change of the settings and only
    /// once asked for.
    fn headline_lesson(&mut self) -> Option<String> {
        let (_, sentence) = self.explain_lesson()?;
        let mut letters = sentence.chars();
        let first = letters.next()?;
        Some(first.to_uppercase().chain(letters).collect())
    }

    /// "COM line · bang-bang against platform line · quintic": case 2 against case 1, as the
    /// headline's percentages read.
    fn case_names(&self) -> Option<String> {
        match self.solution.cases.as_slice() {
            [baseline, balanced, ..] => {
                Some(format!("{} against {}", balanced.title, baseline.title))
            }
            _ => None,
        }
    }

    /// Whether the headline gives what the balance costs the actuators (`power` % higher, under
    /// a headline of `headline_pt`) beside what it saves the frame: where the screen has the
    /// room, on a phone or a tablet where it and the cases' names share one row (a tablet's; on a
    /// phone's it took a row from the one chart), never on a projector, whose chart may say it.
    fn power_after_moment(&self, ui: &egui::Ui, power: f64, headline_pt: f32) -> bool {
        match self.screen.layout {
            Layout::Wide => true,
            Layout::Narrow => {
                let power_text = wording::change(wording::PEAK_ACTUATOR_POWER, power);
                let names_pt = self.case_names().map_or(0.0, |names| {
                    text_width_pt(ui, &names, names_wanted_pt(headline_pt))
                });
                text_width_pt(ui, &power_text, headline_pt * 0.7)
                    + ui.spacing().item_spacing.x
                    + names_pt
                    <= ui.available_width()
            }
            Layout::Presentation => false,
        }
    }

    /// The headline: case 2's peak force and moment against case 1's, the force at `size`
    /// points, and both cases' names in their colours unless `names_said_below` (a projector's
    /// readout under the headline says "COM line · bang-bang 1.314 N against platform line ·
    /// quintic 1.826 N" in its colours, larger: beside it, this line's 13 pt names were the
    /// smallest text on the projected screen, and said it again).
    pub(super) fn reductions(&mut self, ui: &mut egui::Ui, size: f32, names_said_below: bool) {
        let (force, moment) = (
            self.solution.force_reduction_percent(1),
            self.solution.moment_reduction_percent(1),
        );
        let power = self
            .solution
            .reduction_percent(1, Figure::PeakActuatorPower);
        // A projector charting the actuators' power says what the balance costs them where it
        // says the moment otherwise: beside the force, the figure its one chart shows.
        let power_beside = self.screen.layout == Layout::Presentation
            && self.presented_kind() == ChartKind::LargestActuatorPower;
        // None where the baseline has no peak to compare with (a motion of zero length).
        let texts = force.zip(moment).map(|(force, moment)| {
            let (force_text, force_colour) = wording::reduction(wording::PEAK_FORCE, force);
            let (second_text, second_colour) = match power.filter(|_| power_beside) {
                Some(power) => (
                    wording::change(wording::PEAK_ACTUATOR_POWER, power),
                    palette::TEXT,
                ),
                None => wording::reduction(wording::PEAK_MOMENT, moment),
            };
            // The force and the moment on one row, in type up to a seventh smaller where the
            // row is short: "shaking" made a phone's moment wrap onto a row of its own, taken
            // from the charts' height.
            let row_pt = text_width_pt(ui, &force_text, size)
                + text_width_pt(ui, &second_text, size * 0.7)
                + ui.spacing().item_spacing.x;
            let size = shrunk_to(size, row_pt, ui.available_width(), size * 6.0 / 7.0);
            (size, force_text, force_colour, second_text, second_colour)
        });
        let power_after = power.filter(|&power| {
            let headline_pt = texts.as_ref().map_or(size, |(size, ..)| *size);
            self.power_after_moment(ui, power, headline_pt)
        });
        text_rows(ui, |ui| {
            ui.horizontal_wrapped(|ui| {
                if let Some((size, force_text, force_colour, second_text, second_colour)) = texts {
                    ui.label(
                        RichText::new(force_text)
                            .size(size)
                            .strong()
                            .color(colour32(force_colour)),
                    )
                    .on_hover_ui(|ui| {
                        ui.label("Peak shaking force of case 2 relative to case 1.");
                        // Where the reduction comes from, for whoever asks: the headline credits
                        // all of it to the method, and most of it is the profile's.
                        if let Some(lesson) = self.headline_lesson() {
                            ui.label(lesson);
                        }
                    });
                    // Whole, on the next row where the rest of this one is too short: at 360 pt its
                    // "lower" wrapped alone onto the next line.
                    ui.add(
                        egui::Label::new(
                            RichText::new(second_text)
                                .size(size * 0.7)
                                .color(colour32(second_colour)),
                        )
                        .wrap_mode(egui::TextWrapMode::Extend),
                    )
                    .on_hover_text(if power_beside {
                        POWER_HOVER
                    } else {
                        "Peak shaking moment of case 2 relative to case 1"
                    });
                    if let Some(power) = power_after {
                        ui.add(
                            egui::Label::new(
                                RichText::new(wording::change(wording::PEAK_ACTUATOR_POWER, power))
                                    .size(size * 0.7)
                                    .color(colour32(palette::TEXT)),
                            )
                            .wrap_mode(egui::TextWrapMode::Extend),
                        )
                        .on_hover_text(POWER_HOVER);
                    }
                }
                if names_said_below {
                    return;
                }
                if let (Some(names), [baseline, balanced, ..]) =
                    (self.case_names(), self.solution.cases.as_slice())
                {
                    // Short enough for the paper's cases at 1280 px; longer names (a profile
                    // with its parameter) shrink to the rest of the row rather than wrap
                    // the baseline's name onto a line of its own.
                    let least_pt = 11.0;
                    let wanted_pt = names_wanted_pt(size);
                    let mut font_size = fitted_size(ui, &names, wanted_pt, least_pt);
                    // Still too long at the least size: a line of its own, not split after
                    // "against".
                    if font_size <= least_pt && text_width_pt(ui, &names, least_pt) > room_pt(ui) {
                        ui.end_row();
                        // A row of their own: as large as it allows.
                        font_size = fitted_size(ui, &names, wanted_pt, least_pt);
                    }
                    // Each name in its case's colour: for a chart without a legend (a phone's, a
                    // narrow one's, a projector's) this line is the legend.
                    let mut job = egui::text::LayoutJob::default();
                    let font = egui::FontId::proportional(font_size);
                    for (text, colour) in [
                        (balanced.title.as_str(), palette::case_text_colour(1)),
                        (" against ", palette::TEXT),
                        (baseline.title.as_str(), palette::case_text_colour(0)),
                    ] {
                        let format = egui::TextFormat::simple(font.clone(), colour32(colour));
                        job.append(text, 0.0, format);
                    }
                    ui.label(job);
                }
            })
        });
    }
}

/// Runs `add_rows` at egui's own least row height: these rows hold text, and a phone's
/// finger-sized controls (`Layout::control_height_pt`) made each of them 40 pt tall, taken from
/// the 3D view.
pub(super) fn text_rows<R>(ui: &mut egui::Ui, add_rows: impl FnOnce(&mut egui::Ui) -> R) -> R {
    ui.scope(|ui| {
        ui.spacing_mut().interact_size.y = egui::style::Spacing::default().interact_size.y;
        add_rows(ui)
    })
    .inner
}

/// The size the cases' names are written at where they fit, under a headline of `headline_pt`:
/// 13 pt at the least, as on a phone this line is the charts' only legend, and at 11 pt it was
/// the smallest text on the screen.
fn names_wanted_pt(headline_pt: f32) -> f32 {
    (headline_pt * 0.45).max(13.0)
}

/// The font size at which `text` fits the rest of the row: `wanted_pt`, or smaller down to
/// `least_pt` (below that it wraps, as any label does).
fn fitted_size(ui: &egui::Ui, text: &str, wanted_pt: f32, least_pt: f32) -> f32 {
    shrunk_to(
        wanted_pt,
        text_width_pt(ui, text, wanted_pt),
        room_pt(ui),
        least_pt,
    )
}
