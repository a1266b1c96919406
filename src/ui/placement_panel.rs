//! The placement panel: every serve of the list that the filter admits, as a dot where it
//! bounced on the service boxes (its tracked bounce for a real serve, else its simulated
//! one), coloured by speed or by first and second serve, with the count, the median speed and
//! the shares wide / body / T beneath. Hovering a dot names its serve; clicking it selects
//! that serve and shows it for replay. The same chart as `spinlab snapshot --placement`
//! ([`crate::charts::placement`]), drawn with egui.

use egui::{Color32, Pos2, Rect, Sense, Stroke, Vec2};
use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::UiState;
use crate::analysis::placement::{
    chart_fraction, Placed, ServeFilter, Summary, CHART_X_M, CHART_Y_M,
};
use crate::charts::placement::{chart_lines_m, dot_colour, dot_radius_px, ColourBy};
use crate::sim::SimResult;
use crate::tracking::CourtSide;

/// What the panel remembers.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlacementState {
    /// The panel is shown.
    pub open: bool,
    /// What a dot's colour says.
    pub colour_by: ColourBy,
}

/// The serves the panel places: those `filter` admits with a bounce, tracked or simulated.
pub fn placed(state: &UiState, results: Option<&SimResult>) -> Vec<Placed> {
    state
        .serves
        .iter()
        .enumerate()
        .filter(|(_, s)| state.filter.admits(s.tracked.as_ref()))
        .filter_map(|(i, s)| {
            let simulated = results
                .and_then(|r| r.serves.get(i))
                .and_then(|r| r.trajectory.as_ref().ok())
                .and_then(|t| t.first_bounce())
                .map(|b| b.position_m.truncate());
            Placed::of_serve(i, s.tracked.as_ref(), simulated, s.speed_mps)
        })
        .collect()
}

/// The servers of the list's tracked serves, sorted, each once.
pub fn servers(serves: &[super::ServeEdit]) -> Vec<String> {
    let mut servers: Vec<String> = serves
        .iter()
        .filter_map(|s| s.tracked.as_ref()?.server.clone())
        .collect();
    servers.sort();
    servers.dedup();
    servers
}

/// The filter's choices (server, serve number, side) in one row; shared by this panel and the
/// serve list. The servers are listed from `serves` only while the box is open (a match's
/// 600 serves need not be sorted every frame).
pub fn filter_row(ui: &mut egui::Ui, filter: &mut ServeFilter, serves: &[super::ServeEdit]) {
    ui.horizontal_wrapped(|ui| {
        let shown = filter
            .server
            .clone()
            .unwrap_or_else(|| "every server".into());
        egui::ComboBox::from_id_salt("filter server")
            .selected_text(shown)
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut filter.server, None, "every server");
                for server in &servers(serves) {
                    ui.selectable_value(&mut filter.server, Some(server.clone()), server);
                }
            });
        for (label, number) in [("1st & 2nd", None), ("1st", Some(1)), ("2nd", Some(2))] {
            ui.selectable_value(&mut filter.serve_number, number, label);
        }
        ui.separator();
        for (label, side) in [
            ("both", None),
            ("deuce", Some(CourtSide::Deuce)),
            ("ad", Some(CourtSide::Ad)),
        ] {
            ui.selectable_value(&mut filter.side, side, label);
        }
    });
}

/// The panel, as a floating window while `state` has it open.
pub fn placement_window(ctx: &egui::Context, state: &mut UiState, results: Option<&SimResult>) {
    if !state.placement.open {
        return;
    }
    let mut open = true;
    egui::Window::new("Placement")
        .open(&mut open)
        .default_width(360.0)
        .default_pos(egui::pos2(340.0, 90.0))
        .show(ctx, |ui| placement_ui(ui, state, results));
    state.placement.open &= open;
}

/// The panel's contents: filters, colour choice, chart, summary.
pub fn placement_ui(ui: &mut egui::Ui, state: &mut UiState, results: Option<&SimResult>) {
    filter_row(ui, &mut state.filter, &state.serves);
    ui.horizontal(|ui| {
        ui.label("Colour by");
        ui.selectable_value(&mut state.placement.colour_by, ColourBy::Speed, "speed");
        ui.selectable_value(
            &mut state.placement.colour_by,
            ColourBy::ServeNumber,
            "1st / 2nd",
        );
    });
    let placed = placed(state, results);
    let width = ui.available_width().clamp(200.0, 600.0);
    let aspect = ((CHART_Y_M.1 - CHART_Y_M.0) / (CHART_X_M.1 - CHART_X_M.0)) as f32;
    let (rect, response) = ui.allocate_exact_size(Vec2::new(width, width * aspect), Sense::click());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, "placement chart"));
    let to_screen = |p: DVec2| dot_position(rect, p);
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 0.0, Color32::from_rgb(58, 95, 138));
    for (a, b) in chart_lines_m() {
        painter.line_segment(
            [to_screen(a), to_screen(b)],
            Stroke::new(2.0, Color32::WHITE),
        );
    }
    let r = dot_radius_px(f64::from(rect.width())) as f32;
    let mut nearest: Option<(f32, &Placed)> = None;
    let pointer = response.hover_pos();
    for p in &placed {
        let at = to_screen(p.bounce_m);
        let [red, green, blue] = dot_colour(p, state.placement.colour_by);
        let selected = p.index == state.selected;
        let ring = if selected {
            Stroke::new(2.5, Color32::WHITE)
        } else {
            Stroke::new(1.0, Color32::BLACK)
        };
        painter.circle(at, r, Color32::from_rgb(red, green, blue), ring);
        if let Some(pointer) = pointer {
            let d = pointer.distance(at);
            if d <= r + 3.0 && nearest.is_none_or(|(best, _)| d < best) {
                nearest = Some((d, p));
            }
        }
    }
    if let Some((_, p)) = nearest {
        let name = state.serves.get(p.index).map_or("", |s| s.name.as_str());
        response.clone().on_hover_text(format!(
            "{name}: {:.0} km/h, bounce ({:.2}, {:.2}) m (click to replay)",
            p.speed_mps * 3.6,
            p.bounce_m.x,
            p.bounce_m.y
        ));
        if response.clicked() {
            select_for_replay(state, p.index);
        }
    }
    let summary = Summary::of(&placed);
    let median = summary
        .median_speed_mps
        .map_or("-".into(), |v| format!("{:.0} km/h", v * 3.6));
    ui.label(format!("{} serves, median speed {median}", summary.count));
    ui.label(summary.box_line(CourtSide::Deuce));
    ui.label(summary.box_line(CourtSide::Ad));
}

/// Selects serve `index` and shows it, so it is replayed (the others stay as they were).
pub fn select_for_replay(state: &mut UiState, index: usize) {
    if let Some(serve) = state.serves.get_mut(index) {
        serve.visible = true;
        state.selected = index;
    }
}

/// Where a bounce at `bounce_m` is in a chart drawn in `rect`.
pub fn dot_position(rect: Rect, bounce_m: DVec2) -> Pos2 {
    let f = chart_fraction(bounce_m);
    rect.min + Vec2::new(f.x as f32 * rect.width(), f.y as f32 * rect.height())
}
