//! How a picture is divided (pure arithmetic, shared by the window and snapshots): one view of every serve (overlay), or two to four panes side by
//! side, one serve each (split).

/// The most panes a split view has.
pub const MAX_SPLIT_PANES: usize = 4;

/// The gap between split panes (px), left in the clear colour so panes read as separate.
pub const PANE_GAP_PX: u32 = 2;

/// All serves in one view, or one pane per serve.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Layout {
    /// Every serve in one view, in its colour.
    #[default]
    Overlay,
    /// One pane per serve (up to [`MAX_SPLIT_PANES`]), side by side on one clock.
    Split,
}

/// The rectangles (x, y, width, height, px) of `count` panes in `area_px`: one, two or three
/// side by side; four in a 2×2 grid. Each is at least 1×1 px.
pub fn pane_rects_px(area_px: [u32; 4], count: usize) -> Vec<[u32; 4]> {
    let [x0, y0, w, h] = area_px;
    let count = count.clamp(1, MAX_SPLIT_PANES) as u32;
    let (columns, rows) = if count == 4 { (2, 2) } else { (count, 1) };
    let cell = |i: u32, n: u32, start: u32, length: u32| {
        // Edges at whole pixels; the gap is taken from the cell after each edge.
        let a = start + length * i / n;
        let b = start + length * (i + 1) / n;
        let gap = if i > 0 { PANE_GAP_PX.min(b - a - 1) } else { 0 };
        (a + gap, (b - a - gap).max(1))
    };
    (0..count)
        .map(|i| {
            let (x, width) = cell(i % columns, columns, x0, w.max(1));
            let (y, height) = cell(i / columns, rows, y0, h.max(1));
            [x, y, width, height]
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn panes_tile_the_area_with_gaps_and_four_make_a_grid() {
        assert_eq!(pane_rects_px([0, 0, 1280, 720], 1), vec![[0, 0, 1280, 720]]);
        assert_eq!(
            pane_rects_px([0, 0, 1280, 720], 2),
            vec![[0, 0, 640, 720], [642, 0, 638, 720]]
        );
        let four = pane_rects_px([100, 0, 1000, 600], 4);
        assert_eq!(four[0], [100, 0, 500, 300]);
        assert_eq!(four[3], [602, 302, 498, 298]);
    }
}
