//! Runs a stepping's serves: one alone, or a batch side by side ([`super::lanes`]). The only
//! module that knows both steppings; everything below it knows one or none.

use super::aero::AeroParams;
use super::error::SimError;
use super::flight::FlightRun;
use super::integrate::rk4_lanes;
use super::model::{Model, Stepping};
use super::options::SimOptions;
use super::run::{Next, Run, Start};
use super::seed::SeedRun;
use super::simd::VectorUnit;
use super::spec::ServeSpec;
use super::trajectory::Trajectory;

/// Simulates one serve (inputs checked by the caller).
pub fn run_one(
    spec: &ServeSpec,
    model: &Model,
    options: &SimOptions,
) -> Result<Trajectory, SimError> {
    let params = model.aero_params();
    match model.stepping {
        Stepping::EventLocated => {
            drive_one(FlightRun::start(spec, model, &params, options), &params)
        }
        Stepping::Seed => drive_one(SeedRun::start(spec, model, &params, options), &params),
    }
}

fn drive_one<R: Run>(mut run: R, params: &AeroParams) -> Result<Trajectory, SimError> {
    let mut pending = run.pending()?;
    while let Some((state, h)) = pending {
        let [next] = rk4_lanes(params, &[state], &[h]);
        pending = match run.advance(next)? {
            Next::Step(h) => Some((next, h)),
            Next::Jump(state, h) => Some((state, h)),
            Next::Done => None,
        };
    }
    Ok(run
        .into_trajectory()
        .expect("a run without a pending step has ended"))
}

/// Simulates every serve under one model, [`LANES`] at a time on this thread, on vector unit
/// `unit`. The result for each serve is identical to simulating it alone.
pub fn run_batch(
    specs: &[ServeSpec],
    model: &Model,
    options: &SimOptions,
    unit: VectorUnit,
) -> Vec<Result<Trajectory, SimError>> {
    if let Err(e) = model.check() {
        return specs.iter().map(|_| Err(e.clone().into())).collect();
    }
    let params = model.aero_params();
    match model.stepping {
        Stepping::EventLocated => super::flight_batch::drive(specs, model, &params, options, unit),
        Stepping::Seed => super::seed_batch::drive(specs, model, &params, options, unit),
    }
}
