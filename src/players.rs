//! The figures drawn for scale: a server at the contact point and a receiver where the user
//! puts them, so that a height reads against a body ("1.4 m at the receiver: shoulder
//! height"). Their settings, with the ranges every reader of them (the state file, the
//! window's controls, `snapshot`'s flags) takes from here, and the scene data they become.

use glam::Vec2;
use serde::{Deserialize, Serialize};

use crate::physics::court;
use crate::physics::Trajectory;
use crate::render::Players;

/// Where the receiver may stand across the court (m, world x).
pub const RECEIVER_X_RANGE_M: (f64, f64) = (-8.0, 8.0);
/// How far behind the far baseline the receiver may stand (m; negative: inside the court).
pub const RECEIVER_BEHIND_RANGE_M: (f64, f64) = (-3.0, 8.0);

/// Whether the figures are drawn and where the receiver stands.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default)]
pub struct PlayerSettings {
    /// Draw the server and the receiver.
    pub shown: bool,
    /// The receiver's position across the court (m, world x; the default stands in the
    /// deuce box's half, where a serve from the right of the centre mark goes).
    pub receiver_x_m: f64,
    /// How far behind the far baseline the receiver stands (m).
    pub receiver_behind_m: f64,
}

impl Default for PlayerSettings {
    fn default() -> Self {
        Self {
            shown: true,
            receiver_x_m: -2.5,
            receiver_behind_m: 0.8,
        }
    }
}

/// The receiver's settings: key, meaning, range and default, once for the state file's
/// checks, `snapshot`'s flags and their help.
fn receiver_fields(s: &PlayerSettings) -> [(&'static str, &'static str, f64, (f64, f64)); 2] {
    [
        (
            "receiver_x_m",
            "the receiver's position across the court (m, world x; 0 is the centre line)",
            s.receiver_x_m,
            RECEIVER_X_RANGE_M,
        ),
        (
            "receiver_behind_m",
            "how far behind the far baseline the receiver stands (m; negative: inside the court)",
            s.receiver_behind_m,
            RECEIVER_BEHIND_RANGE_M,
        ),
    ]
}

/// The help of `snapshot`'s flag for setting `key`: its meaning, range and default.
pub fn flag_help(key: &str) -> String {
    receiver_fields(&PlayerSettings::default())
        .into_iter()
        .find(|(k, ..)| *k == key)
        .map_or_else(String::new, |(_, meaning, default, (lo, hi))| {
            let r = crate::physics::error::readable;
            format!(
                "With --players: {meaning}; {} to {}, default {}",
                r(lo),
                r(hi),
                r(default)
            )
        })
}

impl PlayerSettings {
    /// The first setting out of its range, named by `name_of` (its state-file key or its
    /// flag) with the range.
    pub fn check(&self, name_of: impl Fn(&str) -> String) -> Result<(), String> {
        for (field, _, value, (lo, hi)) in receiver_fields(self) {
            if !(lo..=hi).contains(&value) {
                return Err(format!(
                    "{}: {} is out of range; accepted {} to {} m",
                    name_of(field),
                    crate::physics::error::readable(value),
                    crate::physics::error::readable(lo),
                    crate::physics::error::readable(hi)
                ));
            }
        }
        Ok(())
    }

    /// The figures of a scene whose server hits `trajectory` (its first point is the
    /// contact), or `None` when they are not shown.
    pub fn players_for(&self, trajectory: Option<&Trajectory>) -> Option<Players> {
        let contact = trajectory?.samples.first()?.position_m.as_vec3();
        self.shown.then(|| Players {
            server_contact_m: contact,
            receiver_feet_m: Vec2::new(
                self.receiver_x_m as f32,
                court::FAR_BASELINE_Y_M as f32 + self.receiver_behind_m as f32,
            ),
        })
    }
}
