//! Presenting to a surface (the canvas in the browser): configuration that
//! follows the canvas size, an sRGB view of whatever format the surface
//! offers, and recovery when the surface goes out of date.

/// Why no frame could be drawn.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SurfaceError {
    /// The surface is gone for good; the canvas must get a new one.
    #[error("the canvas surface was lost")]
    Lost,
    /// The frame could not be acquired this time; try the next one.
    #[error("no frame was available this time")]
    Skipped,
}

/// A surface and its configuration.
pub struct SurfaceFrames {
    surface: wgpu::Surface<'static>,
    config: wgpu::SurfaceConfiguration,
    device: wgpu::Device,
}

/// An acquired frame: draw into its texture, then [`SurfaceFrames::present`].
pub struct Frame {
    texture: wgpu::SurfaceTexture,
}

impl Frame {
    /// The frame's texture (linear or sRGB; the renderer handles both).
    pub fn texture(&self) -> &wgpu::Texture {
        &self.texture.texture
    }
}

impl SurfaceFrames {
    /// Configures `surface` for `device` at `size` (clamped to at least 1 × 1).
    pub fn new(
        surface: wgpu::Surface<'static>,
        gpu: &super::Gpu,
        size: (u32, u32),
    ) -> Result<Self, super::GpuError> {
        let (width, height) = (size.0.max(1), size.1.max(1));
        let mut config = surface
            .get_default_config(&gpu.adapter, width, height)
            .ok_or(super::GpuError::SurfaceUnsupported)?;
        // WebGPU canvases offer only linear formats and WebGL2 an sRGB one;
        // rendering through an sRGB view gives both the same colours.
        let srgb = config.format.add_srgb_suffix();
        if srgb != config.format {
            config.view_formats.push(srgb);
            // The renderer may copy a resolved frame in (see Renderer::render).
            config.usage |= wgpu::TextureUsages::COPY_DST;
        }
        config.alpha_mode = wgpu::CompositeAlphaMode::Auto;
        surface.configure(&gpu.device, &config);
        Ok(SurfaceFrames {
            surface,
            config,
            device: gpu.device.clone(),
        })
    }

    /// The format the renderer must draw in (the sRGB view format).
    pub fn view_format(&self) -> wgpu::TextureFormat {
        self.config.format.add_srgb_suffix()
    }

    /// The configured size in device pixels.
    pub fn size(&self) -> (u32, u32) {
        (self.config.width, self.config.height)
    }

    /// Follows a new canvas size; zero sizes are ignored.
    pub fn resize(&mut self, size: (u32, u32)) {
        if size.0 > 0 && size.1 > 0 && size != self.size() {
            self.config.width = size.0;
            self.config.height = size.1;
            self.surface.configure(&self.device, &self.config);
        }
    }

    /// Gets the next frame, reconfiguring once if the surface is out of date.
    pub fn acquire(&mut self) -> Result<Frame, SurfaceError> {
        for _ in 0..2 {
            match self.surface.get_current_texture() {
                wgpu::CurrentSurfaceTexture::Success(texture)
                | wgpu::CurrentSurfaceTexture::Suboptimal(texture) => {
                    return Ok(Frame { texture });
                }
                wgpu::CurrentSurfaceTexture::Outdated => {
                    self.surface.configure(&self.device, &self.config)
                }
                wgpu::CurrentSurfaceTexture::Lost => return Err(SurfaceError::Lost),
                wgpu::CurrentSurfaceTexture::Timeout
                | wgpu::CurrentSurfaceTexture::Occluded
                | wgpu::CurrentSurfaceTexture::Validation => return Err(SurfaceError::Skipped),
            }
        }
        Err(SurfaceError::Skipped)
    }

    /// Shows a drawn frame.
    pub fn present(&self, frame: Frame, queue: &wgpu::Queue) {
        queue.present(frame.texture);
    }
}
