//! Many tracked serves fitted at once, split across the machine's cores: `spinlab fit --csv`,
//! `spinlab import` and the window's import all fly them this way.

use crate::physics::Model;
use crate::tracking::TrackedServe;

use super::fit::{fit, return_residual, Fit, FitTarget};
use super::parallel::parallel;
use super::watch::Watch;

/// Fits every serve under its model (`models[i]` for `serves[i]`), in order. With
/// `before_bounce` the fit uses the net crossing and the bounce only and then reports how far
/// the path passes from the return contact (a check of the bounce model). `watch` hears one
/// launch per serve fitted and may stop the work: the serves not yet fitted then say so.
pub fn fit_all(
    serves: &[TrackedServe],
    models: &[Model],
    before_bounce: bool,
    watch: &dyn Watch,
) -> Vec<Result<Fit, String>> {
    watch.expect(serves.len() as u64);
    let work: Vec<(&TrackedServe, &Model)> = serves.iter().zip(models).collect();
    let threads = super::window::default_threads();
    parallel(&work, threads, |chunk| {
        chunk
            .iter()
            .map(|(serve, model)| {
                if watch.stop_asked() {
                    return Err(crate::physics::SimError::Stopped.to_string());
                }
                let fitted = fit_one(serve, model, before_bounce);
                watch.advance(1);
                fitted
            })
            .collect()
    })
}

fn fit_one(serve: &TrackedServe, model: &Model, before_bounce: bool) -> Result<Fit, String> {
    let target = if before_bounce {
        FitTarget::before_bounce(serve)
    } else {
        FitTarget::of(serve)
    };
    let mut fitted = fit(&target, model).map_err(|e| e.to_string())?;
    // Fitted without the return contact: report how far it passes.
    if let (true, Some(r)) = (before_bounce, serve.return_m) {
        fitted.residuals.return_m = return_residual(&fitted, serve.impact_m, r, model).ok();
    }
    Ok(fitted)
}
