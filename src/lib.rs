//! SpinLab: a tennis-serve physics visualizer.
//!
//! - [`physics`]: the ball model (flight, bounce, court, events, line call); depends on
//!   nothing else of the program.
//! - [`serve_file`]: serves and models as TOML files and flags, and the shipped presets.
//! - [`analysis`]: solving for launch angles (and later the service window).
//! - [`validation`]: the published measurements, as runnable cases.
//! - [`render`]: the wgpu picture of a serve (court, net, trails, balls), into any texture.
//! - [`snapshot`]: headless pictures: scene from serves, offscreen render, egui overlay, PNG.
//! - [`bench`](mod@bench): throughput measurements behind `spinlab bench`.
pub mod analysis;
pub mod bench;
pub mod physics;
pub mod render;
pub mod serve_file;
pub mod snapshot;
pub mod validation;
