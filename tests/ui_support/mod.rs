//! The window's UI under egui_kittest, shared by the UI tests.
#![allow(dead_code)]

use std::time::Duration;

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
