//! The render pipelines, one per WGSL file in `shaders/`, and the per-frame bind group
//! layout they share (binding 0: [`FrameUniform`], binding 1: [`SkyUniform`]).

use super::gpu_types::{
    BallInstance, BlendVertex, FrameUniform, LitVertex, SkyUniform, SphereVertex, StripVertex,
    TrailVertex,
};
use super::{DEPTH_FORMAT, TARGET_FORMAT};

/// A pipeline's WGSL file with the shared prelude (`shaders/frame.wgsl`) in front of it.
macro_rules! with_prelude {
    ($file:literal) => {
        concat!(
            include_str!("../../shaders/frame.wgsl"),
            "\n",
            include_str!(concat!("../../shaders/", $file))
        )
    };
}

/// The WGSL source of every pipeline, by file name, prelude included (the shader tests
/// validate each one).
pub const SHADERS: [(&str, &str); 6] = [
    ("sky.wgsl", with_prelude!("sky.wgsl")),
    ("lit.wgsl", with_prelude!("lit.wgsl")),
    ("strip.wgsl", with_prelude!("strip.wgsl")),
    ("trail.wgsl", with_prelude!("trail.wgsl")),
    ("ball.wgsl", with_prelude!("ball.wgsl")),
    ("blend.wgsl", with_prelude!("blend.wgsl")),
];

fn source(name: &str) -> &'static str {
    SHADERS
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, s)| *s)
        // The names are this file's own constants.
        .expect("shader listed in SHADERS")
}

const LIT_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x4];
const STRIP_ATTRIBUTES: [wgpu::VertexAttribute; 5] = wgpu::vertex_attr_array![
    0 => Float32x3, 1 => Float32x3, 2 => Float32x3, 3 => Float32x4, 4 => Float32x4
];
const TRAIL_ATTRIBUTES: [wgpu::VertexAttribute; 5] = wgpu::vertex_attr_array![
    0 => Float32x3, 1 => Float32, 2 => Float32x3, 3 => Float32, 4 => Float32x4
];
const SPHERE_ATTRIBUTES: [wgpu::VertexAttribute; 1] = wgpu::vertex_attr_array![0 => Float32x3];
const INSTANCE_ATTRIBUTES: [wgpu::VertexAttribute; 6] = wgpu::vertex_attr_array![
    1 => Float32x4, 2 => Float32x4, 3 => Float32x4, 4 => Float32x4, 5 => Float32x4, 6 => Float32x4
];
// The blend vertex's padding (bytes 24..32) is a mark's corner offset: colour sits at 32.
const BLEND_ATTRIBUTES: [wgpu::VertexAttribute; 5] = [
    wgpu::VertexAttribute {
        format: wgpu::VertexFormat::Float32x3,
        offset: 0,
        shader_location: 0,
    },
    wgpu::VertexAttribute {
        format: wgpu::VertexFormat::Float32,
        offset: 12,
        shader_location: 1,
    },
    wgpu::VertexAttribute {
        format: wgpu::VertexFormat::Float32x2,
        offset: 16,
        shader_location: 2,
    },
    wgpu::VertexAttribute {
        format: wgpu::VertexFormat::Float32x4,
        offset: 32,
        shader_location: 3,
    },
    wgpu::VertexAttribute {
        format: wgpu::VertexFormat::Float32x2,
        offset: 24,
        shader_location: 4,
    },
];

/// Every pipeline of the 3D pass.
pub struct Pipelines {
    /// Per-frame bind group layout.
    pub frame_layout: wgpu::BindGroupLayout,
    /// Background.
    pub sky: wgpu::RenderPipeline,
    /// Opaque lit geometry.
    pub lit: wgpu::RenderPipeline,
    /// Court lines, tape, strap.
    pub strip: wgpu::RenderPipeline,
    /// Trails.
    pub trail: wgpu::RenderPipeline,
    /// Balls.
    pub ball: wgpu::RenderPipeline,
    /// Alpha-blended marks and net mesh.
    pub blend: wgpu::RenderPipeline,
}

impl Pipelines {
    /// Builds every pipeline for `sample_count` (1 or 4).
    pub fn new(device: &wgpu::Device, sample_count: u32) -> Self {
        let uniform = |binding: u32, size: usize| wgpu::BindGroupLayoutEntry {
            binding,
            visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
            ty: wgpu::BindingType::Buffer {
                ty: wgpu::BufferBindingType::Uniform,
                has_dynamic_offset: false,
                min_binding_size: wgpu::BufferSize::new(size as u64),
            },
            count: None,
        };
        let frame_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("frame"),
            entries: &[
                uniform(0, std::mem::size_of::<FrameUniform>()),
                uniform(1, std::mem::size_of::<SkyUniform>()),
            ],
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some("frame"),
            bind_group_layouts: &[Some(&frame_layout)],
            immediate_size: 0,
        });
        let build = Builder {
            device,
            layout: &layout,
            sample_count,
        };

        let per_vertex = |stride: usize, attributes: &'static [wgpu::VertexAttribute]| {
            wgpu::VertexBufferLayout {
                array_stride: stride as u64,
                step_mode: wgpu::VertexStepMode::Vertex,
                attributes,
            }
        };
        let lit_attributes: &'static [wgpu::VertexAttribute] = &LIT_ATTRIBUTES;
        let strip_attributes: &'static [wgpu::VertexAttribute] = &STRIP_ATTRIBUTES;
        let trail_attributes: &'static [wgpu::VertexAttribute] = &TRAIL_ATTRIBUTES;
        let sphere_attributes: &'static [wgpu::VertexAttribute] = &SPHERE_ATTRIBUTES;
        let instance_attributes: &'static [wgpu::VertexAttribute] = &INSTANCE_ATTRIBUTES;
        let blend_attributes: &'static [wgpu::VertexAttribute] = &BLEND_ATTRIBUTES;

        let sky = build.pipeline("sky", &[], Depth::FarPlane, None);
        let lit = build.pipeline(
            "lit",
            &[Some(per_vertex(
                std::mem::size_of::<LitVertex>(),
                lit_attributes,
            ))],
            Depth::Write,
            None,
        );
        let strip = build.pipeline(
            "strip",
            &[Some(per_vertex(
                std::mem::size_of::<StripVertex>(),
                strip_attributes,
            ))],
            Depth::Write,
            Some(wgpu::BlendState::ALPHA_BLENDING),
        );
        let trail = build.pipeline(
            "trail",
            &[Some(per_vertex(
                std::mem::size_of::<TrailVertex>(),
                trail_attributes,
            ))],
            Depth::Write,
            None,
        );
        let ball = build.pipeline(
            "ball",
            &[
                Some(per_vertex(
                    std::mem::size_of::<SphereVertex>(),
                    sphere_attributes,
                )),
                Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<BallInstance>() as u64,
                    step_mode: wgpu::VertexStepMode::Instance,
                    attributes: instance_attributes,
                }),
            ],
            Depth::Write,
            None,
        );
        let blend = build.pipeline(
            "blend",
            &[Some(per_vertex(
                std::mem::size_of::<BlendVertex>(),
                blend_attributes,
            ))],
            Depth::TestOnly,
            Some(wgpu::BlendState::ALPHA_BLENDING),
        );
        Self {
            frame_layout,
            sky,
            lit,
            strip,
            trail,
            ball,
            blend,
        }
    }
}

/// How a pipeline uses the depth buffer.
#[derive(Clone, Copy)]
enum Depth {
    /// Tests at (or within 1e-4 of) the far plane without writing: the sky, drawn where
    /// nothing else is.
    FarPlane,
    /// Tests and writes (opaque geometry).
    Write,
    /// Tests without writing (transparent geometry).
    TestOnly,
}

struct Builder<'a> {
    device: &'a wgpu::Device,
    layout: &'a wgpu::PipelineLayout,
    sample_count: u32,
}

impl Builder<'_> {
    fn pipeline(
        &self,
        name: &str,
        buffers: &[Option<wgpu::VertexBufferLayout<'_>>],
        depth: Depth,
        blend: Option<wgpu::BlendState>,
    ) -> wgpu::RenderPipeline {
        let file = format!("{name}.wgsl");
        let module = self
            .device
            .create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some(&file),
                source: wgpu::ShaderSource::Wgsl(source(&file).into()),
            });
        let (write, compare) = match depth {
            Depth::FarPlane => (false, wgpu::CompareFunction::LessEqual),
            Depth::Write => (true, wgpu::CompareFunction::LessEqual),
            Depth::TestOnly => (false, wgpu::CompareFunction::LessEqual),
        };
        self.device
            .create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(name),
                layout: Some(self.layout),
                vertex: wgpu::VertexState {
                    module: &module,
                    entry_point: Some("vs_main"),
                    compilation_options: Default::default(),
                    buffers,
                },
                primitive: wgpu::PrimitiveState {
                    topology: wgpu::PrimitiveTopology::TriangleList,
                    // Strips, ribbons and the net are seen from both sides; closed shapes
                    // cost little to draw twice at these sizes.
                    cull_mode: None,
                    ..Default::default()
                },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: DEPTH_FORMAT,
                    depth_write_enabled: Some(write),
                    depth_compare: Some(compare),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: wgpu::MultisampleState {
                    count: self.sample_count,
                    mask: !0,
                    alpha_to_coverage_enabled: false,
                },
                fragment: Some(wgpu::FragmentState {
                    module: &module,
                    entry_point: Some("fs_main"),
                    compilation_options: Default::default(),
                    targets: &[Some(wgpu::ColorTargetState {
                        format: TARGET_FORMAT,
                        blend,
                        write_mask: wgpu::ColorWrites::ALL,
                    })],
                }),
                multiview_mask: None,
                cache: None,
            })
    }
}
