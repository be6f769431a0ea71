//! The 3D viewport: the shared scene renderer in an egui paint callback, orbit, pan and zoom,
//! and the target handles (three axis arrows at the end pose) that drag the target.

use std::sync::Arc;

use egui::{Galley, Pos2, Rect, Sense, Vec2};
use glam::Vec3;

use super::handles::{
    GRAB_DISTANCE_PT, HandlesOnScreen, TOUCH_GRAB_DISTANCE_PT, add_handles, dragged_coordinate_m,
    handle_length_m,
};
use super::quality::page_pixels::PagePixels;
use super::quality::{FULL, Quality, QualityControl};
use crate::render::{Compositor, RendererSettings, SceneRenderer};
use crate::scene::{OrbitCamera, Scene};

mod drawing_quality;
mod labels;

/// Renderer state that lives in egui-wgpu's callback resources, as the paint callback needs it.
pub struct ViewportResources {
    /// With 4x multisampling: the full-quality picture.
    renderer: SceneRenderer,
    /// With one sample per pixel, for slow frames in motion: made from the full renderer's
    /// shader and meshes, on a still frame after the first (or when first needed), because a driver may
    /// build its pipelines only when they first draw, which would otherwise stall the first drag.
    single_sample: Option<SceneRenderer>,
    compositor: Compositor,
}

impl ViewportResources {
    /// Call once with the app's render state; without it the viewport shows a notice.
    pub fn install(render_state: &egui_wgpu::RenderState) {
        let device = &render_state.device;
        let resources = Self {
            renderer: SceneRenderer::new(device, RendererSettings::default()),
            single_sample: None,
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

/// The single-sample renderer, from the full-quality one's shader and meshes.
fn single_sample_sibling(full: &SceneRenderer, device: &wgpu::Device) -> SceneRenderer {
    full.sibling(device, RendererSettings { sample_count: 1 })
}

struct SceneCallback {
    scene: Arc<Scene>,
    camera: OrbitCamera,
    size_px: [u32; 2],
    quality: Quality,
    /// A still frame after the first: the time to make the single-sample renderer ahead of need.
    make_spare: bool,
}

/// The size the spare renderer draws its first picture at: only its pipelines need building.
const SPARE_WARM_UP_PX: [u32; 2] = [16, 16];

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
            if self.make_spare && resources.single_sample.is_none() {
                // Drawn once, out of sight: a driver may build a pipeline only when it first draws.
                let mut spare = single_sample_sibling(&resources.renderer, device);
                spare.render(
                    device,
                    queue,
                    encoder,
                    &self.scene,
                    &self.camera,
                    SPARE_WARM_UP_PX,
                );
                resources.single_sample = Some(spare);
            }
            let ViewportResources {
                renderer: full,
                single_sample,
                ..
            } = resources;
            let renderer = if self.quality.multisampled {
                full
            } else {
                single_sample.get_or_insert_with(|| single_sample_sibling(full, device))
            };
            renderer.set_mesh_detail(self.quality.mesh_detail);
            renderer.render(
                device,
                queue,
                encoder,
                &self.scene,
                &self.camera,
                self.size_px,
            );
            if let Some((_, view)) = renderer.output() {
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

const ORBIT_DEG_PER_PT: f32 = 0.4;

enum Drag {
    /// Along one axis: the screen direction and length of the handle at the drag's start.
    Handle {
        axis: usize,
        start_pointer: Pos2,
        /// The target's coordinate on this axis at the start, in full precision.
        start_coordinate_m: f64,
        screen_axis: Vec2,
        /// The handle's length in the world at the start (it grows as the view zooms out).
        length_m: f32,
    },
    Orbit,
    Pan,
}

/// Interaction state that outlives a frame.
pub(super) struct Viewport {
    drag: Option<Drag>,
    hovered_axis: Option<usize>,
    /// Lowers the quality while slow frames move, restores it when still.
    control: QualityControl,
    /// How the scene is drawn this frame.
    pub(super) quality: Quality,
    /// When the page draws fewer pixels than the screen has.
    page_pixels: PagePixels,
    /// The frame (egui's count, not its passes) the view was first drawn in: the spare renderer
    /// waits for a later one.
    first_frame_nr: Option<u64>,
}

impl Default for Viewport {
    fn default() -> Self {
        Self {
            drag: None,
            hovered_axis: None,
            control: QualityControl::default(),
            quality: FULL,
            page_pixels: PagePixels::default(),
            first_frame_nr: None,
        }
    }
}

impl Viewport {
    /// Whether the user is dragging anything in the view.
    pub(super) fn is_dragging(&self) -> bool {
        self.drag.is_some()
    }
}

/// What a frame of the viewport reports. Its labels and refusal are still to be painted
/// (`paint_labels_and_refusal`), once the plates over the view are drawn.
#[derive(Debug, Clone, Default)]
#[must_use = "the view's labels and refusal are painted from it"]
pub(super) struct ViewportOutput {
    /// The axis and the coordinate the user is dragging the target to this frame, not yet checked.
    pub proposed_coordinate_m: Option<(usize, f64)>,
    /// Screen positions (points, canvas-relative) of the handle origin and tips.
    pub handle_origin_pt: Option<[f32; 2]>,
    pub handle_tips_pt: [Option<[f32; 2]>; 3],
    pub rect: Option<Rect>,
    /// The scene as drawn, the handles in it, for its labels: they go on once the plates over
    /// the view are drawn, clear of them.
    pub scene: Option<Arc<Scene>>,
    /// The refusal beside the handles: its plate and its words.
    pub refusal: Option<(Rect, Arc<Galley>)>,
    /// Where the labels go in the paint order, reserved before the plates over the view.
    pub labels_slot: Option<egui::layers::ShapeIdx>,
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
        let length_m = handle_length_m(camera, rect, target_m);
        let handles = HandlesOnScreen::project(camera, rect, target_m, length_m);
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
                .and_then(|p| handles.at(p, GRAB_DISTANCE_PT));
        }
        if response.drag_started() {
            let handles = (&handles, length_m);
            self.drag = Some(start_drag(ui, &response, handles, target, editable));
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
                length_m,
                highlighted,
                refusal.is_some() && dragging_handle,
            );
        }
        if highlighted.is_some() {
            ui.ctx().set_cursor_icon(egui::CursorIcon::Grab);
        }
        // egui lays the first frame out twice (a discarded pass first), so passes do not count:
        // a spare made in the first frame's second pass added its shader builds to the wait for
        // the first picture.
        let frame_nr = ui.ctx().cumulative_frame_nr();
        let first_frame_nr = *self.first_frame_nr.get_or_insert(frame_nr);
        let make_spare = frame_nr > first_frame_nr && self.quality == FULL && self.drag.is_none();
        output.scene = Some(paint(ui, rect, scene, camera, self.quality, make_spare));
        // The labels' place in the paint order: over the picture, under the plates drawn next.
        output.labels_slot = Some(ui.painter_at(rect).add(egui::Shape::Noop));
        if let (Some(text), Some(origin)) = (refusal, handles.origin) {
            output.refusal = Some(labels::refusal_beside(ui, rect, origin, text));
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
                length_m,
            }) => response.interact_pointer_pos().and_then(|pointer| {
                dragged_coordinate_m(
                    *start_coordinate_m,
                    *start_pointer,
                    pointer,
                    *screen_axis,
                    *length_m,
                )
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
    (handles, length_m): (&HandlesOnScreen, f32),
    target: &crate::physics::Vec3,
    editable: bool,
) -> Drag {
    let press = ui
        .input(|i| i.pointer.press_origin())
        .or(response.interact_pointer_pos());
    let pan = response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
        || ui.input(|i| i.modifiers.shift);
    // A finger's press reaches further than a mouse pointer's.
    let reach_pt = if ui.input(egui::InputState::any_touches) {
        TOUCH_GRAB_DISTANCE_PT
    } else {
        GRAB_DISTANCE_PT
    };
    let grabbed = press
        .filter(|_| editable && !pan)
        .and_then(|p| handles.at(p, reach_pt).map(|axis| (axis, p)));
    let handle = grabbed.and_then(|(axis, start_pointer)| {
        handles.screen_axis(axis).map(|screen_axis| Drag::Handle {
            axis,
            start_pointer,
            start_coordinate_m: target[axis],
            screen_axis,
            length_m,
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

/// Hands the scene to the renderer through a paint callback; returns it, to be labelled.
fn paint(
    ui: &egui::Ui,
    rect: Rect,
    scene: Scene,
    camera: &OrbitCamera,
    quality: Quality,
    make_spare: bool,
) -> Arc<Scene> {
    // The compositor stretches the texture over the view, so a lower scale only softens it.
    let pixels_per_point = ui.ctx().pixels_per_point() * quality.render_scale;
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
            quality,
            make_spare,
        },
    ));
    scene
}
