//! The window's UI under egui_kittest, shared by the UI tests.
#![allow(dead_code)]

use std::time::Duration;

use egui::accesskit::Role;
use egui::{Modifiers, PointerButton, Pos2};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

use spinlab::sim::SimThread;
use spinlab::ui::{SpinLabUi, UiState, ViewImage};

/// A harness around the whole window's UI in `state`, `size` points large.
pub fn window_harness(state: UiState, size: [f32; 2]) -> Harness<'static, SpinLabUi> {
    Harness::builder()
        .with_size(egui::vec2(size[0], size[1]))
        .build_ui_state(
            |ui, app: &mut SpinLabUi| {
                app.ui(ui, ViewImage::default());
            },
            SpinLabUi::new(state),
        )
}

/// The default state with playback paused, so frames settle.
pub fn paused() -> UiState {
    let mut state = UiState::default();
    state.playback.playing = false;
    state
}

/// What the app does between frames: send changed serves, take the result. The test waits
/// for it (the window never does).
pub fn simulate(harness: &mut Harness<'static, SpinLabUi>, sim: &mut SimThread) {
    if let Some(serves) = harness.state_mut().take_changed_serves() {
        let generation = sim.request(serves);
        let result = sim
            .wait_for(generation, Duration::from_secs(30))
            .expect("simulation result within 30 s");
        harness.state_mut().set_results(result);
    }
    harness.run_steps(2);
}

/// The window at 1280×800 with the default serve, paused, stepping 1/60 s a frame (as the
/// window does, so that a double-click's two clicks fall within egui's 0.3 s), settled: the
/// bottom panels take a few frames to reach their heights.
pub fn window_at_60_hz(state: UiState) -> Harness<'static, SpinLabUi> {
    window_at_60_hz_sized(state, [1280.0, 800.0])
}

/// [`window_at_60_hz`] in a window `size` points large (a tall one shows the whole editor).
pub fn window_at_60_hz_sized(state: UiState, size: [f32; 2]) -> Harness<'static, SpinLabUi> {
    let mut harness = Harness::builder()
        .with_size(egui::vec2(size[0], size[1]))
        .with_step_dt(1.0 / 60.0)
        .build_ui_state(
            |ui, app: &mut SpinLabUi| {
                app.ui(ui, ViewImage::default());
            },
            SpinLabUi::new(state),
        );
    harness.run_steps(60);
    harness
}

pub fn rail(harness: &Harness<'static, SpinLabUi>, label: &str) -> egui::Rect {
    harness.get_by_role_and_label(Role::Slider, label).rect()
}

/// Where the handle of `label` is drawn for `value` over its rail `lo..=hi` (the handle's
/// radius, 0.4 of the rail's height, is kept free at each end).
pub fn handle_x(rect: egui::Rect, value: f64, (lo, hi): (f64, f64)) -> f32 {
    let r = rect.height() * 0.4;
    let span = rect.width() - 2.0 * r;
    rect.left() + r + ((value - lo) / (hi - lo)) as f32 * span
}

pub fn press(harness: &mut Harness<'static, SpinLabUi>, at: Pos2, pressed: bool) {
    harness.event(egui::Event::PointerButton {
        pos: at,
        button: PointerButton::Primary,
        pressed,
        modifiers: Modifiers::NONE,
    });
    harness.run_steps(1);
}

pub fn move_to(harness: &mut Harness<'static, SpinLabUi>, at: Pos2) {
    harness.event(egui::Event::PointerMoved(at));
    harness.run_steps(1);
}

/// Drags the handle of slider `label` (now at `value`, its rail over `rail_range`) by `dx_px`
/// in one-pixel moves, Shift held or not.
pub fn drag_slider(
    harness: &mut Harness<'static, SpinLabUi>,
    label: &str,
    value: f64,
    rail_range: (f64, f64),
    dx_px: i32,
    shift: bool,
) {
    let rect = rail(harness, label);
    let start = Pos2::new(handle_x(rect, value, rail_range), rect.center().y);
    move_to(harness, start);
    if shift {
        harness.event(egui::Event::ModifiersChanged(Modifiers::SHIFT));
    }
    press(harness, start, true);
    for px in 1..=dx_px.abs() {
        move_to(
            harness,
            start + egui::vec2((px * dx_px.signum()) as f32, 0.0),
        );
    }
    press(harness, start + egui::vec2(dx_px as f32, 0.0), false);
    harness.event(egui::Event::ModifiersChanged(Modifiers::NONE));
    harness.run_steps(1);
}

/// Every text egui painted in the last frame.
pub fn painted_texts(harness: &Harness<'static, SpinLabUi>) -> Vec<String> {
    fn collect(shape: &egui::Shape, out: &mut Vec<String>) {
        match shape {
            egui::Shape::Text(text) => out.push(text.galley.text().to_string()),
            egui::Shape::Vec(shapes) => shapes.iter().for_each(|s| collect(s, out)),
            _ => {}
        }
    }
    let mut out = Vec::new();
    for clipped in &harness.output().shapes {
        collect(&clipped.shape, &mut out);
    }
    out
}
