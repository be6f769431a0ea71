//! A device without a window, and reading a rendered texture back into RGBA bytes.

/// What can go wrong without a window.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// No backend offered an adapter, not even a software one; holds the last error.
    #[error(
        "no graphics adapter found ({0}); on Debian install the software Vulkan driver: \
         apt-get install mesa-vulkan-drivers libvulkan1"
    )]
    NoAdapter(String),
    /// The adapter refused to create a device; holds its message.
    #[error("the graphics device could not be created: {0}")]
    Device(String),
    /// Copying the frame to the CPU or mapping that copy failed; holds the reason.
    #[error("reading the frame back failed: {0}")]
    Readback(String),
    /// A frame side is zero or longer than the adapter's largest texture.
    #[error("a frame of {width} x {height} px is outside 1..={max} px on this adapter")]
    Size {
        /// The width asked for, in pixels.
        width: u32,
        /// The height asked for, in pixels.
        height: u32,
        /// The adapter's longest texture side, in pixels.
        max: u32,
    },
}

/// A device and queue for offscreen rendering; a CPU adapter (lavapipe) is fine.
pub struct HeadlessGpu {
    /// The device every resource is created on.
    pub device: wgpu::Device,
    /// The queue that uploads and command buffers are submitted to.
    pub queue: wgpu::Queue,
    /// Which adapter and backend were chosen, for logs and reports.
    pub adapter_info: wgpu::AdapterInfo,
}

impl HeadlessGpu {
    /// The best adapter there is, falling back to a software one.
    pub fn new() -> Result<Self, GpuError> {
        // Vulkan (lavapipe without a GPU) first: probing GL also probes Wayland and EGL, which
        // only adds noise on a headless machine. WGPU_BACKEND overrides the choice.
        let choices = match wgpu::Backends::from_env() {
            Some(backends) => vec![backends],
            None => vec![wgpu::Backends::PRIMARY, wgpu::Backends::GL],
        };
        let mut last_error = String::from("no backend tried");
        let mut found = None;
        'search: for backends in choices {
            let mut descriptor = wgpu::InstanceDescriptor::new_without_display_handle();
            descriptor.backends = backends;
            let instance = wgpu::Instance::new(descriptor);
            for force_fallback_adapter in [false, true] {
                let options = wgpu::RequestAdapterOptions {
                    power_preference: wgpu::PowerPreference::HighPerformance,
                    force_fallback_adapter,
                    ..Default::default()
                };
                match pollster::block_on(instance.request_adapter(&options)) {
                    Ok(adapter) => {
                        found = Some(adapter);
                        break 'search;
                    }
                    Err(err) => last_error = err.to_string(),
                }
            }
        }
        let adapter = found.ok_or(GpuError::NoAdapter(last_error))?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("orthoglide headless"),
            required_features: wgpu::Features::empty(),
            required_limits: wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits()),
            ..Default::default()
        }))
        .map_err(|err| GpuError::Device(err.to_string()))?;
        Ok(Self {
            device,
            queue,
            adapter_info: adapter.get_info(),
        })
    }

    /// The longest frame side this device renders, in pixels.
    pub fn max_texture_side_px(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }

    /// Refuses sizes the device cannot render.
    pub fn check_size(&self, width: u32, height: u32) -> Result<(), GpuError> {
        let max = self.max_texture_side_px();
        if width == 0 || height == 0 || width > max || height > max {
            return Err(GpuError::Size { width, height, max });
        }
        Ok(())
    }

    /// Copies an RGBA8 texture into tightly packed rows, top row first.
    pub fn read_rgba(&self, texture: &wgpu::Texture) -> Result<Vec<u8>, GpuError> {
        let (width, height) = (texture.width(), texture.height());
        let unpadded = width as usize * 4;
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT as usize;
        let padded = unpadded.div_ceil(align) * align;
        let buffer = self.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("orthoglide readback"),
            size: (padded * height as usize) as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("orthoglide readback"),
            });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded as u32),
                    rows_per_image: Some(height),
                },
            },
            texture.size(),
        );
        self.queue.submit([encoder.finish()]);
        let (sender, receiver) = std::sync::mpsc::channel();
        buffer.map_async(wgpu::MapMode::Read, .., move |result| {
            let _ = sender.send(result);
        });
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|err| GpuError::Readback(err.to_string()))?;
        receiver
            .recv()
            .map_err(|err| GpuError::Readback(err.to_string()))?
            .map_err(|err| GpuError::Readback(err.to_string()))?;
        let mapped = buffer
            .get_mapped_range(..)
            .map_err(|err| GpuError::Readback(err.to_string()))?;
        let mut pixels = Vec::with_capacity(unpadded * height as usize);
        for row in mapped.chunks(padded) {
            pixels.extend_from_slice(&row[..unpadded]);
        }
        drop(mapped);
        buffer.unmap();
        Ok(pixels)
    }
}
