//! Sweeps over any two inputs, as the "Tables" sheet of Alan Nathan's trajectory calculator
//! tabulates any output against two varied inputs: every field a serve file accepts (launch,
//! contact point, spins, air, wind, the surface's bounce parameters under `[model]`) may be
//! an axis, set by its file key exactly as a serve file would set it (so it is checked the
//! same way, and a cell equals `spinlab simulate` with those two values), and any of
//! [`SweepOutput`] is read off each cell's path.

use serde::Serialize;

use crate::physics::{court, simulate_batch, SimError, SimOptions, Trajectory};
use crate::serve_file::{resolve, ServeFileError, ServeLayer};

/// Values per axis a sweep takes.
pub const STEPS_RANGE: (usize, usize) = (2, 401);

/// One varied input: a serve file's key and its values, `lo` to `hi` in `steps` even steps.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct SweepAxis {
    /// The file key ("speed_kmh", "topspin_rpm", "e_y", …).
    pub key: String,
    /// First value.
    pub lo: f64,
    /// Last value.
    pub hi: f64,
    /// Values, ends included.
    pub steps: usize,
}

impl SweepAxis {
    /// Reads `KEY=LO:HI:N` (`flag` names the flag in the error).
    pub fn parse(text: &str, flag: &str) -> Result<Self, String> {
        let form = || {
            format!(
                "{flag} '{text}': accepted KEY=LO:HI:N, a serve file's key and N from {} to {} \
                 values (e.g. speed_kmh=150:230:41)",
                STEPS_RANGE.0, STEPS_RANGE.1
            )
        };
        let (key, range) = text.split_once('=').ok_or_else(form)?;
        let parts: Vec<&str> = range.split(':').collect();
        let [lo, hi, steps] = parts.as_slice() else {
            return Err(form());
        };
        let (Ok(lo), Ok(hi), Ok(steps)) = (
            lo.trim().parse::<f64>(),
            hi.trim().parse::<f64>(),
            steps.trim().parse::<usize>(),
        ) else {
            return Err(form());
        };
        if key.trim().is_empty()
            || !lo.is_finite()
            || !hi.is_finite()
            || !(STEPS_RANGE.0..=STEPS_RANGE.1).contains(&steps)
        {
            return Err(form());
        }
        Ok(Self {
            key: key.trim().to_string(),
            lo,
            hi,
            steps,
        })
    }

    /// The `i`th value (the last exactly `hi`, not `lo` plus a rounded span).
    pub fn value(&self, i: usize) -> f64 {
        if i + 1 >= self.steps {
            return self.hi;
        }
        self.lo + (self.hi - self.lo) * i as f64 / (self.steps - 1) as f64
    }
}

/// What a sweep reads off each path.
#[derive(
    Clone,
    Copy,
    Debug,
    PartialEq,
    Eq,
    Serialize,
    strum::IntoStaticStr,
    strum::EnumString,
    strum::VariantNames,
    strum::EnumIter,
)]
#[strum(serialize_all = "snake_case")]
#[serde(rename_all = "snake_case")]
pub enum SweepOutput {
    /// Bottom of the ball over the net's cord (m).
    NetClearanceM,
    /// Across the court at the first bounce (m).
    #[strum(serialize = "landing_x_m")]
    #[serde(rename = "landing_x_m")]
    LandingXM,
    /// Down the court at the first bounce (m).
    #[strum(serialize = "landing_y_m")]
    #[serde(rename = "landing_y_m")]
    LandingYM,
    /// The call's signed margin to the nearest line (mm, positive in).
    MarginMm,
    /// The call: 1 in, 0 out, −1 net.
    Call,
    /// Speed at the first bounce (km/h).
    BounceSpeedKmh,
    /// Angle of descent at the first bounce (degrees below the horizontal).
    BounceAngleDeg,
    /// Height as the ball passes the far baseline after the bounce, where the receiver
    /// stands (m).
    HeightAtReceiverM,
    /// Time to the first bounce (s).
    FlightTimeS,
}

impl SweepOutput {
    /// Its name, as `--output` takes it.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The unit written on a colour scale.
    pub fn unit(self) -> &'static str {
        match self {
            Self::NetClearanceM | Self::LandingXM | Self::LandingYM | Self::HeightAtReceiverM => {
                "m"
            }
            Self::MarginMm => "mm",
            Self::Call => "1 in, 0 out, -1 net",
            Self::BounceSpeedKmh => "km/h",
            Self::BounceAngleDeg => "deg",
            Self::FlightTimeS => "s",
        }
    }

    /// Its value for `trajectory`; `None` where it has none (no bounce, no net crossing).
    pub fn of(self, trajectory: &Trajectory) -> Option<f64> {
        let bounce = trajectory.first_bounce();
        match self {
            Self::NetClearanceM => trajectory.serve_net().and_then(|n| n.clearance_m),
            Self::LandingXM => bounce.map(|b| b.position_m.x),
            Self::LandingYM => bounce.map(|b| b.position_m.y),
            Self::MarginMm => trajectory.call.margin_mm,
            Self::Call => Some(match trajectory.call.result {
                crate::physics::CallResult::In => 1.0,
                crate::physics::CallResult::Out => 0.0,
                crate::physics::CallResult::Net => -1.0,
            }),
            Self::BounceSpeedKmh => bounce.map(|b| b.velocity_in_mps.length() * 3.6),
            Self::BounceAngleDeg => bounce.map(|b| b.incidence_deg()),
            Self::HeightAtReceiverM => height_at_y(trajectory, court::FAR_BASELINE_Y_M),
            Self::FlightTimeS => trajectory.flight_time_s(),
        }
    }
}

/// The height where the path after the first bounce crosses `y_m` (linear between samples).
fn height_at_y(trajectory: &Trajectory, y_m: f64) -> Option<f64> {
    let after = trajectory.samples.iter().filter(|s| s.phase >= 2);
    let mut previous: Option<&crate::physics::Sample> = None;
    for s in after {
        if let Some(p) = previous {
            if p.position_m.y < y_m && s.position_m.y >= y_m {
                let f = (y_m - p.position_m.y) / (s.position_m.y - p.position_m.y);
                return Some(p.position_m.z + f * (s.position_m.z - p.position_m.z));
            }
        }
        previous = Some(s);
    }
    None
}

/// A finished sweep: `values[row * x.steps + column]`, row along `y`, column along `x`.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Sweep {
    /// The serve swept around.
    pub serve: String,
    /// The first input (columns).
    pub x: SweepAxis,
    /// The second input (rows).
    pub y: SweepAxis,
    /// What each cell holds.
    pub output: SweepOutput,
    /// The cells, row-major.
    pub values: Vec<Option<f64>>,
    /// The serve's own values of the two inputs, where it sets them.
    pub own: [Option<f64>; 2],
}

/// The layer that sets `key` to `value`, as a serve file would: at the top level, or under
/// `[model]` for a model's field; `Err` naming the key when neither takes it.
pub fn layer_setting(key: &str, value: f64) -> Result<ServeLayer, ServeFileError> {
    let top = format!("{key} = {value:?}\n");
    match ServeLayer::parse(&top, "the sweep") {
        Ok(layer) => Ok(layer),
        Err(first) => ServeLayer::parse(&format!("[model]\n{key} = {value:?}\n"), "the sweep")
            .map_err(|_| first),
    }
}

/// How a sweep's cells are flown.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SweepSteps {
    /// As `spinlab simulate` flies each cell's serve (its model's own step): what the
    /// command reports.
    AsSimulated,
    /// With the service window's faster model ([`crate::analysis::window::sweep_model`]:
    /// RK4 at 10 ms with the net crossing and bounce located inside the step): the window's
    /// live panel, which must follow a drag.
    Fast,
}

/// Sweeps `x` and `y` over the serve `layers` describe (lowest first, as `resolve` takes
/// them), reading `output` off each path (to the second bounce); `threads` threads.
pub fn sweep(
    layers: &[ServeLayer],
    x: &SweepAxis,
    y: &SweepAxis,
    output: SweepOutput,
    threads: usize,
) -> Result<Sweep, SweepError> {
    sweep_with(layers, x, y, output, threads, SweepSteps::AsSimulated)
}

/// [`sweep`], its cells flown as `steps` says.
pub fn sweep_with(
    layers: &[ServeLayer],
    x: &SweepAxis,
    y: &SweepAxis,
    output: SweepOutput,
    threads: usize,
    steps: SweepSteps,
) -> Result<Sweep, SweepError> {
    let serve = resolve(layers)?;
    // Each axis value's setting once (a key or a value no file takes is refused here, before
    // anything flies); each cell is the serve's layers with its column's and row's on top.
    let settings = |axis: &SweepAxis| {
        (0..axis.steps)
            .map(|i| layer_setting(&axis.key, axis.value(i)))
            .collect::<Result<Vec<_>, _>>()
    };
    let (columns, rows) = (settings(x)?, settings(y)?);
    let cells: Vec<(usize, usize)> = (0..y.steps)
        .flat_map(|row| (0..x.steps).map(move |column| (row, column)))
        .collect();
    // Only the height past the receiver needs the path after the bounce and its steps; the
    // rest is known at the first bounce from its events alone (the same values either way).
    let after_bounce = output == SweepOutput::HeightAtReceiverM;
    let options = SimOptions {
        stop_at_bounce: if after_bounce { 2 } else { 1 },
        record_steps: after_bounce,
        ..SimOptions::default()
    };
    let values = super::parallel::parallel(&cells, threads, |part| {
        let mut out = Vec::with_capacity(part.len());
        let mut all = layers.to_vec();
        let base = all.len();
        let mut serves = Vec::with_capacity(part.len());
        for &(row, column) in part {
            all.truncate(base);
            all.push(columns[column].clone());
            all.push(rows[row].clone());
            // A cell no file takes fails the whole sweep: its error stands for the part.
            let mut serve = match resolve(&all) {
                Ok(serve) => serve,
                Err(e) => return vec![Err(SweepError::from(e))],
            };
            if steps == SweepSteps::Fast {
                serve.model = crate::analysis::window::sweep_model(&serve.model);
            }
            serves.push(serve);
        }
        // Serves of one model fly together, a few lanes' worth at a time (their paths are
        // read and dropped batch by batch); a model varied by the sweep flies each serve in
        // its own batch.
        let batches = serves
            .chunk_by(|a, b| a.model == b.model)
            .flat_map(|group| group.chunks(16 * crate::physics::LANES));
        for group in batches {
            let specs: Vec<_> = group.iter().map(|s| s.spec.clone()).collect();
            out.extend(
                simulate_batch(&specs, &group[0].model, &options)
                    .into_iter()
                    .map(|r| r.map(|t| output.of(&t)).map_err(SweepError::from)),
            );
        }
        out
    })
    .into_iter()
    .collect::<Result<Vec<_>, SweepError>>()?;
    let own_of = |key: &str| own_value(layers, key);
    Ok(Sweep {
        serve: serve.name,
        x: x.clone(),
        y: y.clone(),
        output,
        values,
        own: [own_of(&x.key), own_of(&y.key)],
    })
}

/// The value the serve's own layers give `key` (the topmost that sets it), if a number.
fn own_value(layers: &[ServeLayer], key: &str) -> Option<f64> {
    let base = crate::serve_file::presets::layer("flat").ok()?;
    std::iter::once(&base)
        .chain(layers)
        .rev()
        .find_map(|layer| {
            let table = toml::Table::try_from(layer).ok()?;
            let value = table
                .get(key)
                .or_else(|| table.get("model")?.as_table()?.get(key))?;
            value
                .as_float()
                .or_else(|| value.as_integer().map(|i| i as f64))
        })
}

/// Why a sweep could not be made.
#[derive(Debug, thiserror::Error)]
pub enum SweepError {
    /// A key or a value no serve file takes.
    #[error(transparent)]
    Serve(#[from] ServeFileError),
    /// A path that could not be flown.
    #[error(transparent)]
    Sim(#[from] SimError),
}
