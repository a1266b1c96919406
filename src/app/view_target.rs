//! The texture the 3D view is drawn into and egui shows as an image.
//!
//! The renderer writes [`TARGET_FORMAT`] (sRGB); egui samples user textures as gamma-encoded
//! `Rgba8Unorm`. One texture with both views does both without a copy: the renderer draws
//! through the sRGB view (so the stored bytes are sRGB) and egui reads the same bytes
//! through the plain view, which is exactly the gamma-space colour it expects.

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
}

fn create(gpu: &Gpu, size_px: [u32; 2]) -> (wgpu::TextureView, wgpu::TextureView) {
    let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
        label: Some("3d view"),
        size: wgpu::Extent3d {
            width: size_px[0],
            height: size_px[1],
            depth_or_array_layers: 1,
        },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format: TARGET_FORMAT,
        usage: wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::TEXTURE_BINDING,
        view_formats: &[EGUI_VIEW_FORMAT],
    });
    let render_view = texture.create_view(&wgpu::TextureViewDescriptor::default());
    let egui_view = texture.create_view(&wgpu::TextureViewDescriptor {
        format: Some(EGUI_VIEW_FORMAT),
        ..Default::default()
    });
    (render_view, egui_view)
}

impl ViewTarget {
    /// A texture of `size_px`, registered with `egui_renderer`.
    pub fn new(gpu: &Gpu, egui_renderer: &mut egui_wgpu::Renderer, size_px: [u32; 2]) -> Self {
        let size_px = clamp_size(gpu, size_px);
        let (render_view, egui_view) = create(gpu, size_px);
        let texture_id =
            egui_renderer.register_native_texture(&gpu.device, &egui_view, wgpu::FilterMode::Linear);
        Self {
            texture_id,
            render_view,
            size_px,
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
        let (render_view, egui_view) = create(gpu, size_px);
        egui_renderer.update_egui_texture_from_wgpu_texture(
            &gpu.device,
            &egui_view,
            wgpu::FilterMode::Linear,
            self.texture_id,
        );
        self.render_view = render_view;
        self.size_px = size_px;
    }
}

fn clamp_size(gpu: &Gpu, size_px: [u32; 2]) -> [u32; 2] {
    let max = gpu.max_texture_side_px();
    [size_px[0].clamp(1, max), size_px[1].clamp(1, max)]
}
