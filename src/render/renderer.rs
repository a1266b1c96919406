//! The renderer: long-lived pipelines and static meshes (court, lines, net, sphere), plus
//! per-scene draw data ([`PreparedScene`]: trails, balls, marks), encoded into a 3D pass
//! that draws into any `wgpu::TextureView` of [`super::TARGET_FORMAT`].
//!
//! With MSAA the pass draws into a multisampled colour texture resolved into the target,
//! and a multisampled depth texture that is never resolved (OpenGL cannot). A picture whose
//! court is the same as the picture before takes it from the court layer
//! ([`super::court_cache`]): a pass drawing the court into the layer (once), copies of the
//! layer into the multisampled textures, and the pass drawing the serves over them.

use glam::Vec3;
use wgpu::util::DeviceExt;

use super::ball::{ball_instances, sphere_mesh};
use super::camera::Camera;
use super::court::{
    ground_mesh, lines_mesh, side_stand_mesh, stands_mesh, stands_y_m, APRON_CENTRE_M,
    APRON_HALF_EXTENT_M,
};
use super::court_cache::{CourtCache, CourtKey, CourtLook, CourtPlan};
use super::device::{create_texture_2d, Gpu, Texture2d};
use super::gpu_types::{BallInstance, FrameUniform, SkyUniform};
use super::marks::marks_mesh;
use super::mesh::GpuMesh;
use super::net::{mesh_panel, posts_mesh, tape_mesh};
use super::palette::{self, linear_rgba};
use super::pipelines::Pipelines;
use super::scene::{Scene, SurfaceLook};
use super::trail::trails_mesh;
use super::{DEPTH_FORMAT, TARGET_FORMAT};

mod draw;
use draw::pane_setup;

/// The thinnest a strip (court line, net tape, centre strap) is drawn on screen, across its
/// direction (px). Lines are widened to this in their own plane when their true width would
/// cover less, and anti-aliased in `shaders/strip.wgsl`, so they stay continuous at any
/// distance and angle.
pub const MIN_STRIP_WIDTH_PX: f32 = 1.25;

/// The narrowest a trail is drawn on screen (px): wider than a line, so a far trail still
/// reads as a colour.
pub const MIN_TRAIL_WIDTH_PX: f32 = 2.0;

/// The sun: 60° above the horizon, behind the server's left shoulder.
pub fn sun_direction() -> Vec3 {
    let elevation = 60f32.to_radians();
    let azimuth = 200f32.to_radians(); // from +x toward +y: behind-left of the server
    Vec3::new(
        elevation.cos() * azimuth.cos(),
        elevation.cos() * azimuth.sin(),
        elevation.sin(),
    )
}

/// What a scene adds to the static court: its trails, balls and marks, in GPU buffers.
pub struct PreparedScene {
    /// Its court's surface and stands (the court layer's key, and which ground to draw).
    court: CourtLook,
    stands: Option<GpuMesh>,
    /// The stands along the sides, x < 0 and x > 0.
    side_stands: [Option<GpuMesh>; 2],
    /// The figures for scale, when the scene has them (drawn with the court: they stand still).
    players: Option<GpuMesh>,
    trails: Option<GpuMesh>,
    marks: Option<GpuMesh>,
    balls: Option<(wgpu::Buffer, u32)>,
}

struct Targets {
    size_px: [u32; 2],
    msaa_colour: Option<(wgpu::Texture, wgpu::TextureView)>,
    depth: (wgpu::Texture, wgpu::TextureView),
}

/// One picture inside the target: a rectangle, its camera and its scene (split views draw
/// several side by side in one pass).
#[derive(Clone, Copy)]
pub struct Pane<'a> {
    /// x, y, width, height from the target's top left (px); inside the target, not empty.
    pub viewport_px: [u32; 4],
    /// The camera framing the rectangle.
    pub camera: &'a Camera,
    /// What the rectangle shows.
    pub prepared: &'a PreparedScene,
}

/// Draws SpinLab scenes.
pub struct Renderer {
    pipelines: Pipelines,
    sample_count: u32,
    sky_buffer: wgpu::Buffer,
    /// One frame uniform and bind group per pane drawn in a pass (grown on demand): each
    /// pane's camera must be in its own buffer, as writes land only at the submit.
    frame_slots: Vec<(wgpu::Buffer, wgpu::BindGroup)>,
    /// The ground of each surface drawn so far (split panes may show different courts).
    ground: Vec<(SurfaceLook, GpuMesh)>,
    lines: Option<GpuMesh>,
    posts: Option<GpuMesh>,
    tape: Option<GpuMesh>,
    net_panel: Option<GpuMesh>,
    sphere: Option<GpuMesh>,
    targets: Option<Targets>,
    /// See [`caches_court`].
    court_cache: Option<CourtCache>,
    last_plan: CourtPlan,
}

impl Renderer {
    /// Builds the pipelines and static meshes; `sample_count` 4 for MSAA or 1 (see
    /// [`Gpu::msaa_samples`]). Where [`caches_court`] says so, passes reuse a still court
    /// ([`super::court_cache`]).
    pub fn new(gpu: &Gpu, sample_count: u32) -> Self {
        let device = &gpu.device;
        let pipelines = Pipelines::new(device, sample_count);
        let sky = SkyUniform {
            zenith: linear_rgba(palette::SKY_ZENITH_SRGB, 1.0),
            horizon: linear_rgba(palette::SKY_HORIZON_SRGB, 1.0),
            ground: linear_rgba(palette::APRON_SRGB, 1.0),
            ground_square_m: [APRON_CENTRE_M.x, APRON_CENTRE_M.y, APRON_HALF_EXTENT_M, 0.0],
        };
        let sky_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("sky"),
            contents: bytemuck::bytes_of(&sky),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        Self {
            pipelines,
            sample_count,
            sky_buffer,
            frame_slots: Vec::new(),
            ground: Vec::new(),
            lines: GpuMesh::upload(device, "lines", &lines_mesh()),
            posts: GpuMesh::upload(device, "posts", &posts_mesh()),
            tape: GpuMesh::upload(device, "tape", &tape_mesh()),
            net_panel: GpuMesh::upload(device, "net", &mesh_panel()),
            sphere: GpuMesh::upload(device, "sphere", &sphere_mesh(32, 20)),
            targets: None,
            court_cache: caches_court(gpu, sample_count).then(CourtCache::default),
            last_plan: CourtPlan::Direct,
        }
    }

    /// Whether passes may reuse a still court (see [`super::court_cache`]).
    pub fn caches_court(&self) -> bool {
        self.court_cache.is_some()
    }

    /// Whether the last picture encoded reused the court of the pictures before it (copied
    /// it from the court layer) instead of drawing it.
    pub fn reused_court(&self) -> bool {
        self.last_plan == CourtPlan::Reuse
    }

    /// Forgets the court layer's contents, so that the next pictures draw their court again:
    /// for commands that were encoded but never ran (a failed submit, a validation error).
    pub fn forget_court(&mut self) {
        if let Some(cache) = self.court_cache.as_mut() {
            cache.forget();
        }
    }

    /// The MSAA sample count this renderer draws with.
    pub fn sample_count(&self) -> u32 {
        self.sample_count
    }

    /// Builds a scene's draw data.
    pub fn prepare(&mut self, gpu: &Gpu, scene: &Scene<'_>) -> PreparedScene {
        let device = &gpu.device;
        if !self.ground.iter().any(|(look, _)| *look == scene.surface) {
            if let Some(mesh) = GpuMesh::upload(device, "ground", &ground_mesh(scene.surface)) {
                self.ground.push((scene.surface, mesh));
            }
        }
        let instances: Vec<BallInstance> = ball_instances(scene);
        let balls = (!instances.is_empty()).then(|| {
            let buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("balls"),
                contents: bytemuck::cast_slice(&instances),
                usage: wgpu::BufferUsages::VERTEX,
            });
            (buffer, instances.len() as u32)
        });
        let stands_y = stands_y_m(scene.whole_paths_y_range_m());
        PreparedScene {
            court: CourtLook {
                surface: scene.surface,
                stands_y_bits: stands_y.map(f32::to_bits),
                players_bits: scene.players.map(|p| {
                    let (c, r) = (p.server_contact_m, p.receiver_feet_m);
                    [c.x, c.y, c.z, r.x, r.y].map(f32::to_bits)
                }),
            },
            stands: GpuMesh::upload(device, "stands", &stands_mesh(scene.surface, stands_y)),
            side_stands: [-1.0, 1.0].map(|side| {
                let mesh = side_stand_mesh(scene.surface, stands_y, side);
                GpuMesh::upload(device, "side stand", &mesh)
            }),
            players: scene.players.as_ref().and_then(|players| {
                GpuMesh::upload(device, "players", &super::figure::players_mesh(players))
            }),
            trails: GpuMesh::upload(device, "trails", &trails_mesh(scene)),
            marks: GpuMesh::upload(device, "marks", &marks_mesh(scene)),
            balls,
        }
    }

    fn ensure_targets(&mut self, device: &wgpu::Device, size_px: [u32; 2]) {
        if self.targets.as_ref().is_some_and(|t| t.size_px == size_px) {
            return;
        }
        let sample_count = self.sample_count;
        // The court layer is copied into them.
        let usage = if self.court_cache.is_some() {
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_DST
        } else {
            wgpu::TextureUsages::RENDER_ATTACHMENT
        };
        let texture = |label: &str, format: wgpu::TextureFormat| {
            let t = Texture2d {
                label,
                format,
                usage,
                sample_count,
                view_formats: &[],
            };
            let texture = create_texture_2d(device, size_px, t);
            let view = texture.create_view(&Default::default());
            (texture, view)
        };
        self.targets = Some(Targets {
            size_px,
            msaa_colour: (self.sample_count > 1).then(|| texture("msaa colour", TARGET_FORMAT)),
            depth: texture("depth", DEPTH_FORMAT),
        });
    }

    /// Encodes the 3D picture of `prepared`, seen by `camera`, into `target` (a view of a
    /// [`TARGET_FORMAT`] texture of `size_px`, drawn over whole).
    ///
    /// The camera goes to the GPU through `queue.write_buffer`, which takes effect at the next
    /// submit: encode one picture per submit (as a window frame or a snapshot does).
    pub fn encode(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size_px: [u32; 2],
        camera: &Camera,
        prepared: &PreparedScene,
    ) {
        let full = [0, 0, size_px[0], size_px[1]];
        self.encode_in_viewport(gpu, encoder, target, size_px, full, camera, prepared);
    }

    /// [`Self::encode`] into the rectangle `viewport_px` (x, y, width, height from the top
    /// left) of the target: the camera frames that rectangle, the rest stays cleared (for a
    /// UI panel drawn over it). The rectangle must lie inside the target and not be empty.
    #[allow(clippy::too_many_arguments)]
    pub fn encode_in_viewport(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size_px: [u32; 2],
        viewport_px: [u32; 4],
        camera: &Camera,
        prepared: &PreparedScene,
    ) {
        let pane = Pane {
            viewport_px,
            camera,
            prepared,
        };
        self.encode_panes(gpu, encoder, target, size_px, &[pane]);
    }

    fn frame_slot(&mut self, device: &wgpu::Device, index: usize) -> &wgpu::BindGroup {
        while self.frame_slots.len() <= index {
            let buffer = device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("frame"),
                size: std::mem::size_of::<FrameUniform>() as u64,
                usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
                mapped_at_creation: false,
            });
            let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("frame"),
                layout: &self.pipelines.frame_layout,
                entries: &[
                    wgpu::BindGroupEntry {
                        binding: 0,
                        resource: buffer.as_entire_binding(),
                    },
                    wgpu::BindGroupEntry {
                        binding: 1,
                        resource: self.sky_buffer.as_entire_binding(),
                    },
                ],
            });
            self.frame_slots.push((buffer, bind_group));
        }
        &self.frame_slots[index].1
    }

    /// Encodes one 3D picture over `target` (black where no pane is) drawing every pane in
    /// its own rectangle with its own camera and scene. Encode one such picture per submit
    /// (the cameras go to the GPU through `queue.write_buffer`), and submit it.
    ///
    /// With a court cache, a picture whose court (size, panes, cameras, surfaces, stands,
    /// figures) is the same as the picture before draws it into the court layer first, and
    /// later such pictures copy it from there and draw only the serves; the picture is the same
    /// either way. The layer counts as drawn from this call on: if the commands are not
    /// submitted, or the submit fails, call [`Self::forget_court`].
    pub fn encode_panes(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size_px: [u32; 2],
        panes: &[Pane<'_>],
    ) {
        self.ensure_targets(&gpu.device, size_px);
        let mut courts = Vec::with_capacity(panes.len());
        for (index, pane) in panes.iter().enumerate() {
            let [_, _, w, h] = pane.viewport_px;
            let view_size_px = [w.max(1), h.max(1)];
            let clip_from_world = pane.camera.clip_from_world(view_size_px);
            let frame = FrameUniform {
                clip_from_world: clip_from_world.to_cols_array_2d(),
                world_from_clip: clip_from_world.inverse().to_cols_array_2d(),
                camera_position_m: pane.camera.eye_m.extend(1.0).to_array(),
                sun_direction: sun_direction().extend(0.0).to_array(),
                viewport_px: [
                    view_size_px[0] as f32,
                    view_size_px[1] as f32,
                    MIN_STRIP_WIDTH_PX,
                    MIN_TRAIL_WIDTH_PX,
                ],
            };
            self.frame_slot(&gpu.device, index);
            gpu.queue
                .write_buffer(&self.frame_slots[index].0, 0, bytemuck::bytes_of(&frame));
            courts.push((pane.viewport_px, frame, pane.prepared.court));
        }
        let plan = match self.court_cache.as_mut() {
            Some(cache) => cache.plan(CourtKey::new(size_px, &courts)),
            None => CourtPlan::Direct,
        };
        self.last_plan = plan;

        // ensure_targets has just set them.
        let Some(targets) = self.targets.as_ref() else {
            return;
        };
        let (view, resolve_target) = match &targets.msaa_colour {
            Some((_, msaa)) => (msaa, Some(target)),
            None => (target, None),
        };
        let depth = &targets.depth.1;
        if let (CourtPlan::Build, Some(cache)) = (plan, self.court_cache.as_mut()) {
            cache.make_layer(&gpu.device, size_px, self.sample_count);
        }
        let layer = match (plan, &self.court_cache) {
            (CourtPlan::Direct, _) | (_, None) => None,
            (_, Some(cache)) => cache.layer(),
        };
        if let (CourtPlan::Build, Some(layer)) = (plan, layer) {
            let mut pass = begin_pass(
                encoder,
                "court layer",
                (&layer.colour_view, None),
                &layer.depth_view,
                Keep::Nothing,
                true,
            );
            for (index, pane) in panes.iter().enumerate() {
                pane_setup(&mut pass, &self.frame_slots[index].1, pane);
                self.draw_court(&mut pass, pane);
            }
        }
        // The layer reaches the scene pass only through these copies.
        let copied = match (layer, &targets.msaa_colour) {
            (Some(layer), Some((msaa, _))) => Some((layer, msaa)),
            _ => None,
        };
        if let Some((layer, msaa)) = copied {
            let whole = wgpu::Extent3d {
                width: size_px[0],
                height: size_px[1],
                depth_or_array_layers: 1,
            };
            encoder.copy_texture_to_texture(
                layer.colour.as_image_copy(),
                msaa.as_image_copy(),
                whole,
            );
            encoder.copy_texture_to_texture(
                layer.depth.as_image_copy(),
                targets.depth.0.as_image_copy(),
                whole,
            );
        }
        let keep = if copied.is_some() {
            Keep::Layer
        } else {
            Keep::Nothing
        };
        let mut pass = begin_pass(encoder, "scene", (view, resolve_target), depth, keep, false);
        for (index, pane) in panes.iter().enumerate() {
            pane_setup(&mut pass, &self.frame_slots[index].1, pane);
            if copied.is_none() {
                self.draw_court(&mut pass, pane);
            }
            self.draw_serves(&mut pass, pane);
        }
    }
}

/// Whether a renderer on `gpu` with `sample_count` samples keeps a court layer: with MSAA on
/// a CPU adapter (where the court's samples are most of a frame; on a GPU they cost little,
/// and the layer would cost memory and a copy a frame), except through OpenGL: there a
/// multisampled texture made copyable (wgpu 30, llvmpipe) left the whole picture blank.
pub fn caches_court(gpu: &Gpu, sample_count: u32) -> bool {
    sample_count > 1
        && gpu.adapter_info.device_type == wgpu::DeviceType::Cpu
        && gpu.adapter_info.backend != wgpu::Backend::Gl
}

/// What a pass starts from.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Keep {
    /// Cleared colour and depth.
    Nothing,
    /// What is already in the targets (the court layer's copy).
    Layer,
}

/// Begins a pass into `colour` (a view and where to resolve it) and `depth`; `store` keeps
/// the multisampled colour and the depth for later passes (the court layer's), else only the
/// resolved picture (or the single-sampled target) is kept.
fn begin_pass<'e>(
    encoder: &'e mut wgpu::CommandEncoder,
    label: &str,
    colour: (&wgpu::TextureView, Option<&wgpu::TextureView>),
    depth: &wgpu::TextureView,
    start: Keep,
    store: bool,
) -> wgpu::RenderPass<'e> {
    let (view, resolve_target) = colour;
    let colour_store = if store || resolve_target.is_none() {
        wgpu::StoreOp::Store
    } else {
        wgpu::StoreOp::Discard
    };
    let (colour_load, depth_load) = match start {
        Keep::Nothing => (
            wgpu::LoadOp::Clear(wgpu::Color::BLACK),
            wgpu::LoadOp::Clear(1.0),
        ),
        Keep::Layer => (wgpu::LoadOp::Load, wgpu::LoadOp::Load),
    };
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target,
            ops: wgpu::Operations {
                load: colour_load,
                store: colour_store,
            },
        })],
        depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
            view: depth,
            depth_ops: Some(wgpu::Operations {
                load: depth_load,
                store: if store {
                    wgpu::StoreOp::Store
                } else {
                    wgpu::StoreOp::Discard
                },
            }),
            stencil_ops: None,
        }),
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}
