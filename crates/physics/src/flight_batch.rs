//! The validated stepping's ledger for the batch driver (`lane_driver`): what each lane's
//! [`FlightRun`] lends its ordinary steps (a [`FlightLent`]: the clock, the net flag, the
//! record), field by field across the lanes, and the step of every lane, the RK4 step and
//! [`ordinary_step`] run in the same vector-unit function. Like all of `physics`, it depends
//! on no rendering, UI or thread code.

use super::aero::AeroParams;
use super::error::SimError;
use super::flight::{ordinary_step, FlightLent, FlightRun, Limits, Reach};
use super::integrate::{rk4_soa_on, LaneStates};
use super::lane_driver::{self, Ledger};
use super::lane_records::{LaneRecords, OrdinarySteps};
use super::lanes::{Loans, LANES};
use super::model::Model;
use super::options::SimOptions;
use super::simd::{on_vector_unit, Simd, VectorUnit, VectorWork};
use super::spec::ServeSpec;
use super::trajectory::Trajectory;

/// Simulates every serve under the event-located `model`, [`LANES`] at a time on this
/// thread, on vector unit `unit`.
pub(super) fn drive(
    specs: &[ServeSpec],
    model: &Model,
    params: &AeroParams,
    options: &SimOptions,
    unit: VectorUnit,
) -> Vec<Result<Trajectory, SimError>> {
    let ledger = FlightLedger {
        params,
        unit,
        limits: Limits::of(model, options),
        records: LaneRecords::EMPTY,
        t_s: [0.0; LANES],
        n: [0.0; LANES],
        net_pending: [false; LANES],
        before: LaneStates::ZERO,
    };
    lane_driver::drive::<FlightRun, _>(specs, model, params, options, ledger)
}

/// Every lane's loan, field by field, so that the ordinary-step rule and what such a step
/// changes run for all lanes at once.
struct FlightLedger<'a> {
    params: &'a AeroParams,
    /// The vector unit the steps run on.
    unit: VectorUnit,
    limits: Limits,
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

impl FlightLedger<'_> {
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

    /// Which lanes' steps from `self.before` to `after` were ordinary ([`ordinary_step`]),
    /// and the times they ended (into `step`); takes those steps into the clocks, the peaks
    /// and the next step lengths `hs` (their samples are the caller's to push). Lanes without
    /// a loan never are.
    #[inline(always)]
    #[allow(clippy::needless_range_loop)] // Lane k indexes the states, steps and lengths alike.
    fn ordinary_steps(
        &mut self,
        after: &LaneStates<LANES>,
        hs: &mut [f64; LANES],
        step: &mut OrdinarySteps,
    ) {
        let limits = self.limits;
        for k in 0..LANES {
            let before = &self.before;
            let n = self.n[k] + 1.0;
            let t_next = n * limits.dt_s;
            let yes = self.records.lent[k]
                & ordinary_step(
                    Reach {
                        y_m: before.p.y[k],
                        z_m: before.p.z[k],
                        vz_mps: before.v.z[k],
                    },
                    Reach {
                        y_m: after.p.y[k],
                        z_m: after.p.z[k],
                        vz_mps: after.v.z[k],
                    },
                    self.net_pending[k],
                    t_next,
                    &limits,
                );
            // What the lane's run would do, as selects and whole-array stores (they
            // vectorize): the clock moves to the step's end, and the next step ends on the
            // grid point after it.
            step.ordinary[k] = yes;
            step.t_s[k] = t_next;
            self.n[k] = if yes { n } else { self.n[k] };
            self.t_s[k] = if yes { t_next } else { self.t_s[k] };
            hs[k] = if yes {
                (n + 1.0) * limits.dt_s - t_next
            } else {
                hs[k]
            };
        }
        self.records.note_heights(&step.ordinary, &after.p.z);
    }
}

impl<'a> Ledger<FlightRun<'a>> for FlightLedger<'_> {
    fn idle_step_s(&self) -> f64 {
        0.0
    }

    #[inline(always)]
    fn step_lanes(
        &mut self,
        states: &mut LaneStates<LANES>,
        hs: &mut [f64; LANES],
        _runs_changed: bool,
        step: &mut OrdinarySteps,
    ) {
        self.before = *states;
        on_vector_unit(
            self.unit,
            FlightStep {
                ledger: self,
                states,
                hs,
                step,
            },
        );
    }

    fn records(&mut self) -> &mut LaneRecords {
        &mut self.records
    }
}

/// A step of every lane on the vector unit: the RK4 step, then which lanes' were ordinary.
struct FlightStep<'l, 'a> {
    ledger: &'l mut FlightLedger<'a>,
    states: &'l mut LaneStates<LANES>,
    hs: &'l mut [f64; LANES],
    step: &'l mut OrdinarySteps,
}

impl VectorWork for FlightStep<'_, '_> {
    type Output = ();
    #[inline(always)]
    fn run<S: Simd>(self, simd: S) {
        let Self {
            ledger,
            states,
            hs,
            step,
        } = self;
        rk4_soa_on(simd, ledger.params, states, hs);
        ledger.ordinary_steps(states, hs, step);
    }
}

impl<'a> Loans<FlightRun<'a>> for FlightLedger<'_> {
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
