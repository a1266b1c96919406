//! The ball is turned by its simulated spin: close-ups of topspin, slice and kick serves at
//! the same instant show the seam in different places, and the seam is there at all.

mod common;

use common::*;
use glam::Vec3;
use spinlab::render::Camera;
use spinlab::snapshot::{simulate_serves, Picture, SnapshotOptions, ViewChoice};

const T_S: f64 = 0.35;
const SIZE: [u32; 2] = [160, 160];

/// A close-up of the ball of `preset` at `T_S`, seen from its right (+x) side.
fn close_up(preset: &str) -> Picture {
    let mut snapshotter = snapshotter();
    let simulated = simulate_serves(&serves(&[preset])).unwrap();
    let centre = simulated[0]
        .trajectory
        .state_at(T_S)
        .unwrap()
        .position_m
        .as_vec3();
    let camera = Camera {
        eye_m: centre + Vec3::new(0.7, 0.0, 0.0),
        target_m: centre,
        up: Vec3::Z,
        fov_y_rad: 20f32.to_radians(),
        near_m: 0.05,
        far_m: 200.0,
    };
    let options = SnapshotOptions {
        size_px: SIZE,
        view: ViewChoice::Camera(camera),
        time_s: Some(T_S),
        ui: false,
        ..Default::default()
    };
    let picture = snapshotter.render(&simulated, &options).unwrap();
    if let Some(dir) = std::env::var_os("SPINLAB_KEEP_PICTURES") {
        let path = std::path::Path::new(&dir).join(format!("spin_{preset}.png"));
        spinlab::snapshot::write_png_atomic(&path, &picture).unwrap();
    }
    picture
}

/// The pixels inside the ball's disc: the drawn radius (0.1 m at 0.7 m with a 20° field of
/// view) is 0.1/(0.7·tan 10°) = 0.81 of the half-height, 65 px; keep 60 px, clear of the rim.
fn disc(picture: &Picture) -> Vec<[u8; 3]> {
    let mut out = Vec::new();
    for y in 0..SIZE[1] {
        for x in 0..SIZE[0] {
            let (dx, dy) = (x as f32 + 0.5 - 80.0, y as f32 + 0.5 - 80.0);
            if dx * dx + dy * dy < 60.0 * 60.0 {
                out.push(picture.rgb_at(x, y).unwrap());
            }
        }
    }
    out
}

fn fraction_differing(a: &[[u8; 3]], b: &[[u8; 3]]) -> f64 {
    let n = a
        .iter()
        .zip(b)
        .filter(|(p, q)| p.iter().zip(q.iter()).any(|(x, y)| x.abs_diff(*y) > 40))
        .count();
    n as f64 / a.len() as f64
}

#[test]
fn topspin_slice_and_kick_show_the_seam_in_different_places() {
    let topspin = disc(&close_up("topspin"));
    let slice = disc(&close_up("slice"));
    let kick = disc(&close_up("kick"));
    // The seam is drawn: felt (#CCFF00) has almost no blue, the white seam has plenty.
    for (name, pixels) in [("topspin", &topspin), ("slice", &slice), ("kick", &kick)] {
        let seam = pixels.iter().filter(|c| c[2] > 120).count() as f64 / pixels.len() as f64;
        let felt =
            pixels.iter().filter(|c| c[1] > 120 && c[2] < 60).count() as f64 / pixels.len() as f64;
        assert!(
            seam > 0.03 && felt > 0.5,
            "{name}: seam {seam:.3}, felt {felt:.3}"
        );
    }
    // The seam is about a tenth of the disc; where it lies depends on the spin. Different
    // spins must move at least 3 % of the disc's pixels.
    for (name, a, b) in [
        ("topspin/slice", &topspin, &slice),
        ("topspin/kick", &topspin, &kick),
        ("slice/kick", &slice, &kick),
    ] {
        let d = fraction_differing(a, b);
        assert!(d > 0.03, "{name}: only {:.3} of the ball differs", d);
    }
}
