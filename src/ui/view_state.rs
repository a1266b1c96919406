//! What the window shows beyond its saved state ([`ViewState`]): the cameras, the newest
//! simulation result and service-window map, the aim mode, and the serves last sent. One
//! cloneable value, so that a screenshot copies the window's picture whole, with no list of
//! fields to keep in step.

use std::sync::Arc;

use glam::Vec3;

use super::{egui_colour, CameraRig, CompareSettings, UiState};
use crate::physics::Trajectory;
use crate::render::{Camera, Layout, ViewName};
use crate::serve_file::NamedServe;
use crate::sim::analysis::WindowResult;
use crate::sim::SimResult;

/// The shown part of the window.
#[derive(Clone)]
pub struct ViewState {
    /// The camera and its transitions (every pane's while the cameras are linked).
    pub rig: CameraRig,
    /// Each split pane's own camera while the cameras are free.
    pub pane_rigs: Vec<CameraRig>,
    /// The newest simulation result received.
    pub results: Option<Arc<SimResult>>,
    /// The newest service-window map received.
    pub window: Option<Arc<WindowResult>>,
    /// The newest sweep received.
    pub sweep: Option<Arc<crate::sim::analysis::SweepResult>>,
    /// The newest scatter received.
    pub scatter: Option<Arc<crate::sim::analysis::ScatterResult>>,
    /// Clicking the court aims the selected serve there (also Ctrl + click).
    pub aim_mode: bool,
    /// The serves last handed to the simulation, to tell when to send again.
    pub(super) last_sent: Option<Vec<NamedServe>>,
}

impl ViewState {
    /// Nothing simulated yet, seen through `rig`.
    pub fn new(rig: CameraRig) -> Self {
        Self {
            rig,
            pane_rigs: Vec::new(),
            results: None,
            window: None,
            sweep: None,
            scatter: None,
            aim_mode: false,
            last_sent: None,
        }
    }

    /// This state with every camera standing still where it is (a screenshot's).
    pub fn still(&self) -> Self {
        let still = |rig: &CameraRig| CameraRig {
            goal: None,
            ..rig.clone()
        };
        Self {
            rig: still(&self.rig),
            pane_rigs: self.pane_rigs.iter().map(still).collect(),
            ..self.clone()
        }
    }

    /// The rig that moves pane `pane`'s camera: the shared one while linked (or not split, as
    /// `compare` says).
    pub fn rig_of_pane(&mut self, compare: &CompareSettings, pane: usize) -> &mut CameraRig {
        if !free_cameras(compare) {
            return &mut self.rig;
        }
        while self.pane_rigs.len() <= pane {
            self.pane_rigs.push(CameraRig::at(self.rig.pose));
        }
        &mut self.pane_rigs[pane]
    }

    /// The rig that moves pane `pane`'s camera: its own with free cameras in Split, else the
    /// shared one.
    fn pane_rig(&self, compare: &CompareSettings, pane: usize) -> &CameraRig {
        match self.pane_rigs.get(pane) {
            Some(rig) if free_cameras(compare) => rig,
            _ => &self.rig,
        }
    }

    /// The camera of pane `pane`.
    pub fn pane_camera(&self, compare: &CompareSettings, pane: usize) -> Camera {
        self.pane_rig(compare, pane).camera()
    }

    /// The named view pane `pane`'s camera is at (or moving to), if any.
    pub fn pane_view(&self, compare: &CompareSettings, pane: usize) -> Option<ViewName> {
        self.pane_rig(compare, pane).view
    }

    /// Whether the shown map is for another version of `serve` than the current one.
    pub fn is_stale(&self, serve: &NamedServe) -> bool {
        self.window.as_ref().is_some_and(|w| &w.serve != serve)
    }
}

/// Whether each split pane has a camera of its own.
fn free_cameras(compare: &CompareSettings) -> bool {
    compare.layout == Layout::Split && !compare.linked_cameras
}

/// The window as a panel that only reads it sees it: the saved state and what is shown
/// (the readouts, the plots, the comparison take this, not the whole UI).
#[derive(Clone, Copy)]
pub struct Seen<'a> {
    /// What persists: the serves, the selection, the units, the playback.
    pub state: &'a UiState,
    /// What is shown: results, cameras, the map.
    pub shown: &'a ViewState,
}

impl<'a> Seen<'a> {
    /// The simulated trajectory of serve `index`, once there is one.
    pub fn trajectory(&self, index: usize) -> Option<&'a Trajectory> {
        self.shown
            .results
            .as_ref()?
            .serves
            .get(index)?
            .trajectory
            .as_ref()
            .ok()
    }

    /// Every simulated trajectory of a visible serve, with its serve index.
    pub fn trajectories(&self) -> Vec<(usize, &'a Trajectory)> {
        self.state
            .visible()
            .into_iter()
            .filter_map(|i| self.trajectory(i).map(|t| (i, t)))
            .collect()
    }

    /// The colour of serve `index` as egui draws it.
    pub fn colour_of(&self, index: usize) -> egui::Color32 {
        let srgb = self
            .state
            .serves
            .get(index)
            .map_or(crate::render::palette::trail_colour_srgb(index), |s| {
                s.colour_srgb
            });
        egui_colour(srgb)
    }

    /// The end of the longest path (s), for the timeline.
    pub fn end_time_s(&self) -> f64 {
        self.trajectories()
            .iter()
            .map(|(_, t)| t.end.t_s)
            .fold(0.0, f64::max)
    }

    /// Points along every path, for framing the named views.
    pub fn path_points_m(&self) -> Vec<Vec3> {
        let mut points = Vec::new();
        for (_, t) in self.trajectories() {
            points.extend(
                t.samples
                    .iter()
                    .step_by(10)
                    .chain(t.samples.last())
                    .map(|s| s.position_m.as_vec3()),
            );
        }
        points
    }
}
