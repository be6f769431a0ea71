//! The parameters panel: motion, the two cases, the robot and the view.

use egui::RichText;

use super::fields::shown;
use super::layout::Layout;
use super::refusal::{Cause, Refusal, Typed};
use super::settings::Settings;
use super::{OrthoglideApp, Status};
use crate::physics::param_table::{Access, DURATION, ROBOT_FIELDS};
use crate::physics::{CaseSpec, PlanningMode, Profile};
use crate::scene::palette;
use crate::ui::wording;

const AXES: [&str; 3] = ["x", "y", "z"];
const FIELD_WIDTH: f32 = 64.0;
/// Start and target coordinates: wide enough for a sign and three decimals ("-0.075" was cut
/// to "-0.07" at `FIELD_WIDTH`); the rows have room, unlike gravity's beside its long label.
const POSE_FIELD_WIDTH: f32 = 74.0;

fn profile_label(profile: &Profile) -> &'static str {
    match profile {
        Profile::SCurve { .. } => "S-curve (jerk-limited)",
        _ => profile.kind_title(),
    }
}

/// A field's id per axis, for the vector rows.
const FROM_IDS: [&str; 3] = ["from x", "from y", "from z"];
const TO_IDS: [&str; 3] = ["to x", "to y", "to z"];
/// The one vector parameter of the robot table (gravity).
const VECTOR_IDS: [&str; 3] = ["gravity x", "gravity y", "gravity z"];

impl OrthoglideApp {
    /// Whether the current refusal is about the field `id`.
    fn marked(&self, id: &str) -> bool {
        self.status
            .refusal()
            .is_some_and(|r| matches!(r.cause, Cause::Field(field) if field == id))
    }

    /// Under a row whose field was refused: the refusal in plain words, the formula on hover.
    fn refusal_row(&mut self, ui: &mut egui::Ui, ids: &[&str]) {
        let Some(refusal) = self.status.refusal() else {
            return;
        };
        if ids.iter().any(|id| self.marked(id)) {
            // In body text, across the panel from the row's left edge: one grid cell would be
            // as narrow as its column (or push the fields aside as it grew), so the words are
            // laid out at the panel's width and the row only reserves their height.
            let left = ui.cursor().left();
            let wrap_width =
                (ui.clip_rect().right() - left - ui.spacing().item_spacing.x).max(80.0);
            let shown = refusal.shown();
            let galley = ui.painter().layout(
                shown.clone(),
                egui::TextStyle::Body.resolve(ui.style()),
                crate::ui::colour32(palette::REFUSED),
                wrap_width,
            );
            let (rect, _) =
                ui.allocate_exact_size(egui::vec2(0.0, galley.size().y), egui::Sense::hover());
            let text_rect = egui::Rect::from_min_size(rect.left_top(), galley.size());
            ui.painter()
                .galley(text_rect.min, galley, crate::ui::colour32(palette::REFUSED));
            // Painted text is invisible to a screen reader: the hover area carries the words.
            let response = ui.interact(
                text_rect,
                egui::Id::unique(("refusal", ids[0])),
                egui::Sense::hover(),
            );
            response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Label, true, &shown));
            response.on_hover_text(&refusal.detail);
            ui.end_row();
            // Said here, in sight: the status line over the 3D view need not say it again.
            self.screen.refusal_beside_field |= ui.is_rect_visible(text_rect);
        }
    }

    /// Applies one committed field: a parse error or a refused state leaves everything as it was.
    /// `unit` goes after the kept value ("kept 1 s"); empty for a bare number.
    fn commit_number(
        &mut self,
        id: &'static str,
        committed: Option<Result<f64, String>>,
        (kept, unit): (f64, &str),
        apply: impl FnOnce(&mut Settings, f64),
    ) {
        match committed {
            None => {}
            Some(Err(reason)) => self.refuse(Refusal::of_field(id, reason)),
            Some(Ok(value)) => {
                self.propose(Cause::Field(id), |s| apply(s, value));
                // The field shows the last valid value again: say which value was refused.
                if let Status::Refused(refusal) = &mut self.status
                    && refusal.cause == Cause::Field(id)
                {
                    refusal.typed = Some(Typed {
                        refused: shown(value),
                        kept: if unit.is_empty() {
                            shown(kept)
                        } else {
                            wording::with_symbols(&format!("{} {unit}", shown(kept)))
                        },
                    });
                }
            }
        }
    }

    fn vector_row(&mut self, ui: &mut egui::Ui, label: &str, ids: [&'static str; 3], end: bool) {
        ui.label(label);
        for axis in 0..3 {
            let value = if end {
                self.settings.to_m[axis]
            } else {
                self.settings.from_m[axis]
            };
            let tooltip = format!(
                "{} platform pose, {} coordinate in metres (Enter to apply)",
                if end { "Target" } else { "Start" },
                AXES[axis]
            );
            let marked = self.marked(ids[axis]);
            let committed =
                self.fields
                    .number(ui, ids[axis], value, POSE_FIELD_WIDTH, &tooltip, marked);
            self.commit_number(ids[axis], committed, (value, "m"), |s, v| {
                if end {
                    s.to_m[axis] = v;
                } else {
                    s.from_m[axis] = v;
                }
            });
        }
        ui.end_row();
        self.refusal_row(ui, &ids);
    }

    fn case_row(&mut self, ui: &mut egui::Ui, index: usize) {
        let case = self.settings.cases[index];
        let mut mode = case.mode;
        let mut profile = case.profile;
        // Case 2 is whatever is compared with the baseline: "balanced" was wrong for a
        // platform-line case loaded from the ranking.
        let role = if index == 0 { "baseline" } else { "compared" };
        ui.label(format!("case {} ({role})", index + 1));
        ui.horizontal(|ui| {
            egui::ComboBox::from_id_salt(("mode", index))
                .selected_text(mode.title())
                .show_ui(ui, |ui| {
                    for option in PlanningMode::ALL {
                        ui.selectable_value(&mut mode, option, option.title());
                    }
                })
                .response
                .on_hover_text(
                    "What moves on a straight line: the platform, or the common centre of mass",
                );
            egui::ComboBox::from_id_salt(("profile", index))
                .selected_text(profile_label(&profile))
                .show_ui(ui, |ui| {
                    for option in Profile::catalogue() {
                        let selected =
                            std::mem::discriminant(&option) == std::mem::discriminant(&profile);
                        if ui
                            .selectable_label(selected, profile_label(&option))
                            .clicked()
                            && !selected
                        {
                            profile = option;
                        }
                    }
                })
                .response
                .on_hover_text("The motion profile s(tau) along that line");
        });
        ui.end_row();
        let parameter = match profile {
            Profile::Trapezoidal { accel_fraction } => Some(("accel fraction", accel_fraction)),
            Profile::SCurve { jerk_fraction } => Some(("jerk fraction", jerk_fraction)),
            _ => None,
        };
        if let Some((name, value)) = parameter {
            ui.label(format!("  {name}"));
            let id: &'static str = if index == 0 {
                "case 1 parameter"
            } else {
                "case 2 parameter"
            };
            let tooltip = match profile {
                Profile::Trapezoidal { .. } => "Share of the time spent accelerating, in (0, 0.5]",
                _ => {
                    "Share of each half spent ramping the acceleration, in (0, 1]; towards 0 it becomes bang-bang"
                }
            };
            let marked = self.marked(id);
            let committed = self
                .fields
                .number(ui, id, value, FIELD_WIDTH, tooltip, marked);
            self.commit_number(id, committed, (value, ""), move |s, v| {
                s.cases[index].profile = match s.cases[index].profile {
                    Profile::Trapezoidal { .. } => Profile::Trapezoidal { accel_fraction: v },
                    _ => Profile::SCurve { jerk_fraction: v },
                }
            });
            ui.end_row();
            self.refusal_row(ui, &[id]);
        }
        let chosen = CaseSpec { mode, profile };
        if chosen != case {
            self.propose(Cause::Other, |s| s.cases[index] = chosen);
        }
    }

    /// One row per robot parameter, straight from the parameter table.
    fn robot_rows(&mut self, ui: &mut egui::Ui) {
        for field in &ROBOT_FIELDS {
            let spec = &field.spec;
            let unit = spec.range.unit;
            let label = wording::with_symbols(&if unit.is_empty() {
                spec.label.to_string()
            } else {
                format!("{} [{unit}]", spec.label)
            });
            let tooltip =
                wording::with_symbols(&format!("{}; {}", spec.tooltip, spec.requirement()));
            ui.label(&label).on_hover_text(&tooltip);
            match field.access {
                Access::Scalar { get, set } => {
                    let value = get(&self.settings.params);
                    let marked = self.marked(spec.key);
                    let committed =
                        self.fields
                            .number(ui, spec.key, value, FIELD_WIDTH, &tooltip, marked);
                    self.commit_number(spec.key, committed, (value, unit), |s, v| {
                        set(&mut s.params, v);
                    });
                    ui.end_row();
                    self.refusal_row(ui, &[spec.key]);
                }
                Access::Vector { get, set } => {
                    ui.horizontal(|ui| {
                        for axis in 0..3 {
                            let value = get(&self.settings.params)[axis];
                            let id = VECTOR_IDS[axis];
                            let marked = self.marked(id);
                            let committed =
                                self.fields
                                    .number(ui, id, value, FIELD_WIDTH, &tooltip, marked);
                            self.commit_number(id, committed, (value, unit), |s, v| {
                                let mut vector = get(&s.params);
                                vector[axis] = v;
                                set(&mut s.params, vector);
                            });
                        }
                    });
                    ui.end_row();
                    self.refusal_row(ui, &VECTOR_IDS);
                }
            }
        }
    }

    /// The left panel's contents.
    pub(super) fn controls(&mut self, ui: &mut egui::Ui) {
        let panel_bottom = ui.max_rect().bottom();
        egui::ScrollArea::vertical().show(ui, |ui| {
            // A grid cell offers a text field the column's width of the frame before, so
            // without a minimum the first fields never grew to their desired width.
            egui::Grid::new("motion")
                .num_columns(4)
                .min_col_width(POSE_FIELD_WIDTH)
                .show(ui, |ui| {
                    // The heading's row names the columns: a newcomer saw three numbers a
                    // row and no coordinate (a row of their own cost the key its place under
                    // the panel at 1280x720).
                    ui.label(RichText::new("Motion").strong());
                    // Each over its field: the grid's last cell spans the rest of the row.
                    let heading = egui::vec2(POSE_FIELD_WIDTH, ui.spacing().interact_size.y);
                    for axis in AXES {
                        ui.add_sized(heading, egui::Label::new(axis));
                    }
                    ui.end_row();
                    self.vector_row(ui, "start [m]", FROM_IDS, false);
                    self.vector_row(ui, "target [m]", TO_IDS, true);
                });
            egui::Grid::new("duration").num_columns(2).show(ui, |ui| {
                ui.label("duration [s]");
                let tooltip = format!("{}; {}", DURATION.tooltip, DURATION.requirement());
                let marked = self.marked("duration");
                let committed = self.fields.number(
                    ui,
                    "duration",
                    self.settings.duration_s,
                    FIELD_WIDTH,
                    &tooltip,
                    marked,
                );
                let kept = self.settings.duration_s;
                self.commit_number("duration", committed, (kept, "s"), |s, v| {
                    s.duration_s = v;
                });
                ui.end_row();
                self.refusal_row(ui, &["duration"]);
            });
            ui.separator();
            ui.label(RichText::new("Cases").strong());
            egui::Grid::new("cases").num_columns(2).show(ui, |ui| {
                self.case_row(ui, 0);
                self.case_row(ui, 1);
            });
            ui.separator();
            ui.label(RichText::new("Robot").strong());
            egui::Grid::new("robot")
                .num_columns(2)
                .show(ui, |ui| self.robot_rows(ui));
            if ui
                .button("Prototype parameters")
                .on_hover_text("Back to the LS2N prototype of the paper")
                .clicked()
            {
                self.propose(Cause::Other, |s| s.params = Default::default());
            }
            ui.separator();
            ui.label(RichText::new("View").strong());
            ui.checkbox(&mut self.view.show_both, "both robots")
                .on_hover_text("Draw both cases' robots, the baseline translucent");
            if !self.view.show_both {
                ui.horizontal(|ui| {
                    ui.label("animate");
                    for index in 0..2 {
                        ui.radio_value(
                            &mut self.view.selected_case,
                            index,
                            format!("case {}", index + 1),
                        )
                        .on_hover_text("Which case's robot moves");
                    }
                });
            }
            ui.checkbox(&mut self.view.show_workspace, "workspace box")
                .on_hover_text(
                    "The largest cube about home whose inverse condition number stays above 0.1",
                );
            ui.checkbox(&mut self.view.show_reachable, "reachable set")
                .on_hover_text(
                    "Every pose the robot reaches in its working mode: all legs reach, short of \
                     the parallel singularity",
                );
            if self.screen.layout == Layout::Wide {
                self.panel_key(ui, panel_bottom);
            }
        });
    }

    /// The key to the 3D view under the panel's last row, where the panel's height leaves room
    /// for all of it: a desktop's panel ended a third of the way up the window, while the key
    /// covered the view's bottom left (or waited behind a button there).
    fn panel_key(&mut self, ui: &mut egui::Ui, panel_bottom: f32) {
        let options = self.legend_options();
        let rows = crate::scene::comparison_legend(&self.solution, &options);
        let font_pt = egui::TextStyle::Small.resolve(ui.style()).size + 1.0;
        let spacing = ui.spacing().item_spacing;
        let words_width_pt = ui.available_width() - 2.2 * font_pt - spacing.x;
        let rows_pt: f32 = rows
            .iter()
            .map(|row| {
                let words = ui.fonts_mut(|fonts| {
                    fonts.layout(
                        row.text.clone(),
                        egui::FontId::proportional(font_pt),
                        egui::Color32::PLACEHOLDER,
                        words_width_pt,
                    )
                });
                words.size().y.max(font_pt) + spacing.y
            })
            .sum();
        // The separator and the heading, with a few points' margin for the scroll bar's sake:
        // a key that only just overflowed would bring one, and rewrap.
        let heading_pt = 2.0 * ui.text_style_height(&egui::TextStyle::Body) + 3.0 * spacing.y;
        let room_pt = panel_bottom - ui.cursor().top() - 8.0;
        self.screen.key_in_panel = heading_pt + rows_pt <= room_pt;
        if self.screen.key_in_panel {
            ui.separator();
            ui.label(RichText::new("Key to the 3D view").strong());
            crate::ui::overlay::legend_rows(ui, &rows, font_pt, true);
        }
    }
}
