//! Marks on the court, alpha-blended: each ball's shadow (the sun straight overhead, so it
//! sits under the ball at its drawn size) and, Hawk-Eye style, a footprint ellipse at its
//! true size at each bounce: the first from the line call's [`crate::physics::Footprint`],
//! later ones from the same model ([`Footprint::of_bounce`]), fainter; and the service
//! window's landing cloud, a small dot per launch coloured by its outcome; and a tracked
//! serve's markers, where Hawk-Eye saw the ball (impact, net, bounce, return contact).

use glam::{Vec2, Vec3};

use crate::physics::{Ball, Footprint};

use super::ball::ball_states;
use super::gpu_types::{BlendVertex, PATTERN_DISC, PATTERN_MARK};
use super::mesh::Mesh;
use super::palette::linear_rgba;
use super::scene::Scene;

/// Height of the shadows above the court (m): over the lines.
pub const SHADOW_LIFT_M: f32 = 0.005;
/// Height of the bounce marks above the court (m): over the shadows.
pub const MARK_LIFT_M: f32 = 0.007;
/// Opacity of the first bounce's mark (the one the line call is about).
pub const MARK_ALPHA: f32 = 0.92;
/// Radius of a landing-cloud dot (m): about half the spacing of neighbouring landings of a
/// 2,500–6,000-dot cloud, so the cloud reads as a patch of colour from the broadcast view.
pub const CLOUD_DOT_RADIUS_M: f32 = 0.07;
/// Height of the landing cloud above the court (m): over the shadows, under the marks.
pub const CLOUD_LIFT_M: f32 = 0.006;
/// Opacity of a landing-cloud dot.
pub const CLOUD_ALPHA: f32 = 0.8;

/// Radius of a tracked point's marker (m): as large as the drawn ball, so that it reads from
/// the broadcast view; a white ring round a core in the serve's colour sets it apart from the
/// trail that passes through or near it.
pub const TRACKED_MARK_RADIUS_M: f32 = 0.10;
/// Radius of the marker's core in the serve's colour (m).
pub const TRACKED_CORE_RADIUS_M: f32 = 0.065;
/// Opacity of a tracked point's marker.
pub const TRACKED_MARK_ALPHA: f32 = 0.95;

/// Opacity of the marks of later bounces.
pub const LATER_MARK_ALPHA: f32 = 0.55;

/// An ellipse as a quad whose `uv` runs −1..1, for the disc pattern.
pub fn push_ellipse(
    mesh: &mut Mesh<BlendVertex>,
    centre: Vec3,
    half_axis_a: Vec3,
    half_axis_b: Vec3,
    colour: [f32; 4],
) {
    let v = |sa: f32, sb: f32| BlendVertex {
        position_m: (centre + half_axis_a * sa + half_axis_b * sb).to_array(),
        pattern: PATTERN_DISC,
        uv: [sa, sb],
        padding: [0.0; 2],
        colour,
    };
    mesh.push_quad(v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0));
}

/// A bounce mark: an ellipse on the ground at `centre` whose corners the vertex shader may push
/// out so that it is never smaller than a few pixels ([`PATTERN_MARK`]).
fn push_mark(
    mesh: &mut Mesh<BlendVertex>,
    centre: Vec3,
    half_axis_a: Vec3,
    half_axis_b: Vec3,
    colour: [f32; 4],
) {
    let v = |sa: f32, sb: f32| {
        let offset = half_axis_a * sa + half_axis_b * sb;
        BlendVertex {
            position_m: centre.to_array(),
            pattern: PATTERN_MARK,
            uv: [sa, sb],
            padding: [offset.x, offset.y],
            colour,
        }
    };
    mesh.push_quad(v(-1.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(-1.0, 1.0));
}

/// Shadows and bounce marks of a scene. A bounce mark appears once the ball has landed there.
pub fn marks_mesh(scene: &Scene<'_>) -> Mesh<BlendVertex> {
    let mut mesh = Mesh::default();
    for (serve, (state, _)) in scene.serves.iter().zip(ball_states(scene)) {
        let radius = serve.ball_radius_m * scene.ball_visual_scale;
        let height = state.position_m.z as f32;
        // Fainter as the ball rises, so a ball at the racket casts a light smudge.
        let alpha = 0.5 / (1.0 + height / 2.0);
        let p = state.position_m.as_vec3();
        push_ellipse(
            &mut mesh,
            Vec3::new(p.x, p.y, SHADOW_LIFT_M),
            Vec3::X * radius,
            Vec3::Y * radius,
            [0.0, 0.0, 0.0, alpha],
        );
    }
    for dot in &scene.landing_cloud {
        let [x, y] = dot.position_m;
        push_ellipse(
            &mut mesh,
            Vec3::new(x, y, CLOUD_LIFT_M),
            Vec3::X * CLOUD_DOT_RADIUS_M,
            Vec3::Y * CLOUD_DOT_RADIUS_M,
            linear_rgba(dot.colour_srgb, CLOUD_ALPHA),
        );
    }
    for serve in &scene.serves {
        for p in serve.tracked_m.iter().flatten() {
            // Three discs across each other, so the marker reads as a round spot from any
            // side (a disc seen edge-on would vanish); the rings first, then the cores, so no
            // ring covers a core (the marks write no depth).
            let planes = [(Vec3::X, Vec3::Y), (Vec3::X, Vec3::Z), (Vec3::Y, Vec3::Z)];
            let layers = [
                (TRACKED_MARK_RADIUS_M, 0xFFFFFF),
                (TRACKED_CORE_RADIUS_M, serve.colour_srgb),
            ];
            for (r, srgb) in layers {
                let colour = linear_rgba(srgb, TRACKED_MARK_ALPHA);
                for (a, b) in planes {
                    push_ellipse(&mut mesh, *p, a * r, b * r, colour);
                }
            }
        }
    }
    for serve in &scene.serves {
        let trajectory = serve.trajectory;
        // The first bounce's mark is the line call's own footprint; later bounces get the
        // same footprint model, fainter, as a replay shows where the ball went next.
        let ball = Ball {
            radius_m: serve.ball_radius_m as f64,
            ..Ball::default()
        };
        for (i, bounce) in trajectory.bounces.iter().enumerate() {
            if scene.time_s.is_some_and(|t| t < bounce.t_s) {
                continue;
            }
            let (footprint, alpha) = match (i, trajectory.call.footprint) {
                (0, Some(call_footprint)) => (call_footprint, MARK_ALPHA),
                _ => (Footprint::of_bounce(bounce, &ball), LATER_MARK_ALPHA),
            };
            let heading = footprint.heading.as_vec2();
            let across = Vec2::new(-heading.y, heading.x);
            let c = footprint.centre_m.as_vec2();
            push_mark(
                &mut mesh,
                Vec3::new(c.x, c.y, MARK_LIFT_M),
                heading.extend(0.0) * footprint.half_length_m as f32,
                across.extend(0.0) * footprint.half_width_m as f32,
                linear_rgba(serve.colour_srgb, alpha),
            );
        }
    }
    mesh
}
