//! Pictures drawn on the CPU without a GPU or a font file: the service-window heatmap and the
//! placement chart.
//!
//! Depends on `analysis` (what it draws) and nothing of the renderer or the UI, so the
//! headless commands can draw it anywhere.

pub mod pixel_font;
pub mod placement;
pub mod sweep_map;
pub mod window_map;

/// An sRGB RGBA picture, rows top first.
#[derive(Clone, Debug, PartialEq)]
pub struct Canvas {
    /// Width and height (px).
    pub size_px: [u32; 2],
    /// sRGB RGBA bytes.
    pub rgba: Vec<u8>,
}

impl Canvas {
    /// A picture filled with one colour.
    pub fn filled(size_px: [u32; 2], colour: [u8; 3]) -> Self {
        let pixels = size_px[0] as usize * size_px[1] as usize;
        let mut rgba = Vec::with_capacity(pixels * 4);
        for _ in 0..pixels {
            rgba.extend_from_slice(&[colour[0], colour[1], colour[2], 255]);
        }
        Self { size_px, rgba }
    }

    /// Sets one pixel; points outside the picture are ignored.
    pub fn plot(&mut self, x: i64, y: i64, colour: [u8; 3]) {
        let [w, h] = self.size_px;
        if x < 0 || y < 0 || x >= i64::from(w) || y >= i64::from(h) {
            return;
        }
        let i = (y as usize * w as usize + x as usize) * 4;
        self.rgba[i..i + 3].copy_from_slice(&colour);
    }

    /// Fills the rectangle with its top-left corner at (x, y), clipped to the picture.
    pub fn fill_rect(&mut self, x: i64, y: i64, w: i64, h: i64, colour: [u8; 3]) {
        for yy in y..y + h {
            for xx in x..x + w {
                self.plot(xx, yy, colour);
            }
        }
    }

    /// The colour of a pixel (for tests).
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 3] {
        let i = (y as usize * self.size_px[0] as usize + x as usize) * 4;
        [self.rgba[i], self.rgba[i + 1], self.rgba[i + 2]]
    }

    /// Draws text in the pixel font with its top-left corner at (x, y).
    pub fn text(&mut self, text: &str, x: i64, y: i64, scale: u32, colour: [u8; 3]) {
        pixel_font::draw_text(text, x, y, scale, |px, py| self.plot(px, py, colour));
    }
}
