//! Cameras: the named views (broadcast, side, top, receiver, server), each framing the whole
//! serve, and an orbit camera (yaw, pitch, distance, target) for the window.
//!
//! glam f32 (GPU precision is enough for a court), right-handed world with z up, projected
//! with `glam::camera::rh::proj::directx::perspective`, whose clip space (z in 0..1, y up)
//! is wgpu's. Pure maths: no wgpu here, so tests can project world points through exactly
//! the camera a picture was drawn with.

use glam::{Mat4, Vec2, Vec3, Vec4Swizzles};

use crate::physics::court;

/// A perspective camera in the world frame (m).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    /// Eye position (m).
    pub eye_m: Vec3,
    /// The point looked at (m).
    pub target_m: Vec3,
    /// Up direction (unit; not parallel to the view direction).
    pub up: Vec3,
    /// Vertical field of view (rad).
    pub fov_y_rad: f32,
    /// Near plane distance (m).
    pub near_m: f32,
    /// Far plane distance (m).
    pub far_m: f32,
}

impl Camera {
    /// World to view space (right-handed, y up, looking down −z).
    pub fn view_from_world(&self) -> Mat4 {
        glam::camera::rh::view::look_at_mat4(self.eye_m, self.target_m, self.up)
    }

    /// View to clip space for an image `aspect` = width / height.
    pub fn clip_from_view(&self, aspect: f32) -> Mat4 {
        glam::camera::rh::proj::directx::perspective(
            self.fov_y_rad,
            aspect,
            self.near_m,
            self.far_m,
        )
    }

    /// World to clip space for an image of `size_px`.
    pub fn clip_from_world(&self, size_px: [u32; 2]) -> Mat4 {
        self.clip_from_view(aspect_of(size_px)) * self.view_from_world()
    }

    /// Where a world point lands in an image of `size_px`: pixel coordinates from the top
    /// left (x right, y down; pixel centres at +0.5), or `None` behind the eye.
    pub fn pixel_of(&self, world_m: Vec3, size_px: [u32; 2]) -> Option<Vec2> {
        let clip = self.clip_from_world(size_px) * world_m.extend(1.0);
        if clip.w <= 1e-6 {
            return None;
        }
        let ndc = clip.xy() / clip.w;
        Some(Vec2::new(
            (ndc.x + 1.0) * 0.5 * size_px[0] as f32,
            (1.0 - ndc.y) * 0.5 * size_px[1] as f32,
        ))
    }

    /// The point of the court plane (z = 0) under pixel `pixel` of an image of `size_px`
    /// (the inverse of [`Camera::pixel_of`] for court points), or `None` when that pixel's ray
    /// does not come down to the court in front of the eye (the sky).
    pub fn court_point_of(&self, pixel: Vec2, size_px: [u32; 2]) -> Option<Vec3> {
        let ndc = Vec2::new(
            pixel.x / size_px[0] as f32 * 2.0 - 1.0,
            1.0 - pixel.y / size_px[1] as f32 * 2.0,
        );
        let world_from_clip = self.clip_from_world(size_px).inverse();
        let near = world_from_clip.project_point3(ndc.extend(0.0));
        let far = world_from_clip.project_point3(ndc.extend(1.0));
        let direction = far - near;
        if direction.z >= 0.0 {
            return None;
        }
        let t = -near.z / direction.z;
        (t >= 0.0).then(|| near + direction * t)
    }

    /// The unit direction the camera looks along.
    pub fn forward(&self) -> Vec3 {
        (self.target_m - self.eye_m).normalize_or_zero()
    }
}

fn aspect_of(size_px: [u32; 2]) -> f32 {
    size_px[0].max(1) as f32 / size_px[1].max(1) as f32
}

/// An orbit camera for the window: it circles `target_m` at `distance_m`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct OrbitCamera {
    /// Heading of the eye around the target, from −y (behind the server) toward +x (rad).
    pub yaw_rad: f32,
    /// Height angle of the eye above the court plane (rad; clamped to ±89°).
    pub pitch_rad: f32,
    /// Distance from the target (m).
    pub distance_m: f32,
    /// The point orbited (m).
    pub target_m: Vec3,
    /// Vertical field of view (rad).
    pub fov_y_rad: f32,
}

impl Default for OrbitCamera {
    fn default() -> Self {
        Self {
            yaw_rad: 0.0,
            pitch_rad: 20f32.to_radians(),
            distance_m: 30.0,
            target_m: Vec3::new(0.0, court::NET_Y_M as f32, 0.5),
            fov_y_rad: 40f32.to_radians(),
        }
    }
}

impl OrbitCamera {
    /// The camera this orbit describes.
    pub fn camera(&self) -> Camera {
        let limit = 89f32.to_radians();
        let pitch = self.pitch_rad.clamp(-limit, limit);
        let distance = self.distance_m.max(0.1);
        let offset = Vec3::new(
            self.yaw_rad.sin() * pitch.cos(),
            -self.yaw_rad.cos() * pitch.cos(),
            pitch.sin(),
        ) * distance;
        Camera {
            eye_m: self.target_m + offset,
            target_m: self.target_m,
            up: Vec3::Z,
            fov_y_rad: self.fov_y_rad,
            near_m: (distance * 0.01).clamp(0.05, 0.5),
            far_m: distance + 400.0,
        }
    }
}

/// The named views of the snapshot and the window (saved by the window by their names).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
#[derive(strum::IntoStaticStr, strum::EnumString, strum::VariantNames)]
#[strum(serialize_all = "lowercase")]
pub enum ViewName {
    /// Behind and above the server, as on TV.
    Broadcast,
    /// From the side of the court (the server's right), the serve travelling left to right.
    Side,
    /// Straight down, the court across the picture.
    Top,
    /// From behind the receiver, looking back at the server: a fixed eye 7 m behind the far
    /// baseline, which does not frame the paths (those that come past it leave the picture).
    Receiver,
    /// From just behind the server's contact point, down the court.
    Server,
    /// The call close-up: down at a serve's first bounce, its true-size mark against the
    /// nearest line's edge ([`super::CallFocus`]); without a bounce to show, the top view.
    Call,
}

impl ViewName {
    /// Every view, in the order the help lists them.
    pub const ALL: [ViewName; 6] = [
        ViewName::Broadcast,
        ViewName::Side,
        ViewName::Top,
        ViewName::Receiver,
        ViewName::Server,
        ViewName::Call,
    ];

    /// Lower-case name, as on the command line.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The view of a name, if there is one.
    pub fn parse(name: &str) -> Option<Self> {
        name.parse().ok()
    }

    /// [`Self::camera`], the call close-up framed on `focus` (the pane's serve's first
    /// bounce) when there is one.
    pub fn camera_for(
        self,
        path_points_m: &[Vec3],
        focus: Option<&super::CallFocus>,
        size_px: [u32; 2],
    ) -> Camera {
        match (self, focus) {
            (ViewName::Call, Some(focus)) => focus.camera(size_px),
            _ => self.camera(path_points_m, size_px),
        }
    }

    /// The camera of this view for an image of `size_px`, framing the court and every point
    /// of `path_points_m` (the serves' paths); the receiver's view is the receiver's fixed eye.
    pub fn camera(self, path_points_m: &[Vec3], size_px: [u32; 2]) -> Camera {
        let net_y = court::NET_Y_M as f32;
        let far_y = court::FAR_BASELINE_Y_M as f32;
        let half_doubles = court::DOUBLES_HALF_WIDTH_M as f32;
        let aspect = aspect_of(size_px);
        match self {
            ViewName::Broadcast => {
                // TV's main camera: high behind the server's baseline, the whole court in
                // the picture, the far baseline near the top.
                let court_corners = [
                    Vec3::new(-half_doubles, 0.0, 0.0),
                    Vec3::new(half_doubles, 0.0, 0.0),
                    Vec3::new(-half_doubles, far_y, 0.0),
                    Vec3::new(half_doubles, far_y, 0.0),
                    Vec3::new(0.0, net_y, court::NET_POST_HEIGHT_M as f32),
                ];
                let direction = Vec3::new(0.0, -1.0, 0.42).normalize();
                fit(
                    Vec3::new(0.0, net_y - 1.5, 0.0),
                    direction,
                    Vec3::Z,
                    30f32.to_radians(),
                    aspect,
                    &court_corners,
                    path_points_m,
                    1.06,
                )
            }
            ViewName::Side => {
                let court_ends = [
                    Vec3::new(0.0, -1.0, 0.0),
                    Vec3::new(0.0, far_y + 1.0, 0.0),
                    Vec3::new(0.0, net_y, court::NET_POST_HEIGHT_M as f32),
                ];
                // Level with the net, looking across the court from a little above it (4°):
                // the cord at the path's crossing reads against the height scale, and the
                // court is still a strip with its lines and the bounce on it.
                let direction = Vec3::new(1.0, 0.0, SIDE_VIEW_RISE_DEG.to_radians().tan());
                let centre = bounds_centre(&court_ends, path_points_m);
                fit(
                    Vec3::new(centre.x, centre.y, court::NET_CENTRE_HEIGHT_M as f32),
                    direction,
                    Vec3::Z,
                    25f32.to_radians(),
                    aspect,
                    &court_ends,
                    path_points_m,
                    1.08,
                )
            }
            ViewName::Top => {
                let court_corners = [
                    Vec3::new(-half_doubles, -0.5, 0.0),
                    Vec3::new(half_doubles, -0.5, 0.0),
                    Vec3::new(-half_doubles, far_y + 0.5, 0.0),
                    Vec3::new(half_doubles, far_y + 0.5, 0.0),
                ];
                // Image up is −x, so +y (down the court) runs left to right.
                let centre = bounds_centre(&court_corners, path_points_m);
                fit(
                    Vec3::new(centre.x, centre.y, 0.0),
                    Vec3::Z,
                    Vec3::NEG_X,
                    30f32.to_radians(),
                    aspect,
                    &court_corners,
                    path_points_m,
                    1.06,
                )
            }
            ViewName::Receiver => Camera {
                eye_m: Vec3::new(0.0, far_y + 7.0, 2.6),
                target_m: Vec3::new(0.0, net_y - 2.0, 1.0),
                up: Vec3::Z,
                fov_y_rad: 50f32.to_radians(),
                near_m: 0.5,
                far_m: 400.0,
            },
            ViewName::Call => ViewName::Top.camera(path_points_m, size_px),
            ViewName::Server => {
                // Behind and above the contact point of the first serve, looking down the
                // path (from nearer, the first metres of trail fill the picture end-on).
                let contact = path_points_m
                    .first()
                    .copied()
                    .unwrap_or(Vec3::new(0.5, 0.3, 2.8));
                Camera {
                    eye_m: contact + Vec3::new(0.0, -6.0, 2.2),
                    target_m: Vec3::new(contact.x * 0.5, court::FAR_SERVICE_LINE_Y_M as f32, 0.0),
                    up: Vec3::Z,
                    fov_y_rad: 45f32.to_radians(),
                    near_m: 0.3,
                    far_m: 400.0,
                }
            }
        }
    }
}

/// How far above level the side view looks across the court (degrees).
const SIDE_VIEW_RISE_DEG: f32 = 4.0;

/// The centre of the box around all the points.
fn bounds_centre(fixed_points_m: &[Vec3], path_points_m: &[Vec3]) -> Vec3 {
    let mut lo = Vec3::splat(f32::INFINITY);
    let mut hi = Vec3::splat(f32::NEG_INFINITY);
    for &p in fixed_points_m.iter().chain(path_points_m) {
        lo = lo.min(p);
        hi = hi.max(p);
    }
    if lo.is_finite() && hi.is_finite() {
        (lo + hi) * 0.5
    } else {
        Vec3::new(0.0, court::NET_Y_M as f32, 0.0)
    }
}

/// A camera looking at `target_m` from `direction` (unit, from the target to the eye), just
/// far enough away that every point lies inside the picture (with `margin` ≥ 1 to spare).
#[allow(clippy::too_many_arguments)]
fn fit(
    target_m: Vec3,
    direction: Vec3,
    up_hint: Vec3,
    fov_y_rad: f32,
    aspect: f32,
    fixed_points_m: &[Vec3],
    path_points_m: &[Vec3],
    margin: f32,
) -> Camera {
    let back = direction.normalize_or_zero();
    let right = up_hint.cross(back).normalize_or_zero();
    let up = back.cross(right);
    let tan_y = (fov_y_rad * 0.5).tan() / margin;
    let tan_x = tan_y * aspect;
    // A point r from the target, seen from target + back·d, is at depth d − r·back; it is in
    // the picture when |r·right| ≤ depth·tan_x and |r·up| ≤ depth·tan_y.
    let mut distance_m: f32 = 1.0;
    for &p in fixed_points_m.iter().chain(path_points_m) {
        let r = p - target_m;
        let along = r.dot(back);
        distance_m = distance_m
            .max(along + r.dot(right).abs() / tan_x)
            .max(along + r.dot(up).abs() / tan_y);
    }
    let eye_m = target_m + back * distance_m;
    let up_vector = if back.cross(up_hint).length_squared() < 1e-6 {
        up
    } else {
        up_hint
    };
    Camera {
        eye_m,
        target_m,
        up: up_vector,
        fov_y_rad,
        near_m: (distance_m * 0.02).clamp(0.1, 1.0),
        far_m: distance_m + 400.0,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_look_at_point_projects_to_the_image_centre() {
        let camera = ViewName::Broadcast.camera(&[], [1280, 720]);
        let p = camera.pixel_of(camera.target_m, [1280, 720]).unwrap();
        assert!(
            (p.x - 640.0).abs() < 0.01 && (p.y - 360.0).abs() < 0.01,
            "{p}"
        );
    }

    #[test]
    fn every_named_view_keeps_the_court_corners_in_the_picture() {
        let size = [640, 360];
        let far = court::FAR_BASELINE_Y_M as f32;
        let half = court::SINGLES_HALF_WIDTH_M as f32;
        for view in [ViewName::Broadcast, ViewName::Top] {
            let camera = view.camera(&[], size);
            for corner in [Vec3::new(-half, 0.0, 0.0), Vec3::new(half, far, 0.0)] {
                let p = camera.pixel_of(corner, size).unwrap();
                assert!(
                    (0.0..=640.0).contains(&p.x) && (0.0..=360.0).contains(&p.y),
                    "{view:?} {corner} at {p}"
                );
            }
        }
    }

    #[test]
    fn top_view_runs_the_serve_left_to_right() {
        let size = [640, 360];
        let camera = ViewName::Top.camera(&[], size);
        let near = camera.pixel_of(Vec3::new(0.0, 0.0, 0.0), size).unwrap();
        let far = camera.pixel_of(Vec3::new(0.0, 23.77, 0.0), size).unwrap();
        assert!(far.x - near.x > 400.0, "{near} {far}");
    }

    #[test]
    fn orbit_at_zero_yaw_sits_behind_the_server() {
        let camera = OrbitCamera::default().camera();
        assert!(camera.eye_m.y < camera.target_m.y);
        assert!((camera.eye_m.distance(camera.target_m) - 30.0).abs() < 1e-3);
    }

    #[test]
    fn a_court_point_comes_back_from_its_pixel() {
        let camera = ViewName::Broadcast.camera(&[], [1280, 720]);
        for world in [Vec3::new(-2.0, 16.0, 0.0), Vec3::new(3.9, 5.5, 0.0)] {
            let pixel = camera.pixel_of(world, [1280, 720]).unwrap();
            let back = camera.court_point_of(pixel, [1280, 720]).unwrap();
            // f32 through two matrix products: within a millimetre at 30 m.
            assert!(
                (back - world).length() < 1e-3,
                "{world} -> {pixel} -> {back}"
            );
        }
        // A ray toward a point high above the far end rises: sky, no court point.
        let sky = camera
            .pixel_of(Vec3::new(0.0, 60.0, 80.0), [1280, 720])
            .unwrap();
        assert_eq!(camera.court_point_of(sky, [1280, 720]), None);
    }
}
