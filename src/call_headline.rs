//! The call close-up's verdict, "IN +404 mm", large in its pane's top right corner: painted
//! the same way in the window and in `spinlab snapshot --view call`.

use egui::{Color32, FontId, Pos2, Rect};

use crate::physics::CallResult;

/// Paints the verdict box in the top right corner of `pane` (points); the legend has the top
/// left, the mark the middle.
pub fn paint(
    painter: &egui::Painter,
    pane: Rect,
    result: CallResult,
    margin_mm: f64,
    lengths: crate::lengths::LengthUnits,
) {
    let text = crate::compose::verdict_line(result, margin_mm, lengths);
    let galley = painter.layout_no_wrap(text, FontId::proportional(32.0), Color32::WHITE);
    let size = galley.size() + egui::vec2(32.0, 12.0);
    let rect = Rect::from_min_size(
        Pos2::new(pane.max.x - 12.0 - size.x, pane.min.y + 12.0),
        size,
    );
    let (_, [r, g, b]) = crate::compose::verdict(result);
    painter.rect_filled(rect, 6.0, Color32::from_rgb(r, g, b));
    painter.galley(rect.min + egui::vec2(16.0, 6.0), galley, Color32::WHITE);
}
