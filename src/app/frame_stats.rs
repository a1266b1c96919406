//! Frame timing for `SPINLAB_FRAME_STATS=1` (or `spinlab --frame-stats`): time from start to
//! the first presented frame, and the UI thread's time per frame, printed to stderr every
//! two seconds as medians and maxima.

use std::time::{Duration, Instant};

/// The environment variable that turns the statistics on.
pub const FRAME_STATS_ENV: &str = "SPINLAB_FRAME_STATS";

/// Where one frame's time on the UI thread went (ms).
#[derive(Clone, Copy, Debug, Default)]
pub struct FrameTimes {
    /// egui: input, layout of every panel, tessellation.
    pub ui_ms: f64,
    /// Scene building, the 3D pass and the egui pass encoded and submitted.
    pub draw_ms: f64,
    /// Acquiring and presenting the surface texture.
    pub present_ms: f64,
    /// The whole frame, from the redraw event to after the present.
    pub total_ms: f64,
}

/// Collects frame times and prints summaries.
pub struct FrameStats {
    enabled: bool,
    started: Instant,
    first_frame_logged: bool,
    window_start: Instant,
    frames: Vec<FrameTimes>,
}

impl FrameStats {
    /// Statistics for a program that started at `started`, printed only if `enabled`.
    pub fn new(enabled: bool, started: Instant) -> Self {
        Self {
            enabled,
            started,
            first_frame_logged: false,
            window_start: Instant::now(),
            frames: Vec::new(),
        }
    }

    /// Records a presented frame.
    pub fn record(&mut self, times: FrameTimes, serves: usize, view_px: [u32; 2]) {
        if !self.enabled {
            return;
        }
        if !self.first_frame_logged {
            self.first_frame_logged = true;
            eprintln!(
                "frame stats: first frame presented {:.0} ms after start",
                self.started.elapsed().as_secs_f64() * 1e3
            );
            self.window_start = Instant::now();
            return;
        }
        self.frames.push(times);
        let elapsed = self.window_start.elapsed();
        if elapsed >= Duration::from_secs(2) {
            let summary = |f: fn(&FrameTimes) -> f64| {
                let mut v: Vec<f64> = self.frames.iter().map(f).collect();
                v.sort_by(f64::total_cmp);
                (v[v.len() / 2], v[v.len() - 1])
            };
            let (ui50, uimax) = summary(|t| t.ui_ms);
            let (draw50, drawmax) = summary(|t| t.draw_ms);
            let (present50, presentmax) = summary(|t| t.present_ms);
            let (total50, totalmax) = summary(|t| t.total_ms);
            eprintln!(
                "frame stats: {} frames in {:.1} s ({:.1} fps), {serves} serves, view {}x{} px; \
                 median/max ms: ui {ui50:.1}/{uimax:.1}, draw {draw50:.1}/{drawmax:.1}, \
                 present {present50:.1}/{presentmax:.1}, total {total50:.1}/{totalmax:.1}",
                self.frames.len(),
                elapsed.as_secs_f64(),
                self.frames.len() as f64 / elapsed.as_secs_f64(),
                view_px[0],
                view_px[1],
            );
            self.frames.clear();
            self.window_start = Instant::now();
        }
    }
}
