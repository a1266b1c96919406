//! Several serves stepped side by side on one thread, [`LANES`] at a time.
//!
//! An RK4 step is a chain of four dependent force evaluations, each waiting on a square root,
//! so a lone serve leaves most of a core idle. Stepping [`LANES`] serves side by side lets the
//! processor overlap their chains; each serve's arithmetic is exactly what it would be alone,
//! so results are bit-identical to [`super::simulate_with`]. What both steppings' batch
//! drivers (`flight_batch`, `seed_batch`) share lives here: which lane steps which run, the
//! loans of what ordinary steps touch.

use super::aero::AeroParams;
use super::error::SimError;
use super::integrate::{LaneStates, State};
use super::model::Model;
use super::options::SimOptions;
use super::run::{Next, Run, Start};
use super::spec::ServeSpec;
use super::trajectory::Trajectory;

/// How many serves a batch steps side by side.
pub const LANES: usize = 16;

/// Which run each lane of a batch steps, and which runs are still to start.
pub(super) struct LaneRuns {
    /// Lane k steps run `lane[k]` (an index into the batch's runs), or is idle.
    pub lane: [Option<usize>; LANES],
    next_run: usize,
    steps: usize,
    /// A lane has come free since the last [`Self::fill`] that found every lane open (only
    /// then can a later fill give one a run).
    freed: bool,
}

impl LaneRuns {
    /// Every lane idle, no run started.
    pub const NEW: Self = Self {
        lane: [None; LANES],
        next_run: 0,
        steps: 0,
        freed: false,
    };

    /// Before a step: gives every idle lane that is open ([`first_wave_lanes`]) the next run
    /// with a step to take, that step's state and length, and the run's loan. Returns whether
    /// any lane started a run.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // Lane k indexes the lanes, states and steps alike.
    pub fn fill<R: Run, L: Loans<R>>(
        &mut self,
        runs: &mut [R],
        failures: &mut [Option<SimError>],
        loans: &mut L,
        states: &mut LaneStates<LANES>,
        hs: &mut [f64; LANES],
    ) -> bool {
        let open = first_wave_lanes(self.steps);
        self.steps = self.steps.saturating_add(1);
        // Past the step that opened the last lane, with none freed since the last fill, every
        // lane either steps a run or found no run left to take: nothing to give.
        if self.steps > LANES && !std::mem::take(&mut self.freed) {
            return false;
        }
        let mut started = false;
        for k in 0..open {
            if self.lane[k].is_none() {
                if let Some((i, state, h)) = next_pending(runs, failures, &mut self.next_run) {
                    self.lane[k] = Some(i);
                    states.set(k, &state);
                    hs[k] = h;
                    loans.lend_from(k, &mut runs[i]);
                    started = true;
                }
            }
        }
        started
    }

    /// Whether any lane steps a run (`false`: the batch is done).
    #[inline(always)]
    pub fn busy(&self) -> bool {
        self.lane.iter().any(Option::is_some)
    }

    /// Lane `k`'s step that was not ordinary (a bounce, the net, the end, …): the loan goes
    /// back to the run, which takes the step in full; the lane then steps on, with a new loan,
    /// or is free. Does nothing for an idle lane.
    pub fn through_run<R: Run, L: Loans<R>>(
        &mut self,
        k: usize,
        runs: &mut [R],
        failures: &mut [Option<SimError>],
        loans: &mut L,
        states: &mut LaneStates<LANES>,
        hs: &mut [f64; LANES],
    ) {
        let Some(i) = self.lane[k] else { return };
        loans.give_back(k, &mut runs[i]);
        let said = runs[i].advance(states.get(k));
        if lane_goes_on(said, k, states, hs, &mut failures[i]) {
            loans.lend_from(k, &mut runs[i]);
        } else {
            self.lane[k] = None;
            self.freed = true;
        }
    }
}

/// Where a batch driver keeps what its lanes' runs lend them for their ordinary steps.
pub(super) trait Loans<R> {
    /// Lane `k` takes what `run` lends (nothing once the run has ended).
    fn lend_from(&mut self, k: usize, run: &mut R);
    /// Lane `k`'s loan, with its ordinary steps in it, goes back to `run` (nothing if the lane
    /// holds none).
    fn give_back(&mut self, k: usize, run: &mut R);
}

/// How many lanes may take a run before the batch's step `steps` (from 0): one more each
/// step until all [`LANES`] are open. The allocator aligns the lanes' sample buffers alike, so
/// lanes that start together write their samples at the same offsets at once, which fall in
/// the same cache sets and evict each other; starting lane k k steps late puts their write
/// positions a sample (88 bytes) apart, and later runs inherit that spread.
#[inline(always)]
fn first_wave_lanes(steps: usize) -> usize {
    steps.saturating_add(1).min(LANES)
}

/// The next run from `*next_run` on that has a step to take, with that step's state and
/// length: what an idle lane takes on. A run that fails to start gets its failure and is
/// passed over.
fn next_pending<R: Run>(
    runs: &mut [R],
    failures: &mut [Option<SimError>],
    next_run: &mut usize,
) -> Option<(usize, State, f64)> {
    while *next_run < runs.len() {
        let i = *next_run;
        *next_run += 1;
        if failures[i].is_some() {
            continue;
        }
        match runs[i].pending() {
            Ok(Some((state, h))) => return Some((i, state, h)),
            Ok(None) => {}
            Err(e) => failures[i] = Some(e),
        }
    }
    None
}

/// Applies what a run said after lane `k`'s step: the lane steps on from its state or from
/// a new one (`true`), or it is free again (`false`: the run ended, or failed, its failure
/// in `failure`).
#[inline(always)]
fn lane_goes_on(
    next: Result<Next, SimError>,
    k: usize,
    states: &mut LaneStates<LANES>,
    hs: &mut [f64; LANES],
    failure: &mut Option<SimError>,
) -> bool {
    match next {
        Ok(Next::Step(h)) => hs[k] = h,
        Ok(Next::Jump(state, h)) => {
            states.set(k, &state);
            hs[k] = h;
        }
        Ok(Next::Done) => return false,
        Err(e) => {
            *failure = Some(e);
            return false;
        }
    }
    true
}

/// Every serve's run, and the input error of each serve that cannot start (its run is never
/// stepped).
pub(super) fn start_runs<'a, R: Start<'a>>(
    specs: &[ServeSpec],
    model: &'a Model,
    params: &'a AeroParams,
    options: &SimOptions,
) -> (Vec<R>, Vec<Option<SimError>>) {
    let failures = specs
        .iter()
        .map(|s| s.check().err().map(SimError::from))
        .collect();
    let runs = specs
        .iter()
        .map(|s| R::start(s, model, params, options))
        .collect();
    (runs, failures)
}

/// Each serve's trajectory or failure, once every run without a failure has ended.
pub(super) fn results<R: Run>(
    runs: Vec<R>,
    failures: Vec<Option<SimError>>,
) -> Vec<Result<Trajectory, SimError>> {
    runs.into_iter()
        .zip(failures)
        .map(|(run, failure)| match failure {
            Some(e) => Err(e),
            None => Ok(run
                .into_trajectory()
                .expect("every run without a failure has ended")),
        })
        .collect()
}
