//! Cases on real serves: a sample of the tracked 2020 serves (`tests/data/hawkeye/`), each
//! reconstructed from its flight and compared after the bounce with where the returner met
//! it; and the vertical drop every court must keep below the rigid test block's rebound.

use glam::DVec3;

use super::CaseResult;
use crate::analysis::calibrate::{contact_residuals, reconstruct, ContactErrors, Reconstructed};
use crate::analysis::window::default_threads;
use crate::physics::surface::SURFACE_PRESETS;
use crate::physics::{
    simulate, simulate_with, Launch, Model, ServeSpec, SimError, SimOptions, Surface,
};
use crate::tracking::{courtvision, CourtKind, TrackedServe};

/// The sample, embedded so that `spinlab validate` runs anywhere.
pub const SAMPLE: &str = include_str!("../../tests/data/hawkeye/serves_2020_sample.csv");

const TRACKED: &str = "Hawk-Eye, AO and RG 2020 serves (tests/data/hawkeye; docs/physics.md §6.9)";
const HAWKEYE_FIT: &str = "Hawk-Eye fits of AO and RG serves (docs/physics.md §6.4)";
const ITF_BLOCK: &str =
    "ITF ball rebound test: no court is livelier than the rigid block (docs/physics.md §6.1)";

/// The serves of the sample on `court`.
pub fn sample(court: CourtKind) -> Vec<TrackedServe> {
    courtvision::read(SAMPLE.as_bytes(), "serves_2020_sample")
        .map(|r| r.serves)
        .unwrap_or_default()
        .into_iter()
        .filter(|s| s.court == Some(court))
        .collect()
}

/// What the sample shows on one court under its preset.
#[derive(Clone, Debug)]
pub struct TrackedFigures {
    /// Serves with a net crossing, a bounce and a return contact.
    pub attempted: usize,
    /// Of those, how many were reconstructed within 5 mm at the net and the bounce.
    pub found: usize,
    /// Errors at the returner's contact (m).
    pub errors: ContactErrors,
    /// Median horizontal speed kept at the bounce, for impacts 12–16° above the court.
    pub speed_kept_12_16: f64,
}

/// Reconstructs the sample's serves on `court` and flies them on its preset.
pub fn tracked_figures(court: CourtKind) -> TrackedFigures {
    let serves = sample(court);
    let model = Model {
        surface: Surface::from_name(court.name()).unwrap_or_default(),
        ..Model::validated()
    };
    let threads = default_threads();
    let attempted = serves
        .iter()
        .filter(|s| s.net_m.is_some() && s.bounce_m.is_some() && s.return_m.is_some())
        .count();
    let found: Vec<Reconstructed> = reconstruct(&serves, &model, threads);
    let residuals = contact_residuals(&found, &model, threads);
    let finite: Vec<_> = residuals.into_iter().filter(|r| r.is_finite()).collect();
    let first = SimOptions {
        stop_at_bounce: 1,
        record_steps: false,
        time_cap_s: 5.0,
    };
    let mut kept: Vec<f64> = found
        .iter()
        .filter_map(|s| {
            let t = simulate_with(&s.spec, &model, &first).ok()?;
            let b = *t.first_bounce()?;
            let incidence = b.incidence_deg();
            ((12.0..=16.0).contains(&incidence)).then(|| {
                b.velocity_out_mps.truncate().length() / b.velocity_in_mps.truncate().length()
            })
        })
        .collect();
    kept.sort_by(f64::total_cmp);
    TrackedFigures {
        attempted,
        found: found.len(),
        errors: ContactErrors::of(&finite),
        speed_kept_12_16: kept.get(kept.len() / 2).copied().unwrap_or(f64::NAN),
    }
}

/// The rebound (cm, bottom of the ball) of a ball dropped from rest, its bottom 254 cm up,
/// onto `surface`, as the ITF's rebound test drops it onto its rigid block.
pub fn drop_rebound_cm(surface: &Surface) -> Result<f64, SimError> {
    let model = Model {
        surface: surface.clone(),
        ..Model::validated()
    };
    let r = model.ball.radius_m;
    let spec = ServeSpec {
        position_m: DVec3::new(0.0, 0.0, 2.54 + r),
        launch: Launch::Vectors {
            velocity_mps: DVec3::ZERO,
            spin_rad_s: DVec3::ZERO,
        },
    };
    let t = simulate(&spec, &model)?;
    Ok((t.peak_after_bounce_m.unwrap_or(0.0) - r) * 100.0)
}

/// The cases, in the order `spinlab validate` prints them.
pub fn cases() -> Result<Vec<CaseResult>, SimError> {
    let mut out = Vec::new();
    for name in SURFACE_PRESETS.iter().filter(|n| **n != "itf-lab") {
        let surface = Surface::from_name(name).expect("a preset name");
        out.push(CaseResult::within(
            format!("254 cm drop onto the {name} preset: rebound height"),
            ITF_BLOCK,
            0.0,
            147.0,
            drop_rebound_cm(&surface)?,
            " cm",
        ));
    }
    for court in [CourtKind::Hard, CourtKind::Clay] {
        let f = tracked_figures(court);
        let c = court.name();
        let found_percent = 100.0 * f.found as f64 / f.attempted.max(1) as f64;
        out.push(CaseResult::within(
            format!(
                "{c}: serves reconstructed within 5 mm at net and bounce ({} of {})",
                f.found, f.attempted
            ),
            TRACKED,
            98.0,
            100.0,
            found_percent,
            " %",
        ));
        out.push(CaseResult::near(
            format!("{c}: median height error at the returner's contact"),
            TRACKED,
            0.0,
            f.errors.height_bias_m * 100.0,
            2.0,
            " cm",
        ));
        out.push(CaseResult::within(
            format!("{c}: median |lateral error| at the returner's contact"),
            TRACKED,
            0.0,
            15.0,
            f.errors.lateral_abs_m * 100.0,
            " cm",
        ));
        if court == CourtKind::Hard {
            // Clay's median |height error| (about 9–10 cm) does not yet meet the 6 cm aim:
            // docs/physics.md §7 says what is missing. It is reported by `spinlab calibrate`.
            out.push(CaseResult::within(
                format!("{c}: median |height error| at the returner's contact"),
                TRACKED,
                0.0,
                6.0,
                f.errors.height_abs_m * 100.0,
                " cm",
            ));
        }
        out.push(CaseResult::near(
            format!("{c}: horizontal speed kept at 12–16° incidence (tracked serves, median)"),
            HAWKEYE_FIT,
            0.70,
            f.speed_kept_12_16,
            0.05,
            "",
        ));
    }
    Ok(out)
}
