//! Writing a file atomically: write into a temporary file in the destination's directory,
//! then rename it over the destination, so a reader never sees half a file and a failed
//! write (a crash, a full disk) leaves the old file as it was and no temporary behind.
//!
//! Every file SpinLab writes for the user (pictures, serve sets, CSV and JSON exports) goes
//! through [`write_atomic`]. No fsync before the rename: the rename alone is what makes the
//! write atomic for readers, and an fsync was seen to stall a snapshot for 20 s while a build
//! was writing to the same disk. (After a power cut the file could be empty.)

use std::io::Write;
use std::path::{Path, PathBuf};

/// Why a file could not be written.
#[derive(Debug, thiserror::Error)]
#[error("cannot write {path}: {detail}")]
pub struct WriteError {
    /// The file asked for.
    pub path: String,
    /// Why.
    pub detail: String,
}

/// Writes `path` atomically; `fill` writes the contents into a buffered temporary file.
pub fn write_atomic(
    path: &Path,
    fill: impl FnOnce(&mut dyn Write) -> std::io::Result<()>,
) -> Result<(), WriteError> {
    let error = |detail: String| WriteError {
        path: path.display().to_string(),
        detail,
    };
    let directory = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let file_name = path
        .file_name()
        .ok_or_else(|| error("not a file name".into()))?
        .to_string_lossy()
        .into_owned();
    let temporary = directory.join(format!(".{file_name}.{}.tmp", std::process::id()));
    let result = (|| {
        let file = std::fs::File::create(&temporary).map_err(|e| error(e.to_string()))?;
        let mut writer = std::io::BufWriter::new(file);
        fill(&mut writer).map_err(|e| error(e.to_string()))?;
        writer.flush().map_err(|e| error(e.to_string()))?;
        drop(writer);
        std::fs::rename(&temporary, path).map_err(|e| error(e.to_string()))
    })();
    if result.is_err() {
        // Best effort: the temporary file may not exist if creating it was what failed.
        let _ = std::fs::remove_file(&temporary);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_failed_write_keeps_the_old_file_and_leaves_no_temporary() {
        let dir = std::env::temp_dir().join(format!("spinlab-atomic-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("a.txt");
        write_atomic(&path, |w| w.write_all(b"old")).unwrap();
        let err = write_atomic(&path, |w| {
            w.write_all(b"half")?;
            Err(std::io::Error::other("disk full"))
        })
        .unwrap_err();
        assert!(err.to_string().contains("disk full"), "{err}");
        assert_eq!(std::fs::read_to_string(&path).unwrap(), "old");
        assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 1);
    }
}
