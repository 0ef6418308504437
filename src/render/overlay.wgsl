// Boundary lines and round markers, expanded to screen-space quads so that
// their width is in pixels on every backend (WebGPU has no wide lines).

// Frame, Deform and their bindings: uniforms.wgsl.

struct Instance {
    // xyz: start (or marker centre), w: width in CSS pixels
    @location(0) a: vec4<f32>,
    // xyz: end, w: how much of m to follow
    @location(1) b: vec4<f32>,
    @location(2) color: vec4<f32>,
    // xyz: the surface normal at a; w: 1 on a mirrored region's marker
    @location(3) normal: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) color: vec4<f32>,
    // Position inside the quad: x along (markers only), y across, both in [-1, 1].
    @location(1) local: vec2<f32>,
    @location(2) marker: f32,
    @location(3) half_width_px: f32,
};

// Lifts a point towards the eye so the overlay wins the depth test against
// the surface it lies on, by an amount that looks the same at any distance.
fn lifted_clip(p: vec3<f32>) -> vec4<f32> {
    let to_eye = frame.eye.xyz - p;
    let lifted = p + to_eye * 0.004;
    return frame.view_projection * vec4<f32>(lifted, 1.0);
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32, instance: Instance) -> VertexOut {
    var corners = array<vec2<f32>, 6>(
        vec2<f32>(0.0, -1.0), vec2<f32>(1.0, -1.0), vec2<f32>(0.0, 1.0),
        vec2<f32>(0.0, 1.0), vec2<f32>(1.0, -1.0), vec2<f32>(1.0, 1.0),
    );
    let corner = corners[index];
    let n = deform.mirror.xyz;
    let fixed = select(deform.amplitude.xyz, deform.amplitude.xyz - 2.0 * dot(deform.amplitude.xyz, n) * n, instance.normal.w > 0.5);
    let m = select(fixed, instance.normal.xyz * deform.amplitude.x, deform.amplitude.w > 0.5);
    let follow = m * instance.b.w;
    let is_marker = all(instance.a.xyz == instance.b.xyz);
    let a = lifted_clip(instance.a.xyz + follow);
    let b = lifted_clip(instance.b.xyz + follow);
    let half_px = 0.5 * frame.viewport.xy;
    let half_width = 0.5 * instance.a.w * frame.viewport.z;

    var out: VertexOut;
    out.color = instance.color;
    out.marker = select(0.0, 1.0, is_marker);
    out.half_width_px = half_width;
    if a.w <= 0.0 || b.w <= 0.0 {
        // Behind the eye: a degenerate quad draws nothing.
        out.clip = vec4<f32>(0.0, 0.0, 2.0, 1.0);
        out.local = vec2<f32>(0.0);
        return out;
    }
    let sa = a.xy / a.w * half_px;
    let sb = b.xy / b.w * half_px;
    var along = vec2<f32>(1.0, 0.0);
    if !is_marker && distance(sa, sb) > 1e-4 {
        along = normalize(sb - sa);
    }
    let across = vec2<f32>(-along.y, along.x);
    let base = select(a, b, corner.x > 0.5);
    // Lines get square caps half a width long, so polylines join without gaps.
    let end_sign = corner.x * 2.0 - 1.0;
    let offset_px = across * corner.y * half_width + along * end_sign * half_width;
    out.clip = base + vec4<f32>(offset_px / half_px * base.w, 0.0, 0.0);
    out.local = vec2<f32>(end_sign, corner.y);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let edge_px = max(in.half_width_px, 1.0);
    if in.marker > 0.5 {
        let r = length(in.local);
        let coverage = clamp((1.0 - r) * edge_px, 0.0, 1.0);
        // A dark rim keeps markers visible on light and dark surfaces.
        let rim = smoothstep(0.55, 0.7, r);
        let color = mix(in.color.rgb, vec3<f32>(0.05, 0.05, 0.08), rim);
        return vec4<f32>(color, in.color.a * coverage);
    }
    let coverage = clamp((1.0 - abs(in.local.y)) * edge_px, 0.0, 1.0);
    return vec4<f32>(in.color.rgb, in.color.a * coverage);
}
