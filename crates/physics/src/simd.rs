//! Explicit SIMD: [`Wide`], as many lanes as one vector register holds, on the widest vector
//! unit the processor has. The force law and RK4 (`forces`, `integrate`) are written once on
//! it; [`on_vector_unit`] runs them with AVX-512 (8 lanes of f64), AVX2 (4, registers taken in
//! pairs) or NEON (2), as the processor says at run time, or one lane at a time where there is
//! none (the `pulp` crate's dispatch), and a lone ball is the one-lane case of the same code.
//!
//! Only IEEE operations that are exactly rounded in every vector unit are used (add, sub,
//! mul, div, sqrt, compares and selects; no fused multiply-add and no approximate
//! reciprocal), so every path gives every lane the same bits: only the speed differs.

use std::ops::{Add, BitAnd, Div, Mul, Not, Sub};

pub use pulp::Simd;

/// A vector register of f64 lanes of the vector unit `S` (for AVX2 taken in pairs, two ymm
/// registers: pulp's `V3_512b`).
#[derive(Clone, Copy, Debug)]
pub struct Wide<S: Simd> {
    simd: S,
    v: S::f64s,
}

/// A lane mask of the vector unit `S` (the result of a comparison).
#[derive(Clone, Copy, Debug)]
pub struct Mask<S: Simd> {
    simd: S,
    m: S::m64s,
}

impl<S: Simd> Wide<S> {
    /// Every lane `x`.
    #[inline(always)]
    pub fn splat(simd: S, x: f64) -> Self {
        Self {
            simd,
            v: simd.splat_f64s(x),
        }
    }

    /// The first [`Simd::F64_LANES`] of `lanes` (which holds at least that many).
    #[inline(always)]
    pub fn load(simd: S, lanes: &[f64]) -> Self {
        Self {
            simd,
            v: S::as_simd_f64s(lanes).0[0],
        }
    }

    /// Writes the lanes into the first [`Simd::F64_LANES`] of `lanes`.
    #[inline(always)]
    pub fn store(self, lanes: &mut [f64]) {
        S::as_mut_simd_f64s(lanes).0[0] = self.v;
    }

    /// The vector unit.
    #[inline(always)]
    pub fn simd(self) -> S {
        self.simd
    }

    /// The first lane.
    #[inline(always)]
    pub fn lane0(self) -> f64 {
        let lanes: &[f64] = pulp::bytemuck::cast_slice(std::slice::from_ref(&self.v));
        lanes[0]
    }

    /// The square root of every lane (exactly rounded).
    #[inline(always)]
    pub fn sqrt(self) -> Self {
        Self {
            simd: self.simd,
            v: self.simd.sqrt_f64s(self.v),
        }
    }

    /// Lanes where `self ≤ other`.
    #[inline(always)]
    pub fn le(self, other: Self) -> Mask<S> {
        self.mask(self.simd.less_than_or_equal_f64s(self.v, other.v))
    }

    /// Lanes where `self > other`.
    #[inline(always)]
    pub fn gt(self, other: Self) -> Mask<S> {
        self.mask(self.simd.greater_than_f64s(self.v, other.v))
    }

    /// Lanes where `self == other`.
    #[inline(always)]
    pub fn eq(self, other: Self) -> Mask<S> {
        self.mask(self.simd.equal_f64s(self.v, other.v))
    }

    /// `f` of every lane, one lane at a time (for what no vector unit computes, like `powf`).
    #[inline(always)]
    pub fn map(mut self, f: impl Fn(f64) -> f64) -> Self {
        let lanes: &mut [f64] = pulp::bytemuck::cast_slice_mut(std::slice::from_mut(&mut self.v));
        for x in lanes {
            *x = f(*x);
        }
        self
    }

    #[inline(always)]
    fn mask(self, m: S::m64s) -> Mask<S> {
        Mask { simd: self.simd, m }
    }

    #[inline(always)]
    fn with(self, v: S::f64s) -> Self {
        Self { simd: self.simd, v }
    }
}

impl<S: Simd> Mask<S> {
    /// Per lane, `if_true` where the mask is set and `if_false` elsewhere.
    #[inline(always)]
    pub fn select(self, if_true: Wide<S>, if_false: Wide<S>) -> Wide<S> {
        if_true.with(self.simd.select_f64s(self.m, if_true.v, if_false.v))
    }

    /// Whether any lane is set.
    #[inline(always)]
    pub fn any(self) -> bool {
        // Branch-free: the lanes' bits or-ed together (pulp's `first_true_m64s` scans them
        // one by one through memory).
        let simd = self.simd;
        let set = simd.select_u64s(self.m, simd.splat_u64s(1), simd.splat_u64s(0));
        let lanes: &[u64] = pulp::bytemuck::cast_slice(std::slice::from_ref(&set));
        lanes.iter().fold(0, |any, &lane| any | lane) != 0
    }
}

/// Lanes where the mask is not set.
impl<S: Simd> Not for Mask<S> {
    type Output = Self;
    #[inline(always)]
    fn not(self) -> Self {
        Self {
            simd: self.simd,
            m: self.simd.not_m64s(self.m),
        }
    }
}

impl<S: Simd> BitAnd for Mask<S> {
    type Output = Self;
    #[inline(always)]
    fn bitand(self, other: Self) -> Self {
        Self {
            simd: self.simd,
            m: self.simd.and_m64s(self.m, other.m),
        }
    }
}

macro_rules! lane_op {
    ($trait:ident, $method:ident, $op:ident) => {
        impl<S: Simd> $trait for Wide<S> {
            type Output = Self;
            #[inline(always)]
            fn $method(self, other: Self) -> Self {
                self.with(self.simd.$op(self.v, other.v))
            }
        }
    };
}
lane_op!(Add, add, add_f64s);
lane_op!(Sub, sub, sub_f64s);
lane_op!(Mul, mul, mul_f64s);
lane_op!(Div, div, div_f64s);

/// Work to run on a vector unit: [`on_vector_unit`] calls `run` with the unit's token,
/// compiled for that unit's instructions (everything `run` inlines is).
pub trait VectorWork {
    /// What the work gives back.
    type Output;
    /// Does the work with vector unit `simd`.
    fn run<S: Simd>(self, simd: S) -> Self::Output;
}

struct Dispatched<W>(W);

impl<W: VectorWork> pulp::WithSimd for Dispatched<W> {
    type Output = W::Output;
    #[inline(always)]
    fn with_simd<S: Simd>(self, simd: S) -> W::Output {
        self.0.run(simd)
    }
}

/// A vector unit of this processor to run lanes on: the widest ([`Self::detect`], a few cached
/// feature tests; a batch asks once), or any other it has ([`Self::all`], which the tests run
/// every batch on).
#[derive(Clone, Copy, Debug)]
pub struct VectorUnit(Unit);

#[derive(Clone, Copy, Debug)]
enum Unit {
    /// What pulp finds: AVX-512, AVX2 (whose registers we pair), NEON, or none.
    Widest(pulp::Arch),
    /// AVX2 one register at a time.
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    Avx2Single(pulp::x86::V3),
    /// AVX2 in pairs of registers, as the widest unit of an AVX2 processor (tested beside
    /// AVX-512 on one that has both).
    #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
    Avx2Paired(pulp::x86::V3),
    /// One lane at a time, as on a processor with no vector unit.
    OneLane,
}

impl VectorUnit {
    /// The widest unit (a few cached feature tests).
    #[inline]
    pub fn detect() -> Self {
        Self(Unit::Widest(pulp::Arch::new()))
    }

    /// Every unit this processor can run, the widest first: each gives the same bits.
    pub fn all() -> Vec<Self> {
        let widest = Self::detect();
        let mut units = vec![widest];
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        if let Some(v3) = pulp::x86::V3::try_new() {
            if !matches!(widest.0, Unit::Widest(pulp::Arch::V3(_))) {
                units.push(Self(Unit::Avx2Paired(v3)));
            }
            units.push(Self(Unit::Avx2Single(v3)));
        }
        units.push(Self(Unit::OneLane));
        units
    }
}

/// AVX2's registers in pairs (pulp's `V3_512b`: every operation on two independent ymm
/// registers, 8 lanes). An RK4 step is a long chain of dependent operations (each stage's
/// forces wait on a square root); two registers' chains side by side keep the vector unit
/// busy (the validated model's batches about 25 % faster than one register at a time, the
/// seed's 30 %, on an AMD EPYC with AVX2).
#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
struct Paired<W>(W, pulp::x86::V3);

#[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
impl<W: VectorWork> pulp::WithSimd for Paired<W> {
    type Output = W::Output;
    #[inline(always)]
    fn with_simd<S: Simd>(self, _: S) -> W::Output {
        self.0.run(pulp::x86::V3_512b(self.1))
    }
}

/// Runs `work` on `unit`.
#[inline(always)]
pub fn on_vector_unit<W: VectorWork>(unit: VectorUnit, work: W) -> W::Output {
    match unit.0 {
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        Unit::Widest(pulp::Arch::V3(v3)) => Simd::vectorize(v3, Paired(work, v3)),
        Unit::Widest(arch) => arch.dispatch(Dispatched(work)),
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        Unit::Avx2Paired(v3) => Simd::vectorize(v3, Paired(work, v3)),
        #[cfg(any(target_arch = "x86", target_arch = "x86_64"))]
        Unit::Avx2Single(v3) => Simd::vectorize(v3, Dispatched(work)),
        Unit::OneLane => work.run(one_lane()),
    }
}

/// The vector path the batches take on this processor: its instruction set and how many f64
/// lanes a register holds. `spinlab bench` reports it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct VectorPath {
    /// The instruction set, e.g. "AVX2+FMA (x86-64-v3)"; "scalar" where none is used.
    pub name: &'static str,
    /// f64 lanes per register.
    pub f64_lanes: usize,
}

/// The vector path [`on_vector_unit`] takes on this processor.
pub fn vector_path() -> VectorPath {
    struct Which;
    impl VectorWork for Which {
        type Output = VectorPath;
        fn run<S: Simd>(self, _: S) -> VectorPath {
            let unit = std::any::type_name::<S>();
            let name = if unit.ends_with("V4") {
                "AVX-512 (x86-64-v4)"
            } else if unit.ends_with("V3_512b") {
                "AVX2+FMA (x86-64-v3), registers in pairs"
            } else if unit.contains("Neon") {
                "NEON (aarch64)"
            } else if unit.contains("Simd128") || unit.contains("RelaxedSimd") {
                "wasm simd128"
            } else {
                "scalar"
            };
            VectorPath {
                name,
                f64_lanes: S::F64_LANES,
            }
        }
    }
    on_vector_unit(VectorUnit::detect(), Which)
}

/// The f64 lanes of a register of `simd`.
#[inline(always)]
pub fn width<S: Simd>(_simd: S) -> usize {
    S::F64_LANES
}

/// Runs `$body` for every register of vector unit `$simd` that `$lanes` lanes fill, with
/// `$unit` the unit and `$first` the register's first lane, then for each lane left over with
/// `$unit` the one-lane unit ([`one_lane`]): the body is compiled for both.
macro_rules! each_register {
    ($simd:expr, $lanes:expr, |$unit:ident, $first:ident| $body:block) => {{
        let simd = $simd;
        let width = $crate::simd::width(simd);
        let full = $lanes / width * width;
        for $first in (0..full).step_by(width) {
            let $unit = simd;
            $body
        }
        for $first in full..$lanes {
            let $unit = $crate::simd::one_lane();
            $body
        }
    }};
}
pub(crate) use each_register;

/// The one-lane unit: what a lone ball and a batch's leftover lanes step with.
#[inline(always)]
pub fn one_lane() -> pulp::Scalar {
    pulp::Scalar::new()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn this_processor_has_a_named_path() {
        let path = vector_path();
        assert!(
            path.f64_lanes >= 1 && crate::LANES.is_multiple_of(path.f64_lanes),
            "{path:?}"
        );
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            assert!(path.f64_lanes >= 4, "{path:?}");
        }
    }

    #[test]
    fn lanes_compute_what_scalars_do() {
        struct Check;
        impl VectorWork for Check {
            type Output = ();
            fn run<S: Simd>(self, simd: S) {
                let xs = [2.0, -0.0, f64::NAN, 1e-310, 7.5, 3.0, -4.0, f64::INFINITY];
                let ys = [3.0, 0.0, 1.0, 2.0, 0.0, 3.0, 5.0, 1.0];
                let w = S::F64_LANES;
                let mut out = [0.0; 8];
                for c in 0..xs.len() / w {
                    let (x, y) = (
                        Wide::load(simd, &xs[c * w..]),
                        Wide::load(simd, &ys[c * w..]),
                    );
                    let r = (!x.le(y)).select((x * y + x) / y - x, x.sqrt());
                    r.store(&mut out[c * w..]);
                    for i in c * w..(c + 1) * w {
                        // NaN compares false: such a lane takes the `else` branch.
                        let want = if xs[i] <= ys[i] {
                            xs[i].sqrt()
                        } else {
                            (xs[i] * ys[i] + xs[i]) / ys[i] - xs[i]
                        };
                        assert_eq!(out[i].to_bits(), want.to_bits(), "lane {i} of {w}");
                    }
                }
            }
        }
        on_vector_unit(VectorUnit::detect(), Check);
        Check.run(one_lane());
    }
}
