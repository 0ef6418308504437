//! Screen-space lines and round markers drawn over the surface (a scene
//! draws its boundary, its points and the region's centre with them).

use bytemuck::{Pod, Zeroable};
use glam::Vec3;

/// One line segment (a ≠ b) or round marker (a = b), expanded to a quad of
/// `width` CSS pixels in the vertex shader.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
pub struct OverlayInstance {
    /// Start point (or the marker's centre).
    pub a: [f32; 3],
    /// Width (line) or diameter (marker) in CSS pixels.
    pub width: f32,
    /// End point.
    pub b: [f32; 3],
    /// How much of the displacement m to add: 1 for the centre O, which
    /// moves by exactly m; 0 for the boundary, which does not move.
    pub follow: f32,
    /// Linear RGBA.
    pub color: [f32; 4],
    /// The surface normal at `a` (xyz): a marker that follows a load along
    /// the normal moves along it; w is 1 on a mirrored region's marker,
    /// which follows the mirror image of a fixed m.
    pub normal: [f32; 4],
}

/// How a marker moves with the deformation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Follow {
    /// How much of m it moves by: 1 for a region's centre, 0 for a fixed point.
    pub amount: f32,
    /// The surface normal there (a load along the normal moves it along this).
    pub normal: Vec3,
    /// Whether it belongs to a mirrored region.
    pub mirrored: bool,
}

impl Follow {
    /// A marker that stays put.
    pub const STILL: Follow = Follow {
        amount: 0.0,
        normal: Vec3::Z,
        mirrored: false,
    };
}

/// Collects overlay instances.
#[derive(Debug, Default, Clone)]
pub struct OverlayBuilder {
    instances: Vec<OverlayInstance>,
}

impl OverlayBuilder {
    /// A polyline of segments `width` pixels wide.
    pub fn polyline(&mut self, points: &[Vec3], width: f32, color: [f32; 4]) -> &mut Self {
        for pair in points.windows(2) {
            self.instances.push(OverlayInstance {
                a: pair[0].to_array(),
                width,
                b: pair[1].to_array(),
                follow: 0.0,
                color,
                normal: [0.0; 4],
            });
        }
        self
    }

    /// A round marker of `diameter` pixels; `follow` = 1 moves it with m
    /// (along `normal` for a load along the normal, mirrored where `mirrored`).
    pub fn marker(
        &mut self,
        at: Vec3,
        diameter: f32,
        color: [f32; 4],
        follow: Follow,
    ) -> &mut Self {
        self.instances.push(OverlayInstance {
            a: at.to_array(),
            width: diameter,
            b: at.to_array(),
            follow: follow.amount,
            color,
            normal: follow
                .normal
                .extend(if follow.mirrored { 1.0 } else { 0.0 })
                .to_array(),
        });
        self
    }

    /// The instances collected.
    pub fn instances(&self) -> &[OverlayInstance] {
        &self.instances
    }
}

pub(super) fn buffer(device: &wgpu::Device, capacity: usize) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("overlay"),
        size: (capacity.max(1) * size_of::<OverlayInstance>()) as u64,
        usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

pub(super) fn pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
    sample_count: u32,
    depth_format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("overlay.wgsl"),
        source: wgpu::ShaderSource::Wgsl(
            concat!(include_str!("uniforms.wgsl"), include_str!("overlay.wgsl")).into(),
        ),
    });
    let attributes =
        wgpu::vertex_attr_array![0 => Float32x4, 1 => Float32x4, 2 => Float32x4, 3 => Float32x4];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("overlay"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[Some(wgpu::VertexBufferLayout {
                array_stride: size_of::<OverlayInstance>() as u64,
                step_mode: wgpu::VertexStepMode::Instance,
                attributes: &attributes,
            })],
        },
        primitive: wgpu::PrimitiveState::default(),
        depth_stencil: Some(wgpu::DepthStencilState {
            format: depth_format,
            depth_write_enabled: Some(false),
            depth_compare: Some(wgpu::CompareFunction::LessEqual),
            stencil: Default::default(),
            bias: Default::default(),
        }),
        multisample: wgpu::MultisampleState {
            count: sample_count,
            ..Default::default()
        },
        fragment: Some(wgpu::FragmentState {
            module: &shader,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &[Some(wgpu::ColorTargetState {
                format,
                blend: Some(wgpu::BlendState::ALPHA_BLENDING),
                write_mask: wgpu::ColorWrites::ALL,
            })],
        }),
        multiview_mask: None,
        cache: None,
    })
}
