//! The window's top bar: units, panels, layout, views, the service window, Export, help.

use super::command::{Command, Commands};
use super::view_state::ViewState;
use super::{SpeedUnit, UiState};
use crate::render::{Layout, MAX_SPLIT_PANES};

/// Draws the top bar, editing `state`'s units and layout (and `shown`'s pane cameras when
/// Split's cameras are linked or freed); a view, Export or help asks in `commands`.
pub fn top_bar(
    ui: &mut egui::Ui,
    state: &mut UiState,
    shown: &mut ViewState,
    commands: &mut Commands,
) {
    egui::Panel::top("top bar").show(ui, |ui| {
        // Wrapped, as a last resort: in Split the extra boxes must not push Export and ? off
        // a narrow window (at 1280 px everything fits on one row).
        ui.horizontal_wrapped(|ui| {
            ui.strong("SpinLab");
            ui.add_space(6.0);
            // The units alone (no "Speed in" label): Split's boxes must fit on the row.
            for unit in SpeedUnit::ALL {
                ui.selectable_value(&mut state.units, unit, unit.symbol())
                    .on_hover_text(format!("Speeds shown and typed in {}", unit.symbol()));
            }
            ui.separator();
            ui.selectable_value(&mut state.compare.layout, Layout::Overlay, "Overlay")
                .on_hover_text("Every visible serve in one view");
            ui.selectable_value(&mut state.compare.layout, Layout::Split, "Split")
                .on_hover_text("One pane per visible serve (up to four), on one clock");
            if state.compare.layout == Layout::Split {
                let visible = state.visible().len();
                if visible > MAX_SPLIT_PANES {
                    ui.label(format!("{MAX_SPLIT_PANES} of {visible} shown"))
                        .on_hover_text(
                            "Split has four panes, in which 4 of the visible serves are shown: \
                             the first ones, and the selected one; hide serves to choose",
                        );
                }
                let linked = ui
                    .checkbox(&mut state.compare.linked_cameras, "Linked")
                    .on_hover_text("Linked cameras: moving one pane's camera moves all");
                if linked.changed() {
                    // Free panes start where the linked camera was.
                    shown.pane_rigs.clear();
                }
            }
            view_menu(ui, state);
            ui.separator();
            // The call close-up has its button by the call readout (and key 6).
            // Numbered as the keys are, in `ViewName::ALL`'s order.
            let views = crate::render::ViewName::ALL
                .into_iter()
                .enumerate()
                .filter(|(_, v)| *v != crate::render::ViewName::Call);
            for (i, view) in views {
                let selected = shown.rig.view == Some(view);
                let button = ui
                    .selectable_label(selected, view.name())
                    .on_hover_text(format!("key {}", i + 1));
                if button.clicked() {
                    commands.push(Command::GoToView(view));
                }
            }
            ui.toggle_value(&mut state.window_panel.open, "Service window")
                .on_hover_text("The service window: launch angles that land in the box (W)");
            ui.toggle_value(&mut state.placement.open, "Placement")
                .on_hover_text("Where the list's serves bounced, on the service boxes (P)");
            if ui
                .button("Export…")
                .on_hover_text("Screenshot (S), CSV, JSON")
                .clicked()
            {
                commands.push(Command::ToggleExport);
            }
            if ui.button("?").on_hover_text("Shortcuts (F1)").clicked() {
                commands.push(Command::ToggleHelp);
            }
        });
    });
}

/// The "View" menu: the plots and the comparison table, the theme, and the figures for scale on or off with where the receiver
/// stands (ranges from `crate::players`).
fn view_menu(ui: &mut egui::Ui, state: &mut UiState) {
    use crate::players::{RECEIVER_BEHIND_RANGE_M, RECEIVER_X_RANGE_M};
    // Open until a click outside it: the boxes and the two values are set together.
    let config = egui::containers::menu::MenuConfig::new()
        .close_behavior(egui::PopupCloseBehavior::CloseOnClickOutside);
    let menu = egui::containers::menu::MenuButton::new("View").config(config);
    menu.ui(ui, |ui| {
        // The bottom panels' switches live here: the bar keeps one row in Split at 1280 px
        // with "Service window" named in full.
        ui.checkbox(&mut state.layout.show_plots, "Plots");
        ui.checkbox(&mut state.compare.show_table, "Comparison table");
        ui.separator();
        ui.checkbox(&mut state.layout.dark_theme, "Dark theme");
        ui.separator();
        let players = &mut state.players;
        ui.checkbox(&mut players.shown, "Server and receiver, for scale")
            .on_hover_text(
                "A 1.85 m server at the contact point and a receiver: heights read against a body",
            );
        ui.add_enabled_ui(players.shown, |ui| {
            metres_field(
                ui,
                "Receiver across",
                &mut players.receiver_x_m,
                RECEIVER_X_RANGE_M,
                "x on the court: 0 is the centre line, negative the deuce side of the far half",
            );
            metres_field(
                ui,
                "behind the baseline",
                &mut players.receiver_behind_m,
                RECEIVER_BEHIND_RANGE_M,
                "How far behind the far baseline the receiver stands (negative: inside the court)",
            );
        });
    });
}

/// A labelled value in metres, dragged in centimetre steps and kept within `(lo, hi)`.
fn metres_field(
    ui: &mut egui::Ui,
    label: &str,
    value: &mut f64,
    (lo, hi): (f64, f64),
    hover: &str,
) {
    ui.horizontal(|ui| {
        ui.label(label);
        ui.add(
            egui::DragValue::new(value)
                .range(lo..=hi)
                .speed(0.05)
                .fixed_decimals(2)
                .suffix(" m"),
        )
        .on_hover_text(hover);
    });
}
