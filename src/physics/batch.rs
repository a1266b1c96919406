//! Drives resumable runs: one serve alone, or several interleaved on one thread.
//!
//! An RK4 step is a chain of four dependent force evaluations, each waiting on a square root,
//! so a lone serve leaves most of a core idle. Stepping [`LANES`] serves side by side lets the
//! processor overlap their chains; each serve's arithmetic is exactly what it would be alone,
//! so results are bit-identical to [`super::simulate_with`].

use super::aero::AeroParams;
use super::error::SimError;
use super::flight::FlightRun;
use super::integrate::{rk4_lanes, State};
use super::model::{Model, Stepping};
use super::seed::SeedRun;
use super::spec::ServeSpec;
use super::trajectory::Trajectory;
use super::SimOptions;

/// How many serves a batch steps side by side.
pub const LANES: usize = 4;

/// A serve being simulated, one step at a time.
pub trait Run {
    /// The state to step from and the step length, or `None` once the run has ended.
    fn pending(&mut self) -> Result<Option<(State, f64)>, SimError>;
    /// Takes the RK4 result of the pending step.
    fn accept(&mut self, next: State) -> Result<(), SimError>;
    /// The finished trajectory (`None` if the run has not ended).
    fn into_trajectory(self) -> Option<Trajectory>;
}

enum AnyRun<'a> {
    Flight(FlightRun<'a>),
    Seed(SeedRun<'a>),
}

impl Run for AnyRun<'_> {
    fn pending(&mut self) -> Result<Option<(State, f64)>, SimError> {
        match self {
            AnyRun::Flight(r) => r.pending(),
            AnyRun::Seed(r) => r.pending(),
        }
    }
    fn accept(&mut self, next: State) -> Result<(), SimError> {
        match self {
            AnyRun::Flight(r) => r.accept(next),
            AnyRun::Seed(r) => r.accept(next),
        }
    }
    fn into_trajectory(self) -> Option<Trajectory> {
        match self {
            AnyRun::Flight(r) => r.into_trajectory(),
            AnyRun::Seed(r) => r.into_trajectory(),
        }
    }
}

fn start<'a>(spec: &ServeSpec, model: &'a Model, params: &'a AeroParams, options: &SimOptions) -> AnyRun<'a> {
    match model.stepping {
        Stepping::EventLocated => AnyRun::Flight(FlightRun::new(spec, model, params, options)),
        Stepping::Seed => AnyRun::Seed(SeedRun::new(spec, model, params, options)),
    }
}

/// Simulates one serve (inputs checked by the caller).
pub fn run_one(spec: &ServeSpec, model: &Model, options: &SimOptions) -> Result<Trajectory, SimError> {
    let params = model.aero_params();
    let mut run = start(spec, model, &params, options);
    while let Some((state, h)) = run.pending()? {
        let [next] = rk4_lanes(&params, &[state], &[h]);
        run.accept(next)?;
    }
    Ok(run.into_trajectory().expect("a run without a pending step has ended"))
}

/// Simulates every serve under one model, [`LANES`] at a time on this thread. The result for
/// each serve is identical to simulating it alone.
pub fn run_batch(specs: &[ServeSpec], model: &Model, options: &SimOptions) -> Vec<Result<Trajectory, SimError>> {
    let params = model.aero_params();
    let mut results: Vec<Option<Result<Trajectory, SimError>>> = (0..specs.len()).map(|_| None).collect();
    if let Err(e) = model.check() {
        return specs.iter().map(|_| Err(e.clone().into())).collect();
    }
    let mut next_spec = 0usize;
    let mut lanes: [Option<(usize, AnyRun)>; LANES] = std::array::from_fn(|_| None);
    loop {
        // Fill idle lanes and collect each lane's pending step.
        let mut steps: [Option<(State, f64)>; LANES] = [None; LANES];
        for (lane, step) in lanes.iter_mut().zip(steps.iter_mut()) {
            loop {
                if lane.is_none() {
                    if next_spec == specs.len() {
                        break;
                    }
                    let i = next_spec;
                    next_spec += 1;
                    if let Err(e) = specs[i].check() {
                        results[i] = Some(Err(e.into()));
                        continue;
                    }
                    *lane = Some((i, start(&specs[i], model, &params, options)));
                }
                let Some((i, run)) = lane.as_mut() else { break };
                match run.pending() {
                    Ok(Some(s)) => {
                        *step = Some(s);
                        break;
                    }
                    Ok(None) => {
                        let (i, run) = lane.take().expect("lane is occupied");
                        results[i] = Some(Ok(run.into_trajectory().expect("ended")));
                    }
                    Err(e) => {
                        results[*i] = Some(Err(e));
                        *lane = None;
                    }
                }
            }
        }
        let Some(filler) = steps.iter().flatten().next().copied() else {
            break;
        };
        let states: [State; LANES] = std::array::from_fn(|k| steps[k].unwrap_or(filler).0);
        let hs: [f64; LANES] = std::array::from_fn(|k| steps[k].unwrap_or(filler).1);
        let nexts = rk4_lanes(&params, &states, &hs);
        for k in 0..LANES {
            if steps[k].is_none() {
                continue;
            }
            if let Some((i, run)) = lanes[k].as_mut() {
                if let Err(e) = run.accept(nexts[k]) {
                    results[*i] = Some(Err(e));
                    lanes[k] = None;
                }
            }
        }
    }
    results.into_iter().map(|r| r.expect("every serve was run")).collect()
}
