//! The figures drawn for scale: a plain, matte mannequin of an adult player (1.85 m), a server
//! reaching up to the contact point and a receiver in the ready position, built from tapered
//! limbs and ellipsoids as lit geometry. They are there to be measured against, not looked
//! at: one muted colour, no faces, no animation.

use glam::{Vec2, Vec3};

use super::gpu_types::LitVertex;
use super::mesh::Mesh;
use super::palette::{self, linear_rgba};
use super::scene::Players;

/// The figures' standing height (m): a tall adult, the height of many professionals.
pub const FIGURE_HEIGHT_M: f32 = 1.85;
/// Shoulder height of a figure standing upright (m): about 0.82 of the height.
pub const SHOULDER_HEIGHT_M: f32 = 1.52;
/// How far the receiver's knees bend take off their height in the ready position (m).
const READY_CROUCH_M: f32 = 0.08;
/// Sides of a limb's cross-section and of an ellipsoid's rings (few: every small triangle
/// costs a CPU rasterizer its set-up time).
const SEGMENTS: usize = 6;
/// Sides of the thin racket frame's cross-section.
const RIM_SEGMENTS: usize = 5;

/// Both figures of `players`.
pub fn players_mesh(players: &Players) -> Mesh<LitVertex> {
    let mut mesh = Mesh::default();
    let body = linear_rgba(palette::FIGURE_SRGB, 1.0);
    let racket = linear_rgba(palette::RACKET_SRGB, 1.0);
    server(&mut mesh, players.server_contact_m, body, racket);
    receiver(&mut mesh, players.receiver_feet_m, body, racket);
    mesh
}

/// A body's frame: feet at `feet_m` on the court, facing `forward` (horizontal, unit), with
/// `right` its right hand side; `crouch_m` lowers the hips and everything above them.
struct Frame {
    feet_m: Vec3,
    forward: Vec3,
    right: Vec3,
    crouch_m: f32,
}

impl Frame {
    fn new(feet_m: Vec2, forward: Vec3, crouch_m: f32) -> Self {
        Self {
            feet_m: feet_m.extend(0.0),
            forward,
            right: forward.cross(Vec3::Z),
            crouch_m,
        }
    }

    /// A point `side` m to the right, `ahead` m forward and `up` m above the feet (above the
    /// hips, lowered by the crouch).
    fn at(&self, side: f32, ahead: f32, up: f32) -> Vec3 {
        let lowered = if up > HIP_M * 0.5 { self.crouch_m } else { 0.0 };
        self.feet_m + self.right * side + self.forward * ahead + Vec3::Z * (up - lowered)
    }
}

const HIP_M: f32 = 0.97;
const HEAD_CENTRE_M: f32 = 1.73;

/// Legs, hips, torso, neck and head of `frame`, feet `stance_m` apart.
fn trunk(mesh: &mut Mesh<LitVertex>, f: &Frame, stance_m: f32, colour: [f32; 4]) {
    for side in [-1.0f32, 1.0] {
        let hip = f.at(side * 0.10, 0.0, HIP_M);
        let ankle = f.at(side * stance_m * 0.5, 0.0, 0.07);
        // A slight bend at the knee, forward, so the legs do not read as stilts.
        let knee = (hip + ankle) * 0.5 + f.forward * (0.03 + f.crouch_m * 0.6);
        push_limb(mesh, hip, knee, 0.075, 0.058, colour);
        push_limb(mesh, knee, ankle, 0.058, 0.04, colour);
        push_ellipsoid(
            mesh,
            ankle + f.forward * 0.06 - Vec3::Z * 0.035,
            [0.05, 0.13, 0.035],
            f,
            colour,
        );
    }
    push_limb(
        mesh,
        f.at(0.0, 0.0, HIP_M - 0.05),
        f.at(0.0, 0.0, SHOULDER_HEIGHT_M - 0.02),
        0.16,
        0.2,
        colour,
    );
    push_limb(
        mesh,
        f.at(0.0, 0.0, SHOULDER_HEIGHT_M),
        f.at(0.0, 0.0, 1.62),
        0.05,
        0.05,
        colour,
    );
    push_ellipsoid(
        mesh,
        f.at(0.0, 0.0, HEAD_CENTRE_M),
        [0.085, 0.1, 0.115],
        f,
        colour,
    );
}

/// The server: feet behind the contact point (the ball is hit in front of the body and to the
/// right of the head), the right arm and racket up to the ball, the left arm down from the
/// toss.
fn server(mesh: &mut Mesh<LitVertex>, contact_m: Vec3, body: [f32; 4], racket: [f32; 4]) {
    let feet = Vec2::new(contact_m.x - 0.28, (contact_m.y - 0.4).min(-0.22));
    let f = Frame::new(feet, Vec3::Y, 0.0);
    trunk(mesh, &f, 0.3, body);
    let shoulder = f.at(0.2, 0.0, SHOULDER_HEIGHT_M - 0.04);
    // Hand, then the racket (0.68 m) on the line from the shoulder to the ball, whose face is
    // just behind the ball.
    let reach = (contact_m - shoulder).normalize_or_zero();
    let hand = shoulder + reach * 0.62;
    let face = contact_m - reach * 0.06 - Vec3::Y * 0.05;
    push_limb(mesh, shoulder, hand, 0.045, 0.035, body);
    push_racket(mesh, hand, face, racket);
    let left_shoulder = f.at(-0.2, 0.0, SHOULDER_HEIGHT_M - 0.04);
    push_limb(
        mesh,
        left_shoulder,
        f.at(-0.3, 0.22, 1.0),
        0.045,
        0.035,
        body,
    );
}

/// The receiver: facing the server, feet wide, knees bent, racket held in front.
fn receiver(mesh: &mut Mesh<LitVertex>, feet_m: Vec2, body: [f32; 4], racket: [f32; 4]) {
    let f = Frame::new(feet_m, Vec3::NEG_Y, READY_CROUCH_M);
    trunk(mesh, &f, 0.55, body);
    let hands = f.at(0.05, 0.38, 1.08);
    for side in [-1.0f32, 1.0] {
        let shoulder = f.at(side * 0.2, 0.0, SHOULDER_HEIGHT_M - 0.04);
        push_limb(
            mesh,
            shoulder,
            hands + f.right * side * 0.04,
            0.045,
            0.035,
            body,
        );
    }
    push_racket(
        mesh,
        hands,
        hands + f.forward * 0.3 + f.right * 0.25 + Vec3::Z * 0.25,
        racket,
    );
}

/// A racket from the hand to the centre of its face: the shaft, then the frame of an oval
/// head (0.25 by 0.32 m) across the shaft's line. The head is open (strings do not hide a
/// ball), so the ball at contact shows through it.
fn push_racket(mesh: &mut Mesh<LitVertex>, hand_m: Vec3, face_m: Vec3, colour: [f32; 4]) {
    let along = (face_m - hand_m).normalize_or_zero();
    let (half_across, half_along) = (0.125, 0.16);
    let throat = face_m - along * half_along;
    push_limb(mesh, hand_m, throat, 0.016, 0.012, colour);
    let across = along.cross(Vec3::Z).normalize_or(Vec3::X);
    let rim = |i: usize| {
        let angle = i as f32 / RIM_PIECES as f32 * std::f32::consts::TAU;
        face_m + across * (half_across * angle.cos()) + along * (half_along * angle.sin())
    };
    for i in 0..RIM_PIECES {
        push_tube(mesh, rim(i), rim(i + 1), 0.009, 0.009, RIM_SEGMENTS, colour);
    }
}

/// Straight pieces of a racket head's frame.
const RIM_PIECES: usize = 16;

/// A tapered round limb from `a` (radius `r_a`) to `b` (radius `r_b`), rounded at `b` (the
/// joint it ends at; where it starts, the body or the limb before covers it).
fn push_limb(mesh: &mut Mesh<LitVertex>, a: Vec3, b: Vec3, r_a: f32, r_b: f32, colour: [f32; 4]) {
    if push_tube(mesh, a, b, r_a, r_b, SEGMENTS, colour) {
        let axis = (b - a).normalize();
        let u = axis.any_orthonormal_vector();
        push_ellipsoid_axes(mesh, b, [u * r_b, axis.cross(u) * r_b, axis * r_b], colour);
    }
}

/// The side of a tapered tube from `a` to `b`, `sides` around; false when `a` is `b`.
fn push_tube(
    mesh: &mut Mesh<LitVertex>,
    a: Vec3,
    b: Vec3,
    r_a: f32,
    r_b: f32,
    sides: usize,
    colour: [f32; 4],
) -> bool {
    let axis = (b - a).normalize_or_zero();
    if axis == Vec3::ZERO {
        return false;
    }
    let u = axis.any_orthonormal_vector();
    let w = axis.cross(u);
    let ring = |i: usize| {
        let angle = i as f32 / sides as f32 * std::f32::consts::TAU;
        u * angle.cos() + w * angle.sin()
    };
    let v = |p: Vec3, n: Vec3| LitVertex {
        position_m: p.to_array(),
        normal: n.normalize_or_zero().to_array(),
        colour,
    };
    for i in 0..sides {
        let (d0, d1) = (ring(i), ring(i + 1));
        mesh.push_quad(
            v(a + d0 * r_a, d0),
            v(a + d1 * r_a, d1),
            v(b + d1 * r_b, d1),
            v(b + d0 * r_b, d0),
        );
    }
    true
}

/// An ellipsoid at `centre_m` with semi-axes `radii` (right, forward, up) of frame `f`.
fn push_ellipsoid(
    mesh: &mut Mesh<LitVertex>,
    centre_m: Vec3,
    radii: [f32; 3],
    f: &Frame,
    colour: [f32; 4],
) {
    push_ellipsoid_axes(
        mesh,
        centre_m,
        [f.right * radii[0], f.forward * radii[1], Vec3::Z * radii[2]],
        colour,
    );
}

/// An ellipsoid at `centre_m` with semi-axis vectors `axes`.
fn push_ellipsoid_axes(
    mesh: &mut Mesh<LitVertex>,
    centre_m: Vec3,
    axes: [Vec3; 3],
    colour: [f32; 4],
) {
    let [a, b, c] = axes;
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    if la * lb * lc == 0.0 {
        return;
    }
    let rings = SEGMENTS / 2;
    let point = |i: usize, j: usize| {
        let theta = i as f32 / rings as f32 * std::f32::consts::PI;
        let phi = j as f32 / SEGMENTS as f32 * std::f32::consts::TAU;
        let unit = Vec3::new(
            theta.sin() * phi.cos(),
            theta.sin() * phi.sin(),
            theta.cos(),
        );
        let p = a * unit.x + b * unit.y + c * unit.z;
        // The normal of an ellipsoid: the unit sphere's, scaled by the inverse semi-axes.
        let n = a / (la * la) * unit.x + b / (lb * lb) * unit.y + c / (lc * lc) * unit.z;
        LitVertex {
            position_m: (centre_m + p).to_array(),
            normal: n.normalize_or_zero().to_array(),
            colour,
        }
    };
    for i in 0..rings {
        for j in 0..SEGMENTS {
            mesh.push_quad(
                point(i, j),
                point(i + 1, j),
                point(i + 1, j + 1),
                point(i, j + 1),
            );
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn extent(mesh: &Mesh<LitVertex>, keep: impl Fn(Vec3) -> bool) -> (Vec3, Vec3) {
        let mut lo = Vec3::splat(f32::INFINITY);
        let mut hi = Vec3::splat(f32::NEG_INFINITY);
        for v in &mesh.vertices {
            let p = Vec3::from(v.position_m);
            if keep(p) {
                lo = lo.min(p);
                hi = hi.max(p);
            }
        }
        (lo, hi)
    }

    #[test]
    fn a_receiver_is_a_tall_adult_whose_shoulders_are_at_about_one_and_a_half_metres() {
        let players = Players {
            server_contact_m: Vec3::new(0.5, 0.3, 2.84),
            receiver_feet_m: Vec2::new(-2.5, 24.57),
        };
        let mesh = players_mesh(&players);
        let (lo, hi) = extent(&mesh, |p| p.y > 20.0);
        // Standing on the court, the head's top 1.85 m less the ready crouch (±2 cm).
        assert!(lo.z.abs() < 0.01, "feet at {}", lo.z);
        let top = FIGURE_HEIGHT_M - READY_CROUCH_M;
        assert!((hi.z - top).abs() < 0.02, "head top {} vs {top}", hi.z);
        // 1.4 m at the receiver is just under the shoulders (ready crouch included).
        assert!((1.35..=1.5).contains(&(SHOULDER_HEIGHT_M - READY_CROUCH_M)));
        // Where it was put: within half a metre of its feet across and along.
        let centre = (lo + hi) * 0.5;
        assert!(
            (centre.x + 2.5).abs() < 0.5 && (centre.y - 24.57).abs() < 0.5,
            "{centre}"
        );
    }

    #[test]
    fn the_two_figures_cost_a_few_thousand_triangles() {
        // Every small triangle costs a CPU rasterizer its set-up time, and a turning camera
        // redraws the figures with the court in every frame: both together stay within 3,000.
        let players = Players {
            server_contact_m: Vec3::new(0.5, 0.3, 2.84),
            receiver_feet_m: Vec2::new(-2.5, 24.57),
        };
        let triangles = players_mesh(&players).indices.len() / 3;
        assert!(triangles <= 3000, "{triangles} triangles");
    }

    #[test]
    fn the_server_reaches_the_contact_point_and_stands_behind_the_baseline() {
        let contact = Vec3::new(0.5, 0.3, 2.84);
        let players = Players {
            server_contact_m: contact,
            receiver_feet_m: Vec2::new(-2.5, 24.57),
        };
        let mesh = players_mesh(&players);
        let (lo, hi) = extent(&mesh, |p| p.y < 5.0);
        // The racket's face is at the ball: the head's far rim (0.16 m from the face's
        // centre) just above the contact point, nothing higher.
        assert!(
            hi.z >= contact.z && hi.z <= contact.z + 0.2,
            "top {} vs contact {}",
            hi.z,
            contact.z
        );
        // The feet (the lowest 10 cm) are behind the baseline (its outer edge is y = 0): no
        // foot fault.
        let (feet_lo, feet_hi) = extent(&mesh, |p| p.y < 5.0 && p.z < 0.1);
        assert!(
            feet_hi.y <= 0.0 && feet_lo.z >= -0.01,
            "{feet_lo} {feet_hi}"
        );
        assert!(lo.z >= -0.01);
    }
}
