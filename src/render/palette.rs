//! The colours of the scene, as sRGB hex values (the way "The look" in DESIGN.md quotes them),
//! and their conversion to the linear values the shaders light.

/// Okabe–Ito palette (Okabe & Ito 2008, "Color Universal Design"), ordered for trails on a
/// blue or green court: the blue (#0072B2) comes last of its seven colours because it is the
/// one that sinks into a hard court, and the yellow late because it is close to the ball. An
/// eighth, for a full set of eight serves: the palette's black, lightened to a mid grey that
/// shows on every court.
pub const TRAIL_COLOURS_SRGB: [u32; 8] = [
    0xE69F00, // orange
    0x56B4E9, // sky blue
    0xCC79A7, // reddish purple
    0xD55E00, // vermillion
    0x009E73, // bluish green
    0xF0E442, // yellow
    0x0072B2, // blue
    0xA0A0A0, // grey
];

/// Trail colour of the `index`-th serve (the palette repeats after eight serves).
pub fn trail_colour_srgb(index: usize) -> u32 {
    TRAIL_COLOURS_SRGB[index % TRAIL_COLOURS_SRGB.len()]
}

/// Hard court inside the doubles lines (US Open blue).
pub const HARD_INSIDE_SRGB: u32 = 0x3A5F8A;
/// Hard court surround (US Open green).
pub const HARD_SURROUND_SRGB: u32 = 0x5F8F4E;
/// Clay (terre battue).
pub const CLAY_INSIDE_SRGB: u32 = 0xC0603A;
/// Clay surround: the same clay, slightly darker.
pub const CLAY_SURROUND_SRGB: u32 = 0xA8532F;
/// Grass.
pub const GRASS_SRGB: u32 = 0x5C8A3A;
/// Worn grass near the baselines: paler, browner.
pub const GRASS_WORN_SRGB: u32 = 0x9A9A5A;
/// Court lines, net tape, centre strap.
pub const LINE_WHITE_SRGB: u32 = 0xF4F4F0;
/// Ball felt, optic yellow.
pub const BALL_SRGB: u32 = 0xCCFF00;
/// Ball seam.
pub const SEAM_SRGB: u32 = 0xFFFFFF;
/// Net posts and singles sticks.
pub const POST_SRGB: u32 = 0x1E4D2B;
/// The figures drawn for scale: a muted slate, matte.
pub const FIGURE_SRGB: u32 = 0x5B6674;
/// Their rackets.
pub const RACKET_SRGB: u32 = 0x202226;
/// Net mesh cords.
pub const NET_MESH_SRGB: u32 = 0x141A16;
/// The grounds beyond the venue's floor, out to the horizon: a dark, muted green, so that no
/// view looks out over a void.
pub const APRON_SRGB: u32 = 0x44593F;
/// Backdrop boards behind a hard court's baselines (dark blue).
pub const BACKDROP_HARD_SRGB: u32 = 0x1B3350;
/// Backdrop boards behind clay and grass courts (dark green).
pub const BACKDROP_GREEN_SRGB: u32 = 0x1F4A36;
/// Stands, lowest rows (the crowd in shade).
pub const STAND_LOW_SRGB: u32 = 0x46505E;
/// Stands, top rows.
pub const STAND_HIGH_SRGB: u32 = 0x6A7482;
/// Sky at the zenith.
pub const SKY_ZENITH_SRGB: u32 = 0x4F86C6;
/// Sky at the horizon.
pub const SKY_HORIZON_SRGB: u32 = 0xC8DCEC;

/// One sRGB channel (0–1) to linear.
pub fn linear_from_srgb_channel(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        ((c + 0.055) / 1.055).powf(2.4)
    }
}

/// An sRGB hex colour (0xRRGGBB) to linear RGBA with the given alpha.
pub fn linear_rgba(hex_srgb: u32, alpha: f32) -> [f32; 4] {
    let channel =
        |shift: u32| linear_from_srgb_channel(((hex_srgb >> shift) & 0xFF) as f32 / 255.0);
    [channel(16), channel(8), channel(0), alpha]
}

/// An sRGB hex colour as its three 8-bit channels.
pub fn srgb_bytes(hex_srgb: u32) -> [u8; 3] {
    [
        ((hex_srgb >> 16) & 0xFF) as u8,
        ((hex_srgb >> 8) & 0xFF) as u8,
        (hex_srgb & 0xFF) as u8,
    ]
}

/// Linear RGB scaled by `factor` (for darker surrounds and speed shading), alpha kept.
pub fn scaled(rgba: [f32; 4], factor: f32) -> [f32; 4] {
    [
        rgba[0] * factor,
        rgba[1] * factor,
        rgba[2] * factor,
        rgba[3],
    ]
}

/// Linear interpolation between two linear colours.
pub fn mix(a: [f32; 4], b: [f32; 4], t: f32) -> [f32; 4] {
    let t = t.clamp(0.0, 1.0);
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
        a[3] + (b[3] - a[3]) * t,
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_full_serve_set_gets_eight_different_trail_colours() {
        let colours: std::collections::BTreeSet<u32> = (0..TRAIL_COLOURS_SRGB.len())
            .map(trail_colour_srgb)
            .collect();
        assert_eq!(colours.len(), 8);
    }

    #[test]
    fn srgb_round_numbers_convert_as_the_standard_says() {
        // IEC 61966-2-1: sRGB 0.5 is linear 0.214; 1 stays 1, 0 stays 0.
        assert!((linear_from_srgb_channel(0.5) - 0.2140).abs() < 1e-3);
        assert_eq!(linear_rgba(0xFFFFFF, 1.0), [1.0, 1.0, 1.0, 1.0]);
        assert_eq!(linear_rgba(0x000000, 0.5), [0.0, 0.0, 0.0, 0.5]);
    }
}
