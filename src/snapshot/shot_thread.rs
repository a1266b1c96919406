//! The window's screenshots off the UI thread: a named thread (`spinlab-shot`) that owns its
//! own device and [`Snapshotter`] (opened at the first screenshot), renders each request
//! from a copy of the UI ([`SpinLabUi::screenshot_copy`]), reads it back, encodes and writes
//! the PNG atomically, and reports. The UI thread only copies its state and sends it, so a
//! frame never waits for the GPU readback or the PNG encoder.

use std::thread::JoinHandle;
use std::time::Instant;

use crossbeam_channel::{Receiver, Sender};

use super::{window_screenshot, Snapshotter};
use crate::ui::{ScreenshotRequest, SpinLabUi};

/// The thread's name, as debuggers and `top -H` show it.
pub const THREAD_NAME: &str = "spinlab-shot";

/// A finished screenshot, or why it could not be made.
#[derive(Clone, Debug)]
pub struct ShotDone {
    /// What was asked for.
    pub request: ScreenshotRequest,
    /// The picture's size (px), or the error in one line.
    pub result: Result<[u32; 2], String>,
    /// From the request to the file written (ms).
    pub elapsed_ms: f64,
}

struct Job {
    ui: SpinLabUi,
    request: ScreenshotRequest,
    asked_at: Instant,
}

/// The screenshot thread and its channels.
pub struct ScreenshotThread {
    jobs: Option<Sender<Job>>,
    done: Receiver<ShotDone>,
    handle: Option<JoinHandle<()>>,
    pending: usize,
}

impl ScreenshotThread {
    /// Starts the thread; `notify` is called after each screenshot (to wake the window).
    pub fn spawn(notify: impl Fn() + Send + 'static) -> std::io::Result<Self> {
        let (jobs, job_rx) = crossbeam_channel::unbounded::<Job>();
        let (done_tx, done) = crossbeam_channel::unbounded();
        let handle = std::thread::Builder::new()
            .name(THREAD_NAME.into())
            .spawn(move || {
                let mut snapshotter: Option<Snapshotter> = None;
                for job in job_rx {
                    let shooter = match snapshotter.as_mut() {
                        Some(s) => Ok(s),
                        None => Snapshotter::new().map(|s| snapshotter.insert(s)),
                    };
                    let result = shooter
                        .and_then(|s| window_screenshot(s, &job.ui, &job.request))
                        .map(|picture| picture.size_px)
                        .map_err(|e| e.to_string());
                    let report = ShotDone {
                        request: job.request,
                        result,
                        elapsed_ms: job.asked_at.elapsed().as_secs_f64() * 1e3,
                    };
                    if done_tx.send(report).is_err() {
                        return; // the window is gone
                    }
                    notify();
                }
            })?;
        Ok(Self {
            jobs: Some(jobs),
            done,
            handle: Some(handle),
            pending: 0,
        })
    }

    /// Asks for `request` drawn from `ui` (a copy made for it); never blocks.
    pub fn request(&mut self, ui: SpinLabUi, request: ScreenshotRequest) {
        let job = Job {
            ui,
            request,
            asked_at: Instant::now(),
        };
        if let Some(jobs) = &self.jobs {
            if jobs.send(job).is_ok() {
                self.pending += 1;
            }
        }
    }

    /// The screenshots finished since the last call; never blocks.
    pub fn poll(&mut self) -> Vec<ShotDone> {
        let finished: Vec<ShotDone> = self.done.try_iter().collect();
        self.pending = self.pending.saturating_sub(finished.len());
        finished
    }

    /// How many screenshots are asked for and not yet reported.
    pub fn pending(&self) -> usize {
        self.pending
    }

    /// Waits up to `timeout` for the next finished screenshot (tests; the window polls).
    pub fn wait(&mut self, timeout: std::time::Duration) -> Option<ShotDone> {
        let done = self.done.recv_timeout(timeout).ok()?;
        self.pending = self.pending.saturating_sub(1);
        Some(done)
    }
}

impl Drop for ScreenshotThread {
    fn drop(&mut self) {
        // Closing the channel ends the thread after the screenshot in hand.
        self.jobs = None;
        if let Some(handle) = self.handle.take() {
            let _ = handle.join();
        }
    }
}
