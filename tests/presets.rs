//! The shipped presets and the spin behaviour the issue pins down.

use glam::DVec3;
use spinlab::physics::units::{kmh_to_mps, rpm_to_rad_s};
use spinlab::physics::{
    simulate, BoxSide, CallResult, Launch, LaunchAngles, Model, ServeSpec, Trajectory,
};
use spinlab::serve_file::presets;

fn run(preset: &str) -> Trajectory {
    let s = presets::serve(preset).unwrap();
    simulate(&s.spec, &s.model).unwrap()
}

#[test]
fn every_validated_preset_lands_in_the_deuce_box() {
    for preset in ["flat", "slice", "kick", "topspin", "second-serve"] {
        let t = run(preset);
        assert_eq!(
            (t.call.box_side, t.call.result),
            (BoxSide::Deuce, CallResult::In),
            "{preset}: {:?}",
            t.call
        );
        // And clears the net by a realistic margin (Hawk-Eye: median crossing about 1.13 m).
        let net = t.net.unwrap();
        assert!(
            net.clearance_m.unwrap() > 0.1 && net.z_m < 1.6,
            "{preset}: {net:?}"
        );
    }
}

/// A serve with the flat preset's speed, position and angles and 2500 rpm about one axis.
fn spun(top: f64, side: f64, gyro: f64) -> Trajectory {
    let spec = ServeSpec {
        position_m: DVec3::new(0.5, 0.3, 2.84),
        launch: Launch::Angles(LaunchAngles {
            speed_mps: kmh_to_mps(170.0),
            elevation_rad: (-4.5f64).to_radians(),
            azimuth_rad: (-6.0f64).to_radians(),
            topspin_rad_s: rpm_to_rad_s(top),
            sidespin_rad_s: rpm_to_rad_s(side),
            gyro_rad_s: rpm_to_rad_s(gyro),
        }),
    };
    simulate(&spec, &Model::validated()).unwrap()
}

#[test]
fn pure_topspin_lands_first_and_shortest_and_crosses_the_net_lowest() {
    let top = spun(2500.0, 0.0, 0.0);
    for (name, other) in [
        ("slice", spun(0.0, 2500.0, 0.0)),
        ("gyro", spun(0.0, 0.0, 2500.0)),
        ("no spin", spun(0.0, 0.0, 0.0)),
    ] {
        let (bt, bo) = (top.first_bounce().unwrap(), other.first_bounce().unwrap());
        assert!(bt.t_s < bo.t_s, "topspin lands first (vs {name})");
        assert!(
            bt.position_m.y < bo.position_m.y - 0.3,
            "topspin lands shorter by > 0.3 m (vs {name})"
        );
        assert!(
            top.net.unwrap().z_m < other.net.unwrap().z_m,
            "topspin crosses lower (vs {name})"
        );
    }
}

#[test]
fn slice_curves_toward_minus_x_in_flight() {
    let slice = spun(0.0, 2500.0, 0.0);
    let straight = spun(0.0, 0.0, 0.0);
    let (bs, bn) = (
        slice.first_bounce().unwrap(),
        straight.first_bounce().unwrap(),
    );
    // Magnus force along ω × v = z × y = −x: at 2500 rpm and 170 km/h that is about 0.5 m by
    // the bounce.
    assert!(
        bs.position_m.x < bn.position_m.x - 0.3,
        "{} vs {}",
        bs.position_m.x,
        bn.position_m.x
    );
    // And the path bends progressively: the heading at the bounce points further to −x.
    let heading = |v: DVec3| v.x.atan2(v.y);
    assert!(heading(bs.velocity_in_mps) < heading(bn.velocity_in_mps));
}

#[test]
fn the_kick_turns_toward_plus_x_at_the_bounce_and_bounces_higher_than_the_flat() {
    let kick = run("kick");
    let b = kick.first_bounce().unwrap();
    // Gyro spin about d slips the contact point toward −x; friction pushes the ball +x.
    assert!(
        b.heading_change_deg() > 2.0,
        "kick turns {}°",
        b.heading_change_deg()
    );
    let flat = run("flat");
    assert!(kick.peak_after_bounce_m.unwrap() > flat.peak_after_bounce_m.unwrap() + 0.2);
}

#[test]
fn seed_presets_run_on_the_seed_model() {
    for preset in [
        "seed-topspin",
        "seed-slice",
        "seed-kick",
        "seed-test3-topspin",
        "seed-test3-flat",
        "seed-test3-backspin",
    ] {
        let s = presets::serve(preset).unwrap();
        assert_eq!(s.model, Model::seed(), "{preset}");
        let t = simulate(&s.spec, &s.model).unwrap();
        assert!(t.samples.len() > 100, "{preset}");
    }
}

#[test]
fn an_unknown_preset_names_the_accepted_ones() {
    let err = presets::serve("no-such-serve").unwrap_err().to_string();
    assert!(
        err.contains("no-such-serve") && err.contains("flat") && err.contains("seed-kick"),
        "{err}"
    );
}

#[test]
fn a_serve_that_bounces_short_has_no_net_clearance() {
    // The flat preset at 54 km/h lands at y ≈ 8.6 m, short of the net (11.885 m), and crosses
    // the net plane on its way up again: that crossing is recorded but is no clearance of the
    // serve, in the readouts or the comparison.
    let mut s = presets::serve("flat").unwrap();
    if let Launch::Angles(a) = &mut s.spec.launch {
        a.speed_mps = kmh_to_mps(54.0);
    }
    let t = simulate(&s.spec, &s.model).unwrap();
    let bounce_y_m = t.first_bounce().unwrap().position_m.y;
    assert!(bounce_y_m < 11.0, "{bounce_y_m}");
    assert!(t.net.is_some_and(|n| n.t_s > t.first_bounce().unwrap().t_s));
    assert!(t.serve_net().is_none());
    let rows = spinlab::ui::readouts::readout_rows(&t, spinlab::ui::units::SpeedUnit::Kmh);
    let net = rows.iter().find(|(k, _)| *k == "Net clearance").unwrap();
    assert_eq!(net.1, "bounced before the net");
    // The flat preset itself clears the net on the way in: its own crossing.
    let flat = run("flat");
    assert_eq!(flat.serve_net(), flat.net.as_ref());
}
