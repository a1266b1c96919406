//! The structs the shaders read, laid out `#[repr(C)]` and `Pod`, with their sizes pinned by
//! compile-time asserts so a field added on one side only cannot go unnoticed.
//!
//! Every struct here has a twin in `shaders/*.wgsl`; change both together.

use bytemuck::{Pod, Zeroable};

/// Per-frame uniform shared by every pipeline (`Frame` in the WGSL files).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct FrameUniform {
    /// World (m) to clip space.
    pub clip_from_world: [[f32; 4]; 4],
    /// Clip space back to world, for the sky's view rays.
    pub world_from_clip: [[f32; 4]; 4],
    /// Camera position in the world (m); w unused.
    pub camera_position_m: [f32; 4],
    /// Unit vector toward the sun (world); w unused.
    pub sun_direction: [f32; 4],
    /// Viewport width and height (px), minimum drawn width of strips and of trails (px).
    pub viewport_px: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<FrameUniform>() == 176);

/// A vertex of lit, opaque geometry (court, posts, sticks).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct LitVertex {
    /// Position (m, world).
    pub position_m: [f32; 3],
    /// Unit normal (world).
    pub normal: [f32; 3],
    /// Linear RGBA.
    pub colour: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<LitVertex>() == 40);

/// A vertex of a strip (court line, net tape, centre strap): its strip's centre line, the
/// offset to its edges and which corner it is; `shaders/strip.wgsl` widens the strip to a
/// minimum on screen and computes how much of each pixel it covers (analytic anti-aliasing).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct StripVertex {
    /// The start of the strip's centre line (m, world).
    pub start_m: [f32; 3],
    /// The end of the strip's centre line (m, world).
    pub end_m: [f32; 3],
    /// Offset from the centre line to an edge (m, world): half the width.
    pub side_m: [f32; 3],
    /// x: 0 at the start, 1 at the end; y: −1 or +1 across; z, w: 1 where the start or the
    /// end is free (its edge fades), 0 where it joins the next strip of a chain.
    pub corner: [f32; 4],
    /// Linear RGBA.
    pub colour: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<StripVertex>() == 68);

impl StripVertex {
    /// The four corners of the strip from `start_m` to `end_m`, `half_width_m` across
    /// (`side_m`), in order around its edge; `free_ends` says which ends fade (start, end).
    pub fn quad(
        start_m: glam::Vec3,
        end_m: glam::Vec3,
        side_m: glam::Vec3,
        free_ends: [bool; 2],
        colour: [f32; 4],
    ) -> [StripVertex; 4] {
        let free = free_ends.map(|f| if f { 1.0 } else { 0.0 });
        let v = |along: f32, across: f32| StripVertex {
            start_m: start_m.to_array(),
            end_m: end_m.to_array(),
            side_m: side_m.to_array(),
            corner: [along, across, free[0], free[1]],
            colour,
        };
        [v(0.0, -1.0), v(1.0, -1.0), v(1.0, 1.0), v(0.0, 1.0)]
    }

    /// The point on the centre line at this vertex's end (m).
    pub fn centre_m(&self) -> glam::Vec3 {
        glam::Vec3::from(if self.corner[0] < 0.5 {
            self.start_m
        } else {
            self.end_m
        })
    }

    /// This corner at the strip's true width (before the shader widens it; m).
    pub fn position_m(&self) -> glam::Vec3 {
        self.centre_m() + glam::Vec3::from(self.side_m) * self.corner[1]
    }
}

/// A vertex of a trail: a camera-facing ribbon around the ball's path.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct TrailVertex {
    /// Point on the path (m, world).
    pub centre_m: [f32; 3],
    /// Half the ribbon's width (m).
    pub half_width_m: f32,
    /// Unit tangent of the path (world).
    pub tangent: [f32; 3],
    /// −1 or +1: which edge of the ribbon.
    pub across: f32,
    /// Linear RGBA.
    pub colour: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<TrailVertex>() == 48);

/// A vertex of the unit sphere the balls are drawn from (ball space; normal = position).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct SphereVertex {
    /// Point on the unit sphere.
    pub position: [f32; 3],
}
const _: () = assert!(std::mem::size_of::<SphereVertex>() == 12);

/// One ball: its placement and colours (instance data).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct BallInstance {
    /// Ball space (unit sphere) to world: translation · rotation · drawn radius.
    pub world_from_ball: [[f32; 4]; 4],
    /// Felt colour, linear RGBA.
    pub felt_colour: [f32; 4],
    /// Seam colour, linear RGBA.
    pub seam_colour: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<BallInstance>() == 96);

/// A vertex of alpha-blended geometry (net mesh, shadows, bounce marks).
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct BlendVertex {
    /// Position (m, world).
    pub position_m: [f32; 3],
    /// Which pattern the fragment shader draws: [`PATTERN_FLAT`], [`PATTERN_NET`] or
    /// [`PATTERN_DISC`].
    pub pattern: f32,
    /// Pattern coordinates: metres on the net, −1..1 across a disc.
    pub uv: [f32; 2],
    /// For [`PATTERN_MARK`]: the corner's offset from the mark's centre on the ground (m);
    /// otherwise unused (it keeps `colour` 16-byte aligned).
    pub padding: [f32; 2],
    /// Linear RGBA.
    pub colour: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<BlendVertex>() == 48);

/// Blend pattern: the vertex colour as it is.
pub const PATTERN_FLAT: f32 = 0.0;
/// Blend pattern: a net of cords, `uv` in metres.
pub const PATTERN_NET: f32 = 1.0;
/// Blend pattern: a filled ellipse with a soft rim, `uv` in −1..1.
pub const PATTERN_DISC: f32 = 2.0;
/// Blend pattern: a bounce mark, a [`PATTERN_DISC`] on the ground whose `position_m` is its
/// centre and `padding` the corner's offset; the vertex shader widens it to at least
/// `MIN_MARK_HALF_PX` on screen (`shaders/blend.wgsl`), so a true-size footprint of 3–4 px at
/// a full-court zoom still reads as a mark, while close up it keeps its true size.
pub const PATTERN_MARK: f32 = 3.0;

/// The sky's colours (`Sky` in `shaders/sky.wgsl`), linear RGBA.
#[repr(C)]
#[derive(Clone, Copy, Debug, Pod, Zeroable)]
pub struct SkyUniform {
    /// Straight up.
    pub zenith: [f32; 4],
    /// At the horizon.
    pub horizon: [f32; 4],
    /// Below the horizon (beyond the drawn ground).
    pub ground: [f32; 4],
    /// The drawn ground's square: centre x, centre y, half its side (m), unused. The sky is
    /// drawn only where a view ray can miss it.
    pub ground_square_m: [f32; 4],
}
const _: () = assert!(std::mem::size_of::<SkyUniform>() == 64);
