//! The window's screenshots: with the panels (the whole window laid out off-screen,
//! [`super::window_ui`]) or the 3D view alone, in the window's own panes and cameras.

use super::panes::PanePlan;
use super::{
    check_picture_size, surface_label, window_ui, write_png_atomic, Picture, SimulatedServe,
    SnapshotError, SnapshotOptions, Snapshotter, ViewChoice,
};

/// The window's view as a screenshot, drawn off-screen at `request.size_px` whatever the
/// window's size, written atomically: with the panels, the whole window's UI laid out at
/// that size ([`window_ui::render_window`]); else the 3D view alone ([`render_view`]).
pub fn window_screenshot(
    snapshotter: &mut Snapshotter,
    ui: &crate::ui::SpinLabUi,
    request: &crate::ui::ScreenshotRequest,
) -> Result<Picture, SnapshotError> {
    let picture = if request.with_panels {
        window_ui::render_window(snapshotter, ui, request.size_px)?
    } else {
        render_view(snapshotter, ui, request.size_px)?
    };
    write_png_atomic(&request.path, &picture)?;
    Ok(picture)
}

/// The window's 3D view alone: the visible serves as last simulated, in their colours, laid
/// out as the window shows them (overlay or split) with the window's cameras at its playback
/// time, with a legend per pane, at `size_px`.
pub fn render_view(
    snapshotter: &mut Snapshotter,
    ui: &crate::ui::SpinLabUi,
    size_px: [u32; 2],
) -> Result<Picture, SnapshotError> {
    check_picture_size(size_px)?;
    // The window's panes ([`crate::compose`], through its state), each serve once.
    let groups = ui.state.pane_groups();
    let mut shown: Vec<usize> = Vec::new();
    for &i in groups.iter().flatten() {
        if !shown.contains(&i) {
            shown.push(i);
        }
    }
    // The serves with a path to draw, and where each window serve is among them.
    let mut at: Vec<Option<usize>> = vec![None; ui.state.serves.len()];
    let mut serves: Vec<SimulatedServe> = Vec::new();
    for &i in &shown {
        let Some(result) = ui.shown.results.as_ref().and_then(|r| r.serves.get(i)) else {
            continue;
        };
        let (Ok(trajectory), Some(edit)) = (result.trajectory.as_ref(), ui.state.serves.get(i))
        else {
            continue;
        };
        at[i] = Some(serves.len());
        serves.push(SimulatedServe {
            name: edit.name.clone(),
            trajectory: trajectory.clone(),
            colour_srgb: edit.colour_srgb,
            ball_radius_m: result.ball_radius_m,
            surface_name: surface_label(
                edit.conditions.custom_surface.is_some(),
                edit.conditions.surface,
            ),
            court: edit.conditions.surface,
            tracked_m: super::window_scene::tracked_marks(ui, i),
            model_name: if edit.seed_stepping {
                "seed model".into()
            } else {
                "validated model".into()
            },
        });
    }
    let position = |i: usize| at.get(i).copied().flatten();
    let plans: Vec<PanePlan> = groups
        .iter()
        .enumerate()
        .map(|(pane, group)| PanePlan {
            serves: group.iter().filter_map(|&i| position(i)).collect(),
            court_serve: ui.state.court_serve(group).and_then(position),
            camera: Some(ui.pane_camera(pane)),
        })
        .collect();
    let options = SnapshotOptions {
        size_px,
        view: ViewChoice::Camera(ui.shown.rig.camera()),
        time_s: Some(ui.state.playback.time_s),
        ui: false,
        layout: ui.state.compare.layout,
        legend: true,
        frame_whole_paths: false,
        speed_unit: ui.state.units,
        players: ui.state.players,
        caption: false,
    };
    snapshotter.render_panes(&serves, &options, &plans)
}
