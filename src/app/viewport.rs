//! The 3D viewport: the shared scene renderer in an egui paint callback, orbit, pan and zoom,
//! and the target handles (three axis arrows at the end pose) that drag the target.

use std::sync::Arc;

use egui::{Pos2, Rect, Sense, Vec2};
use glam::Vec3;

use crate::render::{Compositor, RendererSettings, SceneRenderer};
use crate::scene::{Layer, OrbitCamera, Scene, Shape, Solid, palette};
use crate::ui::overlay;

/// Renderer state that lives in egui-wgpu's callback resources, as the paint callback needs it.
pub struct ViewportResources {
    renderer: SceneRenderer,
    compositor: Compositor,
}

impl ViewportResources {
    /// Call once with the app's render state; without it the viewport shows a notice.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let device = &render_state.device;
        let resources = Self {
            renderer: SceneRenderer::new(device, RendererSettings::default()),
            // eframe draws egui without multisampling on the web and by default natively.
            compositor: Compositor::new(device, render_state.target_format, 1),
        };
        render_state
            .renderer
            .write()
            .callback_resources
            .insert(resources);
    }
}

struct SceneCallback {
    scene: Arc<Scene>,
    camera: OrbitCamera,
    size_px: [u32; 2],
}

impl egui_wgpu::CallbackTrait for SceneCallback {
    fn prepare(
        &self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        _screen: &egui_wgpu::ScreenDescriptor,
        encoder: &mut wgpu::CommandEncoder,
        resources: &mut egui_wgpu::CallbackResources,
    ) -> Vec<wgpu::CommandBuffer> {
        if let Some(resources) = resources.get_mut::<ViewportResources>() {
            resources.renderer.render(
                device,
                queue,
                encoder,
                &self.scene,
                &self.camera,
                self.size_px,
            );
            if let Some((_, view)) = resources.renderer.output() {
                resources.compositor.bind(device, view);
            }
        }
        Vec::new()
    }

    fn paint(
        &self,
        _info: egui::PaintCallbackInfo,
        pass: &mut wgpu::RenderPass<'static>,
        resources: &egui_wgpu::CallbackResources,
    ) {
        if let Some(resources) = resources.get::<ViewportResources>() {
            resources.compositor.draw(pass);
        }
    }
}

/// Length of a target handle.
pub(super) const HANDLE_LENGTH_M: f32 = 0.08;
const HANDLE_RADIUS_M: f32 = 0.0035;
/// The arrow heads: long and wide enough to read as arrows at the default zoom.
const HANDLE_TIP_LENGTH_M: f32 = 0.022;
const HANDLE_TIP_RADIUS_M: f32 = 0.009;
const HANDLE_ORIGIN_RADIUS_M: f32 = 0.008;
/// How close the pointer must come to a handle to grab it.
const GRAB_DISTANCE_PT: f32 = 12.0;
const ORBIT_DEG_PER_PT: f32 = 0.4;

enum Drag {
    /// Along one axis: the screen direction and length of the handle at the drag's start.
    Handle {
        axis: usize,
        start_pointer: Pos2,
        /// The target's coordinate on this axis at the start, in full precision.
        start_coordinate_m: f64,
        screen_axis: Vec2,
    },
    Orbit,
    Pan,
}

/// Interaction state that outlives a frame.
pub(super) struct Viewport {
    drag: Option<Drag>,
    hovered_axis: Option<usize>,
    /// The share of the view's pixels the scene is rendered at (quality.rs sets it).
    pub(super) render_scale: f32,
}

impl Default for Viewport {
    fn default() -> Self {
        Self {
            drag: None,
            hovered_axis: None,
            render_scale: 1.0,
        }
    }
}

impl Viewport {
    /// Whether the user is dragging anything in the view.
    pub(super) fn is_dragging(&self) -> bool {
        self.drag.is_some()
    }
}

/// What a frame of the viewport reports.
#[derive(Debug, Clone, Default)]
pub(super) struct ViewportOutput {
    /// The axis and the coordinate the user is dragging the target to this frame, not yet checked.
    pub proposed_coordinate_m: Option<(usize, f64)>,
    /// Screen positions (points, canvas-relative) of the handle origin and tips.
    pub handle_origin_pt: Option<[f32; 2]>,
    pub handle_tips_pt: [Option<[f32; 2]>; 3],
    pub rect: Option<Rect>,
}

fn project(camera: &OrbitCamera, rect: Rect, world: Vec3) -> Option<Pos2> {
    camera
        .project(world, rect.width(), rect.height())
        .map(|[x, y]| rect.min + Vec2::new(x, y))
}

fn distance_to_segment(point: Pos2, a: Pos2, b: Pos2) -> f32 {
    let ab = b - a;
    let t = ((point - a).dot(ab) / ab.length_sq().max(1e-6)).clamp(0.0, 1.0);
    (a + ab * t - point).length()
}

/// Where the handles are on screen this frame.
#[derive(Debug, Clone, Copy)]
struct HandlesOnScreen {
    origin: Option<Pos2>,
    tips: [Option<Pos2>; 3],
}

impl HandlesOnScreen {
    fn project(camera: &OrbitCamera, rect: Rect, target_m: Vec3) -> Self {
        Self {
            origin: project(camera, rect, target_m),
            tips: std::array::from_fn(|axis| {
                project(camera, rect, target_m + Vec3::AXES[axis] * HANDLE_LENGTH_M)
            }),
        }
    }

    /// The handle nearest a point, if the point is close enough to grab it.
    fn at(&self, point: Pos2) -> Option<usize> {
        let origin = self.origin?;
        (0..3)
            .filter_map(|axis| {
                self.tips[axis].map(|tip| (axis, distance_to_segment(point, origin, tip)))
            })
            .filter(|(_, distance)| *distance < GRAB_DISTANCE_PT)
            .min_by(|a, b| a.1.total_cmp(&b.1))
            .map(|(axis, _)| axis)
    }

    /// The screen direction and length of a handle, origin to tip.
    fn screen_axis(&self, axis: usize) -> Option<Vec2> {
        Some(self.tips[axis]? - self.origin?)
    }
}

/// The coordinate a handle drag asks for: the pointer's travel along the handle's screen
/// direction, in handle lengths, added to where the drag started, in millimetre steps (readable
/// numbers, and links that stay short). None while the handle is too short on screen to tell.
fn dragged_coordinate_m(
    start_coordinate_m: f64,
    start_pointer: Pos2,
    pointer: Pos2,
    screen_axis: Vec2,
) -> Option<f64> {
    let length = screen_axis.length();
    if length <= 1.0 {
        return None;
    }
    let along = (pointer - start_pointer).dot(screen_axis) / (length * length);
    let moved_m = f64::from(along * HANDLE_LENGTH_M);
    Some(((start_coordinate_m + moved_m) * 1000.0).round() / 1000.0)
}

const AXIS_COLOURS: [palette::Colour; 3] = [palette::AXIS_X, palette::AXIS_Y, palette::AXIS_Z];

/// The handles as solids, drawn over everything so they can always be grabbed.
fn add_handles(scene: &mut Scene, origin: Vec3, highlighted: Option<usize>, refused: bool) {
    for (axis, colour) in AXIS_COLOURS.iter().enumerate() {
        let colour = if refused {
            palette::REFUSED
        } else if highlighted == Some(axis) {
            palette::HIGHLIGHT
        } else {
            *colour
        };
        let tip = origin + Vec3::AXES[axis] * HANDLE_LENGTH_M;
        for solid in [
            Solid::segment(Shape::Cylinder, origin, tip, HANDLE_RADIUS_M, colour),
            Solid::segment(
                Shape::Cone,
                tip,
                tip + Vec3::AXES[axis] * HANDLE_TIP_LENGTH_M,
                HANDLE_TIP_RADIUS_M,
                colour,
            ),
        ] {
            scene
                .solids
                .push(solid.with_layer(Layer::Overlay).with_emissive(0.3));
        }
    }
    scene.solids.push(
        Solid::sphere(origin, HANDLE_ORIGIN_RADIUS_M, palette::COM_OUTLINE)
            .with_layer(Layer::Overlay)
            .with_emissive(1.0),
    );
}

impl Viewport {
    /// Draws `scene` with the target handles at `target_m`; orbit/pan/zoom update `camera`.
    pub(super) fn show(
        &mut self,
        ui: &mut egui::Ui,
        mut scene: Scene,
        camera: &mut OrbitCamera,
        target: &crate::physics::Vec3,
        refusal: Option<&str>,
        editable: bool,
    ) -> ViewportOutput {
        let target_m = Vec3::new(target.x as f32, target.y as f32, target.z as f32);
        let (rect, response) = ui.allocate_exact_size(ui.available_size(), Sense::click_and_drag());
        let handles = HandlesOnScreen::project(camera, rect, target_m);
        let relative = |p: Pos2| [p.x - rect.min.x, p.y - rect.min.y];
        let mut output = ViewportOutput {
            rect: Some(rect),
            handle_origin_pt: handles.origin.map(relative),
            handle_tips_pt: handles.tips.map(|tip| tip.map(relative)),
            ..Default::default()
        };
        if self.drag.is_none() {
            self.hovered_axis = response
                .hover_pos()
                .filter(|_| editable)
                .and_then(|p| handles.at(p));
        }
        if response.drag_started() {
            self.drag = Some(start_drag(ui, &response, &handles, target, editable));
        }
        if response.dragged() {
            output.proposed_coordinate_m = self.follow_drag(&response, camera, rect);
        }
        if response.drag_stopped() {
            self.drag = None;
        }
        if response.hovered() {
            zoom_and_pan(ui, camera, rect);
        }
        let highlighted = match &self.drag {
            Some(Drag::Handle { axis, .. }) => Some(*axis),
            _ => self.hovered_axis,
        };
        // Red only while the drag that is being refused goes on: once released, the handles
        // stand at the last valid target again.
        let dragging_handle = matches!(self.drag, Some(Drag::Handle { .. }));
        if editable {
            add_handles(
                &mut scene,
                target_m,
                highlighted,
                refusal.is_some() && dragging_handle,
            );
        }
        if highlighted.is_some() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
        }
        paint(ui, rect, scene, camera, self.render_scale);
        if let (Some(text), Some(origin)) = (refusal, handles.origin) {
            paint_refusal_beside(ui, rect, origin, text);
        }
        output
    }

    /// Moves the camera or the target as the current drag says; returns a proposed coordinate.
    fn follow_drag(
        &self,
        response: &egui::Response,
        camera: &mut OrbitCamera,
        rect: Rect,
    ) -> Option<(usize, f64)> {
        let delta = response.drag_delta();
        match &self.drag {
            Some(Drag::Handle {
                axis,
                start_pointer,
                start_coordinate_m,
                screen_axis,
            }) => response.interact_pointer_pos().and_then(|pointer| {
                dragged_coordinate_m(*start_coordinate_m, *start_pointer, pointer, *screen_axis)
                    .map(|coordinate| (*axis, coordinate))
            }),
            Some(Drag::Orbit) => {
                camera.orbit(-delta.x * ORBIT_DEG_PER_PT, delta.y * ORBIT_DEG_PER_PT);
                None
            }
            Some(Drag::Pan) => {
                camera.pan(delta.x / rect.height(), delta.y / rect.height());
                None
            }
            None => None,
        }
    }
}

/// What a new drag does, decided from where the button went down, not from an earlier hover.
fn start_drag(
    ui: &egui::Ui,
    response: &egui::Response,
    handles: &HandlesOnScreen,
    target: &crate::physics::Vec3,
    editable: bool,
) -> Drag {
    let press = ui
        .input(|i| i.pointer.press_origin())
        .or(response.interact_pointer_pos());
    let pan = response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
        || ui.input(|i| i.modifiers.shift);
    let grabbed = press
        .filter(|_| editable && !pan)
        .and_then(|p| handles.at(p).map(|axis| (axis, p)));
    let handle = grabbed.and_then(|(axis, start_pointer)| {
        handles.screen_axis(axis).map(|screen_axis| Drag::Handle {
            axis,
            start_pointer,
            start_coordinate_m: target[axis],
            screen_axis,
        })
    });
    match handle {
        Some(drag) => drag,
        None if pan => Drag::Pan,
        None => Drag::Orbit,
    }
}

/// The wheel and pinch zoom; two fingers pan.
fn zoom_and_pan(ui: &egui::Ui, camera: &mut OrbitCamera, rect: Rect) {
    let (scroll, zoom, touch) =
        ui.input(|i| (i.smooth_scroll_delta.y, i.zoom_delta(), i.multi_touch()));
    if scroll != 0.0 {
        camera.zoom((-scroll * 0.0025).exp());
    }
    if zoom != 1.0 && zoom > 0.0 {
        camera.zoom(1.0 / zoom);
    }
    if let Some(touch) = touch {
        camera.pan(
            touch.translation_delta.x / rect.height(),
            touch.translation_delta.y / rect.height(),
        );
    }
}

/// The refusal next to the target handles, on a plate so it reads over the scene.
fn paint_refusal_beside(ui: &egui::Ui, rect: Rect, origin: Pos2, text: &str) {
    let painter = ui.painter_at(rect);
    let galley = painter.layout(
        text.to_string(),
        egui::FontId::proportional(15.0),
        crate::ui::colour32(palette::REFUSED),
        (rect.width() * 0.45).max(120.0),
    );
    let size = galley.size() + Vec2::splat(12.0);
    // Right of and below the handles, kept inside the view.
    let mut corner = origin + Vec2::new(18.0, 18.0);
    corner.x = corner.x.min(rect.right() - size.x).max(rect.left());
    corner.y = corner.y.min(rect.bottom() - size.y).max(rect.top());
    let plate = Rect::from_min_size(corner, size);
    painter.rect_filled(plate, 6.0, egui::Color32::from_white_alpha(235));
    painter.galley(
        plate.min + Vec2::splat(6.0),
        galley,
        egui::Color32::PLACEHOLDER,
    );
}

/// Hands the scene to the renderer through a paint callback, then labels it.
fn paint(ui: &egui::Ui, rect: Rect, scene: Scene, camera: &OrbitCamera, render_scale: f32) {
    // The compositor stretches the texture over the view, so a lower scale only softens it.
    let pixels_per_point = ui.ctx().pixels_per_point() * render_scale;
    let size_px = [
        (rect.width() * pixels_per_point).round().max(1.0) as u32,
        (rect.height() * pixels_per_point).round().max(1.0) as u32,
    ];
    let scene = Arc::new(scene);
    ui.painter().add(egui_wgpu::Callback::new_paint_callback(
        rect,
        SceneCallback {
            scene: scene.clone(),
            camera: *camera,
            size_px,
        },
    ));
    overlay::paint_labels(&ui.painter_at(rect), rect, &scene, camera, 14.0);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_drag_along_the_handle_moves_the_coordinate_by_handle_lengths() {
        let axis = Vec2::new(40.0, -30.0); // 50 px long on screen
        let start = Pos2::new(100.0, 100.0);
        // Half the handle's screen length along it: half of HANDLE_LENGTH_M, in mm steps.
        let half = dragged_coordinate_m(0.1, start, start + axis * 0.5, axis).unwrap();
        assert!((half - (0.1 + 0.5 * f64::from(HANDLE_LENGTH_M))).abs() < 5e-4);
        assert_eq!((half * 1000.0).round() / 1000.0, half);
        // Across the handle: no movement.
        let across = dragged_coordinate_m(0.1, start, start + Vec2::new(30.0, 40.0), axis);
        assert_eq!(across, Some(0.1));
        // A handle seen end-on cannot be dragged.
        assert_eq!(
            dragged_coordinate_m(0.1, start, start, Vec2::new(0.5, 0.0)),
            None
        );
    }

    #[test]
    fn the_nearest_handle_within_reach_is_grabbed() {
        let handles = HandlesOnScreen {
            origin: Some(Pos2::new(0.0, 0.0)),
            tips: [
                Some(Pos2::new(100.0, 0.0)),
                Some(Pos2::new(0.0, 100.0)),
                None,
            ],
        };
        assert_eq!(handles.at(Pos2::new(60.0, 5.0)), Some(0));
        assert_eq!(handles.at(Pos2::new(4.0, 70.0)), Some(1));
        assert_eq!(handles.at(Pos2::new(60.0, 60.0)), None);
    }
}
