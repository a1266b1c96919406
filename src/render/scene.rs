//! What one picture shows: the court's surface, the serves (their trajectories and trail
//! colours) and the playback time. Plain data borrowed from the caller; the renderer turns it
//! into meshes.

use glam::Vec3;

use crate::physics::surface::SurfacePreset;
use crate::physics::Trajectory;

/// How much larger than life the ball is drawn. A real ball (radius 33.5 mm) is two or three
/// pixels across in a full-court view at 1280×720, too small to see its seam or spin; drawn
/// at 3× (radius 0.10 m) it reads like a TV graphic. Only the ball and its shadow are
/// enlarged: trails follow the ball's true centre and the bounce mark is the true footprint.
/// Far away the ball shader also keeps it at least 3 px in radius on screen
/// (`MIN_BALL_RADIUS_PX` in `shaders/ball.wgsl`).
pub const BALL_VISUAL_SCALE: f32 = 3.0;

/// The look of the court (colours only; the physics of the surface is in the model).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum SurfaceLook {
    /// Blue acrylic inside a green surround (US Open).
    Hard,
    /// Terre battue with a slightly darker surround.
    Clay,
    /// Grass with mowing stripes, worn paler near the baselines.
    Grass,
}

impl SurfaceLook {
    /// The look of a surface preset (`itf-lab` looks hard).
    pub fn of_preset(preset: SurfacePreset) -> Self {
        match preset {
            SurfacePreset::Clay => SurfaceLook::Clay,
            SurfacePreset::Grass => SurfaceLook::Grass,
            SurfacePreset::Hard | SurfacePreset::ItfLab => SurfaceLook::Hard,
        }
    }
}

/// The tracked points of a serve (m), in the order impact, net crossing, bounce, return
/// contact; a point not recorded is `None`.
pub type TrackedMarks = [Option<Vec3>; 4];

/// One serve in the picture.
#[derive(Clone, Copy, Debug)]
pub struct SceneServe<'a> {
    /// Its simulated path.
    pub trajectory: &'a Trajectory,
    /// Trail and bounce-mark colour (sRGB 0xRRGGBB).
    pub colour_srgb: u32,
    /// The ball's true radius (m).
    pub ball_radius_m: f32,
    /// Where a tracking system saw this serve (m): the impact, net crossing, bounce and return
    /// contact, each drawn as a marker in its colour beside the path, Hawk-Eye style; none for
    /// a serve made by hand.
    pub tracked_m: TrackedMarks,
}

/// A landing point of the service window's cloud: where one launch of the map touches the
/// court, coloured by what it does.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CloudDot {
    /// Landing point on the court (m).
    pub position_m: [f32; 2],
    /// Colour (sRGB 0xRRGGBB).
    pub colour_srgb: u32,
}

/// The figures drawn for scale (`crate::players` says where they come from).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Players {
    /// The ball at contact (m): the server reaches up to it.
    pub server_contact_m: Vec3,
    /// Where the receiver stands on the court (m), facing the server.
    pub receiver_feet_m: glam::Vec2,
}

/// Everything one picture shows.
#[derive(Clone, Debug)]
pub struct Scene<'a> {
    /// The court's colours.
    pub surface: SurfaceLook,
    /// The serves, drawn in this order.
    pub serves: Vec<SceneServe<'a>>,
    /// Playback time (s since contact): trails up to it and balls at it. `None` shows the
    /// whole paths with each ball at its last position.
    pub time_s: Option<f64>,
    /// Ball enlargement (see [`BALL_VISUAL_SCALE`]).
    pub ball_visual_scale: f32,
    /// The landing points of the service window, drawn as small dots under the marks.
    pub landing_cloud: Vec<CloudDot>,
    /// At a playback time, also draw the path still to come, faint (the call close-up does
    /// not: after the bounce it would pass over the mark it is about).
    pub path_to_come: bool,
    /// A server and a receiver for scale, or none.
    pub players: Option<Players>,
}

impl<'a> Scene<'a> {
    /// Dresses the scene for its view: the call close-up is about true sizes (the ball as
    /// large as its mark, no path to come over the mark, no figures); any other view gets
    /// `players`. One rule for the window and the pictures.
    pub fn dress_for(&mut self, close_up: bool, players: Option<Players>) {
        if close_up {
            self.ball_visual_scale = 1.0;
            self.path_to_come = false;
            self.players = None;
        } else {
            self.players = players;
        }
    }

    /// A scene with the default ball enlargement.
    pub fn new(surface: SurfaceLook, serves: Vec<SceneServe<'a>>, time_s: Option<f64>) -> Self {
        Self {
            surface,
            serves,
            time_s,
            ball_visual_scale: BALL_VISUAL_SCALE,
            landing_cloud: Vec::new(),
            path_to_come: true,
            players: None,
        }
    }

    /// The least and greatest y of the whole paths (m), whatever the playback time: where
    /// the stands go, so they stay put while a replay runs. `None` without samples.
    pub fn whole_paths_y_range_m(&self) -> Option<(f32, f32)> {
        self.serves
            .iter()
            .flat_map(|serve| &serve.trajectory.samples)
            .map(|s| s.position_m.y as f32)
            .fold(None, |range, y| {
                Some(range.map_or((y, y), |(lo, hi): (f32, f32)| (lo.min(y), hi.max(y))))
            })
    }

    /// Points of every path shown (every tenth sample), for cameras that frame the serves.
    pub fn path_points_m(&self) -> Vec<Vec3> {
        let mut points = Vec::new();
        for serve in &self.serves {
            let end = self.time_s.unwrap_or(f64::INFINITY);
            let samples = &serve.trajectory.samples;
            points.extend(
                samples
                    .iter()
                    .step_by(10)
                    .chain(samples.last())
                    .filter(|s| s.t_s <= end)
                    .map(|s| s.position_m.as_vec3()),
            );
        }
        points
    }
}
