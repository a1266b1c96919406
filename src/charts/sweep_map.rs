//! The heatmap of a sweep (`spinlab sweep --out`): each cell coloured by its value on a
//! perceptual scale (viridis' stops), labelled axes with the inputs' values, a colour scale
//! with the output's unit, and the serve's own point marked with a ring.

use super::pixel_font::text_width_px;
use super::Canvas;
use crate::analysis::sweep::Sweep;

const SIZE_PX: [u32; 2] = [760, 560];
/// The plot's rectangle (x, y, width, height, px).
const PLOT: [i64; 4] = [100, 60, 500, 420];
const BACKGROUND: [u8; 3] = [0x1E, 0x22, 0x28];
const INK: [u8; 3] = [0xF0, 0xF0, 0xF0];
/// Cells without a value (no bounce, no net crossing).
const NO_VALUE: [u8; 3] = [0x55, 0x55, 0x55];

/// Viridis at five stops, dark to light.
const STOPS: [[u8; 3]; 5] = [
    [0x44, 0x01, 0x54],
    [0x3B, 0x52, 0x8B],
    [0x21, 0x91, 0x8C],
    [0x5E, 0xC9, 0x62],
    [0xFD, 0xE7, 0x25],
];

/// The colour of `f` in 0..=1 on the scale.
pub fn scale_colour(f: f64) -> [u8; 3] {
    let f = f.clamp(0.0, 1.0) * (STOPS.len() - 1) as f64;
    let i = (f.floor() as usize).min(STOPS.len() - 2);
    let t = f - i as f64;
    let (a, b) = (STOPS[i], STOPS[i + 1]);
    [0, 1, 2].map(|k| (f64::from(a[k]) + t * (f64::from(b[k]) - f64::from(a[k]))).round() as u8)
}

/// A number as a tick label: up to three decimals, without trailing zeros.
fn tick(v: f64) -> String {
    let text = format!("{v:.3}");
    let text = text.trim_end_matches('0').trim_end_matches('.');
    if text == "-0" {
        "0".into()
    } else {
        text.to_string()
    }
}

/// A file key as the pixel font writes it ("speed_kmh" as "SPEED KMH").
fn words(key: &str) -> String {
    key.replace('_', " ")
}

/// Draws `sweep` as a heatmap.
pub fn draw(sweep: &Sweep) -> Canvas {
    let mut canvas = Canvas::filled(SIZE_PX, BACKGROUND);
    let [px, py, pw, ph] = PLOT;
    let (nx, ny) = (sweep.x.steps as i64, sweep.y.steps as i64);
    let finite: Vec<f64> = sweep.values.iter().flatten().copied().collect();
    let lo = finite.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = finite.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let span = if hi > lo { hi - lo } else { 1.0 };
    // Cells: column along x, row along y (the first row at the bottom).
    for row in 0..ny {
        for column in 0..nx {
            let (x0, x1) = (px + pw * column / nx, px + pw * (column + 1) / nx);
            let (y1, y0) = (py + ph - ph * row / ny, py + ph - ph * (row + 1) / ny);
            let colour = match sweep.values[(row * nx + column) as usize] {
                Some(v) if lo.is_finite() => scale_colour((v - lo) / span),
                _ => NO_VALUE,
            };
            canvas.fill_rect(x0, y0, x1 - x0, y1 - y0, colour);
        }
    }
    // Axes: five ticks each, at the inputs' values.
    for k in 0..5 {
        let f = k as f64 / 4.0;
        let x = px + (pw as f64 * f) as i64;
        canvas.fill_rect(x, py + ph, 1, 6, INK);
        let label = tick(sweep.x.lo + f * (sweep.x.hi - sweep.x.lo));
        let w = i64::from(text_width_px(&label, 2));
        canvas.text(&label, x - w / 2, py + ph + 10, 2, INK);
        let y = py + ph - (ph as f64 * f) as i64;
        canvas.fill_rect(px - 6, y, 6, 1, INK);
        let label = tick(sweep.y.lo + f * (sweep.y.hi - sweep.y.lo));
        let w = i64::from(text_width_px(&label, 2));
        canvas.text(&label, px - 10 - w, y - 7, 2, INK);
    }
    let x_label = words(&sweep.x.key);
    let w = i64::from(text_width_px(&x_label, 2));
    canvas.text(&x_label, px + pw / 2 - w / 2, py + ph + 34, 2, INK);
    canvas.text(&words(&sweep.y.key), 10, py - 24, 2, INK);
    canvas.text(
        &format!(
            "{} ({}): {}",
            words(sweep.output.name()),
            sweep.output.unit(),
            sweep.serve
        ),
        10,
        10,
        2,
        INK,
    );
    // The colour scale with the output's unit.
    let (bx, bw) = (px + pw + 30, 20);
    for y in 0..ph {
        let f = 1.0 - y as f64 / ph as f64;
        canvas.fill_rect(bx, py + y, bw, 1, scale_colour(f));
    }
    if lo.is_finite() {
        for (f, value) in [(0.0, lo), (0.5, 0.5 * (lo + hi)), (1.0, hi)] {
            let y = py + ph - (ph as f64 * f) as i64;
            canvas.text(&tick(value), bx + bw + 6, y - 7, 2, INK);
        }
    }
    // (The call's "unit" is its code, in the title.)
    if sweep.output.unit().len() <= 6 {
        canvas.text(&words(sweep.output.unit()), bx, py + ph + 34, 2, INK);
    }
    // The serve's own point.
    if let [Some(ox), Some(oy)] = sweep.own {
        let fx = (ox - sweep.x.lo) / (sweep.x.hi - sweep.x.lo);
        let fy = (oy - sweep.y.lo) / (sweep.y.hi - sweep.y.lo);
        if (0.0..=1.0).contains(&fx) && (0.0..=1.0).contains(&fy) {
            let (cx, cy) = (
                px + (pw as f64 * fx) as i64,
                py + ph - (ph as f64 * fy) as i64,
            );
            for a in 0..64 {
                let t = a as f64 / 64.0 * std::f64::consts::TAU;
                for r in [7.0, 8.0] {
                    let (x, y) = (cx + (r * t.cos()) as i64, cy + (r * t.sin()) as i64);
                    canvas.plot(x, y, [0xFF, 0xFF, 0xFF]);
                }
            }
        }
    }
    canvas
}
