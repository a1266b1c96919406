//! Writing a picture as PNG atomically (through [`crate::atomic_file::write_atomic`]: a
//! temporary file in the destination's directory, then a rename).

use std::path::Path;

use super::{Picture, SnapshotError};
use crate::atomic_file::write_atomic;

/// Writes `picture` to `path` as an 8-bit RGBA PNG (the sRGB bytes as drawn).
pub fn write_png_atomic(path: &Path, picture: &Picture) -> Result<(), SnapshotError> {
    write_atomic(path, |writer| {
        let encoder = image::codecs::png::PngEncoder::new_with_quality(
            writer,
            image::codecs::png::CompressionType::Fast,
            image::codecs::png::FilterType::Adaptive,
        );
        image::ImageEncoder::write_image(
            encoder,
            &picture.rgba,
            picture.size_px[0],
            picture.size_px[1],
            image::ExtendedColorType::Rgba8,
        )
        .map_err(std::io::Error::other)
    })
    .map_err(|e| SnapshotError::Write {
        path: e.path,
        detail: e.detail,
    })
}
