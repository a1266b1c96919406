//! No heap allocation per step: a simulation allocates a fixed handful of times (the sample
//! buffer, the bounce list), however long the ball flies.

use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

use spinlab::physics::{simulate_batch, simulate_with, Model, SimOptions};
use spinlab::serve_file::presets;

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards to the system allocator unchanged; only counts calls.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_for(preset: &str, model: &Model, options: &SimOptions) -> (usize, usize) {
    let serve = presets::serve(preset).unwrap();
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let t = simulate_with(&serve.spec, model, options).unwrap();
    let count = ALLOCATIONS.load(Ordering::Relaxed) - before;
    (count, t.samples.len())
}

/// Allocations of a batch of `serves` variations of `preset` (as `spinlab bench` times), and
/// the samples of its first serve.
fn batch_allocations_for(
    preset: &str,
    serves: usize,
    model: &Model,
    options: &SimOptions,
) -> (usize, usize) {
    let serve = presets::serve(preset).unwrap();
    let set = spinlab::bench::variations(&serve.spec, serves);
    let before = ALLOCATIONS.load(Ordering::Relaxed);
    let batch = simulate_batch(&set, model, options);
    let count = ALLOCATIONS.load(Ordering::Relaxed) - before;
    let first = batch[0].as_ref().map_or(0, |t| t.samples.len());
    (count, first)
}

#[test]
fn allocations_do_not_grow_with_the_number_of_steps() {
    // This test binary runs one test, so no other thread allocates meanwhile.
    for model in [Model::validated(), Model::seed()] {
        for record_steps in [false, true] {
            let options = SimOptions {
                record_steps,
                ..SimOptions::default()
            };
            let coarse = Model {
                dt_s: 4e-3,
                ..model.clone()
            };
            let (few, steps_few) = allocations_for("flat", &coarse, &options);
            let (many, steps_many) = allocations_for("flat", &model, &options);
            if record_steps {
                assert!(
                    steps_many > 3 * steps_few,
                    "{steps_many} vs {steps_few} samples"
                );
            }
            // The sample buffer is reserved once for about 1.2 s of flight; a serve that flies
            // longer grows it a few times (amortized doubling), never once per step.
            assert!(
                many <= few + 3,
                "{:?} record_steps={record_steps}: {many} allocations vs {few}",
                model.stepping
            );
            assert!(many <= 8, "{many} allocations for {steps_many} samples");

            // A batch (the lanes' own bookkeeping included) allocates a few times per serve (195
            // for 64 serves when written), not per step: at most one buffer growth per serve.
            let serves = 64;
            let (few, steps_few) = batch_allocations_for("flat", serves, &coarse, &options);
            let (many, steps_many) = batch_allocations_for("flat", serves, &model, &options);
            if record_steps {
                assert!(steps_many > 3 * steps_few, "{steps_many} vs {steps_few}");
            }
            assert!(
                many <= few + serves,
                "{:?} record_steps={record_steps}: batch {many} allocations vs {few}",
                model.stepping
            );
            assert!(
                many <= 4 * serves,
                "batch: {many} allocations for {serves} serves"
            );
        }
    }
}
