//! Issue 20: every edit can be undone and redone (Ctrl+Z; Ctrl+Shift+Z or Ctrl+Y), one step
//! per drag, with the action named in the notice; notices replace each other and expire.

mod ui_support;

use egui::accesskit::Role;
use egui::{Key, Modifiers};
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;
use spinlab::ui::editor::ranges::ELEVATION_DEG;
use spinlab::ui::notice::{NoticeKind, ERROR_S, INFO_S};
use spinlab::ui::{Command, SpinLabUi};
use ui_support::{drag_slider, paused, window_at_60_hz, window_at_60_hz_sized};

fn harness() -> Harness<'static, SpinLabUi> {
    window_at_60_hz(paused())
}

fn serve<'h>(harness: &'h Harness<'static, SpinLabUi>) -> &'h spinlab::ui::ServeEdit {
    &harness.state().state.serves[harness.state().state.selected]
}

fn notice(harness: &Harness<'static, SpinLabUi>) -> String {
    harness.state().notice.text().unwrap_or_default().to_owned()
}

fn undo(harness: &mut Harness<'static, SpinLabUi>) {
    harness.key_press_modifiers(Modifiers::COMMAND, Key::Z);
    harness.run_steps(2);
}

fn redo(harness: &mut Harness<'static, SpinLabUi>, with_y: bool) {
    if with_y {
        harness.key_press_modifiers(Modifiers::COMMAND, Key::Y);
    } else {
        harness.key_press_modifiers(Modifiers::COMMAND | Modifiers::SHIFT, Key::Z);
    }
    harness.run_steps(2);
}

#[test]
fn a_whole_drag_is_one_step_undone_and_redone_with_its_values_named() {
    let mut harness = harness();
    // flat: −6.475° (assets/serves/flat.toml).
    assert_eq!(serve(&harness).elevation_deg, -6.475);
    drag_slider(&mut harness, "Elevation", -6.475, ELEVATION_DEG, -30, false);
    let dragged = serve(&harness).elevation_deg;
    assert!(dragged < -8.0, "{dragged}");
    undo(&mut harness);
    // Thirty frames of dragging, one step: back to the start at once.
    assert_eq!(serve(&harness).elevation_deg, -6.475);
    let said = notice(&harness);
    let expected = format!(
        "undid elevation from \u{2212}6.475° to {}°",
        format!("{dragged:+.3}").replace('-', "\u{2212}")
    );
    assert_eq!(said, expected);
    redo(&mut harness, false);
    assert_eq!(serve(&harness).elevation_deg, dragged);
    assert!(
        notice(&harness).starts_with("redid elevation"),
        "{}",
        notice(&harness)
    );
    undo(&mut harness);
    redo(&mut harness, true);
    assert_eq!(serve(&harness).elevation_deg, dragged);
    undo(&mut harness);
    undo(&mut harness);
    assert_eq!(notice(&harness), "nothing to undo");
}

#[test]
fn typed_values_presets_and_court_changes_are_each_undone() {
    // Tall enough that the court's picker is on screen without scrolling.
    let mut harness = window_at_60_hz_sized(paused(), [1280.0, 1600.0]);
    // A typed value.
    harness
        .get_by_role_and_label(Role::SpinButton, "Speed")
        .click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::SpinButton, "Speed")
        .type_text("200");
    harness.run_steps(1);
    harness.key_press(Key::Enter);
    harness.run_steps(3);
    assert!((serve(&harness).speed_mps * 3.6 - 200.0).abs() < 1e-9);
    // A preset.
    harness
        .get_by_role_and_label(Role::ComboBox, "Preset")
        .click();
    harness.run_steps(2);
    harness.get_by_label("kick").click();
    harness.run_steps(3);
    assert_eq!(serve(&harness).name, "kick");
    // A court.
    harness
        .get_by_role_and_label(Role::ComboBox, "Surface")
        .click();
    harness.run_steps(2);
    harness.get_by_label("clay").click();
    harness.run_steps(3);
    assert_eq!(serve(&harness).conditions.surface.name(), "clay");

    undo(&mut harness);
    assert_eq!(notice(&harness), "undid surface from hard to clay");
    assert_eq!(serve(&harness).conditions.surface.name(), "hard");
    undo(&mut harness);
    assert_eq!(notice(&harness), "undid preset from flat to kick");
    assert_eq!(serve(&harness).name, "flat");
    undo(&mut harness);
    assert_eq!(
        notice(&harness),
        "undid speed from 190.0 km/h to 200.0 km/h"
    );
    assert!((serve(&harness).speed_mps * 3.6 - 190.0).abs() < 1e-9);
}

#[test]
fn an_aim_is_undone_and_its_notice_replaced() {
    let mut harness = harness();
    let azimuth = serve(&harness).azimuth_deg;
    harness.state_mut().apply(vec![Command::SetAim {
        elevation_deg: -5.0,
        azimuth_deg: 2.0,
    }]);
    harness.run_steps(2);
    assert_eq!(serve(&harness).elevation_deg, -5.0);
    harness
        .state_mut()
        .notice
        .say("aimed flat at (1.00, 17.00) m");
    undo(&mut harness);
    assert_eq!(serve(&harness).elevation_deg, -6.475);
    assert_eq!(serve(&harness).azimuth_deg, azimuth);
    assert_eq!(
        notice(&harness),
        "undid the aim of flat (elevation -5.00°, azimuth +2.00°)"
    );
}

#[test]
fn a_new_edit_forgets_what_was_undone() {
    let mut harness = harness();
    drag_slider(&mut harness, "Elevation", -6.475, ELEVATION_DEG, 20, false);
    undo(&mut harness);
    let at = serve(&harness).elevation_deg;
    drag_slider(&mut harness, "Elevation", at, ELEVATION_DEG, -20, false);
    let now = serve(&harness).elevation_deg;
    redo(&mut harness, false);
    assert_eq!(notice(&harness), "nothing to redo");
    assert_eq!(serve(&harness).elevation_deg, now);
}

#[test]
fn notices_replace_each_other_and_expire_errors_later() {
    let mut harness = harness();
    let seconds = |s: f64| (s * 60.0).ceil() as usize;
    harness.state_mut().notice.say("saved /tmp/a.toml");
    harness.run_steps(2);
    harness.state_mut().notice.say("saved /tmp/b.toml");
    harness.run_steps(2);
    harness.get_by_label("saved /tmp/b.toml");
    assert!(harness.query_by_label("saved /tmp/a.toml").is_none());
    // Gone after INFO_S (5 s), not before.
    harness.run_steps(seconds(INFO_S - 0.5));
    assert_eq!(notice(&harness), "saved /tmp/b.toml");
    harness.run_steps(seconds(1.0));
    assert_eq!(harness.state().notice.text(), None);
    assert!(harness.query_by_label("saved /tmp/b.toml").is_none());
    // An error stays ERROR_S (12 s).
    harness
        .state_mut()
        .notice
        .warn("not saved: /nope/x.toml: permission denied");
    harness.run_steps(seconds(INFO_S + 1.0));
    assert_eq!(harness.state().notice.kind(), NoticeKind::Error);
    assert!(harness.state().notice.text().is_some());
    harness.run_steps(seconds(ERROR_S - INFO_S));
    assert_eq!(harness.state().notice.text(), None);
}
