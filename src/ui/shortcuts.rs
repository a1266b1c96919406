//! Keyboard shortcuts and their help window. Keys are taken (consumed) at the start of a
//! frame, before any widget sees them, unless a text field is being typed into.

use egui::{Context, Key, Modifiers};

use crate::render::ViewName;

use super::command::{Command, Commands};
use super::UiState;

/// Every shortcut and what it does, as the help window lists them.
pub const SHORTCUTS: [(&str, &str); 22] = [
    ("Space", "play / pause"),
    ("R", "restart"),
    ("Left / Right arrow", "one frame back / on"),
    ("Shift + Left / Right", "0.1 s back / on"),
    (
        "1 to 6",
        "broadcast, side, top, receiver, server view, call close-up",
    ),
    ("Left drag", "orbit"),
    ("Right drag, Shift + drag", "pan"),
    ("Wheel", "zoom"),
    ("Double click", "reset the view"),
    ("Click a number", "type a value (Enter to apply)"),
    ("S", "screenshot (size and panels in Export…)"),
    ("W", "service window panel"),
    ("P", "placement panel (where the serves bounced)"),
    ("Ctrl + click the court", "aim the selected serve there"),
    (
        "Ctrl + Z",
        "undo the last edit (a drag, a typed value, a preset, the list, an aim)",
    ),
    ("Ctrl + Shift + Z, Ctrl + Y", "redo what was undone"),
    (
        "Click a slider, then the arrow keys or the wheel",
        "step it by its resolution",
    ),
    ("Shift + drag a slider", "a tenth of the speed"),
    ("Double click a slider", "back to the preset's value"),
    ("F1 or ?", "this help"),
    ("Esc", "close this help, or the Export window"),
    ("Ctrl + Q", "quit (the state is saved)"),
];

/// Takes this frame's shortcut keys: the playback and the service-window panel change in
/// `state`, the rest is asked for in `commands`. `dialog_open`: the help or the export window
/// is shown (Esc closes it).
pub fn handle(
    ctx: &Context,
    state: &mut UiState,
    dialog_open: bool,
    end_s: f64,
    commands: &mut Commands,
) {
    if ctx.input_mut(|i| i.consume_key(Modifiers::COMMAND, Key::Q)) {
        commands.push(Command::Quit);
    }
    // Typing (a name, a number) keeps its keys; a focused slider keeps only the arrows.
    if ctx.text_edit_focused() {
        return;
    }
    let widget_focused = ctx.egui_wants_keyboard_input();
    // Redo first: egui's match of Ctrl+Z ignores a held Shift.
    if ctx.input_mut(|i| {
        i.consume_key(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z)
            || i.consume_key(Modifiers::COMMAND, Key::Y)
    }) {
        commands.push(Command::Redo);
    }
    if ctx.input_mut(|i| i.consume_key(Modifiers::COMMAND, Key::Z)) {
        commands.push(Command::Undo);
    }
    let pressed = |key: Key| ctx.input_mut(|i| i.consume_key(Modifiers::NONE, key));
    if pressed(Key::Space) {
        state.playback.toggle(end_s);
    }
    if pressed(Key::W) {
        state.window_panel.open = !state.window_panel.open;
    }
    if pressed(Key::P) {
        state.placement.open = !state.placement.open;
    }
    if pressed(Key::S) {
        commands.push(Command::Screenshot);
    }
    if pressed(Key::R) {
        state.playback.restart();
    }
    // Shifted first: egui's plain match ignores a held Shift, so it would take Shift+→ as
    // one frame. Every press in the frame counts: presses, or a held key's repeats, come
    // faster than a CPU-drawn window's frames.
    let presses = |modifiers: Modifiers, key: Key| {
        ctx.input_mut(|i| i.count_and_consume_key(modifiers, key)) as f64
    };
    let presses = |modifiers: Modifiers, key: Key| {
        if widget_focused {
            0.0
        } else {
            presses(modifiers, key)
        }
    };
    let shifted_steps =
        presses(Modifiers::SHIFT, Key::ArrowRight) - presses(Modifiers::SHIFT, Key::ArrowLeft);
    let frame_steps =
        presses(Modifiers::NONE, Key::ArrowRight) - presses(Modifiers::NONE, Key::ArrowLeft);
    let frames = 6.0 * shifted_steps + frame_steps;
    if frames != 0.0 && !widget_focused {
        state.playback.step(frames, end_s);
    }
    let question = ctx.input(|i| {
        i.events
            .iter()
            .any(|e| matches!(e, egui::Event::Text(t) if t == "?"))
    });
    if pressed(Key::F1) || question {
        commands.push(Command::ToggleHelp);
    }
    if dialog_open && pressed(Key::Escape) {
        commands.push(Command::CloseDialog);
    }
    let views = [
        Key::Num1,
        Key::Num2,
        Key::Num3,
        Key::Num4,
        Key::Num5,
        Key::Num6,
    ];
    for (key, view) in views.into_iter().zip(ViewName::ALL) {
        if pressed(key) {
            commands.push(Command::GoToView(view));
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
