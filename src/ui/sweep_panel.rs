//! The Sweep tab of the analysis panel: any output against two varied inputs of the selected
//! serve, as `spinlab sweep` tabulates it (Nathan's "Tables" sheet), drawn live as a heatmap
//! with its colour scale, the serve's own point, a hover read-out, and a click that sets both
//! inputs on the serve (one undoable edit).
//!
//! The sweep comes from the analysis thread, flown with the service window's faster model
//! ([`crate::analysis::sweep::SweepSteps::Fast`]) so that it follows a drag.

use egui::{Color32, ColorImage, Pos2, Rect, Sense, Stroke, TextureHandle, TextureOptions, Vec2};
use serde::{Deserialize, Serialize};
use strum::IntoEnumIterator;

use crate::analysis::sweep::{Sweep, SweepAxis, SweepOutput};
use crate::charts::sweep_map::scale_colour;
use crate::sim::analysis::SweepRequest;

use super::ServeEdit;

/// An input the panel can vary: its serve-file key (what the sweep sets), how people read it,
/// the range offered first, and how a click writes it back to the serve.
pub struct SweepInput {
    /// The serve file's key.
    pub key: &'static str,
    /// What the panel calls it.
    pub label: &'static str,
    /// Its unit.
    pub unit: &'static str,
    /// The range a new axis spans.
    pub default_range: (f64, f64),
    /// The serve's value, in the key's unit (`None`: the serve has none, as a drag
    /// coefficient under a model whose C_D varies with spin).
    pub get: fn(&ServeEdit) -> Option<f64>,
    /// Sets the serve's value.
    pub set: fn(&mut ServeEdit, f64),
}

/// The inputs offered, in the pickers' order.
pub const SWEEP_INPUTS: [SweepInput; 7] = [
    SweepInput {
        key: "speed_kmh",
        label: "speed",
        unit: "km/h",
        default_range: (150.0, 230.0),
        get: |e| Some(e.speed_mps * 3.6),
        set: |e, v| e.speed_mps = v / 3.6,
    },
    SweepInput {
        key: "elevation_deg",
        label: "elevation",
        unit: "°",
        default_range: (-12.0, 0.0),
        get: |e| Some(e.elevation_deg),
        set: |e, v| e.elevation_deg = v,
    },
    SweepInput {
        key: "azimuth_deg",
        label: "azimuth",
        unit: "°",
        default_range: (-12.0, 12.0),
        get: |e| Some(e.azimuth_deg),
        set: |e, v| e.azimuth_deg = v,
    },
    SweepInput {
        key: "topspin_rpm",
        label: "topspin",
        unit: "rpm",
        default_range: (0.0, 4000.0),
        get: |e| Some(e.topspin_rpm),
        set: |e, v| e.topspin_rpm = v,
    },
    SweepInput {
        key: "sidespin_rpm",
        label: "sidespin",
        unit: "rpm",
        default_range: (-3000.0, 3000.0),
        get: |e| Some(e.sidespin_rpm),
        set: |e, v| e.sidespin_rpm = v,
    },
    SweepInput {
        key: "gyro_rpm",
        label: "gyro spin",
        unit: "rpm",
        default_range: (-2000.0, 2000.0),
        get: |e| Some(e.gyro_rpm),
        set: |e, v| e.gyro_rpm = v,
    },
    SweepInput {
        key: "cd",
        label: "drag coefficient",
        unit: "",
        default_range: (0.45, 0.65),
        get: |e| e.drag_coefficient.or(e.aero.constant_drag()),
        set: |e, v| e.drag_coefficient = Some(v),
    },
];

/// The input with serve-file key `key`.
pub fn input(key: &str) -> Option<&'static SweepInput> {
    SWEEP_INPUTS.iter().find(|i| i.key == key)
}

/// Cells per side offered.
pub const STEP_CHOICES: [usize; 2] = [51, 101];

/// The values an axis may run between (what the editor allows and the state file takes back).
pub const AXIS_RANGE: (f64, f64) = (-1e6, 1e6);

/// The smallest and largest of `choices` (sorted), as a range.
pub fn choice_range(choices: &[usize]) -> (usize, usize) {
    (choices[0], choices[choices.len() - 1])
}

/// One axis as the panel keeps it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct AxisChoice {
    /// The input's key (one of [`SWEEP_INPUTS`]).
    pub key: String,
    /// From.
    pub lo: f64,
    /// To.
    pub hi: f64,
}

impl AxisChoice {
    fn of(key: &str) -> Self {
        let range = input(key).map_or((0.0, 1.0), |i| i.default_range);
        Self {
            key: key.to_string(),
            lo: range.0,
            hi: range.1,
        }
    }
}

/// What the Sweep tab remembers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct SweepPanelState {
    /// Across.
    pub x: AxisChoice,
    /// Up.
    pub y: AxisChoice,
    /// What each cell shows (its `--output` name).
    pub output: String,
    /// Cells per side.
    pub steps: usize,
}

impl Default for SweepPanelState {
    fn default() -> Self {
        Self {
            x: AxisChoice::of("speed_kmh"),
            y: AxisChoice::of("topspin_rpm"),
            output: SweepOutput::NetClearanceM.name().to_string(),
            steps: 101,
        }
    }
}

impl SweepPanelState {
    /// The output chosen (net clearance if the saved name is not one).
    pub fn output(&self) -> SweepOutput {
        self.output.parse().unwrap_or(SweepOutput::NetClearanceM)
    }

    /// The sweep of `serve` this state asks for; `Err` naming what is wrong with an axis.
    pub fn request(&self, serve: &ServeEdit) -> Result<SweepRequest, String> {
        let axis = |choice: &AxisChoice, which: &str| {
            if input(&choice.key).is_none() {
                return Err(format!("{which}: no input '{}'", choice.key));
            }
            if !(choice.lo.is_finite() && choice.hi.is_finite() && choice.lo < choice.hi) {
                return Err(format!(
                    "{which} {}: 'from' must be below 'to' (got {} to {})",
                    choice.key, choice.lo, choice.hi
                ));
            }
            Ok(SweepAxis {
                key: choice.key.clone(),
                lo: choice.lo,
                hi: choice.hi,
                steps: {
                    let (lo, hi) = choice_range(&STEP_CHOICES);
                    self.steps.clamp(lo, hi)
                },
            })
        };
        if self.x.key == self.y.key {
            return Err(format!("x and y both vary {}: pick two inputs", self.x.key));
        }
        Ok(SweepRequest {
            layer: serve.to_set_serve().layer,
            x: axis(&self.x, "x")?,
            y: axis(&self.y, "y")?,
            output: self.output(),
        })
    }
}

/// What a click on the heatmap asks: set both inputs of the selected serve.
#[derive(Clone, Debug, PartialEq)]
pub struct SetInputs {
    /// (key, value) across.
    pub x: (String, f64),
    /// (key, value) up.
    pub y: (String, f64),
}

/// The tab's texture cache.
#[derive(Default)]
pub struct SweepPanel {
    texture: Option<(u64, TextureHandle)>,
}

/// The colour scale of `sweep`: its lowest and highest value (`None`: no cell has one).
pub fn value_range(sweep: &Sweep) -> Option<(f64, f64)> {
    let values = sweep.values.iter().flatten();
    let lo = values.clone().copied().fold(f64::INFINITY, f64::min);
    let hi = values.copied().fold(f64::NEG_INFINITY, f64::max);
    (lo <= hi).then_some((lo, hi))
}

/// The heatmap, one pixel per cell, `y`'s highest value on top; cells without a value grey.
pub fn heatmap_image(sweep: &Sweep) -> ColorImage {
    let (nx, ny) = (sweep.x.steps, sweep.y.steps);
    let range = value_range(sweep);
    let mut pixels = Vec::with_capacity(nx * ny);
    for y in 0..ny {
        let row = ny - 1 - y;
        for column in 0..nx {
            let colour = match (sweep.values[row * nx + column], range) {
                (Some(v), Some((lo, hi))) => {
                    let f = if hi > lo { (v - lo) / (hi - lo) } else { 0.5 };
                    let [r, g, b] = scale_colour(f);
                    Color32::from_rgb(r, g, b)
                }
                _ => Color32::from_gray(90),
            };
            pixels.push(colour);
        }
    }
    ColorImage::new([nx, ny], pixels)
}

fn axis_editor(ui: &mut egui::Ui, label: &str, choice: &mut AxisChoice) {
    ui.horizontal(|ui| {
        let before = choice.key.clone();
        egui::ComboBox::new(("sweep axis", label), label)
            .selected_text(input(&choice.key).map_or(choice.key.as_str(), |i| i.label))
            .show_ui(ui, |ui| {
                for i in &SWEEP_INPUTS {
                    ui.selectable_value(&mut choice.key, i.key.to_string(), i.label);
                }
            });
        if choice.key != before {
            *choice = AxisChoice::of(&choice.key);
        }
        let unit = input(&choice.key).map_or("", |i| i.unit);
        let speed = ((choice.hi - choice.lo).abs() / 200.0).max(1e-3);
        let range = AXIS_RANGE.0..=AXIS_RANGE.1;
        ui.add(
            egui::DragValue::new(&mut choice.lo)
                .range(range.clone())
                .speed(speed)
                .prefix("from "),
        );
        ui.add(
            egui::DragValue::new(&mut choice.hi)
                .range(range)
                .speed(speed)
                .prefix("to ")
                .suffix(format!(" {unit}")),
        );
    });
}

impl SweepPanel {
    /// Draws the tab: the choices, then the newest sweep (`shown`, with its generation;
    /// `stale`: for an older version of the serve or the choices) for serve `serve`.
    /// Returns the inputs a click asked for.
    pub fn show(
        &mut self,
        ui: &mut egui::Ui,
        state: &mut SweepPanelState,
        shown: Option<(&Sweep, u64)>,
        stale: bool,
        serve: Option<&ServeEdit>,
    ) -> Option<SetInputs> {
        axis_editor(ui, "x", &mut state.x);
        axis_editor(ui, "y", &mut state.y);
        ui.horizontal(|ui| {
            let mut output = state.output();
            egui::ComboBox::from_label("output")
                .selected_text(output.name())
                .show_ui(ui, |ui| {
                    for o in SweepOutput::iter() {
                        ui.selectable_value(&mut output, o, o.name());
                    }
                });
            state.output = output.name().to_string();
        });
        ui.horizontal(|ui| {
            egui::ComboBox::from_label("cells")
                .selected_text(format!("{0}×{0}", state.steps))
                .show_ui(ui, |ui| {
                    for n in STEP_CHOICES {
                        ui.selectable_value(&mut state.steps, n, format!("{n}×{n}"));
                    }
                });
        });
        let Some((sweep, generation)) = shown else {
            ui.label("computing the sweep…");
            return None;
        };
        if self.texture.as_ref().is_none_or(|(g, _)| *g != generation) {
            let texture = ui.ctx().load_texture(
                "sweep-heatmap",
                heatmap_image(sweep),
                TextureOptions::NEAREST,
            );
            self.texture = Some((generation, texture));
        }
        let (x, y) = (&sweep.x, &sweep.y);
        let unit = |key: &str| input(key).map_or("", |i| i.unit);
        // The y axis' range on the left of the map, the x axis' under it.
        let side = (ui.available_width() - 8.0).clamp(120.0, 320.0);
        let (rect, response) = ui.allocate_exact_size(Vec2::splat(side), Sense::click());
        let painter = ui.painter_at(rect.expand(1.0));
        if let Some((_, texture)) = &self.texture {
            let uv = Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0));
            painter.image(texture.id(), rect, uv, Color32::WHITE);
        }
        painter.rect_stroke(
            rect,
            0.0,
            Stroke::new(1.0, Color32::GRAY),
            egui::StrokeKind::Outside,
        );
        let (nx, ny) = (x.steps as f32, y.steps as f32);
        let to_point = |vx: f64, vy: f64| {
            let fx = ((vx - x.lo) / (x.hi - x.lo)) as f32;
            let fy = ((vy - y.lo) / (y.hi - y.lo)) as f32;
            let (hx, hy) = (0.5 / nx, 0.5 / ny);
            Pos2::new(
                rect.left() + rect.width() * (hx + fx * (1.0 - 2.0 * hx)),
                rect.bottom() - rect.height() * (hy + fy * (1.0 - 2.0 * hy)),
            )
        };
        let cell_at = |p: Pos2| {
            let column = ((p.x - rect.left()) / rect.width() * nx).floor() as usize;
            let row = ((rect.bottom() - p.y) / rect.height() * ny).floor() as usize;
            (row.min(y.steps - 1), column.min(x.steps - 1))
        };
        // The serve's own point.
        let own = serve.and_then(|s| Some(((input(&x.key)?.get)(s)?, (input(&y.key)?.get)(s)?)));
        if let Some((vx, vy)) = own {
            let p = to_point(vx, vy);
            if rect.contains(p) {
                let stroke = Stroke::new(2.0, Color32::BLACK);
                painter.circle_stroke(p, 5.0, stroke);
                painter.line_segment([p - Vec2::X * 8.0, p + Vec2::X * 8.0], stroke);
                painter.line_segment([p - Vec2::Y * 8.0, p + Vec2::Y * 8.0], stroke);
            }
        }
        let output = sweep.output;
        let mut read_out =
            "hover over the map to read a cell; click to set both inputs".to_string();
        let mut action = None;
        if let Some(p) = response.hover_pos() {
            let (row, column) = cell_at(p);
            let (vx, vy) = (x.value(column), y.value(row));
            let value = sweep.values[row * x.steps + column].map_or("none".to_string(), |v| {
                format!("{} {}", short(v), output.unit())
            });
            read_out = format!(
                "{} {} {}, {} {} {}: {} {value}",
                x.key,
                short(vx),
                unit(&x.key),
                y.key,
                short(vy),
                unit(&y.key),
                output.name()
            );
            // A map of an older version of the serve or of other axes is not clicked on.
            if response.clicked() && !stale {
                action = Some(SetInputs {
                    x: (x.key.clone(), vx),
                    y: (y.key.clone(), vy),
                });
            }
        }
        let line = ui.text_style_height(&egui::TextStyle::Body);
        ui.add_sized(
            [ui.available_width(), 2.0 * line + 4.0],
            egui::Label::new(egui::RichText::new(read_out).strong()).wrap(),
        );
        ui.label(format!(
            "x: {} {} to {} {} (left to right); y: {} {} to {} {} (bottom to top)",
            x.key,
            short(x.lo),
            short(x.hi),
            unit(&x.key),
            y.key,
            short(y.lo),
            short(y.hi),
            unit(&y.key)
        ));
        colour_scale(ui, sweep, side);
        let none = sweep.values.iter().filter(|v| v.is_none()).count();
        ui.label(format!(
            "{}×{} cells{}{}; RK4 10 ms with the net and bounce located in the step (spinlab sweep flies dt 1 ms)",
            x.steps,
            y.steps,
            if none > 0 {
                format!(", {none} without a value (grey)")
            } else {
                String::new()
            },
            if stale { ", updating…" } else { "" }
        ));
        action
    }
}

/// The colour scale under the map: a bar from the lowest value to the highest, with both and
/// the output's unit written.
fn colour_scale(ui: &mut egui::Ui, sweep: &Sweep, width: f32) {
    let Some((lo, hi)) = value_range(sweep) else {
        ui.label(format!("no cell has a {}", sweep.output.name()));
        return;
    };
    let (rect, _) = ui.allocate_exact_size(Vec2::new(width, 12.0), Sense::hover());
    let painter = ui.painter_at(rect);
    let steps = 48;
    for k in 0..steps {
        let f = k as f64 / (steps - 1) as f64;
        let [r, g, b] = scale_colour(f);
        let left = rect.left() + rect.width() * k as f32 / steps as f32;
        let right = rect.left() + rect.width() * (k + 1) as f32 / steps as f32;
        painter.rect_filled(
            Rect::from_min_max(Pos2::new(left, rect.top()), Pos2::new(right, rect.bottom())),
            0.0,
            Color32::from_rgb(r, g, b),
        );
    }
    ui.label(format!(
        "{}: {} (left) to {} (right) {}",
        sweep.output.name(),
        short(lo),
        short(hi),
        sweep.output.unit()
    ));
}

/// A value to about four significant digits, without trailing noise.
fn short(v: f64) -> String {
    let magnitude = v.abs();
    if magnitude >= 100.0 {
        format!("{v:.0}")
    } else if magnitude >= 1.0 {
        format!("{v:.2}")
    } else {
        format!("{v:.3}")
    }
}
