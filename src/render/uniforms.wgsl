// The uniforms every pipeline binds (group 0), matching FrameUniform and
// DeformUniform in mod.rs. Prepended to mesh.wgsl and overlay.wgsl, so that
// the two shaders cannot disagree about the layout.

struct Frame {
    view_projection: mat4x4<f32>,
    eye: vec4<f32>,
    // width, height (device pixels), device pixels per CSS pixel, unused
    viewport: vec4<f32>,
};

struct Deform {
    // xyz: m; w: 1 for a load along each vertex's normal, with m in x
    amplitude: vec4<f32>,
    // x: unused (the region is always tinted), y: displacement colour map (0 or 1)
    style: vec4<f32>,
    // xy: chart grid spacing in s and t (0: no lines)
    grid: vec4<f32>,
    // xyz: the mirror plane's normal (zero: no mirror)
    mirror: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<uniform> deform: Deform;
