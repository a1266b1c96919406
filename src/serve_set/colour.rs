//! Colours as serve-set files write them: `"#RRGGBB"` (sRGB hex, as DESIGN.md quotes them).

/// `0xE69F00` as `"#E69F00"`.
pub fn format_colour(colour_srgb: u32) -> String {
    format!("#{:06X}", colour_srgb & 0xFF_FFFF)
}

/// `"#E69F00"` (or `"E69F00"`, any case) as `0xE69F00`; `None` for anything else.
pub fn parse_colour(text: &str) -> Option<u32> {
    let hex = text.trim().strip_prefix('#').unwrap_or(text.trim());
    if hex.len() != 6 || !hex.chars().all(|c| c.is_ascii_hexdigit()) {
        return None;
    }
    u32::from_str_radix(hex, 16).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn colours_round_trip_and_bad_ones_are_refused() {
        assert_eq!(parse_colour("#e69f00"), Some(0xE69F00));
        assert_eq!(format_colour(0x0072B2), "#0072B2");
        assert_eq!(parse_colour(&format_colour(0x56B4E9)), Some(0x56B4E9));
        for bad in ["red", "#12345", "#1234567", "#GG0000", ""] {
            assert_eq!(parse_colour(bad), None, "{bad}");
        }
    }
}
