//! The named views frame the whole serve: every point of every preset's path (and the court)
//! projects inside the picture. Pure camera maths, no device.

mod common;

use common::serves;
use glam::Vec3;
use spinlab::physics::court;
use spinlab::render::{SurfaceLook, ViewName};
use spinlab::snapshot::scene_of;
use spinlab::snapshot::simulate_serves;

const SIZE: [u32; 2] = [1280, 720];

fn inside(p: glam::Vec2) -> bool {
    (0.0..=SIZE[0] as f32).contains(&p.x) && (0.0..=SIZE[1] as f32).contains(&p.y)
}

#[test]
fn broadcast_side_and_top_keep_every_path_point_and_court_corner_in_every_pane_size() {
    let simulated = simulate_serves(&serves(&[
        "flat",
        "kick",
        "slice",
        "topspin",
        "second-serve",
    ]))
    .unwrap();
    let scene = scene_of(&simulated, SurfaceLook::Hard, None);
    let points = scene.path_points_m();
    assert!(points.len() > 100);
    let (half, far) = (
        court::DOUBLES_HALF_WIDTH_M as f32,
        court::FAR_BASELINE_Y_M as f32,
    );
    let corners = [
        Vec3::new(-half, 0.0, 0.0),
        Vec3::new(half, 0.0, 0.0),
        Vec3::new(-half, far, 0.0),
        Vec3::new(half, far, 0.0),
    ];
    // Full size, a 2×2 split pane of it, and a pane of a 640×360 split.
    for size in [SIZE, [640, 360], [320, 180]] {
        let inside = |p: glam::Vec2| {
            (0.0..=size[0] as f32).contains(&p.x) && (0.0..=size[1] as f32).contains(&p.y)
        };
        for view in [ViewName::Broadcast, ViewName::Side, ViewName::Top] {
            let camera = view.camera(&points, size);
            for &p in points.iter().chain(&corners) {
                let pixel = camera.pixel_of(p, size);
                assert!(
                    pixel.is_some_and(inside),
                    "{view:?} {size:?}: {p} at {pixel:?}"
                );
            }
        }
    }
    // From behind the server and from behind the receiver, every first bounce is in sight.
    for view in [ViewName::Server, ViewName::Receiver] {
        let camera = view.camera(&points, SIZE);
        for serve in &simulated {
            let bounce = serve
                .trajectory
                .first_bounce()
                .unwrap()
                .position_m
                .as_vec3();
            let pixel = camera.pixel_of(bounce, SIZE);
            assert!(pixel.is_some_and(inside), "{view:?}: {bounce} at {pixel:?}");
        }
    }
}

#[test]
fn view_names_round_trip_and_unknown_names_are_refused() {
    for view in ViewName::ALL {
        assert_eq!(ViewName::parse(view.name()), Some(view));
    }
    assert_eq!(ViewName::parse("blimp"), None);
}

#[test]
fn the_side_view_looks_across_the_net_from_level_with_it_in_every_pane_size() {
    // A coach reads clearance in the side view: the camera looks across the court level with
    // the net (at most 5° above level), and the cord where the path crosses it sits in the
    // middle half of the picture, full size and in a 2×2 split pane.
    let simulated = simulate_serves(&serves(&["flat", "kick", "second-serve"])).unwrap();
    let scene = scene_of(&simulated, SurfaceLook::Hard, None);
    let points = scene.path_points_m();
    let net_y = court::NET_Y_M as f32;
    for size in [SIZE, [640, 360]] {
        let camera = ViewName::Side.camera(&points, size);
        let forward = (camera.target_m - camera.eye_m).normalize();
        let rise_deg = (-forward.z).asin().to_degrees();
        assert!(
            (0.0..=5.0).contains(&rise_deg),
            "{size:?}: looks down {rise_deg:.1}°"
        );
        for serve in &simulated {
            let x = serve.trajectory.serve_net().expect("crosses the net").x_m as f32;
            let cord = Vec3::new(
                x,
                net_y,
                court::net_cord_height_m(x as f64).unwrap_or(court::NET_CENTRE_HEIGHT_M) as f32,
            );
            let pixel = camera.pixel_of(cord, size).unwrap();
            let h = size[1] as f32;
            assert!(
                (0.25 * h..=0.75 * h).contains(&pixel.y),
                "{size:?} {}: the cord at {} px of {h}",
                serve.name,
                pixel.y
            );
        }
    }
}
