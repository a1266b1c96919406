//! Aerodynamic models: drag and lift coefficients, spin decay (PHYSICS.md §2).

use glam::DVec3;
use serde::{Deserialize, Serialize};

/// Which drag/lift model flies the ball.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum AeroModel {
    /// Cross 2020 (Sports Eng. 23:9): C_D = 0.55, C_L = min(0.6·S, 0.35) (the cap as in
    /// Tenmulate), spin decay k_s.
    #[default]
    Cross2020,
    /// Štěpánek 1988: C_D = 0.508 + (22.503 + 4.196·S^−2.5)^−0.4, C_L = 1/(2.022 + 0.981/S),
    /// spin decay k_s.
    Stepanek1988,
    /// The seed report's model ("Chadwick 2003"): C_D = 0.53, C_L = 1/(2 + |v|/(R|ω|)) with
    /// the full |ω|, no spin decay.
    Seed,
}

impl AeroModel {
    /// The name used on the command line and in files.
    pub fn name(self) -> &'static str {
        match self {
            AeroModel::Cross2020 => "cross2020",
            AeroModel::Stepanek1988 => "stepanek1988",
            AeroModel::Seed => "seed",
        }
    }

    /// Parses a command-line name.
    pub fn from_name(name: &str) -> Option<Self> {
        [
            AeroModel::Cross2020,
            AeroModel::Stepanek1988,
            AeroModel::Seed,
        ]
        .into_iter()
        .find(|m| m.name() == name)
    }

    /// The model's own drag coefficient at spin parameter `s` (before any `--cd` override).
    pub fn drag_coefficient(self, s: f64) -> f64 {
        match self {
            AeroModel::Cross2020 => 0.55,
            AeroModel::Stepanek1988 => {
                if s <= 0.0 {
                    0.508
                } else {
                    0.508 + (22.503 + 4.196 * s.powf(-2.5)).powf(-0.4)
                }
            }
            AeroModel::Seed => 0.53,
        }
    }

    /// Lift coefficient at spin parameter `s` (validated models; S clamped to [0, 1], the
    /// range the underlying wind-tunnel data roughly cover).
    pub fn lift_coefficient(self, s: f64) -> f64 {
        let s = s.clamp(0.0, 1.0);
        match self {
            AeroModel::Cross2020 => (0.6 * s).min(0.35),
            AeroModel::Stepanek1988 => {
                if s <= 0.0 {
                    0.0
                } else {
                    1.0 / (2.022 + 0.981 / s)
                }
            }
            // The seed's C_L is 1/(2 + |v|/(R|ω|)) with the full |ω|; for spin perpendicular
            // to the velocity that is this function of S (see `AeroParams::derivatives`).
            AeroModel::Seed => {
                if s <= 0.0 {
                    0.0
                } else {
                    1.0 / (2.0 + 1.0 / s)
                }
            }
        }
    }

    /// Whether spin decays in flight under this model.
    pub fn spin_decays(self) -> bool {
        !matches!(self, AeroModel::Seed)
    }
}

/// Spin decay rate per metre of air travelled: dω/dt = −k_s |v_rel| ω (Cross & Lindsey 2014:
/// 2 % lost over 6.4 m).
pub const SPIN_DECAY_PER_M: f64 = 3.16e-3;

/// The aerodynamic parameters of one flight, resolved once before stepping.
#[derive(Clone, Copy, Debug)]
pub struct AeroParams {
    /// The model.
    pub model: AeroModel,
    /// ρA/(2m) (1/m).
    pub k_per_m: f64,
    /// Ball radius (m).
    pub radius_m: f64,
    /// A fixed C_D replacing the model's own, if set.
    pub drag_override: Option<f64>,
    /// Gravity along −z (m/s²).
    pub gravity_mps2: f64,
    /// Wind velocity (m/s).
    pub wind_mps: DVec3,
    /// Spin decay per metre (0 for no decay).
    pub spin_decay_per_m: f64,
}

impl AeroParams {
    /// Acceleration (m/s²) and spin rate of change (rad/s²) for velocity `v` and spin `w`.
    ///
    /// This runs four times per step, so it avoids square roots and divisions where the
    /// algebra allows: below its cap, Cross 2020's lift k·0.6S·|v|²·unit(ω × v) is exactly
    /// 0.6·k·R·(ω × v).
    #[inline(always)]
    pub fn derivatives(&self, v: DVec3, w: DVec3) -> (DVec3, DVec3) {
        let v_rel = v - self.wind_mps;
        let speed2 = v_rel.length_squared();
        let gravity = DVec3::new(0.0, 0.0, -self.gravity_mps2);
        if speed2 <= 0.0 {
            return (gravity, DVec3::ZERO);
        }
        let speed = speed2.sqrt();
        let w_cross_v = w.cross(v_rel);
        let w_cross_v2 = w_cross_v.length_squared();
        let r = self.radius_m;
        let k = self.k_per_m;
        let (cd, lift) = match self.model {
            AeroModel::Cross2020 => {
                // S = R|ω × v|/|v|²; the cap C_L = 0.35 applies above S = 0.35/0.6.
                const S_CAP: f64 = 0.35 / 0.6;
                let lift = if r * r * w_cross_v2 <= S_CAP * S_CAP * speed2 * speed2 {
                    (0.6 * k * r) * w_cross_v
                } else {
                    (k * 0.35 * speed2 / w_cross_v2.sqrt()) * w_cross_v
                };
                (self.drag_override.unwrap_or(0.55), lift)
            }
            AeroModel::Stepanek1988 => {
                let len = w_cross_v2.sqrt();
                let s = r * len / speed2;
                let cd = self
                    .drag_override
                    .unwrap_or_else(|| self.model.drag_coefficient(s));
                let lift = if len > 0.0 {
                    (k * self.model.lift_coefficient(s) * speed2 / len) * w_cross_v
                } else {
                    DVec3::ZERO
                };
                (cd, lift)
            }
            AeroModel::Seed => {
                // The seed's C_L = 1/(2 + |v|/(R|ω|)) uses the full |ω|, not its perpendicular part.
                let w_len = w.length();
                let lift = if w_len > 0.0 && w_cross_v2 > 0.0 {
                    let cl = 1.0 / (2.0 + speed / (r * w_len));
                    (k * cl * speed2 / w_cross_v2.sqrt()) * w_cross_v
                } else {
                    DVec3::ZERO
                };
                (self.drag_override.unwrap_or(0.53), lift)
            }
        };
        let a = gravity - (k * cd * speed) * v_rel + lift;
        let dw = (-self.spin_decay_per_m * speed) * w;
        (a, dw)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_match_their_formulas() {
        assert_eq!(AeroModel::Cross2020.lift_coefficient(0.3), 0.18);
        assert_eq!(AeroModel::Cross2020.lift_coefficient(0.9), 0.35);
        // Štěpánek at S = 0.2: 0.508 + (22.503 + 4.196·0.2^−2.5)^−0.4 = 0.508 + 0.1826.
        let cd = AeroModel::Stepanek1988.drag_coefficient(0.2);
        assert!((cd - 0.6906).abs() < 1e-3, "{cd}");
        assert!(
            (AeroModel::Stepanek1988.lift_coefficient(0.2) - 1.0 / (2.022 + 4.905)).abs() < 1e-12
        );
        assert_eq!(AeroModel::from_name("seed"), Some(AeroModel::Seed));
    }

    #[test]
    fn topspin_pushes_a_ball_going_down_the_court_down() {
        let p = AeroParams {
            model: AeroModel::Cross2020,
            k_per_m: 0.0185,
            radius_m: 0.0335,
            drag_override: None,
            gravity_mps2: 0.0,
            wind_mps: DVec3::ZERO,
            spin_decay_per_m: 0.0,
        };
        let (a, _) = p.derivatives(DVec3::new(0.0, 30.0, 0.0), DVec3::new(-300.0, 0.0, 0.0));
        assert!(a.z < 0.0, "{a}");
        // Rifle spin along the velocity gives no lift, only drag.
        let (a, _) = p.derivatives(DVec3::new(0.0, 30.0, 0.0), DVec3::new(0.0, 300.0, 0.0));
        assert_eq!((a.x, a.z), (0.0, 0.0));
    }
}
