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

use super::command::{Command, Commands};
use super::view_state::ViewState;
use super::{ServeEdit, UiState};

/// Grid sizes offered (launches per side).
pub const GRID_CHOICES: [usize; 3] = [51, 101, 201];

/// What the panel remembers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct WindowPanelState {
    /// Show the panel (and compute maps).
    pub open: bool,
    /// Launches per side.
    pub grid: usize,
    /// Draw the landing points on the court as a cloud.
    pub show_cloud: bool,
}

impl Default for WindowPanelState {
    fn default() -> Self {
        Self {
            open: false,
            grid: 101,
            show_cloud: true,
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
    /// The service-window panel, docked beside the 3D view while `state` has it open: asks for the
    /// selected serve's map, shows the newest one `shown` holds, and asks in `commands` for the
    /// aim a click on the map picks.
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
        let selected = state.serves.get(state.selected).map(ServeEdit::to_named);
        if let Some(named) = &selected {
            self.want_window(named, state.window_panel.grid);
        }
        let mut open = true;
        let mut panel = state.window_panel.clone();
        let mut action = None;
        // The result's Arc, not the map: no copy of 40,000 cells per frame.
        let map = shown.window.clone();
        let stale = selected.as_ref().is_some_and(|s| shown.is_stale(s));
        // Docked beside the view, between it and the readouts: floating, it covered the very
        // box where its landing cloud is drawn.
        let docked = egui::Panel::right("service window")
            .resizable(true)
            .default_size(state.layout.window_panel_width)
            .size_range(super::state::WINDOW_PANEL_WIDTH.0..=super::state::WINDOW_PANEL_WIDTH.1)
            .show(ui, |ui| {
                ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Wrap);
                ui.horizontal(|ui| {
                    ui.heading("Service window");
                    if ui
                        .small_button("close")
                        .on_hover_text("Close the service window (W)")
                        .clicked()
                    {
                        open = false;
                    }
                });
                egui::ScrollArea::vertical()
                    .auto_shrink([false, false])
                    .show(ui, |ui| {
                        ui.label("Launch angles that land in the box (click to aim there)");
                        let window = map
                            .as_ref()
                            .and_then(|r| r.window.as_ref().ok().map(|w| (w, r.generation)));
                        action =
                            self.panel
                                .show(ui, &mut panel, window, stale, state.units.lengths());
                        ui.checkbox(
                            &mut shown.aim_mode,
                            "click the court to aim (or Ctrl + click)",
                        );
                    });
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
    }
}
