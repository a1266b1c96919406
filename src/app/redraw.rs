//! One frame of the window: egui's pass, the 3D view's panes drawn by the renderer the
//! moving/still policy picks, the analysis and simulation requests the frame raised, and
//! the next repaint.

use super::*;

impl Running {
    pub(super) fn redraw(&mut self, event_loop: &ActiveEventLoop) {
        let frame_start = Instant::now();
        if let Some(result) = self.sim.latest() {
            self.ui.set_results(result);
        }
        for result in self.analysis.poll() {
            self.ui.set_analysis(result);
        }
        for failure in [self.sim.failure(), self.analysis.failure()]
            .into_iter()
            .flatten()
        {
            log::error!("{failure}");
            self.ui.notice.warn(failure);
        }
        for done in self.screenshots.poll() {
            self.ui.notice.report(match done.result {
                Ok([w, h]) => Ok(format!(
                    "screenshot {w}×{h} saved to {} ({:.0} ms)",
                    crate::user_folder::shown(&done.request.path),
                    done.elapsed_ms
                )),
                Err(e) => {
                    self.ui.export.release_shot_path(&done.request.path);
                    Err(format!("screenshot not saved: {e}"))
                }
            });
        }
        let raw_input = self.egui_state.take_egui_input(&self.window);
        let image = ViewImage {
            texture: Some(self.view.texture_id),
            drawn_beneath: false,
        };
        let ui = &mut self.ui;
        let mut request = None;
        let context = self.egui_state.egui_ctx().clone();
        let mut output = context.run_ui(raw_input, |egui_ui| request = Some(ui.ui(egui_ui, image)));
        self.pending_textures
            .append(std::mem::take(&mut output.textures_delta));
        self.egui_state.handle_platform_output_with_event_loop(
            &self.window,
            event_loop,
            output.platform_output,
        );
        if let Some(serves) = self.ui.take_changed_serves() {
            self.sim.request(serves);
        }
        for request in std::mem::take(&mut self.ui.analysis.outgoing) {
            match request {
                AnalysisRequest::Window { serve, grid } => {
                    self.analysis.request_window(serve, grid);
                }
                AnalysisRequest::Aim { serve, target_m } => {
                    self.analysis.request_aim(serve, target_m);
                }
                AnalysisRequest::Sweep(request) => {
                    self.analysis.request_sweep(*request);
                }
                AnalysisRequest::Scatter(request) => {
                    self.analysis.request_scatter(request);
                }
            }
        }
        if let Some(shot) = self.ui.export.screenshot.take() {
            self.take_screenshot(&shot);
        }
        self.follow_sequence();

        let primitives = context.tessellate(output.shapes, output.pixels_per_point);
        let ui_done = Instant::now();

        let frame = match self.surface.get_current_texture() {
            wgpu::CurrentSurfaceTexture::Success(frame)
            | wgpu::CurrentSurfaceTexture::Suboptimal(frame) => frame,
            wgpu::CurrentSurfaceTexture::Outdated | wgpu::CurrentSurfaceTexture::Lost => {
                if self.configure_surface() {
                    self.window.request_redraw();
                }
                return;
            }
            wgpu::CurrentSurfaceTexture::Timeout
            | wgpu::CurrentSurfaceTexture::Occluded
            | wgpu::CurrentSurfaceTexture::Validation => {
                self.window.request_redraw();
                return;
            }
        };
        let acquired = Instant::now();
        let target = frame
            .texture
            .create_view(&wgpu::TextureViewDescriptor::default());
        let mut encoder = self
            .gpu
            .device
            .create_command_encoder(&wgpu::CommandEncoderDescriptor {
                label: Some("frame"),
            });
        let mut commands = Vec::new();
        if let Some(request) = request {
            self.view
                .resize(&self.gpu, &mut self.egui_renderer, request.size_px);
            let scenes: Vec<Scene<'_>> = request
                .panes
                .iter()
                .enumerate()
                .map(|(i, pane)| {
                    let view = self.ui.shown.pane_view(&self.ui.state.compare, i);
                    window_scene(&self.ui, &pane.serves, view, request.time_s)
                })
                .collect();
            let cameras: Vec<Camera> = request.panes.iter().map(|p| p.camera).collect();
            let motion = Motion {
                playing: self.ui.state.playback.playing,
                input: self.ui.shown.rig.goal.is_some()
                    || self.egui_state.is_any_pointer_button_down()
                    || context.egui_is_using_pointer(),
            };
            let renderer = self.renderers.pick(&cameras, motion);
            let prepared: Vec<_> = scenes
                .iter()
                .map(|scene| renderer.prepare(&self.gpu, scene))
                .collect();
            // The panes were laid out for the requested size; the texture may be clamped.
            let [w, h] = self.view.size_px;
            let panes: Vec<Pane<'_>> = request
                .panes
                .iter()
                .zip(&prepared)
                .filter(|(pane, _)| pane.viewport_px[0] < w && pane.viewport_px[1] < h)
                .map(|(pane, prepared)| {
                    let [x, y, pw, ph] = pane.viewport_px;
                    Pane {
                        viewport_px: [x, y, pw.min(w - x), ph.min(h - y)],
                        camera: &pane.camera,
                        prepared,
                    }
                })
                .collect();
            renderer.encode_panes(
                &self.gpu,
                &mut encoder,
                &self.view.render_view,
                self.view.size_px,
                &panes,
            );
            self.view.encode_publish(&mut encoder);
        }
        let size_px = [self.surface_config.width, self.surface_config.height];
        commands.extend(encode_egui_pass(
            &mut self.egui_renderer,
            &self.gpu,
            &mut encoder,
            &target,
            EguiFrame {
                size_px,
                pixels_per_point: output.pixels_per_point,
                primitives: &primitives,
                textures: std::mem::take(&mut self.pending_textures),
                load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
            },
        ));
        commands.push(encoder.finish());
        self.gpu.queue.submit(commands);
        let drawn = Instant::now();
        self.window.pre_present_notify();
        self.gpu.queue.present(frame);
        let presented = Instant::now();

        let ms = |a: Instant, b: Instant| (b - a).as_secs_f64() * 1e3;
        self.stats.record(
            FrameTimes {
                ui_ms: ms(frame_start, ui_done),
                draw_ms: ms(acquired, drawn),
                present_ms: ms(ui_done, acquired) + ms(drawn, presented),
                total_ms: ms(frame_start, presented),
            },
            self.ui.state.serves.len(),
            self.view.size_px,
        );

        let repaint_delay = output
            .viewport_output
            .get(&egui::ViewportId::ROOT)
            .map_or(Duration::MAX, |v| v.repaint_delay);
        if repaint_delay.is_zero() {
            self.window.request_redraw();
        } else if repaint_delay < Duration::from_secs(3600) {
            self.next_repaint = Some(Instant::now() + repaint_delay);
        } else if self.renderers.settle_pending() {
            // Nothing moves any more: one more frame, antialiased, shortly.
            self.next_repaint = Some(Instant::now() + Duration::from_millis(150));
        }
        if self.last_save.elapsed() >= SAVE_INTERVAL {
            self.save_state();
        }
        if self.ui.quit_requested {
            self.save_state();
            event_loop.exit();
        }
    }
}
