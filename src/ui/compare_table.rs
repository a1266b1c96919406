//! The comparison table: for each visible serve its speed at launch and at the bounce, net
//! clearance, landing point, call and margin, bounce height and flight time, each with its
//! difference against the selected serve.

use egui::{RichText, Ui};

use crate::export::{CompareRow, CompareTable};

use super::view_state::Seen;
use super::{egui_colour, SpeedUnit};

/// The table of the visible, simulated serves against the selected one (the first visible
/// one when the selected serve is hidden).
pub fn table(seen: Seen<'_>) -> CompareTable {
    let trajectories = seen.trajectories();
    let rows: Vec<CompareRow> = trajectories
        .iter()
        .map(|&(i, t)| {
            let serve = &seen.state.serves[i];
            CompareRow::of(&serve.name, serve.colour_srgb, t)
        })
        .collect();
    let selected = trajectories
        .iter()
        .position(|&(i, _)| i == seen.state.selected)
        .unwrap_or(0);
    CompareTable::new(rows, selected)
}

fn signed(value: Option<f64>, decimals: usize, unit: &str) -> String {
    value.map_or_else(
        || "–".into(),
        |v| format!("{}{unit}", signed_text(v, decimals)),
    )
}

/// `v` with its sign at `decimals` decimals, a value that rounds to zero shown as "±0" (not
/// "-0.00" for a difference of −0.001).
fn signed_text(v: f64, decimals: usize) -> String {
    let text = format!("{v:+.decimals$}");
    if text[1..].chars().all(|c| c == '0' || c == '.') {
        format!("±{}", &text[1..])
    } else {
        text
    }
}

fn plain(value: Option<f64>, decimals: usize, unit: &str) -> String {
    value.map_or_else(|| "–".into(), |v| format!("{v:.decimals$}{unit}"))
}

/// Draws the table.
pub fn compare_ui(ui: &mut Ui, seen: Seen<'_>) {
    let table = table(seen);
    let units = seen.state.units;
    let speed = |mps: Option<f64>| mps.map(|v| units.from_mps(v));
    let speed_decimals = usize::from(units == SpeedUnit::Mps);
    let u = format!(" {}", units.symbol());
    let lengths = units.lengths();
    let (clear_per_m, clear_decimals, clear_unit) = lengths.clearance_scale();
    let clear_unit = format!(" {clear_unit}");
    let (pos_per_m, pos_decimals, pos_unit) = lengths.position_scale();
    let pos = |m: Option<f64>| m.map(|v| v * pos_per_m);
    ui.horizontal(|ui| {
        ui.label(RichText::new("Comparison").strong());
        ui.label(
            RichText::new(format!("differences against {}", table.selected))
                .small()
                .weak(),
        );
    });
    // The bar always shows, solid (egui's default floating bar is invisible until hovered):
    // a column cut at the panel's edge must look scrollable.
    ui.spacing_mut().scroll = egui::style::ScrollStyle::solid();
    egui::ScrollArea::horizontal()
        .scroll_bar_visibility(egui::scroll_area::ScrollBarVisibility::AlwaysVisible)
        .show(ui, |ui| {
            egui::Grid::new("comparison")
                .striped(true)
                .num_columns(9)
                .show(ui, |ui| {
                    for heading in [
                        "Serve",
                        "Launch",
                        "At bounce",
                        "Net clearance",
                        "Landing (x, y)",
                        "Call",
                        "Margin",
                        "Bounce height",
                        "Flight time",
                    ] {
                        ui.label(RichText::new(heading).weak());
                    }
                    ui.end_row();
                    for s in &table.serves {
                        let (r, d) = (&s.row, &s.minus_selected);
                        let is_reference = r.name == table.selected;
                        ui.horizontal(|ui| {
                            let colour = crate::serve_set::parse_colour(&r.colour).unwrap_or(0);
                            let (rect, _) = ui
                                .allocate_exact_size(egui::vec2(12.0, 12.0), egui::Sense::hover());
                            ui.painter().rect_filled(rect, 2.0, egui_colour(colour));
                            ui.label(RichText::new(&r.name).strong());
                        });
                        let cell = |value: String, delta: String| {
                            if is_reference {
                                value
                            } else {
                                format!("{value} ({delta})")
                            }
                        };
                        ui.label(cell(
                            plain(speed(Some(r.launch_speed_mps)), speed_decimals, &u),
                            signed(speed(d.launch_speed_mps), speed_decimals, ""),
                        ));
                        ui.label(cell(
                            plain(speed(r.bounce_speed_mps), speed_decimals, &u),
                            signed(speed(d.bounce_speed_mps), speed_decimals, ""),
                        ));
                        ui.label(cell(
                            plain(
                                r.net_clearance_m.map(|m| m * clear_per_m),
                                clear_decimals,
                                &clear_unit,
                            ),
                            signed(
                                d.net_clearance_m.map(|m| m * clear_per_m),
                                clear_decimals,
                                "",
                            ),
                        ));
                        let landing = match (pos(r.landing_x_m), pos(r.landing_y_m)) {
                            (Some(x), Some(y)) => format!(
                                "{}, {y:.pos_decimals$} {pos_unit}",
                                signed_text(x, pos_decimals)
                            ),
                            _ => "–".into(),
                        };
                        let landing_delta = match (pos(d.landing_x_m), pos(d.landing_y_m)) {
                            (Some(x), Some(y)) => format!(
                                "{}, {}",
                                signed_text(x, pos_decimals),
                                signed_text(y, pos_decimals)
                            ),
                            _ => "–".into(),
                        };
                        ui.label(cell(landing, landing_delta));
                        ui.label(&r.call);
                        ui.label(cell(
                            r.margin_mm
                                .map_or_else(|| "–".into(), |m| lengths.margin(m)),
                            d.margin_mm
                                .map_or_else(|| "–".into(), |m| lengths.margin(m)),
                        ));
                        ui.label(cell(
                            plain(
                                pos(r.bounce_height_m),
                                pos_decimals,
                                &format!(" {pos_unit}"),
                            ),
                            signed(pos(d.bounce_height_m), pos_decimals, ""),
                        ));
                        ui.label(cell(
                            plain(r.flight_time_s, 3, " s"),
                            signed(d.flight_time_s, 3, ""),
                        ));
                        ui.end_row();
                    }
                });
        });
}

#[cfg(test)]
mod tests {
    use super::signed_text;

    #[test]
    fn a_difference_that_rounds_to_zero_has_no_sign() {
        assert_eq!(signed_text(-0.001, 2), "±0.00");
        assert_eq!(signed_text(-0.4, 0), "±0");
        assert_eq!(signed_text(0.0, 1), "±0.0");
        assert_eq!(signed_text(-0.006, 2), "-0.01");
        assert_eq!(signed_text(13.124, 2), "+13.12");
    }
}
