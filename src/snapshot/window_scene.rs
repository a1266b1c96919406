//! The scene of the window's 3D view, shared by the window's frames and its screenshots:
//! the newest simulation result of the serves a pane shows, in their colours, on the court of
//! the selected serve, with the service window's landing cloud.

use crate::render::{Scene, SceneServe, SurfaceLook};
use crate::ui::consistency_panel::scatter_cloud;
use crate::ui::window_panel::{landing_cloud, AnalysisTab};
use crate::ui::SpinLabUi;

/// The scene of the newest result for serves `shown` at playback time `time_s`, seen in the
/// named view `view` (the pane's): on the selected serve's court when it is shown, else the
/// first shown serve's.
pub fn window_scene<'a>(
    ui: &'a SpinLabUi,
    shown: &[usize],
    view: Option<crate::render::ViewName>,
    time_s: f64,
) -> Scene<'a> {
    let serves = ui
        .trajectories()
        .into_iter()
        .filter(|(i, _)| shown.contains(i))
        .map(|(i, trajectory)| SceneServe {
            trajectory,
            colour_srgb: ui.state.serves[i].colour_srgb,
            ball_radius_m: ui
                .shown
                .results
                .as_ref()
                .and_then(|r| r.serves.get(i))
                .map_or(0.0335, |s| s.ball_radius_m as f32),
            tracked_m: tracked_marks(ui, i),
        })
        .collect();
    // The serve whose court is drawn (the selected one where it is shown): its surface, its
    // server.
    let court_serve = ui.state.court_serve(shown);
    let surface = court_serve
        .and_then(|i| ui.state.surface_look(i))
        .unwrap_or(SurfaceLook::Hard);
    let mut scene = Scene::new(surface, serves, Some(time_s));
    let players = ui
        .state
        .players
        .players_for(court_serve.and_then(|i| ui.trajectory(i)));
    scene.dress_for(view == Some(crate::render::ViewName::Call), players);
    // The landing cloud of the analysis tab shown (the service window's map, or the
    // Consistency tab's sampled launches), in the panes that show the selected serve.
    let panel = &ui.state.window_panel;
    if panel.open && shown.contains(&ui.state.selected) {
        match panel.tab {
            AnalysisTab::Window if panel.show_cloud => {
                if let Some((window, _, _)) = ui.service_window() {
                    scene.landing_cloud = landing_cloud(window, CLOUD_MAX_DOTS);
                }
            }
            AnalysisTab::Consistency if panel.consistency.show_cloud => {
                let scatter = ui.shown.scatter.as_ref();
                if let Some(Ok(scatter)) = scatter.map(|r| &r.scatter) {
                    scene.landing_cloud = scatter_cloud(scatter, CLOUD_MAX_DOTS);
                }
            }
            _ => {}
        }
    }
    scene
}

/// The tracked points of window serve `index`, as markers.
pub fn tracked_marks(ui: &SpinLabUi, index: usize) -> crate::render::TrackedMarks {
    ui.state
        .serves
        .get(index)
        .and_then(|s| s.tracked.as_ref())
        .map_or([None; 4], super::tracked_points_m)
}

/// The most landing-cloud dots drawn (every k-th launch of the map beyond that).
const CLOUD_MAX_DOTS: usize = 6000;
