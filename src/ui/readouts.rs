//! The readouts beside the view: launch, net, flight, the line call (as a line-calling
//! replay shows it) and the bounce of the selected serve.

use egui::{Color32, RichText, Ui};
use glam::DVec3;

use crate::physics::units::rad_s_to_rpm;
use crate::physics::{CallResult, NetOutcome, Trajectory};

use super::view_state::Seen;
use super::SpeedUnit;
use crate::lengths::LengthUnits;

/// The call as a replay graphic writes it: "IN", "OUT" or "NET".
pub fn verdict_text(result: CallResult) -> &'static str {
    crate::compose::verdict(result).0
}

/// Colour of a verdict: green in, red out or net (the Hawk-Eye convention, with the
/// Okabe–Ito bluish green and vermillion so colour-blind viewers tell them apart).
pub fn verdict_colour(result: CallResult) -> Color32 {
    let [r, g, b] = crate::compose::verdict(result).1;
    Color32::from_rgb(r, g, b)
}

/// The call line: "out (long), deuce box, -0.12 m beyond the service line", or for a ball in
/// "in, deuce box, +0.40 m inside the centre line; service line +0.69 m" (the line a coach
/// asks about is given even when another is nearer).
pub fn call_text(trajectory: &Trajectory, lengths: LengthUnits) -> String {
    let call = &trajectory.call;
    let mut text = call.result.name().to_string();
    if let Some(miss) = call.miss {
        text += &format!(" ({})", miss.words());
    }
    text += &format!(", {} box", call.box_side.name());
    if let Some(margin) = call.margin_mm {
        text += &format!(", {}", lengths.margin(margin));
        if let Some(line) = call.line {
            text += &format!(" {}", line_words(margin, line));
        }
    }
    if call.line != Some(crate::physics::CallLine::ServiceLine) {
        if let Some(deep) = call.service_line_mm {
            text += &format!("; service line {}", lengths.margin(deep));
        }
    }
    text
}

/// "inside the centre line", "beyond the service line", "short of the net".
pub fn line_words(margin_mm: f64, line: crate::physics::CallLine) -> String {
    let how = match line {
        crate::physics::CallLine::Net => "short of",
        _ if margin_mm >= 0.0 => "inside",
        _ => "beyond",
    };
    format!("{how} the {}", line.words())
}

/// The rows comparing a path with what was tracked of its serve: each tracked point, the
/// model's value beside the tracked one ("model 1.02 m, tracked 1.14 m").
pub fn tracked_rows(
    trajectory: &Trajectory,
    tracked: &crate::tracking::TrackedServe,
    lengths: LengthUnits,
) -> Vec<(&'static str, String)> {
    let r = crate::analysis::fit::residuals_at(tracked, trajectory);
    let (h, at) = (
        |m: f64| lengths.height(m),
        |m: f64| lengths.position(m, false),
    );
    let mut rows = Vec::new();
    if let (Some(d), Some(t)) = (r.net_m, tracked.net_m) {
        rows.push((
            "Net crossing",
            format!(
                "height: model {}, tracked {}; across {}",
                h(t.z + d.y),
                h(t.z),
                lengths.margin(d.x * 1e3)
            ),
        ));
    }
    if let (Some(d), Some(t)) = (r.bounce_m, tracked.bounce_m) {
        rows.push((
            "Bounce",
            format!(
                "model ({}, {}), tracked ({}, {}): {} apart",
                at(t.x + d.x),
                at(t.y + d.y),
                at(t.x),
                at(t.y),
                lengths.margin(d.length() * 1e3).trim_start_matches('+')
            ),
        ));
    }
    if let (Some(d), Some(t)) = (r.return_m, tracked.return_m) {
        rows.push((
            "Return contact",
            format!(
                "height: model {}, tracked {}; across: model {}, tracked {}",
                h(t.z + d.y),
                h(t.z),
                at(t.x + d.x),
                at(t.x)
            ),
        ));
    } else if tracked.return_m.is_none() {
        rows.push(("Return contact", "not returned (none tracked)".into()));
    }
    rows
}

/// The rows of readouts for one trajectory: (label, value).
pub fn readout_rows(trajectory: &Trajectory, units: SpeedUnit) -> Vec<(&'static str, String)> {
    let lengths = units.lengths();
    let mut rows = Vec::new();
    if let Some(first) = trajectory.samples.first() {
        let v = first.velocity_mps;
        let angle = v.z.atan2(v.truncate().length()).to_degrees();
        rows.push(("Launch speed", units.format(v.length())));
        rows.push(("Launch angle", format!("{angle:+.1}°")));
    }
    let bounced_short = trajectory.net.is_some() && trajectory.serve_net().is_none();
    let net = match trajectory.serve_net() {
        _ if bounced_short => "bounced before the net".to_string(),
        Some(net) => match (net.outcome, net.clearance_m) {
            (NetOutcome::Clear, Some(c)) => format!("{} over the cord", lengths.clearance(c)),
            (NetOutcome::Net, _) => "into the net".to_string(),
            (NetOutcome::Post, _) => "hit the post".to_string(),
            (_, _) => "outside the posts".to_string(),
        },
        None => "did not reach the net".to_string(),
    };
    rows.push(("Net clearance", net));
    if let Some(t) = trajectory.flight_time_s() {
        rows.push(("Flight time", format!("{t:.3} s")));
    }
    if let Some(b) = trajectory.first_bounce() {
        let p = b.position_m;
        rows.push((
            "Landing point",
            format!(
                "x {}, y {}",
                lengths.position(p.x, true),
                lengths.position(p.y, false)
            ),
        ));
    }
    rows.push(("Call", call_text(trajectory, lengths)));
    if let Some(b) = trajectory.first_bounce() {
        rows.push((
            "At the bounce",
            format!(
                "{} at {:.1}° down",
                units.format(b.velocity_in_mps.length()),
                b.incidence_deg()
            ),
        ));
        rows.push((
            "After the bounce",
            format!(
                "{} at {:.1}° up",
                units.format(b.velocity_out_mps.length()),
                b.rebound_deg()
            ),
        ));
        rows.push(("Bounce regime", b.regime.name().to_string()));
        rows.push((
            "Spin after",
            spin_text(b.spin_out_rad_s, b.velocity_out_mps),
        ));
    }
    if let Some(peak) = trajectory.peak_after_bounce_m {
        rows.push(("Peak after bounce", lengths.height(peak)));
    }
    rows
}

/// Total spin and its topspin part about the direction of travel.
fn spin_text(spin_rad_s: DVec3, velocity_mps: DVec3) -> String {
    let total = rad_s_to_rpm(spin_rad_s.length());
    let heading = velocity_mps.truncate();
    if heading.length() < 1e-6 {
        return format!("{total:.0} rpm");
    }
    let d = DVec3::new(heading.x, heading.y, 0.0) / heading.length();
    let top = rad_s_to_rpm(spin_rad_s.dot(DVec3::Z.cross(d)));
    let kind = if top >= 0.0 { "topspin" } else { "backspin" };
    format!("{total:.0} rpm ({kind} {:.0})", top.abs())
}

/// The readouts of the selected serve; its "close-up" button asks for the call view.
pub fn readouts_ui(ui: &mut Ui, seen: Seen<'_>, commands: &mut super::command::Commands) {
    // Wrap rather than widen: a panel that grows with its text would shrink the view while
    // a slider is dragged.
    ui.style_mut().wrap_mode = Some(egui::TextWrapMode::Wrap);
    let selected = seen.state.selected;
    ui.horizontal(|ui| {
        let (rect, _) = ui.allocate_exact_size(egui::vec2(14.0, 14.0), egui::Sense::hover());
        ui.painter()
            .rect_filled(rect, 3.0, seen.colour_of(selected));
        let name = seen
            .state
            .serves
            .get(selected)
            .map_or("", |s| s.name.as_str());
        ui.heading(name);
    });
    let Some(result) = seen.shown.results.as_ref() else {
        ui.label("Simulating…");
        return;
    };
    let trajectory = match result.serves.get(selected).map(|s| &s.trajectory) {
        Some(Ok(t)) => t,
        Some(Err(e)) => {
            ui.colored_label(Color32::from_rgb(0xD5, 0x5E, 0x00), e);
            return;
        }
        None => {
            ui.label("Simulating…");
            return;
        }
    };
    let call = &trajectory.call;
    ui.horizontal_wrapped(|ui| {
        ui.label(
            RichText::new(verdict_text(call.result))
                .size(30.0)
                .strong()
                .color(verdict_colour(call.result)),
        );
        if let Some(margin) = call.margin_mm {
            let lengths = seen.state.units.lengths();
            ui.label(RichText::new(lengths.margin(margin)).size(20.0));
        }
        if call.footprint.is_some()
            && ui
                .small_button("close-up")
                .on_hover_text("The call close-up: the mark against the line (key 6)")
                .clicked()
        {
            commands.push(super::command::Command::GoToView(
                crate::render::ViewName::Call,
            ));
        }
    });
    // The line of the margin on a line of its own, kept (empty) when there is none, so that
    // the readouts below do not move as a drag turns one call into another.
    let line = match (call.margin_mm, call.line) {
        (Some(margin), Some(line)) => line_words(margin, line),
        _ => String::new(),
    };
    ui.label(RichText::new(line).small());
    ui.separator();
    egui::ScrollArea::vertical()
        .auto_shrink([false, false])
        .show(ui, |ui| {
            rows_table(ui, "readouts", readout_rows(trajectory, seen.state.units));
            let tracked = seen
                .state
                .serves
                .get(selected)
                .and_then(|s| s.tracked.as_ref());
            if let Some(tracked) = tracked {
                ui.add_space(6.0);
                ui.label(RichText::new("Tracked (Hawk-Eye) against the model").strong())
                    .on_hover_text(tracked.id.as_str());
                rows_table(
                    ui,
                    "tracked readouts",
                    tracked_rows(trajectory, tracked, seen.state.units.lengths()),
                );
            }
            ui.add_space(6.0);
            ui.label(
                RichText::new(format!(
                    "simulated in {:.1} ms (generation {})",
                    result.compute_ms, result.generation
                ))
                .small()
                .weak(),
            );
        });
}

/// Rows of (label, value) in two columns that share the panel's width: no column grows past
/// half of it, so a longer value wraps instead of widening the panel (and shrinking the view)
/// while a slider is dragged.
fn rows_table(ui: &mut Ui, id: &str, rows: Vec<(&'static str, String)>) {
    let column_px = ((ui.available_width() - ui.spacing().item_spacing.x) / 2.0).max(40.0);
    egui::Grid::new(id)
        .num_columns(2)
        .striped(true)
        .max_col_width(column_px)
        .show(ui, |ui| {
            for (label, value) in rows {
                ui.add(egui::Label::new(RichText::new(label).weak()).wrap());
                ui.add(egui::Label::new(value).wrap());
                ui.end_row();
            }
        });
}
