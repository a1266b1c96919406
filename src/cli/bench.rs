//! `spinlab bench`: throughput figures for the README, as text or JSON.

use std::time::Duration;

use clap::Args;

use spinlab::analysis::sweep::SweepSteps;
use spinlab::analysis::window::{default_threads, DEFAULT_GRID};
use spinlab::bench::{
    batch_serves_per_second, machine_description, serves_per_second, variations, window_map_ms,
};
use spinlab::physics::{Model, LANES};
use spinlab::serve_file::presets;

/// Flags of `spinlab bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print a JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Seconds to spend on each figure (the median of five windows).
    #[arg(long, default_value_t = 1.0, value_parser = seconds, allow_hyphen_values = true)]
    pub seconds: f64,
    /// Also time the renderer: a 1280×720 frame with five trails, the figures for scale and
    /// MSAA, and a whole three-serve snapshot.
    #[arg(long)]
    pub render: bool,
    /// With --render: MSAA samples of the timed frame, 1 or 4 (default 4 where the adapter
    /// supports it; the figure names the samples used).
    #[arg(long, value_parser = msaa_samples, requires = "render")]
    pub msaa: Option<u32>,
}

fn msaa_samples(text: &str) -> Result<u32, String> {
    match text {
        "1" => Ok(1),
        "4" => Ok(4),
        _ => Err(format!("'{text}': accepted 1 or 4 samples")),
    }
}

fn seconds(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(s) if (0.01..=60.0).contains(&s) => Ok(s),
        _ => Err(format!("'{text}': accepted 0.01 to 60 seconds")),
    }
}

const SERVE: &str = "64 variations of the flat preset (speed ±5 %, topspin ±20 %) to the second bounce, dt = 1 ms, one thread";

const MAP: &str = "spinlab service-window --preset flat: 201x201 launches to the first bounce and their calls, with the covering range and the aim's margin, RK4 10 ms with events located in the step";

pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    let flat = presets::serve("flat")?;
    let budget = Duration::from_secs_f64(args.seconds);
    let set = variations(&flat.spec, 64);
    let validated = batch_serves_per_second(&set, &Model::validated(), budget)?;
    let seed = batch_serves_per_second(&set, &Model::seed(), budget)?;
    let validated_alone = serves_per_second(&flat.spec, &Model::validated(), budget)?;
    let seed_alone = serves_per_second(&flat.spec, &Model::seed(), budget)?;
    let map = window_map_ms(
        &flat.spec,
        &Model::validated(),
        DEFAULT_GRID,
        default_threads(),
        budget,
        true,
    )?;
    let map_full = window_map_ms(
        &flat.spec,
        &Model::validated(),
        DEFAULT_GRID,
        default_threads(),
        budget,
        false,
    )?;
    let (full_map, adaptive_map) = spinlab::bench::map_alone_ms(
        &flat.spec,
        &Model::validated(),
        DEFAULT_GRID,
        default_threads(),
        budget,
    )?;
    let scatter = spinlab::bench::scatter_ms(
        &flat.spec,
        &Model::validated(),
        10_000,
        default_threads(),
        budget,
    )?;
    let sweep = spinlab::bench::sweep_101_ms(default_threads(), budget, SweepSteps::AsSimulated)?;
    // The window's panel: its analysis thread leaves a core to the frames.
    let panel_threads = default_threads().saturating_sub(1).max(1);
    let sweep_panel = spinlab::bench::sweep_101_ms(panel_threads, budget, SweepSteps::Fast)?;
    let (fit_per_s, fit_serves) = spinlab::bench::fit_serves_per_second(default_threads(), budget);
    const MATCH_SERVES: usize = 200;
    let import_ms = spinlab::bench::import_match_ms(MATCH_SERVES, budget)
        .map_err(|e| anyhow::anyhow!("import benchmark: {e}"))?;
    let machine = machine_description();
    let vectors = spinlab::physics::vector_path();
    let features = spinlab::bench::cpu_features();
    let render = args
        .render
        .then(|| spinlab::snapshot::bench::render_benchmark([1280, 720], 5, args.msaa))
        .transpose()?;
    if args.json {
        let mut object = serde_json::json!({
            "machine": machine,
            "threads": 1,
            "lanes": LANES,
            "vector_path": vectors.name,
            "vector_f64_lanes": vectors.f64_lanes,
            "cpu_features": features,
            "serve": SERVE,
            "serves_per_s_validated": validated.serves_per_s,
            "serves_per_s_seed": seed.serves_per_s,
            "serves_per_s_validated_one_at_a_time": validated_alone.serves_per_s,
            "serves_per_s_seed_one_at_a_time": seed_alone.serves_per_s,
            "best_window_serves_per_s_validated": validated.best_serves_per_s,
            "best_window_serves_per_s_seed": seed.best_serves_per_s,
            "samples_per_serve_validated": validated.samples_per_serve,
            "samples_per_serve_seed": seed.samples_per_serve,
            "window_map_201_ms": map.median_ms,
            "window_map_201_full_ms": map_full.median_ms,
            "scatter_10k_ms": scatter.median_ms,
            "sweep_101_ms": sweep.median_ms,
            "sweep_101_window_panel_ms": sweep_panel.median_ms,
            "sweep_101_window_panel_threads": sweep_panel.threads,
            "map_201_full_ms": full_map.median_ms,
            "map_201_adaptive_ms": adaptive_map.median_ms,
            "window_map_201_min_ms": map.min_ms,
            "window_map_threads": map.threads,
            "window_map": MAP,
            "window_map_201_is": "the service window with its map flown along the boundaries (the window panel's); window_map_201_full_ms flies every launch (spinlab service-window); map_201_*_ms time the map alone",
            "fit_serves_per_s": fit_per_s,
            "fit_serves": fit_serves,
            "fit_threads": default_threads(),
            "import_match_ms": import_ms,
            "import_match_serves": MATCH_SERVES,
        });
        if let Some(r) = &render {
            object["render_frame_ms_median"] = r.render_frame_ms_median.into();
            object["render_frame_moving_ms_median"] = r.render_frame_moving_ms_median.into();
            object["render_court_reused"] = r.court_reused.into();
            object["snapshot_ms"] = r.snapshot_ms.into();
            object["adapter"] = r.adapter.clone().into();
            object["render_msaa_samples"] = r.msaa_samples.into();
        }
        say!("{}", serde_json::to_string_pretty(&object)?)?;
    } else {
        say!("machine: {machine}")?;
        say!(
            "vectors: {} ({} f64 lanes per operation); CPU features: {features}",
            vectors.name,
            vectors.f64_lanes
        )?;
        say!("{SERVE}")?;
        for (name, batched, alone) in [
            ("validated", validated, validated_alone),
            ("seed", seed, seed_alone),
        ] {
            say!(
                "{name:<9} model: {:>8.0} serves/s in batches of {LANES} lanes (fastest window {:.0}), {:>8.0} one at a time ({} samples per serve)",
                batched.serves_per_s, batched.best_serves_per_s, alone.serves_per_s, batched.samples_per_serve
            )?;
        }
        say!(
            "service window: {:.1} ms median ({:.1} ms fastest, {} runs) on {} threads, the map flown along its boundaries as the window's panel flies it; {:.1} ms with every launch flown as `spinlab service-window` does: {MAP}",
            map.median_ms,
            map.min_ms,
            map.runs,
            map.threads,
            map_full.median_ms
        )?;
        say!(
            "its 201x201 map alone: {:.1} ms median with every launch flown, {:.1} ms adaptive (only the boundaries flown; the same calls)",
            full_map.median_ms,
            adaptive_map.median_ms
        )?;
        say!(
            "scatter: {:.1} ms median for 10,000 launches around the flat serve (spinlab scatter's default spread) on {} threads",
            scatter.median_ms,
            scatter.threads
        )?;
        say!(
            "sweep: {:.1} ms median for 101x101 cells (flat, speed x topspin, net clearance; dt 1 ms to the first bounce) on {} threads",
            sweep.median_ms,
            sweep.threads
        )?;
        say!(
            "sweep panel: {:.1} ms median for the same 101x101 cells as the window's Sweep panel flies them (RK4 10 ms, events located in the step) on {} thread(s)",
            sweep_panel.median_ms,
            sweep_panel.threads
        )?;
        say!(
            "fit: {fit_per_s:.0} tracked serves/s (launch fitted to net and bounce; {fit_serves} serves of the validation sample, {} threads)",
            default_threads()
        )?;
        say!(
            "import: {import_ms:.0} ms for a {MATCH_SERVES}-serve match (read, every serve fitted, a set made; {} threads)",
            default_threads()
        )?;
        if let Some(r) = &render {
            let court = if r.court_reused {
                "court drawn once"
            } else {
                "court drawn every frame"
            };
            say!(
                "render: {:.1} ms median replay frame, camera still ({court}); {:.1} ms with the camera turning (1280x720, 5 trails, {}x MSAA), snapshot {:.0} ms, on {}",
                r.render_frame_ms_median, r.render_frame_moving_ms_median, r.msaa_samples, r.snapshot_ms, r.adapter
            )?;
        }
    }
    Ok(())
}
