//! Writing a picture as PNG atomically: encode into a temporary file in the destination's
//! directory, then rename it over the destination, so a reader never sees half a file and a
//! failed write leaves nothing behind.
//!
//! No fsync before the rename: the rename alone is what makes the write atomic for readers,
//! and an fsync was seen to stall a snapshot for 20 s while a build was writing to the same
//! disk. (After a power cut the file could be empty; a snapshot is cheap to redo.)

use std::io::Write;
use std::path::Path;

use super::{Picture, SnapshotError};

/// Writes `picture` to `path` as an 8-bit RGBA PNG (the sRGB bytes as drawn).
pub fn write_png_atomic(path: &Path, picture: &Picture) -> Result<(), SnapshotError> {
    write_rgba_png_atomic(path, picture.size_px, &picture.rgba)
}

/// Writes sRGB RGBA bytes (rows top first) of a `size_px` picture to `path` as a PNG.
pub fn write_rgba_png_atomic(
    path: &Path,
    size_px: [u32; 2],
    rgba: &[u8],
) -> Result<(), SnapshotError> {
    let error = |detail: String| SnapshotError::Write {
        path: path.display().to_string(),
        detail,
    };
    let directory = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => std::path::PathBuf::from("."),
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
        let encoder = image::codecs::png::PngEncoder::new_with_quality(
            &mut writer,
            image::codecs::png::CompressionType::Fast,
            image::codecs::png::FilterType::Adaptive,
        );
        image::ImageEncoder::write_image(
            encoder,
            rgba,
            size_px[0],
            size_px[1],
            image::ExtendedColorType::Rgba8,
        )
        .map_err(|e| error(e.to_string()))?;
        writer.flush().map_err(|e| error(e.to_string()))?;
        std::fs::rename(&temporary, path).map_err(|e| error(e.to_string()))
    })();
    if result.is_err() {
        // Best effort: the temporary file may not exist if creating it was what failed.
        let _ = std::fs::remove_file(&temporary);
    }
    result
}
