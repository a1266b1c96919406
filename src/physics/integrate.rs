//! Classical RK4 on (position, velocity, spin), cubic Hermite dense output, and event
//! location inside a step.

use glam::DVec3;

use super::aero::AeroParams;

/// The integrated state.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State {
    /// Ball centre (m).
    pub p: DVec3,
    /// Velocity (m/s).
    pub v: DVec3,
    /// Physical angular velocity (rad/s).
    pub w: DVec3,
}

/// One classical RK4 step of length `h` (s).
#[inline(always)]
pub fn rk4(params: &AeroParams, s: &State, h: f64) -> State {
    let (a1, dw1) = params.derivatives(s.v, s.w);
    let (p1, v1) = (s.v, a1);

    let half = 0.5 * h;
    let v_2 = s.v + half * a1;
    let (a2, dw2) = params.derivatives(v_2, s.w + half * dw1);
    let (p2, v2) = (v_2, a2);

    let v_3 = s.v + half * a2;
    let (a3, dw3) = params.derivatives(v_3, s.w + half * dw2);
    let (p3, v3) = (v_3, a3);

    let v_4 = s.v + h * a3;
    let (a4, dw4) = params.derivatives(v_4, s.w + h * dw3);
    let (p4, v4) = (v_4, a4);

    let sixth = h / 6.0;
    State {
        p: s.p + sixth * (p1 + 2.0 * p2 + 2.0 * p3 + p4),
        v: s.v + sixth * (v1 + 2.0 * v2 + 2.0 * v3 + v4),
        w: s.w + sixth * (dw1 + 2.0 * dw2 + 2.0 * dw3 + dw4),
    }
}

/// Cubic Hermite interpolation of position (and its derivative) over a step of length `h`
/// between (p0, v0) and (p1, v1), at fraction `s` ∈ [0, 1].
#[inline]
pub fn hermite(p0: DVec3, v0: DVec3, p1: DVec3, v1: DVec3, h: f64, s: f64) -> (DVec3, DVec3) {
    let s2 = s * s;
    let s3 = s2 * s;
    let h00 = 2.0 * s3 - 3.0 * s2 + 1.0;
    let h10 = s3 - 2.0 * s2 + s;
    let h01 = -2.0 * s3 + 3.0 * s2;
    let h11 = s3 - s2;
    let p = h00 * p0 + h10 * h * v0 + h01 * p1 + h11 * h * v1;
    let d00 = 6.0 * s2 - 6.0 * s;
    let d10 = 3.0 * s2 - 4.0 * s + 1.0;
    let d01 = -6.0 * s2 + 6.0 * s;
    let d11 = 3.0 * s2 - 2.0 * s;
    let v = (d00 * p0 + d01 * p1) / h + d10 * v0 + d11 * v1;
    (p, v)
}

/// A scalar event function of the state: which position component, and its level.
#[derive(Clone, Copy, Debug)]
pub struct Crossing {
    /// 0 = x, 1 = y, 2 = z.
    pub axis: usize,
    /// The level the component crosses (m).
    pub level_m: f64,
}

impl Crossing {
    #[inline]
    fn value(&self, p: DVec3) -> f64 {
        p[self.axis] - self.level_m
    }
}

/// Finds when, within the step `s0 → s1` of length `h`, the component crosses its level, given
/// that `value(s0) ≥ 0 > value(s1)` or `value(s0) < 0 ≤ value(s1)`; returns the time into the
/// step and the state there.
///
/// The time comes from bisection on the step's Hermite interpolant (to 1e−10 of the step),
/// then the state from a fresh RK4 sub-step of that length from `s0`, then one Newton
/// correction on that state's own position and velocity: the event lies on the level to
/// about 1e−12 m, i.e. well under 1 ns in time at tennis speeds.
pub fn locate(
    params: &AeroParams,
    s0: &State,
    s1: &State,
    h: f64,
    crossing: Crossing,
) -> (f64, State) {
    let f0 = crossing.value(s0.p);
    let rising = f0 < 0.0;
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..34 {
        let mid = 0.5 * (lo + hi);
        let (p, _) = hermite(s0.p, s0.v, s1.p, s1.v, h, mid);
        let before = if rising {
            crossing.value(p) < 0.0
        } else {
            crossing.value(p) >= 0.0
        };
        if before {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let mut tau = 0.5 * (lo + hi) * h;
    let mut state = rk4(params, s0, tau);
    let rate = state.v[crossing.axis];
    if rate != 0.0 {
        let corrected = (tau - crossing.value(state.p) / rate).clamp(0.0, h);
        if corrected != tau {
            tau = corrected;
            state = rk4(params, s0, tau);
        }
    }
    (tau, state)
}

/// The highest point of the centre within the step (Hermite), if the vertical velocity turns
/// from up to down inside it.
pub fn apex_height(s0: &State, s1: &State, h: f64) -> Option<f64> {
    if !(s0.v.z > 0.0 && s1.v.z <= 0.0) {
        return None;
    }
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        let (_, v) = hermite(s0.p, s0.v, s1.p, s1.v, h, mid);
        if v.z > 0.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    Some(hermite(s0.p, s0.v, s1.p, s1.v, h, 0.5 * (lo + hi)).0.z)
}
