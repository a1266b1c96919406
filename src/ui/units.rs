//! The speed unit the user picked, and conversions at the edge of the UI (everything behind
//! the sliders is SI).

use serde::{Deserialize, Serialize};

use crate::physics::units::{KMH_PER_MPS, MPH_PER_MPS};

/// How speeds are shown and typed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum SpeedUnit {
    /// Kilometres per hour (TV graphics outside the US).
    #[default]
    Kmh,
    /// Miles per hour.
    Mph,
    /// Metres per second (SI).
    Mps,
}

impl SpeedUnit {
    /// Every unit, in the order the picker lists them.
    pub const ALL: [SpeedUnit; 3] = [SpeedUnit::Kmh, SpeedUnit::Mph, SpeedUnit::Mps];

    /// How lengths are written beside speeds in this unit: feet and inches with mph,
    /// metric otherwise.
    pub fn lengths(self) -> crate::lengths::LengthUnits {
        match self {
            SpeedUnit::Mph => crate::lengths::LengthUnits::Imperial,
            SpeedUnit::Kmh | SpeedUnit::Mps => crate::lengths::LengthUnits::Metric,
        }
    }

    /// The unit's symbol.
    pub fn symbol(self) -> &'static str {
        match self {
            SpeedUnit::Kmh => "km/h",
            SpeedUnit::Mph => "mph",
            SpeedUnit::Mps => "m/s",
        }
    }

    /// How many of this unit make one m/s.
    pub fn per_mps(self) -> f64 {
        match self {
            SpeedUnit::Kmh => KMH_PER_MPS,
            SpeedUnit::Mph => MPH_PER_MPS,
            SpeedUnit::Mps => 1.0,
        }
    }

    /// A speed in m/s, in this unit.
    pub fn from_mps(self, speed_mps: f64) -> f64 {
        speed_mps * self.per_mps()
    }

    /// A speed in this unit, in m/s.
    pub fn to_mps(self, speed: f64) -> f64 {
        speed / self.per_mps()
    }

    /// "123 km/h" with no decimals for km/h and mph, one for m/s.
    pub fn format(self, speed_mps: f64) -> String {
        let value = self.from_mps(speed_mps);
        match self {
            SpeedUnit::Mps => format!("{value:.1} {}", self.symbol()),
            _ => format!("{value:.0} {}", self.symbol()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn conversions_round_trip_and_match_the_definitions() {
        // 1 mph = 0.44704 m/s exactly (international mile).
        assert!((SpeedUnit::Mph.to_mps(1.0) - 0.44704).abs() < 1e-12);
        assert!((SpeedUnit::Kmh.from_mps(50.0) - 180.0).abs() < 1e-12);
        for unit in SpeedUnit::ALL {
            assert!((unit.to_mps(unit.from_mps(47.3)) - 47.3).abs() < 1e-9);
        }
    }
}
