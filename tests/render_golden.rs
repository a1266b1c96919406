//! Golden images of fixed scenes, compared with a tolerance.
//!
//! Regenerate after an intended change with
//! `UPDATE_GOLDEN=1 cargo test --release --test render_golden`, look at the new files in
//! tests/golden/ and commit them.
//!
//! Tolerance: a pixel "differs" when any channel differs by more than 16 of 255; at most
//! 0.1 % of the pixels may differ and the mean absolute difference over all channels must
//! stay under 0.25. What bounded it, from below: the goldens were drawn by llvmpipe through
//! Vulkan (lavapipe); drawn through OpenGL (`WGPU_BACKEND=gl`) the same scenes had at most
//! 0.002 % differing pixels and a mean |Δ| of 0.007, so the margin (50× and 35×) covers
//! other Mesa versions' edge rasterization and MSAA resolve. From above: two extra trails on
//! the kick picture (the overlay scene) must fail it, which
//! `the_tolerance_catches_two_extra_trails` checks (they differ in 1.6 % of the pixels with a
//! mean |Δ| of 0.79: sixteen times the pixel limit, three times the mean limit); and a slight
//! recolouring of the stands (under 16 levels, so no pixel "differs") raised the mean to 0.57
//! and failed it too.

mod common;

use std::path::PathBuf;

use common::*;
use spinlab::render::ViewName;
use spinlab::snapshot::{write_png_atomic, Picture, SnapshotOptions, ViewChoice};

const CHANNEL_TOLERANCE: u8 = 16;
const MAX_DIFFERING_FRACTION: f64 = 0.001;
const MAX_MEAN_ABS_DIFFERENCE: f64 = 0.25;

fn golden_path(name: &str) -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests/golden")
        .join(format!("{name}.png"))
}

/// Share of pixels beyond the channel tolerance, and the mean absolute channel difference.
fn difference(golden: &[u8], rgba: &[u8]) -> (f64, f64) {
    let mut differing = 0usize;
    let mut total = 0u64;
    for (a, b) in golden.chunks(4).zip(rgba.chunks(4)) {
        let d: Vec<u8> = a[..3]
            .iter()
            .zip(&b[..3])
            .map(|(x, y)| x.abs_diff(*y))
            .collect();
        total += d.iter().map(|&v| v as u64).sum::<u64>();
        if d.iter().any(|&v| v > CHANNEL_TOLERANCE) {
            differing += 1;
        }
    }
    let pixels = (golden.len() / 4) as f64;
    (differing as f64 / pixels, total as f64 / (pixels * 3.0))
}

fn within_tolerance((fraction, mean): (f64, f64)) -> bool {
    fraction <= MAX_DIFFERING_FRACTION && mean <= MAX_MEAN_ABS_DIFFERENCE
}

fn read_golden(name: &str) -> image::RgbaImage {
    let path = golden_path(name);
    image::open(&path)
        .unwrap_or_else(|e| panic!("{}: {e} (UPDATE_GOLDEN=1 writes it)", path.display()))
        .to_rgba8()
}

fn compare_with_golden(name: &str, picture: &Picture) {
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        write_png_atomic(&golden_path(name), picture).unwrap();
        return;
    }
    let golden = read_golden(name);
    assert_eq!(
        [golden.width(), golden.height()],
        picture.size_px,
        "{name}: size"
    );
    let (fraction, mean) = difference(golden.as_raw(), &picture.rgba);
    eprintln!(
        "{name}: {:.3} % of pixels differ, mean |Δ| {mean:.3}",
        fraction * 100.0
    );
    if !within_tolerance((fraction, mean)) {
        let actual = std::env::temp_dir().join(format!("spinlab-{name}-actual.png"));
        let _ = write_png_atomic(&actual, picture);
        panic!(
            "{name}: {:.2} % of pixels differ (max {:.2} %), mean |Δ| {mean:.2} (max {MAX_MEAN_ABS_DIFFERENCE}); this run's picture: {}",
            fraction * 100.0,
            MAX_DIFFERING_FRACTION * 100.0,
            actual.display()
        );
    }
}

fn options(size_px: [u32; 2], ui: bool) -> SnapshotOptions {
    SnapshotOptions {
        size_px,
        view: ViewChoice::Named(ViewName::Broadcast),
        time_s: None,
        ui,
        ..Default::default()
    }
}

#[test]
fn golden_broadcast_kick() {
    let mut snapshotter = snapshotter();
    let (picture, _) = picture(
        &mut snapshotter,
        &serves(&["kick"]),
        &options([320, 180], false),
    );
    compare_with_golden("broadcast_kick_320x180", &picture);
}

#[test]
fn golden_three_serve_overlay() {
    let mut snapshotter = snapshotter();
    let (picture, _) = picture(
        &mut snapshotter,
        &serves(&["kick", "flat", "slice"]),
        &options([320, 180], false),
    );
    compare_with_golden("overlay_kick_flat_slice_320x180", &picture);
}

#[test]
fn golden_side_view_mid_flight() {
    let mut snapshotter = snapshotter();
    let mut opts = options([320, 180], false);
    opts.view = ViewChoice::Named(ViewName::Side);
    opts.time_s = Some(0.3);
    let (picture, _) = picture(&mut snapshotter, &serves(&["topspin"]), &opts);
    compare_with_golden("side_topspin_t0.3_320x180", &picture);
}

#[test]
fn golden_with_ui_panel() {
    let mut snapshotter = snapshotter();
    let (picture, _) = picture(
        &mut snapshotter,
        &serves(&["kick", "flat"]),
        &options([640, 360], true),
    );
    compare_with_golden("ui_kick_flat_640x360", &picture);
}

#[test]
fn the_tolerance_catches_two_extra_trails() {
    // The three-serve picture against the kick-only golden: the flat and slice trails alone
    // must be beyond the tolerance, or the goldens could not catch a missing trail.
    let mut snapshotter = snapshotter();
    let (picture, _) = picture(
        &mut snapshotter,
        &serves(&["kick", "flat", "slice"]),
        &options([320, 180], false),
    );
    let golden = read_golden("broadcast_kick_320x180");
    let (fraction, mean) = difference(golden.as_raw(), &picture.rgba);
    assert!(
        !within_tolerance((fraction, mean)),
        "two extra trails differ in only {:.3} % of pixels, mean {mean:.3}",
        fraction * 100.0
    );
    eprintln!(
        "two extra trails: {:.3} % of pixels, mean |Δ| {mean:.3}",
        fraction * 100.0
    );
}

/// The shipped example set (kick on clay, kick on grass, kick under the seed model, a flat
/// serve), its visible serves in their own colours.
fn example_set() -> Vec<spinlab::snapshot::SimulatedServe> {
    let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("assets/sets/kick-clay-grass-seed.toml");
    let set = spinlab::serve_set::load(&path).expect("the example set loads");
    spinlab::snapshot::simulate_coloured(&set.visible_resolved().unwrap()).unwrap()
}

#[test]
fn golden_split_panes_of_a_serve_set() {
    // Four panes, each on its own court (clay, grass, hard, hard) with its legend.
    let mut snapshotter = snapshotter();
    let mut opts = options([640, 360], false);
    opts.layout = spinlab::snapshot::Layout::Split;
    opts.legend = true;
    let picture = snapshotter.render(&example_set(), &opts).unwrap();
    assert_eq!(picture.panes.len(), 4);
    compare_with_golden("split_example_set_640x360", &picture);
}

#[test]
fn golden_overlay_of_a_serve_set_with_legend() {
    let mut snapshotter = snapshotter();
    let mut opts = options([640, 360], false);
    opts.legend = true;
    let picture = snapshotter.render(&example_set(), &opts).unwrap();
    assert_eq!(picture.panes.len(), 1);
    compare_with_golden("overlay_example_set_legend_640x360", &picture);
}
