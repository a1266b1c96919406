//! The serve list: each serve's colour (click to recolour), visibility and name (click to
//! select; the editor below edits the selected one); add from the editor or a preset,
//! duplicate, delete, move up and down, all undoable; and the serve-set file (load, save).

use egui::{ComboBox, RichText, Ui};

use crate::render::palette;

use super::command::{Command, Commands};
use super::file_dialogs::DialogPurpose;
use super::serve_edit::ServeEdit;
use super::undo::UndoStack;
use super::{UiState, MAX_SERVES};

/// The first palette colour no serve uses (the palette by count when all are used).
pub fn unused_colour(serves: &[ServeEdit]) -> u32 {
    palette::TRAIL_COLOURS_SRGB
        .into_iter()
        .find(|c| serves.iter().all(|s| s.colour_srgb != *c))
        .unwrap_or_else(|| palette::trail_colour_srgb(serves.len()))
}

/// Adds `serve` at the end (in an unused colour, visible) and selects it.
pub fn add_serve(state: &mut UiState, mut serve: ServeEdit) {
    if state.serves.len() >= MAX_SERVES {
        return;
    }
    serve.colour_srgb = unused_colour(&state.serves);
    serve.visible = true;
    state.serves.push(serve);
    state.selected = state.serves.len() - 1;
}

/// Duplicates the selected serve right after it and selects the copy.
pub fn duplicate_selected(state: &mut UiState) {
    if state.serves.len() >= MAX_SERVES {
        return;
    }
    let Some(original) = state.serves.get(state.selected) else {
        return;
    };
    let mut copy = original.clone();
    copy.name = format!("{} (copy)", original.name);
    copy.colour_srgb = unused_colour(&state.serves);
    let at = state.selected + 1;
    state.serves.insert(at, copy);
    state.selected = at;
}

/// Deletes the selected serve (never the last one); Undo brings it back.
pub fn delete_selected(state: &mut UiState) {
    if state.serves.len() <= 1 {
        return;
    }
    state.serves.remove(state.selected);
    state.selected = state.selected.min(state.serves.len() - 1);
}

/// Moves the selected serve one place up (`-1`) or down (`+1`) the list.
pub fn move_selected(state: &mut UiState, by: isize) {
    let from = state.selected;
    let Some(to) = from.checked_add_signed(by) else {
        return;
    };
    if to >= state.serves.len() {
        return;
    }
    state.serves.swap(from, to);
    state.selected = to;
}

/// The most height the rows take (points) before they scroll: about twelve serves.
const LIST_MAX_HEIGHT: f32 = 280.0;

/// One serve's row: colour, visibility, number and name (click to select); `scroll_to`: the
/// selection changed elsewhere (a placement dot), so the selected row scrolls into view.
fn serve_row(ui: &mut Ui, state: &mut UiState, i: usize, scroll_to: bool) {
    ui.horizontal(|ui| {
        let serve = &mut state.serves[i];
        let mut rgb = palette::srgb_bytes(serve.colour_srgb);
        if ui
            .color_edit_button_srgb(&mut rgb)
            .on_hover_text("Colour")
            .changed()
        {
            serve.colour_srgb =
                (u32::from(rgb[0]) << 16) | (u32::from(rgb[1]) << 8) | u32::from(rgb[2]);
        }
        ui.checkbox(&mut serve.visible, "")
            .on_hover_text("Show in the view, plots and comparison");
        let label = format!("{}. {}", i + 1, serve.name);
        let text = if serve.visible {
            RichText::new(label)
        } else {
            RichText::new(label).weak()
        };
        let row = ui.selectable_label(state.selected == i, text);
        if row.clicked() {
            state.selected = i;
        }
        if scroll_to && state.selected == i {
            row.scroll_to_me(Some(egui::Align::Center));
        }
    });
}

/// The Undo or Redo button: enabled while there is a step `next` to take, its hover naming
/// the step and the keys; a click asks for `command`.
fn history_button(
    ui: &mut Ui,
    label: &str,
    next: Option<&str>,
    keys: &str,
    command: Command,
    commands: &mut Commands,
) {
    let nothing = format!("Nothing to {}", label.to_lowercase());
    let hint = next.map_or_else(
        || nothing.clone(),
        |what| format!("{label} {what} ({keys})"),
    );
    if ui
        .add_enabled(next.is_some(), egui::Button::new(label).small())
        .on_hover_text(hint)
        .on_disabled_hover_text(nothing)
        .clicked()
    {
        commands.push(command);
    }
}

/// Draws the list, its actions and the set file row.
pub fn serve_list_ui(
    ui: &mut Ui,
    state: &mut UiState,
    undo: &UndoStack,
    loading: Option<(u64, u64)>,
    commands: &mut Commands,
) {
    ui.horizontal(|ui| {
        ui.heading("Serves");
        history_button(
            ui,
            "Undo",
            undo.next_undo(),
            "Ctrl+Z",
            Command::Undo,
            commands,
        );
        history_button(
            ui,
            "Redo",
            undo.next_redo(),
            "Ctrl+Shift+Z, Ctrl+Y",
            Command::Redo,
            commands,
        );
    });
    // A tracked match fills the list: choose by server, serve and side (the placement panel
    // shows the same choice), and scroll.
    let tracked = state.serves.iter().any(|s| s.tracked.is_some());
    if tracked {
        super::placement_panel::filter_row(ui, &mut state.filter, &state.serves);
    }
    let shown: Vec<usize> = (0..state.serves.len())
        .filter(|&i| state.filter.admits(state.serves[i].tracked.as_ref()))
        .collect();
    if shown.len() < state.serves.len() {
        ui.label(
            RichText::new(format!(
                "{} of {} serves (filtered)",
                shown.len(),
                state.serves.len()
            ))
            .weak(),
        );
    }
    egui::ScrollArea::vertical()
        .id_salt("serve rows")
        .max_height(LIST_MAX_HEIGHT)
        .auto_shrink([false, true])
        .show(ui, |ui| {
            // The selection last drawn: when another panel changed it, its row is brought
            // into view.
            let id = ui.scope_id().with("selection drawn");
            let selected = state.selected;
            let moved = ui.data_mut(|d| {
                let before = d.get_temp::<usize>(id);
                d.insert_temp(id, selected);
                before != Some(selected)
            });
            for &i in &shown {
                serve_row(ui, state, i, moved);
            }
        });
    let count = state.serves.len();
    ui.horizontal_wrapped(|ui| {
        if ui
            .add_enabled(count < MAX_SERVES, egui::Button::new("Duplicate"))
            .on_hover_text("A copy of the selected serve, to change one thing")
            .clicked()
        {
            duplicate_selected(state);
        }
        if ui
            .add_enabled(count > 1, egui::Button::new("Delete"))
            .on_hover_text("Delete the selected serve (Undo brings it back)")
            .clicked()
        {
            delete_selected(state);
        }
        if ui
            .add_enabled(state.selected > 0, egui::Button::new("Move up"))
            .clicked()
        {
            move_selected(state, -1);
        }
        if ui
            .add_enabled(state.selected + 1 < count, egui::Button::new("Move down"))
            .clicked()
        {
            move_selected(state, 1);
        }
    });
    ui.horizontal_wrapped(|ui| {
        let can_add = count < MAX_SERVES;
        if ui
            .add_enabled(can_add, egui::Button::new("+ Add from editor"))
            .on_hover_text("A new serve with the editor's current values")
            .clicked()
        {
            if let Some(current) = state.serves.get(state.selected).cloned() {
                let n = state.serves.len() + 1;
                add_serve(
                    state,
                    ServeEdit {
                        name: format!("serve {n}"),
                        ..current
                    },
                );
            }
        }
        ui.add_enabled_ui(can_add, |ui| {
            let picker = ComboBox::from_id_salt("Add preset")
                .selected_text("Add preset…")
                .height(480.0)
                .show_ui(ui, |ui| {
                    for (group, names) in ServeEdit::preset_groups() {
                        ui.label(RichText::new(group).small().weak());
                        for name in names {
                            if ui.selectable_label(false, &name).clicked() {
                                match ServeEdit::from_preset(&name) {
                                    Ok(serve) => add_serve(state, serve),
                                    Err(e) => commands.warn(format!("preset {name}: {e}")),
                                }
                            }
                        }
                        ui.separator();
                    }
                });
            // Its text says what it does; screen readers get the same name.
            picker.response.widget_info(|| {
                egui::WidgetInfo::labeled(egui::Role::ComboBox, true, "Add preset")
            });
        });
    });
    if count >= MAX_SERVES {
        ui.label(
            RichText::new(format!(
                "At most {MAX_SERVES} serves: delete one to add another."
            ))
            .color(egui::Color32::from_rgb(0xE6, 0x9F, 0x00)),
        );
    }
    set_file_row(ui, state, loading, commands);
}

/// The set file's name, Load and Save; `loading`: a Load under way, with an import's serves
/// fitted so far and in all (shown as a bar).
fn set_file_row(
    ui: &mut Ui,
    state: &mut UiState,
    loading: Option<(u64, u64)>,
    commands: &mut Commands,
) {
    ui.horizontal(|ui| {
        ui.label("Set file");
        ui.add(
            egui::TextEdit::singleline(&mut state.export.set_path)
                .desired_width(ui.available_width())
                .hint_text("serves.toml"),
        )
        .on_hover_text(format!(
            "A serve-set TOML file (see the README), or a CourtVision match CSV to Load: {}",
            crate::user_folder::shown(std::path::Path::new(state.export.set_path.trim()))
        ));
    });
    ui.horizontal_wrapped(|ui| {
        let path = std::path::PathBuf::from(state.export.set_path.trim());
        let has_path = !state.export.set_path.trim().is_empty();
        let idle = loading.is_none();
        if ui
            .add_enabled(has_path && idle, egui::Button::new("Load"))
            .on_hover_text("Load the file named above")
            .clicked()
        {
            commands.push(Command::Load(path.clone()));
        }
        if ui
            .add_enabled(has_path, egui::Button::new("Save"))
            .on_hover_text("Save the list to the file named above")
            .clicked()
        {
            match save_set(state, &path) {
                Ok(said) => commands.say(said),
                Err(e) => commands.warn(e),
            }
        }
        if ui
            .add_enabled(idle, egui::Button::new("Open…"))
            .on_hover_text("Pick a serve set or a tracked match to load")
            .clicked()
        {
            commands.push(Command::Browse(DialogPurpose::LoadSet));
        }
        if ui
            .button("Save as…")
            .on_hover_text("Pick where to save the list")
            .clicked()
        {
            commands.push(Command::Browse(DialogPurpose::SaveSetAs));
        }
    });
    if let Some((done, total)) = loading.filter(|(_, total)| *total > 0) {
        ui.add(
            egui::ProgressBar::new(done as f32 / total as f32)
                .text(format!("fitting the match: {done} of {total} serves")),
        );
    }
}

/// Saves the list as a serve set in `path` (a temporary file, then a rename), making its
/// folder if missing; says what was saved where (the full path), or why not.
pub fn save_set(state: &UiState, path: &std::path::Path) -> Result<String, String> {
    crate::user_folder::make_parent(path)
        .map_err(|e| format!("not saved: {}: {e}", crate::user_folder::shown(path)))?;
    crate::serve_set::save(path, &state.serve_set()).map_err(|e| format!("not saved: {e}"))?;
    Ok(format!(
        "saved {} serves to {}",
        state.serves.len(),
        crate::user_folder::shown(path)
    ))
}
