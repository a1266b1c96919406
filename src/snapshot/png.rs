//! Writing a picture as PNG atomically (through [`crate::atomic_file::write_atomic`]: a
//! temporary file in the destination's directory, then a rename).

use std::path::Path;

use super::{Picture, SnapshotError};
use crate::atomic_file::write_atomic;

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
    write_atomic(path, |writer| {
        let encoder = image::codecs::png::PngEncoder::new_with_quality(
            writer,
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
        .map_err(std::io::Error::other)
    })
    .map_err(|e| SnapshotError::Write {
        path: e.path,
        detail: e.detail,
    })
}
