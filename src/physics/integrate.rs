//! Classical RK4 on (position, velocity, spin), cubic Hermite dense output, and event
//! location inside a step.

use glam::DVec3;

use super::aero::AeroParams;

/// The integrated state.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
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

/// Three components of `N` lanes, structure-of-arrays, so that per-lane loops vectorize.
#[derive(Clone, Copy)]
struct Soa<const N: usize> {
    x: [f64; N],
    y: [f64; N],
    z: [f64; N],
}

impl<const N: usize> Soa<N> {
    const ZERO: Self = Self {
        x: [0.0; N],
        y: [0.0; N],
        z: [0.0; N],
    };

    #[inline(always)]
    fn get(&self, i: usize) -> DVec3 {
        DVec3::new(self.x[i], self.y[i], self.z[i])
    }

    #[inline(always)]
    fn set(&mut self, i: usize, v: DVec3) {
        self.x[i] = v.x;
        self.y[i] = v.y;
        self.z[i] = v.z;
    }
}

/// `base + factor[i]·rate` per lane.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // Index loops over lanes are what vectorizes.
fn advance<const N: usize>(base: &Soa<N>, factor: &[f64; N], rate: &Soa<N>) -> Soa<N> {
    let mut out = Soa::ZERO;
    for i in 0..N {
        out.x[i] = base.x[i] + factor[i] * rate.x[i];
        out.y[i] = base.y[i] + factor[i] * rate.y[i];
        out.z[i] = base.z[i] + factor[i] * rate.z[i];
    }
    out
}

/// The force evaluation for every lane, with the model chosen once outside the lane loop.
#[inline(always)]
fn derivatives_soa<const N: usize>(
    params: &AeroParams,
    v: &Soa<N>,
    w: &Soa<N>,
) -> (Soa<N>, Soa<N>) {
    use super::aero::{
        cross2020_capped, cross2020_lift, cross2020_lift_uncapped, seed_lift, stepanek_lift,
        AeroModel,
    };
    let mut a = Soa::ZERO;
    let mut dw = Soa::ZERO;
    macro_rules! lanes {
        ($lift:expr) => {
            for i in 0..N {
                let (ai, dwi) = params.kernel(v.get(i), w.get(i), $lift);
                a.set(i, ai);
                dw.set(i, dwi);
            }
        };
    }
    match params.model {
        AeroModel::Cross2020 => {
            // The lift cap rarely applies; evaluate every lane without it (no square root or
            // division, so the lanes vectorize), then redo the lanes above the cap in full.
            lanes!(cross2020_lift_uncapped);
            for i in 0..N {
                if cross2020_capped(params, v.get(i), w.get(i)) {
                    let (ai, dwi) = params.kernel(v.get(i), w.get(i), cross2020_lift);
                    a.set(i, ai);
                    dw.set(i, dwi);
                }
            }
        }
        AeroModel::Seed => lanes!(seed_lift),
        AeroModel::Stepanek1988 => lanes!(stepanek_lift),
    }
    (a, dw)
}

/// Classical RK4 steps of `N` independent states at once, each with its own step length.
///
/// Stage by stage across the lanes, structure-of-arrays, so the lanes' force evaluations run
/// side by side in vector registers. Each lane's arithmetic is the same, operation for
/// operation, whatever `N` is, so a serve gets the same bits alone or in a batch.
#[inline(always)]
#[allow(clippy::needless_range_loop)] // Index loops over lanes are what vectorizes.
pub fn rk4_lanes<const N: usize>(params: &AeroParams, s: &[State; N], h: &[f64; N]) -> [State; N] {
    let mut p = Soa::<N>::ZERO;
    let mut v = Soa::<N>::ZERO;
    let mut w = Soa::<N>::ZERO;
    for i in 0..N {
        p.set(i, s[i].p);
        v.set(i, s[i].v);
        w.set(i, s[i].w);
    }
    let half: [f64; N] = std::array::from_fn(|i| 0.5 * h[i]);
    let (a1, dw1) = derivatives_soa(params, &v, &w);
    let v2 = advance(&v, &half, &a1);
    let (a2, dw2) = derivatives_soa(params, &v2, &advance(&w, &half, &dw1));
    let v3 = advance(&v, &half, &a2);
    let (a3, dw3) = derivatives_soa(params, &v3, &advance(&w, &half, &dw2));
    let v4 = advance(&v, h, &a3);
    let (a4, dw4) = derivatives_soa(params, &v4, &advance(&w, h, &dw3));
    let mut out = *s;
    for i in 0..N {
        let sixth = h[i] / 6.0;
        let sum = |k1: DVec3, k2: DVec3, k3: DVec3, k4: DVec3| k1 + 2.0 * k2 + 2.0 * k3 + k4;
        out[i] = State {
            p: s[i].p + sixth * sum(v.get(i), v2.get(i), v3.get(i), v4.get(i)),
            v: s[i].v + sixth * sum(a1.get(i), a2.get(i), a3.get(i), a4.get(i)),
            w: s[i].w + sixth * sum(dw1.get(i), dw2.get(i), dw3.get(i), dw4.get(i)),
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
