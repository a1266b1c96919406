//! Errors of the renderer: no adapter, an impossible image size, a failed readback.

/// What can go wrong while drawing.
#[derive(Debug, thiserror::Error)]
pub enum RenderError {
    /// No wgpu adapter could be found (no GPU and no CPU rasterizer, or `WGPU_BACKEND`
    /// excluded them).
    #[error("no graphics adapter available (WGPU_BACKEND={backend}): {detail}")]
    NoAdapter {
        /// The value of `WGPU_BACKEND`, or `unset`.
        backend: String,
        /// What wgpu said.
        detail: String,
    },
    /// The adapter refused to create a device.
    #[error("could not open a device on {adapter}: {detail}")]
    Device {
        /// The adapter's name.
        adapter: String,
        /// What wgpu said.
        detail: String,
    },
    /// The requested image size cannot be drawn on this device.
    #[error("image size {width_px}x{height_px} cannot be drawn: {reason}")]
    Size {
        /// Requested width (pixels).
        width_px: u32,
        /// Requested height (pixels).
        height_px: u32,
        /// Why not.
        reason: String,
    },
    /// Mapping the read-back buffer failed.
    #[error("reading the picture back from the device failed: {0}")]
    Readback(String),
    /// A wgpu validation or out-of-memory error caught in an error scope.
    #[error("the device reported an error: {0}")]
    Gpu(String),
}
