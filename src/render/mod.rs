//! The 3D picture of a serve, drawn with wgpu: court, net, trails, balls, shadows and
//! bounce marks, into any `wgpu::TextureView`, so the future window and the headless
//! snapshot share one path.
//!
//! This module reads [`crate::physics`] trajectories and a [`camera::Camera`]; it must not
//! depend on egui, winit, the UI, the CLI or the snapshot code. Anything that wants a UI in
//! the picture composes its own pass on top of [`renderer::Renderer::encode`]'s result.
//!
//! Colour: every colour is written here in sRGB (as designers quote it), converted to linear
//! once on the CPU ([`palette`]), lit in linear space in the shaders and encoded back to
//! sRGB by the `Rgba8UnormSrgb` target.

pub mod ball;
pub mod call_view;
pub mod camera;
pub mod court;
pub mod court_cache;
pub mod device;
pub mod error;
pub mod figure;
pub mod gpu_types;
pub mod interactive;
pub mod layout;
pub mod marks;
pub mod mesh;
pub mod net;
pub mod palette;
mod pipelines;
pub use pipelines::SHADERS;
pub mod readback;
pub mod renderer;
pub mod scene;
pub mod trail;

pub use call_view::CallFocus;
pub use camera::{Camera, OrbitCamera, ViewName};

/// The largest picture (px), from the window or the command line: its pixel count is the cap
/// for any shape (memory and time grow with it: 9000×9000 took 33 s and 3.6 GB here), and the
/// window's screenshot sizes go up to it side by side.
pub const MAX_PICTURE_PX: [u32; 2] = [3840, 2160];
pub use device::Gpu;
pub use error::RenderError;
pub use layout::{pane_rects_px, Layout, MAX_SPLIT_PANES};
pub use renderer::{Pane, PreparedScene, Renderer};
pub use scene::{CloudDot, Players, Scene, SceneServe, SurfaceLook, TrackedMarks};

/// The colour format every SpinLab picture is drawn in: 8-bit sRGB, so lighting is computed
/// in linear space and the stored bytes are what a PNG viewer expects.
pub const TARGET_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8UnormSrgb;

/// The depth format of the 3D pass (never resolved: OpenGL cannot resolve multisampled depth).
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;
