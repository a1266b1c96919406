//! The Consistency tab of the analysis panel: "how often does this serve go in if my toss and
//! swing vary a little?" Launches sampled around the selected serve (`spinlab scatter`'s
//! normal spreads, reproducible by their seed), the share in with its 95 % interval, the
//! shares long, wide and into the net, the landing ellipse; the landing cloud is drawn on the
//! court of the 3D view. Recomputed live as the serve or a spread changes.

use egui::{Color32, Sense, Vec2};
use serde::{Deserialize, Serialize};

use crate::analysis::scatter::{Scatter, ScatterSpread, SIGMA_MAX};
use crate::analysis::window::Outcome;
use crate::charts::window_map::outcome_colour;
use crate::sim::analysis::ScatterRequest;

/// Samples offered.
pub const SAMPLE_CHOICES: [usize; 3] = [1000, 2000, 5000];

/// What the tab remembers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ConsistencyPanelState {
    /// Elevation's standard deviation (degrees).
    pub sigma_elevation_deg: f64,
    /// Azimuth's (degrees).
    pub sigma_azimuth_deg: f64,
    /// Speed's (km/h).
    pub sigma_speed_kmh: f64,
    /// Each spin component's (rpm).
    pub sigma_spin_rpm: f64,
    /// Launches sampled.
    pub samples: usize,
    /// The samples' seed.
    pub seed: u64,
    /// Draw the landing cloud on the court.
    pub show_cloud: bool,
}

impl Default for ConsistencyPanelState {
    fn default() -> Self {
        Self {
            sigma_elevation_deg: 0.3,
            sigma_azimuth_deg: 0.5,
            sigma_speed_kmh: 3.0,
            sigma_spin_rpm: 200.0,
            samples: 2000,
            seed: 1,
            show_cloud: true,
        }
    }
}

impl ConsistencyPanelState {
    /// The spread sampled.
    pub fn spread(&self) -> ScatterSpread {
        ScatterSpread {
            elevation_deg: self.sigma_elevation_deg,
            azimuth_deg: self.sigma_azimuth_deg,
            speed_kmh: self.sigma_speed_kmh,
            spin_rpm: self.sigma_spin_rpm,
        }
    }

    /// The scatter of `serve` this state asks for; `Err` naming a spread out of range.
    pub fn request(&self, serve: crate::serve_file::NamedServe) -> Result<ScatterRequest, String> {
        let spread = self.spread();
        spread.check()?;
        Ok(ScatterRequest {
            serve,
            spread,
            samples: {
                let (lo, hi) = super::sweep_panel::choice_range(&SAMPLE_CHOICES);
                self.samples.clamp(lo, hi)
            },
            seed: self.seed,
        })
    }
}

fn colour32(outcome: Outcome) -> Color32 {
    let [r, g, b] = outcome_colour(outcome);
    Color32::from_rgb(r, g, b)
}

/// Draws the tab: the spreads, then the newest scatter (`shown`; `stale`: for an older
/// version of the serve or the spreads).
pub fn show(
    ui: &mut egui::Ui,
    state: &mut ConsistencyPanelState,
    shown: Option<&Scatter>,
    stale: bool,
    lengths: crate::lengths::LengthUnits,
) {
    ui.label("One standard deviation of each launch input, about the serve's own:");
    let sigma = |ui: &mut egui::Ui, label: &str, value: &mut f64, max: f64, unit: &str| {
        ui.horizontal(|ui| {
            ui.label(label);
            ui.add(
                egui::DragValue::new(value)
                    .range(0.0..=max)
                    .speed(max / 400.0)
                    .suffix(format!(" {unit}")),
            )
            .on_hover_text(format!("0 to {max} {unit}"));
        });
    };
    sigma(
        ui,
        "elevation ±",
        &mut state.sigma_elevation_deg,
        SIGMA_MAX.elevation_deg,
        "°",
    );
    sigma(
        ui,
        "azimuth ±",
        &mut state.sigma_azimuth_deg,
        SIGMA_MAX.azimuth_deg,
        "°",
    );
    sigma(
        ui,
        "speed ±",
        &mut state.sigma_speed_kmh,
        SIGMA_MAX.speed_kmh,
        "km/h",
    );
    sigma(
        ui,
        "each spin ±",
        &mut state.sigma_spin_rpm,
        SIGMA_MAX.spin_rpm,
        "rpm",
    );
    ui.horizontal(|ui| {
        egui::ComboBox::from_label("launches")
            .selected_text(state.samples.to_string())
            .show_ui(ui, |ui| {
                for n in SAMPLE_CHOICES {
                    ui.selectable_value(&mut state.samples, n, n.to_string());
                }
            });
        // A TOML integer holds it (the state file).
        ui.add(
            egui::DragValue::new(&mut state.seed)
                .range(0..=u64::from(u32::MAX))
                .prefix("seed "),
        );
    });
    // On a line of its own: beside the launches and the seed it wrapped letter by letter.
    ui.checkbox(&mut state.show_cloud, "landing cloud on the court");
    let Some(scatter) = shown else {
        ui.label("sampling the serve…");
        return;
    };
    let [lo, hi] = scatter.in_share_95;
    ui.label(
        egui::RichText::new(format!(
            "in {:.1} % (95 % interval {:.1} to {:.1} %)",
            100.0 * scatter.in_share,
            100.0 * lo,
            100.0 * hi
        ))
        .strong()
        .size(16.0),
    );
    ui.horizontal_wrapped(|ui| {
        for (k, outcome) in Outcome::ALL.iter().enumerate() {
            let (swatch, _) = ui.allocate_exact_size(Vec2::splat(10.0), Sense::hover());
            ui.painter().rect_filled(swatch, 2.0, colour32(*outcome));
            ui.label(format!(
                "{} {:.1} %",
                outcome.name(),
                100.0 * scatter.counts[k] as f64 / scatter.samples.max(1) as f64
            ));
        }
    });
    match &scatter.landing {
        Some(e) => {
            ui.label(format!(
                "landing ellipse (95 %): centre ({}, {}), half-axes {} × {}, turned {:.0}°",
                lengths.position(e.centre_m[0], true),
                lengths.position(e.centre_m[1], false),
                lengths.position(e.semi_axes_m[0], false),
                lengths.position(e.semi_axes_m[1], false),
                e.angle_deg
            ));
        }
        None => {
            ui.label("fewer than three launches landed: no ellipse");
        }
    }
    ui.label(format!(
        "{} launches, seed {}{}; RK4 10 ms with the net and bounce located in the step (as spinlab scatter)",
        scatter.samples,
        scatter.seed,
        if stale { ", updating…" } else { "" }
    ));
}

/// The scatter's landing points as a cloud for the 3D view, coloured by outcome (at most
/// `max_dots`, the first drawn).
pub fn scatter_cloud(scatter: &Scatter, max_dots: usize) -> Vec<crate::render::CloudDot> {
    scatter
        .points
        .iter()
        .filter_map(|(landing, outcome)| {
            let l = (*landing)?;
            let [r, g, b] = outcome_colour(*outcome);
            Some(crate::render::CloudDot {
                position_m: [l.x as f32, l.y as f32],
                colour_srgb: u32::from(r) << 16 | u32::from(g) << 8 | u32::from(b),
            })
        })
        .take(max_dots)
        .collect()
}
