//! The window's panels driven headless with egui_kittest: sliders reached through
//! accesskit, results from the real simulation thread, numbers checked against a direct
//! `physics::simulate` of the same serve.

use std::time::Duration;

use egui::accesskit::Role;
use egui_kittest::kittest::{NodeT, Queryable};
use egui_kittest::Harness;

use spinlab::physics;
use spinlab::sim::SimThread;
use spinlab::ui::SpinLabUi;

mod ui_support;
use ui_support::{paused, simulate, window_harness};

/// A harness around the whole window's UI, with playback paused so frames settle.
fn harness() -> Harness<'static, SpinLabUi> {
    window_harness(paused(), [1280.0, 800.0])
}

/// An empty folder of this test run's own, `spinlab-ui-NAME-<pid>` (an earlier run's is
/// removed first).
fn scratch_dir(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("spinlab-ui-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

fn landing_y_m(app: &SpinLabUi) -> f64 {
    app.trajectory(app.state.selected)
        .and_then(|t| t.first_bounce())
        .expect("the serve bounces")
        .position_m
        .y
}

/// The selected serve simulated directly, without the UI or the thread.
fn direct_landing_y_m(app: &SpinLabUi) -> f64 {
    let serve = &app.state.named_serves()[app.state.selected];
    physics::simulate(&serve.spec, &serve.model)
        .unwrap()
        .bounces[0]
        .position_m
        .y
}

#[test]
fn dragging_the_speed_slider_changes_the_simulated_landing_point() {
    let mut sim = SimThread::spawn(|| {}).unwrap();
    let mut harness = harness();
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    let before = landing_y_m(harness.state());
    // The flat preset is aimed at (−0.35, 17.600) m with the standard air of 1.21 kg/m³,
    // which the window uses by default as `spinlab simulate --preset flat` does.
    assert!(
        (before - 17.600).abs() < 0.001,
        "flat at 190 km/h lands at {before}"
    );

    harness
        .get_by_role_and_label(Role::Slider, "Speed")
        .set_value_accesskit(150.0);
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    let app = harness.state();
    assert!(
        (app.state.serves[0].speed_mps - 150.0 / 3.6).abs() < 1e-9,
        "speed {} m/s",
        app.state.serves[0].speed_mps
    );
    let after = landing_y_m(app);
    // Slower by 40 km/h, the same angles: the ball drops sooner and lands 1.7 m shorter
    // (`spinlab simulate --preset flat --speed-kmh 150`: 15.908 m).
    assert!(
        (after - 15.908).abs() < 0.001 && before - after > 1.5,
        "before {before} m, after {after} m"
    );
    // The thread's answer is exactly the physics' (deterministic to the bit).
    assert_eq!(after, direct_landing_y_m(app));
}

#[test]
fn choosing_a_preset_sets_its_values() {
    let mut harness = harness();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::ComboBox, "Preset")
        .click();
    harness.run_steps(2);
    harness.get_by_label("kick").click();
    harness.run_steps(2);
    let serve = &harness.state().state.serves[0];
    // assets/serves/kick.toml: 150 km/h, −3.298°, −9.005°, 2800 topspin, 2200 gyro, contact
    // 2.84 m.
    assert_eq!(serve.name, "kick");
    assert!((serve.speed_mps * 3.6 - 150.0).abs() < 1e-9);
    assert!((serve.elevation_deg + 3.298).abs() < 1e-9);
    assert!((serve.azimuth_deg + 9.005).abs() < 1e-9);
    assert!((serve.topspin_rpm - 2800.0).abs() < 1e-6);
    assert!((serve.gyro_rpm - 2200.0).abs() < 1e-6);
    assert!((serve.contact_height_m - 2.84).abs() < 1e-12);
    // The sliders show the preset's values.
    let gyro = harness.get_by_role_and_label(Role::Slider, "Gyro spin");
    assert_eq!(gyro.accesskit_node().numeric_value(), Some(2200.0));
    let picker = |harness: &Harness<'static, SpinLabUi>| {
        harness
            .get_by_role_and_label(Role::ComboBox, "Preset")
            .value()
            .unwrap_or_default()
    };
    assert_eq!(picker(&harness), "kick");
    // A copy is named "kick (copy)": no preset of that name, and nothing edited.
    harness.get_by_label("Duplicate").click();
    harness.run_steps(2);
    assert_eq!(picker(&harness), "none (pick one to start from it)");
}

#[test]
fn the_call_readout_shows_out_for_a_long_serve() {
    let mut sim = SimThread::spawn(|| {}).unwrap();
    let mut harness = harness();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "Speed")
        .set_value_accesskit(260.0);
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    let call = &harness.state().trajectory(0).unwrap().call;
    assert_eq!(call.result, physics::CallResult::Out);
    let margin = call.margin_mm.unwrap();
    // The flat preset's angles at 260 km/h fly past the service line (18.285 m) by more than
    // a metre (`spinlab simulate --preset flat --speed-kmh 260`: −1325 mm).
    assert!(margin < -1000.0, "margin {margin} mm");
    harness.get_by_label("OUT");
    harness.get_by_label_contains("out (long), deuce box");
    // The margin shows in the readout and in the comparison table's row of the serve, in
    // metres past 10 cm (issue 20): "-1.33 m".
    let label = format!("{:+.2} m", margin / 1e3);
    assert_eq!(harness.get_all_by_label(&label).count(), 2);
}

#[test]
fn typing_a_speed_out_of_range_clamps_it_with_a_note() {
    let mut harness = harness();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "Speed")
        .set_value_accesskit(400.0);
    harness.run_steps(2);
    // Typed values go as far as serve files: 300 km/h (the rail ends at 270).
    assert!((harness.state().state.serves[0].speed_mps - 300.0 / 3.6).abs() < 1e-9);
    harness.get_by_label_contains(
        "400 km/h is out of range: Speed takes 1 to 300 km/h; set to the maximum, 300 km/h",
    );
    // The note repeats the value as typed, not at the slider's decimals ("0 mph"), and the
    // range's ends as they are (1 km/h is 0.6214 mph, not "1 mph").
    harness.get_by_label("mph").click();
    harness.run_steps(2);
    type_into_slider(&mut harness, "Speed", "0.5", egui::Key::Enter);
    harness.run_steps(1);
    harness.get_by_label_contains(
        "0.5 mph is out of range: Speed takes 0.6214 to 186.4114 mph; set to the minimum, \
         0.6214 mph",
    );
    assert!((harness.state().state.serves[0].speed_mps - 1.0 / 3.6).abs() < 1e-9);
}

#[test]
fn a_typed_speed_beyond_the_rail_that_files_accept_is_kept_with_a_note() {
    // Files and flags take 1–300 km/h; the rail spans 54–270 for dragging. 280 typed is 280.
    let mut harness = harness();
    harness.run_steps(2);
    type_into_slider(&mut harness, "Speed", "280", egui::Key::Enter);
    harness.run_steps(2);
    assert!((harness.state().state.serves[0].speed_mps - 280.0 / 3.6).abs() < 1e-9);
    harness.get_by_label_contains("280 km/h: beyond this slider's 54–270; kept");
    // It stays on later frames: showing the serve does not pull it onto the rail.
    harness.run_steps(5);
    assert!((harness.state().state.serves[0].speed_mps - 280.0 / 3.6).abs() < 1e-9);
}

#[test]
fn speeds_are_shown_in_the_unit_picked() {
    let mut harness = harness();
    harness.run_steps(2);
    harness.get_by_label("mph").click();
    harness.run_steps(2);
    let speed = harness.get_by_role_and_label(Role::Slider, "Speed");
    // 190 km/h = 118.06 mph.
    let shown = speed.accesskit_node().numeric_value().unwrap();
    assert!((shown - 118.06).abs() < 0.01, "{shown}");
}

#[test]
fn keys_play_restart_scrub_pick_views_and_show_the_help() {
    let mut sim = SimThread::spawn(|| {}).unwrap();
    let mut harness = harness();
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    assert!(!harness.state().state.playback.playing);
    harness.key_press(egui::Key::Space);
    harness.run_steps(1);
    assert!(harness.state().state.playback.playing);
    harness.key_press(egui::Key::Space);
    harness.run_steps(1);
    let paused_at = harness.state().state.playback.time_s;
    harness.key_press(egui::Key::ArrowRight);
    harness.run_steps(1);
    // One frame step is 1/60 s of serve time.
    let stepped = harness.state().state.playback.time_s - paused_at;
    assert!((stepped - 1.0 / 60.0).abs() < 1e-9, "{stepped}");
    // Three presses within one frame (a held key's repeats on a slow frame) are three steps.
    // (The harness runs a frame per queued event, so they go straight into one frame's input.)
    let before = harness.state().state.playback.time_s;
    for _ in 0..3 {
        harness.input_mut().events.push(egui::Event::Key {
            key: egui::Key::ArrowRight,
            physical_key: None,
            pressed: true,
            repeat: false,
            modifiers: egui::Modifiers::NONE,
        });
    }
    harness.run_steps(1);
    let stepped = harness.state().state.playback.time_s - before;
    assert!((stepped - 3.0 / 60.0).abs() < 1e-9, "{stepped}");
    // Shift+→ and Shift+← go 0.1 s (six frames) on and back, as the help says.
    for (key, sign) in [(egui::Key::ArrowRight, 1.0), (egui::Key::ArrowLeft, -1.0)] {
        let before = harness.state().state.playback.time_s;
        harness.key_press_modifiers(egui::Modifiers::SHIFT, key);
        harness.run_steps(1);
        let moved = harness.state().state.playback.time_s - before;
        assert!((moved - sign * 0.1).abs() < 1e-9, "{key:?}: {moved}");
    }
    harness.key_press(egui::Key::R);
    harness.run_steps(1);
    assert!(harness.state().state.playback.playing);
    assert!(harness.state().state.playback.time_s < 0.1);
    harness.key_press(egui::Key::Num3);
    harness.run_steps(1);
    assert_eq!(
        harness.state().shown.rig.view,
        Some(spinlab::render::ViewName::Top)
    );
    assert!(
        harness.state().shown.rig.goal.is_some(),
        "a smooth transition starts"
    );
    harness.key_press(egui::Key::F1);
    harness.run_steps(1);
    harness.get_by_label("Keyboard shortcuts");
    harness.key_press(egui::Key::Escape);
    harness.run_steps(1);
    assert!(!harness.state().show_help, "Esc closes the help");
}

/// Types `text` into the number box of the slider `label`, then presses `key` (Enter applies,
/// Escape cancels).
fn type_into_slider(
    harness: &mut Harness<'static, SpinLabUi>,
    label: &str,
    text: &str,
    key: egui::Key,
) {
    // The number beside the slider is a drag value; clicking it starts typing.
    harness
        .get_by_role_and_label(Role::SpinButton, label)
        .click();
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::SpinButton, label)
        .type_text(text);
    harness.run_steps(1);
    harness.key_press(key);
    harness.run_steps(2);
}

#[test]
fn typing_into_the_number_field_applies_on_enter_and_clamps_with_a_note() {
    let mut harness = harness();
    harness.run_steps(2);
    type_into_slider(&mut harness, "Topspin", "12000", egui::Key::Enter);
    // Serve files take spins up to 10000 rpm (the rail ends at 5000).
    assert_eq!(harness.state().state.serves[0].topspin_rpm, 10000.0);
    harness.run_steps(2);
    harness.get_by_label_contains(
        "12000 rpm is out of range: Topspin takes -10000 to 10000 rpm; set to the maximum, \
         10000 rpm",
    );
}

#[test]
fn typing_text_that_is_not_a_number_keeps_the_value_with_a_note() {
    let mut harness = harness();
    harness.run_steps(2);
    let before = harness.state().state.serves[0].topspin_rpm;
    type_into_slider(&mut harness, "Topspin", "abc", egui::Key::Enter);
    // egui alone keeps the value and says nothing; the note names the slider and the range
    // it takes typed (−10000 to 10000 rpm, `accepted::SPIN_RPM` in crates/physics/src/accepted.rs).
    assert_eq!(harness.state().state.serves[0].topspin_rpm, before);
    harness.get_by_label_contains(&format!(
        "'abc' is not a number: Topspin takes -10000 to 10000 rpm; kept {before:.0} rpm"
    ));
    // A number with the slider's unit after it reads as the number.
    type_into_slider(&mut harness, "Topspin", "1500 rpm", egui::Key::Enter);
    assert_eq!(harness.state().state.serves[0].topspin_rpm, 1500.0);
}

/// Types `text` into the export window's size box showing `shown` px, then presses `key`.
fn type_into_size_box(
    harness: &mut Harness<'static, SpinLabUi>,
    shown: f64,
    text: &str,
    key: egui::Key,
) {
    let boxes: Vec<_> = harness
        .get_all_by_role(Role::SpinButton)
        .filter(|b| b.accesskit_node().numeric_value() == Some(shown))
        .collect();
    assert_eq!(boxes.len(), 1, "one box shows {shown} px");
    // Clicking the box turns it into a text field, focused (still a spin button to AccessKit).
    boxes[0].click();
    harness.run_steps(2);
    let field = harness
        .get_all_by_role(Role::SpinButton)
        .find(|f| f.is_focused())
        .expect("the clicked box takes the typing");
    field.type_text(text);
    harness.run_steps(1);
    harness.key_press(key);
    harness.run_steps(2);
}

#[test]
fn the_screenshot_size_boxes_say_what_they_did_with_bad_typing() {
    let mut harness = harness();
    harness.state_mut().state.export.size_px = [1920, 1080];
    harness.state_mut().export.open = true;
    harness.run_steps(2);
    type_into_size_box(&mut harness, 1920.0, "abc", egui::Key::Enter);
    assert_eq!(harness.state().state.export.size_px, [1920, 1080]);
    // MIN_SCREENSHOT_PX and MAX_SCREENSHOT_PX in src/ui/export_panel.rs.
    harness.get_by_label_contains(
        "'abc' is not a number: the width takes 16 to 3840 px; kept 1920 px",
    );
    type_into_size_box(&mut harness, 1080.0, "9000", egui::Key::Enter);
    assert_eq!(harness.state().state.export.size_px, [1920, 2160]);
    harness.get_by_label_contains(
        "9000 px is out of range: the height is set to the maximum, 2160 px",
    );
}

#[test]
fn escape_cancels_typing_without_a_note() {
    let mut harness = harness();
    harness.run_steps(2);
    let before = harness.state().state.serves[0].topspin_rpm;
    // Text that is not a number, then a number in range: Escape drops both (egui alone
    // applies the text a frame after Escape takes the focus).
    for typed in ["abc", "3000"] {
        type_into_slider(&mut harness, "Topspin", typed, egui::Key::Escape);
        harness.run_steps(1);
        let after = harness.state().state.serves[0].topspin_rpm;
        assert_eq!(after, before, "{typed}");
        assert!(
            harness.query_by_label_contains("is not a number").is_none(),
            "{typed}: no note"
        );
    }
    // The export window's size boxes alike.
    harness.state_mut().state.export.size_px = [1920, 1080];
    harness.state_mut().export.open = true;
    harness.run_steps(2);
    type_into_size_box(&mut harness, 1920.0, "640", egui::Key::Escape);
    harness.run_steps(1);
    assert_eq!(harness.state().state.export.size_px, [1920, 1080]);
}

#[test]
fn the_named_view_is_lit_from_the_first_start_and_remembered() {
    use spinlab::render::ViewName;
    let mut harness = harness();
    harness.run_steps(2);
    // A first start shows the broadcast view, and says so in the top bar.
    assert_eq!(harness.state().shown.rig.view, Some(ViewName::Broadcast));
    assert_eq!(
        harness.get_by_label("broadcast").accesskit_node().toggled(),
        Some(egui::accesskit::Toggled::True)
    );
    harness.key_press(egui::Key::Num3);
    harness.run_steps(2);
    assert_eq!(harness.state().state.view, Some(ViewName::Top));
    // Saved and read back (window.toml), the view comes back lit.
    let text = toml::to_string(&harness.state().state).unwrap();
    assert!(text.contains("view = \"top\""), "{text}");
    let restored: spinlab::ui::UiState = toml::from_str(&text).unwrap();
    let mut harness = window_harness(restored, [1280.0, 800.0]);
    harness.run_steps(2);
    assert_eq!(harness.state().shown.rig.view, Some(ViewName::Top));
    assert_eq!(
        harness.get_by_label("top").accesskit_node().toggled(),
        Some(egui::accesskit::Toggled::True)
    );
    // A moved camera is no named view, and is saved as none.
    harness.state_mut().shown.rig.orbit([30.0, 0.0]);
    harness.run_steps(2);
    assert_eq!(harness.state().state.view, None);
    let text = toml::to_string(&harness.state().state).unwrap();
    let restored: spinlab::ui::UiState = toml::from_str(&text).unwrap();
    assert_eq!(restored.view, None);
}

#[test]
fn the_editor_says_the_seed_bounce_takes_no_surface() {
    let mut harness = harness();
    harness.run_steps(2);
    let note = "The seed bounce has its own constants: the surface is drawn, but does not change";
    assert!(harness.query_by_label_contains(note).is_none());
    harness.state_mut().state.serves[0].bounce = physics::bounce::BounceModel::Seed;
    harness.run_steps(2);
    harness.get_by_label_contains(note);
}

#[test]
fn a_notice_floats_over_the_window_without_moving_the_panels() {
    let mut harness = harness();
    harness.run_steps(2);
    let speed_at = |harness: &Harness<'static, SpinLabUi>| {
        harness.get_by_role_and_label(Role::Slider, "Speed").rect()
    };
    let before = speed_at(&harness);
    harness.state_mut().notice.say("saved /tmp/spinlab-1.png");
    harness.run_steps(2);
    harness.get_by_label("saved /tmp/spinlab-1.png");
    // As a row of the top bar it pushed every panel down 23 points.
    assert_eq!(speed_at(&harness), before);
    harness.get_by_label("dismiss").click();
    harness.run_steps(2);
    assert_eq!(harness.state().notice.text(), None);
}

#[test]
fn the_air_is_standard_until_the_weather_is_moved() {
    let mut harness = harness();
    harness.run_steps(2);
    // By default the window flies the models' standard 1.21 kg/m³, as the command line does.
    let standard = harness.state().state.serves[0]
        .conditions
        .air_density_kg_m3();
    assert_eq!(standard, spinlab::physics::air::DEFAULT_DENSITY_KG_M3);
    harness
        .get_by_role_and_label(Role::Slider, "Temperature")
        .set_value_accesskit(35.0);
    harness.run_steps(2);
    let conditions = &harness.state().state.serves[0].conditions;
    assert!(!conditions.standard_air);
    // 35 °C, sea level, 50 % humidity: 1.2929·273/308 − 0.0139 = 1.132 kg/m³ (Nathan's formula).
    let hot = conditions.air_density_kg_m3();
    assert!((hot - 1.132).abs() < 0.002, "{hot}");
    harness.get_by_label_contains("Air density 1.13");
}

#[test]
fn adding_duplicating_and_deleting_a_serve_and_undoing_the_delete() {
    let mut harness = harness();
    harness.run_steps(2);
    // Add the kick preset from the list's preset picker.
    harness
        .get_by_role_and_label(Role::ComboBox, "Add preset")
        .click();
    harness.run_steps(2);
    harness.get_by_label("kick").click();
    harness.run_steps(2);
    let names = |h: &Harness<'static, SpinLabUi>| -> Vec<String> {
        h.state()
            .state
            .serves
            .iter()
            .map(|s| s.name.clone())
            .collect()
    };
    assert_eq!(names(&harness), ["flat", "kick"]);
    assert_eq!(harness.state().state.selected, 1);
    harness.get_by_label("Duplicate").click();
    harness.run_steps(2);
    assert_eq!(names(&harness), ["flat", "kick", "kick (copy)"]);
    let serves = &harness.state().state.serves;
    // The copy flies the same serve in a colour of its own (Okabe–Ito, in palette order).
    assert_eq!(serves[2].speed_mps, serves[1].speed_mps);
    assert_eq!(
        [
            serves[0].colour_srgb,
            serves[1].colour_srgb,
            serves[2].colour_srgb
        ],
        [0xE69F00, 0x56B4E9, 0xCC79A7]
    );
    // Select the original kick and delete it.
    harness.get_by_label("2. kick").click();
    harness.run_steps(2);
    harness.get_by_label("Delete").click();
    harness.run_steps(2);
    assert_eq!(names(&harness), ["flat", "kick (copy)"]);
    harness.get_by_label("Undo").click();
    harness.run_steps(2);
    assert_eq!(names(&harness), ["flat", "kick", "kick (copy)"]);
    assert_eq!(harness.state().state.selected, 1);
    assert_eq!(harness.state().state.serves[1].colour_srgb, 0x56B4E9);
}

#[test]
fn a_bad_set_file_is_reported_with_its_line_and_the_list_is_kept() {
    let dir = scratch_dir("set");
    let path = dir.join("bad.toml");
    std::fs::write(
        &path,
        "[[serve]]\nname = \"a\"\ncolour = \"#E69F00\"\nspeed_kmh = 900\n",
    )
    .unwrap();
    let mut harness = harness();
    harness.run_steps(2);
    harness.state_mut().state.export.set_path = path.display().to_string();
    let before = harness.state().state.serves.clone();
    harness.get_by_label("Load").click();
    harness.run_steps(2);
    assert_eq!(harness.state().state.serves, before);
    let notice = harness.state().notice.text().unwrap().to_string();
    assert!(
        notice.contains("bad.toml:4: serve 1: speed_kmh: 900 is out of range"),
        "{notice}"
    );
    // A good set replaces the list; the serves keep their own courts.
    let good = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/sets/kick-clay-grass-seed.toml");
    harness.state_mut().state.export.set_path = good.display().to_string();
    harness.get_by_label("Load").click();
    harness.run_steps(2);
    let surfaces: Vec<String> = harness
        .state()
        .state
        .serves
        .iter()
        .map(|s| s.conditions.surface.name().to_string())
        .collect();
    assert_eq!(surfaces, ["clay", "grass", "hard", "hard"]);
    assert!(harness.state().state.serves[2].seed_stepping);
}

#[test]
fn the_screenshot_has_the_requested_size_whatever_the_window_size() {
    let dir = scratch_dir("shot");
    let mut sim = SimThread::spawn(|| {}).unwrap();
    let mut snapshotter = spinlab::snapshot::Snapshotter::new().expect("a CPU adapter");
    // (window size in points, screenshot size in px, split, with the panel)
    let cases = [
        ([900.0, 560.0], [1920, 1080], false, true),
        ([1600.0, 1000.0], [640, 200], true, false),
    ];
    for (window, shot, split, panels) in cases {
        let mut state = paused();
        state
            .serves
            .push(spinlab::ui::ServeEdit::from_preset("kick").unwrap());
        state.serves[1].colour_srgb = 0x56B4E9;
        state.export.size_px = shot;
        state.export.with_panels = panels;
        state.export.directory = dir.display().to_string();
        if split {
            state.compare.layout = spinlab::render::Layout::Split;
        }
        let mut harness = window_harness(state, window);
        harness.run_steps(2);
        simulate(&mut harness, &mut sim);
        harness.key_press(egui::Key::S);
        harness.run_steps(1);
        let request = harness
            .state_mut()
            .export
            .screenshot
            .take()
            .expect("S asks for a screenshot");
        assert_eq!(request.size_px, shot);
        let picture =
            spinlab::snapshot::window_screenshot(&mut snapshotter, harness.state(), &request)
                .unwrap();
        assert_eq!(picture.size_px, shot);
        assert_eq!(picture.panes.len(), if split { 2 } else { 1 });
        let png = image::open(&request.path).unwrap();
        assert_eq!(
            [png.width(), png.height()],
            shot,
            "{}",
            request.path.display()
        );
    }
    // Two files, numbered; no temporary left.
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
}

/// Mean RGB of the `size`×`size` block at (x, y).
fn mean_rgb(picture: &spinlab::snapshot::Picture, x: u32, y: u32, size: u32) -> [f64; 3] {
    let mut sum = [0.0; 3];
    for j in y..y + size {
        for i in x..x + size {
            let rgb = picture.rgb_at(i, j).expect("inside the picture");
            for c in 0..3 {
                sum[c] += f64::from(rgb[c]);
            }
        }
    }
    sum.map(|s| s / f64::from(size * size))
}

#[test]
fn the_screenshot_with_the_panels_draws_the_windows_own_ui_around_the_view() {
    let dir = scratch_dir("panels");
    let mut sim = SimThread::spawn(|| {}).unwrap();
    let mut snapshotter = spinlab::snapshot::Snapshotter::new().expect("a CPU adapter");
    let mut state = paused();
    state
        .serves
        .push(spinlab::ui::ServeEdit::from_preset("kick").unwrap());
    state.serves[1].colour_srgb = 0x56B4E9;
    let mut harness = window_harness(state, [900.0, 560.0]);
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    let shot = [1600, 900];
    let app = harness.state();
    let mut pictures = Vec::new();
    for with_panels in [false, true] {
        let request = spinlab::ui::ScreenshotRequest {
            path: dir.join(format!("panels-{with_panels}.png")),
            size_px: shot,
            with_panels,
        };
        let picture =
            spinlab::snapshot::window_screenshot(&mut snapshotter, app, &request).unwrap();
        let png = image::open(&request.path).unwrap();
        assert_eq!([png.width(), png.height()], shot);
        pictures.push(picture);
    }
    let (alone, panels) = (&pictures[0], &pictures[1]);
    assert_eq!(panels.size_px, shot);
    // The view sits right of the editor and left of the readouts as wide as the window has
    // them (1 px per point at 900 lines; ± 6 px for the panels' separators), below the top
    // bar, with room for the comparison, plots and timeline beneath it.
    let layout = &app.state.layout;
    let [vx, vy, vw, vh] = panels.viewport_px;
    assert!(
        (f64::from(vx) - f64::from(layout.editor_width)).abs() <= 6.0,
        "view at x = {vx}, editor {} wide",
        layout.editor_width
    );
    let right = f64::from(vx + vw);
    assert!(
        (right - (1600.0 - f64::from(layout.readouts_width))).abs() <= 6.0,
        "view ends at {right}, readouts {} wide",
        layout.readouts_width
    );
    assert!(vy > 15 && vy < 80, "view at y = {vy}");
    assert!(vy + vh < 900 - 150, "view ends at y = {}", vy + vh);
    // The readouts' background below the last readout: egui's dark panel grey (27 ± 8 in
    // each channel), where the 3D-only picture has court or surround.
    let readouts = mean_rgb(panels, 1500, 800, 8);
    assert!(
        readouts.iter().all(|c| (c - 27.0).abs() < 8.0),
        "readouts background {readouts:?}"
    );
    let beneath = mean_rgb(alone, 1500, 800, 8);
    assert!(
        beneath.iter().map(|c| (c - 27.0).abs()).fold(0.0, f64::max) > 20.0,
        "the 3D-only picture there {beneath:?}"
    );
    // The top bar's text ("SpinLab", "km/h", ...): bright glyph pixels on the panel grey.
    let bright = (0..400)
        .flat_map(|x| (0..vy).map(move |y| (x, y)))
        .filter(|&(x, y)| panels.rgb_at(x, y).unwrap().iter().all(|&c| c > 150))
        .count();
    assert!(bright > 60, "{bright} bright text pixels in the top bar");
    // The 3D view is in its place: the receiver's ad-court service box (−2, 16 m) seen through
    // the picture's own camera is the hard court's blue (#3A5F8A lit: blue over red by 30+).
    let court = panels
        .pixel_of(glam::Vec3::new(-2.0, 16.0, 0.0))
        .expect("the court is in front of the camera");
    assert!(
        court.x > vx as f32 && court.x < (vx + vw) as f32,
        "court at {court}"
    );
    let [r, _, b] = mean_rgb(panels, court.x as u32 - 2, court.y as u32 - 2, 4);
    assert!(b > r + 30.0, "court at {court}: {r} red, {b} blue");
    // And the sky above the court, at the view's top right (clear of the legend): a
    // blue-grey brighter than the panels (about 74, 81, 96).
    let [r, g, b] = mean_rgb(panels, vx + vw - 40, vy + 6, 8);
    assert!(b > r + 10.0 && r > 50.0, "sky {r} {g} {b}");
}

#[test]
fn screenshots_are_written_off_the_ui_thread_each_to_its_own_file() {
    use spinlab::snapshot::shot_thread::ScreenshotThread;
    let dir = scratch_dir("thread");
    let mut sim = SimThread::spawn(|| {}).unwrap();
    let mut shots = ScreenshotThread::spawn(|| {}).unwrap();
    let mut harness = harness();
    harness.state_mut().state.export.directory = dir.display().to_string();
    harness.state_mut().state.export.size_px = [1920, 1080];
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    // Two presses of S before either file exists: two names, two files.
    let mut handed_off_ms = Vec::new();
    for with_panels in [true, false] {
        harness.state_mut().state.export.with_panels = with_panels;
        harness.key_press(egui::Key::S);
        harness.run_steps(1);
        let request = harness.state_mut().export.screenshot.take().unwrap();
        let started = std::time::Instant::now();
        let copy = harness.state().screenshot_copy();
        shots.request(copy, request);
        handed_off_ms.push(started.elapsed().as_secs_f64() * 1e3);
    }
    eprintln!("screenshot hand-off on the UI thread: {handed_off_ms:?} ms");
    assert_eq!(shots.pending(), 2);
    // What the UI thread does per screenshot is copy its state and send it: well under a
    // frame (16 ms; 0.001–7 ms measured here, the most for the first while the thread starts
    // its device), where rendering, reading back and
    // encoding a 1920×1080 screenshot took 105–280 ms on this machine's CPU adapter.
    for ms in &handed_off_ms {
        assert!(*ms < 16.0, "the UI thread spent {ms} ms on a screenshot");
    }
    let mut written = Vec::new();
    for _ in 0..2 {
        let done = shots
            .wait(Duration::from_secs(60))
            .expect("a screenshot within 60 s");
        assert_eq!(done.result.as_ref().ok(), Some(&[1920, 1080]), "{done:?}");
        let png = image::open(&done.request.path).unwrap();
        assert_eq!([png.width(), png.height()], [1920, 1080]);
        written.push(done.request.path);
    }
    assert_ne!(written[0], written[1]);
    assert_eq!(shots.pending(), 0);
    assert_eq!(std::fs::read_dir(&dir).unwrap().count(), 2);
}

#[test]
fn in_split_the_top_bar_keeps_every_control_in_a_1280_px_window() {
    // Split adds the "Linked" box to the bar (and, past four visible serves, how many the
    // panes show): every control stays in the window, on the bar's one row (a wrapped row
    // moves every panel below it down).
    let mut harness = harness();
    harness.state_mut().state.compare.layout = spinlab::render::Layout::Split;
    harness.run_steps(3);
    let row = harness.get_by_label("SpinLab").rect().center().y;
    for label in ["Export…", "?", "Linked"] {
        let rect = harness.get_by_label(label).rect();
        assert!(rect.max.x <= 1280.0, "{label}: {rect:?}");
        assert!(
            (rect.center().y - row).abs() < 2.0,
            "{label} on the first row: {rect:?}"
        );
    }
    {
        let state = &mut harness.state_mut().state;
        let first = state.serves[0].clone();
        while state.serves.len() < 5 {
            state.serves.push(first.clone());
        }
    }
    harness.run_steps(3);
    for label in ["4 of 5 shown", "Export…", "?"] {
        let rect = harness.get_by_label(label).rect();
        assert!(
            (rect.center().y - row).abs() < 2.0,
            "{label} on the first row: {rect:?}"
        );
    }
}

#[test]
fn split_keeps_the_selected_serve_on_screen_and_says_how_many_are_shown() {
    let mut harness = harness();
    {
        let state = &mut harness.state_mut().state;
        let first = state.serves[0].clone();
        while state.serves.len() < 5 {
            state.serves.push(first.clone());
        }
        state.compare.layout = spinlab::render::Layout::Split;
        state.selected = 4;
    }
    harness.run_steps(2);
    // Four panes: the first three visible serves and the selected fifth.
    assert_eq!(
        harness.state().state.pane_groups(),
        vec![vec![0], vec![1], vec![2], vec![4]]
    );
    harness.get_by_label("4 of 5 shown");
    harness.state_mut().state.selected = 1;
    harness.run_steps(1);
    assert_eq!(
        harness.state().state.pane_groups(),
        vec![vec![0], vec![1], vec![2], vec![3]]
    );
}

#[test]
fn a_screenshot_that_failed_gives_its_number_back() {
    // Names are reserved while a screenshot is on its way (the file does not exist yet); one
    // that could not be written (a missing folder) frees its name for the next.
    let mut harness = harness();
    let missing = std::env::temp_dir().join(format!("spinlab-no-folder-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&missing);
    harness.state_mut().state.export.directory = missing.display().to_string();
    let next = |harness: &mut Harness<'static, SpinLabUi>| {
        harness.state_mut().request_screenshot();
        harness.state_mut().export.screenshot.take().unwrap().path
    };
    let first = next(&mut harness);
    assert!(first.ends_with("spinlab-shot-001.png"), "{first:?}");
    // While it is on its way, the next one takes 002.
    assert!(next(&mut harness).ends_with("spinlab-shot-002.png"));
    harness.state_mut().export.release_shot_path(&first);
    assert!(next(&mut harness).ends_with("spinlab-shot-001.png"));
}

#[test]
fn a_named_view_is_refitted_when_split_changes_the_panes_shape() {
    let mut harness = harness();
    {
        let state = &mut harness.state_mut().state;
        let first = state.serves[0].clone();
        state.serves.push(first);
    }
    harness.run_steps(2);
    harness.key_press(egui::Key::Num1);
    for _ in 0..300 {
        harness.run_steps(1);
        if harness.state().shown.rig.goal.is_none() {
            break;
        }
    }
    assert!(
        harness.state().shown.rig.goal.is_none(),
        "the move to broadcast ends"
    );
    let overlay_pose = harness.state().shown.rig.pose;
    // Two narrow panes: the broadcast view is framed again for their shape.
    harness.state_mut().state.compare.layout = spinlab::render::Layout::Split;
    harness.run_steps(2);
    let goal = harness
        .state()
        .shown
        .rig
        .goal
        .expect("a move to the refitted view starts");
    assert!(goal != overlay_pose, "{goal:?}");
    assert_eq!(
        harness.state().shown.rig.view,
        Some(spinlab::render::ViewName::Broadcast)
    );
}

/// Issue 15: the window, its screenshot with the panels and its "3D view only" screenshot
/// compose their panes by one rule (`spinlab::compose`). In an overlay of a clay serve and
/// the selected hard-court serve the window draws the selected serve's court; the 3D-only
/// screenshot used to draw the first serve's (clay), its own way of picking.
#[test]
fn every_screenshot_draws_the_court_the_window_draws() {
    let dir = scratch_dir("court");
    let mut sim = SimThread::spawn(|| {}).unwrap();
    let mut snapshotter = spinlab::snapshot::Snapshotter::new().expect("a CPU adapter");
    let mut state = paused();
    state.serves[0].conditions.surface = spinlab::physics::surface::SurfacePreset::Clay;
    state
        .serves
        .push(spinlab::ui::ServeEdit::from_preset("kick").unwrap());
    state.serves[1].conditions.surface = spinlab::physics::surface::SurfacePreset::Hard;
    state.serves[1].colour_srgb = 0x56B4E9;
    state.selected = 1;
    let mut harness = window_harness(state, [900.0, 560.0]);
    harness.run_steps(2);
    simulate(&mut harness, &mut sim);
    let app = harness.state();
    assert_eq!(app.state.pane_groups(), vec![vec![0, 1]]);
    let window = spinlab::snapshot::window_scene(
        app,
        &[0, 1],
        app.shown.rig.view,
        app.state.playback.time_s,
    );
    assert_eq!(window.surface, spinlab::render::SurfaceLook::Hard);
    for with_panels in [false, true] {
        let request = spinlab::ui::ScreenshotRequest {
            path: dir.join(format!("court-{with_panels}.png")),
            size_px: [1280, 720],
            with_panels,
        };
        let picture =
            spinlab::snapshot::window_screenshot(&mut snapshotter, app, &request).unwrap();
        // The receiver's ad-court service box: the hard court's blue (#3A5F8A lit: blue over
        // red by 30 or more), where clay is red over blue.
        let court = picture
            .pixel_of(glam::Vec3::new(-2.0, 16.0, 0.0))
            .expect("the court is in front of the camera");
        let [r, _, b] = mean_rgb(&picture, court.x as u32 - 2, court.y as u32 - 2, 4);
        assert!(
            b > r + 30.0,
            "with panels {with_panels}: court at {court} is {r} red, {b} blue, not hard"
        );
    }
}
