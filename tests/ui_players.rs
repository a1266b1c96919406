//! The View menu's figures for scale: on by default in the window, switched off and on from
//! the menu, in the window's scene accordingly; a state file that puts the receiver out of
//! range is refused naming the key and the range, and one from before the figures loads.

use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

use spinlab::sim::SimThread;
use spinlab::snapshot::window_scene;
use spinlab::ui::SpinLabUi;

mod ui_support;
use ui_support::{paused, simulate, window_harness};

fn simulated_harness() -> Harness<'static, SpinLabUi> {
    let mut harness = window_harness(paused(), [1280.0, 800.0]);
    let mut sim = SimThread::spawn(|| {}).unwrap();
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    harness
}

#[test]
fn the_players_menu_switches_the_figures_in_the_window_scene() {
    let mut harness = simulated_harness();
    let has_players = |harness: &Harness<'static, SpinLabUi>| {
        window_scene(harness.state(), &[0], None, 0.0)
            .players
            .is_some()
    };
    // On from a first start, the server at the selected serve's contact point.
    assert!(harness.state().state.players.shown);
    let scene_players = window_scene(harness.state(), &[0], None, 0.0)
        .players
        .unwrap();
    let contact = harness.state().trajectory(0).unwrap().samples[0]
        .position_m
        .as_vec3();
    assert_eq!(scene_players.server_contact_m, contact);
    harness.get_by_label("View").click();
    harness.run_steps(2);
    harness
        .get_by_label("Server and receiver, for scale")
        .click();
    harness.run_steps(2);
    assert!(!harness.state().state.players.shown);
    assert!(!has_players(&harness));
    harness
        .get_by_label("Server and receiver, for scale")
        .click();
    harness.run_steps(2);
    assert!(has_players(&harness));
}

#[test]
fn a_state_file_with_the_receiver_out_of_range_is_refused_naming_the_key() {
    let mut state = paused();
    state.players.receiver_x_m = 99.0;
    let message = state.check().unwrap_err();
    assert_eq!(
        message,
        "players.receiver_x_m: 99 is out of range; accepted -8 to 8 m"
    );
    // In range, and through the state file's TOML and back unchanged.
    state.players.receiver_x_m = 3.25;
    state.players.shown = false;
    let text = toml::to_string(&state).unwrap();
    let back: spinlab::ui::UiState = toml::from_str(&text).unwrap();
    assert_eq!(back.players, state.players);
    assert!(back.check().is_ok());
}

#[test]
fn a_state_file_from_before_the_figures_loads_with_them_shown_at_their_defaults() {
    // A window.toml written before the [players] table existed.
    let text = toml::to_string(&paused()).unwrap();
    let start = text.find("[players]").expect("the table is written");
    let rest = &text[start + "[players]".len()..];
    let end = rest
        .find("\n[")
        .map_or(text.len(), |i| start + "[players]".len() + i + 1);
    let older = format!("{}{}", &text[..start], &text[end..]);
    assert!(!older.contains("players"), "{older}");
    let state: spinlab::ui::UiState = toml::from_str(&older).unwrap();
    assert_eq!(state.players, spinlab::players::PlayerSettings::default());
    assert!(state.check().is_ok());
}
