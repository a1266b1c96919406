// Shared prelude of every pipeline: the per-frame uniform at group 0, binding 0
// (`FrameUniform` in src/render/gpu_types.rs). src/render/pipelines.rs puts this file in
// front of each pipeline's WGSL, so the struct and its helpers are written once.

struct Frame {
    clip_from_world: mat4x4<f32>,
    world_from_clip: mat4x4<f32>,
    camera_position_m: vec4<f32>,
    sun_direction: vec4<f32>,
    viewport_px: vec4<f32>,
};

@group(0) @binding(0) var<uniform> frame: Frame;

// Clip-space position to pixels from the viewport centre (for on-screen minimum widths).
fn to_pixels(clip: vec4<f32>) -> vec2<f32> {
    return clip.xy / clip.w * 0.5 * frame.viewport_px.xy;
}
