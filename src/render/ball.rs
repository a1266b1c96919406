//! The ball: a unit sphere drawn per ball with its placement, turned by the simulated spin.
//!
//! The orientation is integrated from the trajectory's angular velocity over time (each
//! step rotates by ω·Δt about ω), so a topspin, slice and kick serve show different seam
//! positions at the same instant. The seam is drawn in the fragment shader from the ball's
//! own coordinates (`shaders/ball.wgsl`).

use glam::{DQuat, Mat4, Vec3};

use crate::physics::{Sample, Trajectory};

use super::gpu_types::{BallInstance, SphereVertex};
use super::mesh::Mesh;
use super::palette::{self, linear_rgba};
use super::scene::Scene;

/// A UV sphere of radius 1 (`segments` around, `rings` from pole to pole).
pub fn sphere_mesh(segments: u32, rings: u32) -> Mesh<SphereVertex> {
    let mut mesh = Mesh::default();
    for ring in 0..=rings {
        let polar = std::f32::consts::PI * ring as f32 / rings as f32;
        for segment in 0..=segments {
            let azimuth = std::f32::consts::TAU * segment as f32 / segments as f32;
            mesh.vertices.push(SphereVertex {
                position: [
                    polar.sin() * azimuth.cos(),
                    polar.sin() * azimuth.sin(),
                    polar.cos(),
                ],
            });
        }
    }
    let row = segments + 1;
    for ring in 0..rings {
        for segment in 0..segments {
            let a = ring * row + segment;
            let b = a + row;
            mesh.indices.extend([a, b, a + 1, a + 1, b, b + 1]);
        }
    }
    mesh
}

/// The ball's orientation at `t_s` (world from ball), starting from the identity at contact
/// and turning with the simulated spin: a rotation by ω·Δt per stored step, with ω the mean of
/// the step's two ends, and a part step to `t_s`.
pub fn orientation_at(trajectory: &Trajectory, t_s: f64) -> DQuat {
    let mut q = DQuat::IDENTITY;
    let samples = &trajectory.samples;
    let turn = |q: DQuat, a: &Sample, b: &Sample, dt: f64| {
        let omega = (a.spin_rad_s + b.spin_rad_s) * 0.5;
        (DQuat::from_scaled_axis(omega * dt) * q).normalize()
    };
    for pair in samples.windows(2) {
        let (a, b) = (&pair[0], &pair[1]);
        if b.t_s <= t_s {
            let dt = b.t_s - a.t_s;
            if dt > 0.0 {
                q = turn(q, a, b, dt);
            }
        } else {
            if t_s > a.t_s {
                q = turn(q, a, b, t_s - a.t_s);
            }
            break;
        }
    }
    q
}

/// Where each ball is: at the scene's time, or at the end of its path.
pub fn ball_states(scene: &Scene<'_>) -> Vec<(Sample, DQuat)> {
    scene
        .serves
        .iter()
        .filter_map(|serve| {
            let trajectory = serve.trajectory;
            let t = scene
                .time_s
                .unwrap_or_else(|| trajectory.samples.last().map_or(0.0, |s| s.t_s));
            let state = trajectory.state_at(t)?;
            Some((state, orientation_at(trajectory, state.t_s)))
        })
        .collect()
}

/// The balls as instances, drawn at [`Scene::ball_visual_scale`] times their true radius.
/// A ball that would sink into the court at that size is lifted to rest on it.
pub fn ball_instances(scene: &Scene<'_>) -> Vec<BallInstance> {
    let felt = linear_rgba(palette::BALL_SRGB, 1.0);
    let seam = linear_rgba(palette::SEAM_SRGB, 1.0);
    ball_states(scene)
        .into_iter()
        .zip(&scene.serves)
        .map(|((state, orientation), serve)| {
            let radius = serve.ball_radius_m * scene.ball_visual_scale;
            let mut centre = state.position_m.as_vec3();
            centre.z = centre.z.max(radius);
            let world_from_ball = Mat4::from_scale_rotation_translation(
                Vec3::splat(radius),
                orientation.as_quat().normalize(),
                centre,
            );
            BallInstance {
                world_from_ball: world_from_ball.to_cols_array_2d(),
                felt_colour: felt,
                seam_colour: seam,
            }
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::physics::{End, EndReason};
    use glam::DVec3;

    fn spinning(spin: DVec3, steps: usize) -> Trajectory {
        let samples = (0..=steps)
            .map(|i| Sample {
                t_s: i as f64 * 1e-3,
                position_m: DVec3::new(0.0, 0.0, 1.0),
                velocity_mps: DVec3::ZERO,
                spin_rad_s: spin,
                phase: 1,
                event: false,
            })
            .collect();
        Trajectory {
            samples,
            net: None,
            bounces: vec![],
            end: End {
                reason: EndReason::TimeCap,
                t_s: steps as f64 * 1e-3,
                position_m: DVec3::ZERO,
            },
            peak_height_m: 1.0,
            peak_after_bounce_m: None,
            call: crate::physics::call::call_no_bounce(crate::physics::BoxSide::Deuce),
        }
    }

    #[test]
    fn constant_spin_turns_the_ball_by_omega_times_t() {
        // 100 rad/s about −x for 0.0155 s (15 whole steps and half a step): 1.55 rad.
        let trajectory = spinning(DVec3::new(-100.0, 0.0, 0.0), 40);
        let q = orientation_at(&trajectory, 0.0155);
        let (axis, angle) = q.to_axis_angle();
        assert!((angle - 1.55).abs() < 1e-9, "{angle}");
        assert!((axis - DVec3::NEG_X).length() < 1e-9, "{axis}");
    }

    #[test]
    fn the_sphere_is_closed_and_unit() {
        let mesh = sphere_mesh(24, 16);
        assert_eq!(mesh.indices.len(), 24 * 16 * 6);
        for v in &mesh.vertices {
            assert!((Vec3::from(v.position).length() - 1.0).abs() < 1e-5);
        }
    }
}
