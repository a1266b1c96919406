//! Issue 20: names a coach understands (grouped presets with left-handed versions, mirroring
//! to the other court and hand, "Service window" in the top bar) and a calm layout (the
//! service-window panel docked beside the view, never over its court).

mod ui_support;

use egui::accesskit::Role;
use egui_kittest::kittest::Queryable;
use spinlab::physics;
use spinlab::ui::ServeEdit;
use ui_support::{paused, window_at_60_hz};

fn landing_m(serve: &ServeEdit) -> glam::DVec3 {
    let named = serve.to_named();
    physics::simulate(&named.spec, &named.model)
        .expect("the serve flies")
        .bounces[0]
        .position_m
}

#[test]
fn the_other_court_and_the_other_hand_together_fly_the_mirror_image() {
    for name in ["flat", "slice", "kick", "topspin", "second-serve"] {
        let serve = ServeEdit::from_preset(name).expect("a coaching preset");
        let mirrored = serve.other_court().other_hand();
        let (a, b) = (landing_m(&serve), landing_m(&mirrored));
        // The court, the air and the models are symmetric about x = 0: the bounce is the
        // mirror image to rounding (1 µm).
        assert!(
            (a.x + b.x).abs() < 1e-6 && (a.y - b.y).abs() < 1e-6,
            "{name}: {a} and {b}"
        );
        assert_eq!(serve.court_side().name(), "deuce");
        assert_eq!(mirrored.court_side().name(), "ad");
        // The left-handed preset is that mirror image.
        let lefty = ServeEdit::from_preset(&format!("{name} (left-handed)")).expect("lefty");
        assert_eq!(lefty.name, format!("{name} (left-handed)"));
        assert_eq!(landing_m(&lefty), b);
    }
    // The other hand alone keeps the court and the topspin and turns the sidespin: a slice
    // that curved toward −x now curves toward +x.
    let slice = ServeEdit::from_preset("slice").expect("slice");
    let lefty_spin = slice.other_hand();
    assert_eq!(lefty_spin.topspin_rpm, slice.topspin_rpm);
    assert_eq!(lefty_spin.sidespin_rpm, -slice.sidespin_rpm);
    assert!(slice.sidespin_rpm != 0.0);
    assert!(landing_m(&lefty_spin).x > landing_m(&slice).x);
}

#[test]
fn the_preset_picker_groups_coaching_presets_apart_from_the_seed_programs() {
    let groups = ServeEdit::preset_groups();
    let names = |i: usize| groups[i].1.clone();
    assert_eq!(
        names(0),
        ["flat", "slice", "kick", "topspin", "second-serve"]
    );
    assert_eq!(names(1)[2], "kick (left-handed)");
    assert!(names(2).iter().all(|n| n.starts_with("seed-")));
    assert!(names(2).contains(&"seed-test3-backspin".to_string()));
    assert!(names(0)
        .iter()
        .chain(&names(1))
        .all(|n| !n.contains("seed")));

    let mut harness = window_at_60_hz(paused());
    harness
        .get_by_role_and_label(Role::ComboBox, "Preset")
        .click();
    harness.run_steps(2);
    harness.get_by_label("Coaching (right-handed)");
    harness.get_by_label("Coaching (left-handed)");
    harness.get_by_label("kick (left-handed)").click();
    harness.run_steps(2);
    let serve = &harness.state().state.serves[0];
    assert_eq!(serve.name, "kick (left-handed)");
    // kick: 2200 rpm of gyro spin (assets/serves/kick.toml), mirrored.
    assert!((serve.gyro_rpm + 2200.0).abs() < 1e-6);
    assert!(serve.lateral_m < 0.0);
    // The editor's mirror buttons take it back.
    harness.get_by_label("Other court").click();
    harness.run_steps(2);
    harness.get_by_label("Other hand").click();
    harness.run_steps(2);
    let serve = &harness.state().state.serves[0];
    let kick = ServeEdit::from_preset("kick").expect("kick");
    assert_eq!(serve.gyro_rpm, kick.gyro_rpm);
    assert_eq!(serve.lateral_m, kick.lateral_m);
    assert_eq!(serve.azimuth_deg, kick.azimuth_deg);
}

#[test]
fn the_service_window_panel_docks_beside_the_view_and_says_its_name() {
    let mut state = paused();
    state.window_panel.open = false;
    let mut harness = window_at_60_hz(state.clone());
    let closed = harness.state().view_request().expect("a view");
    // The top bar names it in full.
    harness
        .get_by_role_and_label(Role::Button, "Service window")
        .click();
    harness.run_steps(30);
    assert!(harness.state().state.window_panel.open);
    let open = harness.state().view_request().expect("a view");
    let heading = harness
        .get_all_by_role_and_label(Role::Label, "Service window")
        .map(|n| n.rect())
        .next()
        .expect("the panel's heading");
    // The view gave up the panel's width: the panel lies right of the view, over none of it.
    let view_right = (open.origin_px[0] + open.size_px[0]) as f32;
    assert!(
        heading.left() >= view_right,
        "the panel's heading at x {} is inside the view ending at {view_right}",
        heading.left()
    );
    let width = harness.state().state.layout.window_panel_width;
    assert!(
        (closed.size_px[0] as f32 - open.size_px[0] as f32 - width).abs() <= 2.0,
        "view {} px closed, {} px open, panel {width}",
        closed.size_px[0],
        open.size_px[0]
    );
}
