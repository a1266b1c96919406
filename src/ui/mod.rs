//! The window's egui panels: the serve list and editor (left), the readouts (right), the
//! comparison table, the plots and the timeline (bottom), the export window, and the 3D view
//! (centre, a texture the app draws into: one view of every visible serve, or split panes).
//!
//! This module edits [`ServeEdit`]s, [`Conditions`] and view state, and shows simulation
//! results. It must not step physics (the simulation thread does, see [`crate::sim`]), touch
//! wgpu or winit: the app hands it a texture id and asks it, each frame, which camera and
//! size the 3D view needs. So the whole UI runs in tests without a window (egui_kittest).

pub mod camera_rig;
pub mod command;
pub mod compare_table;
pub mod conditions;
pub mod consistency_panel;
mod edit_names;
pub mod editor;
pub mod export_panel;
pub mod file_dialogs;
pub mod loaded_serve;
pub mod mirror;
pub mod notice;
pub mod placement_panel;
pub mod plots;
pub mod readouts;
pub mod serve_edit;
pub mod serve_list;
mod serve_list_ops;
pub mod set_loading;
pub mod shortcuts;
mod state;
pub mod sweep_panel;
pub mod timeline;
mod top_bar;
pub mod undo;
pub mod units;
pub mod value_slider;
pub mod view;
mod view_request;
pub mod view_state;
pub mod window_panel;

use std::sync::Arc;

use crate::physics::Trajectory;
use crate::render::{palette, Camera};
use crate::serve_file::NamedServe;
use crate::sim::SimResult;

pub use camera_rig::{CameraRig, OrbitPose};
pub use command::{Command, Commands};
pub use export_panel::{ExportSettings, ExportWindow, ScreenshotRequest};
pub use notice::Notice;
pub use serve_edit::{Conditions, ServeEdit};
pub use state::{CompareSettings, PanelLayout, UiState, STATE_VERSION};
pub use timeline::Playback;
pub use undo::{History, UndoStack};
pub use units::SpeedUnit;
pub use view_request::{PaneRequest, ViewImage, ViewRequest};

/// The most serves in the list.
pub const MAX_SERVES: usize = crate::serve_set::MAX_SET_SERVES;

/// An sRGB 0xRRGGBB colour as egui draws it.
pub fn egui_colour(srgb: u32) -> egui::Color32 {
    let [r, g, b] = palette::srgb_bytes(srgb);
    egui::Color32::from_rgb(r, g, b)
}

/// The UI: persisted state plus what lives only while the window is open, each part in a
/// room of its own. A panel is lent only the parts it edits (see [`Self::ui`]) and asks for
/// anything further with a [`Command`], carried out in [`Self::apply`].
pub struct SpinLabUi {
    /// What persists.
    pub state: UiState,
    /// What the window shows beyond the saved state: cameras, results, the map, the aim mode.
    /// A screenshot clones it whole ([`Self::screenshot_copy`]).
    pub shown: view_state::ViewState,
    /// Every edit of the serve list, for Undo (Ctrl+Z) and Redo (Ctrl+Shift+Z, Ctrl+Y).
    pub undo: UndoStack,
    /// The message for the user (e.g. the settings file was replaced), until dismissed.
    pub notice: Notice,
    /// The export window, and the screenshot asked for.
    pub export: ExportWindow,
    /// Shortcut help shown.
    pub show_help: bool,
    /// The user asked to quit (Ctrl+Q); the app saves and closes.
    pub quit_requested: bool,
    /// The service window and click-to-aim: requests for the analysis thread and the panel's
    /// own state (its texture, the aim being solved).
    pub analysis: window_panel::AnalysisLink,
    /// A serve set being read for Load, off the UI thread.
    pub loading: Option<set_loading::PendingLoad>,
    /// The file dialog of Load, Save as or the export folder, while one is open.
    pub dialogs: file_dialogs::FileDialogs,
    /// What the view asked for last frame.
    last_view: Option<ViewRequest>,
    /// The layout (overlay, split with how many panes) the named view was last framed for.
    framed_for: Option<(crate::render::Layout, usize)>,
}

impl SpinLabUi {
    /// A UI showing `state`.
    pub fn new(state: UiState) -> Self {
        let state = state.sanitized();
        Self {
            shown: view_state::ViewState::new(CameraRig {
                view: state.view,
                ..CameraRig::at(state.camera)
            }),
            undo: UndoStack::default(),
            state,
            notice: Notice::default(),
            export: ExportWindow::default(),
            show_help: false,
            quit_requested: false,
            analysis: window_panel::AnalysisLink::default(),
            loading: None,
            dialogs: file_dialogs::FileDialogs::default(),
            last_view: None,
            framed_for: None,
        }
    }

    /// The serves to simulate, if they changed since the last call (the first call always
    /// returns them).
    pub fn take_changed_serves(&mut self) -> Option<Vec<NamedServe>> {
        let serves = self.state.named_serves();
        if self.shown.last_sent.as_ref() == Some(&serves) {
            return None;
        }
        self.shown.last_sent = Some(serves.clone());
        Some(serves)
    }

    /// Swaps in a new result (an older generation than the one shown is ignored).
    pub fn set_results(&mut self, result: Arc<SimResult>) {
        let newer = self
            .shown
            .results
            .as_ref()
            .is_none_or(|old| result.generation >= old.generation);
        if newer {
            self.shown.results = Some(result);
        }
    }

    /// Takes a result of the analysis thread: a map is shown; an aim moves the serve it was
    /// for (undoable), or says why it cannot.
    pub fn set_analysis(&mut self, result: crate::sim::analysis::AnalysisResult) {
        use crate::sim::analysis::AnalysisResult;
        match result {
            AnalysisResult::Window(w) => {
                let newer = self
                    .shown
                    .window
                    .as_ref()
                    .is_none_or(|old| w.generation >= old.generation);
                if newer {
                    if let Err(e) = &w.window {
                        self.notice.warn(format!("service window: {e}"));
                    }
                    self.shown.window = Some(w);
                }
            }
            AnalysisResult::Sweep(result) => {
                if self
                    .shown
                    .sweep
                    .as_ref()
                    .is_none_or(|old| result.generation >= old.generation)
                {
                    self.shown.sweep = Some(result);
                }
            }
            AnalysisResult::Scatter(result) => {
                if self
                    .shown
                    .scatter
                    .as_ref()
                    .is_none_or(|old| result.generation >= old.generation)
                {
                    self.shown.scatter = Some(result);
                }
            }
            AnalysisResult::Aim(a) => match self.analysis.take_aim(&a) {
                Some(Ok((index, elevation_deg, azimuth_deg))) => {
                    self.aimed(index, elevation_deg, azimuth_deg, a.target_m);
                }
                Some(Err(message)) => self.notice.warn(message),
                _ => {}
            },
        }
    }

    /// Asks to aim the selected serve at a court point (the analysis thread solves it).
    pub fn aim_selected_at(&mut self, target_m: glam::DVec2) {
        let index = self.state.selected;
        if let Some(serve) = self.state.serves.get(index) {
            let named = serve.to_named();
            self.analysis.want_aim(index, named, target_m);
            self.notice.say(format!(
                "aiming at ({:.2}, {:.2}) m…",
                target_m.x, target_m.y
            ));
        }
    }

    /// The map shown for the selected serve, and whether it is for an older version of it.
    pub fn service_window(&self) -> Option<(&crate::analysis::window::ServiceWindow, u64, bool)> {
        let result = self.shown.window.as_ref()?;
        let window = result.window.as_ref().ok()?;
        let selected = self.state.serves.get(self.state.selected)?.to_named();
        Some((window, result.generation, self.shown.is_stale(&selected)))
    }

    /// Applies a solved aim to serve `index` and says so.
    fn aimed(&mut self, index: usize, elevation_deg: f64, azimuth_deg: f64, target_m: glam::DVec2) {
        if self.set_aim(index, elevation_deg, azimuth_deg) {
            let serve = &self.state.serves[index];
            self.notice.say(format!(
                "aimed {} at ({:.2}, {:.2}) m: elevation {elevation_deg:+.2}°, azimuth {azimuth_deg:+.2}° (Ctrl+Z undoes)",
                serve.name, target_m.x, target_m.y
            ));
        }
    }

    /// Aims serve `index` (undoably); false if there is no such serve.
    fn set_aim(&mut self, index: usize, elevation_deg: f64, azimuth_deg: f64) -> bool {
        if index >= self.state.serves.len() {
            return false;
        }
        self.undo.name_next(format!(
            "the aim of {} (elevation {elevation_deg:+.2}°, azimuth {azimuth_deg:+.2}°)",
            self.state.serves[index].name
        ));
        let serve = &mut self.state.serves[index];
        serve.elevation_deg = elevation_deg;
        serve.azimuth_deg = azimuth_deg;
        true
    }

    /// Sets two inputs of the selected serve (a click on the sweep's map), one undoable edit.
    fn set_inputs(&mut self, inputs: &sweep_panel::SetInputs) {
        let index = self.state.selected;
        let (Some(x), Some(y)) = (
            sweep_panel::input(&inputs.x.0),
            sweep_panel::input(&inputs.y.0),
        ) else {
            return;
        };
        let Some(serve) = self.state.serves.get_mut(index) else {
            return;
        };
        let what = format!(
            "{} {:.4} {} and {} {:.4} {} of {}",
            x.label, inputs.x.1, x.unit, y.label, inputs.y.1, y.unit, serve.name
        );
        let before = serve.clone();
        (x.set)(serve, inputs.x.1);
        (y.set)(serve, inputs.y.1);
        // A click on the serve's own cell changes nothing: no step to name or undo.
        if *serve == before {
            self.notice.say(format!("{what}: already so"));
            return;
        }
        self.undo.name_next(format!("the sweep's {what}"));
        self.notice.say(format!("set {what} (Ctrl+Z undoes)"));
    }

    /// Asks the app for a screenshot with the export settings (the S key, the button).
    pub fn request_screenshot(&mut self) {
        self.export.request_screenshot(&self.state.export);
    }

    /// Carries out what the panels and keys asked for, in order.
    pub fn apply(&mut self, commands: Vec<Command>) {
        for command in commands {
            match command {
                Command::Say(text) => self.notice.say(text),
                Command::Warn(text) => self.notice.warn(text),
                Command::Undo => match self.undo.undo(&mut self.state) {
                    Some(what) => self.notice.say(format!("undid {what}")),
                    None => self.notice.say("nothing to undo"),
                },
                Command::Redo => match self.undo.redo(&mut self.state) {
                    Some(what) => self.notice.say(format!("redid {what}")),
                    None => self.notice.say("nothing to redo"),
                },
                Command::Load(path) => self.start_load(path),
                Command::AimAt(target_m) => self.aim_selected_at(target_m),
                Command::SetAim {
                    elevation_deg,
                    azimuth_deg,
                } => {
                    self.set_aim(self.state.selected, elevation_deg, azimuth_deg);
                }
                Command::SetInputs(inputs) => self.set_inputs(&inputs),
                Command::GoToView(view) => self.go_to_view(view),
                Command::ToggleHelp => self.show_help = !self.show_help,
                Command::ToggleExport => self.export.open = !self.export.open,
                Command::CloseDialog => {
                    if self.show_help {
                        self.show_help = false;
                    } else {
                        self.export.open = false;
                    }
                }
                Command::Screenshot => self.request_screenshot(),
                Command::Browse(purpose) => {
                    let current = match purpose {
                        file_dialogs::DialogPurpose::ExportFolder => &self.state.export.directory,
                        _ => &self.state.export.set_path,
                    };
                    let current = std::path::PathBuf::from(current.trim());
                    self.dialogs.open(purpose, &current);
                }
                Command::Quit => self.quit_requested = true,
            }
        }
    }

    /// Does what a file dialog picked `path` for: Load it, save the list there, or make it
    /// the export folder.
    fn picked(&mut self, purpose: file_dialogs::DialogPurpose, path: std::path::PathBuf) {
        use file_dialogs::DialogPurpose;
        let text = path.display().to_string();
        match purpose {
            DialogPurpose::LoadSet => {
                self.state.export.set_path = text;
                self.start_load(path);
            }
            DialogPurpose::SaveSetAs => {
                self.state.export.set_path = text;
                let said = serve_list::save_set(&self.state, &path);
                self.notice.report(said);
            }
            DialogPurpose::ExportFolder => {
                self.notice.say(format!(
                    "screenshots and exports now go to {}",
                    crate::user_folder::shown(&path)
                ));
                self.state.export.directory = text;
            }
        }
    }

    /// The simulated trajectory of serve `index`, once there is one.
    pub fn trajectory(&self, index: usize) -> Option<&Trajectory> {
        self.seen().trajectory(index)
    }

    /// Every simulated trajectory of a visible serve, with its serve index.
    pub fn trajectories(&self) -> Vec<(usize, &Trajectory)> {
        self.seen().trajectories()
    }

    /// What a panel that only reads the window sees of it.
    pub fn seen(&self) -> view_state::Seen<'_> {
        view_state::Seen {
            state: &self.state,
            shown: &self.shown,
        }
    }

    /// Moves every camera (shared and per pane) smoothly to the named view.
    pub fn go_to_view(&mut self, view: crate::render::ViewName) {
        let points = self.seen().path_points_m();
        let size = self.last_view.as_ref().map_or([1280, 720], |v| {
            v.panes
                .first()
                .map_or(v.size_px, |p| [p.viewport_px[2], p.viewport_px[3]])
        });
        // The close-up frames a serve's bounce: the selected serve's for the shared camera,
        // each pane's own serve for a free pane's camera; the ball is shown resting there.
        let focus_of = |serve: Option<usize>| -> Option<crate::render::CallFocus> {
            crate::render::CallFocus::of(self.trajectory(serve?)?)
        };
        let groups = self.state.pane_groups();
        let pane_serve = |pane: usize| -> Option<usize> {
            let group = groups.get(pane)?;
            self.state.court_serve(group)
        };
        let shared = focus_of(Some(self.state.selected));
        let panes: Vec<Option<crate::render::CallFocus>> = (0..groups.len())
            .map(|pane| focus_of(pane_serve(pane)))
            .collect();
        // Free split cameras each get their pane's close-up (made here if not yet moved).
        let compare = self.state.compare.clone();
        if view == crate::render::ViewName::Call {
            for pane in 0..groups.len() {
                let _ = self.shown.rig_of_pane(&compare, pane);
            }
        }
        if view == crate::render::ViewName::Call {
            if let Some(focus) = &shared {
                self.state.playback.playing = false;
                self.state.playback.time_s = focus.bounce_t_s;
            }
        }
        self.shown
            .rig
            .go_to_focused(view, &points, shared.as_ref(), size);
        for (rig, focus) in self.shown.pane_rigs.iter_mut().zip(&panes) {
            rig.go_to_focused(view, &points, focus.as_ref(), size);
        }
    }

    /// The camera of pane `pane`.
    pub fn pane_camera(&self, pane: usize) -> Camera {
        self.shown.pane_camera(&self.state.compare, pane)
    }

    /// A copy of this UI to draw the window off-screen (a screenshot with the panels): the
    /// same serves, results, cameras, panels and service-window map, paused at the playback
    /// time, without the dialogs (export, shortcuts) and the notice line.
    pub fn screenshot_copy(&self) -> SpinLabUi {
        let mut state = self.state.clone();
        state.playback.playing = false;
        SpinLabUi {
            shown: self.shown.still(),
            ..SpinLabUi::new(state)
        }
    }

    /// What the view asked for in the last frame.
    pub fn view_request(&self) -> Option<ViewRequest> {
        self.last_view.clone()
    }

    /// The colour of serve `index` as egui draws it.
    pub fn colour_of(&self, index: usize) -> egui::Color32 {
        self.seen().colour_of(index)
    }

    /// Lays out one frame of the whole window inside `ui`; returns what the 3D view needs.
    /// Each panel is lent what it edits; what it asks beyond that is carried out once the
    /// keys (before the panels) and the panels (after them) have been read.
    pub fn ui(&mut self, ui: &mut egui::Ui, image: ViewImage) -> ViewRequest {
        let ctx = ui.ctx().clone();
        if ctx.global_style().visuals.dark_mode != self.state.layout.dark_theme {
            ctx.set_visuals(if self.state.layout.dark_theme {
                egui::Visuals::dark()
            } else {
                egui::Visuals::light()
            });
        }
        if self.loading.is_some() {
            self.finish_load();
            // Look again soon while the file is being read.
            ctx.request_repaint_after(std::time::Duration::from_millis(50));
        }
        let dt_s = ui.input(|i| i.stable_dt).min(0.1);
        let end_s = self.seen().end_time_s();
        let mut commands = Commands::default();
        let dialog_open = self.show_help || self.export.open;
        shortcuts::handle(&ctx, &mut self.state, dialog_open, end_s, &mut commands);
        self.apply(commands.take());

        self.state.playback.advance(f64::from(dt_s), end_s);
        if self.state.playback.playing {
            ctx.request_repaint();
        }
        let mut moving = self.shown.rig.update(dt_s);
        for rig in &mut self.shown.pane_rigs {
            moving |= rig.update(dt_s);
        }
        if moving {
            ctx.request_repaint();
        }

        top_bar::top_bar(ui, &mut self.state, &mut self.shown, &mut commands);
        let loading = self
            .loading
            .as_ref()
            .map(set_loading::PendingLoad::progress);
        let editor = egui::Panel::left("serve editor")
            .resizable(true)
            .default_size(self.state.layout.editor_width)
            .size_range(state::EDITOR_WIDTH.0..=state::EDITOR_WIDTH.1)
            .show(ui, |ui| {
                editor::editor_ui(ui, &mut self.state, &self.undo, loading, &mut commands)
            });
        self.state.layout.editor_width = editor.response.rect.width();
        let readouts = egui::Panel::right("readouts")
            .resizable(true)
            .default_size(self.state.layout.readouts_width)
            .size_range(state::READOUTS_WIDTH.0..=state::READOUTS_WIDTH.1)
            .show(ui, |ui| {
                let seen = view_state::Seen {
                    state: &self.state,
                    shown: &self.shown,
                };
                readouts::readouts_ui(ui, seen, &mut commands)
            });
        self.state.layout.readouts_width = readouts.response.rect.width();
        egui::Panel::bottom("timeline")
            .resizable(false)
            .show(ui, |ui| {
                ui.add_space(2.0);
                timeline::timeline_ui(ui, &mut self.state.playback, end_s);
                ui.add_space(2.0);
            });
        if self.state.compare.show_table {
            egui::Panel::bottom("comparison")
                .resizable(false)
                .show(ui, |ui| compare_table::compare_ui(ui, self.seen()));
        }
        if self.state.layout.show_plots {
            let plots = egui::Panel::bottom("plots")
                .resizable(true)
                .default_size(self.state.layout.plots_height)
                .size_range(state::PLOTS_HEIGHT.0..=state::PLOTS_HEIGHT.1)
                .show(ui, |ui| plots::plots_ui(ui, self.seen()));
            self.state.layout.plots_height = plots.response.rect.height();
        }
        self.analysis
            .window_ui(ui, &mut self.state, &mut self.shown, &mut commands);
        let central = egui::CentralPanel::no_frame().show(ui, |ui| {
            view::view_ui(ui, &self.state, &mut self.shown, image, &mut commands)
        });
        let (request, view_rect) = (central.inner, central.response.rect);
        if self.show_help {
            shortcuts::help_window(&ctx, &mut self.show_help);
        }
        if let Some(action) = self.export.show(&ctx, &mut self.state.export) {
            if action == export_panel::ExportAction::ChooseFolder {
                commands.push(Command::Browse(file_dialogs::DialogPurpose::ExportFolder));
            }
            let seen = view_state::Seen {
                state: &self.state,
                shown: &self.shown,
            };
            self.export.perform(action, seen, &mut self.notice);
        }
        if let Some((purpose, path)) = self.dialogs.show(&ctx) {
            self.picked(purpose, path);
        }
        let results = self.shown.results.clone();
        placement_panel::placement_window(&ctx, &mut self.state, results.as_deref());
        self.apply(commands.take());
        // Every edit of the list becomes one undo step once the pointer is up and no text is
        // being typed: a drag is one step however long.
        let settled = !ctx.input(|i| i.pointer.any_down()) && !ctx.text_edit_focused();
        self.undo.observe(&self.state, settled, self.state.units);
        self.notice.overlay(&ctx, view_rect);
        // Where the camera is heading, if it moves: a named view saved mid-move would come
        // back lit on a camera short of it.
        self.state.camera = self.shown.rig.goal.unwrap_or(self.shown.rig.pose);
        self.state.view = self.shown.rig.view;
        self.last_view = Some(request.clone());
        // A named view follows the panes' new shape (Split's narrow panes, or back to one):
        // refit once this frame has laid them out.
        let layout = (self.state.compare.layout, request.panes.len());
        if self.framed_for.is_some_and(|framed| framed != layout) {
            if let Some(view) = self.shown.rig.view {
                self.go_to_view(view);
            }
        }
        self.framed_for = Some(layout);
        request
    }
}
