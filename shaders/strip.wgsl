// Strip pipeline: flat strips (court lines, net tape, centre strap), anti-aliased
// analytically. Each vertex carries its strip's centre line (start and end), the offset to
// its edge and which corner it is. The vertex shader finds each end's width on screen,
// widens a strip that would cover less than frame.viewport_px.z pixels to that width (in
// its own plane, capped at 256 times) and pushes every edge a further AA_MARGIN_PX out, so
// each pixel the strip touches runs the fragment shader. The fragment shader then computes
// how much of its pixel the strip covers, across and along, from the distance to the
// strip's edges and their screen-space derivatives, and blends that share of the colour:
// a line fades smoothly at its edges instead of stepping, and stays unbroken at any angle.

struct VertexIn {
    @location(0) start_m: vec3<f32>,
    @location(1) end_m: vec3<f32>,
    @location(2) side_m: vec3<f32>,
    // x: 0 at the start, 1 at the end; y: -1 or +1 across; z, w: 1 where the start or the
    // end is a free end (faded), 0 where it joins the next strip of a chain (not faded).
    @location(3) corner: vec4<f32>,
    @location(4) colour: vec4<f32>,
};

struct VertexOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) colour: vec4<f32>,
    // Across, in units of the drawn half-width (the strip is |across| <= 1).
    @location(1) across: f32,
    // Along, in metres from the start (the strip is along_range.x <= along <= along_range.y).
    @location(2) along_m: f32,
    @location(3) along_range_m: vec2<f32>,
};

// How far beyond its drawn edge a strip is rasterized (px): room for the fade.
const AA_MARGIN_PX: f32 = 1.0;
// The most a strip is widened (times its true width).
const MAX_WIDENING: f32 = 256.0;

// The world vector `offset_m` at world point `p_m` on screen (px; zero behind the camera).
fn on_screen(p_m: vec3<f32>, offset_m: vec3<f32>) -> vec2<f32> {
    let a = frame.clip_from_world * vec4<f32>(p_m, 1.0);
    let b = frame.clip_from_world * vec4<f32>(p_m + offset_m, 1.0);
    if (a.w <= 1e-4 || b.w <= 1e-4) {
        return vec2<f32>(0.0, 0.0);
    }
    return to_pixels(b) - to_pixels(a);
}

// One end of a strip as drawn: the half-width's widening (and with the margin), the
// widening's growth beyond the end (a square cap, so a widened line still meets the line it
// ends on) and the margin there, both in metres along the strip.
struct End {
    widening: f32,
    margin_widening: f32,
    cap_m: f32,
    margin_m: f32,
};

fn end_of(p_m: vec3<f32>, side_m: vec3<f32>, dir: vec3<f32>, free_end: bool) -> End {
    var out: End;
    out.widening = 1.0;
    out.margin_widening = 1.0;
    out.cap_m = 0.0;
    out.margin_m = 0.0;
    // The strip's thickness on screen is the part of its half-width across its direction
    // there: a horizontal line seen at a grazing angle has a side vector that projects
    // mostly along the line, which says nothing of how thin it looks.
    let probe_m = max(length(side_m), 1e-3);
    let along_px = on_screen(p_m, dir * probe_m);
    let side_px = on_screen(p_m, side_m);
    let along_len_px = length(along_px);
    var half_px = length(side_px);
    if (along_len_px > 1e-4) {
        let d = along_px / along_len_px;
        half_px = abs(side_px.x * d.y - side_px.y * d.x);
    }
    if (half_px <= 1e-5) {
        return out;
    }
    let drawn_half_px = min(max(half_px, 0.5 * frame.viewport_px.z), half_px * MAX_WIDENING);
    out.widening = drawn_half_px / half_px;
    out.margin_widening = (drawn_half_px + AA_MARGIN_PX) / half_px;
    if (free_end && along_len_px > 1e-4) {
        let px_per_m = along_len_px / probe_m;
        out.cap_m = (drawn_half_px - half_px) / px_per_m;
        out.margin_m = AA_MARGIN_PX / px_per_m;
    }
    return out;
}

@vertex
fn vs_main(in: VertexIn) -> VertexOut {
    let length_m = max(length(in.end_m - in.start_m), 1e-6);
    let dir = (in.end_m - in.start_m) / length_m;
    let start = end_of(in.start_m, in.side_m, dir, in.corner.z > 0.5);
    let end = end_of(in.end_m, in.side_m, dir, in.corner.w > 0.5);

    var p_m: vec3<f32>;
    var along_m: f32;
    var this_end: End;
    if (in.corner.x < 0.5) {
        this_end = start;
        along_m = -(start.cap_m + start.margin_m);
        p_m = in.start_m + dir * along_m;
    } else {
        this_end = end;
        along_m = length_m + end.cap_m + end.margin_m;
        p_m = in.start_m + dir * along_m;
    }
    p_m += in.side_m * (in.corner.y * this_end.margin_widening);

    var out: VertexOut;
    out.clip = frame.clip_from_world * vec4<f32>(p_m, 1.0);
    out.across = in.corner.y * this_end.margin_widening / this_end.widening;
    out.along_m = along_m;
    // A joined end is not faded: its range runs on past the end.
    out.along_range_m = vec2<f32>(
        select(-1e6, -start.cap_m, in.corner.z > 0.5),
        select(1e6, length_m + end.cap_m, in.corner.w > 0.5),
    );
    // Lines are matte paint: lit like an upward surface, which is what the court gets.
    let sun = max(frame.sun_direction.z, 0.0);
    out.colour = vec4<f32>(in.colour.rgb * (0.45 + 0.6 * sun), in.colour.a);
    return out;
}

// The share of a pixel `footprint` wide centred on `x` that lies in [lo, hi] (a box filter).
fn box_coverage(x: f32, lo: f32, hi: f32, footprint: f32) -> f32 {
    let w = max(footprint, 1e-6);
    return clamp((min(hi, x + 0.5 * w) - max(lo, x - 0.5 * w)) / w, 0.0, 1.0);
}

@fragment
fn fs_main(in: VertexOut) -> @location(0) vec4<f32> {
    let across_per_px = length(vec2<f32>(dpdx(in.across), dpdy(in.across)));
    let along_per_px = length(vec2<f32>(dpdx(in.along_m), dpdy(in.along_m)));
    let coverage = box_coverage(in.across, -1.0, 1.0, across_per_px)
        * box_coverage(in.along_m, in.along_range_m.x, in.along_range_m.y, along_per_px);
    if (coverage < 1.0 / 255.0) {
        discard;
    }
    return vec4<f32>(in.colour.rgb, in.colour.a * coverage);
}
