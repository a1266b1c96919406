//! The egui panels of a snapshot (`--ui`): a left panel listing each serve with its colour,
//! speed, call and margin, and the legends over the 3D view (each serve's colour, name,
//! surface, model and call; one per split pane), drawn by egui-wgpu in a second pass over the
//! finished 3D picture (egui's pipeline has no depth attachment, so it cannot share the 3D
//! pass).

use egui::{Color32, RichText};

use crate::physics::CallResult;
use crate::render::{palette, Gpu, TARGET_FORMAT};

use super::SimulatedServe;

/// One line of the serve list.
#[derive(Clone, Debug, PartialEq)]
pub struct ServeRow {
    /// Serve name.
    pub name: String,
    /// Trail colour (sRGB 0xRRGGBB).
    pub colour_srgb: u32,
    /// Launch speed, in the unit asked for ("190 km/h", "118 mph").
    pub speed: String,
    /// "IN", "OUT" or "NET" and the box.
    pub call: String,
    /// Margin to the nearest line as written in the unit's lengths ("+0.40 m", "+1 ft 4 in"),
    /// if it landed.
    pub margin: Option<String>,
    /// Surface and model ("clay, validated model").
    pub detail: String,
}

impl ServeRow {
    /// The row of a simulated serve.
    pub fn of_serve(serve: &SimulatedServe, unit: crate::ui::units::SpeedUnit) -> Self {
        let trajectory = &serve.trajectory;
        let speed_mps = trajectory
            .samples
            .first()
            .map_or(0.0, |s| s.velocity_mps.length());
        let call = &trajectory.call;
        let verdict = crate::compose::verdict(call.result).0;
        Self {
            name: serve.name.clone(),
            colour_srgb: serve.colour_srgb,
            speed: unit.format(speed_mps),
            call: format!("{verdict} ({} box)", call.box_side.name()),
            margin: call.margin_mm.map(|m| unit.lengths().margin(m)),
            detail: format!("{}, {}", serve.surface_name, serve.model_name),
        }
    }
}

/// A legend drawn over one pane of the 3D view.
#[derive(Clone, Debug, PartialEq)]
pub struct Legend {
    /// The pane (x, y, width, height, px).
    pub rect_px: [u32; 4],
    /// Its serves.
    pub rows: Vec<ServeRow>,
    /// A last line under the rows, if any ("court drawn: clay, kick's …").
    pub note: Option<String>,
    /// Points of the picture the legend should not cover (px): the balls and the bounces.
    pub keep_clear_px: Vec<[f32; 2]>,
}

/// The call close-up's verdict over a pane: "IN +404 mm", large, in its top right corner.
#[derive(Clone, Debug, PartialEq)]
pub struct Headline {
    /// The pane (x, y, width, height, px).
    pub rect_px: [u32; 4],
    /// In, out or net.
    pub result: CallResult,
    /// The margin (mm; positive in).
    pub margin_mm: f64,
    /// How the margin is written (feet and inches beside mph).
    pub lengths: crate::lengths::LengthUnits,
}

/// The side view's height scale and net crossings over a pane ([`crate::side_scale`]).
#[derive(Clone, Debug, PartialEq)]
pub struct SideScale {
    /// The pane (x, y, width, height, px).
    pub rect_px: [u32; 4],
    /// The pane's camera.
    pub camera: crate::render::Camera,
    /// Its serves' net crossings.
    pub crossings: Vec<crate::side_scale::CrossingMark>,
    /// How heights and clearances are written.
    pub lengths: crate::lengths::LengthUnits,
}

/// What the egui pass draws.
pub struct OverlayContent<'a> {
    /// The left serve panel (`--ui`), if any.
    pub panel: Option<&'a [ServeRow]>,
    /// Legends over the panes.
    pub legends: &'a [Legend],
    /// Call close-up verdicts over the panes.
    pub headlines: &'a [Headline],
    /// Side-view scales over the panes.
    pub side_scales: &'a [SideScale],
    /// A caption along the foot of the picture (a replay's time, speed and height).
    pub caption: Option<&'a str>,
}

/// Width of the serve panel (points).
const PANEL_WIDTH_PT: f32 = 230.0;

/// egui's scale: text sized for 720 lines, scaled with the picture (never below half size).
fn pixels_per_point(size_px: [u32; 2]) -> f32 {
    (size_px[1] as f32 / 720.0).clamp(0.5, 3.0)
}

/// How much of a picture's left side the serve panel covers (px, rounded up).
pub fn panel_width_px(size_px: [u32; 2]) -> u32 {
    (PANEL_WIDTH_PT * pixels_per_point(size_px)).ceil() as u32 + 1
}

/// egui state and its wgpu renderer, kept across snapshots.
pub struct Overlay {
    context: egui::Context,
    renderer: egui_wgpu::Renderer,
}

impl Overlay {
    /// A dark-theme egui context and a renderer for [`TARGET_FORMAT`] without MSAA.
    pub fn new(gpu: &Gpu) -> Self {
        let context = egui::Context::default();
        context.set_visuals(egui::Visuals::dark());
        let renderer = egui_wgpu::Renderer::new(
            &gpu.device,
            TARGET_FORMAT,
            egui_wgpu::RendererOptions::PREDICTABLE,
        );
        Self { context, renderer }
    }

    /// Lays out the panels for `rows` and encodes a pass drawing them over `target`.
    /// Returns command buffers that must be submitted before `encoder`'s.
    pub fn encode(
        &mut self,
        gpu: &Gpu,
        encoder: &mut wgpu::CommandEncoder,
        target: &wgpu::TextureView,
        size_px: [u32; 2],
        content: &OverlayContent<'_>,
    ) -> Vec<wgpu::CommandBuffer> {
        let pixels_per_point = pixels_per_point(size_px);
        let screen = egui::Rect::from_min_size(
            egui::Pos2::ZERO,
            egui::vec2(size_px[0] as f32, size_px[1] as f32) / pixels_per_point,
        );
        let mut textures = egui::TexturesDelta::default();
        let mut output = None;
        // Three passes: the first lays out and loads fonts, the second settles the sizes, and
        // the third paints, with each legend in a corner chosen by its settled size.
        for _ in 0..3 {
            let input = still_input(screen, gpu.max_texture_side_px(), pixels_per_point, 0.0);
            let mut full = self.context.run_ui(input, |ui| {
                if let Some(rows) = content.panel {
                    serve_panel(ui, rows);
                }
                for (i, legend) in content.legends.iter().enumerate() {
                    legend_box(ui, i, legend, pixels_per_point);
                }
                for (i, headline) in content.headlines.iter().enumerate() {
                    headline_box(ui, i, headline, pixels_per_point);
                }
                for (i, scale) in content.side_scales.iter().enumerate() {
                    side_scale(ui, i, scale, pixels_per_point);
                }
                if let Some(text) = content.caption {
                    caption(ui, text);
                }
            });
            textures.append(std::mem::take(&mut full.textures_delta));
            output = Some(full);
        }
        let Some(output) = output else {
            return Vec::new();
        };
        let primitives = self
            .context
            .tessellate(output.shapes, output.pixels_per_point);
        encode_egui_pass(
            &mut self.renderer,
            gpu,
            encoder,
            target,
            EguiFrame {
                size_px,
                pixels_per_point: output.pixels_per_point,
                primitives: &primitives,
                textures,
                load: wgpu::LoadOp::Load,
            },
        )
    }
}

/// One frame of tessellated egui output, ready to paint.
pub struct EguiFrame<'a> {
    /// The target's size (px).
    pub size_px: [u32; 2],
    /// Pixels per egui point.
    pub pixels_per_point: f32,
    /// The tessellated shapes.
    pub primitives: &'a [egui::ClippedPrimitive],
    /// Texture uploads and frees of the frame (every delta is applied here).
    pub textures: egui::TexturesDelta,
    /// Load the target's picture (egui on top of the 3D pass) or clear it.
    pub load: wgpu::LoadOp<wgpu::Color>,
}

/// Uploads `frame`'s textures and buffers and encodes one egui pass over `target` (the
/// composition shared by the snapshot overlay and the window). Returns command buffers that
/// must be submitted before `encoder`'s.
pub fn encode_egui_pass(
    renderer: &mut egui_wgpu::Renderer,
    gpu: &Gpu,
    encoder: &mut wgpu::CommandEncoder,
    target: &wgpu::TextureView,
    frame: EguiFrame<'_>,
) -> Vec<wgpu::CommandBuffer> {
    let EguiFrame {
        size_px,
        pixels_per_point,
        primitives,
        mut textures,
        load,
    } = frame;
    let screen_descriptor = egui_wgpu::ScreenDescriptor {
        size_in_pixels: size_px,
        pixels_per_point,
    };
    for (id, deltas) in std::mem::take(&mut textures.set) {
        for delta in deltas {
            renderer.update_texture(&gpu.device, &gpu.queue, id, &delta);
        }
    }
    let commands = renderer.update_buffers(
        &gpu.device,
        &gpu.queue,
        encoder,
        primitives,
        &screen_descriptor,
    );
    {
        let mut pass = encoder
            .begin_render_pass(&wgpu::RenderPassDescriptor {
                label: Some("egui"),
                color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                    view: target,
                    depth_slice: None,
                    resolve_target: None,
                    ops: wgpu::Operations {
                        load,
                        store: wgpu::StoreOp::Store,
                    },
                })],
                depth_stencil_attachment: None,
                timestamp_writes: None,
                occlusion_query_set: None,
                multiview_mask: None,
            })
            .forget_lifetime();
        renderer.render(&mut pass, primitives, &screen_descriptor);
    }
    for id in std::mem::take(&mut textures.free) {
        renderer.free_texture(&id);
    }
    commands
}

/// The serve list: a swatch of each trail colour, the name, speed, call and margin.
fn serve_panel(ui: &mut egui::Ui, rows: &[ServeRow]) {
    egui::Panel::left("serves")
        .resizable(false)
        .exact_size(PANEL_WIDTH_PT)
        .show(ui, |ui| {
            ui.add_space(6.0);
            ui.heading("Serves");
            ui.separator();
            for row in rows {
                let [r, g, b] = palette::srgb_bytes(row.colour_srgb);
                ui.horizontal(|ui| {
                    let (rect, _) =
                        ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
                    ui.painter()
                        .rect_filled(rect, 3.0, Color32::from_rgb(r, g, b));
                    ui.label(RichText::new(&row.name).strong());
                });
                ui.label(&row.speed);
                let margin = row
                    .margin
                    .clone()
                    .unwrap_or_else(|| "no bounce".to_string());
                ui.label(format!("{}  {margin}", row.call));
                ui.add_space(4.0);
            }
        });
}

/// Where a legend of `size` (points) goes in `pane` (points): the first corner of top left,
/// top right, bottom left, bottom right whose box (8 points in from the pane's edges) covers
/// none of `keep_clear` (points) or comes within 6 points of one; top left when every
/// corner does, or before the size is known.
fn legend_corner(
    pane: egui::Rect,
    size: Option<egui::Vec2>,
    keep_clear: &[egui::Pos2],
) -> egui::Pos2 {
    let inset = egui::vec2(8.0, 8.0);
    let top_left = pane.min + inset;
    let Some(size) = size else {
        return top_left;
    };
    let corners = [
        top_left,
        egui::pos2(pane.max.x - inset.x - size.x, pane.min.y + inset.y),
        egui::pos2(pane.min.x + inset.x, pane.max.y - inset.y - size.y),
        pane.max - inset - size,
    ];
    corners
        .into_iter()
        .find(|&at| {
            // A ball is drawn a few points across: keep a margin round each point.
            let covered = egui::Rect::from_min_size(at, size).expand(6.0);
            !keep_clear.iter().any(|p| covered.contains(*p))
        })
        .unwrap_or(top_left)
}

/// The side view's scale and net crossings over its pane.
fn side_scale(ui: &mut egui::Ui, index: usize, scale: &SideScale, pixels_per_point: f32) {
    let [x, y, w, h] = scale.rect_px;
    let pane = egui::Rect::from_min_size(
        egui::pos2(x as f32, y as f32) / pixels_per_point,
        egui::vec2(w as f32, h as f32) / pixels_per_point,
    );
    let layer = egui::LayerId::new(
        egui::Order::Foreground,
        egui::Id::unique(("side scale", index)),
    );
    let painter = ui.ctx().layer_painter(layer).with_clip_rect(pane);
    let to_screen = |world_m: glam::Vec3| {
        let p = scale.camera.pixel_of(world_m, [w, h])?;
        Some(pane.min + egui::vec2(p.x, p.y) / pixels_per_point)
    };
    // (A snapshot's legend has a corner of its own, chosen clear of the paths.)
    crate::side_scale::paint(
        &painter,
        &to_screen,
        &scale.crossings,
        &mut Vec::new(),
        scale.lengths,
    );
}

/// The call close-up's verdict, large, in the top right corner of its pane.
fn headline_box(ui: &mut egui::Ui, index: usize, headline: &Headline, pixels_per_point: f32) {
    let [x, y, w, h] = headline.rect_px;
    let pane = egui::Rect::from_min_size(
        egui::pos2(x as f32, y as f32) / pixels_per_point,
        egui::vec2(w as f32, h as f32) / pixels_per_point,
    );
    let layer = egui::LayerId::new(
        egui::Order::Foreground,
        egui::Id::unique(("headline", index)),
    );
    let painter = ui.ctx().layer_painter(layer).with_clip_rect(pane);
    crate::call_headline::paint(
        &painter,
        pane,
        headline.result,
        headline.margin_mm,
        headline.lengths,
    );
}

/// The caption, white on a dark band along the foot of the picture, left aligned.
fn caption(ui: &mut egui::Ui, text: &str) {
    let screen = ui.ctx().content_rect();
    let layer = egui::LayerId::new(egui::Order::Foreground, egui::Id::unique("caption"));
    let painter = ui.ctx().layer_painter(layer);
    let galley = painter.layout_no_wrap(
        text.to_owned(),
        egui::FontId::proportional(16.0),
        egui::Color32::WHITE,
    );
    let band = egui::Rect::from_min_max(
        egui::pos2(screen.left(), screen.bottom() - galley.size().y - 12.0),
        screen.max,
    );
    painter.rect_filled(band, 0.0, egui::Color32::from_black_alpha(170));
    painter.galley(
        band.min + egui::vec2(10.0, 6.0),
        galley,
        egui::Color32::WHITE,
    );
}

/// A legend in a corner of its pane (top left unless that covers a ball or a bounce): a
/// swatch of each serve's colour, its name, surface and model, and its call with the margin.
fn legend_box(ui: &mut egui::Ui, index: usize, legend: &Legend, pixels_per_point: f32) {
    let [x, y, w, h] = legend.rect_px;
    let pane = egui::Rect::from_min_size(
        egui::pos2(x as f32, y as f32) / pixels_per_point,
        egui::vec2(w as f32, h as f32) / pixels_per_point,
    );
    let id = egui::Id::unique(("legend", index));
    // Its size from the first of the two layout passes.
    let size = ui.ctx().memory(|m| m.area_rect(id)).map(|r| r.size());
    let keep_clear: Vec<egui::Pos2> = legend
        .keep_clear_px
        .iter()
        .map(|[px, py]| egui::pos2(*px, *py) / pixels_per_point)
        .collect();
    let at = legend_corner(pane, size, &keep_clear);
    egui::Area::new(id)
        .fixed_pos(at)
        .interactable(false)
        // A snapshot is one still frame: no fade-in animation.
        .fade_in(false)
        .show(ui.ctx(), |ui| {
            // Text sized in pixels of the picture, not only in points: below 720 lines the
            // points shrink with the picture, and the legend would drop under 8 px a line.
            let points_for_px = |px: f32| px / pixels_per_point;
            let name_pt = 12.5f32.max(points_for_px(10.0));
            let detail_pt = 9.0f32.max(points_for_px(8.0));
            let swatch = egui::vec2(18.0, 6.0) * (name_pt / 12.5);
            egui::Frame::new()
                // Dark enough for the light sky of the receiver's and side views.
                .fill(Color32::from_black_alpha(205))
                .corner_radius(4.0)
                .inner_margin(egui::Margin::symmetric(8, 6))
                .show(ui, |ui| {
                    for row in &legend.rows {
                        let [r, g, b] = palette::srgb_bytes(row.colour_srgb);
                        ui.horizontal(|ui| {
                            let (rect, _) = ui.allocate_exact_size(swatch, egui::Sense::hover());
                            ui.painter()
                                .rect_filled(rect, 2.0, Color32::from_rgb(r, g, b));
                            ui.label(
                                RichText::new(&row.name)
                                    .size(name_pt)
                                    .strong()
                                    .color(Color32::WHITE),
                            );
                            let margin = row
                                .margin
                                .as_ref()
                                .map_or_else(String::new, |m| format!(" {m}"));
                            ui.label(
                                RichText::new(format!(
                                    "{} · {}{margin}",
                                    row.speed,
                                    row.call.split(' ').next().unwrap_or_default()
                                ))
                                .size(name_pt)
                                .color(Color32::from_gray(225)),
                            );
                        });
                        ui.label(
                            RichText::new(&row.detail)
                                .size(detail_pt)
                                .color(Color32::from_gray(205)),
                        );
                    }
                    if let Some(note) = &legend.note {
                        ui.label(
                            RichText::new(note)
                                .size(detail_pt)
                                .italics()
                                .color(Color32::from_gray(205)),
                        );
                    }
                });
        });
}

/// The input of one off-screen egui pass: `screen` (points) at `pixels_per_point`, the
/// device's texture limit, and the time (s); no events.
pub(super) fn still_input(
    screen: egui::Rect,
    max_texture_side_px: u32,
    pixels_per_point: f32,
    time_s: f64,
) -> egui::RawInput {
    let mut input = egui::RawInput {
        screen_rect: Some(screen),
        max_texture_side: Some(max_texture_side_px as usize),
        time: Some(time_s),
        ..Default::default()
    };
    input
        .viewports
        .entry(egui::ViewportId::ROOT)
        .or_default()
        .native_pixels_per_point = Some(pixels_per_point);
    input
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::ui::units::SpeedUnit;

    #[test]
    fn a_legend_moves_to_the_first_corner_that_covers_no_ball_or_bounce() {
        let pane = egui::Rect::from_min_size(egui::pos2(0.0, 0.0), egui::vec2(400.0, 300.0));
        let size = Some(egui::vec2(150.0, 60.0));
        // Nothing to keep clear, or the size not known yet: top left.
        assert_eq!(legend_corner(pane, size, &[]), egui::pos2(8.0, 8.0));
        assert_eq!(
            legend_corner(pane, None, &[egui::pos2(50.0, 30.0)]),
            egui::pos2(8.0, 8.0)
        );
        // A ball under the top-left box: top right.
        assert_eq!(
            legend_corner(pane, size, &[egui::pos2(50.0, 30.0)]),
            egui::pos2(242.0, 8.0)
        );
        // Balls under both top boxes: bottom left.
        let both = [egui::pos2(50.0, 30.0), egui::pos2(300.0, 40.0)];
        assert_eq!(legend_corner(pane, size, &both), egui::pos2(8.0, 232.0));
        // Just outside the box's 6-point margin does not count.
        assert_eq!(
            legend_corner(pane, size, &[egui::pos2(165.0, 30.0)]),
            egui::pos2(8.0, 8.0)
        );
    }

    #[test]
    fn legend_rows_give_speeds_in_the_unit_asked_for() {
        // The window exports in its own unit, the command line in km/h: the flat preset's
        // 190 km/h is 118.06 mph and 52.78 m/s.
        let flat = crate::serve_file::presets::serve("flat").unwrap();
        let simulated = super::super::simulate_serves(&[flat]).unwrap();
        let speed = |unit| ServeRow::of_serve(&simulated[0], unit).speed;
        assert_eq!(speed(SpeedUnit::Kmh), "190 km/h");
        assert_eq!(speed(SpeedUnit::Mph), "118 mph");
        assert_eq!(speed(SpeedUnit::Mps), "52.8 m/s");
    }
}
