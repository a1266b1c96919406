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
fn broadcast_side_and_top_keep_every_path_point_and_court_corner_in_the_picture() {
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
    for view in [ViewName::Broadcast, ViewName::Side, ViewName::Top] {
        let camera = view.camera(&points, SIZE);
        for &p in points.iter().chain(&corners) {
            let pixel = camera.pixel_of(p, SIZE);
            assert!(pixel.is_some_and(inside), "{view:?}: {p} at {pixel:?}");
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
