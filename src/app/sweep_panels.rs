//! The panels under the target's figures on the *Map* tab: what the comparison becomes as the
//! payload varies (and what a plan that ignores it loses) or as the duration does (what the
//! balance costs the actuators at each speed), of the quantity the map shows.

use egui::RichText;

use super::OrthoglideApp;
use super::buttons::choice;
use super::duration_sweep;
use super::map_view::LIVE_SAMPLES;
use super::payload_sweep;
use super::refusal::Cause;
use super::settings::{Settings, Varied};
use crate::physics::param_table::{self, ParamId};
use crate::physics::{Comparison, Keep};
use crate::ui::duration_chart::{self, DurationCurves};
use crate::ui::heatmap::MapQuantity;
use crate::ui::payload_chart::{self, PayloadCurves};
use crate::units::to_significant;

/// What the payload panel's one-click example carries beyond the planned payload, in kg: about
/// half the platform's mass, enough to show in the figures.
const DEMO_PAYLOAD_KG: f64 = 0.5;
/// The sweep charts' height, in points: the payload chart's two curves and their gap read at
/// this size.
const SWEEP_CHART_HEIGHT_PT: f32 = 130.0;

/// What the panels last computed, for which inputs (what they show is the view's,
/// `View::map`, which a link keeps).
#[derive(Default)]
pub(crate) struct SweepPanels {
    /// The last payload comparison, for its settings and planned payload.
    payload_run: Kept<(Settings, f64), Comparison>,
    /// The same for the chart against the carried payload.
    payload_curves: Kept<(Settings, f64), PayloadCurves>,
    /// The durations the chart spans, first and last, in s; None until the panel is shown.
    duration_span_s: Option<(f64, f64)>,
    /// The chart against the duration, for its settings and span.
    duration_curves: Kept<(Settings, (f64, f64)), DurationCurves>,
}

impl OrthoglideApp {
    /// Where the sweep chart shown went, for tests and tools.
    fn report_sweep_plot(&mut self, ui: &egui::Ui, rect: egui::Rect) {
        self.screen.report.sweep_plot_px =
            Some(super::layout::css_rect(rect, ui.ctx().zoom_factor()));
    }

    /// The choice of what varies, then its panel.
    pub(super) fn sweep_panels(&mut self, ui: &mut egui::Ui) {
        let before = self.view.map.varied;
        ui.horizontal(|ui| {
            ui.heading("Vary");
            let varied = &mut self.view.map.varied;
            choice(ui, varied, Varied::Payload, "the payload")
                .on_hover_text("The payload carried, and a plan that ignores it");
            choice(ui, varied, Varied::Duration, "the duration")
                .on_hover_text("The motion made faster or slower");
        });
        if self.view.map.varied != before {
            // Opened again, the duration chart spans the motion's duration as it is now.
            self.map.sweeps.duration_span_s = None;
        }
        match self.view.map.varied {
            Varied::Payload => self.payload_panel(ui),
            Varied::Duration => self.duration_panel(ui),
        }
    }

    /// The comparison at durations around the motion's, and what it says.
    fn duration_panel(&mut self, ui: &mut egui::Ui) {
        let spec = param_table::spec(ParamId::Duration);
        let mut duration_s = self.settings.duration_s;
        ui.horizontal(|ui| {
            ui.label("duration (the Motion panel's):");
            let changed = add_param_value(ui, spec, &mut duration_s)
                .on_hover_text("The motion's duration (the Motion panel's)")
                .changed();
            if changed {
                self.propose(Cause::Field(spec.key), |s| s.duration_s = duration_s);
            }
        });
        // The span stays while the duration lies in it, so that a click moves the marked line
        // over a chart that stays put; a duration typed outside it centres a new one.
        let duration_s = self.settings.duration_s;
        let span_s = match self.map.sweeps.duration_span_s {
            Some((first_s, last_s)) if (first_s..=last_s).contains(&duration_s) => {
                (first_s, last_s)
            }
            _ => duration_sweep::span_around(duration_s),
        };
        self.map.sweeps.duration_span_s = Some(span_s);
        let settings = &self.settings;
        let curves = kept(
            &mut self.map.sweeps.duration_curves,
            (settings.clone(), span_s),
            || duration_sweep::duration_curves(settings, span_s, LIVE_SAMPLES).ok(),
        );
        let Some(curves) = curves else {
            ui.label("the motion does not solve at these durations");
            return;
        };
        let quantity = self.view.map.quantity;
        if let Some(lesson) = curves.lesson(quantity) {
            ui.label(lesson);
        }
        ui.add_space(6.0);
        caption_with_other_quantity(
            ui,
            duration_chart::caption(quantity),
            &mut self.view.map.quantity,
        );
        let failed = curves.failed_points();
        if failed > 0 {
            ui.label(format!(
                "{failed} of {} durations do not solve (gaps in the line)",
                curves.durations_s.len()
            ));
        }
        let response = duration_chart::show(ui, curves, quantity, SWEEP_CHART_HEIGHT_PT);
        self.report_sweep_plot(ui, response.plot_rect);
        if let Some(duration_s) = response.clicked {
            let duration_s = to_significant(duration_s, 3);
            self.propose(Cause::Field(spec.key), |s| s.duration_s = duration_s);
        }
    }

    /// The plan made for one payload, run with the payload carried.
    fn payload_panel(&mut self, ui: &mut egui::Ui) {
        // The Robot panel's spec for the same value: its range, and its id, so that a refusal
        // marks the panel's row too.
        let payload = param_table::spec(ParamId::Payload);
        let mut carried_kg = self.settings.params.masses.payload_kg;
        ui.horizontal(|ui| {
            // One value with the parameters' payload, which a newcomer took for a second one.
            ui.label("carried (the robot's payload):");
            let changed = add_param_value(ui, payload, &mut carried_kg)
                .on_hover_text("The payload the robot carries (the Robot panel's payload)")
                .changed();
            if changed {
                self.propose(Cause::Field(payload.key), |s| {
                    s.params.masses.payload_kg = carried_kg;
                });
            }
        });
        ui.horizontal(|ui| {
            ui.label("planned for:");
            add_param_value(ui, payload, &mut self.view.map.planned_payload_kg);
        });
        self.payload_figures(ui, payload);
        self.payload_chart(ui, payload);
    }

    /// What the plan made for the planned payload loses on the robot carrying another, or a
    /// button that sets such a payload.
    fn payload_figures(&mut self, ui: &mut egui::Ui, payload: &param_table::ParamSpec) {
        let planned_kg = self.view.map.planned_payload_kg;
        let settings = &self.settings;
        let run = kept(
            &mut self.map.sweeps.payload_run,
            (settings.clone(), planned_kg),
            || {
                let mut planner = settings.params;
                planner.masses.payload_kg = planned_kg;
                Comparison::run_planned(
                    &settings.params,
                    &planner,
                    &settings.request(),
                    &settings.cases,
                    Keep::Summary,
                )
                .ok()
            },
        );
        let Some(run) = run else {
            ui.label("the plan for that payload does not solve on this motion");
            return;
        };
        if !plans_differ(self.settings.params.masses.payload_kg, planned_kg) {
            // Equal payloads: the plan knows the robot, nothing is lost, and the figures
            // below ("strays 0.00 mm") would only say so in numbers.
            ui.label(
                "The plan knows the payload, so the COM stays on its line. Set a carried \
                 payload other than the planned one to see what a plan that ignores it loses.",
            );
            // One click for a lecture: a part the plan was not told about.
            let demo_kg = if planned_kg + DEMO_PAYLOAD_KG <= payload.range.high {
                planned_kg + DEMO_PAYLOAD_KG
            } else {
                planned_kg - DEMO_PAYLOAD_KG
            };
            let label = format!(
                "Carry {} kg, planned for {} kg",
                super::fields::shown(demo_kg),
                super::fields::shown(planned_kg)
            );
            // In a row of its own, so that the column's justified layout leaves it its width.
            let clicked = ui
                .horizontal(|ui| {
                    ui.button(label)
                        .on_hover_text(
                            "Sets the carried payload; the plan stays made for the planned one",
                        )
                        .clicked()
                })
                .inner;
            if clicked {
                self.propose(Cause::Field(payload.key), |s| {
                    s.params.masses.payload_kg = demo_kg;
                });
            }
            return;
        }
        // The quantity the map shows: a lecturer who switched to the actuators' power sees its
        // cost under the wrong plan too.
        let quantity = self.view.map.quantity;
        let figure = quantity.summary_figure();
        let informed = self.solution.reduction_percent(1, figure);
        let actual = run.reduction_percent(1, figure);
        if let (Some(informed), Some(actual)) = (informed, actual) {
            ui.label(RichText::new(quantity.worded(actual)).strong());
            ui.label(format!(
                "with the plan made for {} kg; a plan that knows the payload: {}",
                super::fields::shown(self.view.map.planned_payload_kg),
                quantity.worded_as("", informed).trim()
            ));
        }
        if let Some(case) = run.cases.last() {
            ui.label(format!(
                "{}: the COM strays up to {:.2} mm from its line",
                case.title,
                case.summary.max_com_deviation_m * 1e3
            ));
        }
    }

    /// The map's quantity against the carried payload, under a plan that knows it and under the
    /// planned payload's: where the two part is what ignoring the payload costs.
    fn payload_chart(&mut self, ui: &mut egui::Ui, payload: &param_table::ParamSpec) {
        let planned_kg = self.view.map.planned_payload_kg;
        let settings = &self.settings;
        let curves = kept(
            &mut self.map.sweeps.payload_curves,
            (settings.clone(), planned_kg),
            || {
                payload_sweep::payload_curves(
                    settings,
                    planned_kg,
                    LIVE_SAMPLES,
                    payload.range.high,
                )
                .ok()
            },
        );
        let Some(curves) = curves else {
            return;
        };
        ui.add_space(6.0);
        let quantity = self.view.map.quantity;
        let caption = payload_chart::caption(
            quantity,
            &format!("{} kg", super::fields::shown(planned_kg)),
        );
        caption_with_other_quantity(ui, caption, &mut self.view.map.quantity);
        let failed = curves.failed_points();
        if failed > 0 {
            ui.label(format!(
                "{failed} of {} payloads do not solve on this motion (gaps in the lines)",
                curves.payloads_kg.len()
            ));
        }
        let response = payload_chart::show(ui, curves, quantity, SWEEP_CHART_HEIGHT_PT);
        self.report_sweep_plot(ui, response.plot_rect);
        if let Some(kg) = response.clicked {
            // Three figures: a click's float noise would have written "0.4537 kg" in the field.
            let kg = to_significant(kg, 3);
            self.propose(Cause::Field(payload.key), |s| {
                s.params.masses.payload_kg = kg;
            });
        }
    }
}

/// A chart's caption, and after it a link to the chart of the other side of the balance:
/// what the force gains and what the actuators pay are one *Show:* choice apart, at the
/// Map tab's top, and a reader of the payload's force chart did not find the cost.
fn caption_with_other_quantity(ui: &mut egui::Ui, caption: String, shown: &mut MapQuantity) {
    let (words, other) = match *shown {
        MapQuantity::Force | MapQuantity::Moment => {
            ("the actuators' cost", MapQuantity::ActuatorPower)
        }
        MapQuantity::ActuatorPower => ("the shaking force", MapQuantity::Force),
    };
    ui.horizontal_wrapped(|ui| {
        // A sentence of its own: run on after "a click sets it", the link read as
        // the caption's last words.
        ui.label(format!("{caption}."));
        // Whole, on the next row where the caption's last leaves too little: split over two,
        // its words were two pieces far apart.
        ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Extend);
        let link = ui
            .link(format!("Show {words}"))
            .on_hover_text("The same as the Show: choice above: the map and both charts");
        if link.clicked() {
            *shown = other;
        }
    });
}

/// Whether a plan made for `planned_kg` is another than one for the `carried_kg`: apart by half
/// the panel's last shown digit (0.01 kg), so that a drag's float noise counts as the same.
pub(super) fn plans_differ(carried_kg: f64, planned_kg: f64) -> bool {
    (carried_kg - planned_kg).abs() >= 0.005
}

/// What was computed for some inputs (None where it failed), kept until they change.
type Kept<K, T> = Option<(K, Option<T>)>;

/// `slot`'s value for `key`, computed again where the key has changed (the settings are plain
/// values: a key a frame costs a copy of them).
fn kept<K: PartialEq, T>(
    slot: &mut Kept<K, T>,
    key: K,
    compute: impl FnOnce() -> Option<T>,
) -> Option<&T> {
    let fresh = slot.as_ref().is_some_and(|(kept, _)| *kept == key);
    if !fresh {
        *slot = Some((key, compute()));
    }
    slot.as_ref().and_then(|(_, value)| value.as_ref())
}

/// Adds a parameter's drag value, written as its field in the Motion or Robot panel writes it
/// ("0 kg", "0.125 kg": two fixed decimals wrote the panel's 0 as "0.00" and its 0.125 as
/// "0.12") and over the field's range, so the two read as one value; at rest in the fields'
/// colour, since in egui's grey, beside the panel's buttons, a reviewer took "0 kg" for a
/// button or a disabled control.
fn add_param_value(
    ui: &mut egui::Ui,
    spec: &param_table::ParamSpec,
    value: &mut f64,
) -> egui::Response {
    let unit = spec.range.unit;
    let field = egui::DragValue::new(value)
        .range(spec.range.low..=spec.range.high)
        .speed(0.01)
        .custom_formatter(|value, _| super::fields::shown(value))
        .suffix(format!(" {unit}"));
    ui.scope(|ui| {
        let visuals = ui.visuals_mut();
        visuals.widgets.inactive.weak_bg_fill = visuals.text_edit_bg_color();
        ui.add(field)
    })
    .inner
}
