//! Drawing into a texture and reading the pixels back: figures from the
//! command line and render tests, natively and without a window.

use super::{Antialias, Gpu, Renderer, View};

/// Why an offscreen frame could not be read back.
#[derive(Debug, Clone, thiserror::Error)]
pub enum ReadbackError {
    /// Mapping the readback buffer failed.
    #[error("reading the rendered image back from the GPU failed ({0})")]
    Map(String),
}

/// An sRGB colour texture of a fixed size with a renderer drawing into it.
pub struct Offscreen {
    gpu: Gpu,
    texture: wgpu::Texture,
    /// The renderer; set the mesh, weights and overlay on it.
    pub renderer: Renderer,
}

/// Bytes per pixel of RGBA8.
const PIXEL: u32 = 4;

impl Offscreen {
    /// A `width` × `height` target.
    pub fn new(gpu: &Gpu, width: u32, height: u32) -> Self {
        let format = wgpu::TextureFormat::Rgba8UnormSrgb;
        let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("offscreen"),
            size: wgpu::Extent3d {
                width: width.max(1),
                height: height.max(1),
                depth_or_array_layers: 1,
            },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            view_formats: &[],
        });
        Offscreen {
            gpu: gpu.clone(),
            // Figures are drawn once: multisampled on any adapter.
            renderer: Renderer::new(gpu, format, Antialias::On),
            texture,
        }
    }

    /// Draws a frame and returns its pixels: RGBA, 8 bits per channel
    /// (sRGB-encoded), rows top to bottom without padding.
    pub fn render(&mut self, view: &View) -> Result<Vec<u8>, ReadbackError> {
        self.renderer.render(&self.texture, view);
        let (width, height) = (self.texture.width(), self.texture.height());
        // Rows of a texture copy are padded to 256 bytes.
        let row = (width * PIXEL).div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT)
            * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let buffer = self.gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: (row * height) as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = self.gpu.device.create_command_encoder(&Default::default());
        encoder.copy_texture_to_buffer(
            self.texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(row),
                    rows_per_image: Some(height),
                },
            },
            self.texture.size(),
        );
        self.gpu.queue.submit(Some(encoder.finish()));
        let (sender, receiver) = std::sync::mpsc::channel();
        buffer.map_async(wgpu::MapMode::Read, .., move |result| {
            // The receiver waits below; it cannot be gone.
            let _ = sender.send(result);
        });
        self.gpu
            .device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| ReadbackError::Map(e.to_string()))?;
        receiver
            .recv()
            .map_err(|e| ReadbackError::Map(e.to_string()))?
            .map_err(|e| ReadbackError::Map(e.to_string()))?;
        let mapped = buffer
            .get_mapped_range(..)
            .map_err(|e| ReadbackError::Map(e.to_string()))?;
        let mut pixels = Vec::with_capacity((width * height * PIXEL) as usize);
        for y in 0..height {
            let start = (y * row) as usize;
            pixels.extend_from_slice(&mapped[start..start + (width * PIXEL) as usize]);
        }
        Ok(pixels)
    }
}
