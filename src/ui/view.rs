//! The 3D view in the middle of the window: shows the texture the app drew (one view of every
//! visible serve, or split panes of one serve each), turns mouse input into camera moves
//! (left-drag orbit, right- or shift-drag pan, wheel zoom, double-click reset, Ctrl + click
//! or a click in aim mode aims the selected serve at that court point; in the pane
//! under the pointer, which moves every pane while the cameras are linked), and draws the
//! overlays that are text or arrows rather than scene: a legend per pane, the spin axis on
//! the selected ball and the line call at the bounce.

use egui::{Align2, Color32, FontId, Pos2, Rect, Sense, Stroke, Ui};
use glam::Vec3;

use crate::render::{pane_rects_px, Camera, ViewName};

use super::command::{Command, Commands};
use super::readouts::{verdict_colour, verdict_text};
use super::view_state::{Seen, ViewState};
use super::{PaneRequest, UiState, ViewImage, ViewRequest};

/// Length of the spin-axis arrow (m in the world; the ball is drawn 0.1 m in radius).
pub const SPIN_ARROW_M: f32 = 0.6;

/// Draws the view filling `ui`'s space, moving `shown`'s cameras by the mouse (an aim asks in
/// `commands`); returns what the app must draw into its texture.
pub fn view_ui(
    ui: &mut Ui,
    state: &UiState,
    shown: &mut ViewState,
    image: ViewImage,
    commands: &mut Commands,
) -> ViewRequest {
    let rect = ui.available_rect_before_wrap();
    let response = ui.allocate_rect(rect, Sense::click_and_drag());
    let ppp = ui.ctx().pixels_per_point();
    let size_px = [
        ((rect.width() * ppp).round() as u32).max(1),
        ((rect.height() * ppp).round() as u32).max(1),
    ];

    let groups = state.pane_groups();
    let rects_px = pane_rects_px([0, 0, size_px[0], size_px[1]], groups.len());
    // The pane under the pointer takes the mouse.
    let pane_rect = |r: [u32; 4]| {
        Rect::from_min_size(
            rect.min + egui::vec2(r[0] as f32, r[1] as f32) / ppp,
            egui::vec2(r[2] as f32, r[3] as f32) / ppp,
        )
    };
    let pointer = response.interact_pointer_pos().or(response.hover_pos());
    let active = pointer
        .and_then(|p| rects_px.iter().position(|r| pane_rect(*r).contains(p)))
        .unwrap_or(0);
    let active_size = [rects_px[active][2], rects_px[active][3]];
    camera_input(
        ui,
        (state, &mut *shown),
        &response,
        (pane_rect(rects_px[active]), active_size, active),
        commands,
    );
    let shown = &*shown;
    let seen = Seen { state, shown };

    let painter = ui.painter_at(rect);
    match image.texture {
        _ if image.drawn_beneath => {}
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
    let time_s = state.playback.time_s;
    let mut panes = Vec::with_capacity(groups.len());
    for (index, (group, r)) in groups.iter().zip(&rects_px).enumerate() {
        let camera = shown.pane_camera(&state.compare, index);
        let area = pane_rect(*r);
        let pane_size = [r[2], r[3]];
        let to_screen = |world_m: Vec3| -> Option<Pos2> {
            let p = camera.pixel_of(world_m, pane_size)?;
            Some(area.min + egui::vec2(p.x, p.y) / ppp)
        };
        let pane_painter = painter.with_clip_rect(area);
        // In split each pane labels its own serve; the overlay labels each of its serves
        // (placed clear of each other), or only the selected one when there are more than
        // a few (a whole match would bury the court in labels).
        let labelled: Vec<usize> = if groups.len() > 1 || group.len() <= MAX_OVERLAY_CALL_LABELS {
            group.clone()
        } else {
            group
                .iter()
                .copied()
                .filter(|&i| i == state.selected)
                .collect()
        };
        // The legend first; each label then takes a place clear of what is already there
        // (the legend, the balls and the bounce marks, the labels before it), inside the pane.
        let mut taken: Vec<Rect> = legend(&pane_painter, seen, area, group)
            .into_iter()
            .collect();
        taken.extend(balls_and_marks(seen, group, &to_screen, time_s));
        if shown.pane_view(&state.compare, index) == Some(ViewName::Side) {
            let marks: Vec<crate::side_scale::CrossingMark> = group
                .iter()
                .filter_map(|&i| {
                    let colour = seen.state.serves.get(i)?.colour_srgb;
                    crate::side_scale::CrossingMark::of(seen.trajectory(i)?, colour)
                })
                .collect();
            crate::side_scale::paint(
                &pane_painter,
                &to_screen,
                &marks,
                &mut taken,
                seen.state.units.lengths(),
            );
        }
        if shown.pane_view(&state.compare, index) == Some(ViewName::Call) {
            // The close-up's own verdict; the small label and the spin arrow (0.6 m long)
            // would cover the mark it is about.
            close_up_headline(&pane_painter, seen, area, group);
        } else {
            call_labels(
                &pane_painter,
                seen,
                &to_screen,
                &camera,
                &labelled,
                &mut taken,
            );
            if group.contains(&state.selected) {
                spin_arrow(&pane_painter, seen, &to_screen, time_s, &taken);
            }
        }
        panes.push(PaneRequest {
            viewport_px: *r,
            camera,
            serves: group.clone(),
        });
    }
    if shown.results.is_none() {
        painter.text(
            rect.center(),
            Align2::CENTER_CENTER,
            "simulating…",
            FontId::proportional(16.0),
            Color32::WHITE,
        );
    } else if state.visible().is_empty() {
        painter.text(
            rect.center(),
            Align2::CENTER_CENTER,
            "every serve is hidden: tick one in the serve list",
            FontId::proportional(16.0),
            Color32::WHITE,
        );
    }
    ViewRequest {
        size_px,
        origin_px: [
            (rect.min.x * ppp).round().max(0.0) as u32,
            (rect.min.y * ppp).round().max(0.0) as u32,
        ],
        camera: panes.first().map_or(shown.rig.camera(), |p| p.camera),
        time_s,
        panes,
    }
}

/// The pane's serves in the top left corner: a swatch of each colour, the name, the court and
/// model, and the call.
fn legend(painter: &egui::Painter, seen: Seen<'_>, area: Rect, group: &[usize]) -> Option<Rect> {
    if group.is_empty() {
        return None;
    }
    let font = FontId::proportional(13.0);
    let mut lines = Vec::new();
    for &i in group {
        let serve = &seen.state.serves[i];
        let call = seen.trajectory(i).map_or(String::new(), |t| {
            let margin = t.call.margin_mm.map_or(String::new(), |m| {
                format!(" {}", seen.state.units.lengths().margin(m))
            });
            format!("  {}{margin}", verdict_text(t.call.result))
        });
        let model = if serve.seed_stepping {
            "seed"
        } else {
            "validated"
        };
        let text = format!(
            "{}  ({}, {model}){call}",
            serve.name,
            serve.conditions.surface.name()
        );
        lines.push((
            Some(i),
            painter.layout_no_wrap(text, font.clone(), Color32::WHITE),
        ));
    }
    if let Some(text) = court_note(seen.state, group) {
        lines.push((
            None,
            painter.layout_no_wrap(text, font.clone(), Color32::LIGHT_GRAY),
        ));
    }
    let width = lines.iter().map(|(_, g)| g.size().x).fold(0.0, f32::max) + 30.0;
    let height = lines.iter().map(|(_, g)| g.size().y + 2.0).sum::<f32>() + 8.0;
    let origin = area.min + egui::vec2(8.0, 8.0);
    let frame = Rect::from_min_size(origin, egui::vec2(width, height));
    painter.rect_filled(frame, 4.0, Color32::from_black_alpha(160));
    let mut y = origin.y + 4.0;
    for (i, galley) in lines {
        let h = galley.size().y;
        if let Some(i) = i {
            let swatch = Rect::from_min_size(
                Pos2::new(origin.x + 6.0, y + h / 2.0 - 3.0),
                egui::vec2(14.0, 6.0),
            );
            painter.rect_filled(swatch, 2.0, seen.colour_of(i));
        }
        painter.galley(Pos2::new(origin.x + 24.0, y), galley, Color32::WHITE);
        y += h + 2.0;
    }
    Some(frame)
}

/// The legend's line on whose court a pane draws ([`crate::compose::court_note`]).
fn court_note(state: &super::UiState, group: &[usize]) -> Option<String> {
    let court = state.court_serve(group)?;
    let owner = state.serves.get(court)?;
    crate::compose::court_note(
        group,
        court,
        |i| state.surface_look(i),
        owner.conditions.surface.name(),
        &owner.name,
    )
}

/// Half the side of the square a label keeps clear around a ball or a bounce mark (points):
/// the drawn ball at broadcast zoom is some 6 points across, its mark smaller.
const KEEP_CLEAR_PT: f32 = 7.0;

/// Squares around the balls of `group` at `time_s` and their first bounces' marks once made,
/// which no label may cover.
fn balls_and_marks(
    seen: Seen<'_>,
    group: &[usize],
    to_screen: &dyn Fn(Vec3) -> Option<Pos2>,
    time_s: f64,
) -> Vec<Rect> {
    let mut points = Vec::new();
    for &i in group {
        let Some(trajectory) = seen.trajectory(i) else {
            continue;
        };
        if let Some(state) = trajectory.state_at(time_s) {
            points.push(state.position_m.as_vec3());
        }
        if let Some(bounce) = trajectory.first_bounce().filter(|b| b.t_s <= time_s) {
            points.push(bounce.position_m.as_vec3());
        }
    }
    points
        .into_iter()
        .filter_map(to_screen)
        .map(|c| Rect::from_center_size(c, egui::Vec2::splat(2.0 * KEEP_CLEAR_PT)))
        .collect()
}

/// Where a label of `rect` goes: inside `clip`, clear of every one of `taken` (the legend, the
/// other labels): where it is if that is clear, else the nearest clear place just above one of
/// them, else the nearest just below one (moving off one rect could land it on another, as
/// the spin label between a pane's legend and the call label below it did).
fn placed(rect: Rect, taken: &[Rect], clip: Rect) -> Rect {
    let inside = |r: Rect| {
        let dx = (clip.min.x - r.min.x).max(0.0) + (clip.max.x - r.max.x).min(0.0);
        let dy = (clip.min.y - r.min.y).max(0.0) + (clip.max.y - r.max.y).min(0.0);
        r.translate(egui::vec2(dx, dy))
    };
    let clear = |r: &Rect| !taken.iter().any(|t| t.intersects(*r));
    let start = inside(rect);
    if clear(&start) {
        return start;
    }
    let shifted = |dy: f32| inside(start.translate(egui::vec2(0.0, dy)));
    let nearest = |candidates: Vec<Rect>| {
        candidates.into_iter().filter(clear).min_by(|a, b| {
            (a.min.y - start.min.y)
                .abs()
                .total_cmp(&(b.min.y - start.min.y).abs())
        })
    };
    let above = taken.iter().map(|t| shifted(t.min.y - 2.0 - start.max.y));
    let below = taken.iter().map(|t| shifted(t.max.y + 2.0 - start.min.y));
    let above: Vec<Rect> = above.filter(|r| r.min.y <= start.min.y).collect();
    let below: Vec<Rect> = below.filter(|r| r.min.y >= start.min.y).collect();
    nearest(above).or_else(|| nearest(below)).unwrap_or(start)
}

/// Moves the camera of pane `pane` (at `rect`, `size_px` in pixels) by this frame's mouse
/// input; a click that aims asks in `commands`.
fn camera_input(
    ui: &Ui,
    (state, shown): (&UiState, &mut ViewState),
    response: &egui::Response,
    (rect, size_px, pane): (Rect, [u32; 2], usize),
    commands: &mut Commands,
) {
    let shift = ui.input(|i| i.modifiers.shift);
    let delta = response.drag_delta();
    // The paths' points only for a double click's broadcast view (they are many).
    let points = response.double_clicked().then(|| {
        Seen {
            state,
            shown: &*shown,
        }
        .path_points_m()
    });
    let rig = shown.rig_of_pane(&state.compare, pane);
    if response.dragged_by(egui::PointerButton::Secondary)
        || response.dragged_by(egui::PointerButton::Middle)
        || (response.dragged_by(egui::PointerButton::Primary) && shift)
    {
        rig.pan([delta.x, delta.y], rect.height());
    } else if response.dragged_by(egui::PointerButton::Primary) {
        rig.orbit([delta.x, delta.y]);
    }
    if response.hovered() {
        let scroll = ui.input(|i| i.smooth_scroll_delta.y);
        if scroll.abs() > 0.0 {
            // A wheel notch is about 50 points of scroll.
            rig.zoom(scroll / 50.0);
        }
    }
    if let Some(points) = points {
        rig.go_to(ViewName::Broadcast, &points, size_px);
    }
    // Click-to-aim: in aim mode, or with Ctrl (Cmd) held, a click on the court aims the
    // selected serve's first bounce there.
    let command = ui.input(|i| i.modifiers.command);
    if response.clicked() && (shown.aim_mode || command) {
        if let Some(pointer) = response.interact_pointer_pos() {
            let ppp = ui.ctx().pixels_per_point();
            let pixel = (pointer - rect.min) * ppp;
            let camera = shown.pane_camera(&state.compare, pane);
            match camera.court_point_of(glam::Vec2::new(pixel.x, pixel.y), size_px) {
                Some(p) => commands.push(Command::AimAt(glam::DVec2::new(
                    f64::from(p.x),
                    f64::from(p.y),
                ))),
                None => commands.say("click on the court to aim there"),
            }
        }
    }
}

/// The call close-up's verdict for the pane's serve (its court's), large, in the pane's top
/// right corner, as the snapshot draws it.
fn close_up_headline(painter: &egui::Painter, seen: Seen<'_>, area: Rect, group: &[usize]) {
    let Some(focus) = seen
        .state
        .court_serve(group)
        .and_then(|i| seen.trajectory(i))
        .and_then(crate::render::CallFocus::of)
    else {
        return;
    };
    crate::call_headline::paint(
        painter,
        area,
        focus.result,
        focus.margin_mm,
        seen.state.units.lengths(),
    );
}

/// The most serves of an overlay that each get their call label.
const MAX_OVERLAY_CALL_LABELS: usize = 8;

/// "IN +35 mm" above each of `serves`' first bounce that is in the pane, outlined in its
/// trail colour.
fn call_labels(
    painter: &egui::Painter,
    seen: Seen<'_>,
    to_screen: &dyn Fn(Vec3) -> Option<Pos2>,
    camera: &Camera,
    serves: &[usize],
    taken: &mut Vec<Rect>,
) {
    let t_s = seen.state.playback.time_s;
    for (i, trajectory) in seen.trajectories() {
        if !serves.contains(&i) {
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
        // A bounce outside the pane gets no label (pulled into the pane it would stand
        // where its bounce is not).
        let Some(pos) = to_screen(at).filter(|p| painter.clip_rect().contains(*p)) else {
            continue;
        };
        let call = &trajectory.call;
        let text = match call.margin_mm {
            Some(m) => crate::compose::verdict_line(call.result, m, seen.state.units.lengths()),
            None => verdict_text(call.result).to_string(),
        };
        let anchor = pos + egui::vec2(0.0, -14.0);
        let galley = painter.layout_no_wrap(text, FontId::proportional(14.0), Color32::WHITE);
        let box_rect = Align2::CENTER_BOTTOM
            .anchor_size(anchor, galley.size())
            .expand2(egui::vec2(5.0, 2.0));
        let box_rect = placed(box_rect, taken, painter.clip_rect());
        taken.push(box_rect);
        painter.rect_filled(box_rect, 3.0, verdict_colour(call.result));
        painter.rect_stroke(
            box_rect,
            3.0,
            Stroke::new(1.5, seen.colour_of(i)),
            egui::StrokeKind::Outside,
        );
        painter.galley(box_rect.min + egui::vec2(5.0, 2.0), galley, Color32::WHITE);
    }
}

/// The spin axis of the selected ball at the playback time, as an arrow through its centre
/// (right-hand rule: the ball turns counter-clockwise seen from the arrow's tip).
fn spin_arrow(
    painter: &egui::Painter,
    seen: Seen<'_>,
    to_screen: &dyn Fn(Vec3) -> Option<Pos2>,
    time_s: f64,
    taken: &[Rect],
) {
    let selected = seen.state.selected;
    let (centre, spin) = match seen.trajectory(selected).and_then(|t| t.state_at(time_s)) {
        Some(s) => (s.position_m.as_vec3(), s.spin_rad_s.as_vec3()),
        None => match seen.state.serves.get(selected) {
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
    // Nothing for a ball that has left the pane: its label would stand where the ball is not.
    let in_pane = to_screen(centre).is_some_and(|p| painter.clip_rect().contains(p));
    if axis == Vec3::ZERO || !in_pane {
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
    let galley = painter.layout_no_wrap(
        format!("spin axis {rpm:.0} rpm"),
        FontId::proportional(12.0),
        Color32::WHITE,
    );
    let rect = Align2::CENTER_BOTTOM.anchor_size(tip + egui::vec2(0.0, -10.0), galley.size());
    let rect = placed(rect, taken, painter.clip_rect());
    painter.galley(rect.min, galley, Color32::WHITE);
}

#[cfg(test)]
mod placement_tests {
    use super::placed;
    use egui::{pos2, Rect};

    #[test]
    fn a_label_moves_clear_of_others_and_stays_in_its_pane() {
        let clip = Rect::from_min_max(pos2(0.0, 0.0), pos2(400.0, 300.0));
        let call = Rect::from_min_max(pos2(100.0, 100.0), pos2(200.0, 120.0));
        // Over the call label: moved to end 2 px above it.
        let spin = Rect::from_min_max(pos2(120.0, 110.0), pos2(220.0, 124.0));
        let moved = placed(spin, &[call], clip);
        assert_eq!(
            moved,
            Rect::from_min_max(pos2(120.0, 84.0), pos2(220.0, 98.0))
        );
        // No room above (the pane's top): below it instead.
        let high = Rect::from_min_max(pos2(100.0, 0.0), pos2(200.0, 20.0));
        let spin = Rect::from_min_max(pos2(120.0, 5.0), pos2(220.0, 19.0));
        let moved = placed(spin, &[high], clip);
        assert_eq!(moved.min.y, 22.0);
        // Past the pane's right edge: pulled in whole.
        let edge = Rect::from_min_max(pos2(380.0, 50.0), pos2(450.0, 64.0));
        assert_eq!(placed(edge, &[], clip).max.x, 400.0);
        // Between a legend at the pane's top and a call label just below it: above the call
        // label is the legend, so below the call label (it used to end on the legend).
        let legend = Rect::from_min_max(pos2(0.0, 0.0), pos2(150.0, 25.0));
        let call = Rect::from_min_max(pos2(100.0, 27.0), pos2(200.0, 47.0));
        let spin = Rect::from_min_max(pos2(120.0, 30.0), pos2(220.0, 44.0));
        let moved = placed(spin, &[legend, call], clip);
        assert!(
            !moved.intersects(legend) && !moved.intersects(call),
            "{moved:?}"
        );
        assert_eq!(moved.min.y, 49.0);
    }
}

#[cfg(test)]
mod court_note_tests {
    use super::court_note;
    use crate::ui::UiState;

    #[test]
    fn the_legend_says_whose_court_is_drawn_only_where_surfaces_differ() {
        let mut state = UiState::default();
        let mut kick = state.serves[0].clone();
        kick.name = "kick".into();
        state.serves.push(kick);
        assert_eq!(court_note(&state, &[0, 1]), None, "both on hard");
        state.serves[1].conditions.surface = crate::physics::surface::SurfacePreset::Clay;
        state.selected = 1;
        assert_eq!(
            court_note(&state, &[0, 1]).as_deref(),
            Some("court drawn: clay, kick's (each serve bounces on its own)")
        );
        // A pane without the selected serve draws its first serve's court.
        assert_eq!(court_note(&state, &[0]), None);
        state.selected = 0;
        assert_eq!(
            court_note(&state, &[0, 1]).as_deref(),
            Some("court drawn: hard, flat's (each serve bounces on its own)")
        );
    }
}
