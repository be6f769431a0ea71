//! The interactive app (browser and native window): live 3D Orthoglide, draggable target,
//! live solver, linked charts, playback, shareable state.

mod bottom;
mod buttons;
mod central;
mod controls;
mod drawing_quality;
mod duration_sweep;
mod fields;
mod first_look;
mod handles;
mod headline;
mod kiosk;
mod layout;
mod map_view;
mod payload_sweep;
pub mod platform;
mod playback;
mod presentation;
mod quality;
pub mod ranking;
mod ranking_view;
pub mod recording;
mod refusal;
pub mod settings;
mod solver;
mod status;
pub mod summary;
mod sweep_panels;
mod teaching;
mod telemetry;
mod top_bar;
pub mod url;
mod view_keys;
mod viewport;

use web_time::Instant;

use crate::physics::workspace::WorkspaceBox;
use crate::physics::{Comparison, kinematics};
use crate::ui::charts::{ChartKind, SharedTimeScale};
use fields::FieldTexts;
use layout::{CENTRAL_MIN_PT, CONTROLS_MIN_PT, Layout, Screen, TEACHING_MIN_PT, TEACHING_PT};
pub use quality::StepTrial;
use ranking::RankRow;
use refusal::{Cause, Refusal};
use settings::{Settings, View};
use solver::LiveSolver;
use status::Status;
use telemetry::Telemetry;
use viewport::Viewport;
pub use viewport::ViewportResources;

/// Where the app publishes its summary for `window.orthoglide.summary()`.
pub type SummarySink = std::rc::Rc<std::cell::RefCell<String>>;

/// What the bottom panel shows.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum BottomTab {
    /// Force, moment and actuators over time.
    #[default]
    Charts,
    /// Every profile in both modes, ranked.
    Ranking,
    /// The reduction over a slice of targets, and the payload panel.
    Map,
}

impl BottomTab {
    /// The tab's name in a link (`tab=map`).
    pub fn name(self) -> &'static str {
        match self {
            BottomTab::Charts => "charts",
            BottomTab::Ranking => "ranking",
            BottomTab::Map => "map",
        }
    }
}

/// What the bottom panel shows, and the ranking it computed for which settings.
struct BottomPanel {
    chart_kinds: Vec<ChartKind>,
    /// Recomputed only when the settings change: it solves ten cases.
    ranking: Option<(Settings, Vec<RankRow>)>,
    /// The Explain panel's lesson, likewise: it solves the two bang-bang cases.
    lesson: Option<(Settings, Option<ranking::Lesson>)>,
    /// The charts' shared time scale: every chart of a row labels its time axis by the
    /// narrowest of the frame before.
    time_scale: SharedTimeScale,
}

impl Default for BottomPanel {
    fn default() -> Self {
        Self {
            chart_kinds: vec![
                ChartKind::ForceMagnitude,
                ChartKind::MomentMagnitude,
                ChartKind::ActuatorForces,
            ],
            ranking: None,
            lesson: None,
            time_scale: SharedTimeScale::default(),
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
    map: map_view::MapPanel,
    record: recording::RecordPanel,
    status: Status,
    backend: String,
    has_renderer: bool,
    telemetry: Telemetry,
    summary_sink: Option<SummarySink>,
    workspace: Option<(crate::physics::params::Geometry, WorkspaceBox)>,
    /// The exact reachable set for the geometry it was computed for.
    reachable: Option<(
        crate::physics::params::Geometry,
        std::sync::Arc<crate::physics::reachable::RadialSurface>,
    )>,
    published_query: String,
    /// The arrangement of the window and where things are on it.
    screen: Screen,
    /// The tour of kiosk mode, once it has started.
    kiosk: Option<kiosk::Kiosk>,
    /// The live region's sentence, since when it has held, and whether it has been said: a
    /// screen reader hears each settled change once.
    announced: (String, Instant, bool),
}

/// The share of a phone's height the playback and charts take below the 3D view (of its width
/// beside the view, the phone on its side).
const NARROW_CHARTS_SHARE: f32 = 0.45;

/// The least width of a phone's charts beside the 3D view, in points: the playback row's.
const NARROW_CHARTS_LEAST_PT: f32 = 340.0;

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
        let began_ms = platform::page_time_ms();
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
        // A kiosk is a presentation that drives itself.
        view.presentation |= view.kiosk;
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
            map: map_view::MapPanel::default(),
            record: recording::RecordPanel::default(),
            status: if warnings.is_empty() {
                Status::Clear
            } else {
                Status::Info(warnings.join("\n"))
            },
            backend,
            has_renderer: render_state.is_some(),
            telemetry: Telemetry {
                app_created_ms: (began_ms, platform::page_time_ms()),
                ..Telemetry::default()
            },
            summary_sink,
            workspace: None,
            reachable: None,
            published_query: String::new(),
            announced: (String::new(), Instant::now(), true),
            screen: Screen::default(),
            kiosk: None,
        }
    }

    /// What the current solution was solved for.
    pub fn settings(&self) -> &Settings {
        &self.settings
    }

    /// Whether the page offers downloads (a recording, the samples): not in a kiosk, whose
    /// visitors' files would land on the stand's laptop.
    fn offers_downloads(&self) -> bool {
        !self.view.kiosk
    }

    /// The message on screen, if any (a notice or a refusal).
    pub fn message(&self) -> Option<String> {
        self.status.message()
    }

    /// Tries a change: it sticks only if both cases solve; otherwise the refusal says why,
    /// beside `cause`.
    fn propose(&mut self, cause: Cause, change: impl FnOnce(&mut Settings)) {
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
            Err(err) => self.refuse(Refusal::of_physics(cause, &err)),
        }
    }

    /// A neutral message (an export done, a link copied); clears the red of a refusal.
    fn inform(&mut self, message: String) {
        self.status = Status::Info(message);
    }

    fn refuse(&mut self, refusal: Refusal) {
        self.status = Status::Refused(refusal);
    }

    /// Moves the target if the robot reaches it and both cases solve.
    fn propose_target(&mut self, target: crate::physics::Vec3) {
        match kinematics::evaluate(&self.settings.params.geometry, &target) {
            Ok(_) => self.propose(Cause::Target, |s| s.to_m = target),
            Err(err) => self.refuse(Refusal::of_target(&err)),
        }
    }

    /// The wide layout's parameters on the left and explanation on the right, where they fit
    /// (`Layout::teaching_fits_beside_controls`); neither may be dragged so wide that the middle
    /// runs under it. `false` where egui will discard this pass (see below): draw no more.
    fn wide_side_panels(&mut self, ui: &mut egui::Ui, window_width_pt: f32) -> bool {
        let teaching = self.screen.show_teaching;
        let show_controls = !teaching || Layout::teaching_fits_beside_controls(window_width_pt);
        let mut room_pt = window_width_pt - CENTRAL_MIN_PT;
        if show_controls {
            let beside_pt = if teaching { TEACHING_PT } else { 0.0 };
            let controls = egui::Panel::left("controls")
                .resizable(true)
                .default_size(CONTROLS_MIN_PT)
                .size_range(CONTROLS_MIN_PT..=(room_pt - beside_pt).max(CONTROLS_MIN_PT))
                .show(ui, |ui| self.controls(ui));
            room_pt -= controls.response.rect.width();
        }
        // A grid shown for the first time (the controls' in the first frame) has egui lay the
        // frame out twice and throw the first pass away: the rest of that pass would never be
        // seen, and on a software renderer the charts and the view are half of the first
        // frame's wait.
        if ui.ctx().will_discard() {
            return false;
        }
        if teaching {
            let least_pt = TEACHING_MIN_PT.min(room_pt);
            egui::Panel::right("teaching")
                .resizable(true)
                .default_size(TEACHING_PT)
                .size_range(least_pt..=room_pt.max(least_pt))
                .show(ui, |ui| {
                    if !show_controls {
                        ui.horizontal(|ui| {
                            if ui.button("Close").clicked() {
                                self.screen.show_teaching = false;
                            }
                            ui.weak("the parameters come back when this closes");
                        });
                    }
                    self.teaching_panel(ui)
                });
        }
        true
    }
}

impl eframe::App for OrthoglideApp {
    fn clear_color(&self, visuals: &egui::Visuals) -> [f32; 4] {
        visuals.panel_fill.to_normalized_gamma_f32()
    }

    fn ui(&mut self, ui: &mut egui::Ui, _frame: &mut eframe::Frame) {
        let started = Instant::now();
        let ctx = ui.ctx().clone();
        // A press counts as motion for the 3D view's quality, and holds back the address bar.
        let pressed = ctx.input(|i| i.pointer.any_down());
        self.advance_time(&ctx);
        self.update_recording(&ctx);
        self.follow_full_screen();
        self.keyboard(&ctx);
        self.run_kiosk(&ctx);
        // The window in CSS pixels: a point is `zoom` of them.
        let window = ctx.content_rect();
        let css_zoom = ctx.zoom_factor();
        let window_css_px = (window.width() * css_zoom, window.height() * css_zoom);
        self.screen.layout = Layout::choose(window_css_px, self.view.presentation);
        self.screen.chart_beside =
            self.screen.layout == Layout::Presentation && Layout::chart_fits_beside(window_css_px);
        self.screen
            .layout
            .apply_text_and_controls(&ctx, window_css_px);
        self.screen.refusal_beside_field = false;
        self.screen.key_in_panel = false;
        self.screen.report_before = self.screen.report.clone();
        self.screen.report.charts_px = None;
        self.screen.report.map_plot_px = None;
        self.screen.report.sweep_plot_px = None;
        self.screen.report.record_button_px = None;
        self.screen.report.presentation_button_px = None;
        self.screen.report.chart_time_axis = None;
        egui::Panel::top("top bar").show(ui, |ui| self.top_bar(ui));
        match self.screen.layout {
            Layout::Presentation => self.presentation_bottom(ui),
            Layout::Wide => {
                if !self.wide_side_panels(ui, window.width()) {
                    return;
                }
                egui::Panel::bottom("charts").show(ui, |ui| self.bottom(ui));
            }
            Layout::Narrow if self.screen.drawer_open || self.screen.show_teaching => {
                // The drawer takes the screen; the view waits behind it.
                egui::CentralPanel::default().show(ui, |ui| {
                    if ui.button("Close").clicked() {
                        self.screen.drawer_open = false;
                        self.screen.show_teaching = false;
                    }
                    if self.screen.drawer_open {
                        self.controls(ui);
                    } else {
                        self.teaching_panel(ui);
                    }
                });
                self.publish(&ctx, started, pressed);
                return;
            }
            // A phone on its side: the charts beside the view (below it, the view was a 170 px
            // strip and the charts' top edge all that showed at 844x390).
            Layout::Narrow if Layout::chart_fits_beside(window_css_px) => {
                // No narrower than the playback row (at 640x360 a share of the width cut it).
                let width_pt = (window.width() * NARROW_CHARTS_SHARE).max(NARROW_CHARTS_LEAST_PT);
                egui::Panel::right("charts beside")
                    .exact_size(width_pt.min(0.6 * window.width()))
                    .show(ui, |ui| {
                        egui::ScrollArea::vertical().show(ui, |ui| self.bottom(ui));
                    });
            }
            Layout::Narrow => {
                // Half the screen, scrolling inside: the view keeps the other half.
                egui::Panel::bottom("charts")
                    .exact_size(window.height() * NARROW_CHARTS_SHARE)
                    .show(ui, |ui| {
                        egui::ScrollArea::vertical().show(ui, |ui| self.bottom(ui));
                    });
            }
        }
        // (Likewise for a grid in the charts, such as the ranking's.)
        if ctx.will_discard() {
            return;
        }
        egui::CentralPanel::default().show(ui, |ui| self.central(ui, pressed));
        self.publish(&ctx, started, pressed);
        // A slow heartbeat keeps the summary fresh for tools even when nothing moves.
        ctx.request_repaint_after(std::time::Duration::from_secs(1));
    }
}
