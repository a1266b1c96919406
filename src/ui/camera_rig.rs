//! The window's camera: an orbit camera the mouse turns, pans and zooms, and smooth
//! transitions to the named views (keys 1–5). Pure maths on [`OrbitCamera`]; no egui input
//! handling here (see [`super::view`]).

use glam::Vec3;
use serde::{Deserialize, Serialize};

use crate::render::{Camera, OrbitCamera, ViewName};

/// How long a transition to a named view takes to cover ~95 % of the way (s).
pub const TRANSITION_S: f32 = 0.45;
/// Orbit speed (rad per point dragged).
pub const ORBIT_RAD_PER_POINT: f32 = 0.008;

/// The orbit parameters that persist across runs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct OrbitPose {
    /// Heading of the eye around the target (rad; 0 = behind the server).
    pub yaw_rad: f32,
    /// Height angle above the court (rad).
    pub pitch_rad: f32,
    /// Distance from the target (m).
    pub distance_m: f32,
    /// The point orbited (m, world frame).
    pub target_m: [f32; 3],
    /// Vertical field of view (rad).
    pub fov_y_rad: f32,
}

impl Default for OrbitPose {
    fn default() -> Self {
        Self::of_camera(&ViewName::Broadcast.camera(&[], [1280, 720]))
    }
}

impl OrbitPose {
    /// The orbit that sees what `camera` sees (an exactly top-down camera is tipped to 89°,
    /// with its picture's up kept).
    pub fn of_camera(camera: &Camera) -> Self {
        let offset = camera.eye_m - camera.target_m;
        let distance_m = offset.length().max(0.1);
        let pitch_rad = (offset.z / distance_m).clamp(-1.0, 1.0).asin();
        let horizontal = offset.truncate();
        let yaw_rad = if horizontal.length() > 1e-3 * distance_m {
            horizontal.x.atan2(-horizontal.y)
        } else {
            // Straight down: the picture's up is −(sin yaw, −cos yaw) on the court.
            (-camera.up.x).atan2(camera.up.y)
        };
        Self {
            yaw_rad,
            pitch_rad: pitch_rad.min(89f32.to_radians()),
            distance_m,
            target_m: camera.target_m.to_array(),
            fov_y_rad: camera.fov_y_rad,
        }
    }

    /// The orbit camera of this pose.
    pub fn orbit(&self) -> OrbitCamera {
        OrbitCamera {
            yaw_rad: self.yaw_rad,
            pitch_rad: self.pitch_rad,
            distance_m: self.distance_m,
            target_m: Vec3::from_array(self.target_m),
            fov_y_rad: self.fov_y_rad,
        }
    }

    /// The camera of this pose.
    pub fn camera(&self) -> Camera {
        self.orbit().camera()
    }

    /// The pose a fraction `t` (0–1) of the way from `self` to `goal`: yaw the short way
    /// round, distance geometrically.
    pub fn lerp(&self, goal: &OrbitPose, t: f32) -> OrbitPose {
        let tau = std::f32::consts::TAU;
        let dyaw = (goal.yaw_rad - self.yaw_rad + std::f32::consts::PI).rem_euclid(tau)
            - std::f32::consts::PI;
        let lerp = |a: f32, b: f32| a + (b - a) * t;
        OrbitPose {
            yaw_rad: self.yaw_rad + dyaw * t,
            pitch_rad: lerp(self.pitch_rad, goal.pitch_rad),
            distance_m: (lerp(self.distance_m.ln(), goal.distance_m.max(0.1).ln())).exp(),
            target_m: Vec3::from_array(self.target_m)
                .lerp(Vec3::from_array(goal.target_m), t)
                .to_array(),
            fov_y_rad: lerp(self.fov_y_rad, goal.fov_y_rad),
        }
    }

    fn close_to(&self, other: &OrbitPose) -> bool {
        (self.yaw_rad - other.yaw_rad).abs() < 1e-4
            && (self.pitch_rad - other.pitch_rad).abs() < 1e-4
            && (self.distance_m - other.distance_m).abs() < 1e-3
            && Vec3::from_array(self.target_m).distance(Vec3::from_array(other.target_m)) < 1e-3
            && (self.fov_y_rad - other.fov_y_rad).abs() < 1e-4
    }
}

/// The camera and where it is heading.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct CameraRig {
    /// Where the camera is now.
    pub pose: OrbitPose,
    /// Where it is moving to, if a transition is under way.
    pub goal: Option<OrbitPose>,
    /// The named view last chosen (until the user moves the camera).
    pub view: Option<ViewName>,
}

impl CameraRig {
    /// A rig at `pose`, still.
    pub fn at(pose: OrbitPose) -> Self {
        Self {
            pose,
            goal: None,
            view: None,
        }
    }

    /// The camera to draw with now.
    pub fn camera(&self) -> Camera {
        self.pose.camera()
    }

    /// Starts a smooth move to the named view, framed for `path_points_m` in a picture of
    /// `size_px`.
    pub fn go_to(&mut self, view: ViewName, path_points_m: &[Vec3], size_px: [u32; 2]) {
        self.go_to_focused(view, path_points_m, None, size_px);
    }

    /// [`Self::go_to`], the call close-up framed on `focus` (its serve's first bounce).
    pub fn go_to_focused(
        &mut self,
        view: ViewName,
        path_points_m: &[Vec3],
        focus: Option<&crate::render::CallFocus>,
        size_px: [u32; 2],
    ) {
        let mut goal = OrbitPose::of_camera(&view.camera_for(path_points_m, focus, size_px));
        // Keep the yaw continuous so the move goes the short way round.
        let tau = std::f32::consts::TAU;
        let turns = ((self.pose.yaw_rad - goal.yaw_rad) / tau).round();
        goal.yaw_rad += turns * tau;
        self.goal = Some(goal);
        self.view = Some(view);
    }

    /// Advances a transition by `dt_s`; returns whether the camera is still moving.
    pub fn update(&mut self, dt_s: f32) -> bool {
        let Some(goal) = self.goal else {
            return false;
        };
        // Critically damped-like easing: 95 % of the way in TRANSITION_S.
        let rate = 3.0 / TRANSITION_S;
        let t = 1.0 - (-rate * dt_s.clamp(0.0, 0.25)).exp();
        self.pose = self.pose.lerp(&goal, t);
        if self.pose.close_to(&goal) {
            self.pose = goal;
            self.goal = None;
        }
        self.goal.is_some()
    }

    /// Turns the camera around its target by a drag of `delta_points`.
    pub fn orbit(&mut self, delta_points: [f32; 2]) {
        self.user_moved();
        self.pose.yaw_rad -= delta_points[0] * ORBIT_RAD_PER_POINT;
        self.pose.pitch_rad = (self.pose.pitch_rad + delta_points[1] * ORBIT_RAD_PER_POINT)
            .clamp(2f32.to_radians(), 89f32.to_radians());
    }

    /// Slides the target in the picture's plane by a drag of `delta_points` in a view
    /// `view_height_points` tall, so the court follows the pointer.
    pub fn pan(&mut self, delta_points: [f32; 2], view_height_points: f32) {
        self.user_moved();
        let camera = self.pose.camera();
        let forward = camera.forward();
        let right = forward.cross(Vec3::Z).normalize_or_zero();
        let up = right.cross(forward).normalize_or_zero();
        let metres_per_point = 2.0 * self.pose.distance_m * (self.pose.fov_y_rad * 0.5).tan()
            / view_height_points.max(1.0);
        let shift = (-right * delta_points[0] + up * delta_points[1]) * metres_per_point;
        let target = Vec3::from_array(self.pose.target_m) + shift;
        self.pose.target_m = target
            .clamp(Vec3::new(-40.0, -30.0, -5.0), Vec3::new(40.0, 55.0, 20.0))
            .to_array();
    }

    /// Moves the camera toward (positive `steps`) or away from its target; one wheel notch
    /// is about one step.
    pub fn zoom(&mut self, steps: f32) {
        self.user_moved();
        self.pose.distance_m = (self.pose.distance_m * 0.9f32.powf(steps)).clamp(2.0, 150.0);
    }

    fn user_moved(&mut self) {
        self.goal = None;
        self.view = None;
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_orbit_pose_reproduces_the_camera_it_came_from() {
        let camera = ViewName::Side.camera(&[], [1280, 720]);
        let again = OrbitPose::of_camera(&camera).camera();
        assert!(
            again.eye_m.distance(camera.eye_m) < 1e-2,
            "{} {}",
            again.eye_m,
            camera.eye_m
        );
        assert!(again.target_m.distance(camera.target_m) < 1e-4);
    }

    #[test]
    fn the_top_view_keeps_the_serve_running_left_to_right() {
        let size = [640, 360];
        let camera = OrbitPose::of_camera(&ViewName::Top.camera(&[], size)).camera();
        let near = camera.pixel_of(Vec3::ZERO, size).unwrap();
        let far = camera.pixel_of(Vec3::new(0.0, 23.77, 0.0), size).unwrap();
        assert!(far.x - near.x > 300.0, "{near} {far}");
    }

    #[test]
    fn a_transition_arrives_within_two_seconds_and_stops() {
        let mut rig = CameraRig::default();
        rig.go_to(ViewName::Receiver, &[], [1280, 720]);
        let mut steps = 0;
        while rig.update(1.0 / 60.0) {
            steps += 1;
            assert!(steps < 120, "still moving after 2 s");
        }
        let goal = OrbitPose::of_camera(&ViewName::Receiver.camera(&[], [1280, 720]));
        assert!(rig.pose.camera().eye_m.distance(goal.camera().eye_m) < 0.05);
        assert!(
            steps > 10,
            "a transition should be visible, took {steps} frames"
        );
    }
}
