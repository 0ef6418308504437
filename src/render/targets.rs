//! The depth buffer and multisampled colour buffer that go with a frame size.

/// Attachments sized to the frame being drawn.
pub(super) struct Targets {
    pub size: (u32, u32),
    pub depth: wgpu::TextureView,
    /// Present when drawing with more than one sample per pixel; resolved
    /// into the frame's own texture.
    pub msaa: Option<wgpu::TextureView>,
    /// Where the multisampled colour is resolved when the frame's own
    /// texture cannot take the resolve (see `Renderer::render`).
    pub resolve: Option<(wgpu::Texture, wgpu::TextureView)>,
}

impl Targets {
    pub fn new(
        device: &wgpu::Device,
        size: (u32, u32),
        format: wgpu::TextureFormat,
        depth_format: wgpu::TextureFormat,
        sample_count: u32,
        resolve: bool,
    ) -> Self {
        let texture = |label, format, sample_count, usage| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(label),
                size: wgpu::Extent3d {
                    width: size.0.max(1),
                    height: size.1.max(1),
                    depth_or_array_layers: 1,
                },
                mip_level_count: 1,
                sample_count,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage,
                view_formats: &[],
            })
        };
        let attachment = wgpu::TextureUsages::RENDER_ATTACHMENT;
        let view = |t: wgpu::Texture| t.create_view(&Default::default());
        Targets {
            size,
            depth: view(texture("depth", depth_format, sample_count, attachment)),
            msaa: (sample_count > 1)
                .then(|| view(texture("msaa colour", format, sample_count, attachment))),
            resolve: resolve.then(|| {
                let t = texture(
                    "resolved colour",
                    format,
                    1,
                    attachment | wgpu::TextureUsages::COPY_SRC,
                );
                let v = t.create_view(&Default::default());
                (t, v)
            }),
        }
    }
}
