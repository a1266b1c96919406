//! The texture the 3D view is drawn into and egui shows as an image.
//!
//! The renderer writes [`TARGET_FORMAT`] (sRGB); egui samples user textures as gamma-encoded
//! `Rgba8Unorm`. One texture with both views does both without a copy: the renderer draws
//! through the sRGB view (so the stored bytes are sRGB) and egui reads the same bytes
//! through the plain view, which is exactly the gamma-space colour it expects. Devices
//! without view formats (OpenGL) get a second, plain texture instead and a copy per frame
//! (a copy may change only the sRGB-ness of the format).

use crate::render::device::{create_texture_2d, Texture2d};
use crate::render::{Gpu, TARGET_FORMAT};

const EGUI_VIEW_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// The 3D view's texture, registered with egui under one id for the window's life.
pub struct ViewTarget {
    /// The id egui draws the view with.
    pub texture_id: egui::TextureId,
    /// The view the renderer draws into.
    pub render_view: wgpu::TextureView,
    /// Size (px).
    pub size_px: [u32; 2],
    /// Without view formats: the rendered texture and the plain one egui shows.
    copy: Option<(wgpu::Texture, wgpu::Texture)>,
}

struct Created {
    render_view: wgpu::TextureView,
    egui_view: wgpu::TextureView,
    copy: Option<(wgpu::Texture, wgpu::Texture)>,
}

fn create(gpu: &Gpu, size_px: [u32; 2]) -> Created {
    let view_formats = gpu
        .adapter
        .get_downlevel_capabilities()
        .flags
        .contains(wgpu::DownlevelFlags::VIEW_FORMATS);
    let texture = |label: &str, format, usage, view_formats: &[wgpu::TextureFormat]| {
        let t = Texture2d {
            label,
            format,
            usage,
            sample_count: 1,
            view_formats,
        };
        create_texture_2d(&gpu.device, size_px, t)
    };
    let usage = wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING;
    if view_formats {
        let shared = texture("3d view", TARGET_FORMAT, usage, &[EGUI_VIEW_FORMAT]);
        Created {
            render_view: shared.create_view(&wgpu::TextureViewDescriptor::default()),
            egui_view: shared.create_view(&wgpu::TextureViewDescriptor {
                format: Some(EGUI_VIEW_FORMAT),
                ..Default::default()
            }),
            copy: None,
        }
    } else {
        let rendered = texture(
            "3d view",
            TARGET_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
            &[],
        );
        let shown = texture(
            "3d view for egui",
            EGUI_VIEW_FORMAT,
            wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
            &[],
        );
        Created {
            render_view: rendered.create_view(&wgpu::TextureViewDescriptor::default()),
            egui_view: shown.create_view(&wgpu::TextureViewDescriptor::default()),
            copy: Some((rendered, shown)),
        }
    }
}

impl ViewTarget {
    /// A texture of `size_px`, registered with `egui_renderer`.
    pub fn new(gpu: &Gpu, egui_renderer: &mut egui_wgpu::Renderer, size_px: [u32; 2]) -> Self {
        let size_px = clamp_size(gpu, size_px);
        let created = create(gpu, size_px);
        let texture_id = egui_renderer.register_native_texture(
            &gpu.device,
            &created.egui_view,
            wgpu::FilterMode::Linear,
        );
        Self {
            texture_id,
            render_view: created.render_view,
            size_px,
            copy: created.copy,
        }
    }

    /// Makes the texture `size_px`, keeping its egui id.
    pub fn resize(
        &mut self,
        gpu: &Gpu,
        egui_renderer: &mut egui_wgpu::Renderer,
        size_px: [u32; 2],
    ) {
        let size_px = clamp_size(gpu, size_px);
        if size_px == self.size_px {
            return;
        }
        let created = create(gpu, size_px);
        egui_renderer.update_egui_texture_from_wgpu_texture(
            &gpu.device,
            &created.egui_view,
            wgpu::FilterMode::Linear,
            self.texture_id,
        );
        self.render_view = created.render_view;
        self.copy = created.copy;
        self.size_px = size_px;
    }

    /// After the 3D pass: makes the picture visible to egui (a copy where the device has
    /// no view formats, nothing otherwise).
    pub fn encode_publish(&self, encoder: &mut wgpu::CommandEncoder) {
        if let Some((rendered, shown)) = &self.copy {
            encoder.copy_texture_to_texture(
                rendered.as_image_copy(),
                shown.as_image_copy(),
                rendered.size(),
            );
        }
    }
}

fn clamp_size(gpu: &Gpu, size_px: [u32; 2]) -> [u32; 2] {
    let max = gpu.max_texture_side_px();
    [size_px[0].clamp(1, max), size_px[1].clamp(1, max)]
}
