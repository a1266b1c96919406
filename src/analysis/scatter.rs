//! The consistency of a serve: how often it goes in when the toss and swing vary a little.
//! Launches are sampled around the serve (normal distributions of elevation, azimuth, speed
//! and each spin about the serve's own values, drawn from ChaCha8 with a seed, so a seed
//! always gives the same samples), flown to the first bounce on the service window's sweep
//! model ([`super::window::sweep_model`]: validated RK4 at 10 ms with the events located in
//! the step, or the seed model's own stepping) and called. Reported: the share in with its
//! 95 % Wilson interval, the shares long, wide and net, and the landing ellipse (mean and the
//! 95 % ellipse of the landing points' covariance).

use glam::DVec2;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rand_distr::{Distribution, Normal};
use serde::Serialize;

use super::window::{sweep_model, Outcome};
use crate::physics::{
    simulate_batch, Launch, LaunchAngles, Model, ServeSpec, SimError, SimOptions,
};

/// Samples a scatter may draw.
pub const SAMPLES_RANGE: (usize, usize) = (10, 1_000_000);

/// Accepted spreads (one standard deviation), each from 0: elevation and azimuth (degrees),
/// speed (km/h), spin (rpm).
pub const SIGMA_MAX: ScatterSpread = ScatterSpread {
    elevation_deg: 5.0,
    azimuth_deg: 10.0,
    speed_kmh: 30.0,
    spin_rpm: 2000.0,
};

/// The χ² quantile of two degrees of freedom at 95 %: the 95 % ellipse of a 2-D normal.
const CHI2_2_95: f64 = 5.991_464_547_107_979;

/// How much each launch input varies: one standard deviation, each about the serve's own.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct ScatterSpread {
    /// Elevation (degrees).
    pub elevation_deg: f64,
    /// Azimuth (degrees).
    pub azimuth_deg: f64,
    /// Launch speed (km/h).
    pub speed_kmh: f64,
    /// Each of topspin, sidespin and gyro spin, independently (rpm).
    pub spin_rpm: f64,
}

impl ScatterSpread {
    /// `Err` naming the first spread outside 0 to its [`SIGMA_MAX`].
    pub fn check(&self) -> Result<(), String> {
        let fields = [
            (
                "sigma-elevation-deg",
                self.elevation_deg,
                SIGMA_MAX.elevation_deg,
                "°",
            ),
            (
                "sigma-azimuth-deg",
                self.azimuth_deg,
                SIGMA_MAX.azimuth_deg,
                "°",
            ),
            (
                "sigma-speed-kmh",
                self.speed_kmh,
                SIGMA_MAX.speed_kmh,
                " km/h",
            ),
            ("sigma-spin-rpm", self.spin_rpm, SIGMA_MAX.spin_rpm, " rpm"),
        ];
        for (name, value, max, unit) in fields {
            if !(0.0..=max).contains(&value) {
                return Err(format!(
                    "--{name} {value}: out of range; accepted 0 to {max}{unit}"
                ));
            }
        }
        Ok(())
    }
}

/// Where a sample's first bounce touched the court (`None`: it never landed), and its call.
pub type Landing = (Option<DVec2>, Outcome);

/// The 95 % ellipse of the landing points.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct LandingEllipse {
    /// Mean landing point (m).
    pub centre_m: [f64; 2],
    /// Semi-axes of the 95 % ellipse, the longer first (m).
    pub semi_axes_m: [f64; 2],
    /// Direction of the longer axis from +x toward +y (degrees, −90 to 90).
    pub angle_deg: f64,
}

/// What the samples did.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Scatter {
    /// Samples flown.
    pub samples: usize,
    /// The seed of the samples.
    pub seed: u64,
    /// The spread sampled.
    pub spread: ScatterSpread,
    /// How many went in, long, wide and into the net, in [`Outcome::ALL`] order.
    pub counts: [usize; 4],
    /// Share in (0 to 1).
    pub in_share: f64,
    /// Its 95 % Wilson interval.
    pub in_share_95: [f64; 2],
    /// The landing points' ellipse (of those that landed), if at least three did.
    pub landing: Option<LandingEllipse>,
    /// Every sample's landing point and outcome, in the order drawn (for the window's cloud).
    #[serde(skip)]
    pub points: Vec<Landing>,
}

/// The 95 % Wilson score interval of `k` successes in `n` trials.
pub fn wilson_95(k: usize, n: usize) -> [f64; 2] {
    if n == 0 {
        return [0.0, 1.0];
    }
    let z = 1.959_963_984_540_054;
    let (n, p) = (n as f64, k as f64 / n as f64);
    let centre = (p + z * z / (2.0 * n)) / (1.0 + z * z / n);
    let half = z / (1.0 + z * z / n) * (p * (1.0 - p) / n + z * z / (4.0 * n * n)).sqrt();
    // At the ends the interval reaches 0 or 1 exactly (rounding would leave 1 − 1e-16).
    let lo = if k == 0 {
        0.0
    } else {
        (centre - half).max(0.0)
    };
    let hi = if k as f64 == n {
        1.0
    } else {
        (centre + half).min(1.0)
    };
    [lo, hi]
}

/// The launches of a scatter: `n` samples around `angles` with `spread`, from `seed`.
pub fn sample_launches(
    angles: LaunchAngles,
    spread: &ScatterSpread,
    n: usize,
    seed: u64,
) -> Vec<LaunchAngles> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    // A zero spread is a normal of width 0: the value itself.
    let normal = |sigma: f64| {
        Normal::new(0.0, sigma).unwrap_or_else(|_| Normal::new(0.0, 0.0).expect("width 0"))
    };
    let (el, az) = (normal(spread.elevation_deg), normal(spread.azimuth_deg));
    let speed = normal(spread.speed_kmh / 3.6);
    let spin = normal(crate::physics::units::rpm_to_rad_s(spread.spin_rpm));
    (0..n)
        .map(|_| LaunchAngles {
            elevation_rad: angles.elevation_rad + el.sample(&mut rng).to_radians(),
            azimuth_rad: angles.azimuth_rad + az.sample(&mut rng).to_radians(),
            speed_mps: (angles.speed_mps + speed.sample(&mut rng)).max(0.1),
            topspin_rad_s: angles.topspin_rad_s + spin.sample(&mut rng),
            sidespin_rad_s: angles.sidespin_rad_s + spin.sample(&mut rng),
            gyro_rad_s: angles.gyro_rad_s + spin.sample(&mut rng),
        })
        .collect()
}

/// Flies `n` launches sampled around `spec` with `spread` (from `seed`) under `model`'s sweep
/// model on `threads` threads, and sums up what they did.
pub fn scatter(
    spec: &ServeSpec,
    model: &Model,
    spread: &ScatterSpread,
    n: usize,
    seed: u64,
    threads: usize,
) -> Result<Scatter, SimError> {
    spec.check()?;
    model.check()?;
    let fast = sweep_model(model);
    let launches = sample_launches(spec.launch.angles(), spread, n, seed);
    let options = SimOptions {
        stop_at_bounce: 1,
        record_steps: false,
        time_cap_s: 10.0,
    };
    let points: Vec<Landing> = super::parallel::parallel(&launches, threads, |part| {
        let mut out = Vec::with_capacity(part.len());
        for batch in part.chunks(16 * crate::physics::LANES) {
            let specs: Vec<ServeSpec> = batch
                .iter()
                .map(|a| ServeSpec {
                    position_m: spec.position_m,
                    launch: Launch::Angles(*a),
                })
                .collect();
            out.extend(
                simulate_batch(&specs, &fast, &options)
                    .into_iter()
                    .map(|r| {
                        r.map(|t| {
                            (
                                t.first_bounce().map(|b| b.position_m.truncate()),
                                Outcome::of(&t.call),
                            )
                        })
                    }),
            );
        }
        out
    })
    .into_iter()
    .collect::<Result<_, SimError>>()?;
    let mut counts = [0usize; 4];
    for (_, outcome) in &points {
        let k = Outcome::ALL.iter().position(|o| o == outcome).unwrap_or(0);
        counts[k] += 1;
    }
    let landed: Vec<DVec2> = points.iter().filter_map(|(p, _)| *p).collect();
    Ok(Scatter {
        samples: n,
        seed,
        spread: *spread,
        counts,
        in_share: counts[0] as f64 / n as f64,
        in_share_95: wilson_95(counts[0], n),
        landing: ellipse(&landed),
        points,
    })
}

/// The mean and 95 % ellipse of `points` (three at least).
fn ellipse(points: &[DVec2]) -> Option<LandingEllipse> {
    if points.len() < 3 {
        return None;
    }
    let n = points.len() as f64;
    let mean = points.iter().copied().sum::<DVec2>() / n;
    let (mut sxx, mut syy, mut sxy) = (0.0, 0.0, 0.0);
    for p in points {
        let d = *p - mean;
        sxx += d.x * d.x;
        syy += d.y * d.y;
        sxy += d.x * d.y;
    }
    let (sxx, syy, sxy) = (sxx / (n - 1.0), syy / (n - 1.0), sxy / (n - 1.0));
    // The covariance's eigenvalues and the larger one's direction.
    let half_trace = 0.5 * (sxx + syy);
    let root = (0.25 * (sxx - syy).powi(2) + sxy * sxy).sqrt();
    let (big, small) = (half_trace + root, (half_trace - root).max(0.0));
    let angle = 0.5 * (2.0 * sxy).atan2(sxx - syy);
    Some(LandingEllipse {
        centre_m: [mean.x, mean.y],
        semi_axes_m: [(CHI2_2_95 * big).sqrt(), (CHI2_2_95 * small).sqrt()],
        angle_deg: angle.to_degrees(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_wilson_interval_is_the_published_one() {
        // 81 of 263 (Wilson 1927's method, as in Newcombe 1998's example 1): 0.2553–0.3662.
        let [lo, hi] = wilson_95(81, 263);
        assert!(
            (lo - 0.2553).abs() < 5e-4 && (hi - 0.3662).abs() < 5e-4,
            "{lo} {hi}"
        );
        assert_eq!(wilson_95(0, 0), [0.0, 1.0]);
    }

    #[test]
    fn an_ellipse_of_points_on_a_tilted_line_points_along_it() {
        let points: Vec<DVec2> = (0..100)
            .map(|i| {
                let t = i as f64 / 10.0 - 5.0;
                DVec2::new(t, t) + DVec2::new(0.01 * (i % 3) as f64, -0.01 * (i % 3) as f64)
            })
            .collect();
        let e = ellipse(&points).expect("an ellipse");
        assert!((e.angle_deg - 45.0).abs() < 0.5, "{}", e.angle_deg);
        assert!(e.semi_axes_m[0] > 10.0 * e.semi_axes_m[1]);
    }
}
