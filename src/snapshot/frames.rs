//! An image sequence of the replay, written so that nothing of anyone's is lost: the frames
//! are drawn into a fresh temporary folder beside `DIR` and swapped in only when every one is
//! written (a failure mid-run leaves `DIR` as it was); `DIR` lists the frames SpinLab wrote
//! there in a manifest, [`FRAMES_MANIFEST`], and only those are ever removed; a `DIR` that
//! holds other files is refused unless `force` (then the new frames go in beside them).

use std::path::{Path, PathBuf};

use super::{
    check_picture_size, replay_end_s, simulate_coloured, write_png_atomic, SnapshotError,
    SnapshotOptions, Snapshotter,
};

/// Frames per second an image sequence may have.
pub const FPS_RANGE: std::ops::RangeInclusive<u32> = 1..=240;

/// The file in a sequence's folder that lists the frames SpinLab wrote there, one name a line.
pub const FRAMES_MANIFEST: &str = ".spinlab-frames";

/// An image sequence of the replay: `DIR/frame_00000.png`, … at `fps` frames per second of
/// serve time from contact to the end of the longest path (the last frame at that end),
/// every serve launched together, all seen by one camera (a named view framing the whole
/// paths). The frames of SpinLab's earlier sequence in `DIR` are replaced whole; files it did
/// not write make it refuse `DIR` unless `force`. After each frame `on_frame(done, count)`
/// says whether to go on (a progress bar, Ctrl+C): `false` stops with
/// [`SnapshotError::Interrupted`] and `DIR` as it was. Returns the frame count.
pub fn snapshot_frames(
    serves: &[crate::serve_set::ColouredServe],
    options: &SnapshotOptions,
    directory: &Path,
    fps: u32,
    force: bool,
    on_frame: &mut dyn FnMut(usize, usize) -> bool,
) -> Result<usize, SnapshotError> {
    check_picture_size(options.size_px)?;
    if !FPS_RANGE.contains(&fps) {
        return Err(SnapshotError::Serve(format!(
            "--fps {fps}: out of range; accepted {} to {} frames per second",
            FPS_RANGE.start(),
            FPS_RANGE.end()
        )));
    }
    let write_error = |path: &Path, e: std::io::Error| SnapshotError::Write {
        path: path.display().to_string(),
        detail: e.to_string(),
    };
    let before = Existing::read(directory).map_err(|e| write_error(directory, e))?;
    if let Some(first) = before.foreign.first() {
        if !force {
            return Err(SnapshotError::Refused(format!(
                "--frames {}: holds {} file(s) SpinLab did not write (e.g. {}); accepted an \
                 empty or new folder, one with SpinLab's own frames, or --force to write \
                 beside them",
                directory.display(),
                before.foreign.len(),
                first.display()
            )));
        }
    }
    let simulated = simulate_coloured(serves)?;
    // The new sequence in a folder of its own beside DIR (the same file system, so that the
    // swap is a rename); removed with what it holds if anything fails.
    let parent = match directory.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    let fresh = tempfile::Builder::new()
        .prefix(".spinlab-frames-")
        .tempdir_in(&parent)
        .map_err(|e| write_error(&parent, e))?;
    let mut snapshotter = Snapshotter::new()?;
    let end_s = replay_end_s(&simulated);
    let count = (end_s * f64::from(fps)).ceil() as usize + 1;
    let names: Vec<String> = (0..count).map(|k| format!("frame_{k:05}.png")).collect();
    for (k, name) in names.iter().enumerate() {
        let time_s = (k as f64 / f64::from(fps)).min(end_s);
        let frame = SnapshotOptions {
            time_s: Some(time_s),
            frame_whole_paths: true,
            ..*options
        };
        let picture = snapshotter.render(&simulated, &frame)?;
        write_png_atomic(&fresh.path().join(name), &picture)?;
        if !on_frame(k + 1, count) {
            return Err(SnapshotError::Interrupted(format!(
                "--frames {}: interrupted after {} of {count} frames; the folder is as it was",
                directory.display(),
                k + 1
            )));
        }
    }
    let manifest = names.join("\n") + "\n";
    let manifest_path = fresh.path().join(FRAMES_MANIFEST);
    std::fs::write(&manifest_path, &manifest).map_err(|e| write_error(&manifest_path, e))?;
    if !before.exists {
        // A new folder: the fresh one becomes it.
        let fresh = fresh.keep();
        std::fs::rename(&fresh, directory).map_err(|e| write_error(directory, e))?;
    } else if before.foreign.is_empty() {
        // SpinLab's own sequence: swapped whole, the old one moved aside and then removed.
        let old = tempfile::Builder::new()
            .prefix(".spinlab-frames-old-")
            .tempdir_in(&parent)
            .map_err(|e| write_error(&parent, e))?;
        let aside = old.path().join("frames");
        std::fs::rename(directory, &aside).map_err(|e| write_error(directory, e))?;
        let fresh_path = fresh.keep();
        if let Err(e) = std::fs::rename(&fresh_path, directory) {
            // Put the old sequence back; the new one stays aside for the user.
            let _ = std::fs::rename(&aside, directory);
            return Err(write_error(directory, e));
        }
    } else {
        // --force beside other files: only SpinLab's old frames go, the new ones come in.
        for name in &before.ours {
            let _ = std::fs::remove_file(directory.join(name));
        }
        for name in names.iter().map(String::as_str).chain([FRAMES_MANIFEST]) {
            let to = directory.join(name);
            std::fs::rename(fresh.path().join(name), &to).map_err(|e| write_error(&to, e))?;
        }
    }
    Ok(count)
}

/// What a sequence's folder holds before a new sequence.
struct Existing {
    /// The folder is there.
    exists: bool,
    /// The frames its manifest lists (SpinLab's own), that are there.
    ours: Vec<String>,
    /// Everything else in it (but the manifest).
    foreign: Vec<PathBuf>,
}

impl Existing {
    fn read(directory: &Path) -> std::io::Result<Self> {
        if !directory.exists() {
            return Ok(Self {
                exists: false,
                ours: Vec::new(),
                foreign: Vec::new(),
            });
        }
        let listed: Vec<String> = match crate::bounded_read::read_text(
            &directory.join(FRAMES_MANIFEST),
            crate::bounded_read::SETTINGS_FILE_MAX_BYTES,
        ) {
            Ok(text) => text.lines().map(str::to_owned).collect(),
            Err(_) => Vec::new(),
        };
        let (mut ours, mut foreign) = (Vec::new(), Vec::new());
        let mut entries: Vec<_> = std::fs::read_dir(directory)?
            .filter_map(Result::ok)
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .collect();
        entries.sort();
        for name in entries {
            if name == FRAMES_MANIFEST {
                continue;
            }
            if listed.contains(&name) {
                ours.push(name);
            } else {
                foreign.push(directory.join(name));
            }
        }
        Ok(Self {
            exists: true,
            ours,
            foreign,
        })
    }
}
