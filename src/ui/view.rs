//! The 3D view in the middle of the window: shows the texture the app drew, turns mouse
//! input into camera moves (left-drag orbit, right- or shift-drag pan, wheel zoom,
//! double-click reset), and draws the overlays that are text or arrows rather than scene:
//! the spin axis on the selected ball and the line call at each bounce.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Ui};
use glam::Vec3;

use crate::render::{Camera, ViewName};

use super::readouts::{verdict_colour, verdict_text};
use super::{SpinLabUi, ViewImage, ViewRequest};

/// Length of the spin-axis arrow (m in the world; the ball is drawn 0.1 m in radius).
pub const SPIN_ARROW_M: f32 = 0.6;

/// Draws the view filling `ui`'s space; returns what the app must draw into its texture.
pub fn view_ui(ui: &mut Ui, app: &mut SpinLabUi, image: ViewImage) -> ViewRequest {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        ((rect.width() * ppp).round() as u32).max(1),
        ((rect.height() * ppp).round() as u32).max(1),
    ];

    camera_input(ui, app, &response, rect, size_px);

    let painter = ui.painter_at(rect);
    match image.texture {
        Some(texture) => {
            painter.image(
                texture,
                rect,
                Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0)),
                Color32::WHITE,
            );
        }
        None => {
            painter.rect_filled(rect, 0.0, Color32::from_rgb(0x3A, 0x5F, 0x8A));
        }
    }
    let camera = app.rig.camera();
    let time_s = app.state.playback.time_s;
    let to_screen = |world_m: Vec3| -> Option<Pos2> {
        let p = camera.pixel_of(world_m, size_px)?;
        Some(rect.min + egui::vec2(p.x, p.y) / ppp)
    };
    call_labels(&painter, app, &to_screen, &camera);
    spin_arrow(&painter, app, &to_screen, time_s);
    if app.results.is_none() {
        painter.text(
            rect.center(),
            Align2::CENTER_CENTER,
            "simulating…",
            FontId::proportional(16.0),
            Color32::WHITE,
        );
    }
    ViewRequest {
        size_px,
        camera,
        time_s,
    }
}

fn camera_input(
    ui: &Ui,
    app: &mut SpinLabUi,
    response: &egui::Response,
    rect: Rect,
    size_px: [u32; 2],
) {
    let shift = ui.input(|i| i.modifiers.shift);
    let delta = response.drag_delta();
    if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
        || (response.dragged_by(egui::PointerButton::Primary) && shift)
    {
        app.rig.pan([delta.x, delta.y], rect.height());
    } else if response.dragged_by(egui::PointerButton::Primary) {
        app.rig.orbit([delta.x, delta.y]);
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll.abs() > 0.0 {
            // A wheel notch is about 50 points of scroll.
            app.rig.zoom(scroll / 50.0);
        }
    }
    if response.double_clicked() {
        let points = app.path_points_m();
        app.rig.go_to(ViewName::Broadcast, &points, size_px);
    }
}

/// "IN +35 mm" above the selected serve's first bounce, outlined in its trail colour (one
/// label only: several would cover each other where serves land close together).
fn call_labels(
    painter: &egui::Painter,
    app: &SpinLabUi,
    to_screen: &dyn Fn(Vec3) -> Option<Pos2>,
    camera: &Camera,
) {
    let t_s = app.state.playback.time_s;
    for (i, trajectory) in app.trajectories() {
        if i != app.state.selected {
            continue;
        }
        let Some(bounce) = trajectory.first_bounce() else {
            continue;
        };
        if t_s < bounce.t_s {
            continue;
        }
        let at = bounce.position_m.as_vec3() * Vec3::new(1.0, 1.0, 0.0);
        if (at - camera.eye_m).dot(camera.forward()) <= 0.0 {
            continue;
        }
        let Some(pos) = to_screen(at) else { continue };
        let call = &trajectory.call;
        let text = match call.margin_mm {
            Some(m) => format!("{} {m:+.0} mm", verdict_text(call.result)),
            None => verdict_text(call.result).to_string(),
        };
        let anchor = pos + egui::vec2(0.0, -14.0);
        let galley = painter.layout_no_wrap(text, FontId::proportional(14.0), Color32::WHITE);
        let box_rect = Align2::CENTER_BOTTOM
            .anchor_size(anchor, galley.size())
            .expand2(egui::vec2(5.0, 2.0));
        painter.rect_filled(box_rect, 3.0, verdict_colour(call.result));
        painter.rect_stroke(
            box_rect,
            3.0,
            Stroke::new(1.5, SpinLabUi::colour(i)),
            egui::StrokeKind::Outside,
        );
        painter.galley(box_rect.min + egui::vec2(5.0, 2.0), galley, Color32::WHITE);
    }
}

/// The spin axis of the selected ball at the playback time, as an arrow through its centre
/// (right-hand rule: the ball turns counter-clockwise seen from the arrow's tip).
fn spin_arrow(
    painter: &egui::Painter,
    app: &SpinLabUi,
    to_screen: &dyn Fn(Vec3) -> Option<Pos2>,
    time_s: f64,
) {
    let selected = app.state.selected;
    let (centre, spin) = match app.trajectory(selected).and_then(|t| t.state_at(time_s)) {
        Some(s) => (s.position_m.as_vec3(), s.spin_rad_s.as_vec3()),
        None => match app.state.serves.get(selected) {
            Some(serve) => (
                Vec3::new(
                    serve.lateral_m as f32,
                    serve.forward_m as f32,
                    serve.contact_height_m as f32,
                ),
                serve.spin_vector_rad_s().as_vec3(),
            ),
            None => return,
        },
    };
    let axis = spin.normalize_or_zero();
    if axis == Vec3::ZERO {
        return;
    }
    let (Some(tail), Some(tip)) = (
        to_screen(centre + axis * 0.12),
        to_screen(centre + axis * SPIN_ARROW_M),
    ) else {
        return;
    };
    let stroke = Stroke::new(2.5, Color32::from_rgb(0xF0, 0xE4, 0x42));
    painter.line_segment(
        [tail, tip],
        Stroke::new(5.0, Color32::from_black_alpha(140)),
    );
    painter.arrow(tail, tip - tail, stroke);
    let rpm = crate::physics::units::rad_s_to_rpm(f64::from(spin.length()));
    painter.text(
        tip + egui::vec2(0.0, -10.0),
        Align2::CENTER_BOTTOM,
        format!("spin axis {rpm:.0} rpm"),
        FontId::proportional(12.0),
        Color32::WHITE,
    );
}
