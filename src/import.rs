//! A tracked match as a serve set: the serves of a CourtVision file ([`crate::tracking`]),
//! chosen by server, serve number and side, each fitted to its net crossing and bounce
//! ([`crate::analysis::fit_many`]) and written as a set serve that carries its tracked points
//! (`[serve.tracked]`), so the window and `spinlab snapshot` draw model and measurement
//! together. The return contact is left out of the fit: how far the model's path passes from
//! it is the test of the bounce.
//!
//! Used by `spinlab import courtvision` and the window's Load of a CSV file.

use crate::analysis::fit::Fit;
use crate::analysis::watch::Watch;
use crate::physics::units::{rad_s_to_rpm, KMH_PER_MPS};
use crate::physics::Model;
use crate::serve_file::{resolve, ModelLayer, ServeLayer};
use crate::serve_set::{ServeSet, SetServe, MAX_SET_SERVES};
use crate::tracking::courtvision::{self, ReadError};
use crate::tracking::{CourtKind, CourtSide, TrackedServe};

/// Which serves of a file to import (each `None` takes every one).
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Choice {
    /// The server's id (the file's `server_id`).
    pub server: Option<String>,
    /// 1 for first serves, 2 for second serves.
    pub serve_number: Option<u8>,
    /// The half of the court served into.
    pub side: Option<CourtSide>,
    /// At most this many serves (the first ones of the file that are chosen).
    pub limit: Option<usize>,
}

/// A row or serve of the file that is not in the set, and why.
#[derive(Clone, Debug, PartialEq)]
pub struct Left {
    /// The serve's id (`match/point`), or the row's line where no id could be read.
    pub id: String,
    /// Why it is not in the set.
    pub reason: String,
}

/// What an import made.
#[derive(Clone, Debug, Default)]
pub struct Imported {
    /// The fitted serves, in file order, each with its tracked points.
    pub set: ServeSet,
    /// The rows and serves left out, with their reasons (faults, missing points, fits that do
    /// not meet the points).
    pub left: Vec<Left>,
    /// The serves the choice took (before fitting).
    pub chosen: usize,
}

/// Why nothing could be imported.
#[derive(Debug, thiserror::Error)]
pub enum ImportError {
    /// Not a CourtVision file, or not readable as CSV.
    #[error("{0}")]
    Read(#[from] ReadError),
    /// The server asked for serves nowhere in the file.
    #[error("server {given}: no serve of this file is by that server; the file's servers are {}", servers.join(", "))]
    NoSuchServer {
        /// The id asked for.
        given: String,
        /// The ids the file has.
        servers: Vec<String>,
    },
    /// The choice left no serve with a radar speed and an impact point.
    #[error("no serve of this file is {0}")]
    NothingChosen(String),
    /// More serves chosen than a set holds.
    #[error("{0} serves chosen; a serve set holds at most {MAX_SET_SERVES}: choose a server, serve number or side, or give a limit")]
    TooMany(usize),
}

/// How far a fitted path may miss the net crossing or the bounce (m) and still be the serve:
/// the fit's own bound for a found flight.
pub const MISS_M: f64 = crate::analysis::fit::FOUND_M;

/// Reads a CourtVision file's text (`source` names its match where it has no match column,
/// usually the file's stem), chooses its serves and fits each; `watch` hears one launch per
/// serve fitted and may stop the fits.
pub fn import(
    text: &str,
    source: &str,
    choice: &Choice,
    watch: &dyn Watch,
) -> Result<Imported, ImportError> {
    let read = courtvision::read(text.as_bytes(), source)?;
    let mut left: Vec<Left> = read
        .skipped
        .iter()
        .map(|s| Left {
            id: s.id.clone(),
            reason: s.why(),
        })
        .collect();
    let mut serves = read.serves;
    if let Some(server) = &choice.server {
        if !serves.iter().any(|s| s.server.as_deref() == Some(server)) {
            let mut servers: Vec<String> = serves.iter().filter_map(|s| s.server.clone()).collect();
            servers.sort();
            servers.dedup();
            if servers.is_empty() {
                servers.push("(none: the file has no server_id column)".into());
            }
            return Err(ImportError::NoSuchServer {
                given: server.clone(),
                servers,
            });
        }
    }
    serves.retain(|s| chosen(s, choice));
    if serves.is_empty() {
        return Err(ImportError::NothingChosen(describe(choice)));
    }
    let (mut fittable, unfittable): (Vec<TrackedServe>, Vec<TrackedServe>) = serves
        .into_iter()
        .partition(|s| s.net_m.is_some() && s.bounce_m.is_some());
    left.extend(unfittable.into_iter().map(|s| Left {
        id: s.id,
        reason: "no net crossing or no bounce recorded: nothing to fit the launch to".into(),
    }));
    if let Some(limit) = choice.limit {
        fittable.truncate(limit);
    }
    if fittable.len() > MAX_SET_SERVES {
        return Err(ImportError::TooMany(fittable.len()));
    }
    let chosen = fittable.len();
    let models: Vec<(ModelLayer, Model)> = fittable.iter().map(model_of).collect();
    let just_models: Vec<Model> = models.iter().map(|(_, m)| m.clone()).collect();
    let fits = crate::analysis::fit_many::fit_all(&fittable, &just_models, true, watch);
    let mut set = ServeSet::default();
    for ((tracked, (layer, _)), fitted) in fittable.into_iter().zip(models).zip(fits) {
        match fitted.and_then(|f| met(&f).map(|()| f)) {
            Ok(f) => {
                let index = set.serves.len();
                set.serves.push(set_serve(tracked, layer, &f, index));
            }
            Err(reason) => left.push(Left {
                id: tracked.id,
                reason,
            }),
        }
    }
    Ok(Imported { set, left, chosen })
}

fn chosen(serve: &TrackedServe, choice: &Choice) -> bool {
    let server = choice
        .server
        .as_ref()
        .is_none_or(|id| serve.server.as_ref() == Some(id));
    let number = choice
        .serve_number
        .is_none_or(|n| serve.serve_number == Some(n));
    let side = choice.side.is_none_or(|side| serve.side == Some(side));
    server && number && side
}

/// "by ATPN409, second serves, into the ad court" (or "a serve" for no choice).
fn describe(choice: &Choice) -> String {
    let mut parts = Vec::new();
    if let Some(server) = &choice.server {
        parts.push(format!("by {server}"));
    }
    if let Some(n) = choice.serve_number {
        parts.push(
            if n == 1 {
                "a first serve"
            } else {
                "a second serve"
            }
            .to_string(),
        );
    }
    if let Some(side) = choice.side {
        parts.push(format!("into the {} court", side.name()));
    }
    if parts.is_empty() {
        "a serve with a radar speed and an impact point".into()
    } else {
        parts.join(", ")
    }
}

/// The fit meets the net crossing and the bounce, or why not.
fn met(fit: &Fit) -> Result<(), String> {
    let miss_m = fit.residuals.worst_before_bounce_m();
    if miss_m < MISS_M {
        Ok(())
    } else {
        Err(format!(
            "no launch from the impact at the radar speed passes through the net crossing and the bounce: the closest misses by {:.0} mm",
            miss_m * 1e3
        ))
    }
}

/// The model a serve is fitted and flown under: the validated model on its court's preset
/// (`hard` where the file does not name the event).
fn model_of(serve: &TrackedServe) -> (ModelLayer, Model) {
    let layer = ModelLayer {
        surface: Some(serve.court.unwrap_or(CourtKind::Hard).preset()),
        ..ModelLayer::default()
    };
    let serve_layer = ServeLayer {
        model: Some(layer.clone()),
        ..ServeLayer::default()
    };
    // The flat preset under a surface preset always resolves.
    let model = resolve(&[serve_layer]).map_or_else(|_| Model::default(), |n| n.model);
    (layer, model)
}

/// A serve's name in the list: who, which serve, how fast, where from and which point.
fn name_of(serve: &TrackedServe) -> String {
    let mut parts = Vec::new();
    if let Some(server) = &serve.server {
        parts.push(server.clone());
    }
    match serve.serve_number {
        Some(1) => parts.push("1st".into()),
        Some(2) => parts.push("2nd".into()),
        _ => {}
    }
    parts.push(format!("{:.0} km/h", serve.speed_mps * KMH_PER_MPS));
    if let Some(side) = serve.side {
        parts.push(side.name().into());
    }
    parts.push(serve.id.rsplit('/').next().unwrap_or(&serve.id).to_string());
    parts.join(" ")
}

fn set_serve(tracked: TrackedServe, model: ModelLayer, fit: &Fit, index: usize) -> SetServe {
    let launch = &fit.launch;
    let layer = ServeLayer {
        name: Some(name_of(&tracked)),
        position_m: Some(tracked.impact_m.to_array()),
        speed_mps: Some(launch.speed_mps),
        elevation_deg: Some(launch.elevation_rad.to_degrees()),
        azimuth_deg: Some(launch.azimuth_rad.to_degrees()),
        topspin_rpm: Some(rad_s_to_rpm(launch.topspin_rad_s)),
        sidespin_rpm: Some(rad_s_to_rpm(launch.sidespin_rad_s)),
        gyro_rpm: Some(rad_s_to_rpm(launch.gyro_rad_s)),
        model: Some(model),
        ..ServeLayer::default()
    };
    SetServe {
        layer,
        colour_srgb: crate::render::palette::trail_colour_srgb(index),
        // The first is replayed; the rest are in the list and on the placement map, shown
        // when ticked or picked.
        visible: index == 0,
        tracked: Some(tracked),
    }
}
