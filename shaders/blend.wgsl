// Blend pipeline: alpha-blended geometry drawn after everything opaque, with depth test and
// no depth writes: the net's mesh (cords drawn procedurally), ball shadows and bounce marks
// (filled ellipses with a soft rim, antialiased by the pixel footprint).

struct VertexIn {
    @location(0) position_m: vec3<f32>,
    @location(1) pattern: f32,
    @location(2) uv: vec2<f32>,
    @location(3) colour: vec4<f32>,
    @location(4) offset_m: vec2<f32>,
};

// A bounce mark is at least this many pixels from its centre to a corner on screen (about
// 8 px across): at a full-court zoom its true-size footprint is 3–4 px, a gap in the trail.
const MIN_MARK_HALF_PX: f32 = 7.0;

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) uv: vec2<f32>,
    @location(1) colour: vec4<f32>,
    @location(2) @interpolate(flat) pattern: f32,
};

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    var out: VertexOut;
    var world = in.position_m;
    if (in.pattern > 2.5) {
        // A mark: position is its centre, offset_m the way to this corner on the ground.
        let offset = vec3<f32>(in.offset_m, 0.0);
        let centre = frame.clip_from_world * vec4<f32>(in.position_m, 1.0);
        let corner = frame.clip_from_world * vec4<f32>(in.position_m + offset, 1.0);
        var scale = 1.0;
        if (centre.w > 1e-4 && corner.w > 1e-4) {
            let half_px = length(to_pixels(corner) - to_pixels(centre));
            if (half_px < MIN_MARK_HALF_PX) {
                scale = min(MIN_MARK_HALF_PX / max(half_px, 1e-4), 64.0);
            }
        }
        world = in.position_m + offset * scale;
    }
    out.clip = frame.clip_from_world * vec4<f32>(world, 1.0);
    out.uv = in.uv;
    out.colour = in.colour;
    out.pattern = in.pattern;
    return out;
}

// Net: square meshes of 4.5 cm with 3 mm cords (uv in metres). Where a cell is smaller than
// about two pixels the pattern fades to its mean coverage, so distant net is an even
// see-through grey instead of moire.
const NET_CELL_M: f32 = 0.045;
const NET_CORD_HALF_M: f32 = 0.0015;
const NET_HOLE_ALPHA: f32 = 0.10;
const NET_CORD_ALPHA: f32 = 0.9;

fn net_alpha(uv: vec2<f32>) -> f32 {
    let pixel_m = max(fwidth(uv), vec2<f32>(1e-6));
    let to_cord = abs(fract(uv / NET_CELL_M + 0.5) - 0.5) * NET_CELL_M;
    let sharp = clamp((NET_CORD_HALF_M - to_cord) / pixel_m + 0.5, vec2<f32>(0.0), vec2<f32>(1.0));
    let mean = 2.0 * NET_CORD_HALF_M / NET_CELL_M;
    let fade = clamp(pixel_m / NET_CELL_M * 2.0 - 0.5, vec2<f32>(0.0), vec2<f32>(1.0));
    let cover = mix(sharp, vec2<f32>(mean), fade);
    let both = 1.0 - (1.0 - cover.x) * (1.0 - cover.y);
    return mix(NET_HOLE_ALPHA, NET_CORD_ALPHA, both);
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    var alpha = in.colour.a;
    if (in.pattern > 1.5) {
        let r = length(in.uv);
        let rim = max(fwidth(r), 1e-4);
        alpha = alpha * (1.0 - smoothstep(1.0 - rim, 1.0, r));
        if (alpha <= 0.0) {
            discard;
        }
    } else if (in.pattern > 0.5) {
        alpha = net_alpha(in.uv);
    }
    return vec4<f32>(in.colour.rgb, alpha);
}
