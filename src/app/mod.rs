//! The interactive app (browser and native window): live 3D Orthoglide, draggable target,
//! live solver, linked charts, playback, shareable state.

mod bottom;
mod controls;
mod fields;
pub mod platform;
pub mod ranking;
pub mod settings;
mod solver;
pub mod summary;
mod teaching;
mod telemetry;
mod top_bar;
pub mod url;
mod viewport;

use egui::RichText;
use web_time::Instant;

use crate::physics::workspace::{self, WorkspaceBox};
use crate::physics::{Comparison, kinematics};
use crate::scene::{self, RobotLook, SceneOptions, palette};
use crate::ui::charts::ChartKind;
use fields::FieldTexts;
use ranking::RankRow;
use settings::{Settings, View};
use solver::LiveSolver;
use summary::HandlePositions;
use telemetry::Telemetry;
use viewport::Viewport;
pub use viewport::ViewportResources;

/// Where the app publishes its summary for `window.orthoglide.summary()`.
pub type SummarySink = std::rc::Rc<std::cell::RefCell<String>>;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum BottomTab {
    Charts,
    Ranking,
}

/// What the bottom panel shows, and the ranking it computed for which settings.
struct BottomPanel {
    tab: BottomTab,
    chart_kinds: Vec<ChartKind>,
    /// Recomputed only when the settings change: it solves ten cases.
    ranking: Option<(Settings, Vec<RankRow>)>,
}

impl Default for BottomPanel {
    fn default() -> Self {
        Self {
            tab: BottomTab::Charts,
            chart_kinds: vec![
                ChartKind::ForceMagnitude,
                ChartKind::MomentMagnitude,
                ChartKind::ActuatorForces,
            ],
            ranking: None,
        }
    }
}

/// The app: what is solved (settings and the last valid solution), how it is shown, and the
/// parts that draw it.
pub struct OrthoglideApp {
    settings: Settings,
    view: View,
    /// The last valid solution; refused edits never replace it.
    solution: Comparison,
    solver: LiveSolver,
    fields: FieldTexts,
    viewport: Viewport,
    bottom: BottomPanel,
    status: Status,
    backend: String,
    has_renderer: bool,
    telemetry: Telemetry,
    summary_sink: Option<SummarySink>,
    workspace: Option<(crate::physics::params::Geometry, WorkspaceBox)>,
    published_query: String,
    show_teaching: bool,
    handles: HandlePositions,
}

/// The line under the top bar: nothing, a notice, or why the last change was refused.
#[derive(Debug, Clone, PartialEq)]
enum Status {
    Clear,
    /// An export done, a link copied, a URL value ignored.
    Info(String),
    /// The last change was refused; the handles show it until an accepted change.
    Refused(String),
}

impl Status {
    fn message(&self) -> Option<&str> {
        match self {
            Status::Clear => None,
            Status::Info(message) | Status::Refused(message) => Some(message),
        }
    }

    fn is_refusal(&self) -> bool {
        matches!(self, Status::Refused(_))
    }
}

/// A short name for the graphics backend, as the summary reports it.
pub fn backend_name(backend: wgpu::Backend) -> &'static str {
    match backend {
        wgpu::Backend::BrowserWebGpu => "webgpu",
        wgpu::Backend::Gl => {
            if cfg!(target_arch = "wasm32") {
                "webgl2"
            } else {
                "gl"
            }
        }
        wgpu::Backend::Vulkan => "vulkan",
        wgpu::Backend::Metal => "metal",
        wgpu::Backend::Dx12 => "dx12",
        wgpu::Backend::Noop => "none",
    }
}

impl OrthoglideApp {
    /// `query` is the page's URL query (empty natively); `summary_sink` receives the summary.
    pub fn new(
        cc: &eframe::CreationContext<'_>,
        query: &str,
        summary_sink: Option<SummarySink>,
    ) -> Self {
        cc.egui_ctx.set_visuals(egui::Visuals::light());
        crate::ui::install_fonts(&cc.egui_ctx);
        let render_state = cc.wgpu_render_state.as_ref();
        if let Some(render_state) = render_state {
            ViewportResources::install(render_state);
        }
        let backend = render_state
            .map(|rs| backend_name(rs.adapter.get_info().backend))
            .unwrap_or("none")
            .to_string();
        let (mut settings, mut view) = (Settings::default(), View::default());
        let mut warnings = url::apply_query(query, &mut settings, &mut view);
        let mut solver = LiveSolver::default();
        let solution = match solver.solve(&settings) {
            Ok(solution) => solution,
            Err(err) => {
                warnings.push(format!(
                    "URL state refused ({err}); showing the paper's example"
                ));
                settings = Settings::default();
                // The paper's example is tested to solve; nothing a user typed reaches here.
                solver.solve(&settings).expect("the paper's example solves")
            }
        };
        view.time_s = view.time_s.min(settings.duration_s);
        if view.presentation {
            view.playing = true;
        }
        Self {
            settings,
            view,
            solution,
            solver,
            fields: FieldTexts::default(),
            viewport: Viewport::default(),
            bottom: BottomPanel::default(),
            status: if warnings.is_empty() {
                Status::Clear
            } else {
                Status::Info(warnings.join("\n"))
            },
            backend,
            has_renderer: render_state.is_some(),
            telemetry: Telemetry::default(),
            summary_sink,
            workspace: None,
            published_query: String::new(),
            show_teaching: false,
            handles: HandlePositions::default(),
        }
    }

    /// What the current solution was solved for.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// The message on screen, if any (a notice or a refusal).
    pub fn message(&self) -> Option<&str> {
        self.status.message()
    }

    /// Tries a change: it sticks only if both cases solve; otherwise the message says why.
    fn propose(&mut self, what: &str, change: impl FnOnce(&mut Settings)) {
        let mut candidate = self.settings.clone();
        change(&mut candidate);
        if candidate == self.settings {
            return;
        }
        let started = Instant::now();
        let result = self.solver.solve(&candidate);
        self.telemetry
            .solve_ms
            .push(started.elapsed().as_secs_f64() * 1e3);
        match result {
            Ok(solution) => {
                let old = std::mem::replace(&mut self.solution, solution);
                self.solver.recycle(old);
                self.settings = candidate;
                self.view.time_s = self.view.time_s.min(self.settings.duration_s);
                self.status = Status::Clear;
            }
            Err(err) => self.refuse(format!("{what} refused: {err}")),
        }
    }

    /// A neutral message (an export done, a link copied); clears the red of a refusal.
    fn inform(&mut self, message: String) {
        self.status = Status::Info(message);
    }

    fn refuse(&mut self, message: String) {
        self.status = Status::Refused(message);
    }

    fn toggle_play(&mut self) {
        if !self.view.playing && self.view.time_s >= self.settings.duration_s {
            self.view.time_s = 0.0;
        }
        self.view.playing = !self.view.playing;
    }

    fn advance_time(&mut self, ctx: &egui::Context) {
        if !self.view.playing {
            return;
        }
        let dt = ctx.input(|i| i.stable_dt).min(0.1) as f64;
        let duration = self.settings.duration_s;
        self.view.time_s += dt * self.view.speed;
        if self.view.time_s > duration {
            if self.view.looping || self.view.presentation {
                self.view.time_s %= duration;
            } else {
                self.view.time_s = duration;
                self.view.playing = false;
            }
        }
        ctx.request_repaint();
    }

    /// The workspace cube, recomputed only when the geometry changes (it takes milliseconds).
    fn workspace_box(&mut self) -> WorkspaceBox {
        let geometry = self.settings.params.geometry;
        match self.workspace {
            Some((cached, cube)) if cached == geometry => cube,
            _ => {
                let cube = workspace::conditioned_cube(
                    &geometry,
                    workspace::DEFAULT_MIN_INVERSE_CONDITION,
                );
                self.workspace = Some((geometry, cube));
                cube
            }
        }
    }

    fn scene(&mut self) -> scene::Scene {
        let workspace = self.view.show_workspace.then(|| self.workspace_box());
        let robots = if self.view.show_both {
            vec![(0, RobotLook::Ghost), (1, RobotLook::Solid)]
        } else {
            vec![(self.view.selected_case.min(1), RobotLook::Solid)]
        };
        let options = SceneOptions {
            robots,
            workspace,
            ..SceneOptions::for_cases(self.solution.cases.len(), self.view.time_s)
        };
        scene::comparison_scene_with(&self.settings.params, &self.solution, &options)
    }

    fn central(&mut self, ui: &mut egui::Ui) {
        if let Some(message) = self.status.message() {
            let colour = if self.status.is_refusal() {
                palette::REFUSED
            } else {
                palette::TEXT
            };
            ui.label(RichText::new(message).color(crate::ui::colour32(colour)));
        }
        if self.view.presentation {
            self.presentation_overlay(ui);
        }
        if !self.has_renderer {
            ui.label(
                "No wgpu renderer is available here, so the 3D view is off; the charts still work.",
            );
            return;
        }
        let scene = self.scene();
        let target = self.settings.to_m;
        let editable = !self.view.presentation;
        let output = self.viewport.show(
            ui,
            scene,
            &mut self.view.camera,
            &target,
            self.status.is_refusal(),
            editable,
        );
        let to_css = |p: [f32; 2]| {
            [
                p[0] + output.rect.map_or(0.0, |r| r.min.x),
                p[1] + output.rect.map_or(0.0, |r| r.min.y),
            ]
        };
        self.handles = HandlePositions {
            origin: output.handle_origin_pt.map(to_css),
            x: output.handle_tips_pt[0].map(to_css),
            y: output.handle_tips_pt[1].map(to_css),
            z: output.handle_tips_pt[2].map(to_css),
        };
        if let Some((axis, coordinate)) = output.proposed_coordinate_m {
            let mut proposed = target;
            proposed[axis] = coordinate;
            match kinematics::evaluate(&self.settings.params.geometry, &proposed) {
                Ok(_) => self.propose("target", |s| s.to_m = proposed),
                Err(err) => self.refuse(format!("target refused: {err}")),
            }
        }
    }
}

impl eframe::App for OrthoglideApp {
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let started = Instant::now();
        let ctx = ui.ctx().clone();
        self.advance_time(&ctx);
        let typing = ctx.memory(|m| m.focused().is_some());
        if !typing && ctx.input(|i| i.key_pressed(egui::Key::Space)) {
            self.toggle_play();
        }
        if self.view.presentation && ctx.input(|i| i.key_pressed(egui::Key::Escape)) {
            self.view.presentation = false;
            platform::set_fullscreen(&ctx, false);
        }
        let zoom = if self.view.presentation { 1.5 } else { 1.0 };
        if ctx.zoom_factor() != zoom {
            ctx.set_zoom_factor(zoom);
        }
        egui::Panel::top("top bar").show(ui, |ui| self.top_bar(ui));
        if self.view.presentation {
            egui::Panel::bottom("playback").show(ui, |ui| {
                self.playback_bar(ui);
                self.presentation_chart(ui);
            });
        } else {
            egui::Panel::left("controls")
                .resizable(true)
                .default_size(330.0)
                .min_size(330.0)
                .show(ui, |ui| self.controls(ui));
            if self.show_teaching {
                egui::Panel::right("teaching")
                    .resizable(true)
                    .default_size(320.0)
                    .show(ui, |ui| {
                        egui::ScrollArea::vertical().show(ui, teaching::show)
                    });
            }
            egui::Panel::bottom("charts").show(ui, |ui| self.bottom(ui));
        }
        egui::CentralPanel::default().show(ui, |ui| self.central(ui));
        self.publish(started);
        // A slow heartbeat keeps the summary fresh for tools even when nothing moves.
        ctx.request_repaint_after(std::time::Duration::from_secs(1));
    }
}
