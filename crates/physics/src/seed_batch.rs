//! The seed stepping's ledger for the batch driver (`lane_driver`): what each lane's
//! [`SeedRun`] lends its ordinary steps (a [`Lent`]: step count, phase, the net flag, the
//! record), field by field across the lanes, and the step of every lane: the seed's RK4 step
//! with the spin terms that stay fixed between bounces computed once ([`SeedSpin`]), and
//! [`ordinary_step`], in the same vector-unit function. A seed serve flies about 2,200
//! steps, almost all ordinary. Like all of `physics`, it depends on no rendering, UI or
//! thread code.

use super::aero::AeroParams;
use super::error::SimError;
use super::forces::SeedSpin;
use super::integrate::{rk4_seed_on, LaneStates, StageFractions};
use super::lane_driver::{self, Ledger};
use super::lane_records::{LaneRecords, OrdinarySteps};
use super::lanes::{Loans, LANES};
use super::model::Model;
use super::options::SimOptions;
use super::seed::{ordinary_step, Lent, SeedRun};
use super::simd::{on_vector_unit, Simd, VectorUnit, VectorWork};
use super::spec::ServeSpec;
use super::trajectory::Trajectory;

/// Simulates every serve under the seed `model`, [`LANES`] at a time on this thread, on vector
/// unit `unit`.
pub(super) fn drive(
    specs: &[ServeSpec],
    model: &Model,
    params: &AeroParams,
    options: &SimOptions,
    unit: VectorUnit,
) -> Vec<Result<Trajectory, SimError>> {
    // Every seed step is dt long, idle lanes' too (an idle lane with h = 0 would send the
    // lanes of its register down the general path, see `rk4_seed_wide`), so the stage fractions
    // are the same for good.
    let hs = [model.dt_s; LANES];
    let ledger = SeedLedger {
        params,
        unit,
        dt_s: model.dt_s,
        time_cap_s: options.time_cap_s,
        fractions: StageFractions::of(&hs),
        spin: SeedSpin::of(params, &LaneStates::<LANES>::ZERO.w),
        records: LaneRecords::EMPTY,
        n: [0.0; LANES],
        states_in_phase: [0.0; LANES],
        before_y_m: [0.0; LANES],
        net_pending: [false; LANES],
    };
    lane_driver::drive::<SeedRun, _>(specs, model, params, options, ledger)
}

/// Every lane's loan, field by field, so that the test for an ordinary step and what such a
/// step changes (see [`Lent`]) run for all lanes at once.
struct SeedLedger<'a> {
    params: &'a AeroParams,
    /// The vector unit the steps run on.
    unit: VectorUnit,
    dt_s: f64,
    time_cap_s: f64,
    /// The RK4 stage fractions of the seed's step.
    fractions: StageFractions<LANES>,
    /// The lanes' spin terms, recomputed only after a lane's spin may have changed (a new
    /// run, a bounce, any step that was not ordinary).
    spin: SeedSpin<LANES>,
    /// The records, phases and peaks.
    records: LaneRecords,
    /// Steps taken.
    n: [f64; LANES],
    /// States recorded in this phase (whole numbers).
    states_in_phase: [f64; LANES],
    /// Where the pending step begins (m).
    before_y_m: [f64; LANES],
    /// No net-plane crossing recorded yet.
    net_pending: [bool; LANES],
}

impl SeedLedger<'_> {
    /// Holds `lent` for lane `k`.
    fn lend(&mut self, k: usize, lent: Lent) {
        self.n[k] = lent.n;
        self.states_in_phase[k] = lent.states_in_phase as f64;
        self.before_y_m[k] = lent.before_y_m;
        self.net_pending[k] = lent.net_pending;
        self.records.lend(k, lent.phase, lent.record);
    }

    /// Returns lane `k`'s loan, with its ordinary steps in it (`None` if it holds none).
    fn take(&mut self, k: usize) -> Option<Lent> {
        let record = self.records.take(k)?;
        Some(Lent {
            n: self.n[k],
            states_in_phase: self.states_in_phase[k] as usize,
            before_y_m: self.before_y_m[k],
            phase: self.records.phase[k],
            net_pending: self.net_pending[k],
            record,
        })
    }

    /// Which lanes' steps, just taken into `states`, were ordinary ([`ordinary_step`]), and
    /// their times, into `step`; takes those steps into the counts, the peaks and where the
    /// next step begins (their samples are the caller's to push). Lanes without a loan never
    /// are.
    #[inline(always)]
    fn ordinary_steps(&mut self, states: &LaneStates<LANES>, step: &mut OrdinarySteps) {
        let (dt_s, time_cap_s) = (self.dt_s, self.time_cap_s);
        let (y_m, z_m) = (&states.p.y, &states.p.z);
        for k in 0..LANES {
            let (y, z) = (y_m[k], z_m[k]);
            let n = self.n[k] + 1.0;
            let states_in_phase = self.states_in_phase[k] + 1.0;
            let t = n * dt_s;
            let yes = self.records.lent[k]
                & ordinary_step(
                    t,
                    time_cap_s,
                    y,
                    z,
                    states_in_phase,
                    self.net_pending[k],
                    self.before_y_m[k],
                );
            // What the lane's run would do for the step, as selects and whole-array stores,
            // which vectorize.
            step.ordinary[k] = yes;
            step.t_s[k] = t;
            self.n[k] = if yes { n } else { self.n[k] };
            self.states_in_phase[k] = if yes {
                states_in_phase
            } else {
                self.states_in_phase[k]
            };
            self.before_y_m[k] = if yes { y } else { self.before_y_m[k] };
        }
        // An ordinary step is above the court: its height is finite.
        self.records.note_heights(&step.ordinary, z_m);
    }
}

impl<'a> Ledger<SeedRun<'a>> for SeedLedger<'_> {
    fn idle_step_s(&self) -> f64 {
        self.dt_s
    }

    /// The seed's RK4 step (see [`rk4_seed_on`]) and [`Self::ordinary_steps`].
    #[inline(always)]
    fn step_lanes(
        &mut self,
        states: &mut LaneStates<LANES>,
        hs: &mut [f64; LANES],
        runs_changed: bool,
        step: &mut OrdinarySteps,
    ) {
        debug_assert!(
            hs.iter().all(|h| h.to_bits() == self.dt_s.to_bits()),
            "a seed run steps dt"
        );
        if runs_changed {
            self.spin = SeedSpin::of(self.params, &states.w);
        }
        on_vector_unit(
            self.unit,
            SeedStep {
                ledger: self,
                states,
                step,
            },
        );
    }

    fn records(&mut self) -> &mut LaneRecords {
        &mut self.records
    }
}

/// A step of every lane on the vector unit: the RK4 step, then which lanes' were ordinary.
struct SeedStep<'l, 'a> {
    ledger: &'l mut SeedLedger<'a>,
    states: &'l mut LaneStates<LANES>,
    step: &'l mut OrdinarySteps,
}

impl VectorWork for SeedStep<'_, '_> {
    type Output = ();
    #[inline(always)]
    fn run<S: Simd>(self, simd: S) {
        let Self {
            ledger,
            states,
            step,
        } = self;
        let hs = [ledger.dt_s; LANES];
        rk4_seed_on(
            simd,
            ledger.params,
            states,
            &hs,
            &ledger.fractions,
            &ledger.spin,
        );
        ledger.ordinary_steps(states, step);
    }
}

impl<'a> Loans<SeedRun<'a>> for SeedLedger<'_> {
    fn lend_from(&mut self, k: usize, run: &mut SeedRun<'a>) {
        if let Some(lent) = run.lend() {
            self.lend(k, lent);
        }
    }

    fn give_back(&mut self, k: usize, run: &mut SeedRun<'a>) {
        if let Some(lent) = self.take(k) {
            run.take_back(lent);
        }
    }
}
