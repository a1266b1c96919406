//! Render timings for `spinlab bench --render`: the median time of a 3D frame of a replay
//! (the serves advance every frame) with the camera still and with it turning, and the wall
//! time of a whole snapshot, start to PNG. Measurements only; no test asserts them.

use std::time::Instant;

use crate::players::PlayerSettings;
use crate::render::readback::OffscreenTarget;
use crate::render::{Camera, Gpu, RenderError, Renderer, SurfaceLook, ViewName};
use crate::serve_file::presets;

use super::{
    replay_end_s, scene_of, simulate_serves, snapshot_to_file, SnapshotError, SnapshotOptions,
    ViewChoice,
};

/// The presets the benchmark draws, in order (the first `trails` of them, repeating).
const PRESETS: [&str; 5] = ["flat", "kick", "slice", "topspin", "second-serve"];
/// Frames timed for each median (after two warm-up frames).
const FRAMES: usize = 15;
/// How far the turning camera turns between frames (about its target, rad): 90°/s at 60 fps.
const TURN_PER_FRAME_RAD: f32 = 0.026;

/// Render timings.
#[derive(Clone, Debug, PartialEq)]
pub struct RenderBench {
    /// Median wall time of one replay frame with the camera still (ms): the serves' meshes
    /// built for the frame's time, the pass encoded, submitted and waited for (no readback,
    /// as in a window). With a court cache the court is drawn once and reused.
    pub render_frame_ms_median: f64,
    /// The same with the camera turning every frame, so that every frame draws its court.
    pub render_frame_moving_ms_median: f64,
    /// Whether the still frames reused the court ([`Renderer::caches_court`]).
    pub court_reused: bool,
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
    let whole = scene_of(&simulated, SurfaceLook::Hard, None);
    let camera = ViewName::Broadcast.camera(&whole.path_points_m(), size_px);
    let target = OffscreenTarget::new(gpu, size_px);
    let end_s = replay_end_s(&simulated);
    let mut court_reused = true;
    let frame_ms = |frame: usize, camera: &Camera, renderer: &mut Renderer| {
        let start = Instant::now();
        // The replay's time advances every frame, from contact to the end of the longest path.
        let time_s = end_s * frame as f64 / (FRAMES + 1) as f64;
        let mut scene = scene_of(&simulated, SurfaceLook::Hard, Some(time_s));
        // As the window draws by default: with the figures for scale.
        scene.players = PlayerSettings::default().players_for(Some(&simulated[0].trajectory));
        let prepared = renderer.prepare(gpu, &scene);
        let mut encoder = gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("bench"),
            });
        renderer.encode(gpu, &mut encoder, &target.view, size_px, camera, &prepared);
        gpu.queue.submit([encoder.finish()]);
        // Wait until the device has finished the frame, as a window would before presenting.
        gpu.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map_err(|e| RenderError::Gpu(e.to_string()))?;
        Ok::<_, SnapshotError>(start.elapsed().as_secs_f64() * 1e3)
    };
    let mut still_ms = Vec::new();
    for frame in 0..FRAMES + 2 {
        let ms = frame_ms(frame, &camera, &mut renderer)?;
        if frame >= 2 {
            still_ms.push(ms);
            court_reused &= renderer.reused_court();
        }
    }
    let mut moving_ms = Vec::new();
    for frame in 0..FRAMES + 2 {
        let turned = turned(&camera, (frame + 1) as f32 * TURN_PER_FRAME_RAD);
        let ms = frame_ms(frame, &turned, &mut renderer)?;
        if frame >= 2 {
            moving_ms.push(ms);
        }
    }
    let median = |mut times_ms: Vec<f64>| {
        times_ms.sort_by(f64::total_cmp);
        times_ms[times_ms.len() / 2]
    };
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
        render_frame_ms_median: median(still_ms),
        render_frame_moving_ms_median: median(moving_ms),
        court_reused,
        snapshot_ms,
        adapter,
        msaa_samples,
        size_px,
        trails,
    })
}

/// `camera` turned about the vertical through its target by `angle_rad`.
fn turned(camera: &Camera, angle_rad: f32) -> Camera {
    let offset = camera.eye_m - camera.target_m;
    let eye_m = camera.target_m + glam::Quat::from_rotation_z(angle_rad) * offset;
    Camera { eye_m, ..*camera }
}
