//! Items the generated code names as `::jacobian::__private::...`. Not a public API: they
//! may change with the macro in any release.

pub use crate::chain::{Convention, DhChain, DhLink, Joint};
pub use crate::ik::{solve as solve_ik, solve_outputs as solve_outputs_ik, solve_path as solve_path_ik, Frame as IkFrameOf, IkError, IkOptions, IkRobot, IkSolution, Outputs as IkOutputs, PathFrame as IkPathOf, TaskFrame as IkFrame};
pub use crate::symbolic::{Cost, Singularity, Symbolic, SymbolicFrame, SymbolicOutputs, SymbolicSingularity, SymbolicTask, SymbolicTree};
pub use crate::{Kinematics, Real, RobotInfo};
pub use nalgebra::{ArrayStorage, IsometryMatrix3, Matrix3, Rotation3, SMatrix, SVector, Translation3};

/// An `f64` literal from the table, as T.
#[inline(always)]
pub fn lit<T: Real>(x: f64) -> T {
    T::lit(x)
}

/// (sin x, cos x) through nalgebra: std or libm.
#[inline(always)]
pub fn sin_cos<T: Real>(x: T) -> (T, T) {
    // Without std (firmware), libm's f32 sine and cosine compute in f64, which an FPU without
    // double precision runs in software: f32 gets `trig::sin_cos_f32` there. With std the
    // platform's is as accurate and faster on the host (6 ns against 8 ns a pair, measured on
    // this machine), so it stays. The type test folds away at monomorphisation.
    #[cfg(not(feature = "std"))]
    if let Some(&v) = (&x as &dyn core::any::Any).downcast_ref::<f32>() {
        let (s, c) = crate::trig::sin_cos_f32(v);
        let mut out = (x, x);
        if let Some(o) = (&mut out as &mut dyn core::any::Any).downcast_mut::<(f32, f32)>() {
            *o = (s, c);
        }
        return out;
    }
    x.sin_cos()
}

/// (sin, cos) of every angle a method uses, in one call: on x86-64, f64 angles go through
/// [`crate::trig::sin_cos_f64`] in SIMD lanes when there are at least [`F64_LANES_FROM`]
/// of them, and f32 angles through [`crate::trig::sin_cos_f32s`], four at a time (faster
/// there than the platform's f32 calls, and the same results as the firmware's
/// `sin_cos_f32`); everything else through [`sin_cos`] per angle. The type tests fold away
/// at monomorphisation.
#[inline(always)]
pub fn sin_cos_all<T: Real, const M: usize>(x: [T; M]) -> [(T, T); M] {
    #[cfg(target_arch = "x86_64")]
    {
        use core::any::Any;
        if let Some(out) = many_f64(&x) {
            return out;
        }
        let mut out = x.map(|x| (x, x));
        let f64_lanes = M >= F64_LANES_FROM;
        if let (true, Some(&v), Some(o)) = (f64_lanes, (&x as &dyn Any).downcast_ref::<[f64; M]>(), (&mut out as &mut dyn Any).downcast_mut::<[(f64, f64); M]>()) {
            *o = crate::trig::sin_cos_f64(v);
            return out;
        }
        if let (Some(&v), Some(o)) = ((&x as &dyn Any).downcast_ref::<[f32; M]>(), (&mut out as &mut dyn Any).downcast_mut::<[(f32, f32); M]>()) {
            *o = crate::trig::sin_cos_f32s(v);
            return out;
        }
    }
    x.map(sin_cos)
}

/// [`sin_cos_all`] of [`crate::trig::AVX2_FROM`] or more f64 angles, the lanes' result handed
/// back as T's by moving it out of an `Option` seen as T's type (the type tests fold away).
/// There `sin_cos_all`'s output array, made first and then overwritten, stayed a call of its
/// own and a copy (a tree's 29 angles); fewer angles keep that path, where it folds away.
#[cfg(target_arch = "x86_64")]
#[inline(always)]
fn many_f64<T: Real, const M: usize>(x: &[T; M]) -> Option<[(T, T); M]> {
    #[cfg(all(feature = "std", not(target_feature = "avx2")))]
    {
        use core::any::Any;
        let v = (x as &dyn Any).downcast_ref::<[f64; M]>().filter(|_| M >= crate::trig::AVX2_FROM)?;
        let mut lanes = Some(crate::trig::sin_cos_f64(*v));
        return (&mut lanes as &mut dyn Any).downcast_mut::<Option<[(T, T); M]>>().and_then(Option::take);
    }
    #[allow(unreachable_code)]
    {
        let _ = x;
        None
    }
}

/// (sin, cos) of `terms[0] + terms[1] + ...` from (sin, cos) of that sum as rounded left to
/// right: in f32, corrected to first order by the sum's rounding errors (TwoSum at each
/// step), which in f32 are as large as the sine's own error (half an ulp of 2 pi is 2.4e-7);
/// their square is far below f32's precision. Other types: unchanged (the type test folds
/// away, and with it the terms).
#[inline(always)]
pub fn sum_corrected<T: Real, const K: usize>(sin_cos: (T, T), terms: [T; K]) -> (T, T) {
    let (Some(&t), Some(&(s, c))) =
        ((&terms as &dyn core::any::Any).downcast_ref::<[f32; K]>(), (&sin_cos as &dyn core::any::Any).downcast_ref::<(f32, f32)>())
    else {
        return sin_cos;
    };
    let Some((&first, rest)) = t.split_first() else { return sin_cos };
    let (mut sum, mut error) = (first, 0.0f32);
    for &b in rest {
        let next = sum + b;
        error += crate::trig::single::two_sum_error(sum, b, next);
        sum = next;
    }
    let mut out = sin_cos;
    if let Some(o) = (&mut out as &mut dyn core::any::Any).downcast_mut::<(f32, f32)>() {
        *o = (s + error * c, c - error * s);
    }
    out
}

/// The fewest f64 angles for which the SIMD lanes beat the platform's calls, measured on
/// x86-64 against glibc (a loop over the same angles, the generated PUMA's `jacobian`):
/// with SSE2 alone, 3 angles take 30 ns in lanes against 26 ns in calls, 4 take 31 against
/// 34, 6 take 46 against 53; with AVX2 (4 lanes), 3 take 17 against 26.
#[cfg(all(target_arch = "x86_64", not(target_feature = "avx2")))]
pub const F64_LANES_FROM: usize = 4;
#[cfg(all(target_arch = "x86_64", target_feature = "avx2"))]
pub const F64_LANES_FROM: usize = 3;

#[inline(always)]
pub fn abs<T: Real>(x: T) -> T {
    x.abs()
}

#[inline(always)]
pub fn sqrt<T: Real>(x: T) -> T {
    x.sqrt()
}

/// The functions of kinematics given as expressions (`tan(u)`, `exp(u)`, and `sin(l*th)` of
/// an argument that is not a joint's angle), through nalgebra: std or libm.
#[inline(always)]
pub fn tan<T: Real>(x: T) -> T {
    x.tan()
}

#[inline(always)]
pub fn atan2<T: Real>(y: T, x: T) -> T {
    y.atan2(x)
}

#[inline(always)]
pub fn sin<T: Real>(x: T) -> T {
    x.sin()
}

#[inline(always)]
pub fn cos<T: Real>(x: T) -> T {
    x.cos()
}

#[inline(always)]
pub fn exp<T: Real>(x: T) -> T {
    x.exp()
}

#[inline(always)]
pub fn ln<T: Real>(x: T) -> T {
    x.ln()
}

#[inline(always)]
pub fn atan<T: Real>(x: T) -> T {
    x.atan()
}

#[inline(always)]
pub fn asin<T: Real>(x: T) -> T {
    x.asin()
}

#[inline(always)]
pub fn acos<T: Real>(x: T) -> T {
    x.acos()
}

/// `recip` is never emitted as a call (it is a division); named for the table's sake.
#[inline(always)]
pub fn recip<T: Real>(x: T) -> T {
    T::one() / x
}

/// The relative tolerance below which a determinant counts as singular: sqrt(epsilon)
/// (1.5e-8 for f64, 3.5e-4 for f32).
#[inline(always)]
pub fn default_tolerance<T: Real>() -> T {
    T::default_epsilon().sqrt()
}

/// Whether `|value| <= tol * scale`, also true for NaN (never divide by it).
#[inline(always)]
#[allow(clippy::neg_cmp_op_on_partial_ord)] // `!(a > b)` is deliberate: NaN counts as negligible
pub fn is_negligible<T: Real>(value: T, scale: T, tol: T) -> bool {
    !(value.abs() > tol * scale)
}

/// `Some(m)` when every entry is finite: a NaN in `q` or in the task velocity, or a
/// denominator that underflowed past the singularity guard, gives `None`, never `Some` of
/// inf or NaN.
#[inline(always)]
pub fn finite<T: Real, const R: usize, const C: usize>(m: SMatrix<T, R, C>) -> Option<SMatrix<T, R, C>> {
    m.iter().all(|x| x.is_finite()).then_some(m)
}

/// Solves J X = B for K right-hand sides by Gaussian elimination with partial pivoting, for
/// tasks too large for a closed-form inverse. Fixed size and allocation-free; `None` if a
/// pivot vanishes or the result is not finite.
///
/// Written by hand because nalgebra's LU needs `DimMin` bounds that a `const N` cannot
/// satisfy generically, and with unchecked indexing because every index is a loop counter
/// below N or K: at `opt-level = "s"` or `"z"` LLVM keeps the bounds checks of checked
/// indexing (it inlines less), and each check is a panicking path the firmware's link-time
/// check would refuse. Pivoting swaps rows as it scans them, so no index is ever computed.
#[inline]
pub fn lu_solve_many<T: Real, const N: usize, const K: usize>(j: SMatrix<T, N, N>, b: SMatrix<T, N, K>) -> Option<SMatrix<T, N, K>> {
    lu_solve_many_guarded(j, b, None)
}

/// [`lu_solve_many`], also `None` where `|det J| <= tol * scale` with scale the product of
/// J's column norms (the guard of [`det_and_scale`] and [`is_negligible`]), det J being the
/// product of this elimination's pivots: one elimination for the guard and the solve.
#[inline]
pub fn lu_solve_many_guarded<T: Real, const N: usize, const K: usize>(j: SMatrix<T, N, N>, b: SMatrix<T, N, K>, tol: Option<T>) -> Option<SMatrix<T, N, K>> {
    let hadamard = tol.map(|_| column_norms_product(&j));
    let mut a = j;
    let mut x = b;
    let mut det = T::one();
    let scale = a.amax();
    // SAFETY (every `unchecked` below): r, k and m range over 0..N, c over 0..N or 0..K,
    // which are the matrices' row and column counts.
    let at = |m: &SMatrix<T, N, N>, r: usize, c: usize| unsafe { *m.get_unchecked((r, c)) };
    let xt = |m: &SMatrix<T, N, K>, r: usize, c: usize| unsafe { *m.get_unchecked((r, c)) };
    for k in 0..N {
        for r in k + 1..N {
            if at(&a, r, k).abs() > at(&a, k, k).abs() {
                for c in 0..N {
                    unsafe { a.swap_unchecked((k, c), (r, c)) };
                }
                for c in 0..K {
                    unsafe { x.swap_unchecked((k, c), (r, c)) };
                }
                det = -det;
            }
        }
        let pivot = at(&a, k, k);
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN is a vanishing pivot too
        if !(pivot.abs() > T::default_epsilon() * scale) {
            return None;
        }
        det *= pivot;
        for r in k + 1..N {
            let f = at(&a, r, k) / pivot;
            for c in k..N {
                let v = at(&a, r, c) - f * at(&a, k, c);
                unsafe { *a.get_unchecked_mut((r, c)) = v };
            }
            for c in 0..K {
                let v = xt(&x, r, c) - f * xt(&x, k, c);
                unsafe { *x.get_unchecked_mut((r, c)) = v };
            }
        }
    }
    if let (Some(tol), Some(hadamard)) = (tol, hadamard) {
        if is_negligible(det, hadamard, tol) {
            return None;
        }
    }
    for k in (0..N).rev() {
        for c in 0..K {
            let mut sum = xt(&x, k, c);
            for m in k + 1..N {
                sum -= at(&a, k, m) * xt(&x, m, c);
            }
            unsafe { *x.get_unchecked_mut((k, c)) = sum / at(&a, k, k) };
        }
    }
    x.iter().all(|e| e.is_finite()).then_some(x)
}

/// J x = v (see [`lu_solve_many`]).
#[inline]
pub fn lu_solve<T: Real, const N: usize>(j: SMatrix<T, N, N>, v: &SVector<T, N>) -> Option<SVector<T, N>> {
    lu_solve_many(j, *v)
}

/// The product of the columns' Euclidean norms, Hadamard's bound on |det J|. By index, not
/// by `column_iter`, whose iterator keeps a panicking path at `opt-level = "z"`.
#[inline]
fn column_norms_product<T: Real, const N: usize>(j: &SMatrix<T, N, N>) -> T {
    let mut product = T::one();
    for c in 0..N {
        let mut sum = T::zero();
        for r in 0..N {
            // SAFETY: r and c range over 0..N, the matrix's size.
            let x = unsafe { *j.get_unchecked((r, c)) };
            sum += x * x;
        }
        product *= sum.sqrt();
    }
    product
}

/// J x = v, `None` where J is singular to within `tol` (see [`lu_solve_many_guarded`]).
#[inline]
pub fn lu_solve_guarded<T: Real, const N: usize>(j: SMatrix<T, N, N>, v: &SVector<T, N>, tol: T) -> Option<SVector<T, N>> {
    lu_solve_many_guarded(j, *v, Some(tol))
}

/// J^-1, `None` where J is singular to within `tol` (see [`lu_solve_many_guarded`]).
#[inline]
pub fn lu_inverse_guarded<T: Real, const N: usize>(j: SMatrix<T, N, N>, tol: T) -> Option<SMatrix<T, N, N>> {
    lu_solve_many_guarded(j, SMatrix::<T, N, N>::identity(), Some(tol))
}

/// J^-1: one elimination with the identity as right-hand side.
#[inline]
pub fn lu_inverse<T: Real, const N: usize>(j: SMatrix<T, N, N>) -> Option<SMatrix<T, N, N>> {
    lu_solve_many(j, SMatrix::<T, N, N>::identity())
}

/// det(J) by Gaussian elimination with partial pivoting, and Hadamard's bound on it, the
/// product of J's column norms (|det J| <= that product, with equality for orthogonal
/// columns): the scale a numeric determinant's singularity tolerance is relative to, for
/// tasks whose determinant has no closed form. Fixed size, allocation-free; a NaN in J gives
/// a NaN determinant (which `is_negligible` counts as singular).
#[inline]
pub fn det_and_scale<T: Real, const N: usize>(j: &SMatrix<T, N, N>) -> (T, T) {
    let scale = column_norms_product(j);
    if !j.iter().all(|x| x.is_finite()) {
        #[allow(clippy::eq_op)] // 0/0 is the NaN of any T
        let nan = T::zero() / T::zero();
        return (nan, scale);
    }
    let mut a = *j;
    let mut det = T::one();
    // SAFETY (every `unchecked` below): r, k and c range over 0..N, the matrix's size.
    // Unchecked and swapping as it scans for the reasons given at `lu_solve_many`.
    let at = |m: &SMatrix<T, N, N>, r: usize, c: usize| unsafe { *m.get_unchecked((r, c)) };
    for k in 0..N {
        for r in k + 1..N {
            if at(&a, r, k).abs() > at(&a, k, k).abs() {
                for c in 0..N {
                    unsafe { a.swap_unchecked((k, c), (r, c)) };
                }
                det = -det;
            }
        }
        let pivot = at(&a, k, k);
        #[allow(clippy::neg_cmp_op_on_partial_ord)] // a NaN pivot makes a NaN determinant
        if !(pivot.abs() > T::zero()) {
            let zero_or_nan = if pivot.is_finite() { T::zero() } else { pivot };
            return (zero_or_nan, scale);
        }
        det *= pivot;
        for r in k + 1..N {
            let f = at(&a, r, k) / pivot;
            for c in k..N {
                let v = at(&a, r, c) - f * at(&a, k, c);
                unsafe { *a.get_unchecked_mut((r, c)) = v };
            }
        }
    }
    (det, scale)
}

pub use crate::redundancy::manipulability_gradient;

/// The kinematic Hessian from the base Jacobian's columns J_k = [v_k; w_k] (w_k zero for a
/// prismatic joint): dJ_k/dq_a = [w_a x v_k; w_a x w_k] for a <= k (zero angular part for
/// a = k) and [w_k x v_a; 0] for a > k. What the generated `hessian` computes at run time
/// for chains whose closed form would be too large a function (one column per variable).
pub fn hessian_from_jacobian<T: Real, const N: usize>(j: &SMatrix<T, 6, N>) -> [SMatrix<T, 6, N>; N] {
    let v = |k: usize| nalgebra::Vector3::new(j[(0, k)], j[(1, k)], j[(2, k)]);
    let w = |k: usize| nalgebra::Vector3::new(j[(3, k)], j[(4, k)], j[(5, k)]);
    core::array::from_fn(|a| {
        let mut h = SMatrix::<T, 6, N>::zeros();
        for k in 0..N {
            let (lin, ang) = if a <= k {
                let ang = if a < k { w(a).cross(&w(k)) } else { nalgebra::Vector3::zeros() };
                (w(a).cross(&v(k)), ang)
            } else {
                (w(k).cross(&v(a)), nalgebra::Vector3::zeros())
            };
            h.fixed_view_mut::<3, 1>(0, k).copy_from(&lin);
            h.fixed_view_mut::<3, 1>(3, k).copy_from(&ang);
        }
        h
    })
}

/// The rows `rows` of each of a Hessian's N matrices (a task's rows), without a panicking
/// index (rows are below 6 by construction; a missing one reads as 0).
pub fn rows_of<T: Real, const M: usize, const N: usize>(h: &[SMatrix<T, 6, N>; N], rows: [usize; M]) -> [SMatrix<T, M, N>; N] {
    core::array::from_fn(|a| SMatrix::from_fn(|r, c| h.get(a).zip(rows.get(r)).and_then(|(m, &row)| m.get((row, c)).copied()).unwrap_or_else(T::zero)))
}

/// The Hessian of the tool-frame Jacobian from the base frame's: with B = blockdiag(R, R), R
/// the tool's rotation in {B}, and w_a the base Jacobian's angular column a,
/// dJ_tool/dq_a = B^T (h\[a\] - \[w_a x J_v; w_a x J_w\]) (d R^T/dq_a = -R^T \[w_a\]x).
pub fn hessian_in_tool<T: Real, const N: usize>(h: &[SMatrix<T, 6, N>; N], j: &SMatrix<T, 6, N>, rotation: &Rotation3<T>) -> [SMatrix<T, 6, N>; N] {
    core::array::from_fn(|a| {
        let mut out = SMatrix::<T, 6, N>::zeros();
        let (Some(ha), Some(wa)) = (h.get(a), (a < N).then(|| j.fixed_view::<3, 1>(3, a.min(N.saturating_sub(1))).into_owned())) else { return out };
        for k in 0..N {
            let lin: nalgebra::Vector3<T> = j.fixed_view::<3, 1>(0, k).into_owned();
            let ang: nalgebra::Vector3<T> = j.fixed_view::<3, 1>(3, k).into_owned();
            let dl = ha.fixed_view::<3, 1>(0, k).into_owned() - wa.cross(&lin);
            let da = ha.fixed_view::<3, 1>(3, k).into_owned() - wa.cross(&ang);
            out.fixed_view_mut::<3, 1>(0, k).copy_from(&rotation.inverse_transform_vector(&dl));
            out.fixed_view_mut::<3, 1>(3, k).copy_from(&rotation.inverse_transform_vector(&da));
        }
        out
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Matrix3;

    #[test]
    fn lu_determinant_equals_the_cofactor_expansion() {
        let j = Matrix3::<f64>::new(0.3, -1.2, 2.0, 4.0, 0.5, -0.7, 1.1, 2.2, 0.9);
        let (det, scale) = det_and_scale(&j);
        assert!((det - j.determinant()).abs() < 1e-12);
        assert!(det.abs() <= scale);
        // Rows swapped: the sign flips.
        let (d2, _) = det_and_scale(&Matrix3::<f64>::new(4.0, 0.5, -0.7, 0.3, -1.2, 2.0, 1.1, 2.2, 0.9));
        assert!((d2 + det).abs() < 1e-12);
    }

    #[test]
    fn a_singular_or_nan_matrix_has_a_negligible_determinant() {
        let (d, s) = det_and_scale(&Matrix3::<f64>::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0));
        assert!(is_negligible(d, s, 1e-12));
        let (d, s) = det_and_scale(&Matrix3::<f64>::new(f64::NAN, 0.0, 0.0, 0.0, 1.0, 0.0, 0.0, 0.0, 1.0));
        assert!(d.is_nan() && is_negligible(d, s, 1e-12));
    }

    /// The guarded solve refuses exactly where the separate guard (`det_and_scale` then
    /// `is_negligible`) would, and otherwise solves J x = v (checked against J x itself).
    #[test]
    fn the_guarded_solve_agrees_with_the_separate_guard() {
        let mut seed = 7u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64 * 2.0 - 1.0
        };
        let tol = 1e-6;
        let (mut solved, mut refused) = (0, 0);
        for case in 0..2000 {
            let mut j = nalgebra::Matrix4::<f64>::from_fn(|_, _| next());
            if case % 3 == 0 {
                // Nearly rank-deficient: the last column close to a combination of the others.
                let eps = 10f64.powi(-(case % 12));
                let combination = j.column(0) * 0.7 - j.column(1) * 0.2;
                j.set_column(3, &(combination + nalgebra::Vector4::from_fn(|_, _| eps * next())));
            }
            let v = nalgebra::Vector4::<f64>::from_fn(|_, _| next());
            let (det, scale) = det_and_scale(&j);
            match lu_solve_guarded(j, &v, tol) {
                Some(x) => {
                    assert!(!is_negligible(det, scale, tol), "solved where the guard refuses: det {det:e}, scale {scale:e}");
                    assert!((j * x - v).amax() <= 1e-9 * x.amax().max(1.0));
                    solved += 1;
                }
                None => {
                    // Refused by the guard (allowing for the rounding of det near the line).
                    assert!(is_negligible(det, scale, tol * (1.0 + 1e-9)), "refused where the guard passes: det {det:e}, scale {scale:e}");
                    refused += 1;
                }
            }
        }
        assert!(solved > 1000 && refused > 100, "{solved} solved, {refused} refused");
        let inverse = lu_inverse_guarded(Matrix3::<f64>::new(0.3, -1.2, 2.0, 4.0, 0.5, -0.7, 1.1, 2.2, 0.9), tol).expect("regular");
        assert!((inverse * Matrix3::new(0.3, -1.2, 2.0, 4.0, 0.5, -0.7, 1.1, 2.2, 0.9) - Matrix3::identity()).amax() < 1e-12);
        assert!(lu_inverse_guarded(Matrix3::<f64>::new(1.0, 2.0, 3.0, 2.0, 4.0, 6.0, 0.0, 1.0, 1.0), tol).is_none());
    }
}
