//! The figures for scale: drawn where `players` puts them (the receiver where the settings
//! say, the server under the contact point), only when asked, and refused with the flag's
//! range when the receiver is put off the court's surroundings.
//!
//! Runs on whatever adapter wgpu finds (CI: lavapipe, or llvmpipe through GL).

mod common;

use common::*;
use glam::Vec3;
use spinlab::physics::court;
use spinlab::players::PlayerSettings;
use spinlab::render::ViewName;
use spinlab::snapshot::{SnapshotOptions, ViewChoice};

/// The figures' slate (#5B6674) once lit: a grey with a little more blue than red, unlike the
/// blue court (far more blue), the green surround and white lines.
fn is_figure(c: [u8; 3]) -> bool {
    let [r, g, b] = c.map(i32::from);
    (40..=190).contains(&g) && (b - r) >= 0 && (b - r) <= 40 && (g - r).abs() <= 25
}

fn options(players: PlayerSettings) -> SnapshotOptions {
    SnapshotOptions {
        size_px: [640, 360],
        view: ViewChoice::Named(ViewName::Broadcast),
        time_s: Some(0.0),
        players,
        ..Default::default()
    }
}

#[test]
fn the_receiver_stands_where_the_settings_put_it_and_only_when_shown() {
    let mut snapshotter = snapshotter();
    let far = court::FAR_BASELINE_Y_M as f32;
    let shown = PlayerSettings {
        shown: true,
        receiver_x_m: -2.5,
        receiver_behind_m: 0.8,
    };
    // The receiver's chest, 1.2 m up, where the default puts it (the broadcast camera looks at
    // it from behind the server, over the net).
    let chest = |x: f32| Vec3::new(x, far + 0.8, 1.2);
    let (with, _) = picture(&mut snapshotter, &serves(&["kick"]), &options(shown));
    assert!(
        any_near(&with, chest(-2.5), 1, is_figure),
        "receiver at x = -2.5 m: {:?}",
        around(&with, chest(-2.5), 1)
    );
    // Moved across to x = +2.5 m: there now, not where it was.
    let moved = PlayerSettings {
        receiver_x_m: 2.5,
        ..shown
    };
    let (moved, _) = picture(&mut snapshotter, &serves(&["kick"]), &options(moved));
    assert!(
        any_near(&moved, chest(2.5), 1, is_figure),
        "{:?}",
        around(&moved, chest(2.5), 1)
    );
    assert!(
        !any_near(&moved, chest(-2.5), 1, is_figure),
        "{:?}",
        around(&moved, chest(-2.5), 1)
    );
    // Not asked for: no figure.
    let hidden = PlayerSettings {
        shown: false,
        ..shown
    };
    let (without, _) = picture(&mut snapshotter, &serves(&["kick"]), &options(hidden));
    assert!(
        !any_near(&without, chest(-2.5), 1, is_figure),
        "{:?}",
        around(&without, chest(-2.5), 1)
    );
}

#[test]
fn the_server_stands_under_the_contact_point_behind_the_baseline() {
    let mut snapshotter = snapshotter();
    let shown = PlayerSettings::default();
    let (picture, simulated) = picture(&mut snapshotter, &serves(&["kick"]), &options(shown));
    let contact = simulated[0].trajectory.samples[0].position_m.as_vec3();
    // The server's hips, 1 m up, 0.3 m left of and 0.4 m behind the contact point.
    let hips = Vec3::new(contact.x - 0.28, (contact.y - 0.4).min(-0.22), 1.0);
    assert!(
        any_near(&picture, hips, 2, is_figure),
        "server at {hips}: {:?}",
        around(&picture, hips, 2)
    );
}

#[test]
fn a_receiver_off_the_surroundings_is_refused_naming_the_flag_and_its_range() {
    let out = std::env::temp_dir().join(format!("spinlab-players-{}.png", std::process::id()));
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_spinlab"))
        .args([
            "snapshot",
            "--players",
            "--receiver-behind-m",
            "12",
            "--out",
        ])
        .arg(&out)
        .output()
        .expect("spinlab runs");
    let stderr = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(2), "{stderr}");
    assert!(
        stderr.contains("--receiver-behind-m: 12 is out of range; accepted -3 to 8 m"),
        "{stderr}"
    );
    assert!(!out.exists(), "nothing written");
}
