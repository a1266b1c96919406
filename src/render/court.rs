//! The court: surface, surround and apron as lit ground quads coloured by surface, and
//! every line as a thin strip at its ITF width (`physics::court` holds the dimensions).
//!
//! Lines sit 3 mm above the surface so depth testing keeps them on top. A 5 cm line far
//! down the court at a grazing angle covers well under a pixel, and MSAA alone would let it
//! break into dashes; the strip shader therefore widens every strip to at least
//! [`super::renderer::MIN_STRIP_WIDTH_PX`] on screen, in its own plane, and blends each
//! pixel by the share of it the strip covers (analytic anti-aliasing), so lines stay
//! continuous and smooth-edged at any distance and angle while near lines keep their true
//! width.

use glam::{Vec2, Vec3};

use crate::physics::court as itf;

use super::gpu_types::{LitVertex, StripVertex};
use super::mesh::Mesh;
use super::palette::{self, linear_rgba};
use super::scene::SurfaceLook;

/// Height of the lines above the court surface (m).
pub const LINE_LIFT_M: f32 = 0.003;

/// Run-off beside the doubles sidelines (m; ITF recommends 3.66 m).
pub const SIDE_RUNOFF_M: f32 = 3.66;
/// Run-off behind each baseline (m; ITF recommends 6.40 m).
pub const BACK_RUNOFF_M: f32 = 6.40;
/// How far the venue's floor runs beyond the run-off on every side, in the surround's colour
/// a shade darker (m): past where serves land or bounce a second time.
pub const BEYOND_RUNOFF_M: f32 = 12.0;
/// The shade of that floor against the surround.
const BEYOND_SHADE: f32 = 0.88;
/// Half the size of the stadium floor around the surround (m).
pub const APRON_HALF_EXTENT_M: f32 = 80.0;

/// The centre of the stadium floor (m): the middle of the court.
pub const APRON_CENTRE_M: Vec2 = Vec2::new(0.0, itf::FAR_BASELINE_Y_M as f32 * 0.5);

/// The ground: apron, surround and the court inside the doubles lines, with per-vertex
/// colours for the grass wear.
pub fn ground_mesh(look: SurfaceLook) -> Mesh<LitVertex> {
    let half_doubles = itf::DOUBLES_HALF_WIDTH_M as f32;
    let far = itf::FAR_BASELINE_Y_M as f32;
    let surround_min = Vec2::new(-half_doubles - SIDE_RUNOFF_M, -BACK_RUNOFF_M);
    let surround_max = Vec2::new(half_doubles + SIDE_RUNOFF_M, far + BACK_RUNOFF_M);
    let mut mesh = Mesh::default();

    // Surround and court on one grid whose breaks include the doubles lines' outer edges,
    // so each cell is wholly inside or outside the court. Only grass varies across the
    // ground (stripes, wear), so only grass needs a fine grid; hard and clay courts are a
    // few large quads (each small triangle costs a CPU rasterizer set-up time, several
    // milliseconds a frame over thousands of cells with 4× MSAA).
    let (step_x_m, step_y_m) = match look {
        SurfaceLook::Grass => (0.75, 0.5),
        SurfaceLook::Hard | SurfaceLook::Clay => (f32::INFINITY, f32::INFINITY),
    };
    let xs = breaks(
        surround_min.x,
        surround_max.x,
        &[-half_doubles, half_doubles],
        step_x_m,
    );
    let ys = breaks(surround_min.y, surround_max.y, &[0.0, far], step_y_m);

    // Around the run-off, the floor beyond it in the surround's colour a shade darker, so a
    // path that lands or bounces a second time past the run-off is still over the venue's
    // floor (the top view frames such paths); then the apron out to the horizon. Each is a
    // ring of strips split wherever the grid inside meets it, so that every edge is shared
    // whole: no T-junction leaves a sub-pixel crack for the clear colour to show through (the
    // sky is not drawn under the ground), and no two pieces overlap to z-fight at a distance.
    let far_off = APRON_CENTRE_M + Vec2::splat(APRON_HALF_EXTENT_M);
    let beyond = palette::scaled(ground_colour(look, far_off, false, 0), BEYOND_SHADE);
    let (xs_out, ys_out) = push_ring(
        &mut mesh,
        &xs,
        &ys,
        surround_min - Vec2::splat(BEYOND_RUNOFF_M),
        surround_max + Vec2::splat(BEYOND_RUNOFF_M),
        beyond,
    );
    let apron = linear_rgba(palette::APRON_SRGB, 1.0);
    push_ring(
        &mut mesh,
        &xs_out,
        &ys_out,
        APRON_CENTRE_M - Vec2::splat(APRON_HALF_EXTENT_M),
        APRON_CENTRE_M + Vec2::splat(APRON_HALF_EXTENT_M),
        apron,
    );

    for (j, y_pair) in ys.windows(2).enumerate() {
        for x_pair in xs.windows(2) {
            let centre = Vec2::new(0.5 * (x_pair[0] + x_pair[1]), 0.5 * (y_pair[0] + y_pair[1]));
            let inside = centre.x.abs() <= half_doubles && (0.0..=far).contains(&centre.y);
            let v = |x: f32, y: f32| LitVertex {
                position_m: [x, y, 0.0],
                normal: [0.0, 0.0, 1.0],
                colour: ground_colour(look, Vec2::new(x, y), inside, j),
            };
            mesh.push_quad(
                v(x_pair[0], y_pair[0]),
                v(x_pair[1], y_pair[0]),
                v(x_pair[1], y_pair[1]),
                v(x_pair[0], y_pair[1]),
            );
        }
    }
    mesh
}

/// Backdrop wall height (m).
const BACKDROP_HEIGHT_M: f32 = 1.6;
/// Depth of each end stand, along the court (m).
const STAND_DEPTH_M: f32 = 15.0;
/// Rows of seats each stand is drawn with, alternately lighter and darker.
const STAND_TIERS: usize = 18;
/// Rake of the stands (degrees above horizontal).
const STAND_RAKE_DEG: f32 = 32.0;
/// Half the width of the backdrop and stands (m).
pub const STAND_HALF_WIDTH_M: f32 = 30.0;
/// Gap kept between the farthest (or nearest) point of a path and the backdrop (m).
const STAND_CLEARANCE_M: f32 = 1.5;

/// Where the two ends' backdrops stand (y of the near and the far one, m): at the back of
/// the run-off, or pushed back past the serves' paths (`path_y_range_m`, their least and
/// greatest y), so a ball that bounces a second time beyond the run-off stays in sight.
pub fn stands_y_m(path_y_range_m: Option<(f32, f32)>) -> [f32; 2] {
    let far = itf::FAR_BASELINE_Y_M as f32;
    let (path_min, path_max) = path_y_range_m.unwrap_or((0.0, far));
    [
        (-BACK_RUNOFF_M).min(path_min - STAND_CLEARANCE_M),
        (far + BACK_RUNOFF_M).max(path_max + STAND_CLEARANCE_M),
    ]
}

/// A backdrop wall and a raked stand behind each end's run-off, as TV shows them behind the
/// far baseline, at the y of [`stands_y_m`]. The sides have their own ([`side_stand_mesh`]):
/// the renderer leaves these out for a camera that is outside their width (it would look
/// into their open ends).
pub fn stands_mesh(look: SurfaceLook, stands_y_m: [f32; 2]) -> Mesh<LitVertex> {
    let [near_y, far_y] = stands_y_m;
    let mut mesh = Mesh::default();
    let w = STAND_HALF_WIDTH_M;
    for (y0, away) in [(near_y, -1.0f32), (far_y, 1.0f32)] {
        // Along the wall: x; away from the court: y.
        push_stand(
            &mut mesh,
            look,
            |along, out, z| Vec3::new(along * w, y0 + away * out, z),
            Vec3::new(0.0, away, 0.0),
        );
    }
    mesh
}

/// How far the side stands stand from the middle of the court (m): at the edge of the floor
/// beyond the side run-off.
pub const SIDE_STAND_X_M: f32 = itf::DOUBLES_HALF_WIDTH_M as f32 + SIDE_RUNOFF_M + BEYOND_RUNOFF_M;

/// How far a side stand runs on past each end's backdrop (m).
const SIDE_STAND_OVERHANG_M: f32 = 40.0;

/// The wall and raked stand along one side of the court (`side` −1: x < 0, +1: x > 0), from
/// the near end's backdrop to the far one's ([`stands_y_m`]): what a camera looking across
/// the court (the side view) sees behind it. The renderer draws it only for a camera on the
/// court's side of it.
pub fn side_stand_mesh(look: SurfaceLook, stands_y_m: [f32; 2], side: f32) -> Mesh<LitVertex> {
    let [near_y, far_y] = stands_y_m;
    let (mid, half) = (0.5 * (near_y + far_y), 0.5 * (far_y - near_y));
    // Past both ends' stands, so no gap shows at its ends from across the court.
    let half = half + SIDE_STAND_OVERHANG_M;
    let mut mesh = Mesh::default();
    push_stand(
        &mut mesh,
        look,
        |along, out, z| Vec3::new(side * (SIDE_STAND_X_M + out), mid + along * half, z),
        Vec3::new(side, 0.0, 0.0),
    );
    mesh
}

/// A wall and the stand rising away from its top, in tiers of seats; `at(along, out, z)`
/// places a point `along` the wall (−1 to 1), `out` metres away from the court behind it,
/// `z` up; `away` is the unit direction away from the court.
fn push_stand(
    mesh: &mut Mesh<LitVertex>,
    look: SurfaceLook,
    at: impl Fn(f32, f32, f32) -> Vec3,
    away: Vec3,
) {
    let backdrop = linear_rgba(
        match look {
            SurfaceLook::Hard => palette::BACKDROP_HARD_SRGB,
            SurfaceLook::Clay | SurfaceLook::Grass => palette::BACKDROP_GREEN_SRGB,
        },
        1.0,
    );
    let stand_low = linear_rgba(palette::STAND_LOW_SRGB, 1.0);
    let stand_high = linear_rgba(palette::STAND_HIGH_SRGB, 1.0);
    let rake = STAND_RAKE_DEG.to_radians();
    let v = |p: Vec3, normal: Vec3, colour: [f32; 4]| LitVertex {
        position_m: p.to_array(),
        normal: normal.to_array(),
        colour,
    };
    let wall_normal = -away;
    let h = BACKDROP_HEIGHT_M;
    let mut quad = |a, b, c, d| mesh.push_quad(a, b, c, d);
    quad(
        v(at(-1.0, 0.0, 0.0), wall_normal, backdrop),
        v(at(1.0, 0.0, 0.0), wall_normal, backdrop),
        v(at(1.0, 0.0, h), wall_normal, backdrop),
        v(at(-1.0, 0.0, h), wall_normal, backdrop),
    );
    let stand_normal = (-away * rake.sin() + Vec3::Z * rake.cos()).normalize();
    for tier in 0..STAND_TIERS {
        let f0 = tier as f32 / STAND_TIERS as f32;
        let f1 = (tier + 1) as f32 / STAND_TIERS as f32;
        let shade = if tier % 2 == 0 { 1.0 } else { 0.88 };
        let colour = palette::scaled(palette::mix(stand_low, stand_high, f0), shade);
        let (out_a, z_a) = (STAND_DEPTH_M * f0, h + STAND_DEPTH_M * f0 * rake.tan());
        let (out_b, z_b) = (STAND_DEPTH_M * f1, h + STAND_DEPTH_M * f1 * rake.tan());
        quad(
            v(at(-1.0, out_a, z_a), stand_normal, colour),
            v(at(1.0, out_a, z_a), stand_normal, colour),
            v(at(1.0, out_b, z_b), stand_normal, colour),
            v(at(-1.0, out_b, z_b), stand_normal, colour),
        );
    }
}

/// A ring of ground strips from the rectangle whose grid lines are `xs` and `ys` (first and
/// last: its edges) out to `lo`..`hi`, split at those grid lines; returns the grid lines of
/// the ring's outer edge, for the next ring.
fn push_ring(
    mesh: &mut Mesh<LitVertex>,
    xs: &[f32],
    ys: &[f32],
    lo: Vec2,
    hi: Vec2,
    colour: [f32; 4],
) -> (Vec<f32>, Vec<f32>) {
    let (Some(&x_min), Some(&x_max), Some(&y_min), Some(&y_max)) =
        (xs.first(), xs.last(), ys.first(), ys.last())
    else {
        return (xs.to_vec(), ys.to_vec());
    };
    let across: Vec<f32> = std::iter::once(lo.x)
        .chain(xs.iter().copied())
        .chain(std::iter::once(hi.x))
        .collect();
    for x in across.windows(2) {
        mesh.push_ground_rect([x[0], lo.y], [x[1], y_min], 0.0, colour);
        mesh.push_ground_rect([x[0], y_max], [x[1], hi.y], 0.0, colour);
    }
    for y in ys.windows(2) {
        mesh.push_ground_rect([lo.x, y[0]], [x_min, y[1]], 0.0, colour);
        mesh.push_ground_rect([x_max, y[0]], [hi.x, y[1]], 0.0, colour);
    }
    let down: Vec<f32> = std::iter::once(lo.y)
        .chain(ys.iter().copied())
        .chain(std::iter::once(hi.y))
        .collect();
    (across, down)
}

/// Sorted grid coordinates from `lo` to `hi` at most `step` apart, including `must`.
fn breaks(lo: f32, hi: f32, must: &[f32], step: f32) -> Vec<f32> {
    let n = (((hi - lo) / step).ceil() as usize).max(1);
    let mut out: Vec<f32> = (0..=n)
        .map(|i| lo + (hi - lo) * i as f32 / n as f32)
        .collect();
    out.extend(must.iter().copied().filter(|m| *m > lo && *m < hi));
    out.sort_by(f32::total_cmp);
    out.dedup_by(|a, b| (*a - *b).abs() < 1e-3);
    out
}

/// The ground colour at a vertex: `inside` the doubles court or not, `row` of the grid (for
/// the grass's mowing stripes).
fn ground_colour(look: SurfaceLook, p: Vec2, inside: bool, row: usize) -> [f32; 4] {
    match look {
        SurfaceLook::Hard => linear_rgba(
            if inside {
                palette::HARD_INSIDE_SRGB
            } else {
                palette::HARD_SURROUND_SRGB
            },
            1.0,
        ),
        SurfaceLook::Clay => linear_rgba(
            if inside {
                palette::CLAY_INSIDE_SRGB
            } else {
                palette::CLAY_SURROUND_SRGB
            },
            1.0,
        ),
        SurfaceLook::Grass => {
            // Mowing stripes about 2 m wide across the court, ±5 % brightness.
            let stripe = if (row / 2).is_multiple_of(2) {
                1.05
            } else {
                0.95
            };
            let grass = palette::scaled(linear_rgba(palette::GRASS_SRGB, 1.0), stripe);
            // Worn where the players stand: around the centre, just behind each baseline.
            let far = itf::FAR_BASELINE_Y_M as f32;
            let wear_at = |y_centre: f32| {
                let dy = (p.y - y_centre) / 1.8;
                let dx = p.x / 3.0;
                (-(dx * dx + dy * dy)).exp()
            };
            let wear = wear_at(-0.8).max(wear_at(far + 0.8));
            palette::mix(
                grass,
                linear_rgba(palette::GRASS_WORN_SRGB, 1.0),
                0.9 * wear,
            )
        }
    }
}

/// Every court line (ITF: dimensions to the outer edges; baselines 10 cm, other lines and
/// the centre mark 5 cm), as strips.
pub fn lines_mesh() -> Mesh<StripVertex> {
    let half_doubles = itf::DOUBLES_HALF_WIDTH_M as f32;
    let half_singles = itf::SINGLES_HALF_WIDTH_M as f32;
    let far = itf::FAR_BASELINE_Y_M as f32;
    let near_service = itf::NEAR_SERVICE_LINE_Y_M as f32;
    let far_service = itf::FAR_SERVICE_LINE_Y_M as f32;
    let line = itf::LINE_WIDTH_M as f32;
    let base = itf::BASELINE_WIDTH_M as f32;
    let centre_line = itf::CENTRE_SERVICE_LINE_WIDTH_M as f32;
    let mark = itf::CENTRE_MARK_LENGTH_M as f32;
    let mut mesh = Mesh::default();
    let colour = linear_rgba(palette::LINE_WHITE_SRGB, 1.0);
    let mut add = |a: Vec2, b: Vec2, width: f32| push_ground_strip(&mut mesh, a, b, width, colour);

    // Baselines: outer edges on y = 0 and y = 23.77; they span the doubles width.
    add(
        Vec2::new(-half_doubles, base * 0.5),
        Vec2::new(half_doubles, base * 0.5),
        base,
    );
    add(
        Vec2::new(-half_doubles, far - base * 0.5),
        Vec2::new(half_doubles, far - base * 0.5),
        base,
    );
    // Sidelines, doubles and singles, outer edges at their half widths.
    for (half, w) in [(half_doubles, line), (half_singles, line)] {
        for sign in [-1.0f32, 1.0] {
            let x = sign * (half - w * 0.5);
            add(Vec2::new(x, 0.0), Vec2::new(x, far), w);
        }
    }
    // Service lines: outer edge (away from the net) at 5.485 and 18.285, singles width.
    add(
        Vec2::new(-half_singles, near_service + line * 0.5),
        Vec2::new(half_singles, near_service + line * 0.5),
        line,
    );
    add(
        Vec2::new(-half_singles, far_service - line * 0.5),
        Vec2::new(half_singles, far_service - line * 0.5),
        line,
    );
    // Centre service line, from service line to service line.
    add(
        Vec2::new(0.0, near_service),
        Vec2::new(0.0, far_service),
        centre_line,
    );
    // Centre marks: 10 cm into the court from the inner edge of each baseline.
    add(
        Vec2::new(0.0, base),
        Vec2::new(0.0, base + mark),
        centre_line,
    );
    add(
        Vec2::new(0.0, far - base - mark),
        Vec2::new(0.0, far - base),
        centre_line,
    );
    mesh
}

/// The longest piece a court line is drawn in (m). The shader widens a far line by a factor
/// that changes along it; within one quad the across coordinate is interpolated over a
/// trapezoid and would wander off the line's centre (dim, dashed lines at grazing angles), so
/// lines are chains of short pieces, each close to a rectangle.
const LINE_PIECE_M: f32 = 1.0;

/// A straight strip on the court from `a` to `b` (its centre line) of `width_m`: a chain of
/// pieces whose two outer ends are free.
fn push_ground_strip(
    mesh: &mut Mesh<StripVertex>,
    a: Vec2,
    b: Vec2,
    width_m: f32,
    colour: [f32; 4],
) {
    let along = (b - a).normalize_or_zero();
    let side = Vec3::new(-along.y, along.x, 0.0) * (width_m * 0.5);
    let pieces = (((b - a).length() / LINE_PIECE_M).ceil() as usize).max(1);
    let at = |i: usize| a.lerp(b, i as f32 / pieces as f32).extend(LINE_LIFT_M);
    for i in 0..pieces {
        let [p, q, r, t] =
            StripVertex::quad(at(i), at(i + 1), side, [i == 0, i + 1 == pieces], colour);
        mesh.push_quad(p, q, r, t);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lines_cover_their_itf_extent() {
        // The outermost line geometry must reach exactly the doubles width and the baselines.
        let mesh = lines_mesh();
        let mut max_x: f32 = 0.0;
        let mut max_y: f32 = 0.0;
        let mut min_y: f32 = 1.0;
        for v in &mesh.vertices {
            let p = v.position_m();
            max_x = max_x.max(p.x.abs());
            max_y = max_y.max(p.y);
            min_y = min_y.min(p.y);
        }
        assert!((max_x - 5.485).abs() < 1e-4, "{max_x}");
        assert!((max_y - 23.77).abs() < 1e-4, "{max_y}");
        assert!(min_y.abs() < 1e-4, "{min_y}");
    }

    #[test]
    fn grid_breaks_fall_on_the_doubles_lines() {
        let xs = breaks(-9.145, 9.145, &[-5.485, 5.485], 0.75);
        assert!(xs.iter().any(|x| (x - 5.485).abs() < 1e-5));
        assert!(xs.windows(2).all(|w| w[1] > w[0]));
    }
}
