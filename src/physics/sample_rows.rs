//! Writes eight lanes' step samples at once: the lanes' states are kept field by field (one
//! array per coordinate), a [`Sample`] is one lane's fields side by side, and turning the one
//! into the other lane by lane took ten loads and eleven stores per sample, a third of a seed
//! batch's time (`perf`). With AVX-512 an 8×8 transpose in registers makes each sample one
//! 64-byte store and one masked 24-byte store. The bytes written are those of
//! [`Record::step_sample`](super::builder::Record::step_sample): the same values, −0.0 turned
//! to 0.0 in the velocity and spin, `event` false.

#[cfg(target_arch = "x86_64")]
use super::integrate::LaneStates;
use super::trajectory::Sample;

/// Lanes per transposed group: one AVX-512 register of f64.
pub const GROUP: usize = 8;

// The layout the writer stores into: `Sample` is `repr(C)` (and glam's `DVec3` too), so the
// ten f64 come first in order, then `phase` and `event`, then padding (on x86_64, where the
// writer exists: a 32-bit target aligns f64 to 4 bytes and has no padding).
#[cfg(target_arch = "x86_64")]
const _: () = {
    use std::mem::{offset_of, size_of};
    assert!(size_of::<glam::DVec3>() == 24);
    assert!(offset_of!(Sample, t_s) == 0);
    assert!(offset_of!(Sample, position_m) == 8);
    assert!(offset_of!(Sample, velocity_mps) == 32);
    assert!(offset_of!(Sample, spin_rad_s) == 56);
    assert!(offset_of!(Sample, phase) == 80);
    assert!(offset_of!(Sample, event) == 81);
    assert!(size_of::<Sample>() == 88);
};

/// Whether this processor can run [`write_group`] (AVX-512 F and VL).
#[inline(always)]
pub fn available() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        std::arch::is_x86_feature_detected!("avx512f")
            && std::arch::is_x86_feature_detected!("avx512vl")
    }
    #[cfg(not(target_arch = "x86_64"))]
    {
        false
    }
}

/// Writes the step samples of lanes `first .. first + GROUP` of `states`, at times `t_s` and
/// in phases `phase`, to `slots` (one per lane, in lane order), with `event` false.
///
/// # Safety
/// [`available`] must have returned true, and every slot must be valid for writing one
/// `Sample` (for example a `Vec<Sample>`'s first spare slot), no two the same. The slots are
/// written in full (padding aside), so the caller may then count them as initialised.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f,avx512vl")]
pub unsafe fn write_group<const N: usize>(
    states: &LaneStates<N>,
    t_s: &[f64; N],
    phase: &[u8; N],
    first: usize,
    slots: &[*mut Sample; GROUP],
) {
    use std::arch::x86_64::*;
    assert!(first + GROUP <= N, "a whole group of lanes");
    let row = |lanes: &[f64; N]| lanes[first..first + GROUP].as_ptr();
    // Adding +0.0 turns −0.0 into 0.0 and leaves every other value as it is.
    let zero = _mm512_setzero_pd();
    let (p, v, w) = (&states.p, &states.v, &states.w);
    let head = [
        _mm512_loadu_pd(row(t_s)),
        _mm512_loadu_pd(row(&p.x)),
        _mm512_loadu_pd(row(&p.y)),
        _mm512_loadu_pd(row(&p.z)),
        _mm512_add_pd(_mm512_loadu_pd(row(&v.x)), zero),
        _mm512_add_pd(_mm512_loadu_pd(row(&v.y)), zero),
        _mm512_add_pd(_mm512_loadu_pd(row(&v.z)), zero),
        _mm512_add_pd(_mm512_loadu_pd(row(&w.x)), zero),
    ];
    let wy = _mm512_add_pd(_mm512_loadu_pd(row(&w.y)), zero);
    let wz = _mm512_add_pd(_mm512_loadu_pd(row(&w.z)), zero);
    // `phase` in the low byte of a zero word: bytes 80..88 of a sample (`event` false).
    let phases = _mm512_castsi512_pd(_mm512_cvtepu8_epi64(_mm_loadl_epi64(
        phase[first..].as_ptr().cast(),
    )));
    let tail = [wy, wz, phases, zero];
    let heads = transpose_8x8(head);
    let tails = transpose_4x8(tail);
    for (k, slot) in slots.iter().enumerate() {
        let at = slot.cast::<f64>();
        _mm512_storeu_pd(at, heads[k]);
        // wy, wz and the phase word: three of the four.
        _mm256_mask_storeu_pd(at.add(8), 0b0111, tails[k]);
    }
}

/// Rows `rows[f]` (field f of lanes 0..8) to columns: `out[k]` is lane k's eight fields.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn transpose_8x8(rows: [std::arch::x86_64::__m512d; 8]) -> [std::arch::x86_64::__m512d; GROUP] {
    use std::arch::x86_64::*;
    // Pairs: t[2j] holds (r2j[k], r2j+1[k]) for even k, t[2j+1] for odd k.
    let mut t = [_mm512_setzero_pd(); 8];
    for j in 0..4 {
        t[2 * j] = _mm512_unpacklo_pd(rows[2 * j], rows[2 * j + 1]);
        t[2 * j + 1] = _mm512_unpackhi_pd(rows[2 * j], rows[2 * j + 1]);
    }
    // Quads of fields 0..4 (q[0..4]) and 4..8 (q[4..8]): q[h + 4i] with pair index p holds
    // lanes p (low half) and p + 4 (high half) for p = 0, 2 from the even pairs and 1, 3 from
    // the odd ones.
    let [low, high] = pair_picks();
    let mut q = [_mm512_setzero_pd(); 8];
    for half in 0..2 {
        let (a, b) = (4 * half, 4 * half + 2);
        // Lanes 0|4, 2|6 from the even pairs; 1|5, 3|7 from the odd pairs.
        q[4 * half] = _mm512_permutex2var_pd(t[a], low, t[b]);
        q[4 * half + 1] = _mm512_permutex2var_pd(t[a + 1], low, t[b + 1]);
        q[4 * half + 2] = _mm512_permutex2var_pd(t[a], high, t[b]);
        q[4 * half + 3] = _mm512_permutex2var_pd(t[a + 1], high, t[b + 1]);
    }
    // q[i] (i = 0..4) holds lanes i and i + 4 of fields 0..4; q[i + 4] of fields 4..8.
    let mut out = [_mm512_setzero_pd(); GROUP];
    for i in 0..4 {
        out[i] = _mm512_shuffle_f64x2(q[i], q[i + 4], 0b01_00_01_00);
        out[i + 4] = _mm512_shuffle_f64x2(q[i], q[i + 4], 0b11_10_11_10);
    }
    out
}

/// The `_mm512_permutex2var_pd` picks (elements of a, then 8 + of b; `_mm512_set_epi64`
/// lists the highest element first) that join two unpacked pairs of rows: `low` takes the
/// first pair of each 256-bit half ([a0, a1, b0, b1, a4, a5, b4, b5]: lanes p and p + 4),
/// `high` the second ([a2, a3, b2, b3, a6, a7, b6, b7]).
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn pair_picks() -> [std::arch::x86_64::__m512i; 2] {
    use std::arch::x86_64::_mm512_set_epi64;
    [
        _mm512_set_epi64(13, 12, 5, 4, 9, 8, 1, 0),
        _mm512_set_epi64(15, 14, 7, 6, 11, 10, 3, 2),
    ]
}

/// Four rows of eight lanes to columns: `out[k]` is lane k's four fields.
#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx512f")]
fn transpose_4x8(rows: [std::arch::x86_64::__m512d; 4]) -> [std::arch::x86_64::__m256d; GROUP] {
    use std::arch::x86_64::*;
    let even01 = _mm512_unpacklo_pd(rows[0], rows[1]);
    let odd01 = _mm512_unpackhi_pd(rows[0], rows[1]);
    let even23 = _mm512_unpacklo_pd(rows[2], rows[3]);
    let odd23 = _mm512_unpackhi_pd(rows[2], rows[3]);
    let [low, high] = pair_picks();
    // Each holds lane i in its low half and lane i + 4 in its high half.
    let q = [
        _mm512_permutex2var_pd(even01, low, even23),
        _mm512_permutex2var_pd(odd01, low, odd23),
        _mm512_permutex2var_pd(even01, high, even23),
        _mm512_permutex2var_pd(odd01, high, odd23),
    ];
    let mut out = [_mm256_setzero_pd(); GROUP];
    for i in 0..4 {
        out[i] = _mm512_castpd512_pd256(q[i]);
        out[i + 4] = _mm512_extractf64x4_pd(q[i], 1);
    }
    out
}

#[cfg(all(test, target_arch = "x86_64"))]
mod tests {
    use super::*;
    use crate::physics::integrate::State;
    use glam::DVec3;

    /// Every field of every lane distinct (and some −0.0), so a value in the wrong place or
    /// a sign left on a zero shows.
    fn states() -> (LaneStates<16>, [f64; 16], [u8; 16]) {
        let mut states = LaneStates::<16>::ZERO;
        let mut t_s = [0.0; 16];
        let mut phase = [0; 16];
        for k in 0..16 {
            let f = |field: usize| (100 * k + field) as f64 + 0.25;
            let v = DVec3::new(f(4), if k == 3 { -0.0 } else { f(5) }, f(6));
            let w = DVec3::new(f(7), f(8), if k == 9 { -0.0 } else { f(9) });
            let p = DVec3::new(f(1), f(2), f(3));
            states.set(k, &State { p, v, w });
            t_s[k] = f(0);
            phase[k] = 1 + (k % 3) as u8;
        }
        (states, t_s, phase)
    }

    #[test]
    fn a_group_writes_what_each_lane_would_record_bit_for_bit() {
        if !available() {
            eprintln!("no AVX-512 here: nothing to check");
            return;
        }
        let (states, t_s, phase) = states();
        for first in [0, 8] {
            // A guard sample after each slot must survive: the masked store stops at 88 bytes.
            let guard = Sample {
                t_s: -7.0,
                position_m: DVec3::splat(-7.0),
                velocity_mps: DVec3::splat(-7.0),
                spin_rad_s: DVec3::splat(-7.0),
                phase: 9,
                event: true,
            };
            let mut out = vec![guard; 2 * GROUP];
            let base = out.as_mut_ptr();
            let slots: [*mut Sample; GROUP] = std::array::from_fn(|k| base.wrapping_add(2 * k));
            // SAFETY: AVX-512 is here; each slot is a distinct element of `out`.
            unsafe { write_group(&states, &t_s, &phase, first, &slots) };
            for k in 0..GROUP {
                let lane = first + k;
                // What `Record::step_sample` pushes for the lane.
                let expected = crate::physics::builder::sample(
                    t_s[lane],
                    &states.get(lane),
                    phase[lane],
                    false,
                );
                assert_eq!(
                    format!("{:?}", out[2 * k]),
                    format!("{expected:?}"),
                    "lane {lane}"
                );
                assert_eq!(out[2 * k + 1], guard, "the sample after lane {lane}'s");
            }
        }
    }
}
