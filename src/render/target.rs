//! The textures one frame is drawn into: multisampled colour and depth, and the resolved output.

use super::{DEPTH_FORMAT, OUTPUT_FORMAT};

pub(super) struct RenderTarget {
    pub size_px: [u32; 2],
    pub output: wgpu::Texture,
    pub output_view: wgpu::TextureView,
    pub multisampled_view: Option<wgpu::TextureView>,
    pub depth_view: wgpu::TextureView,
}

fn texture(
    device: &wgpu::Device,
    label: &str,
    size_px: [u32; 2],
    sample_count: u32,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d {
            width: size_px[0],
            height: size_px[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

impl RenderTarget {
    pub(super) fn new(device: &wgpu::Device, size_px: [u32; 2], sample_count: u32) -> Self {
        let output = texture(
            device,
            "orthoglide output",
            size_px,
            1,
            OUTPUT_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT
                | wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_SRC,
        );
        let multisampled_view = (sample_count > 1).then(|| {
            texture(
                device,
                "orthoglide multisampled colour",
                size_px,
                sample_count,
                OUTPUT_FORMAT,
                wgpu::TextureUsages::RENDER_ATTACHMENT,
            )
            .create_view(&Default::default())
        });
        let depth_view = texture(
            device,
            "orthoglide depth",
            size_px,
            sample_count,
            DEPTH_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT,
        )
        .create_view(&Default::default());
        Self {
            size_px,
            output_view: output.create_view(&Default::default()),
            output,
            multisampled_view,
            depth_view,
        }
    }
}
