//! Serve analysis on top of the physics: solving for launch angles.
//!
//! Depends on `physics` only.

pub mod aim;
pub mod calibrate;
pub mod fit;
pub mod fit_many;
mod parallel;
pub mod placement;
pub mod scatter;
pub mod sweep;
pub mod watch;
pub mod window;

use glam::DVec3;

use crate::physics::{
    simulate_with, Launch, LaunchAngles, Model, ServeSpec, SimError, SimOptions, Trajectory,
};

/// Options for sweeps that need the first bounce and nothing else.
pub const FIRST_BOUNCE_ONLY: SimOptions = SimOptions {
    stop_at_bounce: 1,
    record_steps: false,
    time_cap_s: 10.0,
};

/// Finds x in [lo, hi] where `f(x) = 0` by bisection, given a sign change; `None` without one.
/// Stops when the bracket is narrower than `tol`.
pub fn bisect(
    mut f: impl FnMut(f64) -> Result<f64, SimError>,
    mut lo: f64,
    mut hi: f64,
    tol: f64,
) -> Result<Option<f64>, SimError> {
    let mut f_lo = f(lo)?;
    let f_hi = f(hi)?;
    if f_lo == 0.0 {
        return Ok(Some(lo));
    }
    if f_lo.signum() == f_hi.signum() {
        return Ok(None);
    }
    for _ in 0..200 {
        if hi - lo <= tol {
            break;
        }
        let mid = 0.5 * (lo + hi);
        let f_mid = f(mid)?;
        if f_mid.signum() == f_lo.signum() {
            lo = mid;
            f_lo = f_mid;
        } else {
            hi = mid;
        }
    }
    Ok(Some(0.5 * (lo + hi)))
}

/// A serve from `position_m` with `angles` but the elevation replaced.
pub fn with_elevation(position_m: DVec3, angles: LaunchAngles, elevation_deg: f64) -> ServeSpec {
    ServeSpec {
        position_m,
        launch: Launch::Angles(LaunchAngles {
            elevation_rad: elevation_deg.to_radians(),
            ..angles
        }),
    }
}

/// The first-bounce trajectory of a serve (no step samples kept).
pub fn first_bounce(spec: &ServeSpec, model: &Model) -> Result<Trajectory, SimError> {
    simulate_with(spec, model, &FIRST_BOUNCE_ONLY)
}

/// The elevation (degrees, within [lo, hi]) at which the first bounce lands `range_m` from the
/// launch point along the launch direction, if the range is reachable in that bracket. Lower
/// brackets give the flat solution, higher ones the lob.
pub fn elevation_for_range(
    position_m: DVec3,
    angles: LaunchAngles,
    model: &Model,
    range_m: f64,
    lo_deg: f64,
    hi_deg: f64,
) -> Result<Option<f64>, SimError> {
    let d = angles.direction();
    bisect(
        |elevation| {
            let t = first_bounce(&with_elevation(position_m, angles, elevation), model)?;
            // A ball stopped by the net counts as landing at the net: short.
            let landing = match (t.first_bounce(), t.end.reason) {
                (Some(b), _) => (b.position_m - position_m).dot(d),
                (None, crate::physics::EndReason::Net) => (t.end.position_m - position_m).dot(d),
                (None, _) => f64::INFINITY,
            };
            Ok(landing - range_m)
        },
        lo_deg,
        hi_deg,
        1e-9,
    )
}
