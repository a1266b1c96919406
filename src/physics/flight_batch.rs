//! The validated model's batch driver: [`LANES`] event-located runs stepped side by side,
//! with the bookkeeping of their ordinary steps done on per-lane arrays.
//!
//! Almost every step of a serve is ordinary: no net plane, ground contact or apex inside it,
//! and the time cap still ahead. For those, [`FlightRun::accept`] only moves the clock and
//! records the state; here each lane holds what that touches (a [`FlightLent`]) field by
//! field (a [`Ledger`]), the test and the clock run as whole-array arithmetic in the same
//! vector-unit function as the RK4 step, and only the rare other steps go back to the run,
//! with the state the step started from. Each serve's arithmetic and records are exactly
//! those of [`FlightRun`] alone. Like all of `physics`, it depends on no rendering, UI or
//! thread code.

use super::aero::AeroParams;
use super::batch::{on_widest_vectors, results, start_runs, LaneRuns, Loans, LANES};
use super::court::NET_Y_M;
use super::error::SimError;
use super::flight::{FlightLent, FlightRun};
use super::integrate::{rk4_soa_in_place, LaneStates};
use super::lane_records::{LaneRecords, OrdinarySteps};
use super::model::Model;
use super::sample_rows;
use super::spec::ServeSpec;
use super::trajectory::Trajectory;
use super::SimOptions;

/// Simulates every serve under the event-located `model`, [`LANES`] at a time on this
/// thread.
pub(super) fn drive(
    specs: &[ServeSpec],
    model: &Model,
    params: &AeroParams,
    options: &SimOptions,
) -> Vec<Result<Trajectory, SimError>> {
    let (mut runs, mut failures) = start_runs::<FlightRun>(specs, model, params, options);
    let limits = Limits {
        dt_s: model.dt_s,
        time_cap_s: options.time_cap_s,
        radius_m: model.ball.radius_m,
    };
    // The ledger holds what each lane's run lent it.
    let mut lanes = LaneRuns::NEW;
    let mut ledger = Ledger::EMPTY;
    let mut states = LaneStates::<LANES>::ZERO;
    let mut hs = [0.0; LANES];
    let mut step = OrdinarySteps::NONE;
    let wide = sample_rows::available();
    loop {
        lanes.fill(&mut runs, &mut failures, &mut ledger, &mut states, &mut hs);
        if !lanes.busy() {
            break;
        }
        // Idle lanes step whatever state they last held; their results are dropped.
        step_lanes(
            params,
            &mut states,
            &mut hs,
            &mut ledger,
            &limits,
            &mut step,
        );
        ledger.records.push_ordinary(&step, &states, wide);
        for k in 0..LANES {
            if !step.ordinary[k] {
                lanes.through_run(
                    k,
                    &mut runs,
                    &mut failures,
                    &mut ledger,
                    &mut states,
                    &mut hs,
                );
            }
        }
    }
    results(runs, failures)
}

/// What every lane's ordinary-step test reads of the model and options.
struct Limits {
    dt_s: f64,
    time_cap_s: f64,
    radius_m: f64,
}

/// One RK4 step of every lane, and which lanes took an ordinary step and when
/// ([`Ledger::ordinary_steps`], into `step`, which also sets those lanes' next step lengths),
/// in the widest vector registers the processor has.
#[inline(always)]
fn step_lanes(
    params: &AeroParams,
    states: &mut LaneStates<LANES>,
    hs: &mut [f64; LANES],
    ledger: &mut Ledger,
    limits: &Limits,
    step: &mut OrdinarySteps,
) {
    ledger.before = *states;
    on_widest_vectors(
        #[inline(always)]
        || {
            rk4_soa_in_place(params, states, hs);
            ledger.ordinary_steps(states, hs, limits, step);
        },
    );
}

/// Every lane's loan, field by field, so that the test for an ordinary step and what such a
/// step changes run for all lanes at once; the samples go in by groups of lanes
/// ([`LaneRecords::push_ordinary`]).
struct Ledger {
    /// The records, phases and peaks.
    records: LaneRecords,
    /// Time of the pending step's start (s).
    t_s: [f64; LANES],
    /// Steps on the grid so far (whole numbers).
    n: [f64; LANES],
    /// No net-plane crossing recorded yet.
    net_pending: [bool; LANES],
    /// The states the lanes' last steps began from (what a run takes back with its loan).
    before: LaneStates<LANES>,
}

impl Ledger {
    const EMPTY: Self = Self {
        records: LaneRecords::EMPTY,
        t_s: [0.0; LANES],
        n: [0.0; LANES],
        net_pending: [false; LANES],
        before: LaneStates::ZERO,
    };

    /// Holds `lent` for lane `k`.
    fn lend(&mut self, k: usize, lent: FlightLent) {
        self.t_s[k] = lent.t_s;
        self.n[k] = lent.n;
        self.net_pending[k] = lent.net_pending;
        self.records.lend(k, lent.phase, lent.record);
    }

    /// Returns lane `k`'s loan, with its ordinary steps in it (`None` if it holds none).
    fn take(&mut self, k: usize) -> Option<FlightLent> {
        let record = self.records.take(k)?;
        Some(FlightLent {
            t_s: self.t_s[k],
            n: self.n[k],
            phase: self.records.phase[k],
            net_pending: self.net_pending[k],
            record,
        })
    }

    /// Which lanes' steps from `self.before` to `after` were ordinary, and the times they ended
    /// (into `step`); takes those steps into the clocks, the peaks and the next step lengths
    /// `hs` (their samples are the caller's to push). Lanes without a loan never are.
    ///
    /// The test is [`FlightRun::accept`]'s and [`Run::pending`]'s, without short-circuits:
    /// no first crossing of the net plane, no ground contact (the centre going below one
    /// radius), no apex (vertical velocity turning from up to not up), a finite height, and
    /// the next step still before the time cap.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // Lane k indexes the states, steps and lengths alike.
    fn ordinary_steps(
        &mut self,
        after: &LaneStates<LANES>,
        hs: &mut [f64; LANES],
        limits: &Limits,
        step: &mut OrdinarySteps,
    ) {
        let Limits {
            dt_s,
            time_cap_s,
            radius_m,
        } = *limits;
        for k in 0..LANES {
            let before = &self.before;
            let (y0, z0, vz0) = (before.p.y[k], before.p.z[k], before.v.z[k]);
            let (y, z, vz) = (after.p.y[k], after.p.z[k], after.v.z[k]);
            let n = self.n[k] + 1.0;
            let t_next = n * dt_s;
            let net = self.net_pending[k] & (y0 < NET_Y_M) & (y >= NET_Y_M);
            let ground = (z < radius_m) & (z0 >= radius_m);
            let apex = (vz0 > 0.0) & (vz <= 0.0);
            let yes = self.records.lent[k]
                & !net
                & !ground
                & !apex
                & (z.abs() < f64::INFINITY)
                & (t_next < time_cap_s);
            // What the lane's run would do, as selects and whole-array stores (they
            // vectorize): the clock moves to the step's end, and the next step ends on the
            // grid point after it.
            step.ordinary[k] = yes;
            step.t_s[k] = t_next;
            self.n[k] = if yes { n } else { self.n[k] };
            self.t_s[k] = if yes { t_next } else { self.t_s[k] };
            hs[k] = if yes {
                (n + 1.0) * dt_s - t_next
            } else {
                hs[k]
            };
        }
        self.records.note_heights(&step.ordinary, &after.p.z);
    }
}

impl<'a> Loans<FlightRun<'a>> for Ledger {
    fn lend_from(&mut self, k: usize, run: &mut FlightRun<'a>) {
        if let Some(lent) = run.lend() {
            self.lend(k, lent);
        }
    }

    /// With the state the lane's step began from, which the lane held.
    fn give_back(&mut self, k: usize, run: &mut FlightRun<'a>) {
        if let Some(lent) = self.take(k) {
            run.take_back(lent, self.before.get(k));
        }
    }
}
