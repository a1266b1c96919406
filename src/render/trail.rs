//! Trails: each serve's path as a camera-facing ribbon (shaded in the shader like a tube)
//! in the serve's own colour, brighter where the ball is faster.
//!
//! The ribbon follows the ball's true centre. Where the centre is closer to the court than
//! the ribbon's half width plus the ball's radius (the few centimetres either side of a
//! bounce) the ribbon is left open, so it never cuts into the court and the bounce mark
//! under it stays visible; it also stops at the surface of the (enlarged) ball.

use glam::Vec3;

use crate::physics::Sample;

use super::gpu_types::TrailVertex;
use super::mesh::Mesh;
use super::palette::{linear_rgba, scaled};
use super::scene::Scene;

/// Half the trail's width (m): a 6 cm tube, thinner than the drawn ball.
pub const TRAIL_HALF_WIDTH_M: f32 = 0.03;
/// Minimum spacing of the path points kept (m): a smooth curve at broadcast distance with a
/// fifth of the triangles of one point per 1 ms step.
const MIN_SPACING_M: f32 = 0.12;

/// The trails of a scene, up to its time.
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
        if let Some(t) = scene.time_s {
            if let Some(state) = trajectory.state_at(t) {
                samples.push(state);
            }
        }
        let max_speed = samples
            .iter()
            .map(|s| s.velocity_mps.length())
            .fold(1e-6, f64::max) as f32;
        let colour = linear_rgba(serve.colour_srgb, 1.0);
        let floor = serve.ball_radius_m + TRAIL_HALF_WIDTH_M;
        // The trail stops at the drawn ball's surface: the ball is enlarged, and a trail
        // running on to its centre would cover it from any camera the ball comes toward.
        let drawn_radius = serve.ball_radius_m * scene.ball_visual_scale;
        let ball_centre = samples.last().map(|s| {
            let p = s.position_m.as_vec3();
            Vec3::new(p.x, p.y, p.z.max(drawn_radius))
        });
        let mut run: Vec<(Vec3, f32)> = Vec::new();
        for s in &samples {
            let p = s.position_m.as_vec3();
            let in_ball = ball_centre.is_some_and(|c| c.distance(p) < drawn_radius);
            if p.z < floor || in_ball {
                push_run(&mut mesh, &run, colour, max_speed);
                run.clear();
                continue;
            }
            if run
                .last()
                .is_some_and(|(last, _)| last.distance(p) < MIN_SPACING_M)
            {
                continue;
            }
            run.push((p, s.velocity_mps.length() as f32));
        }
        push_run(&mut mesh, &run, colour, max_speed);
    }
    mesh
}

/// One unbroken stretch of ribbon through `points` (position, speed).
fn push_run(
    mesh: &mut Mesh<TrailVertex>,
    points: &[(Vec3, f32)],
    colour: [f32; 4],
    max_speed: f32,
) {
    if points.len() < 2 {
        return;
    }
    let base = mesh.vertices.len() as u32;
    for (i, &(p, speed)) in points.iter().enumerate() {
        let prev = points[i.saturating_sub(1)].0;
        let next = points[(i + 1).min(points.len() - 1)].0;
        let tangent = (next - prev).normalize_or_zero();
        // 70 % brightness for the slowest part of a path, 100 % at its fastest.
        let shade = 0.7 + 0.3 * (speed / max_speed).clamp(0.0, 1.0);
        for across in [-1.0f32, 1.0] {
            mesh.vertices.push(TrailVertex {
                centre_m: p.to_array(),
                half_width_m: TRAIL_HALF_WIDTH_M,
                tangent: tangent.to_array(),
                across,
                colour: scaled(colour, shade),
            });
        }
    }
    for i in 0..points.len() as u32 - 1 {
        let a = base + 2 * i;
        mesh.indices.extend([a, a + 1, a + 3, a, a + 3, a + 2]);
    }
}
