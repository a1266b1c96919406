//! Calibrating a surface from tracked serves: each serve's launch is fitted to its flight
//! (net crossing and bounce, [`super::fit`]), and the surface's bounce parameters are then
//! chosen by least squares on what the bounce decides: the height and lateral position of the
//! ball where the returner met it.
//!
//! The serves are split by their id into a fitting half and a held-out half (the figures of
//! both are reported), residuals are weighted by Huber's rule (beyond 10 cm a serve counts
//! linearly, so a mistracked return cannot steer the surface), and the parameters' standard
//! errors come from a bootstrap of the serves on the linearised problem at the optimum.
//!
//! Depends on `physics`, `tracking` and `analysis::fit` only.

use glam::{DVec2, DVec3};
use serde::Serialize;

use super::fit::{after_bounce_at_y, fit, FitTarget};
use crate::physics::{simulate_batch, Launch, Model, ServeSpec, SimOptions, Surface, Trajectory};
use crate::tracking::TrackedServe;

/// A surface parameter that calibration may fit: any of the surface's bounce terms.
pub use crate::physics::surface::SurfaceTerm as Param;

/// Sets `param` on `surface`, kept within its range.
fn set_clamped(param: Param, surface: &mut Surface, value: f64) {
    let (lo, hi) = param.range();
    param.set(surface, value.clamp(lo, hi));
}

/// A step of `param` that moves the residuals measurably: a hundredth of its range.
fn step(param: Param) -> f64 {
    let (lo, hi) = param.range();
    (hi - lo) * 1e-2
}

/// Errors at the returner's contact over a set of serves (m): simulated minus tracked.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct ContactErrors {
    /// Serves counted.
    pub serves: usize,
    /// Median height error (bias).
    pub height_bias_m: f64,
    /// Median |height error|.
    pub height_abs_m: f64,
    /// Median lateral error (bias).
    pub lateral_bias_m: f64,
    /// Median |lateral error|.
    pub lateral_abs_m: f64,
}

fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    let n = values.len();
    if n % 2 == 1 {
        values[n / 2]
    } else {
        0.5 * (values[n / 2 - 1] + values[n / 2])
    }
}

impl ContactErrors {
    /// The medians of `residuals` (lateral, height).
    pub fn of(residuals: &[DVec2]) -> Self {
        Self {
            serves: residuals.len(),
            height_bias_m: median(residuals.iter().map(|r| r.y).collect()),
            height_abs_m: median(residuals.iter().map(|r| r.y.abs()).collect()),
            lateral_bias_m: median(residuals.iter().map(|r| r.x).collect()),
            lateral_abs_m: median(residuals.iter().map(|r| r.x.abs()).collect()),
        }
    }
}

/// A tracked serve whose flight was reconstructed: its fitted launch and its return contact.
#[derive(Clone, Debug, PartialEq)]
pub struct Reconstructed {
    /// The serve's id.
    pub id: String,
    /// The fitted launch (net and bounce within 5 mm).
    pub spec: ServeSpec,
    /// Where the returner met the ball (tracked).
    pub return_m: DVec3,
    /// True for the held-out half.
    pub held_out: bool,
}

pub use super::fit::FOUND_M;
use super::parallel::parallel;

/// The held-out half: a serve's id hashed (FNV-1a), so the split is the same on every run
/// and does not follow the file's order.
fn held_out(id: &str) -> bool {
    let mut hash: u64 = 0xcbf2_9ce4_8422_2325;
    for byte in id.bytes() {
        hash ^= u64::from(byte);
        hash = hash.wrapping_mul(0x0100_0000_01b3);
    }
    hash % 2 == 1
}

/// Reconstructs every serve that has a net crossing, a bounce and a return contact; the
/// others, and those whose flight was not found within [`FOUND_M`], are counted out.
pub fn reconstruct(serves: &[TrackedServe], model: &Model, threads: usize) -> Vec<Reconstructed> {
    let usable: Vec<&TrackedServe> = serves
        .iter()
        .filter(|s| s.net_m.is_some() && s.bounce_m.is_some() && s.return_m.is_some())
        .collect();
    parallel(&usable, threads, |chunk| {
        chunk
            .iter()
            .filter_map(|s| {
                let target = FitTarget::before_bounce(s);
                let fitted = fit(&target, model).ok()?;
                (fitted.residuals.worst_before_bounce_m() < FOUND_M).then(|| Reconstructed {
                    id: s.id.clone(),
                    spec: ServeSpec {
                        position_m: s.impact_m,
                        launch: Launch::Angles(fitted.launch),
                    },
                    return_m: s.return_m.expect("filtered above"),
                    held_out: held_out(&s.id),
                })
            })
            .collect()
    })
}

const AFTER_BOUNCE: SimOptions = SimOptions {
    stop_at_bounce: 2,
    record_steps: true,
    time_cap_s: 5.0,
};

fn contact_residual(trajectory: &Trajectory, return_m: DVec3) -> DVec2 {
    let at = after_bounce_at_y(trajectory, return_m.y).unwrap_or(trajectory.end.position_m);
    DVec2::new(at.x - return_m.x, at.z - return_m.z)
}

/// The residuals (lateral, height) at each serve's return contact under `model`.
pub fn contact_residuals(serves: &[Reconstructed], model: &Model, threads: usize) -> Vec<DVec2> {
    parallel(serves, threads, |chunk| {
        let specs: Vec<ServeSpec> = chunk.iter().map(|s| s.spec.clone()).collect();
        simulate_batch(&specs, model, &AFTER_BOUNCE)
            .into_iter()
            .zip(chunk)
            .map(|(t, s)| match t {
                Ok(t) => contact_residual(&t, s.return_m),
                Err(_) => DVec2::splat(f64::NAN),
            })
            .collect()
    })
}

/// Huber's weight of a residual: 1 within `HUBER_M`, falling as 1/|r| beyond.
const HUBER_M: f64 = 0.10;

fn huber_weight(r: f64) -> f64 {
    if r.abs() <= HUBER_M {
        1.0
    } else {
        HUBER_M / r.abs()
    }
}

/// One fitted parameter.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Fitted {
    /// Which.
    pub param: Param,
    /// Its value.
    pub value: f64,
    /// Its bootstrap standard error (NaN without resamples).
    pub std_error: f64,
    /// Whether it ended on the edge of its accepted range (the data want more).
    pub at_bound: bool,
}

/// What a calibration found.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Calibration {
    /// The surface with the fitted parameters (named `custom`).
    pub surface: Surface,
    /// The fitted parameters.
    pub fitted: Vec<Fitted>,
    /// Serves given, serves with every point, serves whose flight was found.
    pub serves_given: usize,
    /// Serves reconstructed (net and bounce within 5 mm) and used.
    pub serves_used: usize,
    /// Errors on the fitting half, before and after.
    pub fit_before: ContactErrors,
    /// Errors on the fitting half after.
    pub fit_after: ContactErrors,
    /// Errors on the held-out half, before.
    pub held_before: ContactErrors,
    /// Errors on the held-out half, after.
    pub held_after: ContactErrors,
    /// Gauss–Newton iterations.
    pub iterations: usize,
    /// Bootstrap resamples behind the standard errors.
    pub bootstrap: usize,
}

/// Why a calibration could not run.
#[derive(Debug, thiserror::Error, PartialEq)]
pub enum CalibrateError {
    /// Too few serves with a net crossing, a bounce and a return contact.
    #[error(
        "{0} serves could be reconstructed with a return contact; a calibration needs at least 20"
    )]
    TooFew(usize),
    /// Nothing to fit.
    #[error("no parameter to fit")]
    NoParams,
}

fn with_params(base: &Surface, free: &[Param], values: &[f64]) -> Surface {
    let mut surface = base.clone();
    surface.name = "custom".into();
    for (p, v) in free.iter().zip(values) {
        set_clamped(*p, &mut surface, *v);
    }
    surface
}

fn stacked(residuals: &[DVec2]) -> Vec<f64> {
    residuals
        .iter()
        .flat_map(|r| [r.x, r.y])
        .map(|v| if v.is_finite() { v } else { 0.0 })
        .collect()
}

/// Solves `a x = b` for a small dense system by Gaussian elimination with partial pivoting.
fn solve_linear(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Option<Vec<f64>> {
    let n = b.len();
    for col in 0..n {
        let pivot = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[pivot][col].abs() < 1e-300 {
            return None;
        }
        a.swap(col, pivot);
        b.swap(col, pivot);
        let (upper, lower) = a.split_at_mut(col + 1);
        let pivot_row = &upper[col];
        for (offset, row) in lower.iter_mut().enumerate() {
            let f = row[col] / pivot_row[col];
            for (x, p) in row[col..].iter_mut().zip(&pivot_row[col..]) {
                *x -= f * p;
            }
            b[col + 1 + offset] -= f * b[col];
        }
    }
    let mut x = vec![0.0; n];
    for i in (0..n).rev() {
        x[i] = (b[i] - (i + 1..n).map(|k| a[i][k] * x[k]).sum::<f64>()) / a[i][i];
    }
    Some(x)
}

/// The Gauss–Newton step of weighted rows: (JᵀWJ + λ diag) δ = −JᵀWr over `rows`.
fn normal_step(
    columns: &[Vec<f64>],
    r: &[f64],
    w: &[f64],
    rows: &[usize],
    lambda: f64,
) -> Option<Vec<f64>> {
    let k = columns.len();
    let mut a = vec![vec![0.0; k]; k];
    let mut b = vec![0.0; k];
    for &i in rows {
        for p in 0..k {
            b[p] -= columns[p][i] * w[i] * r[i];
            for q in 0..k {
                a[p][q] += columns[p][i] * w[i] * columns[q][i];
            }
        }
    }
    for (p, row) in a.iter_mut().enumerate() {
        row[p] *= 1.0 + lambda;
        row[p] += 1e-12;
    }
    solve_linear(a, b)
}

/// Calibrates the `free` parameters of `base`'s surface on `serves` (already reconstructed),
/// with `bootstrap` resamples for the standard errors.
pub fn calibrate(
    serves: &[Reconstructed],
    base: &Model,
    free: &[Param],
    bootstrap: usize,
    threads: usize,
) -> Result<Calibration, CalibrateError> {
    if free.is_empty() {
        return Err(CalibrateError::NoParams);
    }
    if serves.len() < 20 {
        return Err(CalibrateError::TooFew(serves.len()));
    }
    let model_with = |values: &[f64]| Model {
        surface: with_params(&base.surface, free, values),
        ..base.clone()
    };
    // Two rows a serve (lateral, height); the fit uses the rows of the fitting half.
    let fit_rows: Vec<usize> = serves
        .iter()
        .enumerate()
        .filter(|(_, s)| !s.held_out)
        .flat_map(|(i, _)| [2 * i, 2 * i + 1])
        .collect();
    let mut values: Vec<f64> = free.iter().map(|p| p.get(&base.surface)).collect();
    let before = contact_residuals(serves, base, threads);
    let mut r = stacked(&contact_residuals(serves, &model_with(&values), threads));
    let cost_of = |r: &[f64]| -> f64 {
        fit_rows
            .iter()
            .map(|&i| {
                let a = r[i].abs();
                if a <= HUBER_M {
                    0.5 * a * a
                } else {
                    HUBER_M * (a - 0.5 * HUBER_M)
                }
            })
            .sum()
    };
    let mut cost = cost_of(&r);
    let mut lambda = 1e-3;
    let mut iterations = 0;
    let mut columns: Vec<Vec<f64>> = Vec::new();
    for _ in 0..15 {
        columns = free
            .iter()
            .enumerate()
            .map(|(j, p)| {
                let mut probe = values.clone();
                let (lo, hi) = p.range();
                // Step inward at the upper bound, so the probe is not clamped back.
                let h = if values[j] + step(*p) > hi {
                    -step(*p)
                } else {
                    step(*p)
                };
                probe[j] = (values[j] + h).clamp(lo, hi);
                let rp = stacked(&contact_residuals(serves, &model_with(&probe), threads));
                rp.iter().zip(&r).map(|(a, b)| (a - b) / h).collect()
            })
            .collect();
        let weights: Vec<f64> = r.iter().map(|x| huber_weight(*x)).collect();
        iterations += 1;
        let mut improved = false;
        for _ in 0..6 {
            let Some(delta) = normal_step(&columns, &r, &weights, &fit_rows, lambda) else {
                lambda *= 10.0;
                continue;
            };
            let trial: Vec<f64> = free
                .iter()
                .zip(values.iter().zip(&delta))
                .map(|(p, (v, d))| {
                    let (lo, hi) = p.range();
                    (v + d).clamp(lo, hi)
                })
                .collect();
            let rt = stacked(&contact_residuals(serves, &model_with(&trial), threads));
            let trial_cost = cost_of(&rt);
            if trial_cost < cost {
                let gain = (cost - trial_cost) / cost.max(1e-300);
                (values, r, cost) = (trial, rt, trial_cost);
                lambda = (lambda / 3.0).max(1e-7);
                improved = gain > 1e-5;
                break;
            }
            lambda *= 4.0;
        }
        if !improved {
            break;
        }
    }
    // Bootstrap on the linearised problem: resample the fitting half's serves, take the
    // weighted Gauss–Newton step from the optimum, and read the spread of the answers.
    let weights: Vec<f64> = r.iter().map(|x| huber_weight(*x)).collect();
    let fit_serves: Vec<usize> = fit_rows.iter().step_by(2).map(|i| i / 2).collect();
    let mut rng = SplitMix64(0x5eed_cafe);
    let mut draws: Vec<Vec<f64>> = Vec::new();
    for _ in 0..bootstrap {
        let rows: Vec<usize> = (0..fit_serves.len())
            .map(|_| fit_serves[(rng.next() % fit_serves.len() as u64) as usize])
            .flat_map(|i| [2 * i, 2 * i + 1])
            .collect();
        if let Some(delta) = normal_step(&columns, &r, &weights, &rows, 0.0) {
            draws.push(values.iter().zip(&delta).map(|(v, d)| v + d).collect());
        }
    }
    let fitted = free
        .iter()
        .enumerate()
        .map(|(j, &param)| {
            let xs: Vec<f64> = draws.iter().map(|d| d[j]).collect();
            let mean = xs.iter().sum::<f64>() / xs.len().max(1) as f64;
            let var =
                xs.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (xs.len().max(2) - 1) as f64;
            let (lo, hi) = param.range();
            let span = hi - lo;
            Fitted {
                param,
                value: values[j],
                std_error: var.sqrt(),
                at_bound: values[j] <= lo + 1e-6 * span || values[j] >= hi - 1e-6 * span,
            }
        })
        .collect();
    let after: Vec<DVec2> = r.chunks(2).map(|c| DVec2::new(c[0], c[1])).collect();
    let half = |residuals: &[DVec2], held: bool| -> ContactErrors {
        let picked: Vec<DVec2> = residuals
            .iter()
            .zip(serves)
            .filter(|(r, s)| s.held_out == held && r.is_finite())
            .map(|(r, _)| *r)
            .collect();
        ContactErrors::of(&picked)
    };
    Ok(Calibration {
        surface: with_params(&base.surface, free, &values),
        fitted,
        serves_given: serves.len(),
        serves_used: serves.len(),
        fit_before: half(&before, false),
        fit_after: half(&after, false),
        held_before: half(&before, true),
        held_after: half(&after, true),
        iterations,
        bootstrap: draws.len(),
    })
}

/// A small, fixed-seed generator for the bootstrap (SplitMix64): the same resamples on every
/// run, so a calibration is reproducible.
struct SplitMix64(u64);

impl SplitMix64 {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }
}
