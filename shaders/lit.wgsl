// Lit pipeline: opaque geometry with vertex colours (court, surround, posts, sticks,
// stands), lit in linear space by a sun plus a sky ambient term. The light is computed per
// vertex: every lit mesh has one normal per face (quads and boxes), so that is the
// per-pixel result, and the fragment shader, which a CPU rasterizer runs for every sample
// of most of the screen, only passes the colour on. (A mesh with smooth normals would come
// out Gouraud-shaded.)

struct VertexIn {
    @location(0) position_m: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) colour: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
};

// Ambient 0.45 plus 0.6 of the sun's cosine: an upward-facing surface under the default
// sun (60 degrees high) comes out at its base colour.
fn lighting(normal: vec3<f32>) -> f32 {
    let n = normalize(normal);
    let sun = max(dot(n, frame.sun_direction.xyz), 0.0);
    let sky = 0.5 + 0.5 * n.z;
    return 0.3 + 0.15 * sky + 0.6 * sun;
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    var out: VertexOut;
    out.clip = frame.clip_from_world * vec4<f32>(in.position_m, 1.0);
    out.colour = vec4<f32>(in.colour.rgb * lighting(in.normal), in.colour.a);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return in.colour;
}
