//! Headless pictures: simulate the serves, build the scene, render it offscreen with
//! [`crate::render`], optionally draw the egui panels on top in a second pass, and write a
//! PNG atomically.
//!
//! Uses `physics` directly (no simulation thread) so a snapshot is deterministic. This is
//! the one place that composes egui with the 3D picture headlessly; `render` itself knows
//! nothing of egui.

pub mod bench;
mod frames;
mod overlay;
mod panes;
pub mod png;
pub mod sequence_job;
pub mod shot_thread;
mod snapshotter;
mod window_scene;
mod window_shot;
pub mod window_ui;

use crate::serve_set::ColouredServe;
use glam::Vec3;

use crate::physics::surface::SurfacePreset;
use crate::physics::Stepping;
use crate::physics::{self, Trajectory};
use crate::render::{palette, Camera, RenderError, Scene, SceneServe, SurfaceLook, ViewName};
use crate::serve_file::NamedServe;

pub use crate::render::layout::{pane_rects_px, Layout, MAX_SPLIT_PANES};
pub use overlay::{encode_egui_pass, EguiFrame, ServeRow};
pub use panes::{plan_panes, PanePlan};
pub use png::write_png_atomic;
pub use snapshotter::Snapshotter;
pub use window_scene::window_scene;
pub use window_shot::{render_view, window_screenshot};

/// What can go wrong making a snapshot.
#[derive(Debug, thiserror::Error)]
pub enum SnapshotError {
    /// The requested size is zero or larger than the device draws (a usage error).
    #[error("--size {width_px}x{height_px}: {reason}")]
    Size {
        /// Width (px).
        width_px: u32,
        /// Height (px).
        height_px: u32,
        /// Why it cannot be drawn.
        reason: String,
    },
    /// A serve could not be resolved (a preset or file).
    #[error("{0}")]
    Serve(String),
    /// The request was refused before any work: a folder that holds files SpinLab did not
    /// write (a usage error).
    #[error("{0}")]
    Refused(String),
    /// Stopped on request (Ctrl+C) with nothing half-written.
    #[error("{0}")]
    Interrupted(String),
    /// A serve could not be simulated.
    #[error("serve '{name}': {source}")]
    Simulation {
        /// The serve's name.
        name: String,
        /// Why.
        #[source]
        source: physics::SimError,
    },
    /// The renderer failed (no adapter, readback).
    #[error(transparent)]
    Render(RenderError),
    /// The PNG could not be written.
    #[error("cannot write {path}: {detail}")]
    Write {
        /// The file asked for.
        path: String,
        /// Why.
        detail: String,
    },
}

impl From<RenderError> for SnapshotError {
    fn from(error: RenderError) -> Self {
        match error {
            RenderError::Size {
                width_px,
                height_px,
                reason,
            } => SnapshotError::Size {
                width_px,
                height_px,
                reason,
            },
            other => SnapshotError::Render(other),
        }
    }
}

impl SnapshotError {
    /// Whether the error is the user's request (exit 2) rather than the system's.
    pub fn is_usage(&self) -> bool {
        matches!(self, SnapshotError::Size { .. } | SnapshotError::Refused(_))
    }
}

/// A serve ready to draw: its name, trajectory and colours.
#[derive(Clone, Debug)]
pub struct SimulatedServe {
    /// Preset or file name.
    pub name: String,
    /// The simulated path.
    pub trajectory: Trajectory,
    /// Trail colour (sRGB 0xRRGGBB).
    pub colour_srgb: u32,
    /// The ball's radius (m).
    pub ball_radius_m: f64,
    /// The court surface's name for legends (`clay`, `custom (clay)`).
    pub surface_name: String,
    /// The surface preset the court is drawn as (see [`NamedServe::court`]).
    pub court: SurfacePreset,
    /// The model in a few words for legends ("validated model", "seed model").
    pub model_name: String,
    /// The tracked points (impact, net crossing, bounce, return contact) drawn beside the
    /// path as markers (m): none for a serve made by hand.
    pub tracked_m: crate::render::TrackedMarks,
}

impl SimulatedServe {
    /// This serve as the renderer draws it.
    pub fn scene_serve(&self) -> SceneServe<'_> {
        SceneServe {
            trajectory: &self.trajectory,
            colour_srgb: self.colour_srgb,
            ball_radius_m: self.ball_radius_m as f32,
            tracked_m: self.tracked_m,
        }
    }
}

/// The scene of `serves` on `surface`, with the balls at `time_s` (or at their ends).
pub fn scene_of<'a>(
    serves: &'a [SimulatedServe],
    surface: SurfaceLook,
    time_s: Option<f64>,
) -> Scene<'a> {
    Scene::new(
        surface,
        serves.iter().map(SimulatedServe::scene_serve).collect(),
        time_s,
    )
}

/// Simulates each serve under its own model, giving each the next trail colour.
pub fn simulate_serves(serves: &[NamedServe]) -> Result<Vec<SimulatedServe>, SnapshotError> {
    let coloured: Vec<ColouredServe> = serves
        .iter()
        .enumerate()
        .map(|(i, s)| ColouredServe {
            serve: s.clone(),
            colour_srgb: palette::trail_colour_srgb(i),
            tracked: None,
        })
        .collect();
    simulate_coloured(&coloured)
}

/// Simulates each serve under its own model, in the colour given with it (a serve set's).
pub fn simulate_coloured(serves: &[ColouredServe]) -> Result<Vec<SimulatedServe>, SnapshotError> {
    serves
        .iter()
        .map(|coloured| {
            let serve = &coloured.serve;
            let trajectory = physics::simulate(&serve.spec, &serve.model).map_err(|source| {
                SnapshotError::Simulation {
                    name: serve.name.clone(),
                    source,
                }
            })?;
            Ok(SimulatedServe {
                name: serve.name.clone(),
                trajectory,
                colour_srgb: coloured.colour_srgb,
                ball_radius_m: serve.model.ball.radius_m,
                surface_name: surface_label(
                    serve.model.surface.name != serve.court.name(),
                    serve.court,
                ),
                court: serve.court,
                model_name: model_name(&serve.model),
                tracked_m: coloured
                    .tracked
                    .as_ref()
                    .map(tracked_points_m)
                    .unwrap_or_default(),
            })
        })
        .collect()
}

/// A tracked serve's points as markers are drawn (m): the impact, the net crossing, the
/// bounce and the return contact, those recorded.
pub fn tracked_points_m(tracked: &crate::tracking::TrackedServe) -> crate::render::TrackedMarks {
    [
        Some(tracked.impact_m),
        tracked.net_m,
        tracked.bounce_m,
        tracked.return_m,
    ]
    .map(|p| p.map(|p| p.as_vec3()))
}

/// A serve's surface as a legend names it: its court's preset, or `custom (clay)` for a
/// custom surface made from that preset.
pub(crate) fn surface_label(custom: bool, court: SurfacePreset) -> String {
    let court = court.name();
    if custom {
        format!("custom ({court})")
    } else {
        court.to_string()
    }
}

/// The model in a few words: "seed model" for the seed program's, else "validated model".
pub fn model_name(model: &crate::physics::Model) -> String {
    match model.stepping {
        Stepping::Seed => "seed model".into(),
        _ => "validated model".into(),
    }
}

/// Where the picture is seen from.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ViewChoice {
    /// A named view, framed to the serves.
    Named(ViewName),
    /// An explicit camera.
    Camera(Camera),
}

/// What to draw.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SnapshotOptions {
    /// Image size (px).
    pub size_px: [u32; 2],
    /// The view.
    pub view: ViewChoice,
    /// Playback time (s); `None` for the whole paths.
    pub time_s: Option<f64>,
    /// Draw the egui panels on top.
    pub ui: bool,
    /// All serves in one view, or one pane per serve.
    pub layout: Layout,
    /// A legend over the 3D view: each serve's colour, name and call (in split, one per pane).
    pub legend: bool,
    /// Named views frame the whole paths even when `time_s` cuts them short, so that the
    /// frames of a replay share one camera (a still frames the path drawn so far).
    pub frame_whole_paths: bool,
    /// The unit of the speeds in legends and panels (the window's choice; km/h otherwise).
    pub speed_unit: crate::ui::units::SpeedUnit,
    /// The figures for scale (not drawn unless asked: `--players`).
    pub players: crate::players::PlayerSettings,
    /// A caption along the foot of the picture: the time and the first serve's ball speed
    /// and height then ([`caption_text`]); for replays (`--caption`).
    pub caption: bool,
}

/// The caption of a replay frame at `time_s` for `trajectory` (the first serve's): "t 0.213 s
/// · 172 km/h · height 1.23 m", in `unit` and its lengths.
pub fn caption_text(
    trajectory: &crate::physics::Trajectory,
    time_s: f64,
    unit: crate::ui::units::SpeedUnit,
) -> String {
    match trajectory.state_at(time_s) {
        Some(s) => format!(
            "t {time_s:.3} s  ·  {}  ·  height {}",
            unit.format(s.velocity_mps.length()),
            unit.lengths().height(s.position_m.z)
        ),
        None => format!("t {time_s:.3} s"),
    }
}

impl Default for SnapshotOptions {
    fn default() -> Self {
        Self {
            size_px: [1280, 720],
            view: ViewChoice::Named(ViewName::Broadcast),
            time_s: None,
            ui: false,
            layout: Layout::Overlay,
            legend: false,
            frame_whole_paths: false,
            speed_unit: crate::ui::units::SpeedUnit::Kmh,
            players: crate::players::PlayerSettings {
                shown: false,
                ..Default::default()
            },
            caption: false,
        }
    }
}

/// A finished picture.
#[derive(Clone, Debug)]
pub struct Picture {
    /// Size (px).
    pub size_px: [u32; 2],
    /// sRGB RGBA bytes, rows top first.
    pub rgba: Vec<u8>,
    /// The camera it was drawn with (to project world points in tests).
    pub camera: Camera,
    /// The rectangle the 3D scene fills (x, y, width, height, px): the whole picture, or
    /// the part right of the UI panel (in split, the first pane's).
    pub viewport_px: [u32; 4],
    /// Every pane's rectangle and camera (one in the overlay layout).
    pub panes: Vec<([u32; 4], Camera)>,
}

impl Picture {
    /// Where a world point lands in the picture (px from the top left), through the camera
    /// and viewport it was drawn with; `None` behind the eye.
    pub fn pixel_of(&self, world_m: Vec3) -> Option<glam::Vec2> {
        let [x, y, w, h] = self.viewport_px;
        self.camera
            .pixel_of(world_m, [w, h])
            .map(|p| p + glam::Vec2::new(x as f32, y as f32))
    }

    /// The RGB of pixel (x, y), or `None` outside the picture.
    pub fn rgb_at(&self, x: u32, y: u32) -> Option<[u8; 3]> {
        if x >= self.size_px[0] || y >= self.size_px[1] {
            return None;
        }
        let i = ((y * self.size_px[0] + x) * 4) as usize;
        Some([self.rgba[i], self.rgba[i + 1], self.rgba[i + 2]])
    }
}

/// Checks a requested size before any device is opened: zero is never drawable, and no
/// picture has more pixels than [`crate::render::MAX_PICTURE_PX`] holds, whatever its shape.
pub fn check_picture_size(size_px: [u32; 2]) -> Result<(), SnapshotError> {
    let refuse = |reason: String| {
        Err(SnapshotError::Size {
            width_px: size_px[0],
            height_px: size_px[1],
            reason,
        })
    };
    if size_px[0] == 0 || size_px[1] == 0 {
        return refuse("width and height must be at least 1 px".into());
    }
    let pixels = u64::from(size_px[0]) * u64::from(size_px[1]);
    let [w, h] = crate::render::MAX_PICTURE_PX;
    if pixels > u64::from(w) * u64::from(h) {
        // A 9000x9000 picture took 33 s and 3.6 GB here, 11000x11000 5.2 GB.
        return refuse(format!(
            "{pixels} pixels; accepted at most {w}x{h} = {} (the window's screenshots too)",
            u64::from(w) * u64::from(h)
        ));
    }
    Ok(())
}

/// The whole headless path: simulate, open a device, draw, write `path` atomically.
pub fn snapshot_to_file(
    serves: &[NamedServe],
    options: &SnapshotOptions,
    path: &std::path::Path,
) -> Result<Picture, SnapshotError> {
    check_picture_size(options.size_px)?;
    let simulated = simulate_serves(serves)?;
    let mut snapshotter = Snapshotter::new()?;
    let picture = snapshotter.render(&simulated, options)?;
    write_png_atomic(path, &picture)?;
    Ok(picture)
}

/// The latest end of `serves`' paths (s): how long a replay of them lasts.
pub fn replay_end_s(serves: &[SimulatedServe]) -> f64 {
    serves
        .iter()
        .map(|s| s.trajectory.end.t_s)
        .fold(0.0, f64::max)
}

pub use frames::{snapshot_frames, FPS_RANGE, FRAMES_MANIFEST};
