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
#[inline]
pub fn rk4(params: &AeroParams, s: &State, h: f64) -> State {
    let [next] = rk4_lanes(params, &[*s], &[h]);
    next
}

/// Classical RK4 steps of `N` independent states at once, each with its own step length.
///
/// Stage by stage across the lanes, so the processor can overlap the lanes' dependency
/// chains; each lane's arithmetic is the same as a lone step's, bit for bit.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // Stage-by-stage index loops are the point here.
pub fn rk4_lanes<const N: usize>(params: &AeroParams, s: &[State; N], h: &[f64; N]) -> [State; N] {
    let zero = (DVec3::ZERO, DVec3::ZERO);
    let (mut d1, mut d2, mut d3, mut d4) = ([zero; N], [zero; N], [zero; N], [zero; N]);
    let (mut v2, mut v3, mut v4) = ([DVec3::ZERO; N], [DVec3::ZERO; N], [DVec3::ZERO; N]);
    for i in 0..N {
        d1[i] = params.derivatives(s[i].v, s[i].w);
    }
    for i in 0..N {
        let half = 0.5 * h[i];
        v2[i] = s[i].v + half * d1[i].0;
        d2[i] = params.derivatives(v2[i], s[i].w + half * d1[i].1);
    }
    for i in 0..N {
        let half = 0.5 * h[i];
        v3[i] = s[i].v + half * d2[i].0;
        d3[i] = params.derivatives(v3[i], s[i].w + half * d2[i].1);
    }
    for i in 0..N {
        v4[i] = s[i].v + h[i] * d3[i].0;
        d4[i] = params.derivatives(v4[i], s[i].w + h[i] * d3[i].1);
    }
    let mut out = *s;
    for i in 0..N {
        let sixth = h[i] / 6.0;
        out[i] = State {
            p: s[i].p + sixth * (s[i].v + 2.0 * v2[i] + 2.0 * v3[i] + v4[i]),
            v: s[i].v + sixth * (d1[i].0 + 2.0 * d2[i].0 + 2.0 * d3[i].0 + d4[i].0),
            w: s[i].w + sixth * (d1[i].1 + 2.0 * d2[i].1 + 2.0 * d3[i].1 + d4[i].1),
        };
    }
    out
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
