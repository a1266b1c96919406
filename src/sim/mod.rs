//! The simulation thread: the window sends it the edited set of serves, it simulates them
//! and publishes immutable [`Arc`] results.
//!
//! Requests are latest-wins: a burst of slider moves that arrives while a set is being
//! simulated is coalesced, and only the newest set is simulated next. The UI thread never
//! waits on this thread: it sends with [`SimThread::request`] (an unbounded channel, never
//! blocks) and picks up whatever has finished with [`SimThread::latest`] (never blocks). After
//! publishing, the thread calls the `notify` hook so the window can ask for a repaint.
//!
//! Depends on [`crate::physics`], [`crate::analysis`] and [`crate::serve_file`] only: no UI, no GPU.

use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::physics::{self, Trajectory};
use crate::serve_file::NamedServe;

pub mod analysis;
pub mod worker;

pub use worker::SpawnError;
use worker::Worker;

/// The thread's name, as debuggers and `top -H` show it.
pub const THREAD_NAME: &str = "spinlab-sim";

/// One serve's outcome.
#[derive(Clone, Debug)]
pub struct ServeResult {
    /// The serve's name.
    pub name: String,
    /// The simulated path, or why the serve could not be simulated.
    pub trajectory: Result<Trajectory, String>,
    /// The ball's true radius (m).
    pub ball_radius_m: f64,
}

/// The result of one request: every serve of the set, in the order sent.
#[derive(Clone, Debug)]
pub struct SimResult {
    /// The request's generation (increasing by one per [`SimThread::request`]).
    pub generation: u64,
    /// The serves, in the order of the request.
    pub serves: Vec<ServeResult>,
    /// How long simulating the set took (ms).
    pub compute_ms: f64,
}

impl SimResult {
    /// Simulates `serves` on the calling thread (what the thread does for each request; also
    /// used by headless callers and tests that want the same answer without a thread).
    pub fn compute(generation: u64, serves: &[NamedServe]) -> Self {
        Self::compute_reusing(generation, serves, None)
    }

    /// [`Self::compute`], taking each serve that is the same as one of `earlier`'s (the serves
    /// sent and the result they gave) from that result instead of flying it again: a slider
    /// dragged on one serve of an imported match flies that one serve, not all 150. The paths
    /// are the same bits either way (the simulation is deterministic).
    pub fn compute_reusing(
        generation: u64,
        serves: &[NamedServe],
        earlier: Option<(&[NamedServe], &SimResult)>,
    ) -> Self {
        let start = Instant::now();
        let reused = |i: usize, serve: &NamedServe| -> Option<ServeResult> {
            let (sent, result) = earlier?;
            let at = if sent.get(i) == Some(serve) {
                i
            } else {
                sent.iter().position(|s| s == serve)?
            };
            // (Equal serves have equal names: the result's name is this serve's.)
            result.serves.get(at).cloned()
        };
        let serves = serves
            .iter()
            .enumerate()
            .map(|(i, serve)| {
                reused(i, serve).unwrap_or_else(|| ServeResult {
                    name: serve.name.clone(),
                    trajectory: physics::simulate(&serve.spec, &serve.model)
                        .map_err(|e| e.to_string()),
                    ball_radius_m: serve.model.ball.radius_m,
                })
            })
            .collect();
        Self {
            generation,
            serves,
            compute_ms: start.elapsed().as_secs_f64() * 1e3,
        }
    }
}

struct Job {
    generation: u64,
    serves: Vec<NamedServe>,
}

/// The simulation thread: latest wins, only the newest set of a burst is simulated.
pub struct SimThread {
    worker: Worker<Job, Arc<SimResult>>,
    next_generation: u64,
}

impl SimThread {
    /// Starts the thread; `notify` runs on it after each result is published (the window
    /// passes a hook that wakes its event loop).
    pub fn spawn(notify: impl Fn() + Send + 'static) -> Result<Self, SpawnError> {
        // The serves last simulated and their result, for the next request to reuse.
        let mut last: Option<(Vec<NamedServe>, Arc<SimResult>)> = None;
        let worker = Worker::spawn(
            THREAD_NAME,
            "simulation",
            notify,
            move |batch: Vec<Job>, publish| {
                // Latest wins: whatever queued up behind the newest is dropped.
                if let Some(job) = batch.into_iter().last() {
                    let earlier = last.as_ref().map(|(s, r)| (s.as_slice(), r.as_ref()));
                    let result = Arc::new(SimResult::compute_reusing(
                        job.generation,
                        &job.serves,
                        earlier,
                    ));
                    publish(Arc::clone(&result));
                    last = Some((job.serves, result));
                }
            },
        )?;
        Ok(Self {
            worker,
            next_generation: 1,
        })
    }

    /// Asks for `serves` to be simulated; returns the request's generation. Never blocks.
    pub fn request(&mut self, serves: Vec<NamedServe>) -> u64 {
        let generation = self.next_generation;
        self.next_generation += 1;
        self.worker.send(Job { generation, serves });
        generation
    }

    /// The newest result published since the last call, if any. Never blocks.
    pub fn latest(&self) -> Option<Arc<SimResult>> {
        self.worker.poll().pop()
    }

    /// Waits up to `timeout` for the result of `generation` (or a later one). For tests
    /// and headless callers only: the window never calls it.
    pub fn wait_for(&self, generation: u64, timeout: Duration) -> Option<Arc<SimResult>> {
        self.worker.wait_for(generation, timeout, |r| r.generation)
    }

    /// Why the thread stopped, once it has ([`Worker::failure`]): results will not update.
    /// Reported once; `None` while the thread runs.
    pub fn failure(&mut self) -> Option<String> {
        self.worker
            .failure()
            .map(|why| format!("{why}: paths will not update; save your set and restart"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_result_reused_from_the_last_request_is_the_same_as_one_flown_again() {
        let flat = crate::serve_file::presets::serve("flat").unwrap();
        let kick = crate::serve_file::presets::serve("kick").unwrap();
        let slice = crate::serve_file::presets::serve("slice").unwrap();
        let first = vec![flat.clone(), kick.clone()];
        let earlier = SimResult::compute(1, &first);
        // The kick moved to the front, the flat serve replaced by the slice.
        let second = vec![kick, slice];
        let reused = SimResult::compute_reusing(2, &second, Some((&first, &earlier)));
        let fresh = SimResult::compute(2, &second);
        for (a, b) in reused.serves.iter().zip(&fresh.serves) {
            assert_eq!(a.name, b.name);
            assert_eq!(a.trajectory, b.trajectory);
        }
        assert_eq!(reused.serves[0].trajectory, earlier.serves[1].trajectory);
    }

    #[test]
    fn quit_ends_the_thread_on_drop() {
        let mut sim = SimThread::spawn(|| {}).unwrap();
        let generation = sim.request(Vec::new());
        let result = sim.wait_for(generation, Duration::from_secs(5)).unwrap();
        assert!(result.serves.is_empty());
        drop(sim); // joins: the test would hang if Quit were ignored
    }

    #[test]
    fn a_running_worker_is_not_reported() {
        let mut sim = SimThread::spawn(|| {}).unwrap();
        assert_eq!(sim.failure(), None);
    }
}
