//! The per-instance data of a frame in a float texture, read by the vertex shader by instance.
//!
//! WebGL2 has no base instance. With the data in an instance-rate vertex buffer, wgpu's GL
//! backend specifies every instance attribute again (bind, enable, divisor, pointer: 4 calls for
//! each of 6 attributes) for each draw that starts at another instance, so most of a frame's
//! WebGL calls were that. Read from a texture, a draw sets one uniform (the first instance,
//! which wgpu emulates there) and draws.

use bytemuck::Zeroable;

use super::InstanceData;

/// Instances in one texture row; the shader's `INSTANCES_PER_ROW` must agree.
pub(super) const INSTANCES_PER_ROW: u32 = 256;
/// RGBA32F texels of one instance: `InstanceData` as vec4s; the shader's `TEXELS_PER_INSTANCE`.
pub(super) const TEXELS_PER_INSTANCE: u32 = (size_of::<InstanceData>() / 16) as u32;
const FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba32Float;

/// A texture of instance rows that grows by whole powers of two.
pub(super) struct InstanceTexture {
    texture: wgpu::Texture,
    pub(super) view: wgpu::TextureView,
    rows: u32,
}

impl InstanceTexture {
    pub(super) fn new(device: &wgpu::Device, rows: u32) -> Self {
        let texture = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("orthoglide instances"),
            size: wgpu::Extent3d {
                width: INSTANCES_PER_ROW * TEXELS_PER_INSTANCE,
                height: rows,
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: FORMAT,
            usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            view_formats: &[],
        });
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        Self {
            texture,
            view,
            rows,
        }
    }

    /// How many instances fit the device's largest texture.
    pub(super) fn max_instances(device: &wgpu::Device) -> usize {
        device.limits().max_texture_dimension_2d as usize * INSTANCES_PER_ROW as usize
    }

    /// Uploads `instances` (at most `max_instances`) from instance 0, padding them to whole
    /// rows in place so that one copy uploads the frame; true when the texture had to be made
    /// anew, so that whatever binds its view must be made again.
    pub(super) fn write(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        instances: &mut Vec<InstanceData>,
    ) -> bool {
        let rows_needed = rows_for(instances.len());
        let grown = rows_needed > self.rows;
        if grown {
            let max_rows = device.limits().max_texture_dimension_2d;
            *self = Self::new(device, rows_needed.next_power_of_two().min(max_rows));
        }
        instances.resize(
            (rows_needed * INSTANCES_PER_ROW) as usize,
            InstanceData::zeroed(),
        );
        if rows_needed > 0 {
            queue.write_texture(
                wgpu::TexelCopyTextureInfo {
                    texture: &self.texture,
                    mip_level: 0,
                    origin: wgpu::Origin3d::ZERO,
                    aspect: wgpu::TextureAspect::All,
                },
                bytemuck::cast_slice(instances),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(INSTANCES_PER_ROW * size_of::<InstanceData>() as u32),
                    rows_per_image: Some(rows_needed),
                },
                wgpu::Extent3d {
                    width: INSTANCES_PER_ROW * TEXELS_PER_INSTANCE,
                    height: rows_needed,
                    depth_or_array_layers: 1,
                },
            );
        }
        grown
    }
}

/// Texture rows that hold `instances`.
fn rows_for(instances: usize) -> u32 {
    instances.div_ceil(INSTANCES_PER_ROW as usize) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rows_hold_every_instance_and_no_spare_row() {
        assert_eq!(rows_for(0), 0);
        assert_eq!(rows_for(1), 1);
        assert_eq!(rows_for(256), 1);
        assert_eq!(rows_for(257), 2);
        assert_eq!(rows_for(700), 3);
    }

    #[test]
    fn the_shader_reads_the_layout_written_here() {
        let shader = super::super::SCENE_SHADER;
        assert!(
            shader.contains(&format!(
                "const INSTANCES_PER_ROW: u32 = {INSTANCES_PER_ROW}u;"
            )),
            "scene.wgsl's INSTANCES_PER_ROW differs from {INSTANCES_PER_ROW}"
        );
        assert!(
            shader.contains(&format!(
                "const TEXELS_PER_INSTANCE: u32 = {TEXELS_PER_INSTANCE}u;"
            )),
            "scene.wgsl's TEXELS_PER_INSTANCE differs from {TEXELS_PER_INSTANCE}"
        );
    }
}
