//! Keyboard shortcuts and their help window. Keys are taken (consumed) at the start of a
//! frame, before any widget sees them, unless a text field is being typed into.

use egui::{Context, Key, Modifiers};

use crate::render::ViewName;

use super::SpinLabUi;

/// Every shortcut and what it does, as the help window lists them.
pub const SHORTCUTS: [(&str, &str); 17] = [
    ("Space", "play / pause"),
    ("R", "restart"),
    ("Left / Right arrow", "one frame back / on"),
    ("Shift + Left / Right", "0.1 s back / on"),
    ("1 to 5", "broadcast, side, top, receiver, server view"),
    ("Left drag", "orbit"),
    ("Right drag, Shift + drag", "pan"),
    ("Wheel", "zoom"),
    ("Double click", "reset the view"),
    ("Click a number", "type a value (Enter to apply)"),
    ("S", "screenshot (size and panels in Export…)"),
    ("W", "service window panel"),
    ("Ctrl + click the court", "aim the selected serve there"),
    ("Ctrl + Z", "undo the last change to the serve list"),
    ("F1 or ?", "this help"),
    ("Esc", "close this help, or the Export window"),
    ("Ctrl + Q", "quit (the state is saved)"),
];

/// Applies this frame's shortcut keys to `app`.
pub fn handle(app: &mut SpinLabUi, ctx: &Context, end_s: f64) {
    if ctx.input_mut(|i| i.consume_key(Modifiers::COMMAND, Key::Q)) {
        app.quit_requested = true;
    }
    if ctx.egui_wants_keyboard_input() {
        return;
    }
    if ctx.input_mut(|i| i.consume_key(Modifiers::COMMAND, Key::Z)) && !app.undo_last() {
        app.notice = Some("nothing to undo".into());
    }
    let pressed = |key: Key| ctx.input_mut(|i| i.consume_key(Modifiers::NONE, key));
    if pressed(Key::Space) {
        app.state.playback.toggle(end_s);
    }
    if pressed(Key::W) {
        app.state.window_panel.open = !app.state.window_panel.open;
    }
    if pressed(Key::S) {
        app.request_screenshot();
    }
    if pressed(Key::R) {
        app.state.playback.restart();
    }
    // Shifted first: egui's plain match ignores a held Shift, so it would take Shift+→ as
    // one frame. Every press in the frame counts: presses, or a held key's repeats, come
    // faster than a CPU-drawn window's frames.
    let presses = |modifiers: Modifiers, key: Key| {
        ctx.input_mut(|i| i.count_and_consume_key(modifiers, key)) as f64
    };
    let shifted_steps =
        presses(Modifiers::SHIFT, Key::ArrowRight) - presses(Modifiers::SHIFT, Key::ArrowLeft);
    let frame_steps =
        presses(Modifiers::NONE, Key::ArrowRight) - presses(Modifiers::NONE, Key::ArrowLeft);
    let frames = 6.0 * shifted_steps + frame_steps;
    if frames != 0.0 {
        app.state.playback.step(frames, end_s);
    }
    let question = ctx.input(|i| {
        i.events
            .iter()
            .any(|e| matches!(e, egui::Event::Text(t) if t == "?"))
    });
    if pressed(Key::F1) || question {
        app.show_help = !app.show_help;
    }
    if (app.show_help || app.show_export) && pressed(Key::Escape) {
        if app.show_help {
            app.show_help = false;
        } else {
            app.show_export = false;
        }
    }
    let views = [Key::Num1, Key::Num2, Key::Num3, Key::Num4, Key::Num5];
    for (key, view) in views.into_iter().zip(ViewName::ALL) {
        if pressed(key) {
            app.go_to_view(view);
        }
    }
}

/// The shortcut list, in a window the user can close.
pub fn help_window(ctx: &Context, open: &mut bool) {
    egui::Window::new("Keyboard shortcuts")
        .open(open)
        .collapsible(false)
        .resizable(false)
        .anchor(egui::Align2::CENTER_CENTER, egui::Vec2::ZERO)
        .show(ctx, |ui| {
            egui::Grid::new("shortcuts").num_columns(2).show(ui, |ui| {
                for (keys, action) in SHORTCUTS {
                    ui.strong(keys);
                    ui.label(action);
                    ui.end_row();
                }
            });
        });
}
