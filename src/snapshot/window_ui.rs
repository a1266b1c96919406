//! A screenshot of the whole window, off-screen at any size: the window's own panels (the
//! same [`SpinLabUi`]: serve list and editor, readouts, comparison, plots, timeline, the
//! service-window panel when open) laid out by a second egui context at the picture's size,
//! the 3D panes rendered at that size into the view's place, and egui drawn over them.
//!
//! The 3D view is drawn first into the same target, in the rectangle the UI's view asked
//! for, and the UI is told it is beneath ([`ViewImage::drawn_beneath`]), so no texture has to
//! be shared between the two passes.

use crate::render::readback::{read_rgba, OffscreenTarget};
use crate::render::{Camera, Pane, RenderError, Scene, TARGET_FORMAT};
use crate::ui::{SpinLabUi, ViewImage, ViewRequest};

use super::overlay::{encode_egui_pass, still_input, EguiFrame};
use super::window_scene::window_scene;
use super::{Picture, SnapshotError, Snapshotter};

/// Layout passes before the one painted: the first loads fonts and sizes panels, the second
/// places floating windows (egui sizes a window invisibly in its first frame).
const SETTLE_PASSES: usize = 2;

/// Pixels per egui point of a screenshot of `size_px`: the window's layout at 1080 lines
/// and below, scaled up to 2× for larger pictures (a 3840×2160 shot lays out as 1920×1080).
pub fn window_pixels_per_point(size_px: [u32; 2]) -> f32 {
    (size_px[1] as f32 / 1080.0).clamp(1.0, 2.0)
}

/// The UI laid out and tessellated at one size: what the 3D view needs and what egui paints.
struct LaidOut {
    view: ViewRequest,
    primitives: Vec<egui::ClippedPrimitive>,
    textures: egui::TexturesDelta,
    pixels_per_point: f32,
}

/// Runs `shot` (a copy of the window's UI) in a fresh egui context the size of the picture.
fn lay_out(shot: &mut SpinLabUi, size_px: [u32; 2], max_texture_side_px: u32) -> Option<LaidOut> {
    let pixels_per_point = window_pixels_per_point(size_px);
    let context = egui::Context::default();
    // One still frame: no fades or slides half done.
    context.all_styles_mut(|style| style.animation_time = 0.0);
    let screen = egui::Rect::from_min_size(
        egui::Pos2::ZERO,
        egui::vec2(size_px[0] as f32, size_px[1] as f32) / pixels_per_point,
    );
    let image = ViewImage {
        texture: None,
        drawn_beneath: true,
    };
    let mut textures = egui::TexturesDelta::default();
    let mut last = None;
    for pass in 0..=SETTLE_PASSES {
        let input = still_input(screen, max_texture_side_px, pixels_per_point, pass as f64);
        let mut view = None;
        let mut output = context.run_ui(input, |egui_ui| view = Some(shot.ui(egui_ui, image)));
        textures.append(std::mem::take(&mut output.textures_delta));
        last = view.map(|view| (view, output));
    }
    let (view, output) = last?;
    let primitives = context.tessellate(output.shapes, output.pixels_per_point);
    Some(LaidOut {
        view,
        primitives,
        textures,
        pixels_per_point: output.pixels_per_point,
    })
}

/// Draws the window as `ui` shows it at `size_px` (px) and reads the picture back.
pub fn render_window(
    snapshotter: &mut Snapshotter,
    ui: &SpinLabUi,
    size_px: [u32; 2],
) -> Result<Picture, SnapshotError> {
    super::check_picture_size(size_px)?;
    snapshotter.gpu.check_size(size_px)?;
    let gpu = &snapshotter.gpu;
    let mut shot = ui.screenshot_copy();
    let LaidOut {
        view,
        primitives,
        textures,
        pixels_per_point,
    } = lay_out(&mut shot, size_px, gpu.max_texture_side_px())
        .ok_or_else(|| SnapshotError::Serve("the window's UI drew no 3D view".into()))?;
    // The panes in the whole picture's pixels, clipped to it (the view's rectangle is
    // rounded to pixels).
    let [ox, oy] = view.origin_px;
    let pane_rects: Vec<(usize, [u32; 4])> = view
        .panes
        .iter()
        .enumerate()
        .filter_map(|(i, pane)| {
            let [x, y, w, h] = pane.viewport_px;
            let (x, y) = (ox + x, oy + y);
            (x < size_px[0] && y < size_px[1])
                .then(|| (i, [x, y, w.min(size_px[0] - x), h.min(size_px[1] - y)]))
        })
        .collect();
    let scenes: Vec<Scene<'_>> = pane_rects
        .iter()
        .map(|(i, _)| {
            let pane_view = shot.shown.pane_view(&shot.state.compare, *i);
            window_scene(&shot, &view.panes[*i].serves, pane_view, view.time_s)
        })
        .collect();

    let validation = gpu.device.push_error_scope(wgpu::ErrorFilter::Validation);
    let out_of_memory = gpu.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
    let renderer = &mut snapshotter.renderer;
    let prepared: Vec<_> = scenes.iter().map(|s| renderer.prepare(gpu, s)).collect();
    let panes: Vec<Pane<'_>> = pane_rects
        .iter()
        .zip(&prepared)
        .map(|((i, rect), prepared)| Pane {
            viewport_px: *rect,
            camera: &view.panes[*i].camera,
            prepared,
        })
        .collect();
    let target = OffscreenTarget::new(gpu, size_px);
    let mut encoder = gpu
        .device
        .create_command_encoder(&wgpu::CommandEncoderDescriptor {
            label: Some("window screenshot"),
        });
    renderer.encode_panes(gpu, &mut encoder, &target.view, size_px, &panes);
    let egui_renderer = snapshotter.window_ui.get_or_insert_with(|| {
        egui_wgpu::Renderer::new(
            &gpu.device,
            TARGET_FORMAT,
            egui_wgpu::RendererOptions::PREDICTABLE,
        )
    });
    let mut commands = encode_egui_pass(
        egui_renderer,
        gpu,
        &mut encoder,
        &target.view,
        EguiFrame {
            size_px,
            pixels_per_point,
            primitives: &primitives,
            textures,
            load: wgpu::LoadOp::Load,
        },
    );
    let (buffer, padded) = target.encode_copy(gpu, &mut encoder);
    commands.push(encoder.finish());
    gpu.queue.submit(commands);
    for scope in [out_of_memory, validation] {
        if let Some(error) = pollster::block_on(scope.pop()) {
            return Err(RenderError::Gpu(error.to_string()).into());
        }
    }
    let rgba = read_rgba(gpu, &buffer, padded, size_px)?;
    let panes: Vec<([u32; 4], Camera)> = pane_rects
        .iter()
        .map(|(i, rect)| (*rect, view.panes[*i].camera))
        .collect();
    let (viewport_px, camera) = panes
        .first()
        .copied()
        .unwrap_or(([ox, oy, view.size_px[0], view.size_px[1]], view.camera));
    Ok(Picture {
        size_px,
        rgba,
        camera,
        viewport_px,
        panes,
    })
}
