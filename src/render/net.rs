//! The net: posts at ±6.40 m, singles sticks at ±5.029 m, the white tape over a cord that
//! sags exactly as [`crate::physics::court::net_cord_height_m`], a centre strap, and the
//! see-through dark mesh (alpha-blended, its cords drawn procedurally in the blend shader).

use glam::Vec3;

use crate::physics::court as itf;

use super::gpu_types::{BlendVertex, LitVertex, StripVertex, PATTERN_NET};
use super::mesh::Mesh;
use super::palette::{self, linear_rgba};

/// Depth of the tape folded over the cord (m; ITF: 5–6.35 cm each side).
pub const TAPE_DEPTH_M: f32 = 0.06;
/// Thickness of the tape folded over the cord, seen from above (m): the cord (ITF: at most
/// 0.8 cm across) inside two layers of tape.
pub const TAPE_THICKNESS_M: f32 = 0.01;
/// Width of the centre strap (m; ITF: at most 5 cm).
pub const STRAP_WIDTH_M: f32 = 0.05;
/// Side of a singles stick's square section (m; ITF: at most 7.5 cm).
pub const STICK_SIDE_M: f32 = 0.06;
/// Segments the cord is drawn with between the posts.
const CORD_SEGMENTS: usize = 128;

/// Cord height at `x_m` as f32, from the physics; `x_m` is clamped to the posts (an f32
/// ±6.40 can round just outside them, where the physics has no net).
pub fn cord_height_m(x_m: f32) -> f32 {
    let x = (x_m as f64).clamp(-itf::NET_POST_X_M, itf::NET_POST_X_M);
    itf::net_cord_height_m(x).unwrap_or(0.0) as f32
}

fn cord_xs() -> impl Iterator<Item = f32> {
    let post = itf::NET_POST_X_M as f32;
    (0..=CORD_SEGMENTS).map(move |i| -post + 2.0 * post * i as f32 / CORD_SEGMENTS as f32)
}

/// Posts and singles sticks (lit boxes).
pub fn posts_mesh() -> Mesh<LitVertex> {
    let mut mesh = Mesh::default();
    let colour = linear_rgba(palette::POST_SRGB, 1.0);
    let net_y = itf::NET_Y_M as f32;
    let post_half = itf::NET_POST_HALF_WIDTH_M as f32;
    let post_x = itf::NET_POST_X_M as f32;
    let stick_x = itf::SINGLES_STICK_X_M as f32;
    let top = itf::NET_POST_HEIGHT_M as f32;
    for sign in [-1.0f32, 1.0] {
        // The post's inner face stands at the cord's end; the cord is drawn to its centre.
        let c = Vec3::new(sign * post_x, net_y, 0.0);
        mesh.push_box(
            c - Vec3::new(post_half, post_half, 0.0),
            c + Vec3::new(post_half, post_half, top + 0.03),
            colour,
        );
        let s = Vec3::new(sign * stick_x, net_y, 0.0);
        let h = STICK_SIDE_M * 0.5;
        mesh.push_box(s - Vec3::new(h, h, 0.0), s + Vec3::new(h, h, top), colour);
    }
    mesh
}

/// The tape along the cord (white strips in the net plane, and the fold's top across it)
/// and the centre strap.
pub fn tape_mesh() -> Mesh<StripVertex> {
    let mut mesh = Mesh::default();
    let white = linear_rgba(palette::LINE_WHITE_SRGB, 1.0);
    let net_y = itf::NET_Y_M as f32;
    let half_depth = Vec3::new(0.0, 0.0, TAPE_DEPTH_M * 0.5);
    let xs: Vec<f32> = cord_xs().collect();
    let last = xs.len().saturating_sub(2);
    let mut push = |a: Vec3, b: Vec3, side: Vec3, free_ends: [bool; 2]| {
        let [p, q, r, t] = StripVertex::quad(a, b, side, free_ends, white);
        mesh.push_quad(p, q, r, t);
    };
    for (i, pair) in xs.windows(2).enumerate() {
        // A chain along the cord: only its ends at the posts fade.
        let free_ends = [i == 0, i == last];
        let centre = |x: f32| Vec3::new(x, net_y, cord_height_m(x) - TAPE_DEPTH_M * 0.5);
        push(centre(pair[0]), centre(pair[1]), half_depth, free_ends);
        // The top of the fold, level across the net: what a camera above the net sees of
        // the tape (the strips in the net plane are edge-on to it and would vanish).
        let top = |x: f32| Vec3::new(x, net_y, cord_height_m(x));
        let across = Vec3::new(0.0, TAPE_THICKNESS_M * 0.5, 0.0);
        push(top(pair[0]), top(pair[1]), across, free_ends);
    }
    // Centre strap, just on the server's side of the net plane so the blended mesh does not
    // draw over it from the broadcast view.
    let strap_top = cord_height_m(0.0) - TAPE_DEPTH_M;
    let side = Vec3::new(STRAP_WIDTH_M * 0.5, 0.0, 0.0);
    push(
        Vec3::new(0.0, net_y - 0.004, 0.0),
        Vec3::new(0.0, net_y - 0.004, strap_top),
        side,
        [true, true],
    );
    mesh
}

/// The mesh between the posts, from the court to the tape.
pub fn mesh_panel() -> Mesh<BlendVertex> {
    let mut mesh = Mesh::default();
    let colour = linear_rgba(palette::NET_MESH_SRGB, 1.0);
    let net_y = itf::NET_Y_M as f32;
    let xs: Vec<f32> = cord_xs().collect();
    let v = |x: f32, z: f32| BlendVertex {
        position_m: [x, net_y, z],
        pattern: PATTERN_NET,
        uv: [x, z],
        padding: [0.0; 2],
        colour,
    };
    for pair in xs.windows(2) {
        let (x0, x1) = (pair[0], pair[1]);
        let (top0, top1) = (
            cord_height_m(x0) - TAPE_DEPTH_M,
            cord_height_m(x1) - TAPE_DEPTH_M,
        );
        mesh.push_quad(v(x0, 0.0), v(x1, 0.0), v(x1, top1), v(x0, top0));
    }
    mesh
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tape_top_follows_the_physics_cord() {
        let mesh = tape_mesh();
        // Vertex pairs along the cord: the top edge is centre + side with side up.
        for v in mesh
            .vertices
            .iter()
            .filter(|v| v.side_m[2] > 0.0 && v.side_m[0] == 0.0 && v.corner[1] > 0.0)
        {
            let top = v.position_m().z;
            let x = v.centre_m().x;
            let clamped = (x as f64).clamp(-itf::NET_POST_X_M, itf::NET_POST_X_M);
            let expected = itf::net_cord_height_m(clamped).unwrap() as f32;
            assert!((top - expected).abs() < 1e-5, "x {x}: {top} vs {expected}");
        }
        // The fold's top (side across the net) lies on the cord all the way between the posts.
        let tops: Vec<_> = mesh
            .vertices
            .iter()
            .filter(|v| v.side_m[1] != 0.0)
            .collect();
        assert_eq!(tops.len(), 4 * CORD_SEGMENTS);
        for v in tops {
            let centre = v.centre_m();
            let expected = cord_height_m(centre.x);
            assert!((centre.z - expected).abs() < 1e-6, "{centre:?}");
            assert!((v.side_m[1].abs() - TAPE_THICKNESS_M * 0.5).abs() < 1e-7);
        }
        // 0.914 m at the centre, 1.07 m at the sticks (ITF).
        assert!((cord_height_m(0.0) - 0.914).abs() < 1e-6);
        assert!((cord_height_m(5.029) - 1.07).abs() < 1e-6);
    }
}
