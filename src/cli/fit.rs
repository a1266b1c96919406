//! `spinlab fit`: reconstructs tracked serves (the launch that passes through Hawk-Eye's
//! points), from flags or from every row of a CourtVision CSV file.

use std::path::PathBuf;

use clap::Args;
use glam::DVec3;
use serde::Serialize;
use spinlab::bounded_read::{read_text, TRACKING_FILE_MAX_BYTES};

use super::usage;
use spinlab::analysis::fit::{fit, return_residual, Fit, FitTarget};
use spinlab::analysis::fit_many::fit_all;
use spinlab::analysis::watch::Unwatched;
use spinlab::physics::{Model, Surface};
use spinlab::serve_file::ModelLayer;
use spinlab::serve_file::{resolve, ServeLayer};
use spinlab::tracking::{courtvision, TrackedServe};

use spinlab::analysis::fit::FOUND_M;

fn vec3(text: &str) -> Result<[f64; 3], String> {
    super::serve_args::numbers::<3>(text, "X,Y,Z")
}

/// Flags of `spinlab fit`.
#[derive(Args, Debug)]
pub struct FitArgs {
    /// A CourtVision CSV file (Hawk-Eye's frame, read by column name); every row is fitted.
    #[arg(long, value_name = "FILE.csv", conflicts_with_all = ["impact", "speed_kmh"])]
    pub csv: Option<PathBuf>,
    /// With --csv: only the row whose point id is this (the `point` / `point_ID` column).
    #[arg(long, value_name = "ID", requires = "csv")]
    pub point: Option<String>,
    /// With --csv: fit at most this many serves (the first N usable rows).
    #[arg(long, value_name = "N", requires = "csv", value_parser = |t: &str| super::whole_number(t, 1, 1_000_000, ""))]
    pub limit: Option<u32>,
    /// Ball centre at the racket's impact, m (our frame: x right, y down the court, z up).
    #[arg(long, value_name = "X,Y,Z", value_parser = vec3, allow_hyphen_values = true, required_unless_present = "csv")]
    pub impact: Option<[f64; 3]>,
    /// Radar speed, km/h (the launch speed).
    #[arg(
        long,
        value_name = "V",
        allow_hyphen_values = true,
        required_unless_present = "csv"
    )]
    pub speed_kmh: Option<f64>,
    /// Ball centre at the net plane, m (its x and z; y is the net's 11.885).
    #[arg(long = "net", value_name = "X,Y,Z", value_parser = vec3, allow_hyphen_values = true)]
    pub net_m: Option<[f64; 3]>,
    /// Ball centre at the first bounce, m (its x and y).
    #[arg(long = "bounce-at", value_name = "X,Y,Z", value_parser = vec3, allow_hyphen_values = true)]
    pub bounce_m: Option<[f64; 3]>,
    /// Ball centre at the returner's contact, m (its x and z at its y); adds gyro spin.
    #[arg(long = "return", value_name = "X,Y,Z", value_parser = vec3, allow_hyphen_values = true)]
    pub return_m: Option<[f64; 3]>,
    /// Leave the returner's contact out of the fit (from a file: fit to net and bounce only,
    /// and report how far the path after the bounce passes from the contact).
    #[arg(long)]
    pub before_bounce: bool,
    #[command(flatten)]
    pub model: ModelLayer,
    /// Print JSON.
    #[arg(long)]
    pub json: bool,
}

/// One serve's answer.
#[derive(Serialize)]
struct Report {
    id: String,
    surface: String,
    elevation_deg: f64,
    azimuth_deg: f64,
    topspin_rpm: f64,
    sidespin_rpm: f64,
    gyro_rpm: f64,
    unknowns: usize,
    /// (simulated − tracked) in mm: net [x, z], bounce [x, y], return [x, z].
    net_residual_mm: Option<[f64; 2]>,
    bounce_residual_mm: Option<[f64; 2]>,
    return_residual_mm: Option<[f64; 2]>,
    iterations: usize,
    determined: bool,
    found: bool,
}

#[derive(Serialize)]
struct Failure {
    id: String,
    reason: String,
}

fn mm(v: Option<glam::DVec2>) -> Option<[f64; 2]> {
    v.map(|r| [r.x * 1e3, r.y * 1e3])
}

fn report(id: &str, surface: &str, fit: &Fit) -> Report {
    let rpm = 30.0 / std::f64::consts::PI;
    Report {
        id: id.to_owned(),
        surface: surface.to_owned(),
        elevation_deg: fit.launch.elevation_rad.to_degrees(),
        azimuth_deg: fit.launch.azimuth_rad.to_degrees(),
        topspin_rpm: fit.launch.topspin_rad_s * rpm,
        sidespin_rpm: fit.launch.sidespin_rad_s * rpm,
        gyro_rpm: fit.launch.gyro_rad_s * rpm,
        unknowns: fit.unknowns,
        net_residual_mm: mm(fit.residuals.net_m),
        bounce_residual_mm: mm(fit.residuals.bounce_m),
        return_residual_mm: mm(fit.residuals.return_m),
        iterations: fit.iterations,
        determined: fit.determined,
        found: fit.consistent,
    }
}

/// The model of a serve: the flags over the validated model, on the serve's own court unless
/// `--surface` (or a custom surface) is given.
fn model_for(args: &FitArgs, serve: Option<&TrackedServe>) -> anyhow::Result<Model> {
    let mut layer = args.model.given_flags()?.unwrap_or_default();
    let custom = layer.mu.is_some() || layer.e_y.is_some() || layer.e_x.is_some();
    if layer.surface.is_none() && !custom {
        if let Some(court) = serve.and_then(|s| s.court) {
            layer.surface = Some(court.preset());
        }
    }
    let serve_layer = ServeLayer {
        speed_kmh: Some(100.0),
        model: Some(layer),
        ..Default::default()
    };
    Ok(resolve(&[serve_layer])?.model)
}

fn surface_name(model: &Model) -> String {
    let s: &Surface = &model.surface;
    s.name.clone()
}

fn print_one(r: &Report) -> anyhow::Result<()> {
    say!(
        "{}: elevation {:.3}°, azimuth {:.3}°, topspin {:.0} rpm, sidespin {:.0} rpm, gyro {:.0} rpm{}",
        r.id,
        r.elevation_deg,
        r.azimuth_deg,
        r.topspin_rpm,
        r.sidespin_rpm,
        r.gyro_rpm,
        if r.unknowns < 5 { " (not fitted)" } else { "" }
    )?;
    let pair = |name: &str, axes: &str, v: Option<[f64; 2]>| {
        v.map(|[a, b]| format!("{name} {} {a:+.1} {} {b:+.1}", &axes[..1], &axes[1..]))
    };
    let parts: Vec<String> = [
        pair("net", "xz", r.net_residual_mm),
        pair("bounce", "xy", r.bounce_residual_mm),
        pair("return", "xz", r.return_residual_mm),
    ]
    .into_iter()
    .flatten()
    .collect();
    say!(
        "  residuals (mm, simulated − tracked): {}; {} iterations; {}; surface {}",
        parts.join("; "),
        r.iterations,
        if r.determined {
            "determined"
        } else {
            "not determined (too few points for the unknowns)"
        },
        r.surface
    )
}

fn check_speed(speed_kmh: f64) -> anyhow::Result<()> {
    let (lo, hi) = spinlab::serve_file::accepted::SPEED_KMH;
    if !(lo..=hi).contains(&speed_kmh) {
        return Err(usage(format!(
            "--speed-kmh {speed_kmh}: out of range; accepted {lo} to {hi} km/h"
        )));
    }
    Ok(())
}

/// Refuses a point outside `ranges` (m, per axis) with a message naming the flag.
fn check_point(flag: &str, p: [f64; 3], ranges: [(f64, f64); 3]) -> anyhow::Result<()> {
    match spinlab::tracking::point_out_of_range(flag, p, ranges) {
        Some(why) => Err(usage(why)),
        None => Ok(()),
    }
}

pub fn run(args: &FitArgs) -> anyhow::Result<()> {
    match &args.csv {
        Some(path) => run_file(args, path),
        None => run_flags(args),
    }
}

fn run_flags(args: &FitArgs) -> anyhow::Result<()> {
    let (Some(impact), Some(speed_kmh)) = (args.impact, args.speed_kmh) else {
        return Err(usage("--impact and --speed-kmh are required without --csv"));
    };
    check_speed(speed_kmh)?;
    check_point("--impact", impact, spinlab::tracking::IMPACT_RANGES_M)?;
    for (flag, point) in [
        ("--net", args.net_m),
        ("--bounce-at", args.bounce_m),
        ("--return", args.return_m),
    ] {
        if let Some(p) = point {
            check_point(flag, p, spinlab::tracking::POINT_RANGES_M)?;
        }
    }
    let target = FitTarget {
        impact_m: DVec3::from(impact),
        speed_mps: speed_kmh / 3.6,
        net_m: args.net_m.map(DVec3::from),
        bounce_m: args.bounce_m.map(DVec3::from),
        return_m: args
            .return_m
            .map(DVec3::from)
            .filter(|_| !args.before_bounce),
    };
    let model = model_for(args, None)?;
    let mut fitted = fit(&target, &model).map_err(|e| anyhow::anyhow!("cannot fit: {e}"))?;
    if let (true, Some(r)) = (args.before_bounce, args.return_m) {
        fitted.residuals.return_m =
            return_residual(&fitted, target.impact_m, DVec3::from(r), &model).ok();
    }
    let r = report("serve", &surface_name(&model), &fitted);
    if args.json {
        say!("{}", serde_json::to_string_pretty(&r)?)?;
    } else {
        print_one(&r)?;
    }
    if !r.found {
        anyhow::bail!(
            "the points are inconsistent with a serve from this impact at {speed_kmh} km/h: the closest path misses them by {:.0} mm",
            fitted.residuals.worst_m() * 1e3
        );
    }
    Ok(())
}

fn run_file(args: &FitArgs, path: &std::path::Path) -> anyhow::Result<()> {
    let text = read_text(path, TRACKING_FILE_MAX_BYTES)
        .map_err(|e| usage(format!("--csv {}: {e}", path.display())))?;
    let source = path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let read = courtvision::read(text.as_bytes(), &source)
        .map_err(|e| usage(format!("--csv {}: {e}", path.display())))?;
    let mut serves: Vec<TrackedServe> = read.serves;
    if let Some(point) = &args.point {
        serves.retain(|s| s.id.rsplit('/').next() == Some(point.as_str()));
        if serves.is_empty() {
            return Err(usage(format!(
                "--point {point}: no serve of {} has that point id",
                path.display()
            )));
        }
    }
    if let Some(limit) = args.limit {
        serves.truncate(limit as usize);
    }
    let models: Vec<Model> = serves
        .iter()
        .map(|s| model_for(args, Some(s)))
        .collect::<anyhow::Result<_>>()?;
    let outcomes = fit_all(&serves, &models, args.before_bounce, &Unwatched);
    let mut reports = Vec::new();
    let mut failures: Vec<Failure> = read
        .skipped
        .iter()
        .map(|s| Failure {
            id: s.id.clone(),
            reason: s.why(),
        })
        .collect();
    for ((serve, model), outcome) in serves.iter().zip(&models).zip(outcomes) {
        match outcome {
            Ok(f) => reports.push(report(&serve.id, &surface_name(model), &f)),
            Err(e) => failures.push(Failure {
                id: serve.id.clone(),
                reason: e,
            }),
        }
    }
    let found = reports.iter().filter(|r| r.found).count();
    if args.json {
        #[derive(Serialize)]
        struct All<'a> {
            serves: &'a [Report],
            not_fitted: &'a [Failure],
            found: usize,
        }
        say!(
            "{}",
            serde_json::to_string_pretty(&All {
                serves: &reports,
                not_fitted: &failures,
                found,
            })?
        )?;
    } else {
        for r in &reports {
            print_one(r)?;
        }
        for f in &failures {
            say!("{}: not fitted: {}", f.id, f.reason)?;
        }
        say!(
            "{} serves fitted, {found} of them through their points (net and bounce within {:.0} mm; with a return contact, every point within 3 times its uncertainty: {:.0} mm at the bounce, {:.0} mm at the net, {:.0} mm at the return); {} rows not fitted",
            reports.len(),
            FOUND_M * 1e3,
            spinlab::analysis::fit::BOUNCE_SIGMA_M * 3e3,
            spinlab::analysis::fit::NET_SIGMA_M * 3e3,
            spinlab::analysis::fit::RETURN_SIGMA_M * 3e3,
            failures.len()
        )?;
    }
    Ok(())
}
