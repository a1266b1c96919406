//! The serve editor: the serve list, then for the selected serve its name, preset, launch
//! and spin sliders, model choices, and its own court and air.

use egui::{ComboBox, RichText, Ui};

use crate::physics::aero::AeroModel;
use crate::physics::bounce::BounceModel;
use crate::physics::surface::{SurfacePreset, SurfaceTerm};
use crate::physics::units::kmh_to_mps;
use crate::serve_file::accepted;
use strum::IntoEnumIterator;

use super::command::Commands;
use super::serve_edit::{ServeEdit, BALL_WEAR};
use super::undo::UndoStack;
use super::value_slider::{value_slider, SliderSpec};
use super::UiState;

/// Slider ranges, in SI or the unit the label names.
pub mod ranges {
    /// Launch speed (m/s): 54–270 km/h.
    pub const SPEED_MPS: (f64, f64) = (15.0, 75.0);
    /// Elevation (degrees).
    pub const ELEVATION_DEG: (f64, f64) = (-15.0, 15.0);
    /// Azimuth (degrees).
    pub const AZIMUTH_DEG: (f64, f64) = (-20.0, 20.0);
    /// Contact height (m).
    pub const CONTACT_HEIGHT_M: (f64, f64) = (1.5, 3.4);
    /// Lateral position (m): from the left to the right singles sideline.
    pub const LATERAL_M: (f64, f64) = (-4.1, 4.1);
    /// Topspin (rpm; negative = backspin).
    pub const TOPSPIN_RPM: (f64, f64) = (-2000.0, 5000.0);
    /// Sidespin (rpm).
    pub const SIDESPIN_RPM: (f64, f64) = (-4000.0, 4000.0);
    /// Gyro spin (rpm).
    pub const GYRO_RPM: (f64, f64) = (-4000.0, 4000.0);
    /// Air temperature (°C).
    pub const TEMPERATURE_C: (f64, f64) = (-10.0, 45.0);
    /// Altitude (m).
    pub const ALTITUDE_M: (f64, f64) = (-100.0, 3000.0);
    /// Wind speed (m/s).
    pub const WIND_MPS: (f64, f64) = (0.0, 15.0);
}

/// The presets "Add serve" brings in, in turn.
pub const ADD_ORDER: [&str; 5] = ["flat", "slice", "kick", "topspin", "second-serve"];

/// Draws the serve list and the editor of the selected serve.
pub fn editor_ui(
    ui: &mut Ui,
    state: &mut UiState,
    undo: &UndoStack,
    loading: Option<(u64, u64)>,
    commands: &mut Commands,
) {
    ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Wrap);
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            super::serve_list::serve_list_ui(ui, state, undo, loading, commands);
            ui.separator();
            let units = state.units;
            let selected = state.selected;
            if let Some(serve) = state.serves.get_mut(selected) {
                ui.horizontal(|ui| {
                    ui.label("Name");
                    ui.add(
                        egui::TextEdit::singleline(&mut serve.name)
                            .desired_width(170.0)
                            .char_limit(60),
                    )
                    .on_hover_text("Rename the selected serve");
                });
                // The serve's preset, read once a frame for the picker's "(edited)" and the
                // sliders' double-click reset.
                let preset = ServeEdit::from_preset(&serve.name).ok();
                preset_picker(ui, serve, preset.as_ref());
                launch_sliders(ui, serve, units, preset.unwrap_or_default());
                ui.separator();
                model_choices(ui, serve);
                file_only_fields(ui, serve);
            }
            ui.separator();
            conditions_ui(ui, state);
        });
}

fn preset_picker(ui: &mut Ui, serve: &mut ServeEdit, preset: Option<&ServeEdit>) {
    ui.horizontal(|ui| {
        // Edited when the launch or model differs from the preset's (colour, visibility and
        // court belong to the list). A serve named otherwise (a copy, a set's serve, one added
        // from the editor) comes from no preset the picker can name.
        let shown = match preset.cloned() {
            Some(p) => {
                let edited = ServeEdit {
                    colour_srgb: serve.colour_srgb,
                    visible: serve.visible,
                    conditions: serve.conditions.clone(),
                    origin: serve.origin.clone(),
                    ..p
                } != *serve;
                if edited {
                    format!("{} (edited)", serve.name)
                } else {
                    serve.name.clone()
                }
            }
            None => "none (pick one to start from it)".to_string(),
        };
        ComboBox::from_label("Preset")
            .selected_text(shown)
            .height(480.0)
            .show_ui(ui, |ui| {
                for (group, names) in ServeEdit::preset_groups() {
                    ui.label(RichText::new(group).small().weak());
                    for name in names {
                        if ui.selectable_label(serve.name == name, &name).clicked() {
                            match ServeEdit::from_preset(&name) {
                                // The preset's launch and model; the list's colour, visibility
                                // and the serve's court stay.
                                Ok(preset) => {
                                    *serve = ServeEdit {
                                        colour_srgb: serve.colour_srgb,
                                        visible: serve.visible,
                                        conditions: serve.conditions.clone(),
                                        ..preset
                                    }
                                }
                                Err(e) => log::error!("preset {name}: {e}"),
                            }
                        }
                    }
                    ui.separator();
                }
            });
    });
    mirror_row(ui, serve);
}

/// The serve's court and hand, and the buttons that mirror it to the other of each.
fn mirror_row(ui: &mut Ui, serve: &mut ServeEdit) {
    ui.horizontal_wrapped(|ui| {
        let side = serve.court_side();
        ui.label(format!("From the {} court", side.name()));
        if ui
            .button("Other court")
            .on_hover_text(
                "Serve from the other half (deuce to ad, or back): the contact point and the aim mirrored \
                 about the centre line, the spins kept",
            )
            .clicked()
        {
            *serve = serve.other_court();
        }
        if ui
            .button("Other hand")
            .on_hover_text(
                "The same serve by the other hand (right to left, or back): sidespin and gyro spin \
                 mirrored; with Other court, the exact mirror image",
            )
            .clicked()
        {
            *serve = serve.other_hand();
        }
    });
}

/// Decimals of each slider's number, and so its resolution ([`super::value_slider::resolution`]):
/// a tenth of a km/h (mph, m/s), a hundredth of a degree, a centimetre, one rpm.
pub mod decimals {
    /// Speed, in any unit.
    pub const SPEED: usize = 1;
    /// Launch angles (degrees).
    pub const ANGLE: usize = 2;
    /// Contact point (m).
    pub const POSITION: usize = 2;
    /// Spins (rpm).
    pub const SPIN: usize = 0;
}

/// The launch, contact and spin sliders; a double-click resets one to `preset`'s value (the
/// serve's preset, or the default serve where no preset has its name: a copy, a set's serve).
fn launch_sliders(ui: &mut Ui, serve: &mut ServeEdit, units: super::SpeedUnit, preset: ServeEdit) {
    ui.label(RichText::new("Launch").strong());
    let mut speed = units.from_mps(serve.speed_mps);
    let (lo, hi) = ranges::SPEED_MPS;
    let (min_kmh, max_kmh) = accepted::SPEED_KMH;
    let speed_spec = SliderSpec::new(
        "Speed",
        units.from_mps(lo)..=units.from_mps(hi),
        units.from_mps(kmh_to_mps(min_kmh))..=units.from_mps(kmh_to_mps(max_kmh)),
        units.symbol(),
        decimals::SPEED,
    )
    .reset_to(units.from_mps(preset.speed_mps));
    if value_slider(ui, &speed_spec, &mut speed).changed() {
        serve.speed_mps = units.to_mps(speed);
    }
    let rows: [(&str, &mut f64, f64, _, &str, usize); 7] = [
        (
            "Elevation",
            &mut serve.elevation_deg,
            preset.elevation_deg,
            (ranges::ELEVATION_DEG, accepted::ANGLE_DEG),
            "°",
            decimals::ANGLE,
        ),
        (
            "Azimuth",
            &mut serve.azimuth_deg,
            preset.azimuth_deg,
            (ranges::AZIMUTH_DEG, accepted::ANGLE_DEG),
            "°",
            decimals::ANGLE,
        ),
        (
            "Contact height",
            &mut serve.contact_height_m,
            preset.contact_height_m,
            (ranges::CONTACT_HEIGHT_M, accepted::POSITION_M[2]),
            "m",
            decimals::POSITION,
        ),
        (
            "Lateral position",
            &mut serve.lateral_m,
            preset.lateral_m,
            (ranges::LATERAL_M, accepted::POSITION_M[0]),
            "m",
            decimals::POSITION,
        ),
        (
            "Topspin",
            &mut serve.topspin_rpm,
            preset.topspin_rpm,
            (ranges::TOPSPIN_RPM, accepted::SPIN_RPM),
            "rpm",
            decimals::SPIN,
        ),
        (
            "Sidespin",
            &mut serve.sidespin_rpm,
            preset.sidespin_rpm,
            (ranges::SIDESPIN_RPM, accepted::SPIN_RPM),
            "rpm",
            decimals::SPIN,
        ),
        (
            "Gyro spin",
            &mut serve.gyro_rpm,
            preset.gyro_rpm,
            (ranges::GYRO_RPM, accepted::SPIN_RPM),
            "rpm",
            decimals::SPIN,
        ),
    ];
    for (index, (label, value, reset, ranges, unit, places)) in rows.into_iter().enumerate() {
        match index {
            2 => {
                ui.label(RichText::new("Contact").strong());
            }
            4 => {
                ui.label(RichText::new("Spin").strong());
            }
            _ => {}
        }
        // Lengths in the unit that goes with the speeds (feet with mph), typed and shown so;
        // the serve keeps metres.
        let (per_m, _, length_unit) = units.lengths().position_scale();
        if unit == "m" && per_m != 1.0 {
            let scaled = |(lo, hi): (f64, f64)| (lo * per_m, hi * per_m);
            let spec = spec(
                label,
                (scaled(ranges.0), scaled(ranges.1)),
                length_unit,
                places,
            )
            .reset_to(reset * per_m);
            let mut shown = *value * per_m;
            if value_slider(ui, &spec, &mut shown).changed() {
                *value = shown / per_m;
            }
        } else {
            let spec = spec(label, ranges, unit, places).reset_to(reset);
            value_slider(ui, &spec, value);
        }
    }
    let spin = serve.spin_vector_rad_s();
    let total_rpm = crate::physics::units::rad_s_to_rpm(spin.length());
    let tilt_deg = if spin.length() > 1e-9 {
        (spin.z / spin.length()).asin().to_degrees()
    } else {
        0.0
    };
    ui.label(format!(
        "Spin axis: {total_rpm:.0} rpm, tilted {tilt_deg:+.0}° from the court (arrow on the ball)"
    ));
}

/// A slider's spec with its rail over `(lo, hi)` that takes typed values over `(min, max)`.
fn spec<'a>(
    label: &'a str,
    ((lo, hi), (min, max)): ((f64, f64), (f64, f64)),
    unit: &'a str,
    decimals: usize,
) -> SliderSpec<'a> {
    SliderSpec::new(label, lo..=hi, min..=max, unit, decimals)
}

/// A slider with its rail over `(lo, hi)` that takes typed values over `(min, max)`, reset by
/// a double-click to `reset`.
fn slider(
    ui: &mut Ui,
    label: &str,
    value: &mut f64,
    ranges: ((f64, f64), (f64, f64)),
    unit: &str,
    decimals: usize,
    reset: f64,
) {
    value_slider(
        ui,
        &spec(label, ranges, unit, decimals).reset_to(reset),
        value,
    );
}

fn model_choices(ui: &mut Ui, serve: &mut ServeEdit) {
    ui.label(RichText::new("Model").strong());
    ComboBox::from_label("Base model")
        .selected_text(if serve.seed_stepping {
            "seed"
        } else {
            "validated"
        })
        .show_ui(ui, |ui| {
            if ui
                .selectable_label(!serve.seed_stepping, "validated")
                .clicked()
            {
                serve.seed_stepping = false;
                serve.aero = AeroModel::Cross2020;
                serve.bounce = BounceModel::Cross;
            }
            if ui
                .selectable_label(serve.seed_stepping, "seed")
                .on_hover_text("The seed program: its aero, bounce, stepping and gravity")
                .clicked()
            {
                serve.seed_stepping = true;
                serve.aero = AeroModel::Seed;
                serve.bounce = BounceModel::Seed;
            }
        });
    ComboBox::from_label("Aero model")
        .selected_text(serve.aero.name())
        .show_ui(ui, |ui| {
            for aero in [
                AeroModel::Cross2020,
                AeroModel::Stepanek1988,
                AeroModel::Seed,
            ] {
                ui.selectable_value(&mut serve.aero, aero, aero.name());
            }
        });
    ComboBox::from_label("Bounce model")
        .selected_text(serve.bounce.name())
        .show_ui(ui, |ui| {
            for bounce in [BounceModel::Cross, BounceModel::Seed] {
                ui.selectable_value(&mut serve.bounce, bounce, bounce.name());
            }
        });
    let current = BALL_WEAR
        .iter()
        .find(|(_, cd)| *cd == serve.drag_coefficient)
        .map_or_else(
            || format!("C_D {:.3}", serve.drag_coefficient.unwrap_or_default()),
            |(label, _)| (*label).to_string(),
        );
    ComboBox::from_label("Ball wear")
        .selected_text(current)
        .width(180.0)
        .show_ui(ui, |ui| {
            for (label, cd) in BALL_WEAR {
                ui.selectable_value(&mut serve.drag_coefficient, cd, label);
            }
        });
}

/// The surface's bounce parameters (docs/physics.md §4), folded away until opened: moving one
/// makes the surface a custom one over the picked preset, as a file's `mu`, `e_y`, … do.
fn bounce_parameters(ui: &mut Ui, conditions: &mut crate::ui::serve_edit::Conditions) {
    egui::CollapsingHeader::new("Bounce parameters")
        .id_salt("bounce parameters")
        .show(ui, |ui| {
            let before = conditions.surface_model();
            let mut s = before.clone();
            for &term in SurfaceTerm::ALL {
                let mut value = term.get(&s);
                let (lo, hi) = term.range();
                let preset = term.get(&conditions.surface.surface());
                let spec =
                    SliderSpec::new(term.label(), lo..=hi, lo..=hi, term.unit(), term.decimals())
                        .reset_to(preset);
                value_slider(ui, &spec, &mut value);
                term.set(&mut s, value);
            }
            if s != before {
                s.name = "custom".into();
                conditions.custom_surface = Some(s);
            }
        });
}

fn conditions_ui(ui: &mut Ui, state: &mut UiState) {
    ui.horizontal(|ui| {
        ui.label(RichText::new("Court and air (this serve)").strong());
        if state.serves.len() > 1
            && ui
                .small_button("apply to all")
                .on_hover_text("Give every serve this serve's court and air")
                .clicked()
        {
            let conditions = state.serves[state.selected].conditions.clone();
            for serve in &mut state.serves {
                serve.conditions = conditions.clone();
            }
        }
    });
    let selected = state.selected;
    let Some(serve) = state.serves.get_mut(selected) else {
        return;
    };
    let conditions = &mut serve.conditions;
    let shown = match conditions.custom_surface {
        Some(_) => format!("custom, drawn as {}", conditions.surface.name()),
        None => conditions.surface.name().to_string(),
    };
    ComboBox::from_label("Surface")
        .selected_text(shown)
        .show_ui(ui, |ui| {
            for preset in SurfacePreset::iter() {
                let picked = conditions.custom_surface.is_none() && conditions.surface == preset;
                if ui.selectable_label(picked, preset.name()).clicked() {
                    conditions.surface = preset;
                    conditions.custom_surface = None;
                }
            }
        });
    if conditions.custom_surface.is_some() {
        ui.label(
            RichText::new(format!(
                "Custom surface: {} (picking a surface replaces it)",
                conditions.surface_model().describe()
            ))
            .small(),
        );
    }
    bounce_parameters(ui, conditions);
    if serve.bounce == crate::physics::bounce::BounceModel::Seed {
        // The seed program's bounce has constants of its own (as `spinlab simulate` says).
        ui.label(
            RichText::new(
                "The seed bounce has its own constants: the surface is drawn, but does not \
                 change the bounce (pick the cross bounce to compare surfaces)",
            )
            .small(),
        );
    }
    let weather_before = (conditions.temperature_c, conditions.altitude_m);
    let defaults = crate::ui::serve_edit::Conditions::default();
    slider(
        ui,
        "Temperature",
        &mut conditions.temperature_c,
        (ranges::TEMPERATURE_C, accepted::TEMPERATURE_C),
        "°C",
        0,
        defaults.temperature_c,
    );
    slider(
        ui,
        "Altitude",
        &mut conditions.altitude_m,
        (ranges::ALTITUDE_M, accepted::ALTITUDE_M),
        "m",
        0,
        defaults.altitude_m,
    );
    if (conditions.temperature_c, conditions.altitude_m) != weather_before {
        conditions.standard_air = false;
        conditions.density_override_kg_m3 = None;
    }
    if conditions.standard_air {
        ui.label(format!(
            "Air density {:.3} kg/m³ (the models' standard; move temperature or altitude to \
             use the weather)",
            conditions.air_density_kg_m3()
        ));
    } else {
        ui.horizontal_wrapped(|ui| {
            ui.label(format!(
                "Air density {:.3} kg/m³ ({:.0} % humidity)",
                conditions.air_density_kg_m3(),
                conditions.humidity_percent
            ));
            if ui.small_button("standard").clicked() {
                conditions.standard_air = true;
            }
        });
    }
    slider(
        ui,
        "Wind speed",
        &mut conditions.wind_speed_mps,
        (ranges::WIND_MPS, (0.0, accepted::WIND_MPS.1)),
        "m/s",
        1,
        defaults.wind_speed_mps,
    );
    slider(
        ui,
        "Wind toward",
        &mut conditions.wind_toward_deg,
        ((-180.0, 180.0), (-180.0, 180.0)),
        "°",
        0,
        defaults.wind_toward_deg,
    );
    ui.label(
        RichText::new("Wind toward 0° = tailwind down the court, ±180° = headwind, 90° = toward the server's right")
            .small()
            .weak(),
    );
    if conditions.wind_up_mps != 0.0 {
        ui.label(
            RichText::new(format!(
                "Vertical wind from the set file: {:+.2} m/s (kept)",
                conditions.wind_up_mps
            ))
            .small(),
        );
    }
}

/// What a loaded serve's file sets that the editor has no control for: shown, kept on save.
fn file_only_fields(ui: &mut Ui, serve: &ServeEdit) {
    let Some(origin) = &serve.origin else {
        return;
    };
    let mut kept = Vec::new();
    if let Some(dt_ms) = origin.layer.model.as_ref().and_then(|m| m.dt_ms) {
        kept.push(format!("step {dt_ms} ms"));
    }
    if let Some(description) = &origin.layer.description {
        kept.push(format!("\"{description}\""));
    }
    if !kept.is_empty() {
        ui.label(
            RichText::new(format!("From the set file (kept): {}", kept.join(", ")))
                .small()
                .weak(),
        );
    }
}
