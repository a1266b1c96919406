// Ball pipeline: instanced unit spheres placed by world_from_ball (translation, the spin's
// rotation, the drawn radius), optic yellow felt with a white seam drawn from the ball's own
// coordinates, lit by the sun with a soft sheen. A ball that would be smaller than
// MIN_BALL_RADIUS_PX on screen is grown about its centre to that size, so a far ball stays a
// visible ball and is not hidden by the end of its own trail.

struct VertexIn {
    @location(0) position: vec3<f32>,
    @location(1) world_from_ball_0: vec4<f32>,
    @location(2) world_from_ball_1: vec4<f32>,
    @location(3) world_from_ball_2: vec4<f32>,
    @location(4) world_from_ball_3: vec4<f32>,
    @location(5) felt_colour: vec4<f32>,
    @location(6) seam_colour: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) ball_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
    @location(2) world_position_m: vec3<f32>,
    @location(3) felt_colour: vec4<f32>,
    @location(4) seam_colour: vec4<f32>,
};

const MIN_BALL_RADIUS_PX: f32 = 3.0;

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let world_from_ball = mat4x4<f32>(
        in.world_from_ball_0,
        in.world_from_ball_1,
        in.world_from_ball_2,
        in.world_from_ball_3,
    );
    let centre_m = in.world_from_ball_3.xyz;
    let radius_m = length(in.world_from_ball_0.xyz);
    let to_eye = frame.camera_position_m.xyz - centre_m;
    var side = cross(vec3<f32>(0.0, 0.0, 1.0), to_eye);
    if (length(side) < 1e-6) {
        side = vec3<f32>(1.0, 0.0, 0.0);
    }
    side = normalize(side);
    let centre_clip = frame.clip_from_world * vec4<f32>(centre_m, 1.0);
    let edge_clip = frame.clip_from_world * vec4<f32>(centre_m + side * radius_m, 1.0);
    var grow = 1.0;
    if (centre_clip.w > 1e-4 && edge_clip.w > 1e-4) {
        let radius_px = length(to_pixels(edge_clip) - to_pixels(centre_clip));
        if (radius_px < MIN_BALL_RADIUS_PX) {
            grow = min(MIN_BALL_RADIUS_PX / max(radius_px, 1e-4), 16.0);
        }
    }
    let placed = world_from_ball * vec4<f32>(in.position, 1.0);
    let world = vec4<f32>(centre_m + (placed.xyz - centre_m) * grow, 1.0);
    var out: VertexOut;
    out.clip = frame.clip_from_world * world;
    out.ball_position = in.position;
    // Uniform scale: the rotation part carries normals.
    out.world_normal = (world_from_ball * vec4<f32>(in.position, 0.0)).xyz;
    out.world_position_m = world.xyz;
    out.felt_colour = in.felt_colour;
    out.seam_colour = in.seam_colour;
    return out;
}

const PI: f32 = 3.14159265;
// The seam as the classic two-lobed curve on the unit sphere:
// (a cos t + b cos 3t, a sin t - b sin 3t, 2 sqrt(ab) sin 2t) with a + b = 1.
const SEAM_A: f32 = 0.75;
const SEAM_B: f32 = 0.25;
const SEAM_SAMPLES: i32 = 128;
// Half the seam's width as an angle on the ball (rad); the real seam is about 4 mm of a
// 33.5 mm radius, drawn a little wider so it survives the distance.
const SEAM_HALF_WIDTH_RAD: f32 = 0.085;

// The cosine of the angle from `p` (a unit vector) to the nearest of SEAM_SAMPLES points
// evenly spaced in t along the seam. The points are stepped by rotating (cos t, sin t) and
// (cos 3t, sin 3t) through a fixed angle each sample, so the loop costs a few
// multiply-adds per point instead of six sines and cosines (on a CPU rasterizer, which runs
// this for every sample of every ball pixel, the trigonometry cost about 4 ms a frame).
fn nearest_seam_cos(p: vec3<f32>) -> f32 {
    let c = 2.0 * sqrt(SEAM_A * SEAM_B);
    let step_rad = 2.0 * PI / f32(SEAM_SAMPLES);
    let turn1 = vec2<f32>(cos(step_rad), sin(step_rad));
    let turn3 = vec2<f32>(cos(3.0 * step_rad), sin(3.0 * step_rad));
    // (cos t, sin t) and (cos 3t, sin 3t), starting at t = 0.
    var e1 = vec2<f32>(1.0, 0.0);
    var e3 = vec2<f32>(1.0, 0.0);
    var best = -1.0;
    for (var i = 0; i < SEAM_SAMPLES; i = i + 1) {
        let seam = vec3<f32>(
            SEAM_A * e1.x + SEAM_B * e3.x,
            SEAM_A * e1.y - SEAM_B * e3.y,
            c * 2.0 * e1.x * e1.y,
        );
        best = max(best, dot(p, seam));
        e1 = vec2<f32>(e1.x * turn1.x - e1.y * turn1.y, e1.y * turn1.x + e1.x * turn1.y);
        e3 = vec2<f32>(e3.x * turn3.x - e3.y * turn3.y, e3.y * turn3.x + e3.x * turn3.y);
    }
    return best;
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let p = normalize(in.ball_position);
    let best = nearest_seam_cos(p);
    let angle = acos(clamp(best, -1.0, 1.0));
    let seam = 1.0 - smoothstep(SEAM_HALF_WIDTH_RAD * 0.7, SEAM_HALF_WIDTH_RAD, angle);
    let base = mix(in.felt_colour.rgb, in.seam_colour.rgb, seam);

    let n = normalize(in.world_normal);
    let sun = frame.sun_direction.xyz;
    let diffuse = max(dot(n, sun), 0.0);
    let to_eye = normalize(frame.camera_position_m.xyz - in.world_position_m);
    let half_vector = normalize(sun + to_eye);
    // Felt is rough: a broad, weak highlight.
    let sheen = 0.12 * pow(max(dot(n, half_vector), 0.0), 8.0);
    let ambient = 0.35 + 0.15 * n.z;
    return vec4<f32>(base * (ambient + 0.7 * diffuse) + vec3<f32>(sheen), 1.0);
}
