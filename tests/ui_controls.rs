//! Issue 20: the editor's sliders shape a serve precisely. Each test drives the window's UI
//! under egui_kittest as a user would (pointer, Shift, keys, wheel, double-click) and checks
//! the value against the slider's stated resolution (`ui::editor::decimals`: 0.01° for the
//! launch angles, 0.1 km/h for the speed).

mod ui_support;

use egui::{Modifiers, Pos2};
use egui_kittest::Harness;
use spinlab::ui::editor::decimals;
use spinlab::ui::editor::ranges::ELEVATION_DEG;
use spinlab::ui::value_slider::resolution;
use spinlab::ui::SpinLabUi;
use ui_support::{drag_slider, handle_x, move_to, paused, press, rail, simulate, window_at_60_hz};

fn harness() -> Harness<'static, SpinLabUi> {
    window_at_60_hz(paused())
}

fn elevation(harness: &Harness<'static, SpinLabUi>) -> f64 {
    harness.state().state.serves[0].elevation_deg
}

/// Drags the elevation handle by `dx_px`, Shift held or not; returns how far it moved.
fn drag_elevation(harness: &mut Harness<'static, SpinLabUi>, dx_px: i32, shift: bool) -> f64 {
    let before = elevation(harness);
    drag_slider(harness, "Elevation", before, ELEVATION_DEG, dx_px, shift);
    elevation(harness) - before
}

#[test]
fn the_rails_span_the_editor_panel() {
    let harness = harness();
    let editor = harness.state().state.layout.editor_width;
    for label in ["Speed", "Elevation", "Azimuth", "Topspin"] {
        let width = rail(&harness, label).width();
        // The panel's inner width less its margins and the scroll bar (about 30 points);
        // the old rails were 97 points whatever the panel's width.
        assert!(
            width >= editor - 40.0,
            "{label}: rail {width} points in a {editor}-point panel"
        );
    }
}

#[test]
fn a_one_pixel_shift_drag_moves_the_elevation_by_at_most_its_resolution() {
    let mut harness = harness();
    let step = resolution(decimals::ANGLE);
    assert_eq!(step, 0.01);
    let moved = drag_elevation(&mut harness, 1, true);
    assert!(
        moved.abs() <= step + 1e-9,
        "one pixel with Shift moved the elevation {moved}°"
    );
    // Ten pixels with Shift move it 0.1° or less: a tenth of the plain speed, at most.
    let moved = drag_elevation(&mut harness, 10, true);
    assert!(
        moved > 0.0 && moved <= 10.0 * step + 1e-9,
        "ten pixels with Shift moved {moved}°"
    );
    // Without Shift, ten pixels move ten times the rail's degrees a pixel (30° over the rail).
    let rect = rail(&harness, "Elevation");
    let per_px = 30.0 / f64::from(rect.width() - 0.8 * rect.height());
    let moved = drag_elevation(&mut harness, 10, false);
    assert!(
        (moved - 10.0 * per_px).abs() <= step + 1e-9,
        "ten plain pixels moved {moved}°, expected {}°",
        10.0 * per_px
    );
}

#[test]
fn arrow_keys_and_the_wheel_step_a_focused_slider_by_its_resolution() {
    let mut harness = harness();
    let rect = rail(&harness, "Elevation");
    let before = elevation(&harness);
    // A click on the handle focuses the slider without moving it.
    let at = Pos2::new(handle_x(rect, before, ELEVATION_DEG), rect.center().y);
    move_to(&mut harness, at);
    press(&mut harness, at, true);
    press(&mut harness, at, false);
    assert_eq!(elevation(&harness), before);
    harness.key_press(egui::Key::ArrowRight);
    harness.run_steps(1);
    harness.key_press(egui::Key::ArrowRight);
    harness.run_steps(1);
    let moved = elevation(&harness) - before;
    assert!((moved - 0.02).abs() < 1e-9, "two presses moved {moved}°");
    harness.key_press(egui::Key::ArrowDown);
    harness.run_steps(1);
    let moved = elevation(&harness) - before;
    assert!((moved - 0.01).abs() < 1e-9, "then down: {moved}°");
    // One wheel notch up: one step.
    harness.event(egui::Event::MouseWheel {
        unit: egui::MouseWheelUnit::Line,
        delta: egui::vec2(0.0, 1.0),
        phase: egui::TouchPhase::Move,
        source: egui::MouseWheelSource::Wheel,
        modifiers: Modifiers::NONE,
    });
    harness.run_steps(1);
    let moved = elevation(&harness) - before;
    assert!((moved - 0.02).abs() < 1e-9, "then a notch: {moved}°");
    // The preset's digits stay: flat's −6.475° steps to −6.455°, not onto a grid.
    assert!((elevation(&harness) - (-6.455)).abs() < 1e-12);
}

#[test]
fn a_double_click_resets_a_slider_to_the_presets_value() {
    let mut harness = harness();
    // flat: 190 km/h, elevation −6.475° (assets/serves/flat.toml).
    let moved = drag_elevation(&mut harness, 40, false);
    assert!(moved > 1.0, "{moved}");
    let rect = rail(&harness, "Elevation");
    let at = rect.center();
    for _ in 0..2 {
        move_to(&mut harness, at);
        press(&mut harness, at, true);
        press(&mut harness, at, false);
    }
    harness.run_steps(1);
    assert_eq!(elevation(&harness), -6.475);
}

#[test]
fn the_speed_slider_steps_by_a_tenth_of_the_unit() {
    let mut harness = harness();
    assert_eq!(resolution(decimals::SPEED), 0.1);
    let rect = rail(&harness, "Speed");
    let kmh = harness.state().state.serves[0].speed_mps * 3.6;
    let at = Pos2::new(handle_x(rect, kmh, (54.0, 270.0)), rect.center().y);
    move_to(&mut harness, at);
    press(&mut harness, at, true);
    press(&mut harness, at, false);
    harness.key_press(egui::Key::ArrowLeft);
    harness.run_steps(1);
    let now = harness.state().state.serves[0].speed_mps * 3.6;
    assert!((now - 189.9).abs() < 1e-9, "{now} km/h");
}

#[test]
fn dragging_a_slider_does_not_move_the_panels() {
    let mut sim = spinlab::sim::SimThread::spawn(|| {}).expect("the simulation thread starts");
    let mut harness = harness();
    simulate(&mut harness, &mut sim);
    let editor = harness.state().state.layout.editor_width;
    let readouts = harness.state().state.layout.readouts_width;
    let view = harness.state().view_request().expect("a view").size_px;
    // Through the whole rail and back: margins, calls and notes change length on the way.
    for dx_px in [120, -60, -140, 200] {
        drag_elevation(&mut harness, dx_px, false);
        simulate(&mut harness, &mut sim);
        harness.run_steps(10);
    }
    assert_eq!(harness.state().state.layout.editor_width, editor);
    assert_eq!(harness.state().state.layout.readouts_width, readouts);
    assert_eq!(
        harness.state().view_request().expect("a view").size_px,
        view
    );
}
