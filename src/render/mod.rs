//! The wgpu renderer: a mesh displaced in the vertex shader by per-vertex
//! samples times one amplitude, and an overlay of lines and round markers.
//!
//! May use wgpu, [`crate::geometry`] (meshes, the camera's matrices), the
//! sample type of [`crate::map::weights`] and the amplitude of
//! [`crate::plate`]; must not use the scene or anything of the browser. What
//! a scene looks like in these terms is [`crate::session::draw`]'s business.
//!
//! Per-vertex data lives in two buffers: the mesh (position, normal, chart),
//! uploaded when the mesh changes, and the samples (ρ, w, ∇w), uploaded when
//! a boundary closes. The amplitude m is one uniform, so moving a slider
//! writes the 64-byte deform uniform whatever the mesh size.

mod antialias;
mod gpu;
#[cfg(not(target_arch = "wasm32"))]
mod offscreen;
mod overlay;
mod surface;
mod targets;

pub use antialias::Antialias;
pub use gpu::{Gpu, GpuError};
#[cfg(not(target_arch = "wasm32"))]
pub use offscreen::{Offscreen, ReadbackError};
pub use overlay::{Follow, OverlayBuilder, OverlayInstance};
pub use surface::{Frame, SurfaceError, SurfaceFrames};

use crate::geometry::mesh::Mesh;
use crate::map::weights::WeightSample;
use bytemuck::{Pod, Zeroable};
use glam::{Mat4, Vec3};
use targets::Targets;
use wgpu::util::DeviceExt;

/// Depth buffer format, the same on WebGPU and WebGL2.
const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// Background colour on a light page, linear RGB (sRGB #e7ebf0).
const LIGHT_BACKGROUND: wgpu::Color = wgpu::Color {
    r: 0.80,
    g: 0.83,
    b: 0.87,
    a: 1.0,
};

/// Background colour on a dark page, linear RGB (sRGB #20262f): a light
/// canvas in a dark page would glare, and the shaded surface stays readable
/// on either.
const DARK_BACKGROUND: wgpu::Color = wgpu::Color {
    r: 0.0144,
    g: 0.0185,
    b: 0.0284,
    a: 1.0,
};

/// Camera and viewport, written when the view changes.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct FrameUniform {
    view_projection: [[f32; 4]; 4],
    eye: [f32; 4],
    /// Width and height in device pixels, device pixels per CSS pixel, unused.
    viewport: [f32; 4],
}

/// The deformation and surface styling, written when a slider moves: 64
/// bytes, the whole cost of a slider change on the GPU.
#[repr(C)]
#[derive(Debug, Clone, Copy, PartialEq, Pod, Zeroable)]
struct DeformUniform {
    /// m in x, y, z.
    amplitude: [f32; 4],
    /// Unused (the region is always tinted), displacement colour map on/off,
    /// unused, unused.
    style: [f32; 4],
    /// Chart grid spacing in s and t (0: no lines), unused, unused.
    grid: [f32; 4],
    /// The mirror plane's normal (xyz; zero: no mirror), unused.
    mirror: [f32; 4],
}

/// One vertex of the mesh buffer.
#[repr(C)]
#[derive(Debug, Clone, Copy, Pod, Zeroable)]
struct MeshVertex {
    position: [f32; 3],
    normal: [f32; 3],
    chart: [f32; 2],
}

/// What the camera sees, in the terms the shaders need.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// World → clip.
    pub view_projection: Mat4,
    /// Eye position.
    pub eye: Vec3,
    /// Device pixels per CSS pixel (line widths are given in CSS pixels).
    pub pixel_ratio: f32,
}

struct GpuMesh {
    vertices: wgpu::Buffer,
    weights: wgpu::Buffer,
    indices: wgpu::Buffer,
    index_count: u32,
    vertex_count: usize,
}

/// Pipelines and buffers for drawing a scene into a colour target.
pub struct Renderer {
    device: wgpu::Device,
    queue: wgpu::Queue,
    format: wgpu::TextureFormat,
    sample_count: u32,
    mesh_pipeline: wgpu::RenderPipeline,
    overlay_pipeline: wgpu::RenderPipeline,
    bind_group: wgpu::BindGroup,
    frame_uniform: wgpu::Buffer,
    deform_uniform: wgpu::Buffer,
    deform: DeformUniform,
    mesh: Option<GpuMesh>,
    overlay: wgpu::Buffer,
    overlay_capacity: usize,
    overlay_count: u32,
    targets: Option<Targets>,
    background: wgpu::Color,
}

impl Renderer {
    /// Builds the pipelines for drawing into textures of `format` (an sRGB
    /// format, so that both backends show the same colours), multisampled
    /// as `antialias` and the adapter say.
    pub fn new(gpu: &Gpu, format: wgpu::TextureFormat, antialias: Antialias) -> Self {
        let device = gpu.device.clone();
        let color = gpu.adapter.get_texture_format_features(format).flags;
        let depth = gpu.adapter.get_texture_format_features(DEPTH_FORMAT).flags;
        let sample_count = antialias.samples(gpu.adapter.get_info().device_type, |n| {
            color.sample_count_supported(n) && depth.sample_count_supported(n)
        });
        let uniform_entry = |binding| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: None,
            },
            count: None,
        };
        let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("uniforms"),
            entries: &[uniform_entry(0), uniform_entry(1)],
        });
        let frame_uniform = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("frame"),
            size: size_of::<FrameUniform>() as u64,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let deform = DeformUniform {
            amplitude: [0.0; 4],
            style: [0.0; 4],
            grid: [0.0; 4],
            mirror: [0.0; 4],
        };
        let deform_uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("deform"),
            contents: bytemuck::bytes_of(&deform),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("uniforms"),
            layout: &layout,
            entries: &[
                wgpu::BindGroupEntry {
                    binding: 0,
                    resource: frame_uniform.as_entire_binding(),
                },
                wgpu::BindGroupEntry {
                    binding: 1,
                    resource: deform_uniform.as_entire_binding(),
                },
            ],
        });
        let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("scene"),
            bind_group_layouts: &[Some(&layout)],
            immediate_size: 0,
        });
        let mesh_pipeline = mesh_pipeline(&device, &pipeline_layout, format, sample_count);
        let overlay_pipeline = overlay::pipeline(
            &device,
            &pipeline_layout,
            format,
            sample_count,
            DEPTH_FORMAT,
        );
        let overlay_capacity = 64;
        let overlay = overlay::buffer(&device, overlay_capacity);
        Renderer {
            device,
            queue: gpu.queue.clone(),
            format,
            sample_count,
            mesh_pipeline,
            overlay_pipeline,
            bind_group,
            frame_uniform,
            deform_uniform,
            deform,
            mesh: None,
            overlay,
            overlay_capacity,
            overlay_count: 0,
            targets: None,
            background: LIGHT_BACKGROUND,
        }
    }

    /// The colour format drawn into.
    pub fn format(&self) -> wgpu::TextureFormat {
        self.format
    }

    /// Samples per pixel: 4 with multisampling, else 1.
    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    /// Uploads a mesh; its weights start out all outside. `grid` is the
    /// chart distance between grid lines in s and t (0 for none).
    pub fn set_mesh(&mut self, mesh: &Mesh, grid: glam::Vec2) {
        let vertices = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh vertices"),
                contents: bytemuck::cast_slice(&mesh_vertices(mesh)),
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            });
        let weights = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("weights"),
                contents: bytemuck::cast_slice(&vec![WeightSample::OUTSIDE; mesh.vertex_count()]),
                usage: wgpu::BufferUsages::VERTEX | wgpu::BufferUsages::COPY_DST,
            });
        let indices = self
            .device
            .create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("mesh indices"),
                contents: bytemuck::cast_slice(mesh.triangles()),
                usage: wgpu::BufferUsages::INDEX,
            });
        self.mesh = Some(GpuMesh {
            vertices,
            weights,
            indices,
            index_count: 3 * mesh.triangle_count() as u32,
            vertex_count: mesh.vertex_count(),
        });
        self.deform.grid = [grid.x, grid.y, 0.0, 0.0];
        self.write_deform();
    }

    /// Re-uploads the positions and normals of vertices `range` of the
    /// current mesh (same vertex count) after an apply or undo moved them.
    pub fn update_mesh(&mut self, mesh: &Mesh, range: std::ops::RangeInclusive<u32>) {
        let Some(gpu_mesh) = &self.mesh else {
            return;
        };
        let (lo, hi) = (*range.start() as usize, *range.end() as usize);
        if gpu_mesh.vertex_count != mesh.vertex_count() || hi >= mesh.vertex_count() || lo > hi {
            return;
        }
        let chart = mesh.chart();
        let vertices: Vec<MeshVertex> = (lo..=hi).map(|i| mesh_vertex(mesh, chart, i)).collect();
        let offset = (lo * size_of::<MeshVertex>()) as u64;
        self.queue
            .write_buffer(&gpu_mesh.vertices, offset, bytemuck::cast_slice(&vertices));
    }

    /// Uploads the weights of a region (one sample per vertex of the current
    /// mesh); called once per closed boundary, never per slider move.
    pub fn set_weights(&mut self, samples: &[WeightSample]) {
        if let Some(mesh) = &self.mesh
            && samples.len() == mesh.vertex_count
        {
            self.queue
                .write_buffer(&mesh.weights, 0, bytemuck::cast_slice(samples));
        }
    }

    /// Clears the weights: nothing is displaced.
    pub fn clear_weights(&mut self) {
        if let Some(mesh) = &self.mesh {
            let outside = vec![WeightSample::OUTSIDE; mesh.vertex_count];
            self.queue
                .write_buffer(&mesh.weights, 0, bytemuck::cast_slice(&outside));
        }
    }

    /// The normal of the plane across which mirrored vertices (sample
    /// `mirror` 1) take the mirror image of a fixed amplitude; zero for none.
    pub fn set_mirror(&mut self, normal: glam::Vec3) {
        let mirror = normal.extend(0.0).to_array();
        if self.deform.mirror != mirror {
            self.deform.mirror = mirror;
            self.write_deform();
        }
    }

    /// Sets the amplitude m: one 64-byte uniform write.
    pub fn set_amplitude(&mut self, m: crate::plate::Amplitude) {
        // xyz: m; w: 1 for a load along the normal, with m in x.
        let amplitude = match m {
            crate::plate::Amplitude::Fixed(v) => v.as_vec3().extend(0.0).to_array(),
            crate::plate::Amplitude::Normal(s) => [s as f32, 0.0, 0.0, 1.0],
        };
        if self.deform.amplitude != amplitude {
            self.deform.amplitude = amplitude;
            self.write_deform();
        }
    }

    /// Colours the surface by displacement magnitude, from 0 to |m|
    /// (viridis), instead of the plain tint.
    pub fn set_colour_map(&mut self, on: bool) {
        self.deform.style[1] = if on { 1.0 } else { 0.0 };
        self.write_deform();
    }

    /// Draws on the dark background (for a page in dark mode) or the light one.
    pub fn set_dark_background(&mut self, dark: bool) {
        self.background = if dark {
            DARK_BACKGROUND
        } else {
            LIGHT_BACKGROUND
        };
    }

    fn write_deform(&self) {
        self.queue
            .write_buffer(&self.deform_uniform, 0, bytemuck::bytes_of(&self.deform));
    }

    /// Replaces the overlay (boundary lines and markers).
    pub fn set_overlay(&mut self, instances: &[OverlayInstance]) {
        if instances.len() > self.overlay_capacity {
            self.overlay_capacity = instances.len().next_power_of_two();
            self.overlay = overlay::buffer(&self.device, self.overlay_capacity);
        }
        self.queue
            .write_buffer(&self.overlay, 0, bytemuck::cast_slice(instances));
        self.overlay_count = instances.len() as u32;
    }

    /// Draws the scene into `texture`, whose format is [`Renderer::format`]
    /// or its linear twin (a WebGPU canvas), `size` device pixels.
    ///
    /// A linear texture is written through an sRGB view, except with
    /// multisampling: resolving into a reinterpreting view skips the sRGB
    /// encoding on some WebGPU implementations (SwiftShader), so the frame is
    /// resolved into a texture of its own and copied over, bytes unchanged.
    pub fn render(&mut self, texture: &wgpu::Texture, view: &View) {
        let size = (texture.width(), texture.height());
        let frame = FrameUniform {
            view_projection: view.view_projection.to_cols_array_2d(),
            eye: view.eye.extend(1.0).to_array(),
            viewport: [size.0 as f32, size.1 as f32, view.pixel_ratio, 0.0],
        };
        self.queue
            .write_buffer(&self.frame_uniform, 0, bytemuck::bytes_of(&frame));
        let copy_out = self.sample_count > 1 && texture.format() != self.format;
        let targets = match self.targets.take() {
            Some(t) if t.size == size && t.resolve.is_some() == copy_out => t,
            _ => Targets::new(
                &self.device,
                size,
                self.format,
                DEPTH_FORMAT,
                self.sample_count,
                copy_out,
            ),
        };
        let output = texture.create_view(&wgpu::TextureViewDescriptor {
            format: Some(self.format),
            ..Default::default()
        });
        let mut encoder = self
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        {
            let (view_target, resolve) = match (&targets.msaa, &targets.resolve) {
                (Some(msaa), Some((_, resolve))) => (msaa, Some(resolve)),
                (Some(msaa), None) => (msaa, Some(&output)),
                (None, _) => (&output, None),
            };
            let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("scene"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: view_target,
                    depth_slice: None,
                    resolve_target: resolve,
                    ops: wgpu::Operations {
                        load: wgpu::LoadOp::Clear(self.background),
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                    view: &targets.depth,
                    depth_ops: Some(wgpu::Operations {
                        load: wgpu::LoadOp::Clear(1.0),
                        store: wgpu::StoreOp::Discard,
                    }),
                    stencil_ops: None,
                }),
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            });
            pass.set_bind_group(0, &self.bind_group, &[]);
            if let Some(mesh) = &self.mesh {
                pass.set_pipeline(&self.mesh_pipeline);
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_vertex_buffer(1, mesh.weights.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            }
            if self.overlay_count > 0 {
                pass.set_pipeline(&self.overlay_pipeline);
                pass.set_vertex_buffer(0, self.overlay.slice(..));
                pass.draw(0..6, 0..self.overlay_count);
            }
        }
        if let Some((resolved, _)) = &targets.resolve {
            encoder.copy_texture_to_texture(
                resolved.as_image_copy(),
                texture.as_image_copy(),
                wgpu::Extent3d {
                    width: size.0,
                    height: size.1,
                    depth_or_array_layers: 1,
                },
            );
        }
        self.queue.submit(Some(encoder.finish()));
        self.targets = Some(targets);
    }
}

fn mesh_vertex(mesh: &Mesh, chart: Option<&[glam::Vec2]>, i: usize) -> MeshVertex {
    MeshVertex {
        position: mesh.positions()[i].to_array(),
        normal: mesh.normals()[i].to_array(),
        chart: chart.map_or([0.0; 2], |c| c[i].to_array()),
    }
}

fn mesh_vertices(mesh: &Mesh) -> Vec<MeshVertex> {
    let chart = mesh.chart();
    (0..mesh.vertex_count())
        .map(|i| mesh_vertex(mesh, chart, i))
        .collect()
}

fn mesh_pipeline(
    device: &wgpu::Device,
    layout: &wgpu::PipelineLayout,
    format: wgpu::TextureFormat,
    sample_count: u32,
) -> wgpu::RenderPipeline {
    let shader = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("mesh.wgsl"),
        source: wgpu::ShaderSource::Wgsl(
            concat!(include_str!("uniforms.wgsl"), include_str!("mesh.wgsl")).into(),
        ),
    });
    let mesh_attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2];
    let weight_attributes = wgpu::vertex_attr_array![3 => Float32, 4 => Float32, 5 => Float32, 6 => Float32, 7 => Float32x3];
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("mesh"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: &shader,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[
                Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<MeshVertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &mesh_attributes,
                }),
                Some(wgpu::VertexBufferLayout {
                    array_stride: size_of::<WeightSample>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &weight_attributes,
                }),
            ],
        },
        primitive: wgpu::PrimitiveState {
            topology: wgpu::PrimitiveTopology::TriangleList,
            // Open surfaces are seen from both sides.
            cull_mode: None,
            ..Default::default()
        },
        depth_stencil: Some(wgpu::DepthStencilState {
            format: DEPTH_FORMAT,
            depth_write_enabled: Some(true),
            depth_compare: Some(wgpu::CompareFunction::Less),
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
            targets: &[Some(format.into())],
        }),
        multiview_mask: None,
        cache: None,
    })
}

impl View {
    /// The view of an orbit camera on a canvas of `size` CSS pixels.
    pub fn from_camera(
        camera: &crate::geometry::camera::OrbitCamera,
        size: glam::Vec2,
        pixel_ratio: f32,
    ) -> Self {
        View {
            view_projection: camera.view_projection(size.x / size.y.max(1.0)),
            eye: camera.eye(),
            pixel_ratio,
        }
    }
}
