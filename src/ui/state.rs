//! What the window keeps between runs ([`UiState`], saved as `window.toml` by
//! `crate::settings`): the serves, the view, the units, the panels' sizes.

use serde::{Deserialize, Serialize};

use super::*;
use crate::render::Layout;

/// Version of [`UiState`]'s file layout; a file of another version is kept
/// aside and defaults are used (`settings::load`).
/// (2: each serve keeps its own court, air, colour and visibility.)
pub const STATE_VERSION: u32 = 2;

/// How the serves are compared in the view.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct CompareSettings {
    /// Every visible serve in one view, or one pane per visible serve (up to four).
    pub layout: Layout,
    /// Split panes share one camera (moving one moves all), else each has its own.
    pub linked_cameras: bool,
    /// Show the comparison table.
    pub show_table: bool,
}

impl Default for CompareSettings {
    fn default() -> Self {
        Self {
            layout: Layout::Overlay,
            linked_cameras: true,
            show_table: true,
        }
    }
}

/// Sizes and switches of the panels.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PanelLayout {
    /// Width of the serve editor (points).
    pub editor_width: f32,
    /// Width of the readouts (points).
    pub readouts_width: f32,
    /// Height of the plots (points).
    pub plots_height: f32,
    /// Width of the service-window panel, docked beside the view (points).
    pub window_panel_width: f32,
    /// Show the plots.
    pub show_plots: bool,
    /// egui's dark theme (else light).
    pub dark_theme: bool,
    /// The window's inner size (logical points), restored at the next start.
    pub window_size: [f32; 2],
}

impl Default for PanelLayout {
    fn default() -> Self {
        Self {
            editor_width: 300.0,
            readouts_width: 250.0,
            plots_height: 170.0,
            window_panel_width: 290.0,
            show_plots: true,
            dark_theme: true,
            window_size: [1280.0, 800.0],
        }
    }
}

/// Everything the window remembers across runs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct UiState {
    /// File layout version ([`STATE_VERSION`]).
    pub version: u32,
    /// The serves, each with its own trail colour (by index).
    pub serves: Vec<ServeEdit>,
    /// The serve the editor and readouts are about, and the comparison is taken against.
    pub selected: usize,
    /// Overlay or split, cameras linked, the table.
    pub compare: CompareSettings,
    /// Screenshot size, file names.
    pub export: ExportSettings,
    /// Speed unit shown and typed.
    pub units: SpeedUnit,
    /// Camera.
    pub camera: OrbitPose,
    /// The named view the camera shows, lit in the top bar: broadcast on a first start, none
    /// once the user has moved the camera (and none for a file from before it was saved).
    #[serde(default)]
    pub view: Option<crate::render::ViewName>,
    /// Panels.
    pub layout: PanelLayout,
    /// Slow-motion rate (time and play state start fresh).
    pub playback: Playback,
    /// The service-window panel.
    pub window_panel: window_panel::WindowPanelState,
    /// Which serves the serve list and the placement panel show (server, number, side).
    pub filter: crate::analysis::placement::ServeFilter,
    /// The placement panel.
    pub placement: super::placement_panel::PlacementState,
    /// The figures for scale (the top bar's View menu).
    #[serde(default)]
    pub players: crate::players::PlayerSettings,
}

impl Default for UiState {
    fn default() -> Self {
        Self {
            version: STATE_VERSION,
            serves: vec![ServeEdit::default()],
            selected: 0,
            compare: CompareSettings::default(),
            export: ExportSettings::default(),
            units: SpeedUnit::default(),
            camera: OrbitPose::default(),
            view: Some(crate::render::ViewName::Broadcast),
            layout: PanelLayout::default(),
            playback: Playback::default(),
            window_panel: window_panel::WindowPanelState::default(),
            filter: Default::default(),
            placement: Default::default(),
            players: Default::default(),
        }
    }
}

/// The editor's width (points): its panel's resize range, and what the state file accepts.
pub const EDITOR_WIDTH: (f32, f32) = (240.0, 420.0);
/// The readouts' width (points).
pub const READOUTS_WIDTH: (f32, f32) = (200.0, 340.0);
/// The service-window panel's width (points).
pub const WINDOW_PANEL_WIDTH: (f32, f32) = (250.0, 420.0);
/// The plots' height (points).
pub const PLOTS_HEIGHT: (f32, f32) = (110.0, 400.0);
/// The window's saved inner size (points, each side).
pub const WINDOW_SIDE: (f32, f32) = (100.0, 16384.0);

/// `Err` naming `field`, its value and its range unless `value` is within `[lo, hi]` (a NaN
/// never is).
fn within(field: &str, value: f64, (lo, hi): (f64, f64)) -> Result<(), String> {
    if value >= lo && value <= hi {
        Ok(())
    } else {
        Err(format!(
            "{field}: {} is out of range; accepted {} to {}",
            crate::physics::error::readable(value),
            crate::physics::error::readable(lo),
            crate::physics::error::readable(hi)
        ))
    }
}

fn wide((lo, hi): (f32, f32)) -> (f64, f64) {
    (f64::from(lo), f64::from(hi))
}

impl UiState {
    /// Checks every field a state file sets as strictly as a serve file: each serve as a
    /// serve-set file would be read, and the camera, rates, sizes and grid within their
    /// ranges (a NaN or a huge number used to reach the view: a blank view, "NaN s", a
    /// gigabyte). The first field out of range, with its range.
    pub fn check(&self) -> Result<(), String> {
        for (i, serve) in self.serves.iter().enumerate() {
            serve
                .to_set_serve()
                .resolve()
                .map_err(|e| format!("serves[{i}] ({}): {e}", serve.name))?;
        }
        let c = &self.camera;
        let quarter_turn = std::f64::consts::FRAC_PI_2;
        within("camera.yaw_rad", f64::from(c.yaw_rad), (-1e3, 1e3))?;
        within(
            "camera.pitch_rad",
            f64::from(c.pitch_rad),
            (-quarter_turn, quarter_turn),
        )?;
        within("camera.distance_m", f64::from(c.distance_m), (0.1, 1000.0))?;
        within("camera.fov_y_rad", f64::from(c.fov_y_rad), (0.01, 3.0))?;
        for (axis, v) in ["x", "y", "z"].iter().zip(c.target_m) {
            within(
                &format!("camera.target_m.{axis}"),
                f64::from(v),
                (-1000.0, 1000.0),
            )?;
        }
        within("playback.rate", self.playback.rate, (0.01, 1.0))?;
        self.players.check(|field| format!("players.{field}"))?;
        // Panel sizes are what egui measured, a fraction of a point either side of their
        // ranges at some scale factors: finite ones are brought into range ([`Self::sanitized`]),
        // others refused.
        let l = &self.layout;
        let any_panel = (0.0, 1e5);
        within("layout.editor_width", f64::from(l.editor_width), any_panel)?;
        within(
            "layout.readouts_width",
            f64::from(l.readouts_width),
            any_panel,
        )?;
        within("layout.plots_height", f64::from(l.plots_height), any_panel)?;
        within(
            "layout.window_panel_width",
            f64::from(l.window_panel_width),
            any_panel,
        )?;
        for (side, v) in ["width", "height"].iter().zip(l.window_size) {
            within(
                &format!("layout.window_size.{side}"),
                f64::from(v),
                wide(WINDOW_SIDE),
            )?;
        }
        let e = &self.export;
        let fps = crate::snapshot::FPS_RANGE;
        within(
            "export.fps",
            f64::from(e.fps),
            (f64::from(*fps.start()), f64::from(*fps.end())),
        )?;
        let min_px = f64::from(super::export_panel::MIN_SCREENSHOT_PX);
        let max_px = super::export_panel::MAX_SCREENSHOT_PX.map(f64::from);
        within(
            "export.size_px.width",
            f64::from(e.size_px[0]),
            (min_px, max_px[0]),
        )?;
        within(
            "export.size_px.height",
            f64::from(e.size_px[1]),
            (min_px, max_px[1]),
        )?;
        within("export.every_ms", f64::from(e.every_ms), (1.0, 10_000.0))?;
        let (lo, hi) = crate::analysis::window::GRID_RANGE;
        within(
            "window_panel.grid",
            self.window_panel.grid as f64,
            (lo as f64, hi as f64),
        )?;
        let sweep = &self.window_panel.sweep;
        let as_f64 = |(lo, hi): (usize, usize)| (lo as f64, hi as f64);
        let steps = super::sweep_panel::choice_range(&super::sweep_panel::STEP_CHOICES);
        within(
            "window_panel.sweep.steps",
            sweep.steps as f64,
            as_f64(steps),
        )?;
        for (name, axis) in [("x", &sweep.x), ("y", &sweep.y)] {
            for (end, v) in [("lo", axis.lo), ("hi", axis.hi)] {
                within(
                    &format!("window_panel.sweep.{name}.{end}"),
                    v,
                    super::sweep_panel::AXIS_RANGE,
                )?;
            }
        }
        let c = &self.window_panel.consistency;
        let max = crate::analysis::scatter::SIGMA_MAX;
        for (name, v, hi) in [
            (
                "sigma_elevation_deg",
                c.sigma_elevation_deg,
                max.elevation_deg,
            ),
            ("sigma_azimuth_deg", c.sigma_azimuth_deg, max.azimuth_deg),
            ("sigma_speed_kmh", c.sigma_speed_kmh, max.speed_kmh),
            ("sigma_spin_rpm", c.sigma_spin_rpm, max.spin_rpm),
        ] {
            within(&format!("window_panel.consistency.{name}"), v, (0.0, hi))?;
        }
        let samples = super::sweep_panel::choice_range(&super::consistency_panel::SAMPLE_CHOICES);
        within(
            "window_panel.consistency.samples",
            c.samples as f64,
            as_f64(samples),
        )?;
        Ok(())
    }

    /// Repairs what a hand-edited file could break: no serves, a selection past the end,
    /// too many serves.
    pub fn sanitized(mut self) -> Self {
        if self.serves.is_empty() {
            self.serves.push(ServeEdit::default());
        }
        self.serves.truncate(MAX_SERVES);
        for serve in &mut self.serves {
            serve.conditions = std::mem::take(&mut serve.conditions).completed();
        }
        // The defaults before issue 20 were relative to wherever the program was started: they
        // become the user folder's.
        let fresh = super::ExportSettings::default();
        if self.export.directory.trim() == "." {
            self.export.directory = fresh.directory;
        }
        if self.export.set_path.trim() == "serves.toml" {
            self.export.set_path = fresh.set_path;
        }
        let l = &mut self.layout;
        l.editor_width = l.editor_width.clamp(EDITOR_WIDTH.0, EDITOR_WIDTH.1);
        l.readouts_width = l.readouts_width.clamp(READOUTS_WIDTH.0, READOUTS_WIDTH.1);
        l.plots_height = l.plots_height.clamp(PLOTS_HEIGHT.0, PLOTS_HEIGHT.1);
        l.window_panel_width = l
            .window_panel_width
            .clamp(WINDOW_PANEL_WIDTH.0, WINDOW_PANEL_WIDTH.1);
        self.selected = self.selected.min(self.serves.len() - 1);
        self
    }

    /// The serves as the simulation takes them.
    pub fn named_serves(&self) -> Vec<NamedServe> {
        self.serves.iter().map(ServeEdit::to_named).collect()
    }

    /// The indices of the visible serves, in list order.
    pub fn visible(&self) -> Vec<usize> {
        (0..self.serves.len())
            .filter(|&i| self.serves[i].visible)
            .collect()
    }

    /// The serve whose court a pane showing serves `shown` draws: the selected serve when
    /// it is shown, else the first shown (one court per pane; the scene and the legend's note
    /// on whose court it is both ask here).
    pub fn court_serve(&self, shown: &[usize]) -> Option<usize> {
        crate::compose::court_serve(shown, Some(self.selected))
    }

    /// How serve `i`'s court looks (its surface's colours), if there is such a serve.
    pub fn surface_look(&self, i: usize) -> Option<crate::render::SurfaceLook> {
        self.serves
            .get(i)
            .map(|s| crate::render::SurfaceLook::of_preset(s.conditions.surface))
    }

    /// The serves each pane of the view shows: one pane with every visible serve, or in
    /// split one pane per visible serve: the first four, the last of them given to the
    /// selected serve when it is visible and later in the list (the one being edited is
    /// always on screen).
    pub fn pane_groups(&self) -> Vec<Vec<usize>> {
        crate::compose::pane_groups(self.compare.layout, &self.visible(), Some(self.selected))
    }

    /// The set as a serve-set file holds it.
    pub fn serve_set(&self) -> crate::serve_set::ServeSet {
        crate::serve_set::ServeSet {
            serves: self.serves.iter().map(ServeEdit::to_set_serve).collect(),
        }
    }
}
