//! The central area: the status line, the 3D view with its handles, hint and legend, and what
//! the view reports of itself.

use std::sync::Arc;

use egui::{RichText, Vec2};

use super::layout::{Layout, PRESENTATION_SMALL_TEXT_PT, css_rect};
use super::refusal::Cause;
use super::summary::HandlePositions;
use super::view_keys::FoldingKey;
use super::{OrthoglideApp, Status};
use crate::physics::reachable::{RadialSurface, Region};
use crate::physics::workspace::{self, WorkspaceBox};

use crate::scene::{self, OrbitCamera, RobotLook, SceneOptions, palette};
use crate::ui::{axes, colour32, corner_key, overlay};

/// The reachable set's wire surface: rings from pole to pole, and meridians.
const REACHABLE_ROWS: usize = 17;
const REACHABLE_COLUMNS: usize = 32;

/// The 3D view's share of the width when presentation mode puts the chart beside it.
const VIEW_SHARE_BESIDE_CHART: f32 = 0.55;

/// The share of the view the robot's motion fills when the camera frames it.
const FRAME_FILL: f32 = 0.8;

/// Below this 3D-view height (points) the key starts folded: it would cover the robot.
const LEGEND_MIN_VIEW_PT: f32 = 480.0;

/// Below this 3D-view height (points) presentation shows no key: its four lines took a third
/// of a 70 pt view. The headline names the cases in their colours.
const PRESENTATION_KEY_MIN_VIEW_PT: f32 = 150.0;

/// How far from each slider, the platform and the COM the presentation key keeps, in m: a
/// slider's half diagonal (34 x 26 x 26 mm half extents).
const KEY_KEEPS_CLEAR_M: f32 = 0.05;

/// The narrowest the presentation key wraps to, in points: about its longest case name.
const KEY_LEAST_WIDTH_PT: f32 = 150.0;

impl OrthoglideApp {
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

    /// The exact reachable set, recomputed only when the geometry changes (tens of ms).
    fn reachable_surface(&mut self) -> Arc<RadialSurface> {
        let geometry = self.settings.params.geometry;
        match &self.reachable {
            Some((cached, surface)) if *cached == geometry => surface.clone(),
            _ => {
                let surface = Arc::new(RadialSurface::of(
                    &geometry,
                    Region::Reachable,
                    REACHABLE_ROWS,
                    REACHABLE_COLUMNS,
                ));
                self.reachable = Some((geometry, surface.clone()));
                surface
            }
        }
    }

    fn scene(&mut self) -> scene::Scene {
        let workspace = self.view.show_workspace.then(|| self.workspace_box());
        let reachable = self.view.show_reachable.then(|| self.reachable_surface());
        let options = SceneOptions {
            workspace,
            reachable,
            path_segments: self.viewport.quality.path_segments,
            ..self.legend_options()
        };
        scene::comparison_scene_with(&self.settings.params, &self.solution, &options)
    }

    /// What the frame shows that its legend speaks of: the robots drawn, at the playback time.
    pub(super) fn legend_options(&self) -> SceneOptions {
        SceneOptions {
            robots: self.robots(),
            ..SceneOptions::for_cases(self.solution.cases.len(), self.view.time_s)
        }
    }

    fn robots(&self) -> Vec<(usize, RobotLook)> {
        if self.view.show_both {
            vec![(0, RobotLook::Ghost), (1, RobotLook::Solid)]
        } else {
            vec![(self.view.selected_case.min(1), RobotLook::Solid)]
        }
    }

    /// The moving parts' key points (slider points, platform, COM) at `time_s` for every drawn
    /// robot.
    fn robot_points(&self, time_s: f64) -> Vec<glam::Vec3> {
        self.robots()
            .iter()
            .filter_map(|&(index, _)| self.solution.cases.get(index))
            .filter_map(|case| scene::build::pose_at(&self.settings.params, &case.samples, time_s))
            .flat_map(|pose| {
                let a = pose.actuators;
                [
                    glam::Vec3::new(a.x, 0.0, 0.0),
                    glam::Vec3::new(0.0, a.y, 0.0),
                    glam::Vec3::new(0.0, 0.0, a.z),
                    pose.platform,
                    pose.com,
                ]
            })
            .collect()
    }

    /// A camera that fits the whole motion into the view under its top `covered_share` (of
    /// the height), keeping the user's angles.
    fn framed_camera(&self, aspect: f32, covered_share: f32) -> OrbitCamera {
        self.view
            .camera
            .framing_below(&self.motion_points(), aspect, FRAME_FILL, covered_share)
    }

    /// The sliders, platform and COM of the robots shown at five times over the motion: where
    /// the robot goes, for the camera to frame and the projector's key to keep clear of.
    fn motion_points(&self) -> Vec<glam::Vec3> {
        let duration = self.settings.duration_s;
        (0..=4)
            .flat_map(|k| self.robot_points(duration * f64::from(k) / 4.0))
            .collect()
    }

    fn status_line(&self, ui: &mut egui::Ui) {
        match &self.status {
            Status::Clear => {}
            Status::Info(message) => {
                ui.label(RichText::new(message).color(colour32(palette::TEXT)));
            }
            // Said under its field already, in sight in the panel (drawn before this one).
            Status::Refused(_) if self.screen.refusal_beside_field => {}
            Status::Refused(refusal) => {
                ui.label(
                    RichText::new(match refusal.typed {
                        Some(_) => refusal.shown(),
                        None => format!("refused: {}", refusal.plain),
                    })
                    .color(colour32(palette::REFUSED)),
                )
                .on_hover_text(&refusal.detail);
            }
        }
    }

    pub(super) fn central(&mut self, ui: &mut egui::Ui, pressed: bool) {
        self.status_line(ui);
        if self.screen.layout == Layout::Presentation {
            self.presentation_overlay(ui);
            if self.screen.chart_beside {
                let available = ui.available_rect_before_wrap();
                let split_x = available.left() + available.width() * VIEW_SHARE_BESIDE_CHART;
                let view_rect = egui::Rect::from_min_max(
                    available.min,
                    egui::pos2(split_x, available.bottom()),
                );
                let chart_rect = egui::Rect::from_min_max(
                    egui::pos2(split_x + 8.0, available.top()),
                    available.max,
                );
                let mut chart_ui = ui.new_child(egui::UiBuilder::new().max_rect(chart_rect));
                self.presentation_chart(&mut chart_ui, chart_rect.height() - 4.0);
                let mut view_ui = ui.new_child(egui::UiBuilder::new().max_rect(view_rect));
                self.central_view(&mut view_ui, pressed);
                return;
            }
        }
        self.central_view(ui, pressed);
    }

    /// The 3D view in the rest of `ui`, its handles, overlays and what it reports.
    fn central_view(&mut self, ui: &mut egui::Ui, pressed: bool) {
        if !self.has_renderer {
            ui.label(
                "No wgpu renderer is available here, so the 3D view is off; the charts still work.",
            );
            return;
        }
        let available = ui.available_rect_before_wrap();
        let aspect = available.width() / available.height().max(1.0);
        // A projector always sees the whole motion. A phone is framed when it gets the narrow
        // layout, under the first-look hint (which spans its view's width and covered the top
        // slider), and again for the whole view once the hint has gone; not in mid-drag (a drag
        // on a handle dismisses the hint), and it may zoom from there.
        let framing = (self.screen.layout, self.screen.hint_cover_pt.round() as i32);
        let (reframe, settled) = match self.screen.layout {
            Layout::Presentation => (true, true),
            Layout::Narrow => {
                let dragging = self.viewport.is_dragging();
                (
                    self.screen.framed_for != Some(framing) && !dragging,
                    !dragging,
                )
            }
            Layout::Wide => (false, true),
        };
        if reframe {
            let covered_share = self.screen.hint_cover_pt / available.height().max(1.0);
            self.view.camera = self.framed_camera(aspect, covered_share);
        }
        if settled {
            self.screen.framed_for = Some(framing);
        }
        self.update_drawing_quality(ui.ctx(), pressed);
        let scene = self.scene();
        let legend = scene.clone();
        let target = self.settings.to_m;
        let editable = self.screen.layout != Layout::Presentation;
        let output = self.viewport.show(
            ui,
            scene,
            &mut self.view.camera,
            &target,
            self.status
                .refusal()
                .filter(|r| r.cause == Cause::Target)
                .map(|r| r.plain.as_str()),
            editable,
        );
        let zoom = ui.ctx().zoom_factor();
        let rect = output.rect.unwrap_or(available);
        let to_css = |p: [f32; 2]| [(p[0] + rect.min.x) * zoom, (p[1] + rect.min.y) * zoom];
        self.screen.report.handles = HandlePositions {
            origin: output.handle_origin_pt.map(to_css),
            x: output.handle_tips_pt[0].map(to_css),
            y: output.handle_tips_pt[1].map(to_css),
            z: output.handle_tips_pt[2].map(to_css),
        };
        self.screen.report.viewport_px = Some(css_rect(rect, zoom));
        self.screen.report.robot_px = self.robot_box(rect).map(|r| css_rect(r, zoom));
        let covered = self.view_overlays(ui, rect, &legend);
        output.paint_labels_and_refusal(ui, &self.view.camera, &covered);
        if let Some((axis, coordinate)) = output.proposed_coordinate_m {
            // The hint has taught what it says: it would only cover the view from now on.
            self.screen.show_hint = false;
            let mut proposed = target;
            proposed[axis] = coordinate;
            self.propose_target(proposed);
        }
    }

    /// The robot's screen bounding box now, in points.
    fn robot_box(&self, rect: egui::Rect) -> Option<egui::Rect> {
        let camera = &self.view.camera;
        let projected: Vec<egui::Pos2> = self
            .robot_points(self.view.time_s)
            .iter()
            .filter_map(|p| camera.project(*p, rect.width(), rect.height()))
            .map(|[x, y]| rect.min + Vec2::new(x, y))
            .collect();
        let first = projected.first()?;
        Some(
            projected
                .iter()
                .fold(egui::Rect::from_min_max(*first, *first), |r, p| {
                    r.union(egui::Rect::from_min_max(*p, *p))
                }),
        )
    }

    /// What is drawn over the view: the dismissable hint at its top left, the key (a phone's
    /// folded at the bottom left, a projector's at the top left, elsewhere the folding legend at
    /// the bottom left unless the panel holds it) and the axes at the top right; returns what
    /// they cover, for the labels to keep clear of.
    fn view_overlays(
        &mut self,
        ui: &mut egui::Ui,
        rect: egui::Rect,
        scene: &scene::Scene,
    ) -> Vec<egui::Rect> {
        let ctx = ui.ctx().clone();
        let presenting = self.screen.layout == Layout::Presentation;
        let hinting = self.screen.show_hint && !presenting;
        let mut covered: Vec<egui::Rect> = self
            .first_look_hint(&ctx, rect, hinting)
            .into_iter()
            .collect();
        // On a projector a short key says which robot is which, in the view's top left corner:
        // the camera frames the robot in the middle, and a strip along the bottom covered its
        // base. On a phone the full legend would cover the robot: the short key waits behind a
        // button, as nothing else on a phone says which robot is which case.
        let key = match self.screen.layout {
            Layout::Narrow => Some(self.narrow_key(&ctx, rect, scene)),
            // A view too short for the key and the robot (a phone held on its side in
            // presentation) keeps the robot.
            Layout::Presentation if rect.height() < PRESENTATION_KEY_MIN_VIEW_PT => None,
            Layout::Presentation => Some(self.presentation_key(ui, rect, scene)),
            // The parameters panel shows it.
            Layout::Wide if self.screen.key_in_panel => None,
            Layout::Wide => {
                // Open by default where the view is tall enough to keep the robot clear of it.
                let open = self
                    .screen
                    .legend_open
                    .unwrap_or(rect.height() >= LEGEND_MIN_VIEW_PT);
                let button = FoldingKey {
                    id: "3d legend",
                    corner: rect.left_bottom() + Vec2::new(8.0, -8.0),
                    closed_label: "Key: what the colours mean",
                    hover: "Show or hide what the colours, beads and tube are",
                    small: true,
                };
                let (toggled, shown) =
                    button.show(&ctx, open, |ui| overlay::legend(ui, scene, 11.0));
                if toggled {
                    self.screen.legend_open = Some(!open);
                }
                Some(shown)
            }
        };
        covered.extend(key);
        // The axes last, where nothing else stands: a phone's hint spans its view's width, and
        // a small projector window's key reached the top right corner, its plate over "+x".
        let painter = ui.painter_at(rect);
        let axes = axes::paint_axes_clear_of(
            &painter,
            rect,
            &self.view.camera,
            14.0,
            scene.background,
            &covered,
        );
        covered.extend(axes);
        covered
    }

    /// The projector's short key in the view's top left corner: one line per thing where that
    /// clears the robot, each name under its label and wrapped short of it otherwise.
    fn presentation_key(
        &self,
        ui: &egui::Ui,
        rect: egui::Rect,
        scene: &scene::Scene,
    ) -> egui::Rect {
        let painter = ui.painter_at(rect);
        let corner = rect.left_top() + Vec2::splat(6.0);
        // Wrapped short of the robot where one line per thing would cover it: the
        // camera centres the robot, and at 1280 x 720 the key hid the z slider.
        let robot: Vec<(glam::Vec3, f32)> = self
            .motion_points()
            .into_iter()
            .map(|point| (point, KEY_KEEPS_CLEAR_M))
            .collect();
        let keep_clear = overlay::screen_discs(rect, &self.view.camera, &robot);
        let one_line_each = self.short_key(scene, PRESENTATION_SMALL_TEXT_PT, false);
        let mut galley = painter.layout_job(one_line_each);
        if corner_key::covers(corner, galley.size(), &keep_clear) {
            // Each name under its label, whole: wrapped at a width, "COM line ·" and
            // "bang-bang" fell on two lines.
            let stacked = self.short_key(scene, PRESENTATION_SMALL_TEXT_PT, true);
            let wrapped = |width: f32| {
                let mut key = stacked.clone();
                key.wrap.max_width = width;
                painter.layout_job(key)
            };
            let width =
                corner_key::wrap_width_clear_of(corner, &keep_clear, KEY_LEAST_WIDTH_PT, |width| {
                    wrapped(width).size()
                });
            let narrow = wrapped(width);
            // Where nothing narrow enough to read clears the robot, the taller stacked
            // key would only cover more of it: one line each, as before.
            if !corner_key::covers(corner, narrow.size(), &keep_clear) {
                galley = narrow;
            }
        }
        let plate = egui::Rect::from_min_size(corner, galley.size()).expand(3.0);
        painter.rect_filled(plate, 4.0, egui::Color32::from_white_alpha(220));
        painter.galley(corner, galley, egui::Color32::PLACEHOLDER);
        plate
    }
}
