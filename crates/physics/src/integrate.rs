//! Classical RK4 on (position, velocity, spin), cubic Hermite dense output, and event
//! location inside a step.

use glam::DVec3;

use super::aero::{AeroModel, AeroParams};
use super::forces::{accelerations, seed_accelerations, Lanes3, SeedSpin, SeedSpinWide, Wide3};
use super::simd::{each_register, on_vector_unit, one_lane, Simd, VectorUnit, VectorWork, Wide};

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

impl State {
    /// The state at contact with the racket.
    pub fn at_launch(spec: &super::spec::ServeSpec) -> Self {
        let (v, w) = spec.initial_velocity_and_spin();
        Self {
            p: spec.position_m,
            v,
            w,
        }
    }
}

/// One classical RK4 step of length `h` (s).
#[inline]
pub fn rk4(params: &AeroParams, s: &State, h: f64) -> State {
    let [next] = rk4_lanes(params, &[*s], &[h]);
    next
}

/// `N` states, structure of arrays: how batches keep their lanes between steps.
#[derive(Clone, Copy, Debug)]
pub struct LaneStates<const N: usize> {
    /// Positions (m).
    pub p: Lanes3<N>,
    /// Velocities (m/s).
    pub v: Lanes3<N>,
    /// Spins (rad/s).
    pub w: Lanes3<N>,
}

impl<const N: usize> LaneStates<N> {
    /// All zero.
    pub const ZERO: Self = Self {
        p: Lanes3::ZERO,
        v: Lanes3::ZERO,
        w: Lanes3::ZERO,
    };

    /// Lane `i`'s state.
    #[inline(always)]
    pub fn get(&self, i: usize) -> State {
        State {
            p: DVec3::new(self.p.x[i], self.p.y[i], self.p.z[i]),
            v: DVec3::new(self.v.x[i], self.v.y[i], self.v.z[i]),
            w: DVec3::new(self.w.x[i], self.w.y[i], self.w.z[i]),
        }
    }

    /// Sets lane `i`'s state.
    #[inline(always)]
    pub fn set(&mut self, i: usize, s: &State) {
        (self.p.x[i], self.p.y[i], self.p.z[i]) = (s.p.x, s.p.y, s.p.z);
        (self.v.x[i], self.v.y[i], self.v.z[i]) = (s.v.x, s.v.y, s.v.z);
        (self.w.x[i], self.w.y[i], self.w.z[i]) = (s.w.x, s.w.y, s.w.z);
    }
}

/// One register of lanes' states ([`Wide`]).
#[derive(Clone, Copy, Debug)]
pub(super) struct WideState<S: Simd> {
    p: Wide3<S>,
    v: Wide3<S>,
    w: Wide3<S>,
}

impl<S: Simd> WideState<S> {
    /// The lanes of `lanes` from lane `first` on (as many as a register holds).
    #[inline(always)]
    fn load<const N: usize>(simd: S, lanes: &LaneStates<N>, first: usize) -> Self {
        Self {
            p: Wide3::load(simd, &lanes.p, first),
            v: Wide3::load(simd, &lanes.v, first),
            w: Wide3::load(simd, &lanes.w, first),
        }
    }

    /// Writes the lanes into `lanes` from lane `first` on.
    #[inline(always)]
    fn store<const N: usize>(self, lanes: &mut LaneStates<N>, first: usize) {
        self.p.store(&mut lanes.p, first);
        self.v.store(&mut lanes.v, first);
        self.w.store(&mut lanes.w, first);
    }
}

/// Classical RK4 steps of `N` independent states at once, each with its own step length.
///
/// A register of lanes at a time ([`Wide`], explicit SIMD on the widest vector unit), the
/// lanes a register does not fill one by one. Each lane's arithmetic is the same, operation
/// for operation, whatever the register's width, so a serve gets the same bits alone or in a
/// batch.
#[inline(always)]
pub fn rk4_soa<const N: usize>(
    params: &AeroParams,
    s: &LaneStates<N>,
    h: &[f64; N],
) -> LaneStates<N> {
    let mut next = *s;
    rk4_soa_in_place(params, &mut next, h);
    next
}

/// [`rk4_soa`], replacing the states with their steps' results (no copy of the lanes).
#[inline(always)]
pub fn rk4_soa_in_place<const N: usize>(params: &AeroParams, s: &mut LaneStates<N>, h: &[f64; N]) {
    struct Step<'a, const N: usize> {
        params: &'a AeroParams,
        s: &'a mut LaneStates<N>,
        h: &'a [f64; N],
    }
    impl<const N: usize> VectorWork for Step<'_, N> {
        type Output = ();
        #[inline(always)]
        fn run<S: Simd>(self, simd: S) {
            rk4_soa_on(simd, self.params, self.s, self.h);
        }
    }
    if N == 1 {
        // A lone ball: one lane, nothing to dispatch.
        return rk4_soa_on(one_lane(), params, s, h);
    }
    on_vector_unit(VectorUnit::detect(), Step { params, s, h });
}

/// [`rk4_soa_in_place`] on vector unit `simd` (a caller already running on it).
#[inline(always)]
pub(super) fn rk4_soa_on<S: Simd, const N: usize>(
    simd: S,
    params: &AeroParams,
    s: &mut LaneStates<N>,
    h: &[f64; N],
) {
    each_register!(simd, N, |unit, first| {
        let h = Wide::load(unit, &h[first..]);
        let state = WideState::load(unit, s, first);
        // The seed's terms only where its shortcut applies (the general step makes its own).
        let terms = seed_shortcut_applies(params)
            .then(|| (StageFractionsWide::of(h), SeedSpinWide::of(params, state.w)));
        seed_or_general(params, state, h, terms).store(s, first);
    });
}

/// The seed's RK4 step of every lane on vector unit `simd` (a caller already running on it),
/// with the steps' [`StageFractions`] and the spins' [`SeedSpin`] terms given: they must be
/// those of `h` and `s.w`. [`rk4_seed_wide`] where it applies, else the general step.
#[inline(always)]
pub(super) fn rk4_seed_on<S: Simd, const N: usize>(
    simd: S,
    params: &AeroParams,
    s: &mut LaneStates<N>,
    h: &[f64; N],
    fractions: &StageFractions<N>,
    spin: &SeedSpin<N>,
) {
    let shortcut = seed_shortcut_applies(params);
    each_register!(simd, N, |unit, first| {
        let state = WideState::load(unit, s, first);
        let h = Wide::load(unit, &h[first..]);
        let fractions = StageFractionsWide::load(unit, fractions, first);
        let spin = SeedSpinWide::load(unit, spin, first);
        seed_or_general(params, state, h, shortcut.then_some((fractions, spin))).store(s, first);
    });
}

/// [`rk4_seed_wide`] with the step's fractions and the spins' terms (`Some` where the
/// shortcut applies) when its step is finite, else [`rk4_general_wide`].
#[inline(always)]
fn seed_or_general<S: Simd>(
    params: &AeroParams,
    state: WideState<S>,
    h: Wide<S>,
    seed_terms: Option<(StageFractionsWide<S>, SeedSpinWide<S>)>,
) -> WideState<S> {
    seed_terms
        .and_then(|(fractions, spin)| rk4_seed_wide(params, state, h, fractions, &spin))
        .unwrap_or_else(|| rk4_general_wide(params, state, h))
}

/// Whether [`rk4_seed_wide`] may stand in for the general step: the seed's force law with no
/// spin decay (`spin_decay_per_m` = +0.0).
#[inline(always)]
pub(super) fn seed_shortcut_applies(params: &AeroParams) -> bool {
    params.model == AeroModel::Seed && params.spin_decay_per_m.to_bits() == 0
}

/// `y + h/6·(k1 + 2k2 + 2k3 + k4)` per lane, component by component.
#[inline(always)]
fn rk4_combine<S: Simd>(sixth: Wide<S>, y: Wide3<S>, [k1, k2, k3, k4]: [Wide3<S>; 4]) -> Wide3<S> {
    y.plus_scaled(sixth, k1.plus_twice(k2).plus_twice(k3).plus(k4))
}

/// [`rk4_general_wide`] for the seed model (no spin decay, `spin_decay_per_m` = +0.0), with
/// the same bits and less work; `None` where a lane's step is not finite, for the caller to
/// take the general path.
///
/// With k_s = +0.0 every dω/dt is (−0.0·|u|)·ω = ±0.0 while |u| and ω are finite, so the RK4
/// stages see the spin unchanged except for the sign of a zero component. Component by
/// component, for h > 0: ω₁ = ω; ω₂ = ω + h/2·dω₁ = ω + 0.0 (x + 0.0 is x, except that −0.0
/// becomes +0.0); ω₃ = ω + h/2·dω₂ = ω (dω₂ = −0.0·ω₂ = −0.0); ω₄ = ω + h·dω₃ = ω + 0.0; and
/// the step ends at ω + h/6·(dω₁ + 2dω₂ + 2dω₃ + dω₄) = ω + 0.0 (for ω = −0.0 the sum is
/// ((+0 − 0) + 0) − 0 = +0). Those stage spins are passed as they are, so the forces see the
/// same bits; |ω| (which squares away a zero's sign) comes once per step in `spin` (a seed
/// batch keeps it from step to step, with the step's `fractions`: its spins and step lengths
/// rarely change, and the division and square root behind them are the dearest operations of
/// a step), and a wind of +0.0 is not subtracted. A lane whose end velocity is not finite may
/// have had an infinite or NaN speed at some stage (where dω/dt is NaN, not ±0.0): that, a
/// spin that is not finite, or a step that is not positive and finite gives `None`.
#[inline(always)]
pub(super) fn rk4_seed_wide<S: Simd>(
    params: &AeroParams,
    s: WideState<S>,
    h: Wide<S>,
    fractions: StageFractionsWide<S>,
    spin: &SeedSpinWide<S>,
) -> Option<WideState<S>> {
    let (p, v, w) = (s.p, s.v, s.w);
    let zero = Wide::splat(h.simd(), 0.0);
    let w_plus_zero = w.plus(Wide3 {
        x: zero,
        y: zero,
        z: zero,
    });
    let windless = params.wind_mps.to_array().map(f64::to_bits) == [0; 3];
    // k1 + 2k2 + 2k3 + k4 of the velocity (the accelerations) and of the position (the
    // stage velocities), summed as each stage ends, in the order `rk4_combine` adds them
    // (the same bits), so that no stage's values stay live to the end of the step.
    let (half, sixth) = (fractions.half, fractions.sixth);
    let (sum_a, sum_v);
    macro_rules! stages {
        ($windless:literal) => {{
            let (a, _) = seed_accelerations::<S, $windless>(params, v, w, spin);
            let v2 = v.plus_scaled(half, a);
            let (a2, _) = seed_accelerations::<S, $windless>(params, v2, w_plus_zero, spin);
            let v3 = v.plus_scaled(half, a2);
            let (a3, _) = seed_accelerations::<S, $windless>(params, v3, w, spin);
            let v4 = v.plus_scaled(h, a3);
            let (a4, _) = seed_accelerations::<S, $windless>(params, v4, w_plus_zero, spin);
            sum_a = a.plus_twice(a2).plus_twice(a3).plus(a4);
            sum_v = v.plus_twice(v2).plus_twice(v3).plus(v4);
        }};
    }
    if windless {
        stages!(true);
    } else {
        stages!(false);
    }
    let next_v = v.plus_scaled(sixth, sum_a);
    // x·0.0 is ±0.0 for a finite x and NaN otherwise: the sum is ±0.0 when the lane is fine.
    let step_ok = h.gt(zero).select(zero, Wide::splat(h.simd(), f64::NAN));
    let not_finite = next_v.x * zero
        + next_v.y * zero
        + next_v.z * zero
        + w.x * zero
        + w.y * zero
        + w.z * zero
        + h * zero
        + step_ok;
    if (!not_finite.eq(zero)).any() {
        return None;
    }
    Some(WideState {
        p: p.plus_scaled(sixth, sum_v),
        v: next_v,
        w: w_plus_zero,
    })
}

/// h/2 and h/6 of every lane's step, as both RK4 steps weight their stages.
#[derive(Clone, Copy, Debug)]
pub(super) struct StageFractions<const N: usize> {
    /// h/2 (s).
    half: [f64; N],
    /// h/6 (s).
    sixth: [f64; N],
}

impl<const N: usize> StageFractions<N> {
    /// The fractions of steps `h`, lane by lane ([`StageFractionsWide::of`]).
    pub(super) fn of(h: &[f64; N]) -> Self {
        let mut out = Self {
            half: [0.0; N],
            sixth: [0.0; N],
        };
        for i in 0..N {
            let f = StageFractionsWide::of(Wide::load(one_lane(), &h[i..]));
            f.half.store(&mut out.half[i..]);
            f.sixth.store(&mut out.sixth[i..]);
        }
        out
    }
}

/// [`StageFractions`] of a register of lanes.
#[derive(Clone, Copy, Debug)]
pub(super) struct StageFractionsWide<S: Simd> {
    half: Wide<S>,
    sixth: Wide<S>,
}

impl<S: Simd> StageFractionsWide<S> {
    /// The fractions of steps `h`.
    #[inline(always)]
    pub(super) fn of(h: Wide<S>) -> Self {
        Self {
            half: Wide::splat(h.simd(), 0.5) * h,
            sixth: h / Wide::splat(h.simd(), 6.0),
        }
    }

    /// Lanes `first ..` of `fractions`.
    #[inline(always)]
    pub(super) fn load<const N: usize>(
        simd: S,
        fractions: &StageFractions<N>,
        first: usize,
    ) -> Self {
        Self {
            half: Wide::load(simd, &fractions.half[first..]),
            sixth: Wide::load(simd, &fractions.sixth[first..]),
        }
    }
}

/// One classical RK4 step of a register of lanes, for any force law.
#[inline(always)]
pub(super) fn rk4_general_wide<S: Simd>(
    params: &AeroParams,
    s: WideState<S>,
    h: Wide<S>,
) -> WideState<S> {
    let (p, v, w) = (s.p, s.v, s.w);
    let StageFractionsWide { half, sixth } = StageFractionsWide::of(h);
    let (a1, dw1) = accelerations(params, v, w);
    let v2 = v.plus_scaled(half, a1);
    let (a2, dw2) = accelerations(params, v2, w.plus_scaled(half, dw1));
    let v3 = v.plus_scaled(half, a2);
    let (a3, dw3) = accelerations(params, v3, w.plus_scaled(half, dw2));
    let v4 = v.plus_scaled(h, a3);
    let (a4, dw4) = accelerations(params, v4, w.plus_scaled(h, dw3));
    WideState {
        p: rk4_combine(sixth, p, [v, v2, v3, v4]),
        v: rk4_combine(sixth, v, [a1, a2, a3, a4]),
        w: rk4_combine(sixth, w, [dw1, dw2, dw3, dw4]),
    }
}

/// [`rk4_soa`] on states given one by one.
#[inline(always)]
pub fn rk4_lanes<const N: usize>(params: &AeroParams, s: &[State; N], h: &[f64; N]) -> [State; N] {
    let mut lanes = LaneStates::<N>::ZERO;
    for (i, state) in s.iter().enumerate() {
        lanes.set(i, state);
    }
    rk4_soa_in_place(params, &mut lanes, h);
    std::array::from_fn(|i| lanes.get(i))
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
/// The time comes from safeguarded Newton on the step's Hermite interpolant (to 1e−13 of the step),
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
    let f1 = crossing.value(s1.p);
    let rising = f0 < 0.0;
    // Safeguarded Newton on the Hermite cubic: start from the chord's root, keep a bracket,
    // and bisect whenever a Newton step would leave it.
    let (mut lo, mut hi) = (0.0_f64, 1.0_f64);
    let mut s = if f0 != f1 {
        (f0 / (f0 - f1)).clamp(0.0, 1.0)
    } else {
        0.5
    };
    for _ in 0..40 {
        let (p, v) = hermite(s0.p, s0.v, s1.p, s1.v, h, s);
        let g = crossing.value(p);
        let before = if rising { g < 0.0 } else { g >= 0.0 };
        if before {
            lo = s;
        } else {
            hi = s;
        }
        if hi - lo <= 1e-10 {
            break;
        }
        let slope = v[crossing.axis] * h;
        let newton = if slope != 0.0 {
            s - g / slope
        } else {
            f64::NAN
        };
        let next = if newton > lo && newton < hi {
            newton
        } else {
            0.5 * (lo + hi)
        };
        if (next - s).abs() <= 1e-13 {
            break;
        }
        s = next;
    }
    let mut tau = s.clamp(lo, hi) * h;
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::Model;

    /// States with every kind of spin component the seed shortcut reasons about: ±0.0, none at
    /// all, along the velocity, large and small.
    fn seed_lanes() -> LaneStates<16> {
        let mut lanes = LaneStates::<16>::ZERO;
        for i in 0..16 {
            let f = i as f64;
            let w = match i % 8 {
                0 => DVec3::new(-0.0, 0.0, -0.0),
                1 => DVec3::new(-250.0, -0.0, 0.0),
                2 => DVec3::new(0.0, -0.0, 40.0 + f),
                3 => DVec3::new(-300.0, 120.0, -0.0),
                4 => DVec3::new(0.0, 45.0, 0.0),
                5 => DVec3::new(1e-300, -0.0, -2e-310),
                6 => DVec3::new(-600.0 - f, 80.0, 300.0),
                _ => DVec3::new(-0.0, -0.0, -0.0),
            };
            let v = DVec3::new(
                0.3 * f - 2.0,
                40.0 + f,
                if i % 3 == 0 { 0.0 } else { -3.0 + f },
            );
            let state = State {
                p: DVec3::new(-0.0, 0.1 * f, 2.8),
                v,
                w,
            };
            lanes.set(i, &state);
        }
        lanes
    }

    fn bits(s: &LaneStates<16>) -> Vec<u64> {
        [s.p, s.v, s.w]
            .iter()
            .flat_map(|l| [l.x, l.y, l.z])
            .flatten()
            .map(f64::to_bits)
            .collect()
    }

    /// The seed shortcut of every lane, register by register on this processor's widest
    /// unit; `false` (the lanes untouched) if any register's step is not finite.
    fn rk4_seed_soa(params: &AeroParams, s: &mut LaneStates<16>, h: &[f64; 16]) -> bool {
        struct Shortcut<'a>(&'a AeroParams, &'a mut LaneStates<16>, &'a [f64; 16]);
        impl VectorWork for Shortcut<'_> {
            type Output = bool;
            fn run<S: Simd>(self, simd: S) -> bool {
                let Self(params, s, h) = self;
                let mut next = *s;
                let mut ok = true;
                each_register!(simd, 16, |unit, first| {
                    let state = WideState::load(unit, s, first);
                    let h = Wide::load(unit, &h[first..]);
                    let spin = SeedSpinWide::of(params, state.w);
                    match rk4_seed_wide(params, state, h, StageFractionsWide::of(h), &spin) {
                        Some(done) => done.store(&mut next, first),
                        None => ok = false,
                    }
                });
                if ok {
                    *s = next;
                }
                ok
            }
        }
        on_vector_unit(VectorUnit::detect(), Shortcut(params, s, h))
    }

    /// The general step of every lane, one lane at a time.
    fn rk4_general_soa(params: &AeroParams, s: &mut LaneStates<16>, h: &[f64; 16]) {
        for first in 0..16 {
            let unit = one_lane();
            let state = WideState::load(unit, s, first);
            rk4_general_wide(params, state, Wide::load(unit, &h[first..])).store(s, first);
        }
    }

    #[test]
    fn the_seed_shortcut_gives_the_general_steps_bits() {
        let calm = Model::seed().aero_params();
        let windy = AeroParams {
            wind_mps: DVec3::new(1.5, -2.0, 0.0),
            ..calm
        };
        let mut hs = [1e-3; 16];
        hs[3] = 4e-3;
        hs[9] = 1e-6;
        for params in [calm, windy] {
            let mut shortcut = seed_lanes();
            let mut general = shortcut;
            for step in 0..3000 {
                assert!(rk4_seed_soa(&params, &mut shortcut, &hs), "finite lanes");
                rk4_general_soa(&params, &mut general, &hs);
                assert_eq!(bits(&shortcut), bits(&general), "step {step}");
            }
        }
    }

    #[test]
    fn the_seed_shortcut_leaves_lanes_it_cannot_vouch_for() {
        let params = Model::seed().aero_params();
        let hs = [1e-3; 16];
        let untouched = |lanes: &LaneStates<16>, hs: &[f64; 16]| {
            let mut stepped = *lanes;
            !rk4_seed_soa(&params, &mut stepped, hs) && bits(&stepped) == bits(lanes)
        };
        let mut lanes = seed_lanes();
        lanes.v.y[5] = f64::INFINITY;
        assert!(untouched(&lanes, &hs));
        let mut lanes = seed_lanes();
        lanes.w.z[2] = f64::NAN;
        assert!(untouched(&lanes, &hs));
        for bad_step in [0.0, -1e-3, f64::INFINITY, f64::NAN] {
            let mut steps = hs;
            steps[7] = bad_step;
            assert!(untouched(&seed_lanes(), &steps));
        }
        // rk4_soa then takes the general path.
        let mut zero_step = hs;
        zero_step[0] = 0.0;
        let mut general = seed_lanes();
        rk4_general_soa(&params, &mut general, &zero_step);
        assert_eq!(
            bits(&rk4_soa(&params, &seed_lanes(), &zero_step)),
            bits(&general)
        );
    }
}
