//! The window's Load, off the UI thread: the file is read and parsed on a thread of its own,
//! so a file system that does not answer (a stalled network share) never freezes the window;
//! its serves replace the list when they come. A file that answers at once (every local
//! file) is taken in the same frame: the first look waits up to [`FIRST_WAIT`] for it.
//!
//! A CourtVision CSV (a tracked match) is imported instead ([`crate::import`]): its serves
//! are fitted on the same thread, and [`PendingLoad::progress`] says how far it has come.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::sync::Arc;
use std::time::Duration;

use crate::serve_set::ServeSet;

/// A set read for Load, and what to say of it beyond its count (an import's serves left out).
pub struct Loaded {
    /// The serves.
    pub set: ServeSet,
    /// A note for the user, if any.
    pub note: Option<String>,
}

/// Serves fitted so far, of how many (an import's; zero of zero for a set file).
#[derive(Debug, Default)]
struct Fitted {
    done: AtomicU64,
    total: AtomicU64,
}

impl crate::analysis::watch::Watch for Fitted {
    fn expect(&self, launches: u64) {
        self.total.fetch_add(launches, Ordering::Relaxed);
    }
    fn advance(&self, launches: u64) {
        self.done.fetch_add(launches, Ordering::Relaxed);
    }
}

/// Reads `path`: a serve set, or a tracked match (`.csv`) imported whole.
fn read(path: &Path, fitted: &Fitted) -> Result<Loaded, String> {
    let is_csv = path
        .extension()
        .is_some_and(|e| e.eq_ignore_ascii_case("csv"));
    if !is_csv {
        let set = crate::serve_set::load(path).map_err(|e| e.to_string())?;
        return Ok(Loaded { set, note: None });
    }
    let text = crate::bounded_read::read_text(path, crate::bounded_read::TRACKING_FILE_MAX_BYTES)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let source = path
        .file_stem()
        .map_or_else(String::new, |s| s.to_string_lossy().into_owned());
    let choice = crate::import::Choice::default();
    let imported = crate::import::import(&text, &source, &choice, fitted)
        .map_err(|e| format!("{}: {e}", path.display()))?;
    if imported.set.serves.is_empty() {
        return Err(format!(
            "{}: none of its {} serves could be fitted",
            path.display(),
            imported.chosen
        ));
    }
    let note = (!imported.left.is_empty()).then(|| {
        format!(
            "{} rows or serves not imported (faults, missing points; `spinlab import courtvision` lists them)",
            imported.left.len()
        )
    });
    Ok(Loaded {
        set: imported.set,
        note,
    })
}

/// How long the frame that asked for a Load waits for it before leaving it to later frames.
pub const FIRST_WAIT: Duration = Duration::from_millis(50);

/// A Load in progress.
pub struct PendingLoad {
    path: PathBuf,
    result: Receiver<Result<Loaded, String>>,
    looked: bool,
    fitted: Arc<Fitted>,
}

/// What a look at a pending Load found.
pub enum LoadState {
    /// Still reading.
    Reading,
    /// Read (or refused, with the file, line and field).
    Done(Result<Loaded, String>),
}

impl PendingLoad {
    /// Starts reading `path` on a thread of its own.
    pub fn start(path: PathBuf) -> Self {
        let (send, result) = std::sync::mpsc::channel();
        let reading = path.clone();
        let fitted = Arc::new(Fitted::default());
        let counting = Arc::clone(&fitted);
        let spawned = std::thread::Builder::new()
            .name("spinlab-load".into())
            .spawn(move || {
                let set = read(&reading, &counting);
                // The window may have closed meanwhile: nobody left to tell.
                let _ = send.send(set);
            });
        if let Err(e) = spawned {
            let (send, failed) = std::sync::mpsc::channel();
            let _ = send.send(Err(format!(
                "{}: no thread to read it: {e}",
                path.display()
            )));
            return Self {
                path,
                result: failed,
                looked: false,
                fitted,
            };
        }
        Self {
            path,
            result,
            looked: false,
            fitted,
        }
    }

    /// An import's serves fitted so far and in all (zero of zero until it knows, and for a
    /// set file).
    pub fn progress(&self) -> (u64, u64) {
        (
            self.fitted.done.load(Ordering::Relaxed),
            self.fitted.total.load(Ordering::Relaxed),
        )
    }

    /// The file being read.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Whether the set has come: the first look waits up to [`FIRST_WAIT`], later ones not.
    pub fn look(&mut self) -> LoadState {
        let wait = if self.looked {
            Duration::ZERO
        } else {
            FIRST_WAIT
        };
        self.looked = true;
        match self.result.recv_timeout(wait) {
            Ok(set) => LoadState::Done(set),
            Err(RecvTimeoutError::Timeout) => LoadState::Reading,
            Err(RecvTimeoutError::Disconnected) => LoadState::Done(Err(format!(
                "{}: the reading stopped without an answer",
                self.path.display()
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Instant;

    #[test]
    fn a_load_that_does_not_answer_never_holds_a_frame_past_the_first_wait() {
        // A reading thread that has not answered (a stalled file system): the frame that
        // asked waits at most FIRST_WAIT, later frames not at all, and the answer is taken
        // when it comes.
        let (send, result) = std::sync::mpsc::channel();
        let mut pending = PendingLoad {
            path: PathBuf::from("stalled/serves.toml"),
            result,
            looked: false,
            fitted: Arc::default(),
        };
        let first = Instant::now();
        assert!(matches!(pending.look(), LoadState::Reading));
        let waited = first.elapsed();
        assert!(
            waited >= FIRST_WAIT && waited < FIRST_WAIT * 4,
            "{waited:?}"
        );
        let later = Instant::now();
        assert!(matches!(pending.look(), LoadState::Reading));
        assert!(
            later.elapsed() < Duration::from_millis(10),
            "{:?}",
            later.elapsed()
        );
        send.send(Err("stalled/serves.toml: gone".into())).unwrap();
        assert!(matches!(pending.look(), LoadState::Done(Err(e)) if e.contains("gone")));
    }

    #[test]
    fn a_local_file_is_taken_in_the_frame_that_asked() {
        let set = concat!(
            env!("CARGO_MANIFEST_DIR"),
            "/assets/sets/kick-clay-grass-seed.toml"
        );
        let mut pending = PendingLoad::start(PathBuf::from(set));
        match pending.look() {
            LoadState::Done(Ok(loaded)) => assert_eq!(loaded.set.serves.len(), 4),
            LoadState::Done(Err(e)) => panic!("{e}"),
            LoadState::Reading => panic!("not read within {FIRST_WAIT:?}"),
        }
    }
}
