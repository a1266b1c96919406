//! Trails: each serve's path as a camera-facing ribbon (shaded in the shader like a tube)
//! in the serve's own colour, brighter where the ball is faster. While a replay runs (a scene
//! with a time) the part still to come is drawn too, faint: a thinner ribbon in the colour
//! dimmed toward grey, so the whole path shows from the first frame, after a Restart or an
//! aim, and the flown part stands out bright.
//!
//! The ribbon follows the ball's true centre. Near the court it narrows to the gap between
//! the ball and the court, so it never cuts into the court, and runs on thin into and out of
//! each bounce (the path is unbroken and the bounce mark under it stays visible); it stops at
//! the surface of the (enlarged) ball.

use glam::Vec3;

use crate::physics::Sample;

use super::gpu_types::TrailVertex;
use super::mesh::Mesh;
use super::palette::{linear_rgba, scaled};
use super::scene::Scene;

/// Half the trail's width (m): a 6 cm tube, thinner than the drawn ball.
pub const TRAIL_HALF_WIDTH_M: f32 = 0.03;
/// The narrowest the ribbon gets at a bounce (m); the shader keeps it at least two pixels
/// wide on screen.
const MIN_HALF_WIDTH_M: f32 = 0.003;
/// Half the width of the path still to come (m): thinner than the flown part.
pub const FUTURE_HALF_WIDTH_M: f32 = 0.012;
/// How much of the serve's colour the path still to come keeps (the rest grey).
pub const FUTURE_COLOUR_SHARE: f32 = 0.45;
/// The grey the path still to come is mixed with (linear).
const FUTURE_GREY: f32 = 0.18;

/// Minimum spacing of the path points kept (m): a smooth curve at broadcast distance with a
/// fifth of the triangles of one point per 1 ms step.
const MIN_SPACING_M: f32 = 0.12;

/// The trails of a scene: up to its time bright, the rest faint.
pub fn trails_mesh(scene: &Scene<'_>) -> Mesh<TrailVertex> {
    let mut mesh = Mesh::default();
    for serve in &scene.serves {
        let trajectory = serve.trajectory;
        let end_t = scene.time_s.unwrap_or(f64::INFINITY);
        let mut samples: Vec<Sample> = trajectory
            .samples
            .iter()
            .copied()
            .filter(|s| s.t_s <= end_t)
            .collect();
        let now = scene.time_s.and_then(|t| trajectory.state_at(t));
        if let Some(state) = now {
            samples.push(state);
        }
        let max_speed = trajectory
            .samples
            .iter()
            .map(|s| s.velocity_mps.length())
            .fold(1e-6, f64::max) as f32;
        let colour = linear_rgba(serve.colour_srgb, 1.0);
        // The trail stops at the drawn ball's surface: the ball is enlarged, and a trail
        // running on to its centre would cover it from any camera the ball comes toward.
        let drawn_radius = serve.ball_radius_m * scene.ball_visual_scale;
        let ball_centre = samples.last().map(|s| {
            let p = s.position_m.as_vec3();
            Vec3::new(p.x, p.y, p.z.max(drawn_radius))
        });
        let flown = Ribbon {
            half_width_m: TRAIL_HALF_WIDTH_M,
            colour,
            max_speed,
        };
        push_path(
            &mut mesh,
            &samples,
            serve.ball_radius_m,
            ball_centre,
            drawn_radius,
            &flown,
        );
        if let Some(state) = now.filter(|_| scene.path_to_come) {
            let future: Vec<Sample> = std::iter::once(state)
                .chain(trajectory.samples.iter().copied().filter(|s| s.t_s > end_t))
                .collect();
            let faint = Ribbon {
                half_width_m: FUTURE_HALF_WIDTH_M,
                colour: faint(colour),
                max_speed,
            };
            push_path(
                &mut mesh,
                &future,
                serve.ball_radius_m,
                ball_centre,
                drawn_radius,
                &faint,
            );
        }
    }
    mesh
}

/// How a stretch of path is drawn.
struct Ribbon {
    half_width_m: f32,
    colour: [f32; 4],
    max_speed: f32,
}

/// The colour of the path still to come: the serve's, mostly grey.
fn faint(colour: [f32; 4]) -> [f32; 4] {
    let mix = |c: f32| FUTURE_COLOUR_SHARE * c + (1.0 - FUTURE_COLOUR_SHARE) * FUTURE_GREY;
    [mix(colour[0]), mix(colour[1]), mix(colour[2]), colour[3]]
}

/// The ribbon through `samples`, open inside the drawn ball. Near the court it narrows to
/// the gap between the ball and the court (never cutting into it) and runs on, thin, into
/// and out of each bounce, so the path is unbroken there and the mark under it shows.
fn push_path(
    mesh: &mut Mesh<TrailVertex>,
    samples: &[Sample],
    ball_radius_m: f32,
    ball_centre: Option<Vec3>,
    drawn_radius: f32,
    ribbon: &Ribbon,
) {
    let mut run: Vec<(Vec3, f32, f32)> = Vec::new();
    for (i, s) in samples.iter().enumerate() {
        let p = s.position_m.as_vec3();
        let in_ball = ball_centre.is_some_and(|c| c.distance(p) < drawn_radius);
        if in_ball {
            push_run(mesh, &run, ribbon);
            run.clear();
            continue;
        }
        let half_width_m = (p.z - ball_radius_m).clamp(MIN_HALF_WIDTH_M, ribbon.half_width_m);
        // Points are thinned out, except where the ribbon narrows (a bounce: its contact
        // and the steps either side) and the last, so the ribbon reaches the mark.
        let narrowing = half_width_m < ribbon.half_width_m;
        let last = i + 1 == samples.len();
        if !narrowing
            && !last
            && run
                .last()
                .is_some_and(|(at, _, _)| at.distance(p) < MIN_SPACING_M)
        {
            continue;
        }
        run.push((p, s.velocity_mps.length() as f32, half_width_m));
    }
    push_run(mesh, &run, ribbon);
}

/// One unbroken stretch of ribbon through `points` (position, speed, half width).
fn push_run(mesh: &mut Mesh<TrailVertex>, points: &[(Vec3, f32, f32)], ribbon: &Ribbon) {
    if points.len() < 2 {
        return;
    }
    let base = mesh.vertices.len() as u32;
    for (i, &(p, speed, half_width_m)) in points.iter().enumerate() {
        let prev = points[i.saturating_sub(1)].0;
        let next = points[(i + 1).min(points.len() - 1)].0;
        let tangent = (next - prev).normalize_or_zero();
        // 70 % brightness for the slowest part of a path, 100 % at its fastest.
        let shade = 0.7 + 0.3 * (speed / ribbon.max_speed).clamp(0.0, 1.0);
        for across in [-1.0f32, 1.0] {
            mesh.vertices.push(TrailVertex {
                centre_m: p.to_array(),
                half_width_m,
                tangent: tangent.to_array(),
                across,
                colour: scaled(ribbon.colour, shade),
            });
        }
    }
    for i in 0..points.len() as u32 - 1 {
        let a = base + 2 * i;
        mesh.indices.extend([a, a + 1, a + 3, a, a + 3, a + 2]);
    }
}
