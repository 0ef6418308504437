// The surface, displaced in the vertex shader. Each vertex moves by w m, its
// weight w computed on the CPU (m along the vertex normal for a normal
// load); its normal follows the deformed tangents:
// n' = normalize(n (1 + g.m) - (m.n) g), g = grad w.

// Frame, Deform and their bindings: uniforms.wgsl.

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) chart: vec2<f32>,
    @location(3) rho: f32,
    @location(4) weight: f32,
    @location(5) colour: f32,
    @location(6) mirror: f32,
    @location(7) gradient: vec3<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) world: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) chart: vec2<f32>,
    @location(3) rho: f32,
    @location(4) colour: f32,
};

@vertex
fn vs_main(v: VertexIn) -> VertexOut {
    let along_normal = deform.amplitude.w > 0.5;
    // Along the normal, m varies with n; the normal formula below then
    // reduces to n - m g, dropping the curvature term.
    // A mirrored region's vertices move by the mirror image of a fixed m
    // (along the normal, the normals are mirror images already).
    let n = deform.mirror.xyz;
    let fixed = select(deform.amplitude.xyz, deform.amplitude.xyz - 2.0 * dot(deform.amplitude.xyz, n) * n, v.mirror > 0.5);
    let m = select(fixed, v.normal * deform.amplitude.x, along_normal);
    let w = v.weight;
    let world = v.position + w * m;
    var out: VertexOut;
    out.clip = frame.view_projection * vec4<f32>(world, 1.0);
    out.world = world;
    out.normal = v.normal * (1.0 + dot(v.gradient, m)) - dot(m, v.normal) * v.gradient;
    out.chart = v.chart;
    out.rho = v.rho;
    out.colour = v.colour;
    return out;
}

// 1 on a line of the chart grid, fading to 0 within about a pixel; an axis
// with spacing 0 has no lines.
fn grid_line(chart: vec2<f32>, spacing: vec2<f32>) -> f32 {
    let cell = chart / max(spacing, vec2<f32>(1e-6));
    let width = max(fwidth(cell), vec2<f32>(1e-6));
    let distance = abs(fract(cell - 0.5) - 0.5) / width;
    let line = vec2<f32>(1.0) - min(distance, vec2<f32>(1.0));
    let on = select(vec2<f32>(0.0), line, spacing > vec2<f32>(0.0));
    return max(on.x, on.y);
}

// Viridis, as a polynomial fit (Matt Zucker's), t in [0, 1].
fn viridis(t: f32) -> vec3<f32> {
    let c0 = vec3<f32>(0.2777273, 0.0054073, 0.3340998);
    let c1 = vec3<f32>(0.1050930, 1.4046134, 1.3845901);
    let c2 = vec3<f32>(-0.3308618, 0.2148476, 0.0950952);
    let c3 = vec3<f32>(-4.6342305, -5.7991008, -19.3324409);
    let c4 = vec3<f32>(6.2282699, 14.1799333, 56.6905526);
    let c5 = vec3<f32>(4.7763849, -13.7451453, -65.3530326);
    let c6 = vec3<f32>(-5.4354559, 4.6458521, 26.3124352);
    let x = clamp(t, 0.0, 1.0);
    return c0 + x * (c1 + x * (c2 + x * (c3 + x * (c4 + x * (c5 + x * c6)))));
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
    let grid = grid_line(in.chart, deform.grid.xy);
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
    if deform.style.y > 0.5 {
        // The colour value the CPU chose (the displacement over its scale,
        // or a difference). The fit is in sRGB; the target encodes linear
        // colour, so decode.
        albedo = pow(viridis(in.colour), vec3<f32>(2.2));
    } else if inside {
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
