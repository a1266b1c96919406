//! A fixed amount of batch work, for profiling with `perf stat` / `perf record` (a program,
//! not a check): `cargo bench --bench batch_work`, or the binary it builds under
//! `target/release/deps/`, with `SPINLAB_WORK_MODEL=seed|validated` and
//! `SPINLAB_WORK_BATCHES=N` (batches of the 64 serves `spinlab bench` times) and
//! `SPINLAB_WORK_SET=N` (N serves per batch instead: how the samples' memory weighs).

use std::time::Instant;

use spinlab::physics::{simulate_batch, Model, SimOptions};
use spinlab::serve_file::presets;

#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    let model = match std::env::var("SPINLAB_WORK_MODEL").as_deref() {
        Ok("validated") => Model::validated(),
        _ => Model::seed(),
    };
    let batches: usize = std::env::var("SPINLAB_WORK_BATCHES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(200);
    let flat = presets::serve("flat").expect("shipped preset");
    let serves: usize = std::env::var("SPINLAB_WORK_SET")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(64);
    let set = spinlab::bench::variations(&flat.spec, serves);
    let options = SimOptions {
        // SPINLAB_WORK_EVENTS_ONLY=1: keep only the events (to see what recording costs).
        record_steps: std::env::var_os("SPINLAB_WORK_EVENTS_ONLY").is_none(),
        ..SimOptions::default()
    };
    std::hint::black_box(simulate_batch(&set, &model, &options));
    let start = Instant::now();
    for _ in 0..batches {
        std::hint::black_box(simulate_batch(std::hint::black_box(&set), &model, &options));
    }
    let s = start.elapsed().as_secs_f64();
    println!(
        "{:?}: {} serves in {s:.3} s: {:.0} serves/s",
        model.aero,
        batches * set.len(),
        (batches * set.len()) as f64 / s
    );
}
