//! The seed model's batch driver: [`LANES`] seed runs stepped side by side, with the
//! bookkeeping of their ordinary steps done on per-lane arrays.
//!
//! A seed serve flies about 2,200 steps, and almost every one is ordinary: still in the
//! air, not at the net, nothing to locate. The general driver asks each lane's run what to do
//! after every step, reading that run's fields from wherever it lives; here each lane holds
//! what an ordinary step reads and writes (step count, phase, the samples and peaks: a
//! [`Lent`]), kept field by field across the lanes (a [`Ledger`]) so that the test for an
//! ordinary step and its counts and peaks run as whole-array arithmetic, in the same
//! vector-unit function as the RK4 step; the samples are written eight lanes at a time
//! ([`LaneRecords::push_ordinary`]), and only the rare other steps (a bounce, the net, the
//! end) go back to the run. Each serve's arithmetic and records are exactly those of
//! [`SeedRun`] alone. Like all of `physics`, it depends on no
//! rendering, UI or thread code.

use super::aero::AeroParams;
use super::batch::{on_widest_vectors, results, start_runs, LaneRuns, Loans, LANES};
use super::error::SimError;
use super::forces::SeedSpin;
use super::integrate::{
    rk4_general_soa, rk4_seed_soa_with, seed_shortcut_applies, LaneStates, StageFractions,
};
use super::lane_records::{LaneRecords, OrdinarySteps};
use super::model::Model;
use super::sample_rows;
use super::seed::{ordinary_step, Lent, SeedRun};
use super::spec::ServeSpec;
use super::trajectory::Trajectory;
use super::SimOptions;

/// Simulates every serve under the seed `model`, [`LANES`] at a time on this thread.
pub(super) fn drive(
    specs: &[ServeSpec],
    model: &Model,
    params: &AeroParams,
    options: &SimOptions,
) -> Vec<Result<Trajectory, SimError>> {
    let (mut runs, mut failures) = start_runs::<SeedRun>(specs, model, params, options);
    let (dt_s, time_cap_s) = (model.dt_s, options.time_cap_s);
    // The ledger holds what each lane's run lent it.
    let mut lanes = LaneRuns::NEW;
    let mut ledger = Ledger::EMPTY;
    let mut states = LaneStates::<LANES>::ZERO;
    // A lane that never gets a run still steps, with the seed's step (an idle lane with h = 0
    // would send the whole batch down the general path, see `rk4_seed_soa_with`).
    let mut hs = [dt_s; LANES];
    // Every seed step is dt long, so the stage fractions are the same for good; the spins'
    // terms are recomputed only after a lane's spin may have changed (a new run, a bounce,
    // any step that was not ordinary).
    let fractions = StageFractions::of(&hs);
    let mut spin = SeedSpin::of(params, &states.w);
    let mut spins_changed = true;
    let mut step = OrdinarySteps::NONE;
    let wide = sample_rows::available();
    loop {
        spins_changed |= lanes.fill(&mut runs, &mut failures, &mut ledger, &mut states, &mut hs);
        if !lanes.busy() {
            break;
        }
        debug_assert!(
            hs.iter().all(|h| h.to_bits() == dt_s.to_bits()),
            "a seed run steps dt"
        );
        if spins_changed {
            spin = SeedSpin::of(params, &states.w);
            spins_changed = false;
        }
        // Idle lanes step whatever state they last held; their results are dropped.
        step_lanes(
            params,
            &mut states,
            &hs,
            &fractions,
            &spin,
            &mut ledger,
            [dt_s, time_cap_s],
            &mut step,
        );
        ledger.records.push_ordinary(&step, &states, wide);
        for k in 0..LANES {
            if !step.ordinary[k] && lanes.lane[k].is_some() {
                spins_changed = true;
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

/// One RK4 step of every lane (see [`rk4_seed_soa_with`]), and which lanes took an ordinary
/// step and when ([`Ledger::ordinary_steps`], into `step`), in the widest vector registers the
/// processor has.
#[inline(always)]
#[allow(clippy::too_many_arguments)]
fn step_lanes(
    params: &AeroParams,
    states: &mut LaneStates<LANES>,
    hs: &[f64; LANES],
    fractions: &StageFractions<LANES>,
    spin: &SeedSpin<LANES>,
    ledger: &mut Ledger,
    [dt_s, time_cap_s]: [f64; 2],
    step: &mut OrdinarySteps,
) {
    on_widest_vectors(
        #[inline(always)]
        || {
            let shortcut = seed_shortcut_applies(params)
                && rk4_seed_soa_with(params, states, hs, fractions, spin);
            if !shortcut {
                rk4_general_soa(params, states, hs);
            }
            ledger.ordinary_steps(states, dt_s, time_cap_s, step);
        },
    );
}

/// Every lane's loan, field by field, so that the test for an ordinary step and what such a
/// step changes (see [`Lent`]) run for all lanes at once; the samples go in by groups of
/// lanes ([`LaneRecords::push_ordinary`]).
struct Ledger {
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

impl Ledger {
    const EMPTY: Self = Self {
        records: LaneRecords::EMPTY,
        n: [0.0; LANES],
        states_in_phase: [0.0; LANES],
        before_y_m: [0.0; LANES],
        net_pending: [false; LANES],
    };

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
    fn ordinary_steps(
        &mut self,
        states: &LaneStates<LANES>,
        dt_s: f64,
        time_cap_s: f64,
        step: &mut OrdinarySteps,
    ) {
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

impl<'a> Loans<SeedRun<'a>> for Ledger {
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
