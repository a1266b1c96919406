//! What the sliders edit: one serve of the set ([`ServeEdit`]: its launch, its model, its
//! court and air ([`Conditions`]), its colour and visibility), in named units, turned into
//! the physics' [`NamedServe`] only when the set is sent to the simulation, and into a
//! serve-set file's [`SetServe`] when the set is saved. A serve loaded from a file keeps
//! that file's fields ([`LoadedServe`]), so saving loses nothing and the window simulates
//! what the command line would.

use glam::DVec3;
use serde::{Deserialize, Serialize};

use crate::physics::aero::AeroModel;
use crate::physics::bounce::BounceModel;
use crate::physics::model::BaseModel;
use crate::physics::surface::SurfaceTerm;
use crate::physics::units::{rad_s_to_rpm, rpm_to_rad_s};
use crate::physics::{Launch, LaunchAngles, Model, ServeSpec, Stepping};
use crate::render::palette;
use crate::serve_file::{presets, resolve, ModelLayer, NamedServe, ServeFileError, ServeLayer};
use crate::serve_set::SetServe;

pub use super::conditions::{Conditions, HUMIDITY};
pub use super::loaded_serve::LoadedServe;

/// One serve as the editor shows it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct ServeEdit {
    /// Name in the serve list (the preset's, until edited).
    pub name: String,
    /// Launch speed (m/s).
    pub speed_mps: f64,
    /// Elevation above the horizontal (degrees; negative = downward).
    pub elevation_deg: f64,
    /// Azimuth from straight down the court toward the server's right (degrees).
    pub azimuth_deg: f64,
    /// Height of the ball's centre at contact (m).
    pub contact_height_m: f64,
    /// Lateral position at contact (m; positive = right of the centre mark, the deuce side).
    pub lateral_m: f64,
    /// Distance inside the baseline at contact (m; presets put it at 0.3 m).
    pub forward_m: f64,
    /// Topspin (rpm; negative = backspin).
    pub topspin_rpm: f64,
    /// Sidespin (rpm; positive = slice for a right-hander).
    pub sidespin_rpm: f64,
    /// Gyro (rifle) spin about the direction of travel (rpm).
    pub gyro_rpm: f64,
    /// Drag and lift model.
    pub aero: AeroModel,
    /// Bounce model.
    pub bounce: BounceModel,
    /// A fixed drag coefficient for the ball's wear; `None` keeps the aero model's own.
    pub drag_coefficient: Option<f64>,
    /// The seed program's stepping and gravity (the `seed-*` presets), else the validated.
    pub seed_stepping: bool,
    /// This serve's court and air (each serve keeps its own, so clay can face grass).
    pub conditions: Conditions,
    /// Trail, legend and plot colour (sRGB 0xRRGGBB).
    pub colour_srgb: u32,
    /// Shown in the view, the plots and the comparison.
    pub visible: bool,
    /// The file this serve was loaded from, if any: its fields are written back on save
    /// (changed only where the editor changed them) and it is simulated from them.
    pub origin: Option<Box<LoadedServe>>,
    /// What a tracking system recorded of this serve, if it is a real one: drawn as markers
    /// beside the path and compared with it in the readouts.
    pub tracked: Option<crate::tracking::TrackedServe>,
}

/// A value back from a unit conversion to twelve significant digits: a preset's 2800 rpm
/// goes through rad/s and returns as 2799.9999999999995, which the editor would show and a
/// saved set would write; no value a user types has more digits than this keeps.
fn as_typed(value: f64) -> f64 {
    format!("{value:.11e}").parse().unwrap_or(value)
}

impl Default for ServeEdit {
    fn default() -> Self {
        // The `flat` preset is embedded in the binary and its test resolves it.
        Self::from_preset("flat").unwrap_or_else(|_| Self::fallback())
    }
}

/// Ball wear choices and the drag coefficient each stands for (docs/physics.md §2).
pub const BALL_WEAR: [(&str, Option<f64>); 4] = [
    ("model's own C_D", None),
    ("new ball, free flight (0.507)", Some(0.507)),
    ("new ball, Hawk-Eye (0.579)", Some(0.579)),
    ("used ball, Hawk-Eye (0.603)", Some(0.603)),
];

impl ServeEdit {
    fn fallback() -> Self {
        Self {
            name: "flat".into(),
            speed_mps: 190.0 / 3.6,
            elevation_deg: -4.0,
            azimuth_deg: -1.5,
            contact_height_m: 2.84,
            lateral_m: 0.5,
            forward_m: 0.3,
            topspin_rpm: 600.0,
            sidespin_rpm: 0.0,
            gyro_rpm: 0.0,
            aero: AeroModel::Cross2020,
            bounce: BounceModel::Cross,
            drag_coefficient: None,
            seed_stepping: false,
            conditions: Conditions::default(),
            colour_srgb: palette::trail_colour_srgb(0),
            visible: true,
            origin: None,
            tracked: None,
        }
    }

    /// The shipped preset `name`, as the editor shows it, or the left-handed version of a
    /// coaching preset ("kick (left-handed)", [`super::mirror::left_handed`]).
    pub fn from_preset(name: &str) -> Result<Self, ServeFileError> {
        if let Some(base) = name.strip_suffix(super::mirror::LEFT_HANDED) {
            if presets::coaching_names().contains(&base) {
                return Ok(super::mirror::left_handed(&Self::from_preset(base)?));
            }
        }
        let serve = presets::serve(name)?;
        Ok(Self::from_named_serve(&serve))
    }

    /// The presets the window offers, in groups: the coaching presets and their left-handed
    /// versions, then the seed program's.
    pub fn preset_groups() -> [(&'static str, Vec<String>); 3] {
        let coaching = presets::coaching_names();
        [
            (
                "Coaching (right-handed)",
                coaching.iter().map(|n| (*n).to_owned()).collect(),
            ),
            (
                "Coaching (left-handed)",
                coaching
                    .iter()
                    .map(|n| format!("{n}{}", super::mirror::LEFT_HANDED))
                    .collect(),
            ),
            (
                "Seed program (its serves and test cases)",
                presets::seed_names()
                    .iter()
                    .map(|n| (*n).to_owned())
                    .collect(),
            ),
        ]
    }

    /// A resolved serve as the editor shows it (raw velocity and spin vectors are turned into
    /// speed, angles and launch-frame spins).
    pub fn from_named_serve(serve: &NamedServe) -> Self {
        let angles = match serve.spec.launch {
            Launch::Angles(a) => a,
            Launch::Vectors {
                velocity_mps,
                spin_rad_s,
            } => angles_of_vectors(velocity_mps, spin_rad_s),
        };
        let p = serve.spec.position_m;
        Self {
            name: serve.name.clone(),
            speed_mps: angles.speed_mps,
            elevation_deg: as_typed(angles.elevation_rad.to_degrees()),
            azimuth_deg: as_typed(angles.azimuth_rad.to_degrees()),
            contact_height_m: p.z,
            lateral_m: p.x,
            forward_m: p.y,
            topspin_rpm: as_typed(rad_s_to_rpm(angles.topspin_rad_s)),
            sidespin_rpm: as_typed(rad_s_to_rpm(angles.sidespin_rad_s)),
            gyro_rpm: as_typed(rad_s_to_rpm(angles.gyro_rad_s)),
            aero: serve.model.aero,
            bounce: serve.model.bounce,
            drag_coefficient: serve.model.drag_coefficient,
            seed_stepping: serve.model.stepping == Stepping::Seed,
            conditions: Conditions::of_model(&serve.model),
            colour_srgb: palette::trail_colour_srgb(0),
            visible: true,
            origin: None,
            tracked: None,
        }
    }

    /// A serve-set entry as the editor shows it, keeping the file's own fields (see
    /// [`LoadedServe`]): what the editor has no control for (a custom surface's μ and e, the
    /// step, the humidity, a vertical wind, the description) is saved back and simulated.
    pub fn from_set_serve(serve: &SetServe) -> Result<Self, ServeFileError> {
        let named = serve.resolve()?;
        let mut edit = Self::from_named_serve(&named);
        let model = serve.layer.model.clone().unwrap_or_default();
        let c = &mut edit.conditions;
        let weather = model.temperature_c.is_some()
            || model.altitude_m.is_some()
            || model.humidity_percent.is_some();
        if weather && model.air_density_kg_m3.is_none() {
            c.standard_air = false;
            c.density_override_kg_m3 = None;
            c.temperature_c = model.temperature_c.unwrap_or(20.0);
            c.altitude_m = model.altitude_m.unwrap_or(0.0);
            c.humidity_percent = model.humidity_percent.unwrap_or(HUMIDITY * 100.0);
        }
        if model.has_custom_surface() {
            // The court is drawn as the surface the custom values modify.
            c.custom_surface = Some(named.model.surface.clone());
            let base = SetServe {
                layer: ServeLayer {
                    model: Some(model.without_custom_surface()),
                    ..serve.layer.clone()
                },
                ..serve.clone()
            };
            c.surface = base
                .resolve()
                .ok()
                .and_then(|b| b.model.surface.name.parse().ok())
                .unwrap_or_default();
        }
        edit.colour_srgb = serve.colour_srgb;
        edit.visible = serve.visible;
        edit.tracked = serve.tracked.clone();
        edit.origin = Some(Box::new(LoadedServe {
            layer: serve.layer.clone(),
            as_loaded: edit.clone(),
        }));
        Ok(edit)
    }

    /// This serve as a serve-set entry: a loaded serve's file fields with the editor's
    /// changes, else the editor's own values (what [`Self::from_set_serve`] reads back).
    pub fn to_set_serve(&self) -> SetServe {
        let own = self.own_layer();
        SetServe {
            layer: match &self.origin {
                Some(origin) => origin.layer_with_edits(&own),
                None => own,
            },
            colour_srgb: self.colour_srgb,
            visible: self.visible,
            tracked: self.tracked.clone(),
        }
    }

    /// The editor's values as a serve file's layer, in the editor's own form (speed in m/s,
    /// angles and launch-frame spins, every model field it shows).
    pub fn own_layer(&self) -> ServeLayer {
        let c = &self.conditions;
        let wind = c.wind_vector_mps();
        let (temperature_c, altitude_m, humidity_percent, air_density_kg_m3) =
            match (c.standard_air, c.density_override_kg_m3) {
                (true, _) => (None, None, None, None),
                (false, Some(d)) => (None, None, None, Some(d)),
                (false, None) => (
                    Some(c.temperature_c),
                    Some(c.altitude_m),
                    Some(c.humidity_percent),
                    None,
                ),
            };
        let mut model = ModelLayer {
            model: Some(if self.seed_stepping {
                BaseModel::Seed
            } else {
                BaseModel::Validated
            }),
            aero: Some(self.aero),
            bounce: Some(self.bounce),
            surface: Some(c.surface),
            cd: self.drag_coefficient,
            air_density_kg_m3,
            temperature_c,
            altitude_m,
            humidity_percent,
            wind_mps: (wind != DVec3::ZERO).then(|| wind.to_array()),
            ..ModelLayer::default()
        };
        if let Some(custom) = &c.custom_surface {
            for &term in SurfaceTerm::ALL {
                model.set_surface_term(term, Some(term.get(custom)));
            }
        }
        ServeLayer {
            name: Some(self.name.clone()),
            position_m: Some([self.lateral_m, self.forward_m, self.contact_height_m]),
            speed_mps: Some(self.speed_mps),
            elevation_deg: Some(self.elevation_deg),
            azimuth_deg: Some(self.azimuth_deg),
            topspin_rpm: Some(self.topspin_rpm),
            sidespin_rpm: Some(self.sidespin_rpm),
            gyro_rpm: Some(self.gyro_rpm),
            model: Some(model),
            ..ServeLayer::default()
        }
    }

    /// This serve under its own conditions, ready to simulate: a loaded serve resolved from
    /// its file's fields with the editor's changes, as `spinlab simulate --serve` resolves.
    pub fn to_named(&self) -> NamedServe {
        if let Some(origin) = &self.origin {
            let layer = origin.layer_with_edits(&self.own_layer());
            // The sliders keep values in the files' ranges; should one not be, the editor's
            // own form still simulates.
            if let Ok(serve) = resolve(std::slice::from_ref(&layer)) {
                return serve;
            }
        }
        self.to_named_serve(&self.conditions)
    }

    /// The launch in the physics' SI form.
    pub fn launch_angles(&self) -> LaunchAngles {
        LaunchAngles {
            speed_mps: self.speed_mps,
            elevation_rad: self.elevation_deg.to_radians(),
            azimuth_rad: self.azimuth_deg.to_radians(),
            topspin_rad_s: rpm_to_rad_s(self.topspin_rpm),
            sidespin_rad_s: rpm_to_rad_s(self.sidespin_rpm),
            gyro_rad_s: rpm_to_rad_s(self.gyro_rpm),
        }
    }

    /// The physical spin vector at contact (rad/s, world frame): the arrow on the ball.
    pub fn spin_vector_rad_s(&self) -> DVec3 {
        self.launch_angles().vectors().1
    }

    /// This serve under `conditions` (not necessarily its own), ready to simulate.
    pub fn to_named_serve(&self, conditions: &Conditions) -> NamedServe {
        let mut model = if self.seed_stepping {
            Model::seed()
        } else {
            Model::validated()
        };
        model.aero = self.aero;
        model.bounce = self.bounce;
        model.drag_coefficient = self.drag_coefficient;
        model.surface = conditions.surface_model();
        model.air.density_kg_m3 = conditions.air_density_kg_m3();
        model.air.wind_mps = conditions.wind_vector_mps();
        NamedServe {
            name: self.name.clone(),
            spec: ServeSpec {
                position_m: DVec3::new(self.lateral_m, self.forward_m, self.contact_height_m),
                launch: Launch::Angles(self.launch_angles()),
            },
            model,
            court: conditions.surface,
        }
    }
}

/// Speed, angles and launch-frame spins of raw vectors (the inverse of
/// [`LaunchAngles::vectors`] for a velocity that is not vertical).
fn angles_of_vectors(velocity_mps: DVec3, spin_rad_s: DVec3) -> LaunchAngles {
    let speed_mps = velocity_mps.length();
    let horizontal = velocity_mps.truncate().length();
    let azimuth_rad = velocity_mps.x.atan2(velocity_mps.y);
    let d = DVec3::new(azimuth_rad.sin(), azimuth_rad.cos(), 0.0);
    LaunchAngles {
        speed_mps,
        elevation_rad: velocity_mps.z.atan2(horizontal),
        azimuth_rad,
        topspin_rad_s: spin_rad_s.dot(DVec3::Z.cross(d)),
        sidespin_rad_s: spin_rad_s.z,
        gyro_rad_s: spin_rad_s.dot(d),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_preset_round_trips_through_the_editor() {
        let preset = presets::serve("kick").unwrap();
        let edit = ServeEdit::from_named_serve(&preset);
        assert!((edit.speed_mps * 3.6 - 150.0).abs() < 1e-9);
        assert!((edit.gyro_rpm - 2200.0).abs() < 1e-9);
        // The file's own numbers, not their round trip through rad/s (2799.9999999999995).
        assert_eq!(edit.topspin_rpm, 2800.0);
        let back = edit.to_named_serve(&Conditions::default());
        assert_eq!(back.spec.position_m, preset.spec.position_m);
        let (v0, w0) = preset.spec.initial_velocity_and_spin();
        let (v1, w1) = back.spec.initial_velocity_and_spin();
        assert!((v0 - v1).length() < 1e-9 && (w0 - w1).length() < 1e-9);
    }

    #[test]
    fn raw_vectors_become_angles_that_give_them_back() {
        let a = LaunchAngles {
            speed_mps: 40.0,
            elevation_rad: 0.1,
            azimuth_rad: -0.2,
            topspin_rad_s: 100.0,
            sidespin_rad_s: -50.0,
            gyro_rad_s: 30.0,
        };
        let (v, w) = a.vectors();
        let (v2, w2) = angles_of_vectors(v, w).vectors();
        assert!((v - v2).length() < 1e-9 && (w - w2).length() < 1e-9);
    }
}
