//! `spinlab bench`: throughput figures for the README, as text or JSON.

use std::time::Duration;

use clap::Args;

use spinlab::bench::{machine_description, serves_per_second};
use spinlab::physics::Model;
use spinlab::serve_file::presets;

/// Flags of `spinlab bench`.
#[derive(Args, Debug)]
pub struct BenchArgs {
    /// Print a JSON object instead of text.
    #[arg(long)]
    pub json: bool,
    /// Seconds to spend on each figure.
    #[arg(long, default_value_t = 1.0, value_parser = seconds)]
    pub seconds: f64,
    /// Also time the renderer: a 1280×720 frame with five trails and MSAA, and a whole
    /// three-serve snapshot.
    #[arg(long)]
    pub render: bool,
}

fn seconds(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(s) if (0.01..=60.0).contains(&s) => Ok(s),
        _ => Err(format!("'{text}': accepted 0.01 to 60 seconds")),
    }
}

pub fn run(args: &BenchArgs) -> anyhow::Result<()> {
    let flat = presets::serve("flat")?;
    let budget = Duration::from_secs_f64(args.seconds);
    let validated = serves_per_second(&flat.spec, &Model::validated(), budget)?;
    let seed = serves_per_second(&flat.spec, &Model::seed(), budget)?;
    let machine = machine_description();
    let render = args
        .render
        .then(|| spinlab::snapshot::bench::render_benchmark([1280, 720], 5))
        .transpose()?;
    if args.json {
        let mut object = serde_json::json!({
            "machine": machine,
            "threads": 1,
            "serve": "flat preset to the second bounce, dt = 1 ms",
            "serves_per_s_validated": validated.serves_per_s,
            "serves_per_s_seed": seed.serves_per_s,
            "samples_per_serve_validated": validated.samples_per_serve,
            "samples_per_serve_seed": seed.samples_per_serve,
        });
        if let Some(r) = &render {
            object["render_frame_ms_median"] = r.render_frame_ms_median.into();
            object["snapshot_ms"] = r.snapshot_ms.into();
            object["adapter"] = r.adapter.clone().into();
        }
        println!("{}", serde_json::to_string_pretty(&object)?);
    } else {
        println!("machine: {machine}");
        println!("one thread, flat preset to the second bounce, dt = 1 ms");
        println!(
            "validated model: {:>9.0} serves/s ({} samples per serve)",
            validated.serves_per_s, validated.samples_per_serve
        );
        println!(
            "seed model:      {:>9.0} serves/s ({} samples per serve)",
            seed.serves_per_s, seed.samples_per_serve
        );
        if let Some(r) = &render {
            println!(
                "render: {:.1} ms median frame (1280x720, 5 trails, {}x MSAA), snapshot {:.0} ms, on {}",
                r.render_frame_ms_median, r.msaa_samples, r.snapshot_ms, r.adapter
            );
        }
    }
    Ok(())
}
