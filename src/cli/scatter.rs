//! `spinlab scatter`: how often a serve goes in when its launch varies a little.

use std::time::Instant;

use clap::Args;

use super::ServeArgs;
use spinlab::analysis::scatter::{scatter, ScatterSpread, SAMPLES_RANGE, SIGMA_MAX};
use spinlab::analysis::window::{default_threads, Outcome};

fn samples(text: &str) -> Result<usize, String> {
    let (lo, hi) = SAMPLES_RANGE;
    super::whole_number(text, lo as u32, hi as u32, " samples").map(|n| n as usize)
}

/// A spread from 0 to `max` in `unit` (one standard deviation).
fn sigma(text: &str, max: f64, unit: &str) -> Result<f64, String> {
    match text.trim().parse::<f64>() {
        Ok(v) if (0.0..=max).contains(&v) => Ok(v),
        _ => Err(format!(
            "'{text}': accepted 0 to {max}{unit} (one standard deviation)"
        )),
    }
}

/// Flags of `spinlab scatter`.
#[derive(Args, Debug)]
pub struct ScatterArgs {
    #[command(flatten)]
    pub serve: ServeArgs,
    /// Launches to sample (10 to 1,000,000).
    #[arg(short = 'n', long = "samples", value_name = "N", default_value_t = 10_000,
          value_parser = samples, allow_hyphen_values = true)]
    pub samples: usize,
    /// Spread of the elevation, one standard deviation (0 to 5 °).
    #[arg(long, value_name = "DEG", default_value_t = 0.3, allow_hyphen_values = true,
          value_parser = |t: &str| sigma(t, SIGMA_MAX.elevation_deg, " °"))]
    pub sigma_elevation_deg: f64,
    /// Spread of the azimuth (0 to 10 °).
    #[arg(long, value_name = "DEG", default_value_t = 0.5, allow_hyphen_values = true,
          value_parser = |t: &str| sigma(t, SIGMA_MAX.azimuth_deg, " °"))]
    pub sigma_azimuth_deg: f64,
    /// Spread of the launch speed (0 to 30 km/h).
    #[arg(long, value_name = "KMH", default_value_t = 3.0, allow_hyphen_values = true,
          value_parser = |t: &str| sigma(t, SIGMA_MAX.speed_kmh, " km/h"))]
    pub sigma_speed_kmh: f64,
    /// Spread of each of topspin, sidespin and gyro spin, independently (0 to 2000 rpm).
    #[arg(long, value_name = "RPM", default_value_t = 200.0, allow_hyphen_values = true,
          value_parser = |t: &str| sigma(t, SIGMA_MAX.spin_rpm, " rpm"))]
    pub sigma_spin_rpm: f64,
    /// The seed of the samples: the same seed gives the same samples and the same answer.
    #[arg(long, value_name = "N", default_value_t = 1)]
    pub seed: u64,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
}

pub fn run(args: &ScatterArgs) -> anyhow::Result<()> {
    let serve = args.serve.single()?;
    let spread = ScatterSpread {
        elevation_deg: args.sigma_elevation_deg,
        azimuth_deg: args.sigma_azimuth_deg,
        speed_kmh: args.sigma_speed_kmh,
        spin_rpm: args.sigma_spin_rpm,
    };
    spread.check().map_err(super::usage)?;
    let threads = default_threads();
    let started = Instant::now();
    let result = scatter(
        &serve.spec,
        &serve.model,
        &spread,
        args.samples,
        args.seed,
        threads,
    )?;
    let compute_ms = started.elapsed().as_secs_f64() * 1e3;
    if args.json {
        let mut object = serde_json::to_value(&result)?;
        object["serve"] = serve.name.clone().into();
        object["compute_ms"] = compute_ms.into();
        object["threads"] = threads.into();
        object["outcomes"] = serde_json::json!(Outcome::ALL.map(Outcome::name));
        say!("{}", serde_json::to_string_pretty(&object)?)?;
        return Ok(());
    }
    let share = |k: usize| 100.0 * result.counts[k] as f64 / result.samples as f64;
    say!(
        "{}: {} launches around the serve (σ elevation {}°, azimuth {}°, speed {} km/h, each spin {} rpm; seed {})",
        serve.name,
        result.samples,
        spread.elevation_deg,
        spread.azimuth_deg,
        spread.speed_kmh,
        spread.spin_rpm,
        result.seed
    )?;
    say!(
        "  in {:.1} % (95 % interval {:.1}–{:.1} %), long {:.1} %, wide {:.1} %, net {:.1} %",
        share(0),
        100.0 * result.in_share_95[0],
        100.0 * result.in_share_95[1],
        share(1),
        share(2),
        share(3)
    )?;
    if let Some(e) = result.landing {
        say!(
            "  landing: mean ({:.2}, {:.2}) m; 95 % ellipse {:.2} × {:.2} m (semi-axes), long axis {:+.1}° from +x",
            e.centre_m[0],
            e.centre_m[1],
            e.semi_axes_m[0],
            e.semi_axes_m[1],
            e.angle_deg
        )?;
    }
    say!("  {compute_ms:.0} ms on {threads} threads (the service window's sweep model)")?;
    Ok(())
}
