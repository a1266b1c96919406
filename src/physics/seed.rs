//! The seed program, reproduced: its stepping loop and its bounce (PHYSICS.md §4).
//!
//! Kept so that the original model can be compared with the validated one. Its known faults
//! are deliberate here: contact is seen one radius late (centre at or below the court) and
//! only on a step, the net is a flat band 11.88 ≤ y ≤ 11.90, z ≤ 0.94 that a ball can jump
//! over between steps, spin never decays, post-bounce tangential speeds are square roots and
//! so never negative (every serve "kicks" toward +x), the topspin branch adds a speed to a
//! speed squared, and the bounce values are truncated to integers as the original's integer
//! arrays did.

use glam::DVec3;

use super::bounce::{cross_bounce, BounceModel};
use super::builder::{classify_net_crossing, Builder};
use super::court::NET_Y_M;
use super::error::SimError;
use super::integrate::{rk4, State};
use super::model::Model;
use super::spec::ServeSpec;
use super::trajectory::{Bounce, BounceRegime, EndReason, Trajectory};
use super::vector::unit_or_zero;
use super::SimOptions;

/// The seed's ball radius (m).
const SEED_RADIUS_M: f64 = 0.0335;
/// The seed stored at most this many states per phase.
const SEED_MAX_STATES_PER_PHASE: usize = 5000;

/// K(u) = sqrt(5(0.2u)²/(2R²)): the seed's spin change per unit speed (9.43963·|u| per s).
fn k_of(u: f64) -> f64 {
    (5.0 * (0.2 * u) * (0.2 * u) / (2.0 * SEED_RADIUS_M * SEED_RADIUS_M)).sqrt()
}

/// The seed bounce. Takes and returns the physical ω; inside, the seed's own w = −ω.
///
/// Conditions and formulas read the incoming w and v (later branches overwrite what earlier
/// ones wrote); values written by the four branches are truncated toward zero.
pub fn seed_bounce(
    vi: DVec3,
    omega: DVec3,
    t_s: f64,
) -> Result<(DVec3, DVec3, BounceRegime), SimError> {
    let w = -omega;
    let r = SEED_RADIUS_M;
    let mut v_out = DVec3::ZERO;
    let mut w_out = DVec3::ZERO;
    if w.y <= 0.0 {
        v_out.x = (((0.8 * vi.x).powi(2) - 2.0 * r * r * w.y * w.y / 5.0).abs())
            .sqrt()
            .trunc();
        w_out.y = (w.y + 0.8 * k_of(vi.x)).trunc();
    }
    if w.x >= 0.0 {
        v_out.y = (((0.8 * vi.y).powi(2) - 2.0 * r * r * w.x * w.x / 5.0).abs())
            .sqrt()
            .trunc();
        w_out.x = (w.x - 0.8 * k_of(vi.y)).trunc();
    }
    if w.y > 0.0 {
        v_out.x = (((0.8 * vi.x).powi(2) + 2.0 * (r * w.y - vi.x) / 5.0).abs())
            .sqrt()
            .trunc();
        w_out.y = (w.y - 0.2 * k_of(vi.x)).trunc();
    }
    if w.x < 0.0 {
        let test = (0.8 * vi.y).powi(2) + 2.0 * (r * w.x - vi.x) / 5.0;
        let root = if test > 0.0 {
            ((0.8 * vi.y).powi(2) + 2.0 * (r * w.x - vi.y) / 5.0).sqrt()
        } else {
            (-(0.8 * vi.y).powi(2) - 2.0 * (r * w.x - vi.y) / 5.0).sqrt()
        };
        if root.is_nan() {
            return Err(SimError::SeedNanRoot { t_s });
        }
        v_out.y = root.trunc();
        w_out.x = (w.x + 0.2 * k_of(vi.x)).trunc();
    }
    w_out.z = 0.0;
    let kick = k_of(DVec3::new(vi.x, vi.y, 0.0).length()) / 1000.0;
    v_out += kick * unit_or_zero(vi.cross(w));
    v_out.z = -0.8 * vi.z;
    Ok((v_out, -w_out + DVec3::ZERO, BounceRegime::Seed))
}

/// Runs the seed loop. Inputs have been checked.
pub fn simulate(
    spec: &ServeSpec,
    model: &Model,
    options: &SimOptions,
) -> Result<Trajectory, SimError> {
    let params = model.aero_params();
    let dt = model.dt_s;
    let (v0, w0) = spec.initial_velocity_and_spin();
    let mut state = State {
        p: spec.position_m,
        v: v0,
        w: w0,
    };
    let mut out = Builder::new(&state, options.record_steps, (1.2 / dt) as usize);
    let mut n: u64 = 0;
    let mut phase: u8 = 1;
    let time_at = |n: u64| n as f64 * dt;
    loop {
        let mut states_in_phase = 1;
        while state.p.z > 0.0 && states_in_phase < SEED_MAX_STATES_PER_PHASE {
            if (11.88..=11.90).contains(&state.p.y) && state.p.z <= 0.94 {
                let t = time_at(n);
                if out.net.is_none() {
                    out.net = Some(classify_net_crossing(
                        t,
                        state.p.x,
                        state.p.z,
                        model.ball.radius_m,
                    ));
                }
                return Ok(out.finish(EndReason::Net, t, state.p, &model.ball));
            }
            let before_y = state.p.y;
            state = rk4(&params, &state, dt);
            n += 1;
            states_in_phase += 1;
            if time_at(n) > options.time_cap_s {
                return Ok(out.finish(EndReason::TimeCap, time_at(n), state.p, &model.ball));
            }
            if state.p.z > 0.0 {
                out.step(time_at(n), &state, phase);
            } else {
                out.event(time_at(n), &state, phase);
            }
            // The seed has no net-plane event; SpinLab reports the first state past the plane.
            if out.net.is_none() && before_y < NET_Y_M && state.p.y >= NET_Y_M {
                out.net = Some(classify_net_crossing(
                    time_at(n),
                    state.p.x,
                    state.p.z,
                    model.ball.radius_m,
                ));
            }
        }
        let t = time_at(n);
        if state.p.z > 0.0 {
            return Ok(out.finish(EndReason::TimeCap, t, state.p, &model.ball));
        }
        let (v_out, w_out, regime) = match model.bounce {
            BounceModel::Seed => seed_bounce(state.v, state.w, t)?,
            BounceModel::Cross => {
                let b = cross_bounce(state.v, state.w, &model.ball, &model.surface);
                (b.velocity_mps, b.spin_rad_s, b.regime)
            }
        };
        out.bounces.push(Bounce {
            t_s: t,
            position_m: state.p,
            velocity_in_mps: state.v,
            velocity_out_mps: v_out,
            spin_in_rad_s: state.w,
            spin_out_rad_s: w_out,
            regime,
        });
        if out.bounces.len() >= options.stop_at_bounce as usize {
            let reason = if out.bounces.len() == 1 {
                EndReason::FirstBounce
            } else {
                EndReason::SecondBounce
            };
            return Ok(out.finish(reason, t, state.p, &model.ball));
        }
        phase += 1;
        state = State {
            p: DVec3::new(state.p.x, state.p.y, state.p.z + 0.01),
            v: v_out,
            w: w_out,
        };
        out.event(t, &state, phase);
    }
}
