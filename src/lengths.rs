//! Lengths as people read them: metric, or feet and inches for those who read speeds in mph
//! ([`crate::ui::SpeedUnit::lengths`]). Everything behind is SI; these only write text.
//!
//! Margins of a line call keep millimetres up to [`MM_MARGIN_MAX_MM`] (Hawk-Eye's own
//! precision for a close call) and go to metres beyond ("OUT −3.19 m", not "−3193 mm").

/// The largest margin written in millimetres (mm); larger ones are written in metres.
pub const MM_MARGIN_MAX_MM: f64 = 100.0;

/// Inches in a metre (1 in = 25.4 mm exactly).
pub const INCHES_PER_M: f64 = 1000.0 / 25.4;

/// How lengths are written.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum LengthUnits {
    /// Metres, centimetres, millimetres.
    #[default]
    Metric,
    /// Feet and inches.
    Imperial,
}

impl LengthUnits {
    /// A call's signed margin: "+404 mm" up to 10 cm ("+0.40 m" beyond); "+15.9 in" under a
    /// foot ("−10 ft 6 in" beyond).
    pub fn margin(self, margin_mm: f64) -> String {
        match self {
            Self::Metric if margin_mm.abs() <= MM_MARGIN_MAX_MM => format!("{margin_mm:+.0} mm"),
            Self::Metric => format!("{:+.2} m", margin_mm / 1e3),
            Self::Imperial => {
                let inches = margin_mm / 25.4;
                if inches.abs() < 12.0 {
                    format!("{inches:+.1} in")
                } else {
                    let sign = if inches < 0.0 { "-" } else { "+" };
                    format!("{sign}{}", feet_and_inches(inches.abs()))
                }
            }
        }
    }

    /// A height or a length of a few metres: "1.18 m", "3 ft 10 in".
    pub fn height(self, m: f64) -> String {
        match self {
            Self::Metric => format!("{m:.2} m"),
            Self::Imperial if m < 0.0 => format!("-{}", feet_and_inches(-m * INCHES_PER_M)),
            Self::Imperial => feet_and_inches(m * INCHES_PER_M),
        }
    }

    /// A small gap (the net clearance): "23 cm", "9.1 in".
    pub fn clearance(self, m: f64) -> String {
        match self {
            Self::Metric => format!("{:.0} cm", m * 100.0),
            Self::Imperial => format!("{:.1} in", m * INCHES_PER_M),
        }
    }

    /// A coordinate on the court: "17.60 m", "57.74 ft"; `signed` writes "+" too.
    pub fn position(self, m: f64, signed: bool) -> String {
        let (per_m, _, unit) = self.position_scale();
        let value = m * per_m;
        if signed {
            format!("{value:+.2} {unit}")
        } else {
            format!("{value:.2} {unit}")
        }
    }
}

impl LengthUnits {
    /// How a table writes a small gap: (its unit per metre, decimals, the unit's symbol).
    pub fn clearance_scale(self) -> (f64, usize, &'static str) {
        match self {
            Self::Metric => (100.0, 0, "cm"),
            Self::Imperial => (INCHES_PER_M, 1, "in"),
        }
    }

    /// How a table writes a court coordinate or a height: (per metre, decimals, symbol).
    pub fn position_scale(self) -> (f64, usize, &'static str) {
        match self {
            Self::Metric => (1.0, 2, "m"),
            Self::Imperial => (INCHES_PER_M / 12.0, 2, "ft"),
        }
    }
}

/// A non-negative length in inches as "3 ft 10 in" (to the nearest inch; "11 in" under a
/// foot).
fn feet_and_inches(inches: f64) -> String {
    let whole = inches.round() as i64;
    let (feet, rest) = (whole / 12, whole % 12);
    if feet == 0 {
        format!("{rest} in")
    } else {
        format!("{feet} ft {rest} in")
    }
}

#[cfg(test)]
mod tests {
    use super::LengthUnits::{Imperial, Metric};

    #[test]
    fn margins_go_to_metres_past_ten_centimetres_and_to_feet_past_a_foot() {
        assert_eq!(Metric.margin(404.0), "+0.40 m");
        assert_eq!(Metric.margin(-3193.0), "-3.19 m");
        assert_eq!(Metric.margin(37.0), "+37 mm");
        assert_eq!(Metric.margin(-100.0), "-100 mm");
        // 404 mm = 15.9 in = 1 ft 4 in; 37 mm = 1.5 in; 3193 mm = 125.7 in = 10 ft 6 in.
        assert_eq!(Imperial.margin(404.0), "+1 ft 4 in");
        assert_eq!(Imperial.margin(37.0), "+1.5 in");
        assert_eq!(Imperial.margin(-3193.0), "-10 ft 6 in");
    }

    #[test]
    fn heights_clearances_and_positions_convert_exactly() {
        // 1.18 m = 46.46 in = 3 ft 10 in; 0.23 m = 9.06 in; 17.60 m = 57.74 ft.
        assert_eq!(Metric.height(1.18), "1.18 m");
        assert_eq!(Imperial.height(1.18), "3 ft 10 in");
        assert_eq!(Metric.clearance(0.23), "23 cm");
        assert_eq!(Imperial.clearance(0.23), "9.1 in");
        assert_eq!(Metric.position(17.6, false), "17.60 m");
        assert_eq!(Imperial.position(17.6, false), "57.74 ft");
        assert_eq!(Imperial.position(-0.35, true), "-1.15 ft");
    }
}
