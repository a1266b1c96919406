// Trail pipeline: a ribbon along the ball's path that always faces the camera, shaded
// across its width like a tube. It is at least frame.viewport_px.w pixels wide.

struct VertexIn {
    @location(0) centre_m: vec3<f32>,
    @location(1) half_width_m: f32,
    @location(2) tangent: vec3<f32>,
    @location(3) across: f32,
    @location(4) colour: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) across: f32,
    @location(1) colour: vec4<f32>,
};

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let to_eye = frame.camera_position_m.xyz - in.centre_m;
    var side = cross(in.tangent, to_eye);
    let side_length = length(side);
    if (side_length < 1e-6) {
        // Looking straight along the path: any direction across it will do.
        side = vec3<f32>(0.0, 0.0, 1.0);
    } else {
        side = side / side_length;
    }
    let offset = side * in.half_width_m;
    let centre = frame.clip_from_world * vec4<f32>(in.centre_m, 1.0);
    let edge = frame.clip_from_world * vec4<f32>(in.centre_m + offset, 1.0);
    var scale = 1.0;
    if (centre.w > 1e-4 && edge.w > 1e-4) {
        let half_px = length(to_pixels(edge) - to_pixels(centre));
        let wanted_half_px = 0.5 * frame.viewport_px.w;
        if (half_px < wanted_half_px) {
            scale = min(wanted_half_px / max(half_px, 1e-4), 64.0);
        }
    }
    var out: VertexOut;
    out.clip = frame.clip_from_world * vec4<f32>(in.centre_m + offset * in.across * scale, 1.0);
    out.across = in.across;
    out.colour = in.colour;
    return out;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    // A tube's cosine across its width: full colour on the axis, 75 % at the rims.
    let a = clamp(in.across, -1.0, 1.0);
    let shade = 0.75 + 0.25 * sqrt(1.0 - a * a);
    return vec4<f32>(in.colour.rgb * shade, in.colour.a);
}
