//! Sines and cosines for the generated code, where trig is most of a Jacobian's cost once its
//! arithmetic is small.
//!
//! - [`sin_cos_f32`]: an `f32` sine and cosine that never touches `f64`, for targets whose FPU
//!   has no double precision (the Cortex-M4F), where libm's `sincosf` computes in `f64` in
//!   software: about 2,200 instructions per call against about a hundred here.
//! - [`sin_cos_f32s`]: [`sin_cos_f32`] of several angles at once, four SSE lanes at a time
//!   on x86-64, bit for bit the same results.
//! - [`sin_cos_f64`]: the `f64` sines and cosines of all of a method's angles at once,
//!   branch-free so that they run in SIMD lanes, instead of one platform call per joint.
//!
//! Compared before writing the `f32` one: libm's `sincosf` (accurate, but its f64 arithmetic
//! is what costs the M4F), `micromath`'s `sin`/`cos` (f32 only, but documented to a maximum
//! error of 0.002, far from the 1.2e-7 the firmware's Jacobian needs). For the `f64` one, see
//! [`lanes`](self::sin_cos_f64).

mod lanes;
mod quads;
pub(crate) mod single;

pub use lanes::{sin_cos_f64, REDUCED as REDUCED_F64};
#[cfg(all(target_arch = "x86_64", feature = "std", not(target_feature = "avx2")))]
pub use lanes::AVX2_FROM;
pub use quads::sin_cos_f32s;
pub use single::{sin_cos_f32, REDUCED};
