//! Render timings for `spinlab bench --render`: the median time of a 3D frame and the wall
//! time of a whole snapshot, start to PNG. Measurements only; no test asserts them.

use std::time::Instant;

use crate::render::readback::OffscreenTarget;
use crate::render::{Gpu, RenderError, Renderer, SurfaceLook, ViewName};
use crate::serve_file::presets;

use super::{
    scene_of, simulate_serves, snapshot_to_file, SnapshotError, SnapshotOptions, ViewChoice,
};

/// The presets the benchmark draws, in order (the first `trails` of them, repeating).
const PRESETS: [&str; 5] = ["flat", "kick", "slice", "topspin", "second-serve"];
/// Frames timed for the median (after two warm-up frames).
const FRAMES: usize = 15;

/// Render timings.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderBench {
    /// Median wall time of one frame: encode, submit and wait until the device is done (ms);
    /// no readback, as in a window.
    pub render_frame_ms_median: f64,
    /// Wall time of a whole snapshot of three serves at the same size: simulate, open the
    /// device, draw, read back, write the PNG (ms).
    pub snapshot_ms: f64,
    /// The adapter that drew them.
    pub adapter: String,
    /// MSAA samples used.
    pub msaa_samples: u32,
    /// Image size (px).
    pub size_px: [u32; 2],
    /// Trails in the timed frame.
    pub trails: usize,
}

/// Times frames of `trails` serves at `size_px` (broadcast view; without MSAA if
/// `msaa_samples` is `Some(1)`, else with 4× MSAA where the adapter supports it) and a
/// three-serve snapshot at the same size written to a temporary file (always as
/// `spinlab snapshot` draws it, with 4× MSAA where supported).
pub fn render_benchmark(
    size_px: [u32; 2],
    trails: usize,
    msaa_samples: Option<u32>,
) -> Result<RenderBench, SnapshotError> {
    let names: Vec<&str> = (0..trails.max(1))
        .map(|i| PRESETS[i % PRESETS.len()])
        .collect();
    let serves = names
        .iter()
        .map(|n| presets::serve(n))
        .collect::<Result<Vec<_>, _>>()
        .map_err(|e| SnapshotError::Serve(e.to_string()))?;
    let simulated = simulate_serves(&serves)?;

    let device = Gpu::headless()?;
    let gpu = &device;
    gpu.check_size(size_px)?;
    let supported = gpu.msaa_samples();
    let samples = if msaa_samples == Some(1) {
        1
    } else {
        supported
    };
    let mut renderer = Renderer::new(gpu, samples);
    let scene = scene_of(&simulated, SurfaceLook::Hard, None);
    let camera = ViewName::Broadcast.camera(&scene.path_points_m(), size_px);
    let prepared = renderer.prepare(gpu, &scene);
    let target = OffscreenTarget::new(gpu, size_px);
    let mut times_ms = Vec::new();
    for frame in 0..FRAMES + 2 {
        let start = Instant::now();
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("bench"),
            });
        renderer.encode(gpu, &mut encoder, &target.view, size_px, &camera, &prepared);
        gpu.queue.submit([encoder.finish()]);
        // Wait until the device has finished the frame, as a window would before presenting.
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Gpu(e.to_string()))?;
        if frame >= 2 {
            times_ms.push(start.elapsed().as_secs_f64() * 1e3);
        }
    }
    times_ms.sort_by(f64::total_cmp);
    let median = times_ms[times_ms.len() / 2];
    let adapter = gpu.adapter_description();
    let msaa_samples = renderer.sample_count();
    drop(renderer);
    drop(device);

    let three: Vec<_> = serves.iter().take(3).cloned().collect();
    let directory = std::env::temp_dir();
    let path = directory.join(format!("spinlab-bench-{}.png", std::process::id()));
    let start = Instant::now();
    snapshot_to_file(
        &three,
        &SnapshotOptions {
            size_px,
            view: ViewChoice::Named(ViewName::Broadcast),
            time_s: None,
            ui: false,
            ..Default::default()
        },
        &path,
    )?;
    let snapshot_ms = start.elapsed().as_secs_f64() * 1e3;
    let _ = std::fs::remove_file(&path);
    Ok(RenderBench {
        render_frame_ms_median: median,
        snapshot_ms,
        adapter,
        msaa_samples,
        size_px,
        trails,
    })
}
