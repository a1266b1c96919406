//! The validated stepping loop: fixed-step RK4 that stays on the step grid, with the net
//! plane and ground contacts located inside the step.

use super::bounce::{cross_bounce, BounceModel};
use super::builder::{classify_net_crossing, Builder};
use super::court::NET_Y_M;
use super::error::SimError;
use super::integrate::{apex_height, locate, rk4, Crossing, State};
use super::model::Model;
use super::seed::seed_bounce;
use super::spec::ServeSpec;
use super::trajectory::{Bounce, EndReason, NetOutcome, Trajectory};
use super::SimOptions;

/// Runs the event-located loop. Inputs have been checked.
pub fn simulate(
    spec: &ServeSpec,
    model: &Model,
    options: &SimOptions,
) -> Result<Trajectory, SimError> {
    let params = model.aero_params();
    let radius = model.ball.radius_m;
    let dt = model.dt_s;
    let (v0, w0) = spec.initial_velocity_and_spin();
    let mut state = State {
        p: spec.position_m,
        v: v0,
        w: w0,
    };
    let expected_steps = (1.2 / dt) as usize;
    let mut out = Builder::new(&state, options.record_steps, expected_steps);
    let ground = Crossing {
        axis: 2,
        level_m: radius,
    };
    let net_plane = Crossing {
        axis: 1,
        level_m: NET_Y_M,
    };
    let mut t = 0.0_f64;
    let mut n: u64 = 0;
    let mut phase: u8 = 1;
    loop {
        if t >= options.time_cap_s {
            return Ok(out.finish(EndReason::TimeCap, t, state.p, &model.ball));
        }
        let t_next = (n + 1) as f64 * dt;
        let h = t_next - t;
        let next = rk4(&params, &state, h);

        if out.net.is_none() && state.p.y < NET_Y_M && next.p.y >= NET_Y_M {
            let (tau, at) = locate(&params, &state, &next, h, net_plane);
            let hits_ground_first = next.p.z < radius && {
                let (tau_g, _) = locate(&params, &state, &next, h, ground);
                tau_g < tau
            };
            if !hits_ground_first {
                let crossing = classify_net_crossing(t + tau, at.p.x, at.p.z, radius);
                out.net = Some(crossing);
                out.event(t + tau, &at, phase);
                if matches!(crossing.outcome, NetOutcome::Net | NetOutcome::Post) {
                    return Ok(out.finish(EndReason::Net, t + tau, at.p, &model.ball));
                }
            }
        }

        if next.p.z < radius && state.p.z >= radius {
            let (tau, contact) = locate(&params, &state, &next, h, ground);
            if let Some(z) = apex_height(&state, &contact, tau) {
                out.note_height(z, phase);
            }
            let t_contact = t + tau;
            out.event(t_contact, &contact, phase);
            let (v_out, w_out, regime) = match model.bounce {
                BounceModel::Cross => {
                    let b = cross_bounce(contact.v, contact.w, &model.ball, &model.surface);
                    (b.velocity_mps, b.spin_rad_s, b.regime)
                }
                BounceModel::Seed => seed_bounce(contact.v, contact.w, t_contact)?,
            };
            let leaving = State {
                p: contact.p,
                v: v_out,
                w: w_out,
            };
            out.bounces.push(Bounce {
                t_s: t_contact,
                position_m: contact.p,
                velocity_in_mps: contact.v,
                velocity_out_mps: v_out,
                spin_in_rad_s: contact.w,
                spin_out_rad_s: w_out,
                regime,
            });
            if out.bounces.len() >= options.stop_at_bounce as usize {
                let reason = if out.bounces.len() == 1 {
                    EndReason::FirstBounce
                } else {
                    EndReason::SecondBounce
                };
                return Ok(out.finish(reason, t_contact, contact.p, &model.ball));
            }
            phase += 1;
            out.event(t_contact, &leaving, phase);
            state = leaving;
            t = t_contact;
            if t_next - t <= 1e-12 {
                t = t_next;
                n += 1;
            }
            continue;
        }

        if let Some(z) = apex_height(&state, &next, h) {
            out.note_height(z, phase);
        }
        state = next;
        t = t_next;
        n += 1;
        out.step(t, &state, phase);
    }
}
