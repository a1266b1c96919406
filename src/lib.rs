//! SpinLab: a tennis-serve physics visualizer.
//!
//! - [`physics`]: the ball model (flight, bounce, court, events, line call); depends on
//!   nothing else of the program.
//! - [`serve_file`]: serves and models as TOML files and flags, and the shipped presets.
//! - [`serve_set`]: several serves to compare, each with its own model, colour and
//!   visibility, as TOML files.
//! - [`export`]: CSV and JSON of trajectories and the comparison table.
//! - [`atomic_file`]: every file written for the user goes through a temporary and a rename.
//! - [`bounded_read`]: every file read for the user: regular files only, of a stated size.
//! - [`analysis`]: solving for launch angles and the service window (sweeps on all cores).
//! - [`charts`]: pictures drawn on the CPU without a GPU (the service-window heatmap).
//! - [`tracking`]: tracked serves (Hawk-Eye points) and the CourtVision files they come in.
//! - [`validation`]: the published measurements, as runnable cases.
//! - [`render`]: the wgpu picture of a serve (court, net, trails, balls), into any texture.
//! - [`snapshot`]: headless pictures: scene from serves, offscreen render, egui overlay, PNG.
//! - [`bench`](mod@bench): throughput measurements behind `spinlab bench`.
//! - [`sim`]: the simulation thread of the window (latest-wins requests, `Arc` results).
//! - [`ui`]: the window's egui panels (no wgpu, no winit; tested headless).
//! - [`settings`]: the window's state file in the platform config directory.
//! - [`app`]: the desktop window (winit + egui-winit + egui-wgpu + sim + render).
pub mod analysis;
pub mod app;
pub mod atomic_file;
pub mod bench;
pub mod bounded_read;
pub mod call_headline;
pub mod charts;
pub mod compose;
pub mod export;
pub mod import;
pub mod interrupt;
pub mod lengths;
pub mod players;
pub use spinlab_physics as physics;
pub mod render;
pub mod serve_file;
pub mod serve_set;
pub mod settings;
pub mod side_scale;
pub mod sim;
pub mod snapshot;
pub mod tracking;
pub mod ui;
pub mod user_folder;
pub mod validation;
