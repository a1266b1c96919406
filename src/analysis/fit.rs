//! Reconstructing a tracked serve: the launch angles and spins that make a simulated serve,
//! struck from the tracked impact point at the radar speed, pass through the tracked points.
//!
//! Each tracked point gives two equations: the net crossing its lateral position and height
//! (at the net plane), the bounce its position on the court, the returner's contact its lateral
//! position and height (at the contact's distance down the court). The unknowns follow the
//! equations: elevation and azimuth for one point; topspin and sidespin as well for two; gyro
//! spin as well when the returner's contact adds a point after the bounce (it only shows
//! there). They are found by Levenberg–Marquardt on the residuals (simulated minus tracked, m),
//! with forward-difference Jacobians flown as one batch.
//!
//! Depends on `physics` and `tracking` only.

use glam::{DVec2, DVec3};
use serde::Serialize;

use crate::physics::{
    simulate_batch, Launch, LaunchAngles, Model, ServeSpec, SimError, SimOptions, Trajectory,
};
use crate::tracking::TrackedServe;

mod residuals;
use residuals::residuals_of;
pub use residuals::{after_bounce_at_y, residuals_at, Residuals};

/// What a fit needs: the impact, the radar speed, and the tracked points it is to pass through.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct FitTarget {
    /// Ball centre at the racket's impact (m, world frame).
    pub impact_m: DVec3,
    /// Launch speed (m/s).
    pub speed_mps: f64,
    /// Ball centre at the net plane (its x and z are used).
    pub net_m: Option<DVec3>,
    /// Ball centre at the first bounce (its x and y are used).
    pub bounce_m: Option<DVec3>,
    /// Ball centre at the returner's contact (its x and z at its y are used).
    pub return_m: Option<DVec3>,
}

impl FitTarget {
    /// Every point the serve has.
    pub fn of(serve: &TrackedServe) -> Self {
        Self {
            impact_m: serve.impact_m,
            speed_mps: serve.speed_mps,
            net_m: serve.net_m,
            bounce_m: serve.bounce_m,
            return_m: serve.return_m,
        }
    }

    /// The flight to the bounce only (net and bounce), as a calibration fits it: what comes
    /// after the bounce is then left to test the bounce model.
    pub fn before_bounce(serve: &TrackedServe) -> Self {
        Self {
            return_m: None,
            ..Self::of(serve)
        }
    }

    fn equations(&self) -> usize {
        2 * [self.net_m, self.bounce_m, self.return_m]
            .iter()
            .filter(|p| p.is_some())
            .count()
    }
}

/// A reconstructed serve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Fit {
    /// The launch found (speed as given, gyro zero where it was not fitted).
    pub launch: LaunchAngles,
    /// How many unknowns were fitted (2: angles; 4: and topspin, sidespin; 5: and gyro).
    pub unknowns: usize,
    /// The residuals at the tracked points.
    pub residuals: Residuals,
    /// Levenberg–Marquardt iterations taken.
    pub iterations: usize,
    /// True when the points fix every unknown: at least as many equations as unknowns, and no
    /// combination of unknowns that leaves the path unchanged (a well-conditioned Jacobian).
    pub determined: bool,
    /// True when the path meets the points: within 5 mm at the net and the bounce where the
    /// points can all be met exactly; where there are more equations than unknowns (a return
    /// contact), every point within three times its tracking uncertainty.
    pub consistent: bool,
}

/// Why a serve could not be fitted.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum FitError {
    /// Nothing to fit to.
    #[error("no tracked point to fit to: give at least one of the net crossing, the bounce and the return contact")]
    NoPoints,
    /// A point the serve cannot be reaching from where it was struck.
    #[error("{0}")]
    Inconsistent(String),
    /// The simulation refused the launch.
    #[error("{0}")]
    Sim(#[from] SimError),
}

/// Levenberg–Marquardt settings.
const MAX_ITERATIONS: usize = 40;
/// Residuals under this at the net and the bounce (m) mean the tracked flight was found.
pub const FOUND_M: f64 = 5e-3;
/// Hawk-Eye's uncertainty at the bounce (m): its published accuracy is a few millimetres.
pub const BOUNCE_SIGMA_M: f64 = 0.003;
/// Uncertainty of the net crossing (m): an in-flight point, good to about a centimetre.
pub const NET_SIGMA_M: f64 = 0.01;
/// Uncertainty of the return contact (m): in flight and a few metres past the bounce, where
/// the bounce model's own error adds to the tracking's (several centimetres).
pub const RETURN_SIGMA_M: f64 = 0.03;
/// An iteration that lowers the cost by less than this fraction ends the fit: the points are
/// met as well as they can be (more equations than unknowns).
const STALLED: f64 = 1e-3;
/// Converged when every residual is below this (m): a tenth of a millimetre.
const CONVERGED_M: f64 = 1e-4;
/// Forward-difference steps of the unknowns, in their fitting units (degrees, 1000 rpm).
const STEP: [f64; 5] = [1e-4, 1e-4, 1e-3, 1e-3, 1e-3];
/// A fitted spin beyond this (1000 rpm) is no serve: the fit has run away.
const MAX_SPIN_KRPM: f64 = 9.9;

/// The launch for fitting-unit unknowns: elevation and azimuth in degrees, spins in 1000 rpm.
fn launch_of(target: &FitTarget, p: &[f64]) -> LaunchAngles {
    let krpm = 1000.0 * std::f64::consts::PI / 30.0;
    let at = |i: usize| p.get(i).copied().unwrap_or(0.0);
    LaunchAngles {
        speed_mps: target.speed_mps,
        elevation_rad: at(0).to_radians(),
        azimuth_rad: at(1).to_radians(),
        topspin_rad_s: at(2) * krpm,
        sidespin_rad_s: at(3) * krpm,
        gyro_rad_s: at(4) * krpm,
    }
}

/// The fitting-unit unknowns of a launch (the inverse of [`launch_of`]).
fn unknowns_of(launch: &LaunchAngles) -> [f64; 5] {
    let krpm = 1000.0 * std::f64::consts::PI / 30.0;
    [
        launch.elevation_rad.to_degrees(),
        launch.azimuth_rad.to_degrees(),
        launch.topspin_rad_s / krpm,
        launch.sidespin_rad_s / krpm,
        launch.gyro_rad_s / krpm,
    ]
}

fn spec_of(target: &FitTarget, p: &[f64]) -> ServeSpec {
    ServeSpec {
        position_m: target.impact_m,
        launch: Launch::Angles(launch_of(target, p)),
    }
}

/// How long after the start's path reaches the returner the fit's flights stop (s; some 4 m
/// of flight after the bounce).
const CAP_MARGIN_S: f64 = 0.15;

/// When the path after the first bounce first reaches `y_m` down the court (s).
fn time_at_y(trajectory: &Trajectory, y_m: f64) -> Option<f64> {
    trajectory
        .samples
        .iter()
        .find(|s| s.phase == 2 && s.position_m.y >= y_m)
        .map(|s| s.t_s)
}

fn options(target: &FitTarget) -> SimOptions {
    SimOptions {
        stop_at_bounce: if target.return_m.is_some() { 2 } else { 1 },
        record_steps: target.return_m.is_some(),
        time_cap_s: 5.0,
    }
}

/// A first guess: straight at the bounce (or the net, or the return), lifted for the fall.
fn first_guess(target: &FitTarget) -> Result<[f64; 2], FitError> {
    let aim = target
        .bounce_m
        .or(target.net_m)
        .or(target.return_m)
        .ok_or(FitError::NoPoints)?;
    let to = aim - target.impact_m;
    let reach_m = to.truncate().length();
    if to.y <= 0.0 || reach_m < 1.0 {
        return Err(FitError::Inconsistent(format!(
            "the tracked points lie behind or beside the impact point (impact y = {:.2} m, point y = {:.2} m): not a serve toward the net",
            target.impact_m.y, aim.y
        )));
    }
    let flight_s = reach_m / target.speed_mps.max(1.0);
    let fall_m = 0.5 * 9.81 * flight_s * flight_s;
    let elevation_deg = ((to.z + fall_m) / reach_m).atan().to_degrees();
    let azimuth_deg = to.x.atan2(to.y).to_degrees();
    Ok([elevation_deg, azimuth_deg])
}

/// Solves the k×k system `a x = b` (symmetric positive definite) by Cholesky; `None` when it is
/// not positive definite.
fn cholesky_solve(a: &[Vec<f64>], b: &[f64]) -> Option<Vec<f64>> {
    let k = b.len();
    let mut l = vec![vec![0.0; k]; k];
    for i in 0..k {
        for j in 0..=i {
            let sum: f64 = (0..j).map(|m| l[i][m] * l[j][m]).sum();
            if i == j {
                let d = a[i][i] - sum;
                if d <= 0.0 || !d.is_finite() {
                    return None;
                }
                l[i][i] = d.sqrt();
            } else {
                l[i][j] = (a[i][j] - sum) / l[j][j];
            }
        }
    }
    let mut y = vec![0.0; k];
    for i in 0..k {
        y[i] = (b[i] - (0..i).map(|m| l[i][m] * y[m]).sum::<f64>()) / l[i][i];
    }
    let mut x = vec![0.0; k];
    for i in (0..k).rev() {
        x[i] = (y[i] - (i + 1..k).map(|m| l[m][i] * x[m]).sum::<f64>()) / l[i][i];
    }
    Some(x)
}

/// Whether the Jacobian's columns, scaled to unit length, are independent: the smallest
/// Cholesky pivot of their normal matrix against the largest (a pivot ratio below 1e−6 is a
/// direction the points cannot see).
fn well_conditioned(jtj: &[Vec<f64>]) -> bool {
    let k = jtj.len();
    let scale: Vec<f64> = (0..k).map(|i| jtj[i][i].sqrt().max(1e-300)).collect();
    let mut l = vec![vec![0.0; k]; k];
    let mut pivots = Vec::with_capacity(k);
    for i in 0..k {
        for j in 0..=i {
            let a = jtj[i][j] / (scale[i] * scale[j]);
            let sum: f64 = (0..j).map(|m| l[i][m] * l[j][m]).sum();
            if i == j {
                let d = a - sum;
                if d <= 0.0 {
                    return false;
                }
                l[i][i] = d.sqrt();
                pivots.push(d);
            } else {
                l[i][j] = (a - sum) / l[j][j];
            }
        }
    }
    let largest = pivots.iter().copied().fold(0.0, f64::max);
    pivots.iter().all(|p| *p > 1e-6 * largest)
}

/// Fits the launch of `target` under `model` (the model's bounce and surface matter only for
/// a returner's contact).
pub fn fit(target: &FitTarget, model: &Model) -> Result<Fit, FitError> {
    let equations = target.equations();
    if equations == 0 {
        return Err(FitError::NoPoints);
    }
    let unknowns = match equations {
        2 => 2,
        4 => 4,
        _ => 5,
    };
    let mut p = vec![0.0; unknowns];
    let mut earlier_iterations = 0;
    match (unknowns, target.net_m, target.bounce_m) {
        (5, Some(_), Some(_)) => {
            // Net and bounce fix the flight to the bounce (four of the five unknowns) with
            // flights that stop at the bounce, about half as long: fitted first, that flight
            // is where the full fit starts (on 1,000 tracked serves 857 then end through all
            // their points, against 742 from the straight first guess, in 8 % less time).
            let before = FitTarget {
                return_m: None,
                ..*target
            };
            let first = fit(&before, model)?;
            p.copy_from_slice(&unknowns_of(&first.launch));
            earlier_iterations = first.iterations;
        }
        _ => {
            let [elevation_deg, azimuth_deg] = first_guess(target)?;
            p[0] = elevation_deg;
            p[1] = azimuth_deg;
        }
    }
    let mut options = options(target);
    // The start's path, flown once in full: its residuals begin the fit, and with a return
    // contact its time there caps every later flight ([`CAP_MARGIN_S`] after it): the
    // flights need not go on past the returner, a third of each is saved, and no step of the
    // fit moves that time by more than a few milliseconds.
    let start = crate::physics::simulate_with(&spec_of(target, &p), model, &options)?;
    let mut current = residuals_of(target, &start);
    if let (5, Some(return_m)) = (unknowns, target.return_m) {
        if let Some(t_s) = time_at_y(&start, return_m.y) {
            options.time_cap_s = options.time_cap_s.min(t_s + CAP_MARGIN_S);
        }
    }
    let evaluate = |points: &[Vec<f64>]| -> Result<Vec<Residuals>, FitError> {
        let specs: Vec<ServeSpec> = points.iter().map(|q| spec_of(target, q)).collect();
        simulate_batch(&specs, model, &options)
            .into_iter()
            .map(|t| Ok(residuals_of(target, &t?)))
            .collect()
    };
    // Weighted by the points' uncertainties only where they cannot all be met: where they
    // can, the answer is the same and the plain residuals lead the steps there more surely
    // (on 1,000 tracked serves, 981 fitted within 5 mm against 928 weighted).
    let overdetermined = equations > unknowns;
    let rows = |res: &Residuals| {
        if overdetermined {
            res.weighted()
        } else {
            res.vector()
        }
    };
    let mut r = rows(&current);
    let mut cost: f64 = r.iter().map(|x| x * x).sum();
    let mut lambda = 1e-3;
    let mut iterations = 0;
    let mut jtj = vec![vec![0.0; unknowns]; unknowns];
    while iterations < MAX_ITERATIONS {
        // The Jacobian, column by column, flown as one batch with the current point.
        let probes: Vec<Vec<f64>> = (0..unknowns)
            .map(|j| {
                let mut q = p.clone();
                q[j] += STEP[j];
                q
            })
            .collect();
        let columns: Vec<Vec<f64>> = evaluate(&probes)?
            .iter()
            .zip(STEP)
            .map(|(res, h)| rows(res).iter().zip(&r).map(|(a, b)| (a - b) / h).collect())
            .collect();
        for i in 0..unknowns {
            for j in 0..unknowns {
                jtj[i][j] = columns[i].iter().zip(&columns[j]).map(|(a, b)| a * b).sum();
            }
        }
        if current.vector().iter().all(|x| x.abs() < CONVERGED_M) {
            break;
        }
        iterations += 1;
        let gradient: Vec<f64> = (0..unknowns)
            .map(|i| -columns[i].iter().zip(&r).map(|(a, b)| a * b).sum::<f64>())
            .collect();
        let mut improved = false;
        for _ in 0..12 {
            let damped: Vec<Vec<f64>> = (0..unknowns)
                .map(|i| {
                    (0..unknowns)
                        .map(|j| {
                            jtj[i][j]
                                + if i == j {
                                    lambda * jtj[i][i].max(1e-12)
                                } else {
                                    0.0
                                }
                        })
                        .collect()
                })
                .collect();
            let Some(delta) = cholesky_solve(&damped, &gradient) else {
                lambda *= 10.0;
                continue;
            };
            let trial: Vec<f64> = p.iter().zip(&delta).map(|(a, d)| a + d).collect();
            let spins_sane = trial[2..].iter().all(|s| s.abs() <= MAX_SPIN_KRPM);
            let elevation_sane = trial[0].abs() < 60.0;
            if spins_sane && elevation_sane {
                let res = evaluate(std::slice::from_ref(&trial))?[0];
                let rv = rows(&res);
                let trial_cost: f64 = rv.iter().map(|x| x * x).sum();
                if trial_cost < cost {
                    let gain = (cost - trial_cost) / cost.max(1e-300);
                    (p, current, r, cost) = (trial, res, rv, trial_cost);
                    lambda = (lambda / 3.0).max(1e-9);
                    // Points that can all be met are met to the bound; where they cannot,
                    // a stalled cost is the answer.
                    improved = !overdetermined || gain > STALLED;
                    break;
                }
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    Ok(Fit {
        launch: launch_of(target, &p),
        unknowns,
        residuals: current,
        iterations: earlier_iterations + iterations,
        determined: equations >= unknowns && well_conditioned(&jtj),
        consistent: if overdetermined {
            current.weighted().iter().all(|x| x.abs() <= 3.0)
        } else {
            current.worst_before_bounce_m() < FOUND_M
        },
    })
}

/// How far the path of `fit` passes from a return contact it was not fitted to (simulated
/// minus tracked: lateral and height at the contact's distance, m): a check of the bounce.
pub fn return_residual(
    fit: &Fit,
    impact_m: DVec3,
    return_m: DVec3,
    model: &Model,
) -> Result<DVec2, FitError> {
    let target = FitTarget {
        impact_m,
        speed_mps: fit.launch.speed_mps,
        net_m: None,
        bounce_m: None,
        return_m: Some(return_m),
    };
    let spec = ServeSpec {
        position_m: impact_m,
        launch: Launch::Angles(fit.launch),
    };
    let trajectory = crate::physics::simulate_with(&spec, model, &options(&target))?;
    Ok(residuals_of(&target, &trajectory)
        .return_m
        .unwrap_or(DVec2::splat(f64::NAN)))
}
