//! Physics benchmarks (divan): one serve to the second bounce, alone and as a batch, under the
//! validated and seed models. `cargo bench --bench physics`; `spinlab bench` prints the same
//! figures as serves per second.

use spinlab::physics::{simulate, simulate_batch, Model, SimOptions};
use spinlab::serve_file::presets;

#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

fn main() {
    divan::main();
}

#[divan::bench(args = ["validated", "seed"])]
fn one_serve_to_second_bounce(bencher: divan::Bencher, model: &str) {
    let flat = presets::serve("flat").expect("shipped preset");
    let model = if model == "seed" {
        Model::seed()
    } else {
        Model::validated()
    };
    bencher.bench(|| simulate(divan::black_box(&flat.spec), &model));
}

#[divan::bench(args = ["validated", "seed"])]
fn batch_of_64_serves(bencher: divan::Bencher, model: &str) {
    let flat = presets::serve("flat").expect("shipped preset");
    let set = spinlab::bench::variations(&flat.spec, 64);
    let model = if model == "seed" {
        Model::seed()
    } else {
        Model::validated()
    };
    bencher
        .counter(divan::counter::ItemsCount::new(set.len()))
        .bench(|| simulate_batch(divan::black_box(&set), &model, &SimOptions::default()));
}
