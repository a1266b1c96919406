// Sky pipeline: a full-screen triangle at the far plane (or within 1e-4 of it, see below),
// drawn after the opaque scene so
// only uncovered pixels shade it, coloured by the height of each pixel's view ray: pale at
// the horizon, blue at the zenith; below the horizon the stadium floor's colour. The
// unnormalised ray is affine across the screen, so the vertices carry it.
//
// Below the horizon the drawn ground (a square around the court) covers every pixel whose
// ray lands on it, so the sky is only needed where a ray climbs or falls too gently to land
// on it. That region is cut out of the triangle by the far clip plane: each vertex gets a
// clip depth just below 1 that rises past 1 (and is clipped) exactly where the cut's
// affine test turns negative. On a CPU rasterizer the skipped pixels' depth tests were about
// 4 ms of a 4x MSAA frame at 1280x720.

struct Sky {
    zenith: vec4<f32>,
    horizon: vec4<f32>,
    ground: vec4<f32>,
    // Centre x, centre y and half the side of the drawn ground's square (m).
    ground_square_m: vec4<f32>,
};

@group(0) @binding(1) var<uniform> sky: Sky;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) ray: vec3<f32>,
};

// The view ray through a point of the screen (NDC), far point minus near point.
fn ray_at(ndc: vec2<f32>) -> vec3<f32> {
    let far = frame.world_from_clip * vec4<f32>(ndc, 1.0, 1.0);
    let near = frame.world_from_clip * vec4<f32>(ndc, 0.0, 1.0);
    return far.xyz / far.w - near.xyz / near.w;
}

// How far below the horizontal a ray may point and still need the sky, as a bound on its
// z component over the whole screen: a ray that lands on the ground at distance d from
// below the eye falls eye.z / d per unit of horizontal length, and lands on the drawn
// square wherever d is under the eye's shortest horizontal distance to the square's edge
// (less a metre, for the rounding of the inverted matrix). With the longest horizontal ray
// of the screen (the most at a corner: the ray is affine), every ray with z below -bound
// lands on the square. It lands there in front of the near plane when the whole near plane
// is above the ground (the near rectangle is flat, so its corners say). A negative bound
// means no cut: the eye is outside the square, under the ground, or so low that the near
// plane dips below it.
fn sky_cut_bound() -> f32 {
    let eye = frame.camera_position_m.xyz;
    let centre = sky.ground_square_m.xy;
    let to_edge = sky.ground_square_m.z - 1.0 - max(abs(eye.x - centre.x), abs(eye.y - centre.y));
    if (eye.z <= 0.0 || to_edge <= 0.0) {
        return -1.0;
    }
    var longest = 0.0;
    for (var i = 0u; i < 4u; i = i + 1u) {
        let corner = vec2<f32>(f32(i & 1u) * 2.0 - 1.0, f32(i & 2u) - 1.0);
        let near = frame.world_from_clip * vec4<f32>(corner, 0.0, 1.0);
        if (near.z / near.w <= 0.0) {
            return -1.0;
        }
        longest = max(longest, length(ray_at(corner).xy));
    }
    return eye.z * longest / to_edge;
}

@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> VertexOut {
    // Three vertices covering the screen: (-1,-1), (3,-1), (-1,3).
    let x = f32((index << 1u) & 2u) * 2.0 - 1.0;
    let y = f32(index & 2u) * 2.0 - 1.0;
    var out: VertexOut;
    out.ray = ray_at(vec2<f32>(x, y));
    var depth = 1.0;
    let bound = sky_cut_bound();
    if (bound >= 0.0) {
        // The test is ray.z + bound >= 0, scaled so that it moves the depth at most 1e-4
        // below the far plane over the screen: still behind what the sky must not cover
        // (anything but the apron's far corners lies well in front of 1 - 1e-4 at the
        // cameras' nearest near plane, 0.05 m, and the sky there is the apron's colour).
        var largest = 0.0;
        for (var i = 0u; i < 4u; i = i + 1u) {
            let corner = vec2<f32>(f32(i & 1u) * 2.0 - 1.0, f32(i & 2u) - 1.0);
            largest = max(largest, abs(ray_at(corner).z + bound));
        }
        if (largest > 0.0) {
            depth = 1.0 - 1e-4 * (out.ray.z + bound) / largest;
        }
    }
    out.clip = vec4<f32>(x, y, depth, 1.0);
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
