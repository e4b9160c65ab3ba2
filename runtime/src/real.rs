//! The scalar type the generated code and the numeric chain work in.

use nalgebra::RealField;

/// A real scalar: `f64` (the default everywhere) or `f32` (firmware).
///
/// Blanket-implemented for every `nalgebra::RealField + Copy`; sin/cos and sqrt go through
/// nalgebra's `ComplexField`, which routes them to std or, without std, to `libm`.
pub trait Real: RealField + Copy {
    /// Converts an `f64` literal (as written in a DH table) to `Self`.
    #[inline(always)]
    fn lit(x: f64) -> Self {
        Self::from_subset(&x)
    }
}

impl<T: RealField + Copy> Real for T {}
