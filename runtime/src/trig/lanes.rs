//! `f64` sines and cosines of several angles at once, for the generated code, which knows all
//! its angles before it needs any of them.
//!
//! Calling the platform's `sin` and `cos` once per joint pays two calls, two range reductions
//! and a branchy path per angle. Here every angle goes through the same branch-free
//! arithmetic in SIMD lanes: two angles per instruction with the SSE2 of every x86-64, four
//! when the build enables AVX2 (`-C target-cpu=...`), with the same results either way. Other
//! architectures run the same arithmetic two scalars at a time; the generated code uses it
//! only on x86-64, where it is measured.
//!
//! The arithmetic is fdlibm's (Sun Microsystems, as in musl and the `libm` crate), made
//! branch-free:
//! - the reduction x = k pi/2 + (y0 + y1) of its medium range, pi/2 split in 33-bit parts
//!   whose products with k are exact for |k| < 2^20, with all three parts always applied and
//!   their rounding errors carried exactly (TwoSum) where fdlibm tests for cancellation;
//! - its `__sin` and `__cos` kernels on [-pi/4, pi/4] with the tail y1, both from one
//!   reduced argument;
//! - the quadrant by bit operations (swap and sign), as the `f32` version does.
//!
//! Beyond [`REDUCED`] (2^20 rad), and for NaN and infinities, a lane is libm's `sincos`,
//! correct if slower. The tests hold every lane within 2 ulp of the platform's `sin`/`cos`
//! over 10^7 points up to 1000 rad, the neighbours of multiples of pi/4, and large arguments.
//!
//! Why not a crate: `wide`'s `f64x2::sin_cos` (Agner Fog's vector class library) reduces
//! with pi/2 in three parts whose products with k are not exact for large k, drops the
//! reduced argument's tail before the polynomials, and answers (0, 1) beyond its range
//! instead of falling back. The arithmetic here is 60 lines of published fdlibm; the rest
//! of the file is the lane types.

// The constants are fdlibm's, written with the digits it publishes them with.
#![allow(clippy::excessive_precision, clippy::unreadable_literal)]

/// |x| up to which the reduction is exact (k < 2^20 quadrants); beyond it, libm.
pub const REDUCED: f64 = 1_048_576.0;

const INV_PIO2: f64 = core::f64::consts::FRAC_2_PI;
// pi/2 = PIO2_1 + PIO2_2 + PIO2_3 + PIO2_3T, the first three with 33 significant bits.
const PIO2_1: f64 = 1.57079632673412561417e+00;
const PIO2_2: f64 = 6.07710050630396597660e-11;
const PIO2_3: f64 = 2.02226624871116645580e-21;
const PIO2_3T: f64 = 8.47842766036889956997e-32;

const S1: f64 = -1.66666666666666324348e-01;
const S2: f64 = 8.33333333332248946124e-03;
const S3: f64 = -1.98412698298579493134e-04;
const S4: f64 = 2.75573137070700676789e-06;
const S5: f64 = -2.50507602534068634195e-08;
const S6: f64 = 1.58969099521155010221e-10;

const C1: f64 = 4.16666666666666019037e-02;
const C2: f64 = -1.38888888888741095749e-03;
const C3: f64 = 2.48015872894767294178e-05;
const C4: f64 = -2.75573143513906633035e-07;
const C5: f64 = 2.08757232129817482790e-09;
const C6: f64 = -1.13596475577881948265e-11;

/// (sin x, cos x) of every `x[i]` \[rad\].
///
/// Always inlined: called through a function boundary, its caller reads each (sin, cos)
/// pair with one 16-byte load of what were two 8-byte stores, which the processor cannot
/// forward, and the PUMA's `jacobian` took 106 ns instead of 82.
///
/// With std, in a build without AVX2, at least [`AVX2_FROM`] angles go through
/// `sin_cos_f64_avx2` when the processor has AVX2 (detected once, then a load and a
/// branch): the same arithmetic four lanes at a time, so the same results bit for bit.
#[inline(always)]
pub fn sin_cos_f64<const M: usize>(x: [f64; M]) -> [(f64, f64); M] {
    #[cfg(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx2")))]
    if M >= AVX2_FROM && std::is_x86_feature_detected!("avx2") {
        // SAFETY: the processor has AVX2, just detected.
        return unsafe { sin_cos_f64_avx2(&x) };
    }
    lanes::<Native, M>(x, false)
}

/// How many angles make the call to `sin_cos_f64_avx2` worth it. Its result comes back
/// through memory, read in pieces the size its lanes stored them in; below this the SSE2
/// lanes inline in the caller are as fast.
#[cfg(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx2")))]
pub const AVX2_FROM: usize = 8;

/// [`sin_cos_f64`] in AVX2's four lanes, for a build that does not enable AVX2 running on a
/// processor that has it (every x86-64 from 2013 or 2015 on). Not inlined: it is compiled
/// for AVX2 and its callers are not.
///
/// # Safety
/// The processor must have AVX2.
#[cfg(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx2")))]
#[target_feature(enable = "avx2")]
#[inline(never)]
pub unsafe fn sin_cos_f64_avx2<const M: usize>(x: &[f64; M]) -> [(f64, f64); M] {
    // The angles read one by one: the caller has just stored them 8 bytes at a time (the
    // generated code builds the array from its joint values), and a 32-byte load of four such
    // stores is not forwarded; it waits until they reach the cache. Volatile, so that the
    // eight-byte reads are not merged back into one wide load.
    let mut angles = [0.0; M];
    for (a, x) in angles.iter_mut().zip(x) {
        // SAFETY: `x` is a reference, so valid and aligned for the read.
        *a = unsafe { core::ptr::read_volatile(x) };
    }
    lanes::<avx2::Avx2, M>(angles, true)
}

/// Every angle through [`reduced`] in `P`'s lanes (the last group padded with zeros), and
/// libm beyond the reduced range. `paired`: each (sin, cos) from [`Pair::pairs`], for a
/// caller that reads the result from memory (`sin_cos_f64_avx2`); otherwise lane by lane,
/// as the inlined lanes were measured with.
#[inline(always)]
fn lanes<P: Pair, const M: usize>(x: [f64; M], paired: bool) -> [(f64, f64); M] {
    let mut out = [(0.0, 0.0); M];
    let width = P::WIDTH;
    let mut i = 0;
    while i < M {
        let lane = |j: usize| if j < width && i + j < M { x[i + j] } else { 0.0 };
        let (s, c) = reduced(P::new([lane(0), lane(1), lane(2), lane(3)]));
        if paired {
            let pairs = P::pairs(s, c);
            for (j, &[s, c]) in pairs.iter().enumerate().take(width) {
                if i + j < M {
                    out[i + j] = (s, c);
                }
            }
        } else {
            let (s, c) = (s.get(), c.get());
            for j in 0..width {
                if i + j < M {
                    out[i + j] = (s[j], c[j]);
                }
            }
        }
        i += width;
    }
    // The rare lane outside the reduced range (never taken by joint angles).
    for (o, &x) in out.iter_mut().zip(&x) {
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN goes to libm too
        if !(x.abs() <= REDUCED) {
            *o = libm::sincos(x);
        }
    }
    out
}

/// (sin x, cos x) for |x| <= [`REDUCED`]; garbage (no panic) beyond.
///
/// Written for latency, since one call's lanes are all the work there is: the reduced
/// argument y0 goes straight on to the polynomials, and its tail y1 (the rounding errors,
/// needed only in the last additions) is computed beside them.
#[inline(always)]
fn reduced<P: Pair>(x: P) -> (P, P) {
    let k = P::splat;
    // k = round(x 2/pi) without a branch: adding 1.5 * 2^52 leaves no fraction bits, and the
    // sum's low bits are k's (two's complement), so k mod 4 needs no conversion.
    const ROUNDER: f64 = 6_755_399_441_055_744.0;
    let t = x * k(INV_PIO2) + k(ROUNDER);
    let kf = t - k(ROUNDER);
    // x - k pi/2 = y0 + y1: the first step is exact (33-bit part, Sterbenz), the next two
    // products are exact, and the two differences' rounding errors (TwoSum) make y1.
    let r = x - kf * k(PIO2_1);
    let (w2, w3) = (kf * k(PIO2_2), kf * k(PIO2_3));
    let a = r - w2;
    let y0 = a - w3;
    let y1 = (two_sum_error(r, -w2, a) + two_sum_error(a, -w3, y0)) - kf * k(PIO2_3T);
    // fdlibm's kernels, sharing z = y0^2; the sums are grouped so that the small terms meet
    // first and y0 (resp. 1 - z/2) last, as fdlibm's are.
    let z = y0 * y0;
    let w = z * z;
    let rs = k(S2) + z * (k(S3) + z * k(S4)) + z * w * (k(S5) + z * k(S6));
    let v = z * y0;
    let s = y0 + (v * k(S1) + (((z * v) * rs - z * (k(0.5) * y1)) + y1));
    let rc = z * (k(C1) + z * (k(C2) + z * k(C3))) + w * w * (k(C4) + z * (k(C5) + z * k(C6)));
    let hz = k(0.5) * z;
    let one_minus_hz = k(1.0) - hz;
    let c = one_minus_hz + (((k(1.0) - one_minus_hz) - hz) + (z * rc - y0 * y1));
    // Odd k swaps sine and cosine (a select by mask); sin changes sign for k = 2, 3 and cos
    // for k = 1, 2 (mod 4).
    let swap = t.odd_mask();
    let (sin, cos) = (P::select(swap, c, s), P::select(swap, s, c));
    (sin.flip_sign(t.bit_to_sign(0)), cos.flip_sign(t.bit_to_sign(1)))
}

/// The rounding error of `s = a + b` (Knuth's TwoSum: exact, whatever the magnitudes).
#[inline(always)]
fn two_sum_error<P: Pair>(a: P, b: P, s: P) -> P {
    let bb = s - a;
    (a - (s - bb)) + (b - bb)
}

/// WIDTH f64 lanes and the operations [`reduced`] needs (two with SSE2, four with AVX2).
trait Pair: Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self> {
    const WIDTH: usize;
    /// The first WIDTH values.
    fn new(v: [f64; 4]) -> Self;
    fn splat(v: f64) -> Self;
    /// The lanes, then zeros.
    fn get(self) -> [f64; 4];
    /// (sin, cos) lane by lane, from the sines and the cosines.
    #[inline(always)]
    fn pairs(sin: Self, cos: Self) -> [[f64; 2]; 4] {
        let (s, c) = (sin.get(), cos.get());
        [[s[0], c[0]], [s[1], c[1]], [s[2], c[2]], [s[3], c[3]]]
    }
    /// All ones in the lanes whose bit pattern is odd (k odd, in the rounder's sum).
    fn odd_mask(self) -> Self;
    /// The sign bit where bit 1 of (pattern + `add`) is set (sin: k = 2, 3; cos with `add`
    /// 1: k = 1, 2 mod 4).
    fn bit_to_sign(self, add: i64) -> Self;
    fn select(mask: Self, yes: Self, no: Self) -> Self;
    fn flip_sign(self, sign: Self) -> Self;
}

use core::ops::{Add, Mul, Neg, Sub};

#[cfg(all(target_arch = "x86_64", not(target_feature = "avx2")))]
type Native = sse2::Sse2;

#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
type Native = avx2::Avx2;

#[cfg(not(target_arch = "x86_64"))]
type Native = portable::Scalars;

/// Two f64 lanes in one SSE2 register (every x86-64 has SSE2). Written with the intrinsics
/// rather than left to the autovectoriser, which packed one version of this arithmetic and
/// not the next.
#[cfg(all(target_arch = "x86_64", not(target_feature = "avx2")))]
#[allow(unused_unsafe)] // the intrinsics are safe to call from Rust 1.87, unsafe before
mod sse2 {
    use core::arch::x86_64::*;

    #[derive(Clone, Copy)]
    pub struct Sse2(__m128d);

    // SAFETY (every block below): SSE2 is part of the x86-64 baseline, so these instructions
    // exist on every target this module is compiled for; none touches memory.
    impl super::Pair for Sse2 {
        const WIDTH: usize = 2;
        #[inline(always)]
        fn new(v: [f64; 4]) -> Sse2 {
            Sse2(unsafe { _mm_set_pd(v[1], v[0]) })
        }
        #[inline(always)]
        fn splat(v: f64) -> Sse2 {
            Sse2(unsafe { _mm_set1_pd(v) })
        }
        #[inline(always)]
        fn get(self) -> [f64; 4] {
            let lo = unsafe { _mm_cvtsd_f64(self.0) };
            let hi = unsafe { _mm_cvtsd_f64(_mm_unpackhi_pd(self.0, self.0)) };
            [lo, hi, 0.0, 0.0]
        }
        #[inline(always)]
        fn odd_mask(self) -> Sse2 {
            unsafe {
                let one = _mm_and_si128(_mm_castpd_si128(self.0), _mm_set1_epi64x(1));
                Sse2(_mm_castsi128_pd(_mm_sub_epi64(_mm_setzero_si128(), one)))
            }
        }
        #[inline(always)]
        fn bit_to_sign(self, add: i64) -> Sse2 {
            unsafe {
                let k = _mm_add_epi64(_mm_castpd_si128(self.0), _mm_set1_epi64x(add));
                let bit = _mm_and_si128(k, _mm_set1_epi64x(2));
                Sse2(_mm_castsi128_pd(_mm_slli_epi64::<62>(bit)))
            }
        }
        #[inline(always)]
        fn select(mask: Sse2, yes: Sse2, no: Sse2) -> Sse2 {
            Sse2(unsafe { _mm_or_pd(_mm_and_pd(mask.0, yes.0), _mm_andnot_pd(mask.0, no.0)) })
        }
        #[inline(always)]
        fn flip_sign(self, sign: Sse2) -> Sse2 {
            Sse2(unsafe { _mm_xor_pd(self.0, sign.0) })
        }
    }

    macro_rules! op {
        ($trait:ident, $method:ident, $intrinsic:ident) => {
            impl core::ops::$trait for Sse2 {
                type Output = Sse2;
                #[inline(always)]
                fn $method(self, other: Sse2) -> Sse2 {
                    Sse2(unsafe { $intrinsic(self.0, other.0) })
                }
            }
        };
    }
    op!(Add, add, _mm_add_pd);
    op!(Sub, sub, _mm_sub_pd);
    op!(Mul, mul, _mm_mul_pd);

    impl core::ops::Neg for Sse2 {
        type Output = Sse2;
        #[inline(always)]
        fn neg(self) -> Sse2 {
            Sse2(unsafe { _mm_xor_pd(self.0, _mm_set1_pd(-0.0)) })
        }
    }
}

/// Four f64 lanes in one AVX register: the lanes of a build that enables AVX2 (`-C
/// target-cpu=...` on any x86-64 from 2013 on), and of `sin_cos_f64_avx2` otherwise, into
/// which these functions inline. The same operations as [`sse2`], so the same results.
#[cfg(all(target_arch = "x86_64", any(target_feature = "avx2", feature = "std")))]
#[allow(unused_unsafe)] // the intrinsics are safe to call from Rust 1.87, unsafe before
mod avx2 {
    use core::arch::x86_64::*;

    #[derive(Clone, Copy)]
    pub struct Avx2(__m256d);

    // SAFETY (every block below): these run only where the processor has AVX2: in a build that
    // enables it, or inlined into `sin_cos_f64_avx2`, which is called only after detecting it.
    // None of these instructions touches memory.
    impl super::Pair for Avx2 {
        const WIDTH: usize = 4;
        #[inline(always)]
        fn new(v: [f64; 4]) -> Avx2 {
            Avx2(unsafe { _mm256_set_pd(v[3], v[2], v[1], v[0]) })
        }
        #[inline(always)]
        fn splat(v: f64) -> Avx2 {
            Avx2(unsafe { _mm256_set1_pd(v) })
        }
        #[inline(always)]
        fn get(self) -> [f64; 4] {
            unsafe {
                let (lo, hi) = (_mm256_castpd256_pd128(self.0), _mm256_extractf128_pd::<1>(self.0));
                [_mm_cvtsd_f64(lo), _mm_cvtsd_f64(_mm_unpackhi_pd(lo, lo)), _mm_cvtsd_f64(hi), _mm_cvtsd_f64(_mm_unpackhi_pd(hi, hi))]
            }
        }
        /// Each pair in one 16-byte register, stored whole: the caller of
        /// `sin_cos_f64_avx2` reads the pairs back from memory, and a read of one store (or of
        /// part of it) is forwarded, where a read of two is not.
        #[inline(always)]
        fn pairs(sin: Avx2, cos: Avx2) -> [[f64; 2]; 4] {
            unsafe {
                let (even, odd) = (_mm256_unpacklo_pd(sin.0, cos.0), _mm256_unpackhi_pd(sin.0, cos.0));
                let pair = |v: __m128d| -> [f64; 2] { core::mem::transmute(v) };
                [
                    pair(_mm256_castpd256_pd128(even)),
                    pair(_mm256_castpd256_pd128(odd)),
                    pair(_mm256_extractf128_pd::<1>(even)),
                    pair(_mm256_extractf128_pd::<1>(odd)),
                ]
            }
        }
        #[inline(always)]
        fn odd_mask(self) -> Avx2 {
            unsafe {
                let one = _mm256_and_si256(_mm256_castpd_si256(self.0), _mm256_set1_epi64x(1));
                Avx2(_mm256_castsi256_pd(_mm256_sub_epi64(_mm256_setzero_si256(), one)))
            }
        }
        #[inline(always)]
        fn bit_to_sign(self, add: i64) -> Avx2 {
            unsafe {
                let k = _mm256_add_epi64(_mm256_castpd_si256(self.0), _mm256_set1_epi64x(add));
                let bit = _mm256_and_si256(k, _mm256_set1_epi64x(2));
                Avx2(_mm256_castsi256_pd(_mm256_slli_epi64::<62>(bit)))
            }
        }
        #[inline(always)]
        fn select(mask: Avx2, yes: Avx2, no: Avx2) -> Avx2 {
            Avx2(unsafe { _mm256_or_pd(_mm256_and_pd(mask.0, yes.0), _mm256_andnot_pd(mask.0, no.0)) })
        }
        #[inline(always)]
        fn flip_sign(self, sign: Avx2) -> Avx2 {
            Avx2(unsafe { _mm256_xor_pd(self.0, sign.0) })
        }
    }

    macro_rules! op {
        ($trait:ident, $method:ident, $intrinsic:ident) => {
            impl core::ops::$trait for Avx2 {
                type Output = Avx2;
                #[inline(always)]
                fn $method(self, other: Avx2) -> Avx2 {
                    Avx2(unsafe { $intrinsic(self.0, other.0) })
                }
            }
        };
    }
    op!(Add, add, _mm256_add_pd);
    op!(Sub, sub, _mm256_sub_pd);
    op!(Mul, mul, _mm256_mul_pd);

    impl core::ops::Neg for Avx2 {
        type Output = Avx2;
        #[inline(always)]
        fn neg(self) -> Avx2 {
            Avx2(unsafe { _mm256_xor_pd(self.0, _mm256_set1_pd(-0.0)) })
        }
    }
}

/// The same two lanes as plain scalars elsewhere (aarch64's NEON gets them from the
/// vectoriser or not): the same arithmetic, so the same results, which the tests check
/// bit for bit against SSE2 on x86-64.
#[cfg(any(test, not(target_arch = "x86_64")))]
mod portable {
    #[derive(Clone, Copy)]
    pub struct Scalars([f64; 2]);

    impl super::Pair for Scalars {
        const WIDTH: usize = 2;
        #[inline(always)]
        fn new(v: [f64; 4]) -> Scalars {
            Scalars([v[0], v[1]])
        }
        #[inline(always)]
        fn splat(v: f64) -> Scalars {
            Scalars([v; 2])
        }
        #[inline(always)]
        fn get(self) -> [f64; 4] {
            [self.0[0], self.0[1], 0.0, 0.0]
        }
        #[inline(always)]
        fn odd_mask(self) -> Scalars {
            Scalars(self.0.map(|v| f64::from_bits((v.to_bits() & 1).wrapping_neg())))
        }
        #[inline(always)]
        fn bit_to_sign(self, add: i64) -> Scalars {
            Scalars(self.0.map(|v| f64::from_bits((v.to_bits().wrapping_add(add as u64) & 2) << 62)))
        }
        #[inline(always)]
        fn select(mask: Scalars, yes: Scalars, no: Scalars) -> Scalars {
            let pick = |m: f64, y: f64, n: f64| f64::from_bits((m.to_bits() & y.to_bits()) | (!m.to_bits() & n.to_bits()));
            Scalars([pick(mask.0[0], yes.0[0], no.0[0]), pick(mask.0[1], yes.0[1], no.0[1])])
        }
        #[inline(always)]
        fn flip_sign(self, sign: Scalars) -> Scalars {
            Scalars([0, 1].map(|j| f64::from_bits(self.0[j].to_bits() ^ sign.0[j].to_bits())))
        }
    }

    macro_rules! op {
        ($trait:ident, $method:ident, $op:tt) => {
            impl core::ops::$trait for Scalars {
                type Output = Scalars;
                #[inline(always)]
                fn $method(self, other: Scalars) -> Scalars {
                    Scalars([self.0[0] $op other.0[0], self.0[1] $op other.0[1]])
                }
            }
        };
    }
    op!(Add, add, +);
    op!(Sub, sub, -);
    op!(Mul, mul, *);

    impl core::ops::Neg for Scalars {
        type Output = Scalars;
        #[inline(always)]
        fn neg(self) -> Scalars {
            Scalars([-self.0[0], -self.0[1]])
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// |got - want| in units in the last place of `want`.
    fn ulps(got: f64, want: f64) -> f64 {
        let ulp = (f64::from_bits(want.abs().to_bits() + 1) - want.abs()).max(f64::MIN_POSITIVE);
        (got - want).abs() / ulp
    }

    /// Checks lanes of `xs`, 7 at a time (an odd count, so a tail lane is in every batch),
    /// against the platform's sin and cos; returns the worst error in ulp.
    fn worst_against_std(xs: impl Iterator<Item = f64>) -> (f64, usize) {
        let xs: std::vec::Vec<f64> = xs.collect();
        let mut worst = 0f64;
        for batch in xs.chunks(7) {
            let mut x = [0.0; 7];
            x[..batch.len()].copy_from_slice(batch);
            for (&x, (s, c)) in x.iter().zip(sin_cos_f64(x)) {
                let (es, ec) = (ulps(s, x.sin()), ulps(c, x.cos()));
                assert!(es <= 2.0 && ec <= 2.0, "x = {x:e}: ({s:e}, {c:e}) vs ({:e}, {:e}): {es:.2}, {ec:.2} ulp", x.sin(), x.cos());
                worst = worst.max(es).max(ec);
            }
        }
        (worst, xs.len())
    }

    fn uniform(count: usize, range: f64, mut state: u64) -> impl Iterator<Item = f64> {
        core::iter::repeat_with(move || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            ((state >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0) * range
        })
        .take(count)
    }

    /// 10^7 points over [-1000, 1000] rad and the floats around every multiple of pi/4 there,
    /// where reduction and quadrant meet: within 2 ulp of the platform's sin and cos.
    #[test]
    fn within_two_ulp_of_std_up_to_1000_rad() {
        let near_quadrants = (-1273..=1273).flat_map(|k: i32| {
            let m = f64::from(k) * core::f64::consts::FRAC_PI_4;
            (-4i64..=4).map(move |d| f64::from_bits((m.to_bits() as i64 + d) as u64)).filter(|x| x.is_finite())
        });
        let (worst, count) = worst_against_std(uniform(10_000_000, 1000.0, 0x9e37_79b9_7f4a_7c15).chain(near_quadrants));
        std::println!("sin_cos_f64 over {count} points up to 1000 rad: worst {worst:.2} ulp");
    }

    /// Up to the end of the reduced range, and the closest doubles to multiples of pi/2
    /// there (the reduction's worst cancellation), still within 2 ulp.
    #[test]
    fn accurate_to_the_end_of_the_reduced_range() {
        let near_multiples = (1..=20).flat_map(|e| {
            let m = (f64::from(1u32 << e) / core::f64::consts::FRAC_PI_2).round() * core::f64::consts::FRAC_PI_2;
            (-8i64..=8).map(move |d| f64::from_bits((m.to_bits() as i64 + d) as u64))
        });
        let (worst, _) = worst_against_std(uniform(1_000_000, REDUCED, 7).chain(near_multiples));
        assert!(worst <= 2.0);
    }

    /// The portable lanes (other architectures) compute what SSE2 (or AVX2) computes, bit
    /// for bit.
    #[cfg(target_arch = "x86_64")]
    #[test]
    fn portable_lanes_equal_the_native_ones() {
        let xs: std::vec::Vec<f64> = uniform(200_000, 100.0, 3).collect();
        for x in xs.chunks_exact(2) {
            let x = [x[0], x[1], 0.0, 0.0];
            let (s, c) = reduced(Native::new(x));
            let (ps, pc) = reduced(portable::Scalars::new(x));
            let bits = |v: [f64; 4]| [v[0], v[1]].map(f64::to_bits);
            assert_eq!((bits(s.get()), bits(c.get())), (bits(ps.get()), bits(pc.get())), "x = {x:?}");
        }
    }

    /// Where the processor has AVX2, the four-lane path of a build without it gives what the
    /// SSE2 lanes give, bit for bit, special values included.
    #[cfg(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx2")))]
    #[test]
    fn avx2_lanes_equal_the_sse2_ones() {
        if !std::is_x86_feature_detected!("avx2") {
            return;
        }
        let mut xs: std::vec::Vec<f64> = uniform(200_000, 100.0, 5).collect();
        xs.extend([0.0, -0.0, f64::NAN, f64::INFINITY, 1e300, REDUCED * 1.5, -1e-300]);
        let bits = |v: &[(f64, f64)]| v.iter().map(|(s, c)| (s.to_bits(), c.to_bits())).collect::<std::vec::Vec<_>>();
        for x in xs.chunks(11) {
            let mut a = [0.25; 11];
            a[..x.len()].copy_from_slice(x);
            // SAFETY: AVX2 detected above.
            let wide = unsafe { sin_cos_f64_avx2(&a) };
            assert_eq!(bits(&wide), bits(&lanes::<Native, 11>(a, false)), "x = {a:?}");
        }
    }

    #[test]
    fn special_values_and_large_arguments_are_libms() {
        let x = [0.0, -0.0, f64::NAN, f64::INFINITY, -f64::INFINITY, 1e300, -3e6, REDUCED * 1.0000001];
        let got = sin_cos_f64(x);
        assert_eq!(got[0], (0.0, 1.0));
        assert_eq!(got[1].1, 1.0);
        assert!(got[2].0.is_nan() && got[2].1.is_nan() && got[3].0.is_nan() && got[4].1.is_nan());
        for i in 5..8 {
            assert_eq!(got[i], libm::sincos(x[i]));
        }
        // Tiny angles keep their relative accuracy (sin x = x).
        assert_eq!(sin_cos_f64([1e-300])[0], (1e-300, 1.0));
    }
}
