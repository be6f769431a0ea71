//! The render pipelines of the scene renderer: one shader and layout, four blend/depth setups.

use super::mesh::MeshVertex;
use super::{DEPTH_FORMAT, LineVertex, OUTPUT_FORMAT};
use crate::scene::Layer;

/// Creates the four pipelines that share one shader and layout.
pub(super) struct PipelineBuilder<'a> {
    pub device: &'a wgpu::Device,
    pub shader: &'a wgpu::ShaderModule,
    pub layout: &'a wgpu::PipelineLayout,
    pub sample_count: u32,
}

const MESH_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3];
const LINE_ATTRIBUTES: [wgpu::VertexAttribute; 2] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x4];

/// What differs between the pipelines.
struct PipelineSpec<'a> {
    label: &'a str,
    entry_points: (&'a str, &'a str),
    topology: wgpu::PrimitiveTopology,
    cull_mode: Option<wgpu::Face>,
    depth_write: bool,
    depth_compare: wgpu::CompareFunction,
    blend: wgpu::BlendState,
}

impl PipelineBuilder<'_> {
    fn pipeline(
        &self,
        spec: PipelineSpec<'_>,
        buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
    ) -> wgpu::RenderPipeline {
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(spec.label),
                layout: Some(self.layout),
                vertex: wgpu::VertexState {
                    module: self.shader,
                    entry_point: Some(spec.entry_points.0),
                    compilation_options: Default::default(),
                    buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology: spec.topology,
                    cull_mode: spec.cull_mode,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(spec.depth_write),
                    depth_compare: Some(spec.depth_compare),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: self.sample_count,
                    ..Default::default()
                },
                fragment: Some(wgpu::FragmentState {
                    module: self.shader,
                    entry_point: Some(spec.entry_points.1),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: OUTPUT_FORMAT,
                        blend: Some(spec.blend),
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }

    pub(super) fn mesh(&self, layer: Layer) -> wgpu::RenderPipeline {
        // The instances come from a texture (see `instances`), not a vertex buffer.
        let buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<MeshVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &MESH_ATTRIBUTES,
        })];
        let (label, depth_write, depth_compare, blend) = match layer {
            Layer::Opaque => (
                "orthoglide opaque",
                true,
                wgpu::CompareFunction::Less,
                wgpu::BlendState::REPLACE,
            ),
            Layer::Translucent => (
                "orthoglide translucent",
                false,
                wgpu::CompareFunction::LessEqual,
                wgpu::BlendState::ALPHA_BLENDING,
            ),
            // Drawn over everything: markers that must read through the robot.
            Layer::Overlay => (
                "orthoglide overlay",
                false,
                wgpu::CompareFunction::Always,
                wgpu::BlendState::ALPHA_BLENDING,
            ),
        };
        let spec = PipelineSpec {
            label,
            entry_points: ("vs_mesh", "fs_mesh"),
            topology: wgpu::PrimitiveTopology::TriangleList,
            cull_mode: Some(wgpu::Face::Back),
            depth_write,
            depth_compare,
            blend,
        };
        self.pipeline(spec, &buffers)
    }

    pub(super) fn lines(&self) -> wgpu::RenderPipeline {
        let buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: std::mem::size_of::<LineVertex>() as u64,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &LINE_ATTRIBUTES,
        })];
        let spec = PipelineSpec {
            label: "orthoglide lines",
            entry_points: ("vs_line", "fs_line"),
            topology: wgpu::PrimitiveTopology::LineList,
            cull_mode: None,
            depth_write: false,
            depth_compare: wgpu::CompareFunction::LessEqual,
            blend: wgpu::BlendState::ALPHA_BLENDING,
        };
        self.pipeline(spec, &buffers)
    }
}
