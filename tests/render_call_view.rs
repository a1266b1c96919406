//! The call close-up (`--view call`): the camera comes down to the first bounce; its
//! true-size footprint is drawn where the call's footprint lies, the nearest line's edge where
//! the court's geometry puts it, and the verdict in the corner says what the call says.

mod common;

use common::*;
use glam::Vec3;
use spinlab::render::{CallFocus, ViewName};
use spinlab::serve_file::ServeLayer;
use spinlab::snapshot::{Picture, SimulatedServe, SnapshotOptions, ViewChoice};

const SIZE: [u32; 2] = [1280, 720];

fn close_up(serve: spinlab::serve_file::NamedServe) -> (Picture, SimulatedServe) {
    let mut snapshotter = snapshotter();
    let options = SnapshotOptions {
        size_px: SIZE,
        view: ViewChoice::Named(ViewName::Call),
        legend: false,
        ..Default::default()
    };
    let (picture, simulated) = picture(&mut snapshotter, &[serve], &options);
    (picture, simulated.into_iter().next().unwrap())
}

fn rgb(picture: &Picture, world_m: Vec3) -> [u8; 3] {
    let p = picture.pixel_of(world_m).expect("in front of the camera");
    picture
        .rgb_at(p.x as u32, p.y as u32)
        .expect("in the picture")
}

/// The mark's colour over the court: the serve's trail colour at 0.92 opacity, so warmer
/// than court blue (the flat preset's mark is orange, #E69F00).
fn is_mark(c: [u8; 3]) -> bool {
    c[0] > 150 && c[0] as i32 > c[2] as i32 + 60
}

#[test]
fn the_close_up_draws_the_footprint_against_the_line_edge_where_the_physics_puts_them() {
    let (picture, serve) = close_up(serves(&["flat"]).remove(0));
    let call = &serve.trajectory.call;
    let footprint = call.footprint.expect("it landed");
    let focus = CallFocus::of(&serve.trajectory).unwrap();
    // The picture's camera is the close-up's.
    assert_eq!(picture.camera, focus.camera(SIZE));
    let heading = footprint.heading.as_vec2().extend(0.0);
    let centre = footprint.centre_m.as_vec2().extend(0.0);
    let half_length = footprint.half_length_m as f32;
    // Inside the footprint, ahead of the ball resting on its near half: the mark.
    let inside = centre + heading * (0.6 * half_length);
    assert!(
        is_mark(rgb(&picture, inside)),
        "{:?}",
        rgb(&picture, inside)
    );
    // 2 cm past its far end: court.
    let past = centre + heading * (half_length + 0.02);
    assert!(
        is_court_blue(rgb(&picture, past)),
        "{:?}",
        rgb(&picture, past)
    );
    // The nearest line, which belongs to the box: its outer edge is the call's limit. 1 cm
    // inside that edge is line, 1 cm beyond it court, and 1 cm inside its inner edge (a line
    // is 5 cm wide, ITF) court again.
    let into_court = (focus.footprint_m - focus.line_edge_m).normalize();
    let width_m = spinlab::physics::court::LINE_WIDTH_M as f32;
    let on_line = focus.line_edge_m + into_court * 0.01;
    let beyond = focus.line_edge_m - into_court * 0.01;
    let inner = focus.line_edge_m + into_court * (width_m + 0.01);
    assert!(
        is_white(rgb(&picture, on_line)),
        "{:?}",
        rgb(&picture, on_line)
    );
    assert!(
        is_court_blue(rgb(&picture, beyond)),
        "{:?}",
        rgb(&picture, beyond)
    );
    assert!(
        is_court_blue(rgb(&picture, inner)),
        "{:?}",
        rgb(&picture, inner)
    );
    // The call's margin is how far the mark would move before no part of it touched the
    // line (a ball touching the line is in): its centre's distance to the outer edge plus its
    // reach away from the line.
    // How far an ellipse reaches along n: its support function, √((a·h·n)² + (b·h⊥·n)²).
    let n = glam::DVec2::new(-into_court.x as f64, -into_court.y as f64);
    let h = footprint.heading;
    let across = glam::DVec2::new(-h.y, h.x);
    let reach = ((footprint.half_length_m * h.dot(n)).powi(2)
        + (footprint.half_width_m * across.dot(n)).powi(2))
    .sqrt();
    let margin_mm = ((focus.line_edge_m - focus.footprint_m).length() as f64 + reach) * 1e3;
    assert!(
        (margin_mm - call.margin_mm.unwrap()).abs() < 1.0,
        "{margin_mm} mm"
    );
}

#[test]
fn the_verdict_in_the_corner_is_the_calls() {
    // The headline box fills the top right corner (12 px in) in the verdict's colour: the
    // Okabe–Ito bluish green for in, vermillion for out.
    let corner = |picture: &Picture| picture.rgb_at(SIZE[0] - 12 - 4, 12 + 3).unwrap();
    let near = |c: [u8; 3], want: [u8; 3]| c.iter().zip(want).all(|(a, b)| a.abs_diff(b) < 8);
    let (inside, serve) = close_up(serves(&["flat"]).remove(0));
    assert_eq!(
        serve.trajectory.call.result,
        spinlab::physics::CallResult::In
    );
    assert!(
        near(corner(&inside), [0x00, 0x9E, 0x73]),
        "{:?}",
        corner(&inside)
    );
    let long = serve_with(
        "flat",
        ServeLayer {
            elevation_deg: Some(-5.0),
            ..ServeLayer::default()
        },
    );
    let (outside, serve) = close_up(long);
    assert_eq!(
        serve.trajectory.call.result,
        spinlab::physics::CallResult::Out
    );
    assert!(
        near(corner(&outside), [0xD5, 0x5E, 0x00]),
        "{:?}",
        corner(&outside)
    );
}
