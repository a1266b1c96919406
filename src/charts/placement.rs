//! The placement chart: both service boxes seen from above (the receiver's end at the top),
//! each serve's first bounce a dot coloured by its speed or by first and second serve, and
//! the summary beneath (count, median speed, shares wide / body / T in each box). The
//! window's placement panel draws the same chart with egui from the same colours and geometry
//! ([`dot_colour`], [`crate::analysis::placement::chart_fraction`]).

use glam::DVec2;
use serde::{Deserialize, Serialize};

use super::Canvas;
use crate::analysis::placement::{chart_fraction, Placed, Summary, CHART_X_M, CHART_Y_M};
use crate::physics::court::{FAR_SERVICE_LINE_Y_M, LINE_WIDTH_M, NET_Y_M, SINGLES_HALF_WIDTH_M};
use crate::tracking::CourtSide;

/// What a dot's colour says.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum ColourBy {
    /// The serve's speed, slow to fast ([`SPEED_SCALE_KMH`]).
    #[default]
    Speed,
    /// First serves orange, second serves blue.
    ServeNumber,
}

/// The speeds the speed colours run between (km/h): a slow second serve to a fast first.
pub const SPEED_SCALE_KMH: (f64, f64) = (120.0, 220.0);
/// A first serve's dot (Okabe–Ito orange).
pub const FIRST_SERVE: [u8; 3] = [230, 159, 0];
/// A second serve's dot (Okabe–Ito blue).
pub const SECOND_SERVE: [u8; 3] = [0, 114, 178];
/// A dot of a serve whose number is not known.
pub const UNKNOWN_SERVE: [u8; 3] = [200, 200, 200];

/// The colour of a speed (km/h) on the speed scale: dark purple (slow) through teal to yellow
/// (fast), as viridis runs, clamped at the scale's ends.
pub fn speed_colour(speed_kmh: f64) -> [u8; 3] {
    const STOPS: [[f64; 3]; 5] = [
        [68.0, 1.0, 84.0],
        [59.0, 82.0, 139.0],
        [33.0, 145.0, 140.0],
        [94.0, 201.0, 98.0],
        [253.0, 231.0, 37.0],
    ];
    let (lo, hi) = SPEED_SCALE_KMH;
    let t = ((speed_kmh - lo) / (hi - lo)).clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (t.floor() as usize).min(STOPS.len() - 2);
    let f = t - i as f64;
    let mix = |k: usize| (STOPS[i][k] + (STOPS[i + 1][k] - STOPS[i][k]) * f).round() as u8;
    [mix(0), mix(1), mix(2)]
}

/// The colour of a serve's dot.
pub fn dot_colour(placed: &Placed, colour_by: ColourBy) -> [u8; 3] {
    match colour_by {
        ColourBy::Speed => speed_colour(placed.speed_mps * 3.6),
        ColourBy::ServeNumber => match placed.serve_number {
            Some(1) => FIRST_SERVE,
            Some(2) => SECOND_SERVE,
            _ => UNKNOWN_SERVE,
        },
    }
}

/// The court's lines on the chart (m): the service boxes, the net and the singles sidelines
/// beyond them, as (from, to) centre lines.
pub fn chart_lines_m() -> Vec<(DVec2, DVec2)> {
    let (w, net, service) = (SINGLES_HALF_WIDTH_M, NET_Y_M, FAR_SERVICE_LINE_Y_M);
    let far = CHART_Y_M.1;
    vec![
        (DVec2::new(-w, net), DVec2::new(w, net)),
        (DVec2::new(-w, service), DVec2::new(w, service)),
        (DVec2::new(0.0, net), DVec2::new(0.0, service)),
        (DVec2::new(-w, net), DVec2::new(-w, far)),
        (DVec2::new(w, net), DVec2::new(w, far)),
    ]
}

/// A dot's radius on a chart `plot_width_px` wide (px): about 9 cm of court, at least 3 px.
pub fn dot_radius_px(plot_width_px: f64) -> f64 {
    (plot_width_px * 0.09 / (CHART_X_M.1 - CHART_X_M.0)).max(3.0)
}

const PAPER: [u8; 3] = [255, 255, 255];
const INK: [u8; 3] = [20, 20, 20];
const COURT: [u8; 3] = [58, 95, 138];
const LINE: [u8; 3] = [245, 245, 245];
const FONT_SCALE: u32 = 2;
/// The plot's width (px); its height follows the chart's proportions.
pub const PLOT_WIDTH_PX: u32 = 720;
/// The plot's top-left corner in the picture (px).
pub const PLOT_ORIGIN_PX: [i64; 2] = [40, 56];
const CAPTION_PX: i64 = 150;

/// The plot's height (px).
pub fn plot_height_px() -> u32 {
    let aspect = (CHART_Y_M.1 - CHART_Y_M.0) / (CHART_X_M.1 - CHART_X_M.0);
    (f64::from(PLOT_WIDTH_PX) * aspect).round() as u32
}

/// Where a court point is drawn in the picture [`draw`] makes (px).
pub fn picture_px(point_m: DVec2) -> DVec2 {
    let f = chart_fraction(point_m);
    DVec2::new(
        PLOT_ORIGIN_PX[0] as f64 + f.x * f64::from(PLOT_WIDTH_PX),
        PLOT_ORIGIN_PX[1] as f64 + f.y * f64::from(plot_height_px()),
    )
}

/// The chart of `placed`, coloured `colour_by`, with `title` above and the summary below.
pub fn draw(placed: &[Placed], colour_by: ColourBy, title: &str) -> Canvas {
    let height = PLOT_ORIGIN_PX[1] + i64::from(plot_height_px()) + CAPTION_PX;
    let width = PLOT_ORIGIN_PX[0] * 2 + i64::from(PLOT_WIDTH_PX);
    let mut canvas = Canvas::filled([width as u32, height as u32], PAPER);
    canvas.text(title, PLOT_ORIGIN_PX[0], 18, FONT_SCALE, INK);
    canvas.fill_rect(
        PLOT_ORIGIN_PX[0],
        PLOT_ORIGIN_PX[1],
        i64::from(PLOT_WIDTH_PX),
        i64::from(plot_height_px()),
        COURT,
    );
    let px_per_m = f64::from(PLOT_WIDTH_PX) / (CHART_X_M.1 - CHART_X_M.0);
    let line_px = (LINE_WIDTH_M * px_per_m).round().max(2.0) as i64;
    for (a, b) in chart_lines_m() {
        let (a, b) = (picture_px(a), picture_px(b));
        let (x0, x1) = (a.x.min(b.x).round() as i64, a.x.max(b.x).round() as i64);
        let (y0, y1) = (a.y.min(b.y).round() as i64, a.y.max(b.y).round() as i64);
        canvas.fill_rect(
            x0 - line_px / 2,
            y0 - line_px / 2,
            (x1 - x0).max(0) + line_px,
            (y1 - y0).max(0) + line_px,
            LINE,
        );
    }
    // Which box is which, just above the net (the server's right is the ad box's side).
    for (label, x_m) in [
        ("DEUCE BOX", -SINGLES_HALF_WIDTH_M / 2.0),
        ("AD BOX", SINGLES_HALF_WIDTH_M / 2.0),
    ] {
        let at = picture_px(DVec2::new(x_m, NET_Y_M + 0.5));
        let w = i64::from(super::pixel_font::text_width_px(label, FONT_SCALE));
        canvas.text(
            label,
            at.x.round() as i64 - w / 2,
            at.y.round() as i64 - 14,
            FONT_SCALE,
            LINE,
        );
    }
    let net = picture_px(DVec2::new(0.0, NET_Y_M));
    canvas.text(
        "NET",
        net.x.round() as i64 - 16,
        net.y.round() as i64 + 4,
        FONT_SCALE,
        INK,
    );
    let r = dot_radius_px(f64::from(PLOT_WIDTH_PX));
    for p in placed {
        let c = picture_px(p.bounce_m);
        fill_disc(&mut canvas, c, r + 1.0, INK);
        fill_disc(&mut canvas, c, r, dot_colour(p, colour_by));
    }
    let summary = Summary::of(placed);
    let mut y = PLOT_ORIGIN_PX[1] + i64::from(plot_height_px()) + 28;
    let median = summary
        .median_speed_mps
        .map_or("-".into(), |v| format!("{:.0} km/h", v * 3.6));
    let lines = [
        format!("{} serves, median speed {median}", summary.count),
        summary.box_line(CourtSide::Deuce),
        summary.box_line(CourtSide::Ad),
        match colour_by {
            ColourBy::Speed => format!(
                "colour: speed, {:.0} km/h (dark) to {:.0} km/h (yellow)",
                SPEED_SCALE_KMH.0, SPEED_SCALE_KMH.1
            ),
            ColourBy::ServeNumber => "colour: first serve orange, second serve blue".into(),
        },
    ];
    for line in lines {
        canvas.text(&line, PLOT_ORIGIN_PX[0], y, FONT_SCALE, INK);
        y += 28;
    }
    canvas
}

fn fill_disc(canvas: &mut Canvas, centre: DVec2, radius: f64, colour: [u8; 3]) {
    let r = radius.ceil() as i64;
    let (cx, cy) = (centre.x.round() as i64, centre.y.round() as i64);
    for dy in -r..=r {
        for dx in -r..=r {
            if ((dx * dx + dy * dy) as f64) <= radius * radius {
                canvas.plot(cx + dx, cy + dy, colour);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn speeds_run_from_dark_to_yellow_and_clamp() {
        assert_eq!(speed_colour(120.0), [68, 1, 84]);
        assert_eq!(speed_colour(220.0), [253, 231, 37]);
        assert_eq!(speed_colour(300.0), speed_colour(220.0));
        assert_eq!(speed_colour(170.0), [33, 145, 140]);
    }

    #[test]
    fn a_dot_is_drawn_where_its_bounce_is_on_the_chart() {
        let placed = Placed {
            index: 0,
            bounce_m: DVec2::new(-2.0, 16.0),
            speed_mps: 50.0,
            serve_number: Some(2),
        };
        let canvas = draw(std::slice::from_ref(&placed), ColourBy::ServeNumber, "t");
        let c = picture_px(placed.bounce_m);
        assert_eq!(canvas.pixel(c.x as u32, c.y as u32), SECOND_SERVE);
        // The centre service line at mid-box is a line, the court beside it court.
        let line = picture_px(DVec2::new(0.0, 15.0));
        assert_eq!(canvas.pixel(line.x as u32, line.y as u32), LINE);
        let court = picture_px(DVec2::new(1.0, 15.0));
        assert_eq!(canvas.pixel(court.x as u32, court.y as u32), COURT);
    }
}
