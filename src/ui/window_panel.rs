//! The service-window panel: the map of launch angles that land in the box for the selected
//! serve (the same map as `spinlab service-window`), its area and the margin around the aim.
//! Clicking the map aims the serve at that elevation and azimuth; hovering reads a cell.
//!
//! The map comes from the analysis thread ([`crate::sim::analysis`]); this panel only shows
//! the latest finished one and says when it is for an older version of the serve.

use egui::{Color32, ColorImage, Pos2, Rect, Sense, Stroke, TextureHandle, TextureOptions, Vec2};
use serde::{Deserialize, Serialize};

use crate::analysis::window::{Outcome, ServiceWindow};
use crate::charts::window_map::outcome_colour;
use crate::sim::analysis::{ScatterRequest, SweepRequest};

use super::command::{Command, Commands};
use super::view_state::ViewState;
use super::{ServeEdit, UiState};

/// Grid sizes offered (launches per side).
pub const GRID_CHOICES: [usize; 3] = [51, 101, 201];

/// The analysis panel's tabs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AnalysisTab {
    /// The service window: which launch angles land in the box.
    #[default]
    Window,
    /// Any output against two varied inputs.
    Sweep,
    /// How often the serve goes in when its launch varies a little.
    Consistency,
}

impl AnalysisTab {
    /// Every tab, in the panel's order.
    pub const ALL: [Self; 3] = [Self::Window, Self::Sweep, Self::Consistency];

    /// Its name on the tab.
    pub fn label(self) -> &'static str {
        match self {
            Self::Window => "Window",
            Self::Sweep => "Sweep",
            Self::Consistency => "Consistency",
        }
    }
}

/// What the panel remembers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct WindowPanelState {
    /// Show the panel (and compute what its tab shows).
    pub open: bool,
    /// The tab shown.
    pub tab: AnalysisTab,
    /// Launches per side.
    pub grid: usize,
    /// Draw the landing points on the court as a cloud.
    pub show_cloud: bool,
    /// The Sweep tab's choices.
    pub sweep: super::sweep_panel::SweepPanelState,
    /// The Consistency tab's spreads.
    pub consistency: super::consistency_panel::ConsistencyPanelState,
}

impl Default for WindowPanelState {
    fn default() -> Self {
        Self {
            open: false,
            tab: AnalysisTab::Window,
            grid: 101,
            show_cloud: true,
            sweep: Default::default(),
            consistency: Default::default(),
        }
    }
}

/// The panel's texture of the current map.
#[derive(Default)]
pub struct WindowPanel {
    texture: Option<(u64, TextureHandle)>,
}

/// What the user did in the panel.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum WindowPanelAction {
    /// Aim the selected serve at this elevation and azimuth (degrees).
    AimAt {
        /// Elevation (degrees).
        elevation_deg: f64,
        /// Azimuth (degrees).
        azimuth_deg: f64,
    },
}

fn colour32(outcome: Outcome) -> Color32 {
    let [r, g, b] = outcome_colour(outcome);
    Color32::from_rgb(r, g, b)
}

/// The map as an image, one pixel per launch, highest elevation on top.
pub fn map_image(window: &ServiceWindow) -> ColorImage {
    let n = window.map.grid.n;
    let mut pixels = Vec::with_capacity(n * n);
    for y in 0..n {
        let row = n - 1 - y;
        for column in 0..n {
            pixels.push(colour32(window.map.cell(row, column).outcome));
        }
    }
    ColorImage::new([n, n], pixels)
}

impl WindowPanel {
    /// Draws the panel for `window` (the newest finished map; `generation` identifies it and
    /// `stale` says it is for an older version of the serve). Returns what the user asked for.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut WindowPanelState,
        window: Option<(&ServiceWindow, u64)>,
        stale: bool,
        lengths: crate::lengths::LengthUnits,
    ) -> Option<WindowPanelAction> {
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("grid")
                .selected_text(format!("{0}×{0}", state.grid))
                .show_ui(ui, |ui| {
                    for n in GRID_CHOICES {
                        ui.selectable_value(&mut state.grid, n, format!("{n}×{n}"));
                    }
                });
            ui.checkbox(&mut state.show_cloud, "landing cloud");
        });
        let Some((window, generation)) = window else {
            ui.label("computing the service window…");
            return None;
        };
        if self.texture.as_ref().is_none_or(|(g, _)| *g != generation) {
            let texture =
                ui.ctx()
                    .load_texture("service-window", map_image(window), TextureOptions::NEAREST);
            self.texture = Some((generation, texture));
        }
        let map = &window.map;
        let grid = map.grid;
        let side = ui.available_width().clamp(120.0, 320.0);
        let (rect, response) = ui.allocate_exact_size(Vec2::splat(side), Sense::click());
        let painter = ui.painter_at(rect);
        if let Some((_, texture)) = &self.texture {
            let uv = Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0));
            painter.image(texture.id(), rect, uv, Color32::WHITE);
        }
        // Angles ↔ points: cell centres sit at the grid angles.
        let cells = grid.n as f32;
        let to_point = |el: f64, az: f64| {
            let fx = ((az - grid.azimuth.min_deg) / grid.azimuth.span_deg()) as f32;
            let fy = ((el - grid.elevation.min_deg) / grid.elevation.span_deg()) as f32;
            let half = 0.5 / cells;
            Pos2::new(
                rect.left() + rect.width() * (half + fx * (1.0 - 2.0 * half)),
                rect.bottom() - rect.height() * (half + fy * (1.0 - 2.0 * half)),
            )
        };
        let to_angles = |p: Pos2| {
            let half = 0.5 / cells;
            let fx = ((p.x - rect.left()) / rect.width() - half) / (1.0 - 2.0 * half);
            let fy = ((rect.bottom() - p.y) / rect.height() - half) / (1.0 - 2.0 * half);
            (
                grid.elevation.min_deg + f64::from(fy) * grid.elevation.span_deg(),
                grid.azimuth.min_deg + f64::from(fx) * grid.azimuth.span_deg(),
            )
        };
        let aim = to_point(window.aim_deg.0, window.aim_deg.1);
        if rect.contains(aim) {
            let stroke = Stroke::new(2.0, Color32::BLACK);
            painter.line_segment([aim - Vec2::X * 7.0, aim + Vec2::X * 7.0], stroke);
            painter.line_segment([aim - Vec2::Y * 7.0, aim + Vec2::Y * 7.0], stroke);
        }
        let mut action = None;
        let mut read_out = "hover over the map to read a launch; click to aim there".to_string();
        if let Some(p) = response.hover_pos() {
            // The cell under the pointer, read and aimed at its own angles: a click gives the
            // landing the hover shows.
            let (el, az) = to_angles(p);
            let (row, column) = grid.nearest_cell(el, az);
            let (el, az) = (grid.elevation_deg(row), grid.azimuth_deg(column));
            let cell = map.cell(row, column);
            let text = match (cell.landing_m, cell.margin_mm) {
                (Some(l), Some(m)) => format!(
                    "elevation {el:+.2}°, azimuth {az:+.2}°: {} at ({}, {}), margin {}",
                    cell.outcome.name(),
                    lengths.position(l.x, true),
                    lengths.position(l.y, false),
                    lengths.margin(m)
                ),
                _ => format!(
                    "elevation {el:+.2}°, azimuth {az:+.2}°: {}",
                    cell.outcome.name()
                ),
            };
            read_out = text;
            if response.clicked() {
                action = Some(WindowPanelAction::AimAt {
                    elevation_deg: el,
                    azimuth_deg: az,
                });
            }
        }
        // Under the map, in the panel's width (a tooltip was cut off at the window's edge);
        // two lines kept for it so the panel does not jump as the pointer moves.
        let line = ui.text_style_height(&egui::TextStyle::Body);
        ui.add_sized(
            [ui.available_width(), 2.0 * line + 4.0],
            egui::Label::new(egui::RichText::new(read_out).strong()).wrap(),
        );
        ui.label(format!(
            "elevation {:+.1}° (bottom) to {:+.1}° (top), azimuth {:+.1}° (left) to {:+.1}° (right)",
            grid.elevation.min_deg, grid.elevation.max_deg, grid.azimuth.min_deg, grid.azimuth.max_deg
        ));
        ui.horizontal_wrapped(|ui| {
            let counts = map.counts();
            for (k, outcome) in Outcome::ALL.iter().enumerate() {
                let (swatch, _) = ui.allocate_exact_size(Vec2::splat(10.0), Sense::hover());
                ui.painter().rect_filled(swatch, 2.0, colour32(*outcome));
                ui.label(format!("{} {}", outcome.name(), counts[k]));
            }
        });
        ui.label(format!(
            "window {:.2} deg² ({}×{} launches{})",
            map.area_deg2(),
            grid.n,
            grid.n,
            if stale { ", updating…" } else { "" }
        ));
        match window.margin {
            Some(m) => {
                ui.label(format!(
                    "margin: elevation −{:.2}° ({}) / +{:.2}° ({})",
                    m.elevation_down_deg,
                    m.faults[0].name(),
                    m.elevation_up_deg,
                    m.faults[1].name()
                ));
                ui.label(format!(
                    "azimuth −{:.2}° ({}) / +{:.2}° ({})",
                    m.azimuth_left_deg,
                    m.faults[2].name(),
                    m.azimuth_right_deg,
                    m.faults[3].name()
                ));
            }
            None => {
                ui.label(format!("the aim is a fault: {}", window.aim_outcome.name()));
            }
        }
        action
    }
}

/// The map's landing points as a cloud of dots for the 3D view, coloured by outcome; every
/// k-th row and column so that at most about `max_dots` are drawn.
pub fn landing_cloud(window: &ServiceWindow, max_dots: usize) -> Vec<crate::render::CloudDot> {
    let n = window.map.grid.n;
    let stride = ((n * n) as f64 / max_dots.max(1) as f64)
        .sqrt()
        .ceil()
        .max(1.0) as usize;
    let mut dots = Vec::new();
    for row in (0..n).step_by(stride) {
        for column in (0..n).step_by(stride) {
            let cell = window.map.cell(row, column);
            if let Some(l) = cell.landing_m {
                let [r, g, b] = outcome_colour(cell.outcome);
                dots.push(crate::render::CloudDot {
                    position_m: [l.x as f32, l.y as f32],
                    colour_srgb: u32::from(r) << 16 | u32::from(g) << 8 | u32::from(b),
                });
            }
        }
    }
    dots
}

/// A request the UI wants the analysis thread to take; the app forwards it.
#[derive(Clone, Debug, PartialEq)]
pub enum AnalysisRequest {
    /// The service window of this serve on a grid×grid map.
    Window {
        /// The serve.
        serve: crate::serve_file::NamedServe,
        /// Launches per side.
        grid: usize,
    },
    /// The launch that lands this serve on a court point.
    Aim {
        /// The serve.
        serve: crate::serve_file::NamedServe,
        /// The point (m).
        target_m: glam::DVec2,
    },
    /// A sweep over two inputs.
    Sweep(Box<SweepRequest>),
    /// A scatter of launches.
    Scatter(ScatterRequest),
}

/// What the UI knows of the analysis thread's work, and what it asks of it next.
#[derive(Default)]
pub struct AnalysisLink {
    /// The panel's texture cache.
    pub panel: WindowPanel,
    /// Requests for the app to send, oldest first.
    pub outgoing: Vec<AnalysisRequest>,
    /// The serve and grid of the last map asked for.
    last_requested: Option<(crate::serve_file::NamedServe, usize)>,
    /// The serve (index, as sent) of the click-to-aim being solved.
    pending_aim: Option<(usize, crate::serve_file::NamedServe)>,
    /// The Sweep tab's texture cache.
    pub sweep_panel: super::sweep_panel::SweepPanel,
    /// The last sweep asked for.
    last_sweep: Option<SweepRequest>,
    /// The last scatter asked for.
    last_scatter: Option<ScatterRequest>,
}

impl AnalysisLink {
    /// Asks for the map of `serve` unless the last request was for the same serve and grid.
    pub fn want_window(&mut self, serve: &crate::serve_file::NamedServe, grid: usize) {
        let wanted = (serve.clone(), grid);
        if self.last_requested.as_ref() != Some(&wanted) {
            self.outgoing.push(AnalysisRequest::Window {
                serve: serve.clone(),
                grid,
            });
            self.last_requested = Some(wanted);
        }
    }

    /// Asks for the launch that lands serve `index` (`serve`) on `target_m`.
    pub fn want_aim(
        &mut self,
        index: usize,
        serve: crate::serve_file::NamedServe,
        target_m: glam::DVec2,
    ) {
        self.pending_aim = Some((index, serve.clone()));
        self.outgoing.push(AnalysisRequest::Aim { serve, target_m });
    }

    /// Asks for `request` unless it was the last sweep asked for.
    pub fn want_sweep(&mut self, request: SweepRequest) {
        if self.last_sweep.as_ref() != Some(&request) {
            self.last_sweep = Some(request.clone());
            self.outgoing
                .push(AnalysisRequest::Sweep(Box::new(request)));
        }
    }

    /// Asks for `request` unless it was the last scatter asked for.
    pub fn want_scatter(&mut self, request: ScatterRequest) {
        if self.last_scatter.as_ref() != Some(&request) {
            self.last_scatter = Some(request.clone());
            self.outgoing.push(AnalysisRequest::Scatter(request));
        }
    }

    /// Forgets the last map request, so the next frame asks again (after a grid change).
    pub fn invalidate(&mut self) {
        self.last_requested = None;
    }

    /// Takes an aim result: the serve index it applies to and its launch angles, when it is
    /// the newest aim asked for and it lands on the target; else a message for the user.
    pub fn take_aim(
        &mut self,
        result: &crate::sim::analysis::AimResult,
    ) -> Option<Result<(usize, f64, f64), String>> {
        let (index, sent) = self.pending_aim.as_ref()?;
        if *sent != result.serve {
            return None; // an older click
        }
        let index = *index;
        self.pending_aim = None;
        let target = result.target_m;
        Some(match &result.solution {
            Ok(s) => match s.unreachable {
                None => Ok((index, s.aim.elevation_deg, s.aim.azimuth_deg)),
                Some(why) => Err(format!(
                    "no launch lands on ({:.2}, {:.2}) m: {}; the closest lands {:.2} m away",
                    target.x,
                    target.y,
                    why.describe(),
                    s.aim.miss_m
                )),
            },
            Err(e) => Err(format!(
                "cannot aim at ({:.2}, {:.2}) m: {e}",
                target.x, target.y
            )),
        })
    }
}

impl AnalysisLink {
    /// The analysis panel, docked beside the 3D view while `state` has it open: its tab's
    /// analysis of the selected serve (the service window, a sweep, a scatter), asked for and
    /// shown as the newest one `shown` holds, and in `commands` what a click asks.
    pub fn window_ui(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut UiState,
        shown: &mut ViewState,
        commands: &mut Commands,
    ) {
        if !state.window_panel.open {
            return;
        }
        let edit = state.serves.get(state.selected);
        let selected = edit.map(ServeEdit::to_named);
        let mut panel = state.window_panel.clone();
        // Only the shown tab's analysis is asked for (and recomputed as the serve changes).
        let mut problem = None;
        match (panel.tab, edit, &selected) {
            (AnalysisTab::Window, _, Some(named)) => self.want_window(named, panel.grid),
            (AnalysisTab::Sweep, Some(edit), _) => match panel.sweep.request(edit) {
                Ok(request) => self.want_sweep(request),
                Err(e) => problem = Some(e),
            },
            (AnalysisTab::Consistency, _, Some(named)) => {
                match panel.consistency.request(named.clone()) {
                    Ok(request) => self.want_scatter(request),
                    Err(e) => problem = Some(e),
                }
            }
            _ => {}
        }
        let mut open = true;
        let mut action = None;
        let mut set_inputs = None;
        // The results' Arcs, not their contents: no copy of 40,000 cells per frame.
        let map = shown.window.clone();
        let sweep = shown.sweep.clone();
        let scatter = shown.scatter.clone();
        let stale = selected.as_ref().is_some_and(|s| shown.is_stale(s));
        let lengths = state.units.lengths();
        // Docked beside the view, between it and the readouts: floating, it covered the very
        // box where its landing cloud is drawn.
        let docked = egui::Panel::right("service window")
            .resizable(true)
            .default_size(state.layout.window_panel_width)
            .size_range(super::state::WINDOW_PANEL_WIDTH.0..=super::state::WINDOW_PANEL_WIDTH.1)
            .show(ui, |ui| {
                ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Wrap);
                ui.horizontal(|ui| {
                    for tab in AnalysisTab::ALL {
                        ui.selectable_value(&mut panel.tab, tab, tab.label());
                    }
                    if ui
                        .small_button("close")
                        .on_hover_text("Close the analysis panel (W)")
                        .clicked()
                    {
                        open = false;
                    }
                });
                ui.separator();
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| match panel.tab {
                        AnalysisTab::Window => {
                            ui.heading("Service window");
                            ui.label("Launch angles that land in the box (click to aim there)");
                            let window = map
                                .as_ref()
                                .and_then(|r| r.window.as_ref().ok().map(|w| (w, r.generation)));
                            action = self.panel.show(ui, &mut panel, window, stale, lengths);
                            ui.checkbox(
                                &mut shown.aim_mode,
                                "click the court to aim (or Ctrl + click)",
                            );
                        }
                        AnalysisTab::Sweep => {
                            ui.heading("Sweep");
                            ui.label("Any output against two inputs of the selected serve (click to set both)");
                            let asked = self.last_sweep.as_ref();
                            let result = sweep.as_ref();
                            if let Some(Err(e)) = result.map(|r| &r.sweep) {
                                ui.colored_label(Color32::from_rgb(200, 60, 40), e);
                            }
                            let finished = result
                                .and_then(|r| r.sweep.as_ref().ok().map(|s| (s, r.generation)));
                            let sweep_stale =
                                result.is_some_and(|r| Some(&r.request) != asked);
                            set_inputs = self.sweep_panel.show(
                                ui,
                                &mut panel.sweep,
                                finished,
                                sweep_stale,
                                edit,
                            );
                            if let Some(r) = result {
                                ui.label(format!("computed in {:.0} ms", r.compute_ms));
                            }
                        }
                        AnalysisTab::Consistency => {
                            ui.heading("Consistency");
                            let asked = self.last_scatter.as_ref();
                            let result = scatter.as_ref();
                            if let Some(Err(e)) = result.map(|r| &r.scatter) {
                                ui.colored_label(Color32::from_rgb(200, 60, 40), e);
                            }
                            let finished = result.and_then(|r| r.scatter.as_ref().ok());
                            let scatter_stale =
                                result.is_some_and(|r| Some(&r.request) != asked);
                            super::consistency_panel::show(
                                ui,
                                &mut panel.consistency,
                                finished,
                                scatter_stale,
                                lengths,
                            );
                            if let Some(r) = result {
                                ui.label(format!("computed in {:.0} ms", r.compute_ms));
                            }
                        }
                    });
                if let Some(problem) = &problem {
                    ui.colored_label(Color32::from_rgb(200, 60, 40), problem);
                }
            });
        state.layout.window_panel_width = docked.response.rect.width();
        if panel.grid != state.window_panel.grid {
            self.invalidate();
        }
        panel.open = open;
        state.window_panel = panel;
        if let Some(WindowPanelAction::AimAt {
            elevation_deg,
            azimuth_deg,
        }) = action
        {
            commands.push(Command::SetAim {
                elevation_deg,
                azimuth_deg,
            });
        }
        if let Some(inputs) = set_inputs {
            commands.push(Command::SetInputs(inputs));
        }
    }
}
