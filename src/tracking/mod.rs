//! Tracked serves: what a ball-tracking system (Hawk-Eye) recorded of a real serve, in the
//! project's world frame, and the readers of the files it is published in.
//!
//! A tracked serve has the ball at the racket's impact, its radar speed, and as many of the
//! net crossing, the first bounce and the returner's contact as were recorded. `analysis::fit`
//! reconstructs the launch from them; `analysis::calibrate` fits a surface to many of them.
//!
//! Depends on nothing of the program but glam: no physics, no UI.

pub mod courtvision;

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Half the court's length (m): the net plane in Hawk-Eye's frame is x = 0, in ours y = 11.885.
const HALF_COURT_M: f64 = 11.885;

/// The kind of court a tracked serve was played on, where its source says so.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[derive(strum::IntoStaticStr, strum::EnumString, strum::VariantNames)]
#[strum(serialize_all = "lowercase")]
pub enum CourtKind {
    /// An acrylic hard court (Australian Open, US Open).
    Hard,
    /// Clay (Roland Garros).
    Clay,
    /// Grass (Wimbledon).
    Grass,
}

impl CourtKind {
    /// The lowercase name, as files and flags write it (also the matching surface preset's).
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The surface preset of this kind of court.
    pub fn preset(self) -> crate::physics::surface::SurfacePreset {
        use crate::physics::surface::SurfacePreset;
        match self {
            CourtKind::Hard => SurfacePreset::Hard,
            CourtKind::Clay => SurfacePreset::Clay,
            CourtKind::Grass => SurfacePreset::Grass,
        }
    }

    /// The court of a CourtVision match id or file name (`atp_australian_open_2020MS101`):
    /// the Australian and US Opens are hard, Roland Garros clay, Wimbledon grass.
    pub fn of_event(id: &str) -> Option<Self> {
        let id = id.to_ascii_lowercase();
        if id.contains("australian") || id.contains("us_open") {
            Some(CourtKind::Hard)
        } else if id.contains("roland") || id.contains("french") {
            Some(CourtKind::Clay)
        } else if id.contains("wimbledon") {
            Some(CourtKind::Grass)
        } else {
            None
        }
    }
}

/// The half of the court a serve is struck from and into (the server's right is the deuce
/// court).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
#[derive(strum::IntoStaticStr, strum::EnumString, strum::VariantNames, strum::EnumIter)]
#[strum(serialize_all = "lowercase")]
pub enum CourtSide {
    /// The deuce court (CourtVision's `DeuceCourt`).
    Deuce,
    /// The advantage court (`AdCourt`).
    Ad,
}

impl CourtSide {
    /// The lowercase name, as files and flags write it.
    pub fn name(self) -> &'static str {
        self.into()
    }

    /// The side a CourtVision `court_side` value names (`DeuceCourt`, `AdCourt`, or the short
    /// names).
    pub fn of_courtvision(text: &str) -> Option<Self> {
        let t = text.trim().to_ascii_lowercase();
        match t.strip_suffix("court").unwrap_or(&t) {
            "deuce" => Some(CourtSide::Deuce),
            "ad" => Some(CourtSide::Ad),
            _ => None,
        }
    }
}

/// One tracked serve, in the project's world frame (docs/physics.md §1): ball-centre
/// positions in m, +y from the server toward the net. A serve set keeps it as the serve's
/// `[serve.tracked]` table, with these keys.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TrackedServe {
    /// Where it comes from: the match id and the source's point id (`match/point`).
    pub id: String,
    /// The court, where the source names the event.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub court: Option<CourtKind>,
    /// 1 for a first serve, 2 for a second.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub serve_number: Option<u8>,
    /// The server's id in the source (CourtVision's `server_id`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub server: Option<String>,
    /// The half of the court served from and into.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub side: Option<CourtSide>,
    /// Radar speed (m/s): the launch speed.
    pub speed_mps: f64,
    /// Ball centre at the racket's impact.
    pub impact_m: DVec3,
    /// Ball centre as it crossed the net plane.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub net_m: Option<DVec3>,
    /// Ball centre at the first bounce.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bounce_m: Option<DVec3>,
    /// Ball centre at the returner's contact (none for an ace or a serve not reached).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub return_m: Option<DVec3>,
}

/// Where a tracked point may be (m, our frame, per axis x, y, z): the court and well beyond
/// it (a return struck 10 m behind the baseline, a lob), never below the ground.
pub const POINT_RANGES_M: [(f64, f64); 3] = [(-20.0, 20.0), (-10.0, 45.0), (0.0, 10.0)];
/// Where a serve may be struck from (m, our frame): where a serve file's contact may be.
pub const IMPACT_RANGES_M: [(f64, f64); 3] = crate::physics::accepted::POSITION_M;

/// Why a value is outside `ranges`, naming it as `name` and its axis; `None` if inside.
pub fn point_out_of_range(name: &str, p: [f64; 3], ranges: [(f64, f64); 3]) -> Option<String> {
    p.iter()
        .zip(ranges)
        .zip(["x", "y", "z"])
        .find(|((v, (lo, hi)), _)| !v.is_finite() || **v < *lo || **v > *hi)
        .map(|((v, (lo, hi)), axis)| {
            format!("{name} {axis}: {v} is out of range; accepted {lo} to {hi} m")
        })
}

impl TrackedServe {
    /// Refuses a serve whose values no tracking system records: the speed, the points and the
    /// serve number within their ranges; the message names the value and its range.
    pub fn check(&self) -> Result<(), String> {
        let (lo, hi) = crate::physics::accepted::SPEED_KMH;
        if !(lo..=hi).contains(&(self.speed_mps * 3.6)) {
            return Err(format!(
                "speed_mps: {} m/s ({:.1} km/h) is out of range; accepted {lo} to {hi} km/h",
                self.speed_mps,
                self.speed_mps * 3.6
            ));
        }
        if let Some(n) = self.serve_number.filter(|n| !(1..=2).contains(n)) {
            return Err(format!("serve_number: {n}; accepted 1 or 2"));
        }
        let points = [
            ("impact_m", Some(self.impact_m), IMPACT_RANGES_M),
            ("net_m", self.net_m, POINT_RANGES_M),
            ("bounce_m", self.bounce_m, POINT_RANGES_M),
            ("return_m", self.return_m, POINT_RANGES_M),
        ];
        for (name, point, ranges) in points {
            if let Some(why) = point.and_then(|p| point_out_of_range(name, p.to_array(), ranges)) {
                return Err(why);
            }
        }
        Ok(())
    }
}

/// Hawk-Eye's frame → ours: Hawk-Eye has x along the court (net at x = 0), y across it and z
/// up. The server stands at x < 0 (then s = +1) or x > 0 (s = −1):
/// x_ours = −s·y, y_ours = s·x + 11.885, z_ours = z.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HawkEyeFrame {
    /// +1 when the server is at negative Hawk-Eye x, −1 otherwise.
    side: f64,
}

impl HawkEyeFrame {
    /// The frame of a serve struck at Hawk-Eye x = `impact_x_m`.
    pub fn of_impact(impact_x_m: f64) -> Self {
        Self {
            side: if impact_x_m < 0.0 { 1.0 } else { -1.0 },
        }
    }

    /// A Hawk-Eye point in the project's frame.
    pub fn world_from_hawkeye(&self, p: DVec3) -> DVec3 {
        DVec3::new(-self.side * p.y, self.side * p.x + HALF_COURT_M, p.z)
    }

    /// A project-frame point back in Hawk-Eye's frame (for reports in the source's terms).
    pub fn hawkeye_from_world(&self, p: DVec3) -> DVec3 {
        DVec3::new(self.side * (p.y - HALF_COURT_M), -self.side * p.x, p.z)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_serve_from_negative_x_goes_up_our_y_axis() {
        // README of the calibration data: s = +1 when hit_x < 0.
        let frame = HawkEyeFrame::of_impact(-11.483);
        let impact = frame.world_from_hawkeye(DVec3::new(-11.483, 1.302, 2.908));
        assert!((impact - DVec3::new(-1.302, 0.402, 2.908)).length() < 1e-12);
        let net = frame.world_from_hawkeye(DVec3::new(0.0, -2.209, 1.136));
        assert!((net - DVec3::new(2.209, 11.885, 1.136)).length() < 1e-12);
        let back = frame.hawkeye_from_world(net);
        assert!((back - DVec3::new(0.0, -2.209, 1.136)).length() < 1e-12);
    }

    #[test]
    fn a_serve_from_positive_x_is_turned_round() {
        let frame = HawkEyeFrame::of_impact(11.272);
        let impact = frame.world_from_hawkeye(DVec3::new(11.272, 0.912, 2.656));
        // Behind the baseline at +11.885 → y just above 0; Hawk-Eye +y is then our +x.
        assert!((impact - DVec3::new(0.912, 0.613, 2.656)).length() < 1e-12);
        let bounce = frame.world_from_hawkeye(DVec3::new(-4.841, -0.778, 0.03));
        assert!((bounce - DVec3::new(-0.778, 16.726, 0.03)).length() < 1e-12);
    }

    #[test]
    fn events_name_their_court() {
        assert_eq!(
            CourtKind::of_event("atp_australian_open_2020MS101"),
            Some(CourtKind::Hard)
        );
        assert_eq!(
            CourtKind::of_event("wta_roland_garros_2020SD001_pbp.csv"),
            Some(CourtKind::Clay)
        );
        assert_eq!(CourtKind::of_event("club_final"), None);
    }
}
