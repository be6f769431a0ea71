//! The wgpu scene renderer: draws a `Scene` into a texture it owns, for any front end.
//!
//! It knows wgpu, glam and the scene layer, nothing of any UI: the egui app composites its
//! output with `Compositor`, the headless CLI reads it back with `headless`.

mod buffer;
pub mod composite;
#[cfg(not(target_arch = "wasm32"))]
pub mod headless;
mod instances;
pub mod mesh;
mod order;
mod pipelines;
mod shared;
mod target;

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

use buffer::DynamicBuffer;
pub use composite::Compositor;
use instances::InstanceTexture;
pub use mesh::MeshDetail;
use pipelines::PipelineBuilder;
use shared::{Shared, globals_bind_group};
use target::RenderTarget;

use crate::scene::{Layer, OrbitCamera, Scene, Solid};

/// The format of the texture the renderer hands out: 8-bit sRGB, so it reads back as PNG bytes.
pub const OUTPUT_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
/// The WGSL source of the scene's solid and line pipelines.
pub const SCENE_SHADER: &str = include_str!("../../shaders/scene.wgsl");

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct Globals {
    view_proj: [[f32; 4]; 4],
    eye: [f32; 4],
    light_dir: [f32; 4],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct InstanceData {
    model: [[f32; 4]; 4],
    colour: [f32; 4],
    params: [f32; 4],
}

#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
pub(crate) struct LineVertex {
    position: [f32; 3],
    colour: [f32; 4],
}

/// Settings fixed when the renderer is created.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RendererSettings {
    /// 1 (off) or 4: edges are anti-aliased by multisampling.
    pub sample_count: u32,
}

impl Default for RendererSettings {
    fn default() -> Self {
        Self { sample_count: 4 }
    }
}

/// Draws scenes into its own sRGB texture.
pub struct SceneRenderer {
    settings: RendererSettings,
    shared: Shared,
    detail: MeshDetail,
    globals_buffer: wgpu::Buffer,
    globals_bind_group: wgpu::BindGroup,
    opaque_pipeline: wgpu::RenderPipeline,
    translucent_pipeline: wgpu::RenderPipeline,
    overlay_pipeline: wgpu::RenderPipeline,
    line_pipeline: wgpu::RenderPipeline,
    instances: InstanceTexture,
    /// This frame's instances on their way to `instances`, kept for its allocation.
    instance_scratch: Vec<InstanceData>,
    lines: DynamicBuffer,
    runs: Vec<order::DrawRun>,
    line_vertex_count: u32,
    clear_colour: wgpu::Color,
    target: Option<RenderTarget>,
}

fn to_instance(solid: &Solid) -> InstanceData {
    InstanceData {
        model: solid.transform.to_cols_array_2d(),
        colour: solid.colour.to_linear(),
        params: [solid.emissive, 0.0, 0.0, 0.0],
    }
}

impl SceneRenderer {
    /// Creates the shader, meshes, buffers and pipelines; the output texture waits for
    /// `prepare`.
    pub fn new(device: &wgpu::Device, settings: RendererSettings) -> Self {
        Self::with_shader(device, settings, Shared::new(device))
    }

    /// A renderer like this one with other settings (a sample count), built from this one's
    /// shader and meshes rather than new ones.
    pub fn sibling(&self, device: &wgpu::Device, settings: RendererSettings) -> Self {
        Self::with_shader(device, settings, self.shared.clone())
    }

    fn with_shader(device: &wgpu::Device, settings: RendererSettings, shared: Shared) -> Self {
        let globals_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("orthoglide globals"),
            size: std::mem::size_of::<Globals>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let instances = InstanceTexture::new(device, 1);
        let globals_bind_group =
            globals_bind_group(device, &shared.globals_layout, &globals_buffer, &instances);
        let builder = PipelineBuilder {
            device,
            shader: &shared.shader,
            layout: &shared.layout,
            sample_count: settings.sample_count,
        };
        Self {
            settings,
            opaque_pipeline: builder.mesh(Layer::Opaque),
            translucent_pipeline: builder.mesh(Layer::Translucent),
            overlay_pipeline: builder.mesh(Layer::Overlay),
            line_pipeline: builder.lines(),
            shared,
            detail: MeshDetail::Fine,
            globals_buffer,
            globals_bind_group,
            instances,
            instance_scratch: Vec::new(),
            lines: DynamicBuffer::new(device, "orthoglide lines", wgpu::BufferUsages::VERTEX),
            runs: Vec::new(),
            line_vertex_count: 0,
            clear_colour: wgpu::Color::WHITE,
            target: None,
        }
    }

    /// How finely the round shapes are drawn from the next frame on (`Fine` at first).
    pub fn set_mesh_detail(&mut self, detail: MeshDetail) {
        self.detail = detail;
    }

    /// The settings the renderer was created with.
    pub fn settings(&self) -> RendererSettings {
        self.settings
    }

    /// Uploads the scene for a `size_px` frame; call `encode` afterwards.
    pub fn prepare(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        scene: &Scene,
        camera: &OrbitCamera,
        size_px: [u32; 2],
    ) {
        let size_px = [size_px[0].max(1), size_px[1].max(1)];
        if self.target.as_ref().is_none_or(|t| t.size_px != size_px) {
            self.target = Some(RenderTarget::new(
                device,
                size_px,
                self.settings.sample_count,
            ));
        }
        let aspect = size_px[0] as f32 / size_px[1] as f32;
        let eye = camera.eye();
        let key_light =
            (Vec3::new(0.45, -0.35, 0.82) + 0.3 * (eye - camera.target).normalize()).normalize();
        let globals = Globals {
            view_proj: camera.view_projection(aspect).to_cols_array_2d(),
            eye: eye.extend(1.0).into(),
            light_dir: key_light.extend(0.0).into(),
        };
        queue.write_buffer(&self.globals_buffer, 0, bytemuck::bytes_of(&globals));

        let mut ordered = order::draw_order(&scene.solids, eye);
        ordered.truncate(InstanceTexture::max_instances(device));
        self.runs = order::draw_runs(&ordered);
        // Reused from frame to frame (with its padding to whole texture rows), rather than a
        // new 70 kB buffer each frame.
        let mut instance_data = std::mem::take(&mut self.instance_scratch);
        instance_data.clear();
        instance_data.extend(ordered.iter().map(|s| to_instance(s)));
        let regrown = self.instances.write(device, queue, &mut instance_data);
        self.instance_scratch = instance_data;
        if regrown {
            self.globals_bind_group = globals_bind_group(
                device,
                &self.shared.globals_layout,
                &self.globals_buffer,
                &self.instances,
            );
        }

        let line_data: Vec<LineVertex> = scene
            .lines
            .iter()
            .flat_map(|line| {
                let colour = line.colour.to_linear();
                [
                    LineVertex {
                        position: line.from.into(),
                        colour,
                    },
                    LineVertex {
                        position: line.to.into(),
                        colour,
                    },
                ]
            })
            .collect();
        self.line_vertex_count = line_data.len() as u32;
        self.lines
            .write(device, queue, bytemuck::cast_slice(&line_data));
        let [r, g, b, a] = scene.background.to_linear();
        self.clear_colour = wgpu::Color {
            r: r as f64,
            g: g as f64,
            b: b as f64,
            a: a as f64,
        };
    }

    /// Records the frame prepared last into `encoder`.
    pub fn encode(&self, encoder: &mut wgpu::CommandEncoder) {
        let Some(target) = &self.target else { return };
        let (view, resolve_target) = match &target.multisampled_view {
            Some(msaa) => (msaa, Some(&target.output_view)),
            None => (&target.output_view, None),
        };
        let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("orthoglide scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view,
                depth_slice: None,
                resolve_target,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(self.clear_colour),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &target.depth_view,
                depth_ops: Some(wgpu::Operations {
                    load: wgpu::LoadOp::Clear(1.0),
                    store: wgpu::StoreOp::Discard,
                }),
                stencil_ops: None,
            }),
            timestamp_writes: None,
            occlusion_query_set: None,
            multiview_mask: None,
        });
        pass.set_bind_group(0, &self.globals_bind_group, &[]);
        pass.set_vertex_buffer(0, self.shared.vertex_buffer.slice(..));
        pass.set_index_buffer(
            self.shared.index_buffer.slice(..),
            wgpu::IndexFormat::Uint32,
        );
        let draw_runs =
            |wanted: Layer, pipeline: &wgpu::RenderPipeline, pass: &mut wgpu::RenderPass<'_>| {
                pass.set_pipeline(pipeline);
                for run in self.runs.iter().filter(|r| r.layer == wanted) {
                    pass.draw_indexed(
                        self.shared.meshes.range(run.shape, self.detail),
                        0,
                        run.instances.clone(),
                    );
                }
            };
        draw_runs(Layer::Opaque, &self.opaque_pipeline, &mut pass);
        if self.line_vertex_count > 0 {
            pass.set_pipeline(&self.line_pipeline);
            pass.set_vertex_buffer(0, self.lines.buffer.slice(..));
            pass.draw(0..self.line_vertex_count, 0..1);
            pass.set_vertex_buffer(0, self.shared.vertex_buffer.slice(..));
        }
        draw_runs(Layer::Translucent, &self.translucent_pipeline, &mut pass);
        draw_runs(Layer::Overlay, &self.overlay_pipeline, &mut pass);
    }

    /// Prepares and records a frame in one go.
    pub fn render(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        encoder: &mut wgpu::CommandEncoder,
        scene: &Scene,
        camera: &OrbitCamera,
        size_px: [u32; 2],
    ) {
        self.prepare(device, queue, scene, camera, size_px);
        self.encode(encoder);
    }

    /// The resolved frame (sRGB, single-sampled), valid after `prepare`.
    pub fn output(&self) -> Option<(&wgpu::Texture, &wgpu::TextureView)> {
        self.target.as_ref().map(|t| (&t.output, &t.output_view))
    }
}
