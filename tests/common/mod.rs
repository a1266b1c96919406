//! Helpers shared by the rendering tests: serves by preset, pictures, pixel probes.
#![allow(dead_code)]

use glam::Vec3;
use spinlab::serve_file::{presets, resolve, NamedServe, ServeLayer};
use spinlab::snapshot::{simulate_serves, Picture, SimulatedServe, SnapshotOptions, Snapshotter};

/// The shipped presets, resolved.
pub fn serves(names: &[&str]) -> Vec<NamedServe> {
    names
        .iter()
        .map(|n| presets::serve(n).expect("shipped preset"))
        .collect()
}

/// A preset with flags layered on top, as the CLI does.
pub fn serve_with(name: &str, flags: ServeLayer) -> NamedServe {
    let base = presets::layer(name).expect("shipped preset");
    resolve(&[base, flags]).expect("valid serve")
}

/// Simulates and draws.
pub fn picture(
    snapshotter: &mut Snapshotter,
    serves: &[NamedServe],
    options: &SnapshotOptions,
) -> (Picture, Vec<SimulatedServe>) {
    let simulated = simulate_serves(serves).expect("serves simulate");
    let picture = snapshotter
        .render(&simulated, options)
        .expect("picture renders");
    (picture, simulated)
}

/// A device for a test; the tests need a CPU adapter (lavapipe or llvmpipe-GL).
pub fn snapshotter() -> Snapshotter {
    Snapshotter::new().expect(
        "a wgpu adapter (install mesa-vulkan-drivers libvulkan1, or the EGL/GL Mesa packages)",
    )
}

/// The pixels within `radius` of where `world_m` projects, as (x, y, rgb).
pub fn around(picture: &Picture, world_m: Vec3, radius: i32) -> Vec<(u32, u32, [u8; 3])> {
    let p = picture
        .pixel_of(world_m)
        .expect("point in front of the camera");
    let (cx, cy) = (p.x.floor() as i32, p.y.floor() as i32);
    let mut out = Vec::new();
    for dy in -radius..=radius {
        for dx in -radius..=radius {
            let (x, y) = (cx + dx, cy + dy);
            if x >= 0 && y >= 0 {
                if let Some(rgb) = picture.rgb_at(x as u32, y as u32) {
                    out.push((x as u32, y as u32, rgb));
                }
            }
        }
    }
    out
}

/// Whether some pixel near `world_m` satisfies `test`.
pub fn any_near(
    picture: &Picture,
    world_m: Vec3,
    radius: i32,
    test: impl Fn([u8; 3]) -> bool,
) -> bool {
    around(picture, world_m, radius)
        .into_iter()
        .any(|(_, _, rgb)| test(rgb))
}

/// Line white (#F4F4F0) after lighting and MSAA: every channel at least 190.
pub fn is_white(rgb: [u8; 3]) -> bool {
    rgb.iter().all(|&c| c >= 190)
}

/// Hard-court blue (#3A5F8A): clearly more blue than red.
pub fn is_court_blue(rgb: [u8; 3]) -> bool {
    rgb[2] as i32 > rgb[0] as i32 + 40 && rgb[2] >= 100
}
