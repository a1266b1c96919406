//! Serves mirrored about the court's centre line: the other court (deuce ↔ ad) and the other
//! hand (right ↔ left), and the left-handed versions of the coaching presets.
//!
//! A mirror image in the plane x = 0 turns a position or a velocity (x, y, z) into
//! (−x, y, z) and an axial vector such as the spin (ωx, ωy, ωz) into (ωx, −ωy, −ωz). In the
//! editor's terms: the contact's lateral position and the azimuth change sign (the other
//! court), and so do the sidespin and the gyro spin, about axes with a y or z part (the other
//! hand); the topspin, about the x axis, is kept. Both together are the exact mirror image,
//! which flies the mirrored path (a test checks the landing point).

use super::ServeEdit;

/// `v` mirrored: its negative, with a zero kept 0 (not the −0 the editor would show as
/// "-0 rpm").
fn mirrored(v: f64) -> f64 {
    if v == 0.0 {
        0.0
    } else {
        -v
    }
}

/// What a left-handed preset's name adds to its right-handed preset's name.
pub const LEFT_HANDED: &str = " (left-handed)";

impl ServeEdit {
    /// The same serve from the other half of the court (deuce ↔ ad) by the same hand: the
    /// contact point and the aim mirrored about the centre line, the spins kept.
    pub fn other_court(&self) -> Self {
        Self {
            lateral_m: mirrored(self.lateral_m),
            azimuth_deg: mirrored(self.azimuth_deg),
            ..self.clone()
        }
    }

    /// The same serve hit by the other hand from the same place: the sidespin and the gyro
    /// spin mirrored (a right-hander's slice curves the ball to his left, a left-hander's to
    /// his right).
    pub fn other_hand(&self) -> Self {
        Self {
            sidespin_rpm: mirrored(self.sidespin_rpm),
            gyro_rpm: mirrored(self.gyro_rpm),
            ..self.clone()
        }
    }

    /// The court this serve is hit from (and the box it is served into).
    pub fn court_side(&self) -> crate::physics::BoxSide {
        crate::physics::BoxSide::for_server_x(self.lateral_m)
    }
}

/// The left-handed version of the coaching preset `base`: its exact mirror image (a
/// left-hander serving from the ad court as the right-hander does from the deuce court).
pub fn left_handed(base: &ServeEdit) -> ServeEdit {
    ServeEdit {
        name: format!("{}{LEFT_HANDED}", base.name),
        ..base.other_court().other_hand()
    }
}
