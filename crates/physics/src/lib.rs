//! The ball model: flight (RK4 with drag, Magnus lift and spin decay), bounce models, court
//! geometry, events and the line call.
//!
//! Pure Rust on `glam::DVec3` (f64). This module must not depend on rendering, UI, threads or
//! any other part of the program: everything else calls it, it calls nothing back. All values
//! are SI (m, s, kg, rad, rad/s); units for people (km/h, rpm, degrees) live at the edges.
//!
//! The world frame (docs/physics.md §1): origin at the centre mark of the server's baseline on the
//! court surface, +y down the court toward the net, +z up, +x the server's right.
//!
//! # Layers
//! The modules import each other without cycles (`tests/layering.rs` checks it); each imports
//! only from the layers above it in this list:
//! 1. Values: `accepted` (every accepted range), `units`, `vector`, `simd` (the lanes of a
//!    vector register, on the widest vector unit), `error`, `court` (geometry), `ball`, `aero`
//!    (coefficients), `options` ([`SimOptions`]).
//! 2. Inputs and laws: `air`, `spec` (a serve's launch), `surface`, `forces` (the force law).
//! 3. Contact and integration: `bounce` (Cross's model, [`Bounce`]), `seed_bounce`,
//!    `integrate` (RK4, events located inside a step).
//! 4. Results and the model: `call`, `trajectory`, `model` (a complete [`Model`], and the
//!    bounce it runs).
//! 5. Runs: `builder` (records a trajectory), `run` (a serve as a resumable run).
//! 6. Steppings, each one resumable run and one statement of its ordinary-step rule: `flight`
//!    (validated, event-located) and `seed` (the seed program's loop).
//! 7. Lanes: `lanes` (which lane steps which run), `lane_records`, `lane_driver` (the one
//!    batch driver), and each stepping's ledger for it, `flight_batch` and `seed_batch`.
//! 8. `batch` (the only module that knows both steppings), this façade, and `cpr`, which
//!    uses the façade.
//!
//! A new model parameter goes into `model` or `surface` (layer 2–4) and the law that uses it;
//! a new stepping is a resumable run (`run::Run`) and a ledger.

pub mod accepted;
pub mod aero;
pub mod air;
pub mod ball;
mod batch;
pub mod bounce;
mod builder;
pub mod call;
pub mod court;
pub mod cpr;
pub mod error;
mod flight;
mod flight_batch;
pub mod forces;
pub mod integrate;
mod lane_driver;
mod lane_records;
mod lanes;
pub mod model;
mod options;
mod run;
mod seed;
mod seed_batch;
mod seed_bounce;
pub mod simd;
pub mod spec;
pub mod surface;
pub mod trajectory;
pub mod units;
pub mod vector;

pub use ball::Ball;
pub use call::{BoxSide, Call, CallLine, CallResult, Footprint, Miss};
pub use error::{InputError, SimError};
pub use model::{Model, Stepping};
pub use options::SimOptions;
pub use spec::{Launch, LaunchAngles, ServeSpec};
pub use surface::Surface;
pub use trajectory::{
    Bounce, BounceRegime, End, EndReason, NetCrossing, NetOutcome, Sample, Trajectory,
};

/// Simulates a serve to the second bounce (or a net hit, or the 10 s cap) under `model`.
///
/// Deterministic: the same inputs give bit-identical results. Returns an error for inputs the
/// model cannot run (a non-finite value, a ball starting below the court) or for the seed
/// model's own failure (a NaN root in its bounce).
pub fn simulate(spec: &ServeSpec, model: &Model) -> Result<Trajectory, SimError> {
    simulate_with(spec, model, &SimOptions::default())
}

/// [`simulate`] with explicit [`SimOptions`].
pub fn simulate_with(
    spec: &ServeSpec,
    model: &Model,
    options: &SimOptions,
) -> Result<Trajectory, SimError> {
    spec.check()?;
    model.check()?;
    batch::run_one(spec, model, options)
}

/// Simulates every serve in `specs` under `model`, several at a time on this thread (see
/// [`LANES`]). Each result is identical to [`simulate_with`] on that serve alone.
pub fn simulate_batch(
    specs: &[ServeSpec],
    model: &Model,
    options: &SimOptions,
) -> Vec<Result<Trajectory, SimError>> {
    batch::run_batch(specs, model, options, simd::VectorUnit::detect())
}

/// [`simulate_batch`] on a vector unit of the caller's choice ([`simd::VectorUnit::all`]):
/// how the tests check that every unit of this processor gives the same bits.
pub fn simulate_batch_on(
    unit: simd::VectorUnit,
    specs: &[ServeSpec],
    model: &Model,
    options: &SimOptions,
) -> Vec<Result<Trajectory, SimError>> {
    batch::run_batch(specs, model, options, unit)
}

pub use lanes::LANES;
pub use simd::{vector_path, VectorPath};
