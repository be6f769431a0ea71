//! The parameters panel: motion, the two cases, the robot and the view.

use egui::RichText;

use super::OrthoglideApp;
use super::settings::Settings;
use crate::physics::{CaseSpec, PlanningMode, Profile};

const AXES: [&str; 3] = ["x", "y", "z"];
const FIELD_WIDTH: f32 = 64.0;

fn profile_label(profile: &Profile) -> &'static str {
    match profile {
        Profile::Quintic => "quintic",
        Profile::BangBang => "bang-bang",
        Profile::Trapezoidal { .. } => "trapezoidal",
        Profile::Cycloidal => "cycloidal",
        Profile::SCurve { .. } => "s-curve (jerk-limited)",
    }
}

/// A field's id per axis, for the vector rows.
const FROM_IDS: [&str; 3] = ["from x", "from y", "from z"];
const TO_IDS: [&str; 3] = ["to x", "to y", "to z"];

impl OrthoglideApp {
    /// Applies one committed field: a parse error or a refused state leaves everything as it was.
    fn commit_number(
        &mut self,
        what: &str,
        committed: Option<Result<f64, String>>,
        apply: impl FnOnce(&mut Settings, f64),
    ) {
        match committed {
            None => {}
            Some(Err(reason)) => self.refuse(format!("{what}: {reason}")),
            Some(Ok(value)) => self.propose(&format!("{what} = {value}"), |s| apply(s, value)),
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
            let committed = self
                .fields
                .number(ui, ids[axis], value, FIELD_WIDTH, &tooltip);
            self.commit_number(ids[axis], committed, |s, v| {
                if end {
                    s.to_m[axis] = v;
                } else {
                    s.from_m[axis] = v;
                }
            });
        }
        ui.end_row();
    }

    fn case_row(&mut self, ui: &mut egui::Ui, index: usize) {
        let case = self.settings.cases[index];
        let mut mode = case.mode;
        let mut profile = case.profile;
        let role = if index == 0 { "baseline" } else { "balanced" };
        ui.label(format!("case {} ({role})", index + 1));
        ui.horizontal(|ui| {
            egui::ComboBox::from_id_salt(("mode", index))
                .selected_text(mode.name())
                .show_ui(ui, |ui| {
                    for option in PlanningMode::ALL {
                        ui.selectable_value(&mut mode, option, option.name());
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
            let committed = self.fields.number(ui, id, value, FIELD_WIDTH, tooltip);
            self.commit_number(id, committed, move |s, v| {
                s.cases[index].profile = match s.cases[index].profile {
                    Profile::Trapezoidal { .. } => Profile::Trapezoidal { accel_fraction: v },
                    _ => Profile::SCurve { jerk_fraction: v },
                }
            });
            ui.end_row();
        }
        let chosen = CaseSpec { mode, profile };
        if chosen != case {
            self.propose(&format!("case {} = {chosen}", index + 1), |s| {
                s.cases[index] = chosen
            });
        }
    }

    fn robot_rows(&mut self, ui: &mut egui::Ui) {
        type Field = (
            &'static str,
            &'static str,
            fn(&Settings) -> f64,
            fn(&mut Settings, f64),
        );
        let rows: [Field; 8] = [
            (
                "L [m]",
                "Parallelogram leg length L",
                |s| s.params.geometry.leg_length_m,
                |s, v| s.params.geometry.leg_length_m = v,
            ),
            (
                "l [m]",
                "Slider offset l of the joint A from B",
                |s| s.params.geometry.slider_offset_m,
                |s, v| s.params.geometry.slider_offset_m = v,
            ),
            (
                "leg mass m1 [kg]",
                "Mass of one parallelogram leg",
                |s| s.params.masses.leg_kg,
                |s, v| s.params.masses.leg_kg = v,
            ),
            (
                "slider mass m2 [kg]",
                "Mass of one slider",
                |s| s.params.masses.slider_kg,
                |s, v| s.params.masses.slider_kg = v,
            ),
            (
                "platform mass m3 [kg]",
                "Mass of the platform alone",
                |s| s.params.masses.platform_kg,
                |s, v| s.params.masses.platform_kg = v,
            ),
            (
                "payload [kg]",
                "Mass carried at the tool point, added to the platform",
                |s| s.params.masses.payload_kg,
                |s, v| s.params.masses.payload_kg = v,
            ),
            (
                "leg fraction lambda",
                "Leg mass centre at B + lambda (C - B); 0.5 in the paper",
                |s| s.params.mass_centres.leg_fraction,
                |s, v| s.params.mass_centres.leg_fraction = v,
            ),
            (
                "slider fraction mu",
                "Slider mass centre at B + mu (A - B); 0.5 in the paper",
                |s| s.params.mass_centres.slider_fraction,
                |s, v| s.params.mass_centres.slider_fraction = v,
            ),
        ];
        for (label, tooltip, get, set) in rows {
            ui.label(label).on_hover_text(tooltip);
            let committed =
                self.fields
                    .number(ui, label, get(&self.settings), FIELD_WIDTH, tooltip);
            self.commit_number(label, committed, set);
            ui.end_row();
        }
    }

    /// The left panel's contents.
    pub(super) fn controls(&mut self, ui: &mut egui::Ui) {
        egui::ScrollArea::vertical().show(ui, |ui| {
            ui.label(RichText::new("Motion").strong());
            egui::Grid::new("motion").num_columns(4).show(ui, |ui| {
                self.vector_row(ui, "start [m]", FROM_IDS, false);
                self.vector_row(ui, "target [m]", TO_IDS, true);
            });
            egui::Grid::new("duration").num_columns(2).show(ui, |ui| {
                ui.label("duration [s]");
                let committed = self.fields.number(
                    ui,
                    "duration",
                    self.settings.duration_s,
                    FIELD_WIDTH,
                    "Duration of the motion, > 0 s",
                );
                self.commit_number("duration", committed, |s, v| s.duration_s = v);
                ui.end_row();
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
                self.propose("prototype parameters", |s| s.params = Default::default());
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
        });
    }
}
