// Strip pipeline: thin flat strips (court lines, net tape, centre strap) given by a centre
// line and a half-width offset per vertex. The vertex shader widens a strip in its own plane
// until it covers at least frame.viewport_px.z pixels on screen, so a 5 cm line far away or
// at a grazing angle stays a continuous line instead of breaking up under MSAA; near the
// camera strips keep their true width. The widening is capped at 64 times.

struct VertexIn {
    @location(0) centre_m: vec3<f32>,
    @location(1) side_m: vec3<f32>,
    @location(2) colour: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
};

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let centre = frame.clip_from_world * vec4<f32>(in.centre_m, 1.0);
    let edge = frame.clip_from_world * vec4<f32>(in.centre_m + in.side_m, 1.0);
    var scale = 1.0;
    if (centre.w > 1e-4 && edge.w > 1e-4) {
        let half_px = length(to_pixels(edge) - to_pixels(centre));
        let wanted_half_px = 0.5 * frame.viewport_px.z;
        if (half_px < wanted_half_px) {
            scale = min(wanted_half_px / max(half_px, 1e-4), 64.0);
        }
    }
    var out: VertexOut;
    out.clip = frame.clip_from_world * vec4<f32>(in.centre_m + in.side_m * scale, 1.0);
    // Lines are matte paint: lit like an upward surface, which is what the court gets.
    let sun = max(frame.sun_direction.z, 0.0);
    out.colour = vec4<f32>(in.colour.rgb * (0.45 + 0.6 * sun), in.colour.a);
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    return in.colour;
}
