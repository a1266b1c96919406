//! The simulation thread under a burst of changes, as a slider drag sends them: the result
//! it ends on is the newest request's, and the burst is coalesced rather than queued.

use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Arc;
use std::time::Duration;

use spinlab::physics;
use spinlab::serve_file::NamedServe;
use spinlab::sim::SimThread;
use spinlab::ui::{Conditions, ServeEdit};

fn serve_at_kmh(speed_kmh: f64) -> NamedServe {
    let edit = ServeEdit {
        speed_mps: speed_kmh / 3.6,
        ..ServeEdit::default()
    };
    edit.to_named_serve(&Conditions::default())
}

#[test]
fn a_burst_of_changes_ends_on_the_latest_and_is_coalesced() {
    let notified = Arc::new(AtomicUsize::new(0));
    let counter = notified.clone();
    let mut sim = SimThread::spawn(move || {
        counter.fetch_add(1, Ordering::SeqCst);
    })
    .unwrap();
    // 200 drag steps from 150 to 209.7 km/h, five serves each (as with five serves shown).
    let requests = 200;
    let mut last_generation = 0;
    let mut last_serves = Vec::new();
    for i in 0..requests {
        let speed = 150.0 + 0.3 * i as f64;
        last_serves = (0..5).map(|k| serve_at_kmh(speed - k as f64)).collect();
        last_generation = sim.request(last_serves.clone());
    }
    let result = sim
        .wait_for(last_generation, Duration::from_secs(60))
        .expect("the latest result arrives");
    assert_eq!(result.generation, last_generation);
    for (serve, got) in last_serves.iter().zip(&result.serves) {
        let direct = physics::simulate(&serve.spec, &serve.model).unwrap();
        // Bit-identical: the physics is deterministic and the thread adds nothing.
        assert_eq!(got.trajectory.as_ref().unwrap(), &direct);
    }
    // Nothing newer is pending, and the UI's non-blocking poll sees nothing stale later.
    assert!(sim.latest().is_none());
    let simulated = notified.load(Ordering::SeqCst);
    // Each set takes milliseconds to simulate and the 200 sends take microseconds, so the
    // thread simulates the first set, then only the newest: far fewer than 200 sets.
    assert!(
        simulated < requests / 4,
        "{simulated} of {requests} sets simulated: the burst was not coalesced"
    );
}

#[test]
fn the_latest_poll_never_blocks() {
    let mut sim = SimThread::spawn(|| {}).unwrap();
    let start = std::time::Instant::now();
    let generation = sim.request(vec![serve_at_kmh(190.0)]);
    let _ = sim.latest();
    // Sending and polling return at once even though the simulation takes longer.
    assert!(start.elapsed() < Duration::from_millis(200));
    assert!(sim.wait_for(generation, Duration::from_secs(30)).is_some());
}
