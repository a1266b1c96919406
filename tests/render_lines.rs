//! Court lines at every angle: from low, grazing and oblique cameras each line's pixels form
//! an unbroken run (no gap longer than a pixel), and in the top view, full size and in a
//! 2×2 split pane, the lines meet at the court's corners without a jog or a stub.
//!
//! The lines are the ITF's (physics::court: dimensions to the outer edges, baselines 10 cm,
//! the other lines 5 cm). A line pixel is one whose every channel is at least 120: white
//! paint covering at least about a fifth of a pixel over the hard court's blue (#3A5F8A,
//! red about 60 when lit), which no court, surround or net pixel reaches.
//!
//! Runs on whatever adapter wgpu finds (CI: lavapipe, or llvmpipe through GL).

mod common;

use common::*;
use glam::{Vec2, Vec3};
use spinlab::physics::court;
use spinlab::render::{Camera, OrbitCamera, ViewName};
use spinlab::snapshot::{Layout, Picture, SnapshotOptions, ViewChoice};

/// Every court line as its centre line on the court (m): the two ends and its name.
fn court_lines() -> Vec<(&'static str, Vec2, Vec2)> {
    let half_doubles = court::DOUBLES_HALF_WIDTH_M as f32;
    let half_singles = court::SINGLES_HALF_WIDTH_M as f32;
    let far = court::FAR_BASELINE_Y_M as f32;
    let line = court::LINE_WIDTH_M as f32;
    let base = court::BASELINE_WIDTH_M as f32;
    let near_service = court::NEAR_SERVICE_LINE_Y_M as f32 + line * 0.5;
    let far_service = court::FAR_SERVICE_LINE_Y_M as f32 - line * 0.5;
    let sideline = |x: f32| (Vec2::new(x, 0.0), Vec2::new(x, far));
    let mut lines = vec![
        (
            "near baseline",
            Vec2::new(-half_doubles, base * 0.5),
            Vec2::new(half_doubles, base * 0.5),
        ),
        (
            "far baseline",
            Vec2::new(-half_doubles, far - base * 0.5),
            Vec2::new(half_doubles, far - base * 0.5),
        ),
        (
            "near service line",
            Vec2::new(-half_singles, near_service),
            Vec2::new(half_singles, near_service),
        ),
        (
            "far service line",
            Vec2::new(-half_singles, far_service),
            Vec2::new(half_singles, far_service),
        ),
        (
            "centre service line",
            Vec2::new(0.0, near_service),
            Vec2::new(0.0, far_service),
        ),
    ];
    for (name, x) in [
        ("left doubles sideline", -half_doubles + line * 0.5),
        ("right doubles sideline", half_doubles - line * 0.5),
        ("left singles sideline", -half_singles + line * 0.5),
        ("right singles sideline", half_singles - line * 0.5),
    ] {
        let (a, b) = sideline(x);
        lines.push((name, a, b));
    }
    lines
}

fn is_line(rgb: [u8; 3]) -> bool {
    rgb.iter().all(|&c| c >= 120)
}

/// Whether the ray from the eye to a court point passes through the net (posts included) or
/// the point is hidden by a serve's trail or ball (within 10 px of its projected path).
fn hidden(camera: &Camera, point_m: Vec3, path_px: &[Vec2], at_px: Vec2) -> bool {
    let net_y = court::NET_Y_M as f32;
    let eye = camera.eye_m;
    if (eye.y - net_y) * (point_m.y - net_y) < 0.0 {
        let f = (net_y - eye.y) / (point_m.y - eye.y);
        let crossing = eye + (point_m - eye) * f;
        if crossing.x.abs() <= court::NET_POST_X_M as f32 + 0.2
            && crossing.z <= court::NET_POST_HEIGHT_M as f32 + 0.05
        {
            return true;
        }
    }
    path_px.iter().any(|p| p.distance(at_px) < 10.0)
}

/// The longest stretch (px on screen) of a line's visible centre with no line pixel within a
/// pixel of it, and how many samples were visible.
fn longest_gap_px(picture: &Picture, path_px: &[Vec2], a: Vec2, b: Vec2) -> (f32, usize) {
    let lift = 0.003;
    let steps = ((b - a).length() / 0.01).ceil() as usize;
    let [w, h] = picture.size_px;
    let mut longest: f32 = 0.0;
    let mut visible = 0;
    let mut last_found: Option<Vec2> = None;
    for i in 0..=steps {
        let p = a + (b - a) * (i as f32 / steps as f32);
        let world = p.extend(lift);
        let Some(px) = picture.pixel_of(world) else {
            last_found = None;
            continue;
        };
        let inside = px.x >= 2.0 && px.y >= 2.0 && px.x < w as f32 - 2.0 && px.y < h as f32 - 2.0;
        if !inside || hidden(&picture.camera, world, path_px, px) {
            last_found = None;
            continue;
        }
        visible += 1;
        if any_near(picture, world, 1, is_line) {
            if let Some(last) = last_found {
                longest = longest.max(last.distance(px));
            }
            last_found = Some(px);
        }
    }
    (longest, visible)
}

/// Draws the presets `names` (hard court) from `view` and returns the picture and where the
/// first one's path projects.
fn draw(
    names: &[&str],
    view: ViewChoice,
    size_px: [u32; 2],
    layout: Layout,
) -> (Picture, Vec<Vec2>) {
    let mut snapshotter = snapshotter();
    let options = SnapshotOptions {
        size_px,
        view,
        time_s: None,
        ui: false,
        layout,
        ..Default::default()
    };
    let (picture, simulated) = picture(&mut snapshotter, &serves(names), &options);
    save_for_a_look(&picture);
    let path_px = simulated[0]
        .trajectory
        .samples
        .iter()
        .filter_map(|s| picture.pixel_of(s.position_m.as_vec3()))
        .collect();
    (picture, path_px)
}

/// With SPINLAB_TEST_PICTURES=DIR set, writes the picture there to be looked at.
fn save_for_a_look(picture: &Picture) {
    use std::sync::atomic::{AtomicUsize, Ordering};
    static COUNT: AtomicUsize = AtomicUsize::new(0);
    if let Ok(dir) = std::env::var("SPINLAB_TEST_PICTURES") {
        let n = COUNT.fetch_add(1, Ordering::Relaxed);
        let path = std::path::Path::new(&dir).join(format!("lines_{n}.png"));
        let [w, h] = picture.size_px;
        image::save_buffer(&path, &picture.rgba, w, h, image::ColorType::Rgba8)
            .expect("picture written");
    }
}

fn orbit(yaw_deg: f32, pitch_deg: f32, distance_m: f32, target_y_m: f32) -> ViewChoice {
    ViewChoice::Camera(
        OrbitCamera {
            yaw_rad: yaw_deg.to_radians(),
            pitch_rad: pitch_deg.to_radians(),
            distance_m,
            target_m: Vec3::new(0.0, target_y_m, 0.0),
            ..OrbitCamera::default()
        }
        .camera(),
    )
}

#[test]
fn every_line_is_unbroken_from_low_grazing_and_oblique_cameras() {
    // Grazing: the eye 1–3 m up and 20–40 m away, where a 5 cm line across the view covers
    // a tenth of a pixel or less, and oblique (30°, 75° around), where lines run diagonally.
    let views = [
        (
            "behind the server, 2.5° up",
            orbit(0.0, 2.5, 12.0, 8.0),
            [640, 360],
        ),
        (
            "80° around, 2° up",
            orbit(80.0, 2.0, 30.0, 11.9),
            [1280, 720],
        ),
        (
            "30° around, 5° up",
            orbit(30.0, 5.0, 35.0, 11.9),
            [640, 360],
        ),
        (
            "75° around, 4° up",
            orbit(75.0, 4.0, 30.0, 11.9),
            [640, 360],
        ),
        (
            "10° around, 12° up, far",
            orbit(10.0, 12.0, 45.0, 11.9),
            [1280, 720],
        ),
        (
            "broadcast",
            ViewChoice::Named(ViewName::Broadcast),
            [1280, 720],
        ),
    ];
    let mut failures = Vec::new();
    for (view_name, view, size_px) in views {
        let (picture, path_px) = draw(&["kick"], view, size_px, Layout::Overlay);
        // Lines wholly behind the net or out of the picture are not probed, but every view
        // shows most of the court.
        let mut lines_seen = 0;
        for (line, a, b) in court_lines() {
            let (gap_px, visible) = longest_gap_px(&picture, &path_px, a, b);
            lines_seen += usize::from(visible > 0);
            if visible > 0 && gap_px > 2.0 {
                failures.push(format!(
                    "{view_name} ({}x{}): {line} has a gap of {gap_px:.1} px",
                    size_px[0], size_px[1]
                ));
            }
        }
        if lines_seen < 6 {
            failures.push(format!(
                "{view_name}: only {lines_seen} lines in the picture"
            ));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

#[test]
fn in_the_top_view_lines_meet_at_the_corners_in_full_size_and_in_split_panes() {
    let half_doubles = court::DOUBLES_HALF_WIDTH_M as f32;
    let far = court::FAR_BASELINE_Y_M as f32;
    for (size_px, layout) in [([640, 360], Layout::Overlay), ([640, 360], Layout::Split)] {
        // Four serves split into a 2×2 grid; the first pane is the one probed.
        let names: &[&str] = match layout {
            Layout::Split => &["kick", "flat", "slice", "topspin"],
            _ => &["kick"],
        };
        let view = ViewChoice::Named(ViewName::Top);
        let (picture, path_px) = draw(names, view, size_px, layout);
        let where_ = format!("{}x{} {layout:?}", size_px[0], size_px[1]);
        for (line, a, b) in court_lines() {
            let (gap_px, visible) = longest_gap_px(&picture, &path_px, a, b);
            assert!(visible > 0, "{where_}: {line} not in the picture");
            assert!(
                gap_px <= 2.0,
                "{where_}: {line} has a gap of {gap_px:.1} px"
            );
        }
        for (sx, y, inward_y) in [
            (-1.0f32, 0.0f32, 1.0f32),
            (1.0, 0.0, 1.0),
            (-1.0, far, -1.0),
            (1.0, far, -1.0),
        ] {
            let corner = Vec3::new(sx * half_doubles, y, 0.003);
            let c = picture
                .pixel_of(corner)
                .expect("corner in front of the camera");
            // One pixel of the court, in metres, at the corner.
            let m_per_px = 1.0
                / picture
                    .pixel_of(corner + Vec3::X)
                    .map_or(1.0, |p| p.distance(c));
            let probe = |dx_px: f32, dy_px: f32| {
                let p = corner + Vec3::new(sx * dx_px, inward_y * dy_px, 0.0) * m_per_px;
                around(&picture, p, 0)[0].2
            };
            // Just inside the corner, where the baseline and the sideline overlap: paint.
            let inside = probe(-0.6, 0.6);
            assert!(
                is_line(inside),
                "{where_}: corner {corner:?} inside {inside:?}"
            );
            // 2 px beyond the sideline's outer edge, level with the baseline, and 2 px beyond
            // the baseline's outer edge, in line with the sideline: no paint (no stub).
            let beside = probe(2.0, 0.5 * 0.10 / m_per_px);
            let behind = probe(-0.5 * 0.05 / m_per_px, -2.0);
            assert!(
                !is_line(beside) && !is_line(behind),
                "{where_}: corner {corner:?}: beside {beside:?}, behind {behind:?}"
            );
        }
    }
}
