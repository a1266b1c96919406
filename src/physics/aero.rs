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
    ///
    /// Never inlined: LLVM treats `powf` as free of side effects and would otherwise compute
    /// Štěpánek's powers speculatively inside every other model's force evaluation.
    #[inline(never)]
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
    #[inline(always)]
    pub fn derivatives(&self, v: DVec3, w: DVec3) -> (DVec3, DVec3) {
        match self.model {
            AeroModel::Cross2020 => self.kernel(v, w, cross2020_lift),
            AeroModel::Seed => self.kernel(v, w, seed_lift),
            AeroModel::Stepanek1988 => self.kernel(v, w, stepanek_lift),
        }
    }

    /// The force evaluation shared by every model; `lift` gives (C_D, s) such that the lift
    /// acceleration is s·(ω × v_rel). This runs four times per RK4 step, so it avoids square
    /// roots and divisions where the algebra allows, and it is branch-free where it can be,
    /// so that stepping several serves at once vectorizes.
    #[inline(always)]
    pub fn kernel(
        &self,
        v: DVec3,
        w: DVec3,
        lift: impl Fn(&Self, LiftInputs) -> (f64, f64),
    ) -> (DVec3, DVec3) {
        let v_rel = v - self.wind_mps;
        let speed2 = v_rel.length_squared();
        let speed = speed2.sqrt();
        let w_cross_v = w.cross(v_rel);
        let w_cross_v2 = w_cross_v.length_squared();
        let (cd, scale) = lift(
            self,
            LiftInputs {
                speed2,
                speed,
                w_cross_v2,
                w,
            },
        );
        let gravity = DVec3::new(0.0, 0.0, -self.gravity_mps2);
        let a = gravity - (self.k_per_m * cd * speed) * v_rel + scale * w_cross_v;
        let dw = (-self.spin_decay_per_m * speed) * w;
        (a, dw)
    }
}

/// What a lift law needs from the force evaluation.
#[derive(Clone, Copy)]
pub struct LiftInputs {
    /// |v_rel|² (m²/s²).
    pub speed2: f64,
    /// |v_rel| (m/s).
    pub speed: f64,
    /// |ω × v_rel|².
    pub w_cross_v2: f64,
    /// ω (rad/s).
    pub w: DVec3,
}

/// Cross 2020: below its cap, k·0.6S·|v|²·unit(ω × v) is exactly 0.6·k·R·(ω × v), with no
/// square root or division; the cap C_L = 0.35 applies above S = 0.35/0.6 (S = R|ω × v|/|v|²).
#[inline(always)]
pub fn cross2020_lift(p: &AeroParams, i: LiftInputs) -> (f64, f64) {
    const S_CAP: f64 = 0.35 / 0.6;
    let (r, k) = (p.radius_m, p.k_per_m);
    let capped = k * 0.35 * i.speed2 / i.w_cross_v2.sqrt();
    let scale = if r * r * i.w_cross_v2 <= S_CAP * S_CAP * i.speed2 * i.speed2 {
        0.6 * k * r
    } else {
        capped
    };
    (p.drag_override.unwrap_or(0.55), scale)
}

/// [`cross2020_lift`] for a ball below the cap (see [`cross2020_capped`]).
#[inline(always)]
pub fn cross2020_lift_uncapped(p: &AeroParams, _: LiftInputs) -> (f64, f64) {
    (
        p.drag_override.unwrap_or(0.55),
        0.6 * p.k_per_m * p.radius_m,
    )
}

/// Whether Cross 2020's lift cap applies at this velocity and spin (the same test as in
/// [`cross2020_lift`]).
#[inline(always)]
pub fn cross2020_capped(p: &AeroParams, v: DVec3, w: DVec3) -> bool {
    const S_CAP: f64 = 0.35 / 0.6;
    let v_rel = v - p.wind_mps;
    let speed2 = v_rel.length_squared();
    let w_cross_v2 = w.cross(v_rel).length_squared();
    // Written as "not below" so that a NaN never selects the capped branch, exactly as the
    // `if … <= …` in `cross2020_lift` does.
    let below_cap = p.radius_m * p.radius_m * w_cross_v2 <= S_CAP * S_CAP * speed2 * speed2;
    !below_cap
}

/// The seed's C_L = 1/(2 + |v|/(R|ω|)) uses the full |ω|, not its perpendicular part.
#[inline(always)]
pub fn seed_lift(p: &AeroParams, i: LiftInputs) -> (f64, f64) {
    let w_len = i.w.length();
    let cl = 1.0 / (2.0 + i.speed / (p.radius_m * w_len));
    let scale = p.k_per_m * cl * i.speed2 / i.w_cross_v2.sqrt();
    let spinning = w_len > 0.0 && i.w_cross_v2 > 0.0;
    (
        p.drag_override.unwrap_or(0.53),
        if spinning { scale } else { 0.0 },
    )
}

/// Štěpánek 1988 (C_D depends on S too).
#[inline(always)]
pub fn stepanek_lift(p: &AeroParams, i: LiftInputs) -> (f64, f64) {
    let len = i.w_cross_v2.sqrt();
    if i.speed2 <= 0.0 {
        return (0.508, 0.0);
    }
    let s = p.radius_m * len / i.speed2;
    let cd = p
        .drag_override
        .unwrap_or_else(|| AeroModel::Stepanek1988.drag_coefficient(s));
    let scale = if len > 0.0 {
        p.k_per_m * AeroModel::Stepanek1988.lift_coefficient(s) * i.speed2 / len
    } else {
        0.0
    };
    (cd, scale)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn coefficients_match_their_formulas() {
        assert_eq!(AeroModel::Cross2020.lift_coefficient(0.3), 0.18);
        assert_eq!(AeroModel::Cross2020.lift_coefficient(0.9), 0.35);
        // Štěpánek at S = 0.2: 4.196·0.2^−2.5 = 234.59; 0.508 + (22.503 + 234.59)^−0.4
        // = 0.508 + 0.10864.
        let cd = AeroModel::Stepanek1988.drag_coefficient(0.2);
        assert!((cd - 0.61664).abs() < 1e-4, "{cd}");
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
