//! The service-window heatmap: elevation up, azimuth across, one block of pixels per launch
//! coloured by what it does (in / long / wide / net), axes in degrees, a legend with the
//! counts, and the serve's own aim marked with a cross.

use super::pixel_font::{text_width_px, GLYPH_SIZE};
use super::Canvas;
use crate::analysis::window::{AngleRange, Outcome, ServiceWindow};

/// Colours of the outcomes (Okabe–Ito, readable with colour-blindness): in bluish green,
/// long orange, wide sky blue, net grey.
pub fn outcome_colour(outcome: Outcome) -> [u8; 3] {
    match outcome {
        Outcome::In => [0, 158, 115],
        Outcome::Long => [230, 159, 0],
        Outcome::Wide => [86, 180, 233],
        Outcome::Net => [128, 128, 128],
    }
}

const INK: [u8; 3] = [20, 20, 20];
const PAPER: [u8; 3] = [255, 255, 255];
const FONT_SCALE: u32 = 2;
const MARGIN_LEFT: i64 = 90;
const MARGIN_TOP: i64 = 64;
const MARGIN_BOTTOM: i64 = 72;
const MARGIN_RIGHT: i64 = 230;
/// The plot is about this wide and tall (px); each cell is a whole number of pixels.
const PLOT_TARGET_PX: usize = 600;

/// Where the plot lies in the picture and how big a cell is.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PlotArea {
    /// Left edge (px).
    pub left_px: i64,
    /// Top edge (px).
    pub top_px: i64,
    /// Cell size (px).
    pub cell_px: i64,
    /// Cells per side.
    pub n: usize,
}

impl PlotArea {
    /// The plot of an `n`×`n` map.
    pub fn of(n: usize) -> Self {
        Self {
            left_px: MARGIN_LEFT,
            top_px: MARGIN_TOP,
            cell_px: PLOT_TARGET_PX.div_ceil(n).max(1) as i64,
            n,
        }
    }

    /// Width and height of the plot (px).
    pub fn side_px(&self) -> i64 {
        self.cell_px * self.n as i64
    }

    /// The pixel at the centre of a cell (row 0 = lowest elevation, at the bottom).
    pub fn cell_centre_px(&self, row: usize, column: usize) -> (i64, i64) {
        (
            self.left_px + column as i64 * self.cell_px + self.cell_px / 2,
            self.top_px + (self.n - 1 - row) as i64 * self.cell_px + self.cell_px / 2,
        )
    }

    /// The pixel of an angle pair, given the grid's ranges (cell centres at the grid angles).
    fn angle_px(
        &self,
        elevation: &AngleRange,
        azimuth: &AngleRange,
        el: f64,
        az: f64,
    ) -> (f64, f64) {
        let cells = (self.n - 1) as f64;
        let column = (az - azimuth.min_deg) / azimuth.span_deg() * cells;
        let row = (el - elevation.min_deg) / elevation.span_deg() * cells;
        let half = self.cell_px as f64 / 2.0;
        (
            self.left_px as f64 + column * self.cell_px as f64 + half,
            self.top_px as f64 + (cells - row) * self.cell_px as f64 + half,
        )
    }
}

/// A tick step of 1, 2 or 5 × 10^k giving about `wanted` ticks over `span`.
fn tick_step(span: f64, wanted: f64) -> f64 {
    let raw = (span / wanted).max(1e-9);
    let power = 10f64.powf(raw.log10().floor());
    [1.0, 2.0, 5.0, 10.0]
        .into_iter()
        .map(|m| m * power)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * power)
}

fn decimals(step: f64) -> usize {
    (-step.log10().floor()).max(0.0) as usize
}

/// Draws the map of `window` with `title` on top.
pub fn draw(window: &ServiceWindow, title: &str) -> Canvas {
    let map = &window.map;
    let grid = map.grid;
    let area = PlotArea::of(grid.n);
    let side = area.side_px();
    let width = MARGIN_LEFT + side + MARGIN_RIGHT;
    let height = MARGIN_TOP + side + MARGIN_BOTTOM;
    let mut canvas = Canvas::filled([width as u32, height as u32], PAPER);
    let glyph_h = i64::from(GLYPH_SIZE.1 * FONT_SCALE);

    for row in 0..grid.n {
        for column in 0..grid.n {
            let (cx, cy) = area.cell_centre_px(row, column);
            let c = area.cell_px;
            canvas.fill_rect(
                cx - c / 2,
                cy - c / 2,
                c,
                c,
                outcome_colour(map.cell(row, column).outcome),
            );
        }
    }
    // Frame.
    let (left, top) = (area.left_px, area.top_px);
    canvas.fill_rect(left - 1, top - 1, side + 2, 1, INK);
    canvas.fill_rect(left - 1, top + side, side + 2, 1, INK);
    canvas.fill_rect(left - 1, top - 1, 1, side + 2, INK);
    canvas.fill_rect(left + side, top - 1, 1, side + 2, INK);

    // Azimuth ticks along the bottom, elevation ticks up the left.
    let step = tick_step(grid.azimuth.span_deg(), 6.0);
    let mut tick = (grid.azimuth.min_deg / step).ceil() * step;
    while tick <= grid.azimuth.max_deg + 1e-9 {
        let (x, _) = area.angle_px(&grid.elevation, &grid.azimuth, grid.elevation.min_deg, tick);
        let x = x.round() as i64;
        canvas.fill_rect(x, top + side, 1, 6, INK);
        let label = format!("{:.*}", decimals(step), tick + 0.0);
        let w = i64::from(text_width_px(&label, FONT_SCALE));
        canvas.text(&label, x - w / 2, top + side + 10, FONT_SCALE, INK);
        tick += step;
    }
    let step = tick_step(grid.elevation.span_deg(), 6.0);
    let mut tick = (grid.elevation.min_deg / step).ceil() * step;
    while tick <= grid.elevation.max_deg + 1e-9 {
        let (_, y) = area.angle_px(&grid.elevation, &grid.azimuth, tick, grid.azimuth.min_deg);
        let y = y.round() as i64;
        canvas.fill_rect(left - 7, y, 6, 1, INK);
        let label = format!("{:.*}", decimals(step), tick + 0.0);
        let w = i64::from(text_width_px(&label, FONT_SCALE));
        canvas.text(&label, left - 10 - w, y - glyph_h / 2, FONT_SCALE, INK);
        tick += step;
    }
    let axis = "AZIMUTH (°)";
    let w = i64::from(text_width_px(axis, FONT_SCALE));
    canvas.text(
        axis,
        left + side / 2 - w / 2,
        top + side + 40,
        FONT_SCALE,
        INK,
    );
    canvas.text("ELEVATION (°)", 8, top - glyph_h - 8, FONT_SCALE, INK);
    canvas.text(title, 8, 8, FONT_SCALE, INK);

    // Legend: swatch, name, count.
    let counts = map.counts();
    let legend_x = left + side + 20;
    let mut y = top;
    for (k, outcome) in Outcome::ALL.iter().enumerate() {
        canvas.fill_rect(legend_x, y, 18, 18, outcome_colour(*outcome));
        canvas.text(
            &format!("{} {}", outcome.name(), counts[k]),
            legend_x + 26,
            y + 2,
            FONT_SCALE,
            INK,
        );
        y += 30;
    }
    y += 10;
    // The serve's own aim, where it lies on the map; the legend says when it does not.
    let (el, az) = window.aim_deg;
    let (aim_x, aim_y) = area.angle_px(&grid.elevation, &grid.azimuth, el, az);
    let inside = |v: f64, lo: i64| v >= lo as f64 && v < (lo + side) as f64;
    let aim_on_map = inside(aim_x, left) && inside(aim_y, top);
    draw_cross(&mut canvas, legend_x + 9, y + 9);
    let aim_label = if aim_on_map { "aim" } else { "aim: off map" };
    canvas.text(aim_label, legend_x + 26, y + 2, FONT_SCALE, INK);
    y += 40;
    canvas.text(
        &format!("{:.2} deg²", map.area_deg2()),
        legend_x,
        y,
        FONT_SCALE,
        INK,
    );
    y += 24;
    canvas.text(
        &format!("{}×{}", grid.n, grid.n),
        legend_x,
        y,
        FONT_SCALE,
        INK,
    );

    if aim_on_map {
        draw_cross(&mut canvas, aim_x.round() as i64, aim_y.round() as i64);
    }
    canvas
}

/// A black cross with a white outline, 19 px across.
fn draw_cross(canvas: &mut Canvas, x: i64, y: i64) {
    canvas.fill_rect(x - 10, y - 2, 21, 5, PAPER);
    canvas.fill_rect(x - 2, y - 10, 5, 21, PAPER);
    canvas.fill_rect(x - 9, y - 1, 19, 3, INK);
    canvas.fill_rect(x - 1, y - 9, 3, 19, INK);
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn an_aim_off_the_map_is_said_in_the_legend_and_not_drawn() {
        let flat = crate::serve_file::presets::serve("flat").expect("shipped preset");
        let window = crate::analysis::window::service_window(&flat.spec, &flat.model, 21, 1)
            .expect("window computes");
        let on_map = draw(&window, "flat");
        let mut off = window.clone();
        off.aim_deg = (30.0, off.aim_deg.1);
        let off_map = draw(&off, "flat");
        // The legend's aim row (right of the map, below the four outcomes) reads differently,
        // and the map itself lost its cross.
        let area = PlotArea::of(21);
        let (left, top, side) = (area.left_px, area.top_px, area.side_px());
        let differs = |x0: i64, y0: i64, w: i64, h: i64| {
            (y0..y0 + h).any(|y| {
                (x0..x0 + w)
                    .any(|x| on_map.pixel(x as u32, y as u32) != off_map.pixel(x as u32, y as u32))
            })
        };
        assert!(
            differs(left + side + 46 + 48, top + 130, 120, 20),
            "legend row"
        );
        assert!(differs(left, top, side, side), "the cross on the map");
    }

    #[test]
    fn tick_steps_are_round() {
        assert_eq!(tick_step(17.0, 6.0), 5.0);
        assert_eq!(tick_step(2.7, 6.0), 0.5);
        assert!((tick_step(0.3, 6.0) - 0.05).abs() < 1e-12);
        assert_eq!(decimals(0.05), 2);
        assert_eq!(decimals(5.0), 0);
    }

    #[test]
    fn cells_fill_about_600_px() {
        assert_eq!(PlotArea::of(201).side_px(), 603);
        assert_eq!(PlotArea::of(1001).side_px(), 1001);
        // Row 0 (lowest elevation) is drawn at the bottom.
        let a = PlotArea::of(3);
        assert!(a.cell_centre_px(0, 0).1 > a.cell_centre_px(2, 0).1);
    }
}
