//! The comparison table: for each serve its speed at launch and at the bounce, net
//! clearance, landing point, call and margin, bounce height and flight time, and the
//! differences against the selected serve.

use serde::Serialize;

use crate::physics::Trajectory;

use super::csv_field;

/// One serve's row (SI units, as the names say; `None` where the serve has no such event).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CompareRow {
    /// The serve's name.
    pub name: String,
    /// Trail colour, "#RRGGBB".
    pub colour: String,
    /// Speed at contact (m/s).
    pub launch_speed_mps: f64,
    /// Speed arriving at the first bounce (m/s).
    pub bounce_speed_mps: Option<f64>,
    /// Height of the ball's bottom over the cord where it crossed the net (m).
    pub net_clearance_m: Option<f64>,
    /// First bounce, across the court (m; + = server's right).
    pub landing_x_m: Option<f64>,
    /// First bounce, down the court from the server's baseline (m).
    pub landing_y_m: Option<f64>,
    /// "in", "out" or "net".
    pub call: String,
    /// Footprint to the nearest line (mm; + = in).
    pub margin_mm: Option<f64>,
    /// Highest point after the first bounce (m).
    pub bounce_height_m: Option<f64>,
    /// Contact to the first bounce (s).
    pub flight_time_s: Option<f64>,
}

impl CompareRow {
    /// The row of a simulated serve.
    pub fn of(name: &str, colour_srgb: u32, trajectory: &Trajectory) -> Self {
        let bounce = trajectory.first_bounce();
        Self {
            name: name.to_string(),
            colour: format!("#{:06X}", colour_srgb & 0xFF_FFFF),
            launch_speed_mps: trajectory
                .samples
                .first()
                .map_or(0.0, |s| s.velocity_mps.length()),
            bounce_speed_mps: bounce.map(|b| b.velocity_in_mps.length()),
            net_clearance_m: trajectory.serve_net().and_then(|n| n.clearance_m),
            landing_x_m: bounce.map(|b| b.position_m.x),
            landing_y_m: bounce.map(|b| b.position_m.y),
            call: trajectory.call.result.name().to_string(),
            margin_mm: trajectory.call.margin_mm,
            bounce_height_m: trajectory.peak_after_bounce_m,
            flight_time_s: trajectory.flight_time_s(),
        }
    }
}

/// A row minus the selected serve's row (`None` where either lacks the value).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize)]
pub struct CompareDelta {
    /// Launch speed difference (m/s).
    pub launch_speed_mps: Option<f64>,
    /// Bounce speed difference (m/s).
    pub bounce_speed_mps: Option<f64>,
    /// Net clearance difference (m).
    pub net_clearance_m: Option<f64>,
    /// Landing point difference across the court (m).
    pub landing_x_m: Option<f64>,
    /// Landing point difference down the court (m).
    pub landing_y_m: Option<f64>,
    /// Margin difference (mm).
    pub margin_mm: Option<f64>,
    /// Bounce height difference (m).
    pub bounce_height_m: Option<f64>,
    /// Flight time difference (s).
    pub flight_time_s: Option<f64>,
}

fn minus(a: Option<f64>, b: Option<f64>) -> Option<f64> {
    Some(a? - b?)
}

impl CompareDelta {
    /// `row − selected`.
    pub fn between(row: &CompareRow, selected: &CompareRow) -> Self {
        Self {
            launch_speed_mps: Some(row.launch_speed_mps - selected.launch_speed_mps),
            bounce_speed_mps: minus(row.bounce_speed_mps, selected.bounce_speed_mps),
            net_clearance_m: minus(row.net_clearance_m, selected.net_clearance_m),
            landing_x_m: minus(row.landing_x_m, selected.landing_x_m),
            landing_y_m: minus(row.landing_y_m, selected.landing_y_m),
            margin_mm: minus(row.margin_mm, selected.margin_mm),
            bounce_height_m: minus(row.bounce_height_m, selected.bounce_height_m),
            flight_time_s: minus(row.flight_time_s, selected.flight_time_s),
        }
    }
}

/// A serve's row and its difference against the selected serve.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ComparedServe {
    /// The serve's values.
    #[serde(flatten)]
    pub row: CompareRow,
    /// This serve minus the selected one.
    pub minus_selected: CompareDelta,
}

/// The whole table.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct CompareTable {
    /// The name of the serve the differences are taken against.
    pub selected: String,
    /// Every serve, in list order.
    pub serves: Vec<ComparedServe>,
}

impl CompareTable {
    /// The table of `rows` against `rows[selected]` (the first row if out of range).
    pub fn new(rows: Vec<CompareRow>, selected: usize) -> Self {
        let reference = rows.get(selected).or(rows.first()).cloned();
        let serves = rows
            .into_iter()
            .map(|row| ComparedServe {
                minus_selected: reference
                    .as_ref()
                    .map_or_else(CompareDelta::default, |r| CompareDelta::between(&row, r)),
                row,
            })
            .collect();
        Self {
            selected: reference.map(|r| r.name).unwrap_or_default(),
            serves,
        }
    }

    /// As pretty JSON.
    pub fn to_json(&self) -> String {
        // Plain data of strings and numbers: serialization cannot fail (NaN becomes null).
        serde_json::to_string_pretty(self).unwrap_or_default() + "\n"
    }

    /// As CSV: one row per serve, the values then the differences (`d_` columns); empty
    /// cells where a serve has no such event.
    pub fn to_csv(&self) -> String {
        let mut out = String::from(
            "serve,colour,launch_speed_mps,bounce_speed_mps,net_clearance_m,landing_x_m,\
             landing_y_m,call,margin_mm,bounce_height_m,flight_time_s,d_launch_speed_mps,\
             d_bounce_speed_mps,d_net_clearance_m,d_landing_x_m,d_landing_y_m,d_margin_mm,\
             d_bounce_height_m,d_flight_time_s\n",
        );
        let cell = |v: Option<f64>| v.map_or_else(String::new, |v| v.to_string());
        for s in &self.serves {
            let (r, d) = (&s.row, &s.minus_selected);
            let cells = [
                csv_field(&r.name),
                r.colour.clone(),
                r.launch_speed_mps.to_string(),
                cell(r.bounce_speed_mps),
                cell(r.net_clearance_m),
                cell(r.landing_x_m),
                cell(r.landing_y_m),
                r.call.clone(),
                cell(r.margin_mm),
                cell(r.bounce_height_m),
                cell(r.flight_time_s),
                cell(d.launch_speed_mps),
                cell(d.bounce_speed_mps),
                cell(d.net_clearance_m),
                cell(d.landing_x_m),
                cell(d.landing_y_m),
                cell(d.margin_mm),
                cell(d.bounce_height_m),
                cell(d.flight_time_s),
            ];
            out.push_str(&cells.join(","));
            out.push('\n');
        }
        out
    }
}
