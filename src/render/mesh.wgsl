// The surface, displaced in the vertex shader. Each vertex moves by w m with
// w = (rho^2 - 1)^2 inside the region; its normal follows the deformed
// tangents: n' = normalize(n (1 + g.m) - (m.n) g), g = grad w.

struct Frame {
    view_projection: mat4x4<f32>,
    eye: vec4<f32>,
    // width, height (device pixels), device pixels per CSS pixel, unused
    viewport: vec4<f32>,
};

struct Deform {
    amplitude: vec4<f32>,
    // x: chart grid spacing (0: none), y: region tint (0 or 1)
    style: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;
@group(0) @binding(1) var<uniform> deform: Deform;

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) chart: vec2<f32>,
    @location(3) rho: f32,
    @location(4) gradient: vec3<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) chart: vec2<f32>,
    @location(3) rho: f32,
};

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    let m = deform.amplitude.xyz;
    let a = v.rho * v.rho - 1.0;
    let w = select(0.0, a * a, v.rho < 1.0);
    let world = v.position + w * m;
    var out: VertexOut;
    out.clip = frame.view_projection * vec4<f32>(world, 1.0);
    out.world = world;
    out.normal = v.normal * (1.0 + dot(v.gradient, m)) - dot(m, v.normal) * v.gradient;
    out.chart = v.chart;
    out.rho = v.rho;
    return out;
}

// 1 on a line of the chart grid, fading to 0 within about a pixel.
fn grid_line(chart: vec2<f32>, spacing: f32) -> f32 {
    let cell = chart / spacing;
    let width = max(fwidth(cell), vec2<f32>(1e-6));
    let distance = abs(fract(cell - 0.5) - 0.5) / width;
    return 1.0 - min(min(distance.x, distance.y), 1.0);
}

// 1 on the rho = 1/4, 1/2, 3/4 contours, which show the disk map's rings.
fn rho_contour(rho: f32) -> f32 {
    let ring = rho * 4.0;
    let width = max(fwidth(ring), 1e-6);
    let distance = abs(fract(ring - 0.5) - 0.5) / width;
    return (1.0 - min(distance, 1.0)) * select(0.0, 1.0, rho < 0.875);
}

@fragment
fn fs_main(in: VertexOut, @builtin(front_facing) front: bool) -> @location(0) vec4<f32> {
    // Derivatives first, while control flow is still uniform.
    let spacing = deform.style.x;
    let grid = select(0.0, grid_line(in.chart, max(spacing, 1e-6)), spacing > 0.0);
    let contour = rho_contour(in.rho);

    var n = normalize(in.normal);
    if !front {
        n = -n;
    }
    let to_eye = normalize(frame.eye.xyz - in.world);
    let key = normalize(vec3<f32>(-0.35, 0.45, 1.0));
    let sky = vec3<f32>(0.62, 0.68, 0.78);
    let ground = vec3<f32>(0.25, 0.22, 0.2);

    var albedo = vec3<f32>(0.42, 0.47, 0.55);
    let inside = in.rho < 1.0;
    if inside && deform.style.y > 0.5 {
        albedo = mix(albedo, vec3<f32>(0.95, 0.50, 0.16), 0.7);
    }
    albedo = albedo * (1.0 - 0.35 * grid);
    if inside {
        albedo = albedo * (1.0 - 0.25 * contour);
    }

    let diffuse = max(dot(n, key), 0.0) * 0.8 + max(dot(n, to_eye), 0.0) * 0.2;
    let ambient = mix(ground, sky, n.z * 0.5 + 0.5) * 0.35;
    let half_vector = normalize(key + to_eye);
    let specular = pow(max(dot(n, half_vector), 0.0), 60.0) * 0.2;
    return vec4<f32>(albedo * (diffuse + ambient) + vec3<f32>(specular), 1.0);
}
