//! Playback: play/pause, restart, scrub, slow motion and frame steps. The ball moves at real
//! time scaled by the chosen rate; the clock is advanced by the frame's elapsed time.

use egui::Ui;
use serde::{Deserialize, Serialize};

/// The slow-motion rates offered, with their labels.
pub const RATES: [(f64, &str); 4] = [(1.0, "1×"), (0.5, "½×"), (0.25, "¼×"), (0.1, "1/10×")];

/// One frame step (s of serve time): a 60 fps video frame.
pub const FRAME_STEP_S: f64 = 1.0 / 60.0;

/// The playback clock.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct Playback {
    /// Time since contact (s).
    #[serde(skip)]
    pub time_s: f64,
    /// Whether the clock runs.
    #[serde(skip)]
    pub playing: bool,
    /// Serve seconds per real second (1, ½, ¼ or ⅒).
    pub rate: f64,
}

impl Default for Playback {
    fn default() -> Self {
        Self {
            time_s: 0.0,
            playing: true,
            rate: 0.25,
        }
    }
}

impl Playback {
    /// Advances the clock by a frame of `dt_real_s` when playing; stops at `end_s` (an
    /// `end_s` of 0, nothing simulated yet, holds the clock at 0 still playing).
    pub fn advance(&mut self, dt_real_s: f64, end_s: f64) {
        if self.playing && end_s > 0.0 {
            self.time_s += dt_real_s.clamp(0.0, 0.1) * self.rate;
            if self.time_s >= end_s {
                self.time_s = end_s;
                self.playing = false;
            }
        }
        self.time_s = self.time_s.clamp(0.0, end_s.max(0.0));
    }

    /// Play or pause; playing from the end starts again.
    pub fn toggle(&mut self, end_s: f64) {
        if !self.playing && self.time_s >= end_s {
            self.time_s = 0.0;
        }
        self.playing = !self.playing;
    }

    /// Back to the racket, playing.
    pub fn restart(&mut self) {
        self.time_s = 0.0;
        self.playing = true;
    }

    /// Pauses and moves by `frames` frame steps (negative = back).
    pub fn step(&mut self, frames: f64, end_s: f64) {
        self.playing = false;
        self.time_s = (self.time_s + frames * FRAME_STEP_S).clamp(0.0, end_s.max(0.0));
    }
}

/// The timeline bar: buttons, the scrub slider and the rate picker.
pub fn timeline_ui(ui: &mut Ui, playback: &mut Playback, end_s: f64) {
    ui.horizontal_wrapped(|ui| {
        let play_label = if playback.playing { "Pause" } else { "Play" };
        if ui.button(play_label).on_hover_text("Space").clicked() {
            playback.toggle(end_s);
        }
        if ui.button("Restart").on_hover_text("R").clicked() {
            playback.restart();
        }
        if ui
            .button("< Frame")
            .on_hover_text("One frame back (Left arrow)")
            .clicked()
        {
            playback.step(-1.0, end_s);
        }
        if ui
            .button("Frame >")
            .on_hover_text("One frame on (Right arrow)")
            .clicked()
        {
            playback.step(1.0, end_s);
        }
        ui.separator();
        for (rate, label) in RATES {
            if ui
                .selectable_label((playback.rate - rate).abs() < 1e-9, label)
                .clicked()
            {
                playback.rate = rate;
            }
        }
    });
    ui.horizontal(|ui| {
        // The value box and the label take about 125 points.
        ui.spacing_mut().slider_width = (ui.available_width() - 125.0).max(100.0);
        let mut t = playback.time_s;
        let response = ui.add(
            egui::Slider::new(&mut t, 0.0..=end_s.max(1e-3))
                .text("Time")
                .suffix(" s")
                .fixed_decimals(3)
                // Never: with clamping on, the slider rounds the value it is given to its
                // decimals every frame, which would quantize slow motion to whole ms.
                .clamping(egui::SliderClamping::Never),
        );
        if response.changed() {
            playback.time_s = t.clamp(0.0, end_s.max(0.0));
            if response.dragged() {
                playback.playing = false;
            }
        }
    });
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn quarter_speed_covers_a_quarter_of_real_time() {
        let mut p = Playback {
            rate: 0.25,
            ..Playback::default()
        };
        for _ in 0..60 {
            p.advance(1.0 / 60.0, 10.0);
        }
        assert!((p.time_s - 0.25).abs() < 1e-9, "{}", p.time_s);
    }

    #[test]
    fn playback_stops_at_the_end_and_play_starts_again() {
        let mut p = Playback::default();
        p.advance(0.1, 0.01);
        assert!(!p.playing && p.time_s == 0.01);
        p.toggle(0.01);
        assert!(p.playing && p.time_s == 0.0);
    }
}
