//! A real serve's tracked points are drawn where they are: the first serve of the match sample
//! (tests/data/hawkeye/atp_australian_open_2020MS101_pbp_first60.csv), imported, drawn from
//! the side with and without its markers; every changed pixel lies near the projection of one
//! of its four tracked points (impact, net crossing, bounce, return contact), and each
//! point's projection changed.

mod common;

use common::*;
use glam::Vec3;
use spinlab::analysis::watch::Unwatched;
use spinlab::import::{import, Choice};
use spinlab::render::Camera;
use spinlab::snapshot::{simulate_coloured, SnapshotOptions, ViewChoice};

const MATCH: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/tests/data/hawkeye/atp_australian_open_2020MS101_pbp_first60.csv"
);
const SIZE: [u32; 2] = [960, 360];

#[test]
fn each_tracked_marker_is_drawn_where_its_point_projects() {
    let text = std::fs::read_to_string(MATCH).unwrap();
    let choice = Choice {
        limit: Some(1),
        ..Choice::default()
    };
    let set = import(&text, "atp_australian_open_2020", &choice, &Unwatched)
        .unwrap()
        .set;
    let coloured = set.visible_resolved().unwrap();
    assert!(coloured[0].tracked.is_some());
    let with = simulate_coloured(&coloured).unwrap();
    let mut without = with.clone();
    without[0].tracked_m = [None; 4];
    // From the right of the court, level with its middle, far enough to see it all.
    let camera = Camera {
        eye_m: Vec3::new(30.0, 12.0, 2.0),
        target_m: Vec3::new(0.0, 12.0, 1.0),
        up: Vec3::Z,
        fov_y_rad: 40f32.to_radians(),
        near_m: 0.1,
        far_m: 200.0,
    };
    let options = SnapshotOptions {
        size_px: SIZE,
        view: ViewChoice::Camera(camera),
        legend: false,
        ..Default::default()
    };
    let mut snapshotter = snapshotter();
    let a = snapshotter.render(&with, &options).unwrap();
    let b = snapshotter.render(&without, &options).unwrap();
    let points: Vec<Vec3> = with[0].tracked_m.iter().flatten().copied().collect();
    assert_eq!(points.len(), 4, "impact, net, bounce and return");
    let projected: Vec<glam::Vec2> = points
        .iter()
        .map(|p| camera.pixel_of(*p, SIZE).expect("in view"))
        .collect();
    // A marker is 0.10 m in radius; at 30 m with a 40° field of view over 360 px that is
    // 0.10 / (30 · tan 20°) · 180 ≈ 1.6 px: allow its MSAA edge and the distance's spread.
    const NEAR_PX: f32 = 5.0;
    let mut changed = 0;
    for y in 0..SIZE[1] {
        for x in 0..SIZE[0] {
            let (p, q) = (a.rgb_at(x, y).unwrap(), b.rgb_at(x, y).unwrap());
            if p.iter().zip(q.iter()).any(|(m, n)| m.abs_diff(*n) > 24) {
                changed += 1;
                let here = glam::Vec2::new(x as f32 + 0.5, y as f32 + 0.5);
                let nearest = projected
                    .iter()
                    .map(|c| c.distance(here))
                    .fold(f32::INFINITY, f32::min);
                assert!(
                    nearest <= NEAR_PX,
                    "pixel ({x}, {y}) changed {nearest:.1} px from every marker"
                );
            }
        }
    }
    assert!(changed > 0, "no marker drawn");
    // Every point has its marker: a changed pixel within its radius (the trail, which runs
    // through the bounce, may cross the centre pixel itself).
    for (point, c) in points.iter().zip(&projected) {
        let marked = (-2i32..=2).any(|dy| {
            (-2i32..=2).any(|dx| {
                let (x, y) = ((c.x as i32 + dx) as u32, (c.y as i32 + dy) as u32);
                a.rgb_at(x, y) != b.rgb_at(x, y)
            })
        });
        assert!(marked, "no marker at {point} (pixel {c})");
    }
}
