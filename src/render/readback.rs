//! Offscreen targets and reading their pixels back to the CPU, for snapshots and tests.

use super::device::Gpu;
use super::error::RenderError;
use super::TARGET_FORMAT;

/// A texture to draw into without a window.
pub struct OffscreenTarget {
    /// The texture ([`TARGET_FORMAT`], render attachment and copy source).
    pub texture: wgpu::Texture,
    /// Its view.
    pub view: wgpu::TextureView,
    /// Its size (px).
    pub size_px: [u32; 2],
}

impl OffscreenTarget {
    /// A target of `size_px` (check it with [`Gpu::check_size`] first).
    pub fn new(gpu: &Gpu, size_px: [u32; 2]) -> Self {
        let texture = super::device::create_texture_2d(
            &gpu.device,
            size_px,
            super::device::Texture2d {
                label: "offscreen",
                format: TARGET_FORMAT,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                sample_count: 1,
                view_formats: &[],
            },
        );
        let view = texture.create_view(&Default::default());
        Self {
            texture,
            view,
            size_px,
        }
    }

    /// Copies the texture's pixels into `encoder`'s work and returns the buffer they land in,
    /// with its padded row length (bytes).
    pub fn encode_copy(
        &self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
    ) -> (wgpu::Buffer, u32) {
        let [width, height] = self.size_px;
        let unpadded = width * 4;
        let align = wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
        let padded = unpadded.div_ceil(align) * align;
        let buffer = gpu.device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: padded as u64 * height as u64,
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &self.texture,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d {
                width,
                height,
                depth_or_array_layers: 1,
            },
        );
        (buffer, padded)
    }
}

/// Waits for `buffer` (filled by [`OffscreenTarget::encode_copy`] in work already submitted)
/// and returns its pixels as tightly packed RGBA rows, top row first.
pub fn read_rgba(
    gpu: &Gpu,
    buffer: &wgpu::Buffer,
    padded_row_bytes: u32,
    size_px: [u32; 2],
) -> Result<Vec<u8>, RenderError> {
    let (sender, receiver) = std::sync::mpsc::channel();
    buffer
        .slice(..)
        .map_async(wgpu::MapMode::Read, move |result| {
            // The receiver outlives the wait below; a send can only fail if it is gone.
            let _ = sender.send(result);
        });
    gpu.device
        .poll(wgpu::PollType::wait_indefinitely())
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    receiver
        .recv()
        .map_err(|e| RenderError::Readback(e.to_string()))?
        .map_err(|e| RenderError::Readback(e.to_string()))?;
    let row = size_px[0] as usize * 4;
    let mut pixels = Vec::with_capacity(row * size_px[1] as usize);
    {
        let view = buffer
            .get_mapped_range(..)
            .map_err(|e| RenderError::Readback(e.to_string()))?;
        for chunk in view.chunks(padded_row_bytes as usize) {
            pixels.extend_from_slice(&chunk[..row]);
        }
    }
    buffer.unmap();
    Ok(pixels)
}
