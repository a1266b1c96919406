//! The force law, evaluated for `N` balls at once (structure of arrays).
//!
//! This is the program's inner loop: RK4 evaluates it four times per step. It is written on
//! plain component arrays so that the lane loops compile to vector instructions, it avoids
//! square roots and divisions where the algebra allows, and it is the only implementation of
//! the forces: a lone ball is a batch of one, so a serve gets the same bits alone or batched.

use glam::DVec3;

use super::aero::{AeroModel, AeroParams};
use super::simd::{one_lane, Simd, Wide};

/// Three components for `N` lanes.
#[derive(Clone, Copy, Debug)]
pub struct Lanes3<const N: usize> {
    /// x components.
    pub x: [f64; N],
    /// y components.
    pub y: [f64; N],
    /// z components.
    pub z: [f64; N],
}

impl<const N: usize> Lanes3<N> {
    /// All zero.
    pub const ZERO: Self = Self {
        x: [0.0; N],
        y: [0.0; N],
        z: [0.0; N],
    };
}

/// Three components of a register of lanes ([`Wide`]).
#[derive(Clone, Copy, Debug)]
pub struct Wide3<S: Simd> {
    /// x components.
    pub x: Wide<S>,
    /// y components.
    pub y: Wide<S>,
    /// z components.
    pub z: Wide<S>,
}

impl<S: Simd> Wide3<S> {
    /// The first lanes of `lanes` from lane `first` on (as many as a register holds).
    #[inline(always)]
    pub fn load<const N: usize>(simd: S, lanes: &Lanes3<N>, first: usize) -> Self {
        Self {
            x: Wide::load(simd, &lanes.x[first..]),
            y: Wide::load(simd, &lanes.y[first..]),
            z: Wide::load(simd, &lanes.z[first..]),
        }
    }

    /// Writes the lanes into `lanes` from lane `first` on.
    #[inline(always)]
    pub fn store<const N: usize>(self, lanes: &mut Lanes3<N>, first: usize) {
        self.x.store(&mut lanes.x[first..]);
        self.y.store(&mut lanes.y[first..]);
        self.z.store(&mut lanes.z[first..]);
    }

    /// `self + 2·k` per lane.
    #[inline(always)]
    pub fn plus_twice(self, k: Self) -> Self {
        let two = Wide::splat(k.x.simd(), 2.0);
        Self {
            x: self.x + two * k.x,
            y: self.y + two * k.y,
            z: self.z + two * k.z,
        }
    }

    /// `self + k` per lane.
    #[inline(always)]
    pub fn plus(self, k: Self) -> Self {
        Self {
            x: self.x + k.x,
            y: self.y + k.y,
            z: self.z + k.z,
        }
    }

    /// `self + factor·rate` per lane.
    #[inline(always)]
    pub fn plus_scaled(self, factor: Wide<S>, rate: Self) -> Self {
        Self {
            x: self.x + factor * rate.x,
            y: self.y + factor * rate.y,
            z: self.z + factor * rate.z,
        }
    }

    /// `factor·self` per lane.
    #[inline(always)]
    fn scaled(self, factor: Wide<S>) -> Self {
        Self {
            x: factor * self.x,
            y: factor * self.y,
            z: factor * self.z,
        }
    }

    /// The wind subtracted, component by component (`WINDLESS`: the wind is +0.0 in every
    /// component, and x − (+0.0) is x, bit for bit, so nothing is subtracted).
    #[inline(always)]
    fn relative_to<const WINDLESS: bool>(self, wind: DVec3) -> Self {
        if WINDLESS {
            return self;
        }
        let simd = self.x.simd();
        Self {
            x: self.x - Wide::splat(simd, wind.x),
            y: self.y - Wide::splat(simd, wind.y),
            z: self.z - Wide::splat(simd, wind.z),
        }
    }

    /// |self|² as ((x² + y²) + z²).
    #[inline(always)]
    fn length_squared(self) -> Wide<S> {
        self.x * self.x + self.y * self.y + self.z * self.z
    }

    /// `w × u` with `self` = w.
    #[inline(always)]
    fn cross(self, u: Self) -> Self {
        let w = self;
        Self {
            x: w.y * u.z - u.y * w.z,
            y: w.z * u.x - u.z * w.x,
            z: w.x * u.y - u.x * w.y,
        }
    }
}

/// Cross 2020's lift cap: C_L = min(0.6·S, 0.35), so the cap applies above S = 0.35/0.6.
const S_CAP: f64 = 0.35 / 0.6;

/// What the seed's lift needs of the spin alone, per lane: |ω| and R|ω|. The seed's spin does
/// not decay, so within an RK4 step (and a whole flight phase) these are the same bits at
/// every force evaluation and can be computed once.
#[derive(Clone, Copy, Debug)]
pub struct SeedSpin<const N: usize> {
    /// |ω| (rad/s).
    pub w_len: [f64; N],
    /// R|ω| (m/s).
    pub r_w: [f64; N],
    /// 2R|ω| (m/s).
    pub two_r_w: [f64; N],
}

impl<const N: usize> SeedSpin<N> {
    /// The terms for spins `w`, lane by lane ([`SeedSpinWide::of`]).
    pub fn of(p: &AeroParams, w: &Lanes3<N>) -> Self {
        let mut out = Self {
            w_len: [0.0; N],
            r_w: [0.0; N],
            two_r_w: [0.0; N],
        };
        let one = one_lane();
        for i in 0..N {
            let spin = SeedSpinWide::of(p, Wide3::load(one, w, i));
            spin.w_len.store(&mut out.w_len[i..]);
            spin.r_w.store(&mut out.r_w[i..]);
            spin.two_r_w.store(&mut out.two_r_w[i..]);
        }
        out
    }
}

/// [`SeedSpin`] of a register of lanes.
#[derive(Clone, Copy, Debug)]
pub struct SeedSpinWide<S: Simd> {
    /// |ω| (rad/s).
    pub w_len: Wide<S>,
    /// R|ω| (m/s).
    pub r_w: Wide<S>,
    /// 2R|ω| (m/s).
    pub two_r_w: Wide<S>,
}

impl<S: Simd> SeedSpinWide<S> {
    /// The terms for spins `w`.
    #[inline(always)]
    pub fn of(p: &AeroParams, w: Wide3<S>) -> Self {
        let simd = w.x.simd();
        let w_len = w.length_squared().sqrt();
        let r_w = Wide::splat(simd, p.radius_m) * w_len;
        let two_r_w = Wide::splat(simd, 2.0) * r_w;
        Self {
            w_len,
            r_w,
            two_r_w,
        }
    }

    /// Lanes `first ..` of `spin`.
    #[inline(always)]
    pub fn load<const N: usize>(simd: S, spin: &SeedSpin<N>, first: usize) -> Self {
        Self {
            w_len: Wide::load(simd, &spin.w_len[first..]),
            r_w: Wide::load(simd, &spin.r_w[first..]),
            two_r_w: Wide::load(simd, &spin.two_r_w[first..]),
        }
    }
}

/// The drag coefficient of a model whose C_D does not depend on spin (or the override).
#[inline(always)]
fn constant_drag(p: &AeroParams) -> f64 {
    p.drag_override
        .or(p.model.constant_drag())
        .unwrap_or_default()
}

/// `scale·c − drag·u − g ẑ`: lift along `c` (ω × u, scaled), drag along the air velocity
/// `u`, gravity, as every model adds them.
#[inline(always)]
fn total<S: Simd>(
    p: &AeroParams,
    scale: Wide<S>,
    c: Wide3<S>,
    drag: Wide<S>,
    u: Wide3<S>,
) -> Wide3<S> {
    let g = Wide::splat(scale.simd(), p.gravity_mps2);
    Wide3 {
        x: scale * c.x - drag * u.x,
        y: scale * c.y - drag * u.y,
        z: (scale * c.z - drag * u.z) - g,
    }
}

/// The seed model's acceleration of a register of lanes (m/s²), and their speed relative to
/// the air (m/s), for velocities `v`, spins `w` and those spins' [`SeedSpinWide`] terms.
///
/// `WINDLESS` skips subtracting the wind, for a caller that has checked that every wind
/// component is +0.0 (x − (+0.0) is x, bit for bit, for every x).
///
/// C_L = 1/(2 + |u|/(R|ω|)) = R|ω|/(2R|ω| + |u|), with the full |ω|, along unit(ω × u): one
/// division instead of three.
#[inline(always)]
pub fn seed_accelerations<S: Simd, const WINDLESS: bool>(
    p: &AeroParams,
    v: Wide3<S>,
    w: Wide3<S>,
    spin: &SeedSpinWide<S>,
) -> (Wide3<S>, Wide<S>) {
    let simd = v.x.simd();
    let splat = |x| Wide::splat(simd, x);
    let u = v.relative_to::<WINDLESS>(p.wind_mps);
    let s2 = u.length_squared();
    let speed = s2.sqrt();
    let c = w.cross(u);
    let c2 = c.length_squared();
    let k = splat(p.k_per_m);
    let lifting = k * s2 * spin.r_w / ((spin.two_r_w + speed) * c2.sqrt());
    let zero = splat(0.0);
    let scale = (spin.w_len.gt(zero) & c2.gt(zero)).select(lifting, zero);
    let drag = splat(p.k_per_m * constant_drag(p)) * speed;
    (total(p, scale, c, drag, u), speed)
}

/// Acceleration (m/s²) and spin rate of change (rad/s²) of a register of lanes, for
/// velocities `v` and spins `w`.
///
/// m dv/dt = m g − ½ρA C_D |u| u + ½ρA C_L |u|²·unit(ω × u) with u = v − wind, and
/// dω/dt = −k_s |u| ω. With k = ρA/(2m) and S = R|ω × u|/|u|², Cross 2020's lift below its cap
/// is k·0.6S·|u|²·unit(ω × u) = 0.6·k·R·(ω × u): no square root, no division.
#[inline(always)]
pub fn accelerations<S: Simd>(p: &AeroParams, v: Wide3<S>, w: Wide3<S>) -> (Wide3<S>, Wide3<S>) {
    let simd = v.x.simd();
    let splat = |x| Wide::splat(simd, x);
    let (k, r) = (p.k_per_m, p.radius_m);
    let (a, speed) = match p.model {
        AeroModel::Cross2020 => {
            let u = v.relative_to::<false>(p.wind_mps);
            let s2 = u.length_squared();
            let speed = s2.sqrt();
            let c = w.cross(u);
            let drag = splat(k * constant_drag(p)) * speed;
            let uncapped = splat(0.6 * k * r);
            let c2 = c.length_squared();
            // Rarely taken: the lanes above the cap get C_L = 0.35, i.e. a lift of
            // 0.35·k·|u|²/|ω × u| per unit of ω × u. After the bounce a ball spinning at
            // thousands of rpm flies slowly enough for the cap to apply (S > 0.58); before
            // it, hardly ever. The cheap test runs for all lanes first, and the square root
            // and division only where some lane needs them.
            let below_cap = (splat(r * r) * c2).le(splat(S_CAP * S_CAP) * s2 * s2);
            let capped = !below_cap;
            let scale = if capped.any() {
                capped.select(splat(0.35 * k) * s2 / c2.sqrt(), uncapped)
            } else {
                uncapped
            };
            (total(p, scale, c, drag, u), speed)
        }
        AeroModel::Seed => seed_accelerations::<S, false>(p, v, w, &SeedSpinWide::of(p, w)),
        AeroModel::Stepanek1988 => {
            let u = v.relative_to::<false>(p.wind_mps);
            let s2 = u.length_squared();
            let speed = s2.sqrt();
            let c = w.cross(u);
            let c_len = c.length_squared().sqrt();
            let zero = splat(0.0);
            let s = s2.gt(zero).select(splat(r) * c_len / s2, zero);
            let cd = match p.drag_override {
                Some(cd) => splat(cd),
                None => s.map(|s| AeroModel::Stepanek1988.drag_coefficient(s)),
            };
            let lift = s.map(|s| AeroModel::Stepanek1988.lift_coefficient(s));
            let scale = c_len.gt(zero).select(splat(k) * lift * s2 / c_len, zero);
            (total(p, scale, c, splat(k) * cd * speed, u), speed)
        }
    };
    let spin_down = splat(-p.spin_decay_per_m) * speed;
    (a, w.scaled(spin_down))
}

impl AeroParams {
    /// Acceleration (m/s²) and spin rate of change (rad/s²) for velocity `v` and spin `w`
    /// (the force law of [`accelerations`], for one ball).
    #[inline]
    pub fn derivatives(&self, v: DVec3, w: DVec3) -> (DVec3, DVec3) {
        let one = one_lane();
        let lane = |d: DVec3| Wide3 {
            x: Wide::splat(one, d.x),
            y: Wide::splat(one, d.y),
            z: Wide::splat(one, d.z),
        };
        let (a, dw) = accelerations(self, lane(v), lane(w));
        let vec = |l: Wide3<_>| DVec3::new(l.x.lane0(), l.y.lane0(), l.z.lane0());
        (vec(a), vec(dw))
    }
}
