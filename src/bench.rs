//! Throughput measurements behind `spinlab bench` (single thread, wall clock).

use std::time::{Duration, Instant};

use crate::physics::{simulate, simulate_batch, Launch, Model, ServeSpec, SimError, SimOptions};

/// The result of timing one model.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct Throughput {
    /// Serves simulated per second of wall time (the median window).
    pub serves_per_s: f64,
    /// The fastest window's rate: another process taking the core only ever slows a window,
    /// so the gap to the median shows how much the machine was shared while it ran.
    pub best_serves_per_s: f64,
    /// Serves simulated.
    pub serves: u64,
    /// Samples per serve (steps plus events).
    pub samples_per_serve: usize,
}

/// How many timing windows a figure is the median of (robust to another process taking the
/// core for a moment).
pub const WINDOWS: usize = 5;

/// The median and the fastest rate over [`WINDOWS`] windows of `budget / WINDOWS` each, and
/// the serves run.
fn median_rate(
    budget: Duration,
    mut run_once: impl FnMut() -> Result<u64, SimError>,
) -> Result<(f64, f64, u64), SimError> {
    let window = budget / WINDOWS as u32;
    let mut rates = Vec::with_capacity(WINDOWS);
    let mut total = 0;
    for _ in 0..WINDOWS {
        let start = Instant::now();
        let mut serves = 0u64;
        while start.elapsed() < window || serves == 0 {
            serves += run_once()?;
        }
        rates.push(serves as f64 / start.elapsed().as_secs_f64());
        total += serves;
    }
    rates.sort_by(f64::total_cmp);
    Ok((rates[WINDOWS / 2], rates[WINDOWS - 1], total))
}

/// Simulates `spec` under `model` one serve at a time for about `budget` and reports the
/// median rate.
pub fn serves_per_second(
    spec: &ServeSpec,
    model: &Model,
    budget: Duration,
) -> Result<Throughput, SimError> {
    // Warm up caches and the branch predictor.
    let warm = simulate(spec, model)?;
    let (serves_per_s, best_serves_per_s, serves) = median_rate(budget, || {
        for _ in 0..16 {
            std::hint::black_box(simulate(spec, model)?);
        }
        Ok(16)
    })?;
    Ok(Throughput {
        serves_per_s,
        best_serves_per_s,
        serves,
        samples_per_serve: warm.samples.len(),
    })
}

/// `count` variations of `spec` (speed ±5 %, spin ±20 %), as a serve set or sweep has.
pub fn variations(spec: &ServeSpec, count: usize) -> Vec<ServeSpec> {
    (0..count)
        .map(|i| {
            let f = if count > 1 {
                i as f64 / (count - 1) as f64 - 0.5
            } else {
                0.0
            };
            let mut s = spec.clone();
            if let Launch::Angles(a) = &mut s.launch {
                a.speed_mps *= 1.0 + 0.1 * f;
                a.topspin_rad_s *= 1.0 + 0.4 * f;
            }
            s
        })
        .collect()
}

/// Simulates `specs` as batches (several serves interleaved on this one thread) for about
/// `budget` and reports the median rate.
pub fn batch_serves_per_second(
    specs: &[ServeSpec],
    model: &Model,
    budget: Duration,
) -> Result<Throughput, SimError> {
    let options = SimOptions::default();
    let warm = simulate_batch(specs, model, &options);
    let samples_per_serve = match warm.first() {
        Some(Ok(t)) => t.samples.len(),
        Some(Err(e)) => return Err(e.clone()),
        None => 0,
    };
    let (serves_per_s, best_serves_per_s, serves) = median_rate(budget, || {
        std::hint::black_box(simulate_batch(specs, model, &options));
        Ok(specs.len() as u64)
    })?;
    Ok(Throughput {
        serves_per_s,
        best_serves_per_s,
        serves,
        samples_per_serve,
    })
}

/// A one-line description of this machine: CPU model and logical cores.
pub fn machine_description() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|info| {
            info.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| std::env::consts::ARCH.to_string());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    format!("{cpu}, {cores} logical cores, {}", std::env::consts::OS)
}

/// The vector features this processor reports that the batches' SIMD could use (x86: SSE2 to
/// AVX-512; aarch64: NEON), space-separated: with [`crate::physics::vector_path`], what a
/// batch figure was measured with.
pub fn cpu_features() -> String {
    let mut found: Vec<&str> = Vec::new();
    #[cfg(target_arch = "x86_64")]
    {
        macro_rules! probe {
            ($($name:tt),*) => {
                $(if std::arch::is_x86_feature_detected!($name) {
                    found.push($name);
                })*
            };
        }
        probe!("sse2", "sse4.2", "avx", "avx2", "fma", "avx512f", "avx512dq", "avx512vl");
    }
    #[cfg(target_arch = "aarch64")]
    if std::arch::is_aarch64_feature_detected!("neon") {
        found.push("neon");
    }
    if found.is_empty() {
        found.push("none");
    }
    found.join(" ")
}

/// Wall time of whole service-window computations.
#[derive(Clone, Copy, Debug, serde::Serialize)]
pub struct MapTiming {
    /// Median wall time of one computation (ms).
    pub median_ms: f64,
    /// Fastest one (ms).
    pub min_ms: f64,
    /// Computations timed.
    pub runs: usize,
    /// Worker threads each used.
    pub threads: usize,
}

/// Times `run` at least [`WINDOWS`] times and for about `budget` after one untimed run (which
/// warms the caches and the allocator's per-thread heaps); the median, the fastest, the count.
fn timed<T>(
    threads: usize,
    budget: Duration,
    mut run: impl FnMut() -> Result<T, SimError>,
) -> Result<MapTiming, SimError> {
    std::hint::black_box(run()?);
    let started = Instant::now();
    let mut times_ms = Vec::new();
    while times_ms.len() < WINDOWS || started.elapsed() < budget {
        let t = Instant::now();
        std::hint::black_box(run()?);
        times_ms.push(t.elapsed().as_secs_f64() * 1e3);
    }
    times_ms.sort_by(f64::total_cmp);
    Ok(MapTiming {
        median_ms: times_ms[times_ms.len() / 2],
        min_ms: times_ms[0],
        runs: times_ms.len(),
        threads,
    })
}

/// Times `service_window` of `spec` on an `n`×`n` grid, start to finish (covering range, map,
/// margin around the aim), at least [`WINDOWS`] times and for about `budget`; the median.
/// `adaptive`: the window's own, `service_window_adaptive` (the map flown along its
/// boundaries).
pub fn window_map_ms(
    spec: &ServeSpec,
    model: &Model,
    n: usize,
    threads: usize,
    budget: Duration,
    adaptive: bool,
) -> Result<MapTiming, SimError> {
    use crate::analysis::window::{service_window, service_window_adaptive};
    let window = if adaptive {
        service_window_adaptive
    } else {
        service_window
    };
    timed(threads, budget, || window(spec, model, n, threads))
}

/// Times the map alone of `spec`'s service window on its own covering `n`×`n` grid: the
/// full map (every launch flown) and the adaptive one (only the boundaries,
/// [`crate::analysis::window::compute_map_adaptive`]), alternately, at least [`WINDOWS`]
/// times each and for about `budget`; their medians, full then adaptive.
pub fn map_alone_ms(
    spec: &ServeSpec,
    model: &Model,
    n: usize,
    threads: usize,
    budget: Duration,
) -> Result<(MapTiming, MapTiming), SimError> {
    use crate::analysis::watch::Unwatched;
    use crate::analysis::window::{compute_map, compute_map_adaptive, service_window, sweep_model};
    let grid = service_window(spec, model, n, threads)?.map.grid;
    let fast = sweep_model(model);
    let (position_m, angles) = (spec.position_m, spec.launch.angles());
    let full = || compute_map(position_m, angles, &fast, grid, threads);
    let adaptive = || compute_map_adaptive(position_m, angles, &fast, grid, threads, &Unwatched);
    std::hint::black_box((full()?, adaptive()?));
    let started = Instant::now();
    let (mut full_ms, mut adaptive_ms) = (Vec::new(), Vec::new());
    while full_ms.len() < WINDOWS || started.elapsed() < budget {
        let t = Instant::now();
        std::hint::black_box(full()?);
        full_ms.push(t.elapsed().as_secs_f64() * 1e3);
        let t = Instant::now();
        std::hint::black_box(adaptive()?);
        adaptive_ms.push(t.elapsed().as_secs_f64() * 1e3);
    }
    let timing = |mut times: Vec<f64>| {
        times.sort_by(f64::total_cmp);
        MapTiming {
            median_ms: times[times.len() / 2],
            min_ms: times[0],
            runs: times.len(),
            threads,
        }
    };
    Ok((timing(full_ms), timing(adaptive_ms)))
}

/// Times `spinlab scatter`'s work: `samples` launches around `spec` (the command's default
/// spread), flown and summed up on `threads` threads, at least [`WINDOWS`] times and for
/// about `budget`; the median.
pub fn scatter_ms(
    spec: &ServeSpec,
    model: &Model,
    samples: usize,
    threads: usize,
    budget: Duration,
) -> Result<MapTiming, SimError> {
    use crate::analysis::scatter::{scatter, ScatterSpread};
    let spread = ScatterSpread {
        elevation_deg: 0.3,
        azimuth_deg: 0.5,
        speed_kmh: 3.0,
        spin_rpm: 200.0,
    };
    timed(threads, budget, || {
        scatter(spec, model, &spread, samples, 1, threads)
    })
}

/// Times `spinlab sweep --preset flat --x speed_kmh=150:230:101 --y topspin_rpm=0:4000:101
/// --output net_clearance_m`'s work (10,201 paths, each to its first bounce; `steps`: at
/// dt 1 ms as the command flies them, or the window panel's faster model) on `threads`
/// threads, at least [`WINDOWS`] times and for about `budget`; the median.
pub fn sweep_101_ms(
    threads: usize,
    budget: Duration,
    steps: crate::analysis::sweep::SweepSteps,
) -> Result<MapTiming, SimError> {
    use crate::analysis::sweep::{sweep_with, SweepAxis, SweepOutput};
    let layers = [crate::serve_file::presets::layer("flat").map_err(|e| {
        SimError::Input(crate::physics::InputError::new(
            "preset",
            "flat",
            e.to_string(),
        ))
    })?];
    let axis = |key: &str, lo: f64, hi: f64| SweepAxis {
        key: key.into(),
        lo,
        hi,
        steps: 101,
    };
    let (x, y) = (
        axis("speed_kmh", 150.0, 230.0),
        axis("topspin_rpm", 0.0, 4000.0),
    );
    let run = || {
        sweep_with(&layers, &x, &y, SweepOutput::NetClearanceM, threads, steps).map_err(|e| match e
        {
            crate::analysis::sweep::SweepError::Sim(e) => e,
            other => SimError::Input(crate::physics::InputError::new(
                "sweep",
                "",
                other.to_string(),
            )),
        })
    };
    timed(threads, budget, run)
}

/// Tracked serves reconstructed per second (`spinlab fit`'s work: each launch fitted to its
/// net crossing and bounce), on `threads` threads, over the validation sample's 800 serves;
/// the best of as many passes as fit in `budget` (at least one).
pub fn fit_serves_per_second(threads: usize, budget: Duration) -> (f64, usize) {
    use crate::analysis::calibrate::reconstruct;
    use crate::tracking::CourtKind;
    use crate::validation::tracked::sample;
    let mut serves = sample(CourtKind::Hard);
    serves.extend(sample(CourtKind::Clay));
    let model = Model::validated();
    let started = Instant::now();
    let mut best: f64 = 0.0;
    while best == 0.0 || started.elapsed() < budget {
        let t = Instant::now();
        std::hint::black_box(reconstruct(&serves, &model, threads));
        best = best.max(serves.len() as f64 / t.elapsed().as_secs_f64());
    }
    (best, serves.len())
}

/// Importing a tracked match of `serves` serves (`spinlab import courtvision`'s work: the
/// file read, every serve fitted to its net crossing and bounce and made a set serve), on
/// every core: the median of as many runs as fit in `budget` (at least three), ms. The match
/// is the first `serves` serves of the validation sample (AO 2020, hard court).
pub fn import_match_ms(serves: usize, budget: Duration) -> Result<f64, crate::import::ImportError> {
    use crate::analysis::watch::Unwatched;
    let sample = crate::validation::tracked::SAMPLE;
    let mut lines = sample.lines();
    let header = lines.next().unwrap_or_default();
    let rows: Vec<&str> = lines.take(serves).collect();
    let text = std::iter::once(header)
        .chain(rows)
        .collect::<Vec<_>>()
        .join("\n");
    let choice = crate::import::Choice::default();
    let started = Instant::now();
    let mut runs = Vec::new();
    while runs.len() < 3 || started.elapsed() < budget {
        let t = Instant::now();
        std::hint::black_box(crate::import::import(&text, "match", &choice, &Unwatched)?);
        runs.push(t.elapsed().as_secs_f64() * 1e3);
    }
    runs.sort_by(f64::total_cmp);
    Ok(runs[runs.len() / 2])
}
