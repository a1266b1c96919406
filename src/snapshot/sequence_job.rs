//! An image sequence written off the window's thread ([`super::snapshot_frames`] on a thread
//! of its own, with its own headless device): the window asks, shows the progress each
//! frame, can cancel, and reports the outcome.

use std::path::PathBuf;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use super::{snapshot_frames, SnapshotOptions};
use crate::serve_set::ColouredServe;

/// What to write: the serves, how to draw them, where, at how many frames a second.
#[derive(Clone, Debug)]
pub struct SequenceRequest {
    /// The serves, in their colours.
    pub serves: Vec<ColouredServe>,
    /// How each frame is drawn (its time is set per frame).
    pub options: SnapshotOptions,
    /// The folder the frames go into (made; it must not hold files SpinLab did not write).
    pub directory: PathBuf,
    /// Frames per second of serve time.
    pub fps: u32,
}

#[derive(Default)]
struct Shared {
    done: AtomicUsize,
    total: AtomicUsize,
    cancel: AtomicBool,
    outcome: Mutex<Option<Result<usize, String>>>,
}

/// A sequence being written.
pub struct SequenceJob {
    shared: Arc<Shared>,
    directory: PathBuf,
}

impl SequenceJob {
    /// Starts writing `request` on a thread; `notify` is called after each frame and at the
    /// end (to wake the window).
    pub fn start(request: SequenceRequest, notify: impl Fn() + Send + 'static) -> Self {
        let shared = Arc::new(Shared::default());
        let directory = request.directory.clone();
        let worker = Arc::clone(&shared);
        let spawned = std::thread::Builder::new()
            .name("spinlab-frames".into())
            .spawn(move || {
                let outcome = snapshot_frames(
                    &request.serves,
                    &request.options,
                    &request.directory,
                    request.fps,
                    false,
                    &mut |done, total| {
                        worker.done.store(done, Ordering::Relaxed);
                        worker.total.store(total, Ordering::Relaxed);
                        notify();
                        !worker.cancel.load(Ordering::Relaxed)
                    },
                )
                .map_err(|e| e.to_string());
                if let Ok(mut slot) = worker.outcome.lock() {
                    *slot = Some(outcome);
                }
                notify();
            });
        if let Err(e) = spawned {
            if let Ok(mut slot) = shared.outcome.lock() {
                *slot = Some(Err(format!("the frame writer did not start: {e}")));
            }
        }
        Self { shared, directory }
    }

    /// Frames written and in all (0 in all until the first is drawn).
    pub fn progress(&self) -> (usize, usize) {
        (
            self.shared.done.load(Ordering::Relaxed),
            self.shared.total.load(Ordering::Relaxed),
        )
    }

    /// Asks the writer to stop after the frame it is drawing (the folder stays as it was).
    pub fn cancel(&self) {
        self.shared.cancel.store(true, Ordering::Relaxed);
    }

    /// The folder being written.
    pub fn directory(&self) -> &std::path::Path {
        &self.directory
    }

    /// The outcome once finished: the frame count, or why not; taken once.
    pub fn finished(&self) -> Option<Result<usize, String>> {
        self.shared.outcome.lock().ok()?.take()
    }
}
