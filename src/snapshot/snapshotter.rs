//! The headless renderer: a device, the 3D renderer and the egui overlay kept for several
//! pictures, drawing serves in planned panes ([`super::panes`]) and reading the picture back.

use glam::Vec3;

use super::panes::{court_note, keep_clear_px, plan_panes, PanePlan};
use super::{
    overlay, scene_of, Picture, ServeRow, SimulatedServe, SnapshotError, SnapshotOptions,
    ViewChoice,
};
use crate::render::readback::{read_rgba, OffscreenTarget};
use crate::render::{
    pane_rects_px, CallFocus, Camera, Gpu, Pane, RenderError, Renderer, Scene, SceneServe,
    SurfaceLook, ViewName,
};

/// A device and renderer kept for several snapshots (tests and benchmarks reuse one).
pub struct Snapshotter {
    pub(super) gpu: Gpu,
    pub(super) renderer: Renderer,
    overlay: Option<overlay::Overlay>,
    /// Paints the window's own UI in screenshots with the panels (its own renderer: each
    /// screenshot's fresh egui context numbers its textures from the start again).
    pub(super) window_ui: Option<egui_wgpu::Renderer>,
}

impl Snapshotter {
    /// Opens the device (a CPU adapter when there is no GPU) and builds the renderer with
    /// 4× MSAA where supported, else none.
    pub fn new() -> Result<Self, SnapshotError> {
        Self::with_msaa(4)
    }

    /// [`Self::new`] with at most `samples` MSAA samples (1 draws without MSAA; 4 where the
    /// adapter supports it), for checks that need every pixel's own colour.
    pub fn with_msaa(samples: u32) -> Result<Self, SnapshotError> {
        let gpu = Gpu::headless()?;
        let renderer = Renderer::new(&gpu, if samples >= 4 { gpu.msaa_samples() } else { 1 });
        Ok(Self {
            gpu,
            renderer,
            overlay: None,
            window_ui: None,
        })
    }

    /// The device.
    pub fn gpu(&self) -> &Gpu {
        &self.gpu
    }

    /// The renderer's MSAA sample count.
    pub fn sample_count(&self) -> u32 {
        self.renderer.sample_count()
    }

    /// Whether the renderer may reuse a still court ([`Renderer::caches_court`]).
    pub fn caches_court(&self) -> bool {
        self.renderer.caches_court()
    }

    /// Whether the last picture reused the court of the pictures before it
    /// ([`Renderer::reused_court`]).
    pub fn reused_court(&self) -> bool {
        self.renderer.reused_court()
    }

    /// Draws `serves` as `options` asks and reads the picture back.
    pub fn render(
        &mut self,
        serves: &[SimulatedServe],
        options: &SnapshotOptions,
    ) -> Result<Picture, SnapshotError> {
        let plans = plan_panes(serves.len(), options.layout)?;
        self.render_panes(serves, options, &plans)
    }

    /// [`Self::render`] in the panes `plans` (the window's own, for its screenshots; see
    /// [`plan_panes`]); `options.layout` is not read.
    pub fn render_panes(
        &mut self,
        serves: &[SimulatedServe],
        options: &SnapshotOptions,
        plans: &[PanePlan],
    ) -> Result<Picture, SnapshotError> {
        let size_px = options.size_px;
        self.gpu.check_size(size_px)?;
        // With the UI the scene fills the part right of the panel, when that part is usable.
        let panel_px = overlay::panel_width_px(size_px);
        let area_px = if options.ui && size_px[0] >= panel_px + 64 {
            [panel_px, 0, size_px[0] - panel_px, size_px[1]]
        } else {
            [0, 0, size_px[0], size_px[1]]
        };
        let rects = pane_rects_px(area_px, plans.len().max(1));
        // The call close-up: each pane's serve (its court's, else its first) at its first
        // bounce, the ball resting on the mark unless a time is given.
        let close_up = options.view == ViewChoice::Named(ViewName::Call);
        let focuses: Vec<Option<CallFocus>> = plans
            .iter()
            .map(|plan| {
                let serve = plan.main_serve()?;
                close_up
                    .then(|| CallFocus::of(&serves.get(serve)?.trajectory))
                    .flatten()
            })
            .collect();
        let scenes: Vec<Scene<'_>> = plans
            .iter()
            .zip(&focuses)
            .map(|(plan, focus)| {
                let chosen: Vec<SceneServe<'_>> = plan
                    .serves
                    .iter()
                    .filter_map(|&i| serves.get(i))
                    .map(SimulatedServe::scene_serve)
                    .collect();
                let surface = plan
                    .court_serve
                    .and_then(|i| serves.get(i))
                    .map_or(SurfaceLook::Hard, |s| SurfaceLook::of_preset(s.court));
                let time_s = options.time_s.or(focus.map(|f| f.bounce_t_s));
                let mut scene = Scene::new(surface, chosen, time_s);
                // The server of the serve the pane is about (in the window's own panes: the
                // selected serve where it is shown).
                let server = plan.main_serve().and_then(|i| serves.get(i));
                let players = options.players.players_for(server.map(|s| &s.trajectory));
                scene.dress_for(close_up, players);
                scene
            })
            .collect();
        // Named views frame every serve shown, the same in every pane, so split panes compare
        // like for like.
        let framed_to_s = if options.frame_whole_paths {
            None
        } else {
            options.time_s
        };
        let all_points: Vec<Vec3> =
            scene_of(serves, SurfaceLook::Hard, framed_to_s).path_points_m();
        let pane_cameras: Vec<Camera> = rects
            .iter()
            .enumerate()
            .map(
                |(i, rect)| match (plans.get(i).and_then(|p| p.camera), options.view) {
                    (Some(camera), _) => camera,
                    (None, ViewChoice::Camera(camera)) => camera,
                    (None, ViewChoice::Named(view)) => view.camera_for(
                        &all_points,
                        focuses.get(i).and_then(Option::as_ref),
                        [rect[2], rect[3]],
                    ),
                },
            )
            .collect();
        // Device errors (validation, out of memory) come back as errors, not panics.
        let validation = self
            .gpu
            .device
            .push_error_scope(wgpu::ErrorFilter::Validation);
        let out_of_memory = self
            .gpu
            .device
            .push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let prepared: Vec<_> = scenes
            .iter()
            .map(|scene| self.renderer.prepare(&self.gpu, scene))
            .collect();
        let panes: Vec<Pane<'_>> = rects
            .iter()
            .zip(&pane_cameras)
            .zip(&prepared)
            .map(|((rect, camera), prepared)| Pane {
                viewport_px: *rect,
                camera,
                prepared,
            })
            .collect();
        let target = OffscreenTarget::new(&self.gpu, size_px);
        let mut encoder = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("snapshot"),
            });
        self.renderer
            .encode_panes(&self.gpu, &mut encoder, &target.view, size_px, &panes);
        let mut extra = Vec::new();
        let headlines: Vec<overlay::Headline> = rects
            .iter()
            .zip(&focuses)
            .filter_map(|(rect, focus)| {
                focus.map(|f| overlay::Headline {
                    rect_px: *rect,
                    result: f.result,
                    margin_mm: f.margin_mm,
                    lengths: options.speed_unit.lengths(),
                })
            })
            .collect();
        let side_scales: Vec<overlay::SideScale> =
            if options.view == ViewChoice::Named(ViewName::Side) {
                plans
                    .iter()
                    .zip(&rects)
                    .zip(&pane_cameras)
                    .map(|((plan, rect), camera)| overlay::SideScale {
                        rect_px: *rect,
                        camera: *camera,
                        lengths: options.speed_unit.lengths(),
                        crossings: plan
                            .serves
                            .iter()
                            .filter_map(|&i| serves.get(i))
                            .filter_map(|s| {
                                crate::side_scale::CrossingMark::of(&s.trajectory, s.colour_srgb)
                            })
                            .collect(),
                    })
                    .collect()
            } else {
                Vec::new()
            };
        let caption = options
            .caption
            .then(|| {
                serves.first().map(|s| {
                    let end_s = s.trajectory.samples.last().map_or(0.0, |l| l.t_s);
                    let time_s = options.time_s.unwrap_or(end_s);
                    super::caption_text(&s.trajectory, time_s, options.speed_unit)
                })
            })
            .flatten();
        if options.ui
            || options.legend
            || !headlines.is_empty()
            || !side_scales.is_empty()
            || caption.is_some()
        {
            let rows: Vec<ServeRow> = serves
                .iter()
                .map(|s| ServeRow::of_serve(s, options.speed_unit))
                .collect();
            let legends: Vec<overlay::Legend> = if options.legend {
                plans
                    .iter()
                    .zip(&rects)
                    .zip(&pane_cameras)
                    .zip(&scenes)
                    .map(|(((plan, rect), camera), scene)| overlay::Legend {
                        rect_px: *rect,
                        rows: plan
                            .serves
                            .iter()
                            .filter_map(|&i| rows.get(i).cloned())
                            .collect(),
                        note: court_note(serves, plan),
                        keep_clear_px: keep_clear_px(scene, *rect, camera),
                    })
                    .collect()
            } else {
                Vec::new()
            };
            let content = overlay::OverlayContent {
                panel: options.ui.then_some(rows.as_slice()),
                legends: &legends,
                headlines: &headlines,
                side_scales: &side_scales,
                caption: caption.as_deref(),
            };
            let overlay = self
                .overlay
                .get_or_insert_with(|| overlay::Overlay::new(&self.gpu));
            extra = overlay.encode(&self.gpu, &mut encoder, &target.view, size_px, &content);
        }
        let (buffer, padded) = target.encode_copy(&self.gpu, &mut encoder);
        extra.push(encoder.finish());
        self.gpu.queue.submit(extra);
        for scope in [out_of_memory, validation] {
            if let Some(error) = pollster::block_on(scope.pop()) {
                // The commands did not all run: a court layer they drew cannot be trusted.
                self.renderer.forget_court();
                return Err(RenderError::Gpu(error.to_string()).into());
            }
        }
        let rgba = read_rgba(&self.gpu, &buffer, padded, size_px)?;
        Ok(Picture {
            size_px,
            rgba,
            camera: pane_cameras
                .first()
                .copied()
                .unwrap_or(ViewName::Broadcast.camera(&[], size_px)),
            viewport_px: rects.first().copied().unwrap_or(area_px),
            panes: rects.into_iter().zip(pane_cameras).collect(),
        })
    }
}
