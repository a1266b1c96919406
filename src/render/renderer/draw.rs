//! The draw calls of one pane: the court's meshes, then the serves' trails, marks and balls.

use super::{Pane, Renderer};
use crate::render::court::{SIDE_STAND_X_M, STAND_HALF_WIDTH_M};
use crate::render::mesh::GpuMesh;

impl Renderer {
    /// What does not move while the camera stands still: posts, the figures for scale, stands,
    /// ground, the sky, lines and tape.
    pub(super) fn draw_court(&self, pass: &mut wgpu::RenderPass<'_>, pane: &Pane<'_>) {
        let prepared = pane.prepared;
        // Occluders first, so that the ground hidden behind the stands and posts fails its
        // depth test instead of being shaded and then covered.
        pass.set_pipeline(&self.pipelines.lit);
        draw(pass, &self.posts);
        // The figures for scale stand still through a replay (the court layer's key holds
        // where), so they are drawn with the court, not in every frame.
        draw(pass, &prepared.players);
        let eye_x = pane.camera.eye_m.x;
        if eye_x.abs() < STAND_HALF_WIDTH_M {
            draw(pass, &prepared.stands);
        }
        // A side stand only from the court's side of it (from behind, it would hide the court).
        for (side, stand) in [-1.0f32, 1.0].iter().zip(&prepared.side_stands) {
            if side * eye_x < SIDE_STAND_X_M {
                draw(pass, stand);
            }
        }
        if let Some((_, ground)) = self
            .ground
            .iter()
            .find(|(l, _)| *l == prepared.court.surface)
        {
            ground.draw(pass);
        }

        // The sky after the opaque court, at the far plane (or within 1e-4 of it): only
        // pixels nothing covered run its fragment shader (a full-screen pass costs ~15 ms at
        // 1280×720 on llvmpipe), and only the part of the screen where a ray can miss the
        // ground is rasterized at all (see shaders/sky.wgsl; ~4 ms less a frame with 4× MSAA).
        pass.set_pipeline(&self.pipelines.sky);
        pass.draw(0..3, 0..1);

        // Lines and tape after the sky: their anti-aliased edges blend over whatever lies
        // behind them, the sky included.
        pass.set_pipeline(&self.pipelines.strip);
        draw(pass, &self.lines);
        draw(pass, &self.tape);
    }

    /// The serves over the court: trails, balls, then the transparent marks and net (the
    /// net is drawn here, not with the court, so that it veils the trails behind it).
    pub(super) fn draw_serves(&self, pass: &mut wgpu::RenderPass<'_>, pane: &Pane<'_>) {
        let prepared = pane.prepared;
        pass.set_pipeline(&self.pipelines.trail);
        draw(pass, &prepared.trails);

        if let (Some(sphere), Some((instances, count))) = (&self.sphere, &prepared.balls) {
            pass.set_pipeline(&self.pipelines.ball);
            pass.set_vertex_buffer(0, sphere.vertex_buffer.slice(..));
            pass.set_vertex_buffer(1, instances.slice(..));
            pass.set_index_buffer(sphere.index_buffer.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..sphere.index_count, 0, 0..*count);
        }

        // Transparent last: marks on the court, then the net in front of or behind them.
        pass.set_pipeline(&self.pipelines.blend);
        draw(pass, &prepared.marks);
        draw(pass, &self.net_panel);
    }
}

/// Points the pass at a pane's rectangle and frame uniform.
pub(super) fn pane_setup(
    pass: &mut wgpu::RenderPass<'_>,
    frame: &wgpu::BindGroup,
    pane: &Pane<'_>,
) {
    let [x, y, w, h] = pane.viewport_px;
    pass.set_viewport(
        x as f32,
        y as f32,
        w.max(1) as f32,
        h.max(1) as f32,
        0.0,
        1.0,
    );
    pass.set_bind_group(0, frame, &[]);
}

fn draw(pass: &mut wgpu::RenderPass<'_>, mesh: &Option<GpuMesh>) {
    if let Some(mesh) = mesh {
        mesh.draw(pass);
    }
}
