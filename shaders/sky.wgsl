// Sky pipeline: a full-screen triangle at the far plane (depth 1), drawn after the opaque
// scene so only uncovered pixels shade it, coloured by the height of each pixel's view
// ray: pale at the horizon, blue at the zenith; below the horizon the stadium floor's colour.
// The unnormalised ray is linear across the screen, so the vertices carry it.

struct Sky {
    zenith: vec4<f32>,
    horizon: vec4<f32>,
    ground: vec4<f32>,
};

@group(0) @binding(1) var<uniform> sky: Sky;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) ray: vec3<f32>,
};

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    // Three vertices covering the screen: (-1,-1), (3,-1), (-1,3).
    let x = f32((index << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(index & 2u) * 2.0 - 1.0;
    var out: VertexOut;
    out.clip = vec4<f32>(x, y, 1.0, 1.0);
    let far = frame.world_from_clip * vec4<f32>(x, y, 1.0, 1.0);
    let near = frame.world_from_clip * vec4<f32>(x, y, 0.0, 1.0);
    out.ray = far.xyz / far.w - near.xyz / near.w;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let ray = normalize(in.ray);
    let up = ray.z;
    if (up < 0.0) {
        return vec4<f32>(sky.ground.rgb, 1.0);
    }
    let t = pow(clamp(up, 0.0, 1.0), 0.45);
    return vec4<f32>(mix(sky.horizon.rgb, sky.zenith.rgb, t), 1.0);
}
