//! Data exports: trajectories as CSV (the `spinlab trajectory` columns, with a serve column
//! for several serves) and the comparison table as JSON or CSV. Plain writers over
//! [`crate::physics::Trajectory`]; files go through [`crate::atomic_file::write_atomic`].
//!
//! Depends on [`crate::physics`] only: no UI, no GPU.

pub mod compare;
pub mod trajectory_csv;

pub use compare::{CompareDelta, CompareRow, CompareTable, ComparedServe};
pub use trajectory_csv::{write_trajectory_csv, TRAJECTORY_COLUMNS};

use std::path::Path;

use crate::atomic_file::{write_atomic, WriteError};

/// Writes `text` to `path` atomically.
pub fn save_text(path: &Path, text: &str) -> Result<(), WriteError> {
    write_atomic(path, |w| w.write_all(text.as_bytes()))
}

/// A CSV field: quoted when it holds a comma, a quote or a line break (RFC 4180).
pub fn csv_field(text: &str) -> String {
    if text.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", text.replace('"', "\"\""))
    } else {
        text.to_string()
    }
}
