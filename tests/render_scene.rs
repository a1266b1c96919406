//! Checks of the drawn scene that need no golden image: world points projected through the
//! picture's own camera must land on the colours the scene puts there.
//!
//! Runs on whatever adapter wgpu finds (CI: lavapipe, or llvmpipe through GL).

mod common;

use common::*;
use glam::Vec3;
use spinlab::physics::{court, CallResult, Miss};
use spinlab::render::{palette, Camera, ViewName};
use spinlab::serve_file::ServeLayer;
use spinlab::snapshot::{SnapshotOptions, ViewChoice};

fn broadcast(size_px: [u32; 2]) -> SnapshotOptions {
    SnapshotOptions {
        size_px,
        view: ViewChoice::Named(ViewName::Broadcast),
        time_s: None,
        ui: false,
        ..Default::default()
    }
}

#[test]
fn from_straight_above_the_net_tape_is_a_white_line_across_the_court() {
    // The top view looks straight down: the net's strips stand edge-on to it, so what shows is
    // the top of the tape's fold (1 cm, widened to ≥ 1.25 px), white along the whole net.
    let mut snapshotter = snapshotter();
    let options = SnapshotOptions {
        view: ViewChoice::Named(ViewName::Top),
        ..broadcast([640, 360])
    };
    // A wide serve (trail to the right of the centre, +x) keeps the left of the net clear.
    let (picture, _) = picture(&mut snapshotter, &serves(&["kick"]), &options);
    for x in [-4.5f32, -3.0, -1.5, 0.5, 2.5] {
        let top = Vec3::new(
            x,
            court::NET_Y_M as f32,
            court::net_cord_height_m(x as f64).unwrap() as f32,
        );
        assert!(
            any_near(&picture, top, 1, is_white),
            "tape at x = {x} m: {:?}",
            around(&picture, top, 1)
        );
    }
    // A metre either side of the net there is only court.
    for dy in [-1.0f32, 1.0] {
        let court_point = Vec3::new(-3.0, court::NET_Y_M as f32 + dy, 0.0);
        assert!(
            around(&picture, court_point, 1)
                .iter()
                .all(|(_, _, c)| is_court_blue(*c)),
            "{:?}",
            around(&picture, court_point, 1)
        );
    }
}

#[test]
fn service_line_net_tape_trail_and_ball_are_where_the_camera_puts_them() {
    let mut snapshotter = snapshotter();
    let (picture, simulated) =
        picture(&mut snapshotter, &serves(&["kick"]), &broadcast([640, 360]));

    // The far service line, 2 m left of the centre (clear of the trails): a 5 cm line about
    // 30 m away, widened to ≥ 1.25 px, so white within a pixel of its projected centre.
    let far_service_y = (court::FAR_SERVICE_LINE_Y_M - court::LINE_WIDTH_M / 2.0) as f32;
    assert!(
        any_near(&picture, Vec3::new(-2.0, far_service_y, 0.003), 1, is_white),
        "far service line not white: {:?}",
        around(&picture, Vec3::new(-2.0, far_service_y, 0.003), 1)
    );
    // 0.7 m nearer the net there is only court.
    let court_point = Vec3::new(-2.0, far_service_y - 0.7, 0.0);
    assert!(
        around(&picture, court_point, 1)
            .iter()
            .all(|(_, _, c)| is_court_blue(*c)),
        "court not blue: {:?}",
        around(&picture, court_point, 1)
    );

    // The net tape 3 m left of the centre: 3 cm under the cord height of the physics.
    let x = -3.0f32;
    let tape_z = court::net_cord_height_m(x as f64).unwrap() as f32 - 0.03;
    let tape = Vec3::new(x, court::NET_Y_M as f32, tape_z);
    assert!(
        any_near(&picture, tape, 1, is_white),
        "tape: {:?}",
        around(&picture, tape, 1)
    );
    // Half-way down the net the court shows through the dark mesh: darker than the court
    // in front of it, but still blue.
    let mesh = around(&picture, Vec3::new(x, court::NET_Y_M as f32, 0.45), 0)[0].2;
    let in_front = around(&picture, Vec3::new(x, court::NET_Y_M as f32 - 1.5, 0.0), 0)[0].2;
    assert!(
        mesh[2] < in_front[2] && mesh[2] as i32 > mesh[0] as i32 + 10,
        "mesh {mesh:?} vs court {in_front:?}"
    );

    // The trail 0.25 s after contact, in the first palette colour (orange #E69F00, shaded
    // 0.7–1.0 by speed and 0.75–1.0 across the tube): red high, blue low.
    let trajectory = &simulated[0].trajectory;
    let mid = trajectory.state_at(0.25).unwrap().position_m.as_vec3();
    assert_eq!(simulated[0].colour_srgb, palette::TRAIL_COLOURS_SRGB[0]);
    let orange = |c: [u8; 3]| c[0] >= 150 && c[2] <= 80 && c[0] > c[1];
    assert!(
        any_near(&picture, mid, 2, orange),
        "trail: {:?}",
        around(&picture, mid, 2)
    );

    // The ball at its last position: optic yellow (#CCFF00), lit: green high, blue low.
    let last = trajectory.samples.last().unwrap().position_m.as_vec3();
    let yellow = |c: [u8; 3]| c[1] >= 160 && c[0] >= 110 && c[2] <= 90;
    let ball_centre = Vec3::new(last.x, last.y, last.z.max(0.0335 * 3.0));
    assert!(
        any_near(&picture, ball_centre, 1, yellow),
        "ball: {:?}",
        around(&picture, ball_centre, 1)
    );
}

#[test]
fn a_long_serve_leaves_its_mark_beyond_the_service_line() {
    let long = serve_with(
        "flat",
        ServeLayer {
            speed_kmh: Some(200.0),
            elevation_deg: Some(-2.0),
            ..Default::default()
        },
    );
    let mut snapshotter = snapshotter();
    let simulated = spinlab::snapshot::simulate_serves(std::slice::from_ref(&long)).unwrap();
    let call = simulated[0].trajectory.call;
    assert_eq!(call.result, CallResult::Out, "{call:?}");
    assert_eq!(call.miss, Some(Miss::Long), "{call:?}");
    let footprint = call.footprint.unwrap();
    let service_y = court::FAR_SERVICE_LINE_Y_M as f32;
    let centre = footprint.centre_m.as_vec2();
    assert!(centre.y > service_y + footprint.half_length_m as f32);

    // Straight down from 5 m over the point between the line and the mark; image up is −x,
    // so +y (away from the net) runs to the right.
    let middle = Vec3::new(centre.x, 0.5 * (centre.y + service_y), 0.0);
    let camera = Camera {
        eye_m: middle + Vec3::new(0.0, 0.0, 5.0),
        target_m: middle,
        up: Vec3::NEG_X,
        fov_y_rad: 60f32.to_radians(),
        near_m: 0.1,
        far_m: 100.0,
    };
    let options = SnapshotOptions {
        size_px: [640, 360],
        view: ViewChoice::Camera(camera),
        time_s: None,
        ui: false,
        ..Default::default()
    };
    let picture = snapshotter.render(&simulated, &options).unwrap();
    // The mark: the serve's orange at 92 % over the blue court.
    let mark = around(&picture, centre.extend(0.0), 0)[0].2;
    assert!(mark[0] >= 180 && mark[2] <= 100, "mark {mark:?}");
    // Where the path is above a court line y, so probes can keep 0.6 m clear of its trail.
    let path_x_at = |y: f32| {
        simulated[0]
            .trajectory
            .samples
            .iter()
            .min_by(|a, b| {
                let da = (a.position_m.y as f32 - y).abs();
                let db = (b.position_m.y as f32 - y).abs();
                da.total_cmp(&db)
            })
            .map(|s| s.position_m.x as f32)
            .unwrap()
    };
    // The service line, beside the path (the trail passes over it), white.
    let line_point = Vec3::new(path_x_at(service_y) + 0.6, service_y - 0.025, 0.0);
    assert!(
        any_near(&picture, line_point, 1, is_white),
        "line {:?}",
        around(&picture, line_point, 1)
    );
    // The mark lies beyond the line in the picture too, by its true distance at this scale.
    let mark_px = picture.pixel_of(centre.extend(0.0)).unwrap();
    let line_px = picture.pixel_of(line_point).unwrap();
    assert!(
        mark_px.x > line_px.x + 20.0,
        "mark at {mark_px}, line at {line_px}"
    );
    // Between them, beside the path, only court.
    let between_y = service_y + 0.5 * (centre.y - service_y);
    let between = Vec3::new(path_x_at(between_y) + 0.6, between_y, 0.0);
    let between_pixels = around(&picture, between, 1);
    assert!(
        between_pixels.iter().all(|(_, _, c)| is_court_blue(*c)),
        "between: {between_pixels:?}"
    );
}

#[test]
fn changing_the_preset_changes_the_picture_and_the_same_preset_does_not() {
    let mut snapshotter = snapshotter();
    let options = broadcast([320, 180]);
    let (kick, _) = picture(&mut snapshotter, &serves(&["kick"]), &options);
    let (kick_again, _) = picture(&mut snapshotter, &serves(&["kick"]), &options);
    let (slice, _) = picture(&mut snapshotter, &serves(&["slice"]), &options);
    let differing = |a: &[u8], b: &[u8]| {
        a.chunks(4)
            .zip(b.chunks(4))
            .filter(|(p, q)| p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > 40))
            .count()
    };
    assert_eq!(
        differing(&kick.rgba, &kick_again.rgba),
        0,
        "rendering is deterministic"
    );
    // A different path moves at least a trail's worth of pixels: > 100 of 57 600.
    let moved = differing(&kick.rgba, &slice.rgba);
    assert!(moved > 100, "kick and slice differ in {moved} pixels");
}

#[test]
fn sizes_of_zero_or_beyond_the_device_are_refused_as_usage_errors() {
    let mut snapshotter = snapshotter();
    let simulated = spinlab::snapshot::simulate_serves(&serves(&["flat"])).unwrap();
    let max = snapshotter.gpu().max_texture_side_px();
    for size_px in [[0, 0], [100, 0], [max + 1, 10]] {
        let options = SnapshotOptions {
            size_px,
            ..SnapshotOptions::default()
        };
        let error = snapshotter.render(&simulated, &options).unwrap_err();
        assert!(error.is_usage(), "{size_px:?}: {error}");
    }
}

#[test]
fn the_court_is_coloured_by_its_surface() {
    // Up-facing ground is lit by 0.3 + 0.15 + 0.6·sin 60° = 0.97 of its colour (lit.wgsl), a
    // shift of about 3 sRGB levels; grass stripes add ±5 % (about ±8 levels). Tolerances:
    // 12 levels for flat colours, 20 for grass.
    let mut snapshotter = snapshotter();
    let service_box = Vec3::new(-2.0, 15.0, 0.0);
    let beside = Vec3::new(-7.5, 8.0, 0.0);
    let close = |rgb: [u8; 3], hex: u32, tolerance: u8| {
        rgb.iter()
            .zip(palette::srgb_bytes(hex))
            .all(|(a, b)| a.abs_diff(b) <= tolerance)
    };
    // A surface with its friction replaced (`--surface clay --mu 0.5`) is custom in the
    // physics and in the legend, and keeps the court it was made from.
    for (surface, mu, named, inside_hex, surround_hex, tolerance) in [
        (
            "hard",
            None,
            "hard",
            palette::HARD_INSIDE_SRGB,
            palette::HARD_SURROUND_SRGB,
            12,
        ),
        (
            "clay",
            None,
            "clay",
            palette::CLAY_INSIDE_SRGB,
            palette::CLAY_SURROUND_SRGB,
            12,
        ),
        (
            "clay",
            Some(0.5),
            "custom (clay)",
            palette::CLAY_INSIDE_SRGB,
            palette::CLAY_SURROUND_SRGB,
            12,
        ),
        (
            "grass",
            None,
            "grass",
            palette::GRASS_SRGB,
            palette::GRASS_SRGB,
            20,
        ),
    ] {
        let serve = serve_with(
            "flat",
            ServeLayer {
                model: Some(spinlab::serve_file::ModelLayer {
                    surface: Some(surface.parse().unwrap()),
                    mu,
                    ..Default::default()
                }),
                ..Default::default()
            },
        );
        let (picture, simulated) = picture(&mut snapshotter, &[serve], &broadcast([320, 180]));
        assert_eq!(simulated[0].surface_name, named);
        let inside = around(&picture, service_box, 0)[0].2;
        let outside = around(&picture, beside, 0)[0].2;
        assert!(
            close(inside, inside_hex, tolerance),
            "{surface} inside: {inside:?}"
        );
        assert!(
            close(outside, surround_hex, tolerance),
            "{surface} surround: {outside:?}"
        );
    }
}

#[test]
fn with_the_ui_the_court_is_framed_beside_the_panel() {
    let mut snapshotter = snapshotter();
    let mut options = broadcast([640, 360]);
    options.ui = true;
    let (picture, _) = picture(&mut snapshotter, &serves(&["kick"]), &options);
    // The panel (230 points at 0.5 px per point, dark theme fill) covers the left; the scene
    // fills the rest.
    let [x0, _, width, _] = picture.viewport_px;
    assert!(x0 >= 115 && x0 + width == 640, "{:?}", picture.viewport_px);
    // The near baseline's left end (outer doubles corner) is right of the panel and white.
    let corner = Vec3::new(
        -(court::DOUBLES_HALF_WIDTH_M as f32) + 0.1,
        (court::BASELINE_WIDTH_M / 2.0) as f32,
        0.003,
    );
    let p = picture.pixel_of(corner).unwrap();
    assert!(p.x > x0 as f32 + 2.0, "corner at {p}, panel to {x0}");
    assert!(
        any_near(&picture, corner, 1, is_white),
        "{:?}",
        around(&picture, corner, 1)
    );
    // Under the panel: egui's dark panel fill, not court.
    let panel = picture.rgb_at(x0 / 2, 300).unwrap();
    assert!(panel.iter().all(|&c| c < 40), "panel {panel:?}");
}

#[test]
fn a_far_trail_is_at_least_two_pixels_wide() {
    // At 320×180 the kick's 6 cm trail beyond the net is about a third of a pixel wide at its
    // true size; the trail shader widens it to MIN_TRAIL_WIDTH_PX = 2. Across a row through
    // the trail (it runs up the picture there), at least two pixels must carry its colour.
    let mut snapshotter = snapshotter();
    let (picture, simulated) =
        picture(&mut snapshotter, &serves(&["kick"]), &broadcast([320, 180]));
    let t = simulated[0].trajectory.first_bounce().unwrap().t_s - 0.05;
    let point = simulated[0]
        .trajectory
        .state_at(t)
        .unwrap()
        .position_m
        .as_vec3();
    let p = picture.pixel_of(point).unwrap();
    let y = p.y.floor() as u32;
    let orange = |c: [u8; 3]| c[0] >= 120 && c[0] > c[2] + 60 && c[1] > c[2];
    let x0 = p.x.floor() as i32;
    let covered = (x0 - 5..=x0 + 5)
        .filter_map(|x| picture.rgb_at(x as u32, y))
        .filter(|c| orange(*c))
        .count();
    assert!(
        covered >= 2,
        "{covered} px of trail in row {y} around x {x0}"
    );
}

/// The sky is rasterized only where a ray can miss the drawn ground (shaders/sky.wgsl), and
/// the ground's edges are shared whole: on every surface, from every named view and from
/// orbit cameras all around (low and high, near and far, aimed at the court or panned to the
/// limits of the window's camera looking out, with the eye a few centimetres above the
/// court, and from under it), no pixel may be left at the pass's clear colour. Drawn without
/// MSAA, so that a crack one sample wide shows as a black pixel.
#[test]
fn sky_and_ground_cover_every_pixel_from_any_camera() {
    use spinlab::render::OrbitCamera;
    let Ok(mut snapshotter) = spinlab::snapshot::Snapshotter::with_msaa(1) else {
        panic!(
            "a wgpu adapter (install mesa-vulkan-drivers libvulkan1, or the EGL/GL Mesa packages)"
        );
    };
    let mut views: Vec<ViewChoice> = [
        ViewName::Broadcast,
        ViewName::Side,
        ViewName::Top,
        ViewName::Receiver,
        ViewName::Server,
    ]
    .map(ViewChoice::Named)
    .to_vec();
    let targets = [
        OrbitCamera::default().target_m,
        Vec3::new(40.0, -30.0, 0.0),
        Vec3::new(-40.0, 55.0, -5.0),
    ];
    for target_m in targets {
        for yaw_deg in [0.0f32, 45.0, 90.0, 150.0, 200.0, 300.0] {
            for (pitch_deg, distance_m) in
                [(2.0f32, 8.0f32), (12.0, 30.0), (35.0, 70.0), (-10.0, 20.0)]
            {
                let orbit = OrbitCamera {
                    yaw_rad: yaw_deg.to_radians(),
                    pitch_rad: pitch_deg.to_radians(),
                    distance_m,
                    target_m,
                    ..OrbitCamera::default()
                };
                views.push(ViewChoice::Camera(orbit.camera()));
            }
        }
    }
    // The eye 2 cm above the court, looking along it: the near plane dips under the court.
    let low = OrbitCamera {
        pitch_rad: 2f32.to_radians(),
        distance_m: 10.0,
        target_m: Vec3::new(0.0, 11.0, 0.02 - 10.0 * 2f32.to_radians().sin()),
        ..OrbitCamera::default()
    };
    views.push(ViewChoice::Camera(low.camera()));
    let simulated = spinlab::snapshot::simulate_serves(&serves(&["kick"])).unwrap();
    for surface in ["hard", "clay", "grass"] {
        let mut on_surface = simulated.clone();
        on_surface[0].surface_name = surface.to_string();
        on_surface[0].court = surface.parse().unwrap();
        for view in &views {
            let options = SnapshotOptions {
                view: *view,
                ..broadcast([640, 360])
            };
            let picture = snapshotter.render(&on_surface, &options).unwrap();
            {
                let black = picture
                    .rgba
                    .chunks_exact(4)
                    .filter(|p| p[0] < 3 && p[1] < 3 && p[2] < 3)
                    .count();
                assert_eq!(black, 0, "{surface} {view:?}: {black} uncovered pixels");
            }
        }
    }
}

#[test]
fn mid_replay_the_path_to_come_is_drawn_faint_and_the_flown_part_bright() {
    // Issue 19: a replay shows the whole path from its first frame, the flown part in the
    // serve's full colour (flat: #E69F00), the rest thinner and dimmed toward grey.
    let mut snapshotter = snapshotter();
    let options = SnapshotOptions {
        size_px: [1280, 720],
        view: ViewChoice::Named(ViewName::Side),
        time_s: Some(0.2),
        legend: false,
        ..Default::default()
    };
    let (picture, simulated) = picture(&mut snapshotter, &serves(&["flat"]), &options);
    let trajectory = &simulated[0].trajectory;
    let at = |t: f64| trajectory.state_at(t).unwrap().position_m.as_vec3();
    let bright = |c: [u8; 3]| c[0] > 200 && c[0] as i32 > c[2] as i32 + 120;
    // Dimmed: warmer than anything behind it (court blue, surround green, dark stands),
    // never as bright as the flown part.
    let faint = |c: [u8; 3]| c[0] as i32 > c[2] as i32 + 30 && c[0] < 200 && c[0] > 90;
    assert!(any_near(&picture, at(0.1), 2, bright), "flown part");
    assert!(
        any_near(&picture, at(0.3), 2, faint),
        "the path to come, before the bounce"
    );
    assert!(
        !any_near(&picture, at(0.3), 2, bright),
        "the path to come drawn bright"
    );
    assert!(
        any_near(&picture, at(0.7), 2, faint),
        "the path to come, after the bounce"
    );
}

#[test]
fn the_trail_runs_unbroken_into_the_bounce() {
    // Issue 19: the ribbon used to stop where the ball's centre came within its half width
    // and the ball's radius of the court (6.35 cm), the last few centimetres of height before
    // and after each bounce (the issue measured a 25 px gap in the window). It now narrows
    // and runs on into the mark.
    let mut snapshotter = snapshotter();
    let flat = serves(&["flat"]);
    let simulated = spinlab::snapshot::simulate_serves(&flat).unwrap();
    let trajectory = &simulated[0].trajectory;
    let bounce = trajectory.first_bounce().unwrap();
    let bounce_t = bounce.t_s;
    // From the side, 3 m away, where the old gap spans dozens of pixels.
    let at = bounce.position_m.as_vec3();
    let camera = Camera {
        eye_m: at + Vec3::new(3.0, -0.5, 0.5),
        target_m: at,
        up: Vec3::Z,
        fov_y_rad: 30f32.to_radians(),
        near_m: 0.05,
        far_m: 200.0,
    };
    let options = SnapshotOptions {
        size_px: [1280, 720],
        view: ViewChoice::Camera(camera),
        legend: false,
        ..Default::default()
    };
    let picture = snapshotter.render(&simulated, &options).unwrap();
    let orange = |c: [u8; 3]| c[0] > 180 && c[0] as i32 > c[2] as i32 + 100;
    let mark = trajectory.call.footprint.unwrap();
    for before_s in [0.002, 0.003] {
        let p = trajectory.state_at(bounce_t - before_s).unwrap().position_m;
        assert!(
            p.z < 0.0635,
            "{before_s} s before: z {} (inside the old gap)",
            p.z
        );
        // Clear of the mark (the same colour), so only the trail can be orange here.
        let off_mark = (p.truncate() - mark.centre_m).length() - mark.half_length_m;
        assert!(
            off_mark > 0.02,
            "{before_s} s before: {off_mark} m off the mark"
        );
        assert!(
            any_near(&picture, p.as_vec3(), 1, orange),
            "no trail {before_s} s before the bounce"
        );
    }
}

#[test]
fn the_side_view_stands_a_height_scale_by_the_net_crossing() {
    // Issue 19: from the side, a scale in metres stands 1.5 m before the net, as far from the
    // camera as the serve crosses, so the clearance reads in metres.
    let mut snapshotter = snapshotter();
    let options = SnapshotOptions {
        size_px: [1280, 720],
        view: ViewChoice::Named(ViewName::Side),
        legend: false,
        ..Default::default()
    };
    let (side, simulated) = picture(&mut snapshotter, &serves(&["flat"]), &options);
    let net = simulated[0].trajectory.serve_net().unwrap();
    let y = (court::NET_Y_M - spinlab::side_scale::SCALE_BEFORE_NET_M as f64) as f32;
    let yellow = |c: [u8; 3]| c[0] > 190 && c[1] > 180 && c[2] < 140;
    for z in [0.5, 1.5, 2.5] {
        let on_scale = Vec3::new(net.x_m as f32, y, z);
        assert!(any_near(&side, on_scale, 1, yellow), "no scale at {z} m");
    }
    // Not in other views.
    let (broadcast_picture, _) = picture(
        &mut snapshotter,
        &serves(&["flat"]),
        &broadcast([1280, 720]),
    );
    let on_scale = Vec3::new(net.x_m as f32, y, 1.5);
    assert!(!any_near(&broadcast_picture, on_scale, 1, yellow));
}

#[test]
fn at_full_court_zoom_the_bounce_mark_is_drawn_at_least_eight_pixels_across() {
    // Issue 19: the flat serve's true-size footprint (about 7 × 5 cm) is 3–4 px from the
    // broadcast camera at 1280×720, narrower than a gap in the trail; it is now widened to at
    // least 8 px on screen (the close-up keeps its true size).
    let mut snapshotter = snapshotter();
    let (picture, simulated) = picture(
        &mut snapshotter,
        &serves(&["flat"]),
        &broadcast([1280, 720]),
    );
    let bounce = simulated[0].trajectory.first_bounce().unwrap().position_m;
    let c = picture
        .pixel_of(bounce.as_vec3() * Vec3::new(1.0, 1.0, 0.0))
        .unwrap();
    let orange = |x: i32| {
        picture
            .rgb_at(x as u32, c.y as u32)
            .is_some_and(|p| p[0] > 150 && p[0] as i32 > p[2] as i32 + 60)
    };
    // The path runs up the picture here: across it, the mark's run of its colour.
    let (x0, mut left, mut right) = (c.x as i32, c.x as i32, c.x as i32);
    assert!(orange(x0), "no mark at the bounce");
    while orange(left - 1) {
        left -= 1;
    }
    while orange(right + 1) {
        right += 1;
    }
    assert!(
        right - left + 1 >= 8,
        "the mark is {} px across",
        right - left + 1
    );
}

#[test]
fn in_the_top_view_the_venue_floor_runs_under_the_whole_path() {
    // The kick serve's path runs on past the far run-off (6.40 m behind the baseline); beside
    // every point of it the picture shows the court or the venue's floor (the surround's
    // green, or the floor beyond it a shade darker), not the grounds beyond the venue.
    let mut snapshotter = snapshotter();
    let options = SnapshotOptions {
        view: ViewChoice::Named(ViewName::Top),
        ..broadcast([640, 360])
    };
    let (picture, simulated) = picture(&mut snapshotter, &serves(&["kick"]), &options);
    let far_runoff_y = court::FAR_BASELINE_Y_M as f32 + 6.40;
    let samples = &simulated[0].trajectory.samples;
    assert!(
        samples
            .iter()
            .any(|s| s.position_m.y as f32 > far_runoff_y + 1.0),
        "the path should end beyond the run-off"
    );
    // The surround 2 m outside the left doubles sideline, level with the net.
    let surround = around(&picture, Vec3::new(-7.5, court::NET_Y_M as f32, 0.0), 0)[0].2;
    for s in samples.iter().step_by(5) {
        let ground = Vec3::new(s.position_m.x as f32, s.position_m.y as f32, 0.0);
        let Some(p) = picture.pixel_of(ground) else {
            continue;
        };
        // 8 px either side of the path, across the picture (the court's y runs left to right).
        for dy in [-8.0f32, 8.0] {
            let (x, y) = (p.x.floor() as i64, (p.y + dy).floor() as i64);
            if x < 0 || y < 0 || x >= 640 || y >= 360 {
                continue;
            }
            let c = picture.rgb_at(x as u32, y as u32).unwrap();
            assert!(
                is_court_blue(c) || c[1] as f32 >= 0.8 * surround[1] as f32,
                "beside the path at {ground}: {c:?} (surround {surround:?})"
            );
        }
    }
}
