//! The *Map* tab: the reduction over the slice through the current target (a click on a cell
//! moves the target there), the target's figures, and the sweep panels under them.

use super::OrthoglideApp;
use super::buttons::choice;
use super::layout::Layout;
use super::refusal::Cause;
use super::settings::{Settings, Varied};
use super::sweep_panels::SweepPanels;
use crate::physics::map::{MapSpec, Plane, ReductionMap, map_plane_with};
use crate::physics::sampling::Detail;
use crate::physics::{MotionRequest, Vec3};
use crate::ui::heatmap::{self, MapQuantity};

/// Grid points per side in the app: fine enough to see the pattern, coarse enough to redo
/// live on a software-rendered browser (25^2 cells x 2 cases x 101 samples).
const LIVE_RESOLUTION: usize = 25;
/// Samples per motion in the live map; the peaks move by well under 1 % against 1001.
pub(super) const LIVE_SAMPLES: usize = 101;
/// The slice covers the conditioned workspace and a little more.
const LIVE_EXTENT_M: f64 = 0.15;
/// Below this width (points) the target's figures go under the map rather than beside it.
const MAP_BESIDE_FIGURES_MIN_PT: f32 = 520.0;

/// What the *Map* tab last computed, for which inputs (what it shows is the view's, `View::map`).
#[derive(Default)]
pub(crate) struct MapPanel {
    /// The settings (target excluded but for the slice's offset) and the map made of them.
    computed: Option<(MapKey, Option<ReductionMap>)>,
    /// The payload and duration panels under the target's figures.
    pub(super) sweeps: SweepPanels,
    /// Building the last map, in milliseconds.
    pub(crate) last_map_ms: Option<f64>,
}

/// The inputs a map depends on; a target moved within the slice keeps the map.
#[derive(Debug, Clone)]
struct MapKey {
    settings: Settings,
    plane: Plane,
    at_m: f64,
    /// Whether the map works out the actuators (the quantity shown asks for them).
    detail: Detail,
}

impl MapKey {
    /// Whether the map made for this key can show what `wanted` asks: the same inputs, and the
    /// actuators too where `wanted` needs them. A map with the actuators holds the very force
    /// and moment peaks of one without (the same samples), so going back from the actuator
    /// power to the force redoes nothing.
    fn serves(&self, wanted: &MapKey) -> bool {
        self.settings == wanted.settings
            && self.plane == wanted.plane
            && self.at_m == wanted.at_m
            && (self.detail == wanted.detail || self.detail == Detail::Full)
    }

    fn of(settings: &Settings, plane: Plane, detail: Detail) -> Self {
        let (_, _, normal) = plane.axes();
        let mut settings = settings.clone();
        let at_m = settings.to_m[normal];
        settings.to_m = Vec3::zeros();
        Self {
            settings,
            plane,
            at_m,
            detail,
        }
    }
}

impl OrthoglideApp {
    pub(super) fn map_view(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("Slice:");
            for plane in Plane::ALL {
                choice(ui, &mut self.view.map.plane, plane, plane.name());
            }
            ui.separator();
            // The map's colours and the panels under the target's figures: one choice for all.
            ui.label("Show:").on_hover_text(
                "What the map's colours, the payload and duration charts and their figures show",
            );
            choice(ui, &mut self.view.map.quantity, MapQuantity::Force, "force");
            choice(
                ui,
                &mut self.view.map.quantity,
                MapQuantity::Moment,
                "moment",
            );
            // What the balance costs where: the question after "where does it pay off".
            choice(
                ui,
                &mut self.view.map.quantity,
                MapQuantity::ActuatorPower,
                "actuator power",
            )
            .on_hover_text(
                "The peak actuator power: the largest |force × speed| of any of the three \
                 actuators over the motion",
            );
            // Where each part of the reduction pays off, the profile's and the COM line's, on a
            // row of its own: after the colours, its last button wrapped away from the rest.
            ui.end_row();
            ui.label("Compare:");
            let cases = self.settings.cases;
            if let Some(pair) = super::teaching::comparison_buttons(ui, &cases, false) {
                self.propose(Cause::Other, |s| s.cases = pair);
            }
        });
        // In a user's words: what one cell is, then how many there are. A line of its own: run
        // on after the Compare buttons, it wrapped back under them.
        ui.label(format!(
            "Each cell: the motion from the start to that target, on the plane through the \
             current target ({LIVE_RESOLUTION}\u{d7}{LIVE_RESOLUTION} targets, \
             {LIVE_SAMPLES} samples each); click one to move the target there."
        ));
        let key = MapKey::of(
            &self.settings,
            self.view.map.plane,
            self.view.map.quantity.detail(),
        );
        if self
            .map
            .computed
            .as_ref()
            .is_none_or(|(k, _)| !k.serves(&key))
        {
            let started = web_time::Instant::now();
            let spec = MapSpec {
                plane: key.plane,
                at_m: key.at_m,
                extent_m: LIVE_EXTENT_M.min(self.settings.params.geometry.leg_length_m),
                resolution: LIVE_RESOLUTION,
            };
            let request = MotionRequest {
                samples: LIVE_SAMPLES,
                ..self.settings.request()
            };
            let params = &self.settings.params;
            // The settings were solved already, so only a cell can fail, and that is its status.
            // Kept with its key even when refused, so a refusal is not recomputed every frame.
            let map = map_plane_with(
                params,
                params,
                &request,
                &self.settings.cases,
                &spec,
                key.detail,
            )
            .ok();
            self.map.computed = Some((key, map));
            self.map.last_map_ms = Some(started.elapsed().as_secs_f64() * 1e3);
        }
        // Beside each other the map and the target's figures each take half the width; on a
        // phone held upright that left the map 60 pt wide, so there they stack.
        let width = ui.available_width();
        if width < MAP_BESIDE_FIGURES_MIN_PT {
            // Taller than wide by the title's and the range line's wrapped lines, which a
            // phone's narrow column takes above the square plot (the panel scrolls).
            let size = egui::vec2(width, (width + 40.0).clamp(220.0, 680.0));
            ui.allocate_ui(size, |ui| self.map_column(ui));
            self.target_column(ui);
            return;
        }
        // The bottom panel sizes itself to its content: give the map a share of the window.
        let height = (ui.ctx().content_rect().height() * 0.42).clamp(220.0, 640.0);
        ui.allocate_ui(egui::vec2(width, height), |ui| {
            ui.columns(2, |columns| {
                self.map_column(&mut columns[0]);
                self.target_column(&mut columns[1]);
            })
        });
    }

    /// The heatmap in the rest of `ui`; a click on a cell moves the target there.
    fn map_column(&mut self, ui: &mut egui::Ui) {
        let Some((_, Some(map))) = &self.map.computed else {
            return;
        };
        // From the column's shorter side: a phone's column is taller than wide (the title's
        // lines above the plot), and type sized from its height took the plot's width.
        let font_px = (ui.available_height().min(ui.available_width()) / 28.0).clamp(13.0, 22.0);
        let response = heatmap::show(
            ui,
            map,
            self.view.map.quantity,
            Some(self.settings.to_m),
            font_px,
        );
        self.screen.report.map_plot_px = Some(super::layout::css_rect(
            response.plot_rect,
            ui.ctx().zoom_factor(),
        ));
        if let Some(mut target) = response.clicked_target_m {
            // The map's two axes to the micrometre: a cell's centre carries the grid's float
            // noise, which a link then wrote in seventeen digits ("to=0.12499999999999997").
            // The slice's own coordinate is the target's, as typed.
            let (first, second, _) = self.view.map.plane.axes();
            for axis in [first, second] {
                target[axis] = super::settings::to_micrometres(target[axis]);
            }
            self.propose_target(target);
        }
    }

    /// The target's own figures and the payload panel.
    fn target_column(&mut self, ui: &mut egui::Ui) {
        // The map's cells take fewer samples; the target's own figures, as the charts give
        // them, stand beside it (the map tab had no headline).
        ui.heading("At the target");
        let headline_pt = if self.screen.layout == Layout::Narrow {
            18.0
        } else {
            22.0
        };
        self.reductions(ui, headline_pt, false);
        // Where the payload panel below plans for another payload, say which plan these
        // figures are of, or a reader takes the two for one figure that disagrees with itself.
        let (carried_kg, planned_kg) = (
            self.settings.params.masses.payload_kg,
            self.view.map.planned_payload_kg,
        );
        if self.view.map.varied == Varied::Payload
            && super::sweep_panels::plans_differ(carried_kg, planned_kg)
        {
            ui.label(format!(
                "These figures are of a plan made for the payload carried, {} kg; the panel \
                 below plans for {} kg.",
                super::fields::shown(carried_kg),
                super::fields::shown(planned_kg)
            ));
        }
        ui.add_space(8.0);
        self.sweep_panels(ui);
    }
}
