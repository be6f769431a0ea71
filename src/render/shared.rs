//! What the renderers made from one another share (shader, layouts, unit meshes), and the
//! bind group that hands a renderer's globals and instances to that shader.

use std::sync::Arc;

use wgpu::util::DeviceExt;

use super::SCENE_SHADER;
use super::instances::InstanceTexture;
use super::mesh::MeshSet;

/// What the renderers made from one another share: the shader and layouts their pipelines are
/// built from, and the unit meshes in their buffers. On WebGL2 a pipeline of a module already
/// compiled reuses its GL program, while a module of its own is compiled again (and the check of
/// that compile waited 0.55 s on SwiftShader behind the first frame's drawing).
#[derive(Clone)]
pub(super) struct Shared {
    pub(super) shader: wgpu::ShaderModule,
    pub(super) globals_layout: wgpu::BindGroupLayout,
    pub(super) layout: wgpu::PipelineLayout,
    pub(super) meshes: Arc<MeshSet>,
    pub(super) vertex_buffer: wgpu::Buffer,
    pub(super) index_buffer: wgpu::Buffer,
}

impl Shared {
    pub(super) fn new(device: &wgpu::Device) -> Self {
        let meshes = MeshSet::build();
        let vertex_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("orthoglide mesh vertices"),
            contents: bytemuck::cast_slice(&meshes.vertices),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let index_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("orthoglide mesh indices"),
            contents: bytemuck::cast_slice(&meshes.indices),
            usage: wgpu::BufferUsages::INDEX,
        });
        let globals_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("orthoglide globals"),
            entries: &[
                wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                },
                wgpu::BindGroupLayoutEntry {
                    binding: 1,
                    visibility: wgpu::ShaderStages::VERTEX,
                    ty: wgpu::BindingType::Texture {
                        sample_type: wgpu::TextureSampleType::Float { filterable: false },
                        view_dimension: wgpu::TextureViewDimension::D2,
                        multisampled: false,
                    },
                    count: None,
                },
            ],
        });
        let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("orthoglide scene.wgsl"),
            source: wgpu::ShaderSource::Wgsl(SCENE_SHADER.into()),
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("orthoglide scene"),
            bind_group_layouts: &[Some(&globals_layout)],
            immediate_size: 0,
        });
        Self {
            shader,
            globals_layout,
            layout,
            meshes: Arc::new(meshes),
            vertex_buffer,
            index_buffer,
        }
    }
}

/// The globals and this frame's instances, as the scene shader's group 0.
pub(super) fn globals_bind_group(
    device: &wgpu::Device,
    layout: &wgpu::BindGroupLayout,
    globals: &wgpu::Buffer,
    instances: &InstanceTexture,
) -> wgpu::BindGroup {
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("orthoglide globals"),
        layout,
        entries: &[
            wgpu::BindGroupEntry {
                binding: 0,
                resource: globals.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 1,
                resource: wgpu::BindingResource::TextureView(&instances.view),
            },
        ],
    })
}
