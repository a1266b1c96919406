//! The court layer, drawn once and reused: the multisampled colour and depth of everything
//! that does not move while the camera stands still (ground, lines, posts, tape, stands, sky).
//!
//! On a CPU rasterizer a 4× MSAA frame at 1280×720 spends most of its time on the court's
//! samples, yet a replay with a still camera redraws the same court every frame. When a pass
//! has the same court as the pass before it, the renderer draws that court into this layer;
//! from then on each pass copies the layer into its own targets (a plain texture copy) and
//! draws only the serves (trails, balls, marks, the see-through net) on top. The result is
//! the same picture, bit for bit, as drawing everything in one pass: the same pipelines draw
//! the same triangles, each pane's court before its serves as in one pass (all panes' courts
//! come first, which changes nothing, as panes do not overlap), split over two passes
//! (`tests/render_cache.rs`).
//!
//! The layer is keyed by what the court's pixels depend on ([`CourtKey`]): the target's
//! size and, for each pane, its rectangle, its frame uniform (camera, sun, viewport) and its
//! court (surface, stands and the figures for scale). Anything else may change between
//! passes.

use super::device::{create_texture_2d, Texture2d};
use super::gpu_types::FrameUniform;
use super::scene::SurfaceLook;
use super::{DEPTH_FORMAT, TARGET_FORMAT};

/// What one pane's court looks like, besides the camera: its surface, where its stands
/// stand (their near and far y as bits, m) and where the figures for scale stand (they do
/// not move during a replay, so they are drawn with the court).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct CourtLook {
    /// The court's colours.
    pub surface: SurfaceLook,
    /// The stands' near and far y ([`f32::to_bits`]).
    pub stands_y_bits: [u32; 2],
    /// The server's contact point and the receiver's feet ([`f32::to_bits`]), if drawn.
    pub players_bits: Option<[u32; 5]>,
}

/// What a pass's court pixels depend on.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CourtKey {
    size_px: [u32; 2],
    panes: Vec<PaneCourt>,
}

#[derive(Clone, Debug, PartialEq, Eq)]
struct PaneCourt {
    viewport_px: [u32; 4],
    /// The pane's [`FrameUniform`] as bytes (every field of it reaches the court's shaders).
    frame: [u8; std::mem::size_of::<FrameUniform>()],
    court: CourtLook,
}

impl CourtKey {
    /// The key of a pass over a target of `size_px` drawing `panes` (rectangle, frame
    /// uniform, court).
    pub fn new(size_px: [u32; 2], panes: &[([u32; 4], FrameUniform, CourtLook)]) -> Self {
        Self {
            size_px,
            panes: panes
                .iter()
                .map(|(viewport_px, frame, court)| PaneCourt {
                    viewport_px: *viewport_px,
                    frame: bytemuck::cast(*frame),
                    court: *court,
                })
                .collect(),
        }
    }
}

/// How a pass draws its court.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CourtPlan {
    /// Court and serves in one pass: the court is new (the camera moves, or the first pass).
    Direct,
    /// The court is the same as the pass before: draw it into the layer, then reuse it.
    Build,
    /// Copy the layer and draw only the serves.
    Reuse,
}

/// The layer's two multisampled textures (copy sources).
pub struct CourtLayer {
    /// Colour ([`TARGET_FORMAT`]).
    pub colour: wgpu::Texture,
    /// Depth ([`DEPTH_FORMAT`]).
    pub depth: wgpu::Texture,
    /// Views of the two, for the pass that draws the court into them.
    pub colour_view: wgpu::TextureView,
    /// See `colour_view`.
    pub depth_view: wgpu::TextureView,
    size_px: [u32; 2],
}

/// The cache: the layer (made when first needed), the key of the court in it, and the key of
/// the pass before.
#[derive(Default)]
pub struct CourtCache {
    layer: Option<CourtLayer>,
    in_layer: Option<CourtKey>,
    previous: Option<CourtKey>,
}

impl CourtCache {
    /// Decides how the pass with `key` draws its court, and remembers the key.
    pub fn plan(&mut self, key: CourtKey) -> CourtPlan {
        let plan = if self.in_layer.as_ref() == Some(&key) {
            CourtPlan::Reuse
        } else if self.previous.as_ref() == Some(&key) {
            self.in_layer = Some(key.clone());
            CourtPlan::Build
        } else {
            CourtPlan::Direct
        };
        self.previous = Some(key);
        plan
    }

    /// Makes the layer for a target of `size_px` with `sample_count` samples (or remakes it
    /// at a new size): 8 bytes a sample, about 29 MB at 1280×720 with 4× MSAA.
    pub fn make_layer(&mut self, device: &wgpu::Device, size_px: [u32; 2], sample_count: u32) {
        if self.layer.as_ref().is_some_and(|l| l.size_px != size_px) {
            self.layer = None;
        }
        self.layer.get_or_insert_with(|| {
            let texture = |label, format| {
                let t = Texture2d {
                    label,
                    format,
                    usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
                    sample_count,
                    view_formats: &[],
                };
                create_texture_2d(device, size_px, t)
            };
            let colour = texture("court layer colour", TARGET_FORMAT);
            let depth = texture("court layer depth", DEPTH_FORMAT);
            CourtLayer {
                colour_view: colour.create_view(&Default::default()),
                depth_view: depth.create_view(&Default::default()),
                colour,
                depth,
                size_px,
            }
        });
    }

    /// Forgets what the layer holds and the key before (the commands that would draw it did
    /// not run): the next passes start afresh.
    pub fn forget(&mut self) {
        self.in_layer = None;
        self.previous = None;
    }

    /// The layer, once made.
    pub fn layer(&self) -> Option<&CourtLayer> {
        self.layer.as_ref()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn key(eye_x: f32) -> CourtKey {
        let frame = FrameUniform {
            camera_position_m: [eye_x, -20.0, 6.0, 1.0],
            ..bytemuck::Zeroable::zeroed()
        };
        let court = CourtLook {
            surface: SurfaceLook::Hard,
            stands_y_bits: [(-6.4f32).to_bits(), 30.17f32.to_bits()],
            players_bits: None,
        };
        CourtKey::new([1280, 720], &[([0, 0, 1280, 720], frame, court)])
    }

    #[test]
    fn the_court_is_drawn_into_the_layer_on_its_second_pass_and_reused_after() {
        let mut cache = CourtCache::default();
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Direct);
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Build);
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Reuse);
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Reuse);
    }

    #[test]
    fn a_moving_camera_draws_every_court_directly_and_the_layer_survives_it() {
        let mut cache = CourtCache::default();
        cache.plan(key(0.0));
        cache.plan(key(0.0));
        // Orbiting: every pass has a new camera.
        for step in 1..5 {
            assert_eq!(cache.plan(key(step as f32 * 0.1)), CourtPlan::Direct);
        }
        // Back at the start (a named view again): the layer still holds that court.
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Reuse);
        // Resting somewhere new: one direct pass, then the layer is redrawn.
        assert_eq!(cache.plan(key(1.0)), CourtPlan::Direct);
        assert_eq!(cache.plan(key(1.0)), CourtPlan::Build);
        assert_eq!(cache.plan(key(1.0)), CourtPlan::Reuse);
    }

    #[test]
    fn a_new_target_size_is_a_new_court_even_with_the_same_panes() {
        let mut cache = CourtCache::default();
        cache.plan(key(0.0));
        cache.plan(key(0.0));
        let mut larger = key(0.0);
        larger.size_px = [1920, 1080];
        assert_eq!(cache.plan(larger), CourtPlan::Direct);
    }

    #[test]
    fn a_forgotten_layer_is_drawn_again() {
        let mut cache = CourtCache::default();
        cache.plan(key(0.0));
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Build);
        // The commands that drew it failed.
        cache.forget();
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Direct);
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Build);
        assert_eq!(cache.plan(key(0.0)), CourtPlan::Reuse);
    }

    #[test]
    fn a_new_surface_or_stands_is_a_new_court() {
        let mut cache = CourtCache::default();
        cache.plan(key(0.0));
        cache.plan(key(0.0));
        let mut clay = key(0.0);
        clay.panes[0].court.surface = SurfaceLook::Clay;
        assert_eq!(cache.plan(clay), CourtPlan::Direct);
        let mut stands = key(0.0);
        stands.panes[0].court.stands_y_bits[1] = 31.0f32.to_bits();
        assert_eq!(cache.plan(stands), CourtPlan::Direct);
    }
}
