//! Headless figures: a 3D frame with its legend and labels, or the comparison charts, as images.
//!
//! The 3D part comes from the shared scene renderer; text and charts are painted by egui into
//! the same texture, so slides and the app show the same thing.

use egui::{FontId, RichText};
use image::RgbaImage;

use crate::physics::Comparison;
use crate::render::headless::{GpuError, HeadlessGpu};
use crate::render::{RendererSettings, SceneRenderer};
use crate::scene::{Colour, OrbitCamera, Scene, palette};
use crate::ui::charts::{self, Chart, ChartKind};
use crate::ui::{axes, colour32, overlay, wording};

mod sweeps;

/// egui blends in gamma space (its text is tuned for it), so figures are finished on a plain
/// 8-bit canvas holding sRGB-encoded bytes; the scene's sRGB output is copied in bit for bit.
const CANVAS_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The words in a 3D frame's bottom-left corner: the result, in larger type and in the colour
/// the app gives it, over the frame's figures in small type.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Caption {
    /// "peak shaking force 32.1 % lower", as the app's headline says it.
    pub result: Option<(String, Colour)>,
    /// The time and the cases' figures, a line each.
    pub lines: Vec<String>,
}

/// Everything needed to draw figures without a window; reuse it for sequences.
pub struct Figures {
    gpu: HeadlessGpu,
    scene_renderer: SceneRenderer,
    egui_renderer: egui_wgpu::Renderer,
    ctx: egui::Context,
}

/// PNG with fast compression: frames are for slides and tests, and deflate dominates otherwise.
pub fn encode_png(image: &RgbaImage, out: impl std::io::Write) -> image::ImageResult<()> {
    use image::ImageEncoder;
    use image::codecs::png::{CompressionType, FilterType, PngEncoder};
    PngEncoder::new_with_quality(out, CompressionType::Fast, FilterType::Sub).write_image(
        image.as_raw(),
        image.width(),
        image.height(),
        image::ExtendedColorType::Rgba8,
    )
}

/// Text sizes scale with the frame so a 4K slide reads like a 720p one.
fn points_per_pixel(size_px: [u32; 2]) -> f32 {
    (size_px[1] as f32 / 720.0).clamp(0.5, 6.0)
}

impl Figures {
    /// A windowless device (lavapipe without a GPU) and the renderers that draw on it.
    pub fn new() -> Result<Self, GpuError> {
        let gpu = HeadlessGpu::new()?;
        let scene_renderer = SceneRenderer::new(&gpu.device, RendererSettings::default());
        let egui_renderer = egui_wgpu::Renderer::new(
            &gpu.device,
            CANVAS_FORMAT,
            egui_wgpu::RendererOptions::PREDICTABLE,
        );
        let ctx = egui::Context::default();
        ctx.set_visuals(egui::Visuals::light());
        crate::ui::install_fonts(&ctx);
        Ok(Self {
            gpu,
            scene_renderer,
            egui_renderer,
            ctx,
        })
    }

    /// Which adapter draws the figures.
    pub fn adapter_info(&self) -> &wgpu::AdapterInfo {
        &self.gpu.adapter_info
    }

    /// Refuses a frame size the device cannot render.
    pub fn check_size(&self, size_px: [u32; 2]) -> Result<(), GpuError> {
        self.gpu.check_size(size_px[0], size_px[1])
    }

    /// The 3D scene with labels, legend and caption.
    pub fn scene_frame(
        &mut self,
        scene: &Scene,
        camera: &OrbitCamera,
        size_px: [u32; 2],
        caption: &Caption,
    ) -> Result<RgbaImage, GpuError> {
        self.check_size(size_px)?;
        let canvas = self.canvas(size_px);
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        self.scene_renderer.render(
            &self.gpu.device,
            &self.gpu.queue,
            &mut encoder,
            scene,
            camera,
            size_px,
        );
        let Some((output, _)) = self.scene_renderer.output() else {
            return Err(GpuError::Readback("the renderer produced no frame".into()));
        };
        encoder.copy_texture_to_texture(
            output.as_image_copy(),
            canvas.as_image_copy(),
            output.size(),
        );
        self.gpu.queue.submit([encoder.finish()]);
        let view = canvas.create_view(&Default::default());
        self.paint_egui(&view, size_px, None, |ui| {
            let rect = ui.max_rect();
            // The labels' place in the paint order, under the axes: they are placed last, clear
            // of everything drawn over the picture.
            let labels = ui.painter().add(egui::Shape::Noop);
            let legend = egui::Area::new(egui::Id::unique("legend"))
                .fade_in(false)
                .fixed_pos(rect.min + egui::vec2(14.0, 14.0))
                .show(ui.ctx(), |ui| overlay::legend(ui, scene, 14.0));
            let caption = egui::Area::new(egui::Id::unique("caption"))
                .fade_in(false)
                .anchor(egui::Align2::LEFT_BOTTOM, egui::vec2(14.0, -12.0))
                .show(ui.ctx(), |ui| {
                    // The frame's message, larger than its figures: at 13 pt, beside the 14 pt
                    // legend and the 15 pt labels, it was the smallest text in the picture.
                    if let Some((result, colour)) = &caption.result {
                        ui.label(
                            RichText::new(result)
                                .font(FontId::proportional(20.0))
                                .strong()
                                .color(colour32(*colour)),
                        );
                    }
                    for line in &caption.lines {
                        ui.label(
                            RichText::new(line)
                                .font(FontId::proportional(13.0))
                                .color(colour32(palette::TEXT)),
                        );
                    }
                });
            let mut covered = vec![legend.response.rect, caption.response.rect];
            // The axes where the legend leaves them room, as in the app.
            let axes = axes::paint_axes_clear_of(
                ui.painter(),
                rect,
                camera,
                15.0,
                scene.background,
                &covered,
            );
            covered.extend(axes);
            let shapes = overlay::label_shapes(ui.painter(), rect, scene, camera, 15.0, &covered);
            ui.painter().set(labels, egui::Shape::Vec(shapes));
        })?;
        self.read(&canvas)
    }

    fn canvas(&self, size_px: [u32; 2]) -> wgpu::Texture {
        self.gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("orthoglide figure canvas"),
            size: wgpu::Extent3d {
                width: size_px[0],
                height: size_px[1],
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: CANVAS_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::COPY_SRC
                | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        })
    }

    /// The comparison charts: the reductions in large type, |F|(t) and |M|(t), then the actuator
    /// forces and powers.
    pub fn chart_frame(
        &mut self,
        comparison: &Comparison,
        size_px: [u32; 2],
    ) -> Result<RgbaImage, GpuError> {
        self.check_size(size_px)?;
        let texture = self.canvas(size_px);
        let view = texture.create_view(&Default::default());
        let reductions = (
            comparison.force_reduction_percent(1),
            comparison.moment_reduction_percent(1),
        );
        let request = comparison.request;
        self.paint_egui(&view, size_px, Some(palette::BACKGROUND), |ui| {
            let cases = charts::case_series(comparison);
            egui::Frame::new().inner_margin(16.0).show(ui, |ui| {
                ui.label(
                    RichText::new("Shaking force balancing of the Orthoglide")
                        .font(FontId::proportional(22.0))
                        .color(colour32(palette::TEXT)),
                );
                let p = |v: &crate::physics::Vec3| format!("({:.3}, {:.3}, {:.3})", v.x, v.y, v.z);
                ui.label(
                    RichText::new(format!(
                        "platform from {} m to {} m in {} s, {} samples",
                        p(&request.from_m),
                        p(&request.to_m),
                        request.duration_s,
                        request.samples
                    ))
                    .font(FontId::proportional(14.0)),
                );
                if let (Some(force), Some(moment)) = reductions {
                    ui.horizontal_wrapped(|ui| {
                        for (what, reduction) in [
                            (wording::PEAK_FORCE, force),
                            ("peak shaking moment", moment),
                        ] {
                            let (text, colour) = wording::reduction(what, reduction);
                            ui.label(
                                RichText::new(format!("{text}   "))
                                    .font(FontId::proportional(30.0))
                                    .strong()
                                    .color(colour32(colour)),
                            );
                        }
                    });
                    ui.label(
                        RichText::new(format!(
                            "{} relative to {}",
                            comparison.cases[1].title, comparison.cases[0].title
                        ))
                        .font(FontId::proportional(14.0)),
                    );
                }
                ui.add_space(8.0);
                // Shaking above, what it costs the actuators below.
                let height = ((ui.available_height() - 24.0) / 2.0).max(60.0);
                for row in [
                    [ChartKind::ForceMagnitude, ChartKind::MomentMagnitude],
                    [ChartKind::ActuatorForces, ChartKind::ActuatorPowers],
                ] {
                    ui.columns(2, |columns| {
                        for (column, kind) in columns.iter_mut().zip(row) {
                            Chart::new(kind).height(height).show(column, &cases);
                        }
                    });
                }
            });
        })?;
        self.read(&texture)
    }

    fn read(&self, texture: &wgpu::Texture) -> Result<RgbaImage, GpuError> {
        let pixels = self.gpu.read_rgba(texture)?;
        RgbaImage::from_raw(texture.width(), texture.height(), pixels)
            .ok_or_else(|| GpuError::Readback("the pixel buffer has the wrong size".into()))
    }

    /// Runs egui over `view`: cleared to `clear` when given, otherwise drawn over what is there.
    fn paint_egui(
        &mut self,
        view: &wgpu::TextureView,
        size_px: [u32; 2],
        clear: Option<crate::scene::Colour>,
        mut build: impl FnMut(&mut egui::Ui),
    ) -> Result<(), GpuError> {
        let scale = points_per_pixel(size_px);
        let screen = egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(size_px[0] as f32, size_px[1] as f32) / scale,
        );
        let mut input = egui::RawInput {
            screen_rect: Some(screen),
            max_texture_side: Some(self.gpu.max_texture_side_px() as usize),
            ..Default::default()
        };
        input
            .viewports
            .entry(egui::ViewportId::ROOT)
            .or_default()
            .native_pixels_per_point = Some(scale);
        // Layout settles on the second pass (sizes measured on the first); fonts load on the first.
        let mut output = self.ctx.run_ui(input.clone(), &mut build);
        for _ in 0..2 {
            self.apply_textures(&mut output.textures_delta);
            self.free_textures(&mut output.textures_delta);
            output = self.ctx.run_ui(input.clone(), &mut build);
        }
        self.apply_textures(&mut output.textures_delta);
        let primitives = self
            .ctx
            .tessellate(std::mem::take(&mut output.shapes), output.pixels_per_point);
        let descriptor = egui_wgpu::ScreenDescriptor {
            size_in_pixels: size_px,
            pixels_per_point: output.pixels_per_point,
        };
        let (device, queue) = (&self.gpu.device, &self.gpu.queue);
        let mut encoder = device.create_command_encoder(&Default::default());
        let mut commands = self.egui_renderer.update_buffers(
            device,
            queue,
            &mut encoder,
            &primitives,
            &descriptor,
        );
        {
            // The canvas holds encoded bytes, so the clear colour goes in encoded too.
            let load = match clear {
                Some(colour) => wgpu::LoadOp::Clear(wgpu::Color {
                    r: colour.r as f64 / 255.0,
                    g: colour.g as f64 / 255.0,
                    b: colour.b as f64 / 255.0,
                    a: colour.a as f64 / 255.0,
                }),
                None => wgpu::LoadOp::Load,
            };
            let mut pass = encoder
                .begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("orthoglide egui overlay"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load,
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    ..Default::default()
                })
                .forget_lifetime();
            self.egui_renderer
                .render(&mut pass, &primitives, &descriptor);
        }
        commands.push(encoder.finish());
        queue.submit(commands);
        self.free_textures(&mut output.textures_delta);
        Ok(())
    }

    fn apply_textures(&mut self, delta: &mut egui::TexturesDelta) {
        for (id, image_deltas) in delta.set.drain() {
            for image_delta in &image_deltas {
                self.egui_renderer.update_texture(
                    &self.gpu.device,
                    &self.gpu.queue,
                    id,
                    image_delta,
                );
            }
        }
    }

    fn free_textures(&mut self, delta: &mut egui::TexturesDelta) {
        for id in delta.free.drain() {
            self.egui_renderer.free_texture(&id);
        }
    }
}
