//! How far a path passes from the tracked points: the residuals a fit minimises and the
//! window's readouts show.

use glam::{DVec2, DVec3};
use serde::Serialize;

use super::{FitTarget, BOUNCE_SIGMA_M, NET_SIGMA_M, RETURN_SIGMA_M};
use crate::physics::integrate::hermite;
use crate::physics::Trajectory;
use crate::tracking::TrackedServe;

/// Residuals of a fitted path at each tracked point (simulated minus tracked, m).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct Residuals {
    /// At the net plane: lateral (x) and height (z).
    pub net_m: Option<DVec2>,
    /// At the bounce: lateral (x) and down the court (y).
    pub bounce_m: Option<DVec2>,
    /// At the returner's contact distance: lateral (x) and height (z).
    pub return_m: Option<DVec2>,
}

impl Residuals {
    pub(super) fn vector(&self) -> Vec<f64> {
        [self.net_m, self.bounce_m, self.return_m]
            .iter()
            .flatten()
            .flat_map(|r| [r.x, r.y])
            .collect()
    }

    /// The residuals in units of each point's tracking uncertainty ([`NET_SIGMA_M`],
    /// [`BOUNCE_SIGMA_M`], [`RETURN_SIGMA_M`]): what the fit minimises, so that where the
    /// points cannot all be met (more equations than unknowns) the millimetre-exact bounce
    /// weighs more than the centimetre-uncertain points in flight.
    pub(super) fn weighted(&self) -> Vec<f64> {
        [
            (self.net_m, NET_SIGMA_M),
            (self.bounce_m, BOUNCE_SIGMA_M),
            (self.return_m, RETURN_SIGMA_M),
        ]
        .iter()
        .filter_map(|(r, sigma)| r.map(|r| (r, *sigma)))
        .flat_map(|(r, sigma)| [r.x / sigma, r.y / sigma])
        .collect()
    }

    /// The largest residual at any point (m).
    pub fn worst_m(&self) -> f64 {
        self.vector().iter().map(|x| x.abs()).fold(0.0, f64::max)
    }

    /// The largest residual at the net and the bounce (m): under 5 mm, the fit has found the
    /// tracked flight.
    pub fn worst_before_bounce_m(&self) -> f64 {
        [self.net_m, self.bounce_m]
            .iter()
            .flatten()
            .map(|r| r.x.abs().max(r.y.abs()))
            .fold(0.0, f64::max)
    }
}

/// The ball centre where the path after the first bounce reaches `y_m` down the court (the
/// last state of that phase if it never does).
pub fn after_bounce_at_y(trajectory: &Trajectory, y_m: f64) -> Option<DVec3> {
    let phase2: Vec<_> = trajectory.samples.iter().filter(|s| s.phase == 2).collect();
    for pair in phase2.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let h = b.t_s - a.t_s;
        if h <= 0.0 || a.position_m.y > y_m || b.position_m.y < y_m {
            continue;
        }
        let at = |s: f64| {
            hermite(
                a.position_m,
                a.velocity_mps,
                b.position_m,
                b.velocity_mps,
                h,
                s,
            )
            .0
        };
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..50 {
            let mid = 0.5 * (lo + hi);
            if at(mid).y < y_m {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        return Some(at(0.5 * (lo + hi)));
    }
    phase2.last().map(|s| s.position_m)
}

/// How far `trajectory` passes from each point tracked of `serve` (simulated minus tracked):
/// what the window's readouts compare.
pub fn residuals_at(serve: &TrackedServe, trajectory: &Trajectory) -> Residuals {
    residuals_of(&FitTarget::of(serve), trajectory)
}

/// The residuals of one simulated path against `target`'s points.
pub(super) fn residuals_of(target: &FitTarget, trajectory: &Trajectory) -> Residuals {
    let end = trajectory.end.position_m;
    let bounce = trajectory.first_bounce().map(|b| b.position_m);
    Residuals {
        net_m: target.net_m.map(|n| {
            // A ball that never reached the net plane (it bounced short) is as low as it ends.
            let (x, z) = trajectory.net.map_or(
                (end.x, end.z - (crate::physics::court::NET_Y_M - end.y)),
                |c| (c.x_m, c.z_m),
            );
            DVec2::new(x - n.x, z - n.z)
        }),
        bounce_m: target.bounce_m.map(|b| {
            // Stopped by the net: the ball "lands" where it stopped, short of the bounce.
            let at = bounce.unwrap_or(end);
            DVec2::new(at.x - b.x, at.y - b.y)
        }),
        return_m: target.return_m.map(|r| {
            let at = after_bounce_at_y(trajectory, r.y).unwrap_or(end);
            DVec2::new(at.x - r.x, at.z - r.z)
        }),
    }
}
