//! The desktop window: a winit 0.30 [`ApplicationHandler`] that owns the window, the wgpu
//! surface and renderer, egui (through egui-winit for input and egui-wgpu for painting), the
//! simulation thread and the UI.
//!
//! A frame: take the newest simulation result (never waiting), run the UI (which says
//! which camera and size the 3D view needs), send the serves to the simulation if they
//! changed, draw the 3D pass into the view texture, draw egui (which shows that texture)
//! onto the surface, present. The simulation thread wakes the event loop with a user event
//! when a result is published, so a slider move is on screen one frame later.

mod frame_stats;
mod redraw;
mod sequence;
mod view_target;
mod window_gone;

use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use winit::application::ApplicationHandler;
use winit::event::WindowEvent;
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, EventLoopProxy};
use winit::window::{Window, WindowId};

use crate::render::interactive::{InteractiveRenderers, Motion};
use crate::render::{Camera, Gpu, Pane, Scene};
use crate::settings;
use crate::sim::analysis::AnalysisThread;
use crate::sim::SimThread;
use crate::snapshot::shot_thread::ScreenshotThread;
use crate::snapshot::{encode_egui_pass, window_scene, EguiFrame};
use crate::ui::window_panel::AnalysisRequest;
use crate::ui::{SpinLabUi, UiState, ViewImage};

pub use frame_stats::{FrameTimes, FRAME_STATS_ENV};

use frame_stats::FrameStats;

/// How often the state is saved while the window is open, when it changed (s).
const SAVE_INTERVAL: Duration = Duration::from_secs(5);

/// How the window is opened.
#[derive(Clone, Debug, Default)]
pub struct AppOptions {
    /// Print frame statistics to stderr.
    pub frame_stats: bool,
    /// MSAA sample count override (1 or 4); `None` uses 4 where supported.
    pub msaa_samples: Option<u32>,
}

/// Why the window could not run.
#[derive(Debug, thiserror::Error)]
pub enum AppError {
    /// No display to open a window on.
    #[error("cannot open the window: {0} (the headless subcommands, e.g. `spinlab snapshot`, need no display)")]
    NoDisplay(String),
    /// The window could not be created.
    #[error("cannot create the window: {0}")]
    Window(String),
    /// No graphics adapter could draw into the window.
    #[error("no graphics adapter can draw into the window: {0}")]
    NoAdapter(String),
    /// The device could not be opened.
    #[error("cannot open the graphics device: {0}")]
    Device(String),
    /// A worker thread (simulation, analysis, screenshots) could not start.
    #[error(transparent)]
    Sim(#[from] crate::sim::SpawnError),
    /// The event loop failed.
    #[error("event loop: {0}")]
    EventLoop(String),
    /// A signal ended the window (its number; the state was saved first).
    #[error("ended by signal {0} (the window's state was saved)")]
    Signal(i32),
    /// The window's state could not be saved when it closed (a full disk, a folder that
    /// cannot be made): the changes since the last good save are lost.
    #[error("the window's state was not saved: {0}")]
    NotSaved(String),
}

/// Wakes the event loop from other threads.
#[derive(Clone, Copy, Debug)]
pub enum UserEvent {
    /// The simulation thread published a result.
    SimFinished,
    /// The screenshot thread wrote a picture (or failed to).
    ScreenshotDone,
    /// SIGTERM, SIGINT or SIGHUP arrived (its number): save and exit.
    Signal(i32),
}

/// Opens the window and runs until it is closed.
pub fn run(options: AppOptions) -> Result<(), AppError> {
    let started = Instant::now();
    let event_loop = EventLoop::<UserEvent>::with_user_event()
        .build()
        .map_err(|e| AppError::NoDisplay(without_source_location(&e.to_string())))?;
    let mut app = App {
        started,
        options,
        proxy: event_loop.create_proxy(),
        running: None,
        error: None,
        signal: None,
    };
    watch_signals(event_loop.create_proxy());
    event_loop
        .run_app(&mut app)
        .map_err(|e| AppError::EventLoop(e.to_string()))?;
    if let Some(error) = app.error {
        return Err(error);
    }
    // The last save, at the close, must have worked: else say so and exit 1.
    match app.running.as_ref().and_then(|r| r.save_error.clone()) {
        Some(error) => Err(AppError::NotSaved(error)),
        None => app
            .signal
            .map_or(Ok(()), |signal| Err(AppError::Signal(signal))),
    }
}

/// Turns SIGTERM, SIGINT and SIGHUP into [`UserEvent::Signal`], so that a `kill`, a Ctrl+C in
/// the terminal or a closed terminal saves the window's state before it goes (it lost up to
/// 5 s of changes). Without the watch (the handlers cannot be installed) the signals keep
/// their default, which the log says.
fn watch_signals(proxy: EventLoopProxy<UserEvent>) {
    use signal_hook::consts::{SIGHUP, SIGINT, SIGTERM};
    let mut signals = match signal_hook::iterator::Signals::new([SIGTERM, SIGINT, SIGHUP]) {
        Ok(signals) => signals,
        Err(e) => {
            log::warn!("signals will end the window without saving: {e}");
            return;
        }
    };
    let watcher = std::thread::Builder::new()
        .name("spinlab-signals".into())
        .spawn(move || {
            for signal in signals.forever() {
                if proxy.send_event(UserEvent::Signal(signal)).is_err() {
                    return;
                }
            }
        });
    if let Err(e) = watcher {
        log::warn!("signals will end the window without saving: {e}");
    }
}

/// winit's OS errors start "os error at /path/file.rs:765: "; users need only the reason.
fn without_source_location(message: &str) -> String {
    match message.split_once(".rs:") {
        Some((_, rest)) if message.starts_with("os error at ") => rest
            .split_once(": ")
            .map_or(message, |(_, reason)| reason)
            .trim_end_matches('.')
            .to_string(),
        _ => message.to_string(),
    }
}

struct App {
    started: Instant,
    options: AppOptions,
    proxy: EventLoopProxy<UserEvent>,
    running: Option<Running>,
    error: Option<AppError>,
    /// The signal that ended the loop, if one did.
    signal: Option<i32>,
}

impl ApplicationHandler<UserEvent> for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.running.is_some() {
            return;
        }
        match Running::new(event_loop, &self.options, self.started, self.proxy.clone()) {
            Ok(running) => {
                running.window.request_redraw();
                self.running = Some(running);
            }
            Err(error) => {
                self.error = Some(error);
                event_loop.exit();
            }
        }
    }

    fn user_event(&mut self, event_loop: &ActiveEventLoop, event: UserEvent) {
        match event {
            UserEvent::SimFinished | UserEvent::ScreenshotDone => {
                if let Some(running) = &self.running {
                    running.window.request_redraw();
                }
            }
            UserEvent::Signal(signal) => {
                log::info!("signal {signal}: saving and closing");
                if let Some(running) = &mut self.running {
                    running.save_state();
                }
                self.signal = Some(signal);
                event_loop.exit();
            }
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        let Some(running) = self.running.as_mut() else {
            return;
        };
        // After a close, events still queued for a window that may be gone are not handled.
        if event_loop.exiting() {
            return;
        }
        // A window another program destroyed is closed (issue 16): save and exit 0.
        if let Err(window_gone::WindowGone(why)) =
            window_gone::window_call(|| running.window_event(event_loop, event))
        {
            log::info!("the window was closed by another program: {why}");
            running.save_state();
            event_loop.exit();
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        if let Some(running) = &mut self.running {
            match running.next_repaint {
                Some(at) if at <= Instant::now() => {
                    running.next_repaint = None;
                    running.window.request_redraw();
                    event_loop.set_control_flow(ControlFlow::Wait);
                }
                Some(at) => event_loop.set_control_flow(ControlFlow::WaitUntil(at)),
                None => event_loop.set_control_flow(ControlFlow::Wait),
            }
        }
    }

    fn exiting(&mut self, _event_loop: &ActiveEventLoop) {
        if let Some(running) = &mut self.running {
            running.save_state();
        }
    }
}

impl Running {
    /// One window event: to egui first, then what the window does with it.
    fn window_event(&mut self, event_loop: &ActiveEventLoop, event: WindowEvent) {
        // egui's answer to RedrawRequested says "repaint": asking again would loop at full CPU.
        if !matches!(event, WindowEvent::RedrawRequested) {
            let response = self.egui_state.on_window_event(&self.window, &event);
            if response.repaint {
                self.window.request_redraw();
            }
        }
        match event {
            WindowEvent::CloseRequested | WindowEvent::Destroyed => {
                self.save_state();
                event_loop.exit();
            }
            WindowEvent::Resized(size) => {
                self.resize([size.width, size.height]);
                self.window.request_redraw();
            }
            WindowEvent::RedrawRequested => {
                self.redraw(event_loop);
            }
            _ => {}
        }
    }
}

/// Everything that exists while the window is open.
struct Running {
    window: Arc<Window>,
    surface: wgpu::Surface<'static>,
    surface_config: wgpu::SurfaceConfiguration,
    gpu: Gpu,
    /// The view's renderers and the moving/still MSAA policy that picks one per frame.
    renderers: InteractiveRenderers,
    /// Why the last save failed (`None` once one works).
    save_error: Option<String>,
    egui_state: egui_winit::State,
    egui_renderer: egui_wgpu::Renderer,
    view: view_target::ViewTarget,
    sim: SimThread,
    /// Service-window maps and click-to-aim solves, off the UI thread.
    analysis: AnalysisThread,
    ui: SpinLabUi,
    stats: FrameStats,
    config_dir: Option<PathBuf>,
    saved_state: Option<UiState>,
    last_save: Instant,
    next_repaint: Option<Instant>,
    /// egui texture changes not yet applied (kept over frames the surface could not draw).
    pending_textures: egui::TexturesDelta,
    /// Renders and writes screenshots off the UI thread, at the size the user picked.
    screenshots: ScreenshotThread,
    /// The image sequence being written for the Export window, if any.
    sequence: Option<crate::snapshot::sequence_job::SequenceJob>,
    /// Wakes the loop from the threads.
    proxy: EventLoopProxy<UserEvent>,
}

impl Running {
    fn new(
        event_loop: &ActiveEventLoop,
        options: &AppOptions,
        started: Instant,
        proxy: EventLoopProxy<UserEvent>,
    ) -> Result<Self, AppError> {
        let config_dir = settings::config_dir();
        let (state, notice) = match &config_dir {
            Some(dir) => settings::load(dir),
            None => (
                UiState::default(),
                Some(
                    "no config directory (set SPINLAB_CONFIG_DIR or HOME): settings are not kept"
                        .into(),
                ),
            ),
        };
        if let Some(notice) = &notice {
            eprintln!("spinlab: {notice}");
        }

        let attributes = Window::default_attributes()
            .with_title("SpinLab — tennis serve physics")
            .with_inner_size(winit::dpi::LogicalSize::new(
                state.layout.window_size[0].clamp(640.0, 7680.0),
                state.layout.window_size[1].clamp(400.0, 4320.0),
            ))
            .with_min_inner_size(winit::dpi::LogicalSize::new(800.0, 500.0));
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| AppError::Window(e.to_string()))?,
        );
        let (gpu, surface) = open_gpu(event_loop, &window)?;
        let size = window.inner_size();
        let surface_config = surface_configuration(&gpu, &surface, [size.width, size.height])?;
        surface.configure(&gpu.device, &surface_config);

        let renderers = InteractiveRenderers::new(&gpu, options.msaa_samples);
        let mut egui_renderer = egui_wgpu::Renderer::new(
            &gpu.device,
            surface_config.format,
            egui_wgpu::RendererOptions::default(),
        );
        let view = view_target::ViewTarget::new(&gpu, &mut egui_renderer, [640, 400]);
        let context = egui::Context::default();
        let egui_state = egui_winit::State::new(
            context,
            egui::ViewportId::ROOT,
            &window,
            Some(window.scale_factor() as f32),
            window.theme(),
            Some(gpu.max_texture_side_px() as usize),
        );
        let analysis_proxy = proxy.clone();
        let shot_proxy = proxy.clone();
        let sequence_proxy = proxy.clone();
        let screenshots = ScreenshotThread::spawn(move || {
            let _ = shot_proxy.send_event(UserEvent::ScreenshotDone);
        })?;
        let sim = SimThread::spawn(move || {
            // The loop is gone only while the program exits.
            let _ = proxy.send_event(UserEvent::SimFinished);
        })?;
        let analysis = AnalysisThread::spawn(move || {
            let _ = analysis_proxy.send_event(UserEvent::SimFinished);
        })?;
        let mut ui = SpinLabUi::new(state.clone());
        if let Some(notice) = notice {
            ui.notice.say(notice);
        }
        log::info!("window adapter: {}", gpu.adapter_description());
        Ok(Self {
            window,
            surface,
            surface_config,
            gpu,
            renderers,
            save_error: None,
            egui_state,
            egui_renderer,
            view,
            sim,
            analysis,
            ui,
            stats: FrameStats::new(options.frame_stats, started),
            config_dir,
            saved_state: Some(state),
            last_save: Instant::now(),
            next_repaint: None,
            pending_textures: egui::TexturesDelta::default(),
            screenshots,
            sequence: None,
            proxy: sequence_proxy,
        })
    }

    fn resize(&mut self, size_px: [u32; 2]) {
        if size_px[0] == 0 || size_px[1] == 0 {
            return; // minimised
        }
        self.surface_config.width = size_px[0];
        self.surface_config.height = size_px[1];
        self.configure_surface();
        let logical = winit::dpi::PhysicalSize::new(size_px[0], size_px[1])
            .to_logical::<f32>(self.window.scale_factor());
        self.ui.state.layout.window_size = [logical.width, logical.height];
    }

    /// Configures the surface with `surface_config`; `false`, touching nothing, where the
    /// surface no longer has capabilities on the adapter: its window was destroyed by another
    /// program (`xdotool windowclose`, a window manager) and the close event is on its way.
    /// wgpu treats configuring such a surface as a validation error and panics.
    fn configure_surface(&self) -> bool {
        if self
            .surface
            .get_capabilities(&self.gpu.adapter)
            .formats
            .is_empty()
        {
            return false;
        }
        self.surface
            .configure(&self.gpu.device, &self.surface_config);
        true
    }

    fn save_state(&mut self) {
        let Some(dir) = &self.config_dir else {
            return;
        };
        if self.saved_state.as_ref() == Some(&self.ui.state) {
            return;
        }
        match settings::save(dir, &self.ui.state) {
            Ok(_) => {
                self.saved_state = Some(self.ui.state.clone());
                self.save_error = None;
            }
            Err(e) => {
                // Said once per failure, not every 5 s while it lasts.
                if self.save_error.as_deref() != Some(&e.to_string()) {
                    log::error!("{e}");
                }
                self.ui.notice.warn(format!("settings not saved: {e}"));
                self.save_error = Some(e.to_string());
            }
        }
        self.last_save = Instant::now();
    }
}

impl Running {
    /// Hands the requested screenshot to the screenshot thread with a copy of the UI (the
    /// frame goes on; the notice says "saving…" until the thread reports).
    fn take_screenshot(&mut self, shot: &crate::ui::ScreenshotRequest) {
        let started = Instant::now();
        self.screenshots
            .request(self.ui.screenshot_copy(), shot.clone());
        log::info!(
            "screenshot handed off in {:.2} ms",
            started.elapsed().as_secs_f64() * 1e3
        );
        self.ui.notice.say(format!(
            "saving screenshot {}×{} to {}…",
            shot.size_px[0],
            shot.size_px[1],
            crate::user_folder::shown(&shot.path)
        ));
    }
}

/// The device and the window's surface, opened as every device is ([`Gpu::for_window`]).
fn open_gpu(
    event_loop: &ActiveEventLoop,
    window: &Arc<Window>,
) -> Result<(Gpu, wgpu::Surface<'static>), AppError> {
    let display = || -> Box<dyn wgpu::wgt::WgpuHasDisplayHandle> {
        Box::new(event_loop.owned_display_handle())
    };
    let surface = |instance: &wgpu::Instance| instance.create_surface(window.clone());
    Gpu::for_window(&crate::render::device::WindowTarget {
        display: &display,
        surface: &surface,
    })
    .map_err(|e| match e {
        crate::render::RenderError::NoAdapter { detail, .. } => AppError::NoAdapter(detail),
        other => AppError::Device(other.to_string()),
    })
}

/// A gamma-space (non-sRGB) format egui paints best into, the size of the window.
fn surface_configuration(
    gpu: &Gpu,
    surface: &wgpu::Surface<'static>,
    size_px: [u32; 2],
) -> Result<wgpu::SurfaceConfiguration, AppError> {
    let capabilities = surface.get_capabilities(&gpu.adapter);
    let format = [
        wgpu::TextureFormat::Bgra8Unorm,
        wgpu::TextureFormat::Rgba8Unorm,
    ]
    .into_iter()
    .find(|f| capabilities.formats.contains(f))
    .or_else(|| capabilities.formats.first().copied())
    .ok_or_else(|| AppError::NoAdapter("the surface offers no format".into()))?;
    let alpha_mode = capabilities
        .alpha_modes
        .first()
        .copied()
        .unwrap_or(wgpu::CompositeAlphaMode::Auto);
    let mut config = surface
        .get_default_config(&gpu.adapter, size_px[0].max(1), size_px[1].max(1))
        .ok_or_else(|| AppError::NoAdapter("the surface is not supported by the adapter".into()))?;
    config.format = format;
    config.alpha_mode = alpha_mode;
    config.present_mode = wgpu::PresentMode::AutoVsync;
    config.desired_maximum_frame_latency = 2;
    config.view_formats = vec![];
    Ok(config)
}
