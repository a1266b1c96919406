//! A serve set loaded and saved in the window keeps every field the user wrote, including
//! those the editor has no control for, and the window simulates a loaded serve exactly as
//! the command line resolves the same file. Driven through the window's own Load and Save
//! buttons (egui_kittest).

mod cli_support;
mod set_support;

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use egui_kittest::Harness;

use spinlab::physics;
use spinlab::serve_file::{read_layer, resolve, ServeLayer};
use spinlab::serve_set::{load, save, ServeSet};
use spinlab::ui::SpinLabUi;

mod ui_support;
use ui_support::{paused, window_harness};

use set_support::every_field_set;

fn temp_dir(name: &str) -> std::path::PathBuf {
    set_support::temp_dir("uiset", name)
}

/// The window with the every-field set (saved to `name`'s folder as in.toml) loaded through
/// its Load button: the folder, the set, and the window.
fn loaded_window(name: &str) -> (std::path::PathBuf, ServeSet, Harness<'static, SpinLabUi>) {
    let dir = temp_dir(name);
    let original = every_field_set();
    let input = dir.join("in.toml");
    save(&input, &original).unwrap();
    let mut harness = window_harness(paused(), [1280.0, 900.0]);
    harness.run_steps(2);
    click_set_button(&mut harness, "Load", &input);
    (dir, original, harness)
}

/// Clicks the set file row's button `label` with `path` in its field.
fn click_set_button(
    harness: &mut Harness<'static, SpinLabUi>,
    label: &str,
    path: &std::path::Path,
) {
    harness.state_mut().state.export.set_path = path.display().to_string();
    harness.run_steps(1);
    harness.get_by_label(label).click();
    harness.run_steps(2);
}

/// Compares two sets serve by serve and field by field, naming the first difference.
fn assert_same_fields(saved: &ServeSet, original: &ServeSet) {
    assert_eq!(saved.serves.len(), original.serves.len());
    for (i, (a, b)) in saved.serves.iter().zip(&original.serves).enumerate() {
        assert_eq!(a.colour_srgb, b.colour_srgb, "serve {}: colour", i + 1);
        assert_eq!(a.visible, b.visible, "serve {}: visible", i + 1);
        let (mut la, mut lb) = (a.layer.clone(), b.layer.clone());
        assert_eq!(
            la.model.take(),
            lb.model.take(),
            "serve {}: [serve.model]",
            i + 1
        );
        assert_eq!(la, lb, "serve {}: serve fields", i + 1);
    }
    // And the whole, exactly.
    assert_eq!(saved, original);
}

#[test]
fn a_set_loaded_and_saved_in_the_window_keeps_every_field() {
    let (dir, original, mut harness) = loaded_window("keep");
    assert_eq!(harness.state().state.serves.len(), 4);
    // Show every serve's editor once (the custom surface, the step and the vertical wind
    // are drawn as notes), then save from the window.
    for i in 0..4 {
        harness.state_mut().state.selected = i;
        harness.run_steps(2);
    }
    let output = dir.join("out.toml");
    click_set_button(&mut harness, "Save", &output);
    let notice = harness
        .state()
        .notice
        .text()
        .unwrap_or_default()
        .to_string();
    assert!(notice.starts_with("saved 4 serves"), "{notice}");
    assert_same_fields(&load(&output).unwrap(), &original);
}

#[test]
fn an_edited_field_takes_its_new_value_and_every_other_field_is_kept() {
    let (dir, original, mut harness) = loaded_window("edit");
    // The first serve (speed in km/h in its file) gets 160 km/h from the speed slider.
    harness.state_mut().state.selected = 0;
    harness.run_steps(2);
    harness
        .get_by_role_and_label(Role::Slider, "Speed")
        .set_value_accesskit(160.0);
    harness.run_steps(2);
    let output = dir.join("out.toml");
    click_set_button(&mut harness, "Save", &output);
    let saved = load(&output).unwrap();
    let speed_kmh = saved.serves[0].layer.speed_kmh.expect("still in km/h");
    // 160 km/h through m/s and back: within 1e-9 km/h.
    assert!((speed_kmh - 160.0).abs() < 1e-9, "{speed_kmh}");
    let mut expected = original.clone();
    expected.serves[0].layer.speed_kmh = saved.serves[0].layer.speed_kmh;
    assert_same_fields(&saved, &expected);
}

#[test]
fn the_window_simulates_a_loaded_serve_as_the_command_line_resolves_its_file() {
    let (dir, original, harness) = loaded_window("cli");
    let window = harness.state().state.named_serves();
    for (i, serve) in original.serves.iter().enumerate() {
        // `spinlab snapshot --set` (with no flags) and `spinlab simulate --serve FILE`.
        let set_cli = resolve(&[serve.layer.clone(), ServeLayer::default()]).unwrap();
        let file = dir.join(format!("serve-{i}.toml"));
        std::fs::write(&file, toml::to_string(&serve.layer).unwrap()).unwrap();
        let serve_cli = resolve(&[read_layer(&file).unwrap()]).unwrap();
        assert_eq!(window[i], set_cli, "serve {}", i + 1);
        assert_eq!(window[i], serve_cli, "serve {}", i + 1);
    }
    // The fields the editor has no control for are the ones that matter here: the first
    // serve steps at 0.5 ms, the second on a custom surface with μ 0.71 at 2.5 ms, the
    // third in a 1.25 m/s down-draught at 90 % humidity.
    assert!((window[0].model.dt_s - 0.5e-3).abs() < 1e-15);
    assert!((window[0].model.air.wind_mps.z - 0.7).abs() < 1e-12);
    assert!((window[1].model.surface.mu - 0.71).abs() < 1e-12);
    assert!((window[1].model.dt_s - 2.5e-3).abs() < 1e-15);
    assert!((window[2].model.air.wind_mps.z + 1.25).abs() < 1e-12);
    // The same trajectory, to the last bit, as `spinlab simulate --serve` prints.
    let serve_file = dir.join("serve-0.toml");
    let json = cli_support::json(&[
        "simulate",
        "--json",
        "--serve",
        serve_file.to_str().unwrap(),
    ]);
    let cli_landing = &json["bounces"][0]["position_m"];
    let ours = physics::simulate(&window[0].spec, &window[0].model).unwrap();
    let landing = ours.bounces[0].position_m;
    for (axis, value) in [landing.x, landing.y].into_iter().enumerate() {
        let cli = cli_landing[axis].as_f64().unwrap();
        // JSON prints the shortest round-trip form of the f64: equal to 1e-12 m.
        assert!((cli - value).abs() < 1e-12, "axis {axis}: {cli} vs {value}");
    }
}

#[test]
fn a_loaded_serve_keeps_its_file_fields_across_a_restart_of_the_window() {
    let (dir, _, harness) = loaded_window("restart");
    let state = harness.state().state.clone();
    let config = dir.join("config");
    spinlab::settings::save(&config, &state).unwrap();
    let (restored, notice) = spinlab::settings::load(&config);
    assert_eq!(notice, None);
    // The saved window state holds each serve's file fields: the same serves, simulated
    // the same, after a restart.
    assert_eq!(restored.serves, state.serves);
    assert_eq!(restored.named_serves(), state.named_serves());
    assert!(restored.serves.iter().all(|s| s.origin.is_some()));
}

#[test]
fn showing_a_serve_beyond_a_sliders_range_keeps_it_as_loaded() {
    // Files take 1–300 km/h; the speed slider spans 54–270. Selecting either serve draws its
    // editor, which must not pull the speed onto the rail.
    let dir = temp_dir("beyond");
    let input = dir.join("edge.toml");
    std::fs::write(
        &input,
        "[[serve]]\nname = \"fast\"\ncolour = \"#E69F00\"\nspeed_kmh = 290\n\n\
         [[serve]]\nname = \"crawl\"\ncolour = \"#56B4E9\"\nspeed_kmh = 20\n",
    )
    .unwrap();
    let original = load(&input).unwrap();
    let mut harness = window_harness(paused(), [1280.0, 900.0]);
    harness.run_steps(2);
    click_set_button(&mut harness, "Load", &input);
    for i in [0, 1, 0] {
        harness.state_mut().state.selected = i;
        harness.run_steps(3);
    }
    let window = harness.state().state.named_serves();
    for (serve, kmh) in window.iter().zip([290.0, 20.0]) {
        let speed_kmh = serve.spec.launch.angles().speed_mps * 3.6;
        assert!(
            (speed_kmh - kmh).abs() < 1e-9,
            "{}: {speed_kmh}",
            serve.name
        );
    }
    let output = dir.join("out.toml");
    click_set_button(&mut harness, "Save", &output);
    assert_same_fields(&load(&output).unwrap(), &original);
}
