//! The seed model's batch driver: [`LANES`] seed runs stepped side by side, with the
//! bookkeeping of their ordinary steps done on per-lane arrays.
//!
//! A seed serve flies about 2,200 steps, and almost every one is ordinary: still in the
//! air, not at the net, nothing to locate. The general driver asks each lane's run what to do
//! after every step, reading that run's fields from wherever it lives; here each lane holds
//! what an ordinary step reads and writes (step count, phase, the samples and peaks: a
//! [`Lent`]), the test for an ordinary step runs for all lanes at once, and only the rare
//! other steps (a bounce, the net, the end) go back to the run. Each serve's arithmetic and
//! records are exactly those of [`SeedRun`] alone. Like all of `physics`, it depends on no
//! rendering, UI or thread code.

use super::aero::AeroParams;
use super::batch::{lane_goes_on, next_pending, results, start_runs, step_seed_lanes, Run, LANES};
use super::error::SimError;
use super::forces::SeedSpin;
use super::integrate::{LaneStates, StageFractions};
use super::model::Model;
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
    // Lane k steps run `lane_run[k]`, and holds what that run lent it while it flies.
    let mut lane_run: [Option<usize>; LANES] = [None; LANES];
    let mut lent: [Option<Lent>; LANES] = std::array::from_fn(|_| None);
    let mut next_run = 0usize;
    let mut states = LaneStates::<LANES>::ZERO;
    // A lane that never gets a run still steps, with the seed's step (an idle lane with h = 0
    // would send the whole batch down the general path, see `rk4_seed_soa_with`).
    let mut hs = [dt_s; LANES];
    // The steps' fractions and the spins' terms, recomputed only after a lane's state or
    // step changed (a new run, a bounce, any step that was not ordinary).
    let mut fractions = StageFractions::of(&hs);
    let mut spin = SeedSpin::of(params, &states.w);
    let mut changed = true;
    loop {
        // Give every idle lane the next run that has a step to take.
        for k in 0..LANES {
            if lane_run[k].is_none() {
                if let Some((i, state, h)) = next_pending(&mut runs, &mut failures, &mut next_run) {
                    states.set(k, &state);
                    hs[k] = h;
                    lane_run[k] = Some(i);
                    lent[k] = runs[i].lend();
                    changed = true;
                }
            }
        }
        if lane_run.iter().all(Option::is_none) {
            break;
        }
        if changed {
            fractions = StageFractions::of(&hs);
            spin = SeedSpin::of(params, &states.w);
            changed = false;
        }
        // Idle lanes step whatever state they last held; their results are dropped.
        step_seed_lanes(params, &mut states, &hs, &fractions, &spin);

        // Which lanes took an ordinary step, all at once (lanes without a loan never do).
        let mut ordinary = [false; LANES];
        let mut t_s = [0.0; LANES];
        for k in 0..LANES {
            if let Some(l) = &lent[k] {
                t_s[k] = (l.n + 1.0) * dt_s;
                ordinary[k] = ordinary_step(
                    t_s[k],
                    time_cap_s,
                    states.p.y[k],
                    states.p.z[k],
                    l.states_in_phase + 1,
                    l.net_pending,
                    l.before_y_m,
                );
            }
        }

        for k in 0..LANES {
            let Some(i) = lane_run[k] else { continue };
            let next = states.get(k);
            if ordinary[k] {
                if let Some(l) = lent[k].as_mut() {
                    l.ordinary(t_s[k], &next);
                    if hs[k].to_bits() != dt_s.to_bits() {
                        hs[k] = dt_s;
                        changed = true;
                    }
                    continue;
                }
            }
            // Anything else is the run's own business, with its loan returned first.
            changed = true;
            if let Some(l) = lent[k].take() {
                runs[i].take_back(l);
            }
            let said = runs[i].advance(next);
            if lane_goes_on(said, k, &mut states, &mut hs, &mut failures[i]) {
                lent[k] = runs[i].lend();
            } else {
                lane_run[k] = None;
            }
        }
    }
    results(runs, failures)
}
