//! The window's UI under egui_kittest, shared by the UI tests.
#![allow(dead_code)]

use egui_kittest::Harness;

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
