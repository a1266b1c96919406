//! The analysis thread: the window's service-window maps, sweeps over two inputs, launch
//! scatters and click-to-aim solves.
//!
//! Same rules as the simulation thread: requests are latest-wins per kind (a burst of slider
//! moves leaves only the newest map to compute; a newer click replaces an older one), the UI
//! thread never waits (sends never block, [`AnalysisThread::poll`] never blocks), and after
//! publishing the thread calls `notify` so the window repaints. An aim is answered before a
//! map, since a click wants its answer now. The map is computed with
//! [`crate::analysis::window::service_window_adaptive`] on all but one core (one at least), leaving a
//! core to the window's frames.
//!
//! Depends on `analysis`, `physics` and `serve_file` only: no UI, no GPU.

use std::sync::Arc;
use std::time::{Duration, Instant};

use glam::DVec2;

use super::worker::{SpawnError, Worker};

use crate::analysis::aim::{solve_aim, AimSolution};
use crate::analysis::scatter::{scatter, Scatter, ScatterSpread};
use crate::analysis::sweep::{sweep_with, Sweep, SweepAxis, SweepOutput, SweepSteps};
use crate::analysis::window::{default_threads, service_window_adaptive, ServiceWindow};
use crate::serve_file::{NamedServe, ServeLayer};

/// The thread's name.
pub const THREAD_NAME: &str = "spinlab-analysis";

/// How close a click-to-aim solve must land (m).
pub const AIM_TOLERANCE_M: f64 = 1e-4;

/// A finished service-window map.
#[derive(Clone, Debug)]
pub struct WindowResult {
    /// The request's generation.
    pub generation: u64,
    /// The serve it is for, as sent.
    pub serve: NamedServe,
    /// The window, or why it could not be computed.
    pub window: Result<ServiceWindow, String>,
    /// Wall time of the computation (ms).
    pub compute_ms: f64,
}

/// A finished aim.
#[derive(Clone, Debug)]
pub struct AimResult {
    /// The request's generation.
    pub generation: u64,
    /// The serve it is for, as sent.
    pub serve: NamedServe,
    /// The point clicked on the court (m).
    pub target_m: DVec2,
    /// The solution, or why there is none.
    pub solution: Result<AimSolution, String>,
}

/// What a sweep is asked for: the serve (as a serve file's layer, which the axes' keys
/// are set on top of), its two axes and the output read off each cell.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRequest {
    /// The serve.
    pub layer: ServeLayer,
    /// The input varied across.
    pub x: SweepAxis,
    /// The input varied up.
    pub y: SweepAxis,
    /// What each cell reads.
    pub output: SweepOutput,
}

/// A finished sweep (the window's panel flies it with the faster model, [`SweepSteps::Fast`]).
#[derive(Clone, Debug)]
pub struct SweepResult {
    /// The request's generation.
    pub generation: u64,
    /// What was asked.
    pub request: SweepRequest,
    /// The sweep, or why it could not be made.
    pub sweep: Result<Sweep, String>,
    /// Wall time of the computation (ms).
    pub compute_ms: f64,
}

/// What a scatter is asked for.
#[derive(Clone, Debug, PartialEq)]
pub struct ScatterRequest {
    /// The serve sampled around.
    pub serve: NamedServe,
    /// How much its launch varies.
    pub spread: ScatterSpread,
    /// Launches sampled.
    pub samples: usize,
    /// The samples' seed.
    pub seed: u64,
}

/// A finished scatter.
#[derive(Clone, Debug)]
pub struct ScatterResult {
    /// The request's generation.
    pub generation: u64,
    /// What was asked.
    pub request: ScatterRequest,
    /// What the samples did, or why they could not be flown.
    pub scatter: Result<Scatter, String>,
    /// Wall time of the computation (ms).
    pub compute_ms: f64,
}

/// What the thread publishes.
#[derive(Clone, Debug)]
pub enum AnalysisResult {
    /// A map.
    Window(Arc<WindowResult>),
    /// An aim.
    Aim(Arc<AimResult>),
    /// A sweep.
    Sweep(Arc<SweepResult>),
    /// A scatter.
    Scatter(Arc<ScatterResult>),
}

enum Command {
    Window {
        generation: u64,
        serve: NamedServe,
        grid: usize,
    },
    Aim {
        generation: u64,
        serve: NamedServe,
        target_m: DVec2,
    },
    Sweep {
        generation: u64,
        request: Box<SweepRequest>,
    },
    Scatter {
        generation: u64,
        request: ScatterRequest,
    },
}

/// The analysis thread: latest wins per kind, an aim before a map.
pub struct AnalysisThread {
    worker: Worker<Command, AnalysisResult>,
    next_generation: u64,
}

impl AnalysisThread {
    /// Starts the thread; `notify` runs on it after each result is published.
    pub fn spawn(notify: impl Fn() + Send + 'static) -> Result<Self, SpawnError> {
        let threads = default_threads().saturating_sub(1).max(1);
        let mut lowered = false;
        let worker = Worker::spawn(THREAD_NAME, "analysis", notify, move |batch, publish| {
            if !std::mem::replace(&mut lowered, true) {
                lower_priority();
            }
            answer(batch, threads, publish);
        })?;
        Ok(Self {
            worker,
            next_generation: 1,
        })
    }

    fn send(&mut self, make: impl FnOnce(u64) -> Command) -> u64 {
        let generation = self.next_generation;
        self.next_generation += 1;
        self.worker.send(make(generation));
        generation
    }

    /// Asks for the service window of `serve` on a `grid`×`grid` map. Never blocks.
    pub fn request_window(&mut self, serve: NamedServe, grid: usize) -> u64 {
        self.send(|generation| Command::Window {
            generation,
            serve,
            grid,
        })
    }

    /// Asks for the launch that lands `serve` on `target_m`. Never blocks.
    pub fn request_aim(&mut self, serve: NamedServe, target_m: DVec2) -> u64 {
        self.send(|generation| Command::Aim {
            generation,
            serve,
            target_m,
        })
    }

    /// Asks for a sweep. Never blocks.
    pub fn request_sweep(&mut self, request: SweepRequest) -> u64 {
        self.send(|generation| Command::Sweep {
            generation,
            request: Box::new(request),
        })
    }

    /// Asks for a scatter. Never blocks.
    pub fn request_scatter(&mut self, request: ScatterRequest) -> u64 {
        self.send(|generation| Command::Scatter {
            generation,
            request,
        })
    }

    /// Everything published since the last call, oldest first. Never blocks.
    pub fn poll(&self) -> Vec<AnalysisResult> {
        self.worker.poll()
    }

    /// Waits up to `timeout` for a result of `generation` or later. Tests only.
    pub fn wait_for(&self, generation: u64, timeout: Duration) -> Option<AnalysisResult> {
        self.worker.wait_for(generation, timeout, result_generation)
    }

    /// Why the thread stopped, once it has: maps and aims will not update. Reported once.
    pub fn failure(&mut self) -> Option<String> {
        self.worker
            .failure()
            .map(|why| format!("{why}: service windows, sweeps, scatters and aims will not update"))
    }
}

fn result_generation(result: &AnalysisResult) -> u64 {
    match result {
        AnalysisResult::Window(w) => w.generation,
        AnalysisResult::Aim(a) => a.generation,
        AnalysisResult::Sweep(s) => s.generation,
        AnalysisResult::Scatter(s) => s.generation,
    }
}

/// How much lower than the window's threads the analysis runs (a nice value, 0–19): a map
/// takes what the frames leave of the cores instead of halving their share.
const NICE: i32 = 10;

/// Lowers this thread's scheduling priority (and that of the threads it starts, which
/// inherit it). Linux only; elsewhere, and if the call fails, the thread runs as it is.
fn lower_priority() {
    #[cfg(target_os = "linux")]
    // SAFETY: gettid and setpriority take no pointers; a failure only leaves the priority.
    unsafe {
        let tid = libc::syscall(libc::SYS_gettid) as libc::id_t;
        if libc::setpriority(libc::PRIO_PROCESS, tid, NICE) != 0 {
            log::warn!("could not lower the analysis thread's priority");
        }
    }
}

/// Answers one batch of requests: the newest of each kind, the aim first (a click wants its
/// answer now), each map, sweep and scatter on `threads` threads.
fn answer(batch: Vec<Command>, threads: usize, publish: &mut dyn FnMut(AnalysisResult) -> bool) {
    let (mut window, mut aim, mut sweep, mut scattering) = (None, None, None, None);
    for command in batch {
        match command {
            c @ Command::Window { .. } => window = Some(c),
            c @ Command::Aim { .. } => aim = Some(c),
            c @ Command::Sweep { .. } => sweep = Some(c),
            c @ Command::Scatter { .. } => scattering = Some(c),
        }
    }
    for command in [aim, window, sweep, scattering].into_iter().flatten() {
        let started = Instant::now();
        let elapsed_ms = || started.elapsed().as_secs_f64() * 1e3;
        let result = match command {
            Command::Aim {
                generation,
                serve,
                target_m,
            } => {
                let angles = serve.spec.launch.angles();
                let solution = solve_aim(
                    serve.spec.position_m,
                    angles,
                    &serve.model,
                    target_m,
                    AIM_TOLERANCE_M,
                )
                .map_err(|e| e.to_string());
                AnalysisResult::Aim(Arc::new(AimResult {
                    generation,
                    serve,
                    target_m,
                    solution,
                }))
            }
            Command::Window {
                generation,
                serve,
                grid,
            } => {
                let window = service_window_adaptive(&serve.spec, &serve.model, grid, threads)
                    .map_err(|e| e.to_string());
                AnalysisResult::Window(Arc::new(WindowResult {
                    generation,
                    serve,
                    window,
                    compute_ms: elapsed_ms(),
                }))
            }
            Command::Sweep {
                generation,
                request,
            } => {
                let sweep = sweep_with(
                    std::slice::from_ref(&request.layer),
                    &request.x,
                    &request.y,
                    request.output,
                    threads,
                    SweepSteps::Fast,
                )
                .map_err(|e| e.to_string());
                AnalysisResult::Sweep(Arc::new(SweepResult {
                    generation,
                    request: *request,
                    sweep,
                    compute_ms: elapsed_ms(),
                }))
            }
            Command::Scatter {
                generation,
                request,
            } => {
                let serve = &request.serve;
                let scatter = request.spread.check().and_then(|()| {
                    scatter(
                        &serve.spec,
                        &serve.model,
                        &request.spread,
                        request.samples,
                        request.seed,
                        threads,
                    )
                    .map_err(|e| e.to_string())
                });
                AnalysisResult::Scatter(Arc::new(ScatterResult {
                    generation,
                    request,
                    scatter,
                    compute_ms: elapsed_ms(),
                }))
            }
        };
        if !publish(result) {
            return;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::serve_file::presets;

    #[test]
    fn answers_a_map_and_an_aim_and_quits_on_drop() {
        let mut thread = AnalysisThread::spawn(|| {}).unwrap();
        let flat = presets::serve("flat").unwrap();
        let g = thread.request_window(flat.clone(), 21);
        let Some(AnalysisResult::Window(w)) = thread.wait_for(g, Duration::from_secs(30)) else {
            panic!("no map");
        };
        let map = &w.window.as_ref().unwrap().map;
        assert_eq!(map.cells.len(), 21 * 21);
        let g = thread.request_aim(flat, DVec2::new(-1.0, 17.0));
        let Some(AnalysisResult::Aim(a)) = thread.wait_for(g, Duration::from_secs(30)) else {
            panic!("no aim");
        };
        let s = a.solution.as_ref().unwrap();
        assert!(s.aim.miss_m < AIM_TOLERANCE_M, "{:?}", s.aim.miss_m);
        drop(thread);
    }
}
