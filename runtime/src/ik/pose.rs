//! The pose error the solver drives to zero, and the checks a target must pass.
//!
//! Everything here is in {B}'s coordinates unless a name says otherwise: a pose is {T} in {B},
//! positions in \[m\], rotation vectors in \[rad\].

use nalgebra::{IsometryMatrix3, Matrix3, Vector3, Vector6};

use crate::transform::stack;
use crate::Real;

/// The error that takes `current` to `target`, `[p_t - p; log(R_t R^T)]`: the position
/// difference \[m\] and the rotation vector \[rad\] of the rotation still to make, both in {B}.
///
/// This is the log map of the pose group taken as SO(3) x R^3, not SE(3)'s: the two agree in
/// the rotation and to first order at the solution, so the iteration converges alike near it.
/// SE(3)'s translation part is the screw's `V(phi)^-1 (p_t - p)`, which is neither the
/// distance the position tolerance is stated in \[m\] nor the quantity whose derivative is the
/// Jacobian's linear rows (the velocity of {T}'s origin): matching it needs the log's own
/// Jacobian on top. With the plain difference the linear rows are the exact derivative, so
/// Gauss-Newton is exact Newton for the position (as in Sugihara 2011, KDL and TRAC-IK).
pub(crate) fn pose_error<T: Real>(
    target: &IsometryMatrix3<T>,
    current: &IsometryMatrix3<T>,
) -> Vector6<T> {
    let dp = target.translation.vector - current.translation.vector;
    let rotation = mul_transpose(target.rotation.matrix(), current.rotation.matrix());
    stack(&dp, &log_rotation(&rotation))
}

// The solver's 3 x 3 products by their entries: nalgebra's `*` walks the columns by a
// run-time index whose bounds check survives at opt-level "z" on Thumb, and the firmware's
// panic-free link refuses it.

/// a b^T.
pub(crate) fn mul_transpose<T: Real>(a: &Matrix3<T>, b: &Matrix3<T>) -> Matrix3<T> {
    let row = |r: [T; 3], s: [T; 3]| r[0] * s[0] + r[1] * s[1] + r[2] * s[2];
    let (a1, a2, a3) = ([a.m11, a.m12, a.m13], [a.m21, a.m22, a.m23], [a.m31, a.m32, a.m33]);
    let (b1, b2, b3) = ([b.m11, b.m12, b.m13], [b.m21, b.m22, b.m23], [b.m31, b.m32, b.m33]);
    Matrix3::new(row(a1, b1), row(a1, b2), row(a1, b3), row(a2, b1), row(a2, b2), row(a2, b3), row(a3, b1), row(a3, b2), row(a3, b3))
}

/// a^T v.
pub(crate) fn transpose_mul<T: Real>(a: &Matrix3<T>, v: &Vector3<T>) -> Vector3<T> {
    Vector3::new(
        a.m11 * v.x + a.m21 * v.y + a.m31 * v.z,
        a.m12 * v.x + a.m22 * v.y + a.m32 * v.z,
        a.m13 * v.x + a.m23 * v.y + a.m33 * v.z,
    )
}

/// The rotation vector of `r` (its unit axis times its angle in \[0, pi\]), SO(3)'s log map.
///
/// Accurate at every angle: below a quarter turn from the skew part `(r - r^T) / 2`, which is
/// `sin(theta) axis`; beyond it, where the skew part fades towards a half turn, the axis comes
/// from the symmetric part `(r + r^T) / 2 - cos(theta) I = (1 - cos(theta)) axis axis^T`.
/// (nalgebra's `scaled_axis` returns zero for a half turn, which would read as no error.)
pub(crate) fn log_rotation<T: Real>(r: &Matrix3<T>) -> Vector3<T> {
    let half = T::lit(0.5);
    let skew = Vector3::new(r.m32 - r.m23, r.m13 - r.m31, r.m21 - r.m12) * half;
    let cos = ((r.m11 + r.m22 + r.m33 - T::one()) * half).clamp(-T::one(), T::one());
    let s2 = skew.norm_squared();
    if cos >= T::zero() && s2 < T::lit(0.05 * 0.05) {
        // angle / sin = asin(s) / s by its series in s^2, to 3e-15 relative below 0.05: the
        // last iterations of every solve are here, and spare the arctangent and the square
        // root, whose latency is on the solver's critical path (error, step, next pose).
        let tail = T::lit(5.0 / 112.0) + s2 * T::lit(35.0 / 1152.0);
        let ratio = T::one() + s2 * (T::lit(1.0 / 6.0) + s2 * (T::lit(3.0 / 40.0) + s2 * tail));
        return skew * ratio;
    }
    let sin = s2.sqrt();
    let angle = sin.atan2(cos);
    if cos >= T::zero() {
        return skew * (angle / sin);
    }
    let sym = (r + r.transpose()) * half - Matrix3::identity() * cos;
    // The largest diagonal entry, (1 - cos) axis_k^2 >= (1 - cos) / 3, picks a column far from
    // zero; the skew part fixes the sign (it is the axis times sin >= 0).
    // (Built from the entries, not `sym.column(k)`, whose run-time index keeps a bounds
    // assertion that the firmware's panic-free link check refuses.)
    let column = if sym.m11 >= sym.m22 && sym.m11 >= sym.m33 {
        Vector3::new(sym.m11, sym.m21, sym.m31)
    } else if sym.m22 >= sym.m33 {
        Vector3::new(sym.m12, sym.m22, sym.m32)
    } else {
        Vector3::new(sym.m13, sym.m23, sym.m33)
    };
    let norm = column.norm();
    #[allow(clippy::neg_cmp_op_on_partial_ord)] // NaN has no axis either
    if !(norm > T::zero()) {
        return Vector3::zeros();
    }
    let axis = if column.dot(&skew) < T::zero() {
        -column / norm
    } else {
        column / norm
    };
    axis * angle
}

/// Whether every entry of `pose` is finite and its rotation is orthonormal with determinant
/// +1, to within `tol` in each entry of `R^T R - I`.
pub(crate) fn is_valid_pose<T: Real>(pose: &IsometryMatrix3<T>, tol: T) -> bool {
    let r = pose.rotation.matrix();
    let finite = r
        .iter()
        .chain(pose.translation.vector.iter())
        .all(|x| x.is_finite());
    let rt = r.transpose();
    let gram = mul_transpose(&rt, &rt) - Matrix3::identity();
    let orthonormal = gram.iter().all(|x| x.abs() <= tol);
    finite && orthonormal && r.determinant() > T::zero()
}

/// How far from orthonormal a target's rotation may be, per entry of `R^T R - I`: loose enough
/// for a rotation printed to seven digits or composed of many products, tight enough that a
/// scaled or sheared matrix is refused.
pub(crate) fn orthonormal_tolerance<T: Real>() -> T {
    T::lit(1e-6).max(T::default_epsilon() * T::lit(100.0))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::fixtures::Rng;
    use core::f64::consts::PI;
    use nalgebra::{Rotation3, Translation3, Unit};

    /// The rotation about `axis` by `angle`, built by Rodrigues' formula and not by the log's
    /// inverse in nalgebra, so the log is checked against an independent construction.
    fn rodrigues(axis: &Vector3<f64>, angle: f64) -> Matrix3<f64> {
        let a = axis.normalize();
        let k = crate::transform::skew(&a);
        Matrix3::identity() + k * angle.sin() + k * k * (1.0 - angle.cos())
    }

    #[test]
    fn log_of_a_rotation_recovers_its_axis_and_angle_at_every_angle() {
        let mut rng = Rng::new(41);
        for i in 0..400 {
            let axis = rng.vector3(1.0).normalize();
            // Every angle, and a crowd near the half turn where the skew part vanishes.
            let angle = if i % 2 == 0 {
                rng.uniform(0.0, PI)
            } else {
                PI - rng.uniform(0.0, 1e-3)
            };
            let w = log_rotation(&rodrigues(&axis, angle));
            assert!((w - axis * angle).norm() < 1e-9, "angle {angle}: {w:?}");
        }
    }

    #[test]
    fn log_of_a_half_turn_is_not_zero() {
        for axis in [
            Vector3::x(),
            Vector3::y(),
            Vector3::z(),
            Vector3::new(1.0, -2.0, 0.5),
        ] {
            let w = log_rotation(&rodrigues(&axis, PI));
            assert!((w.norm() - PI).abs() < 1e-12);
            // A half turn's axis has either sign.
            assert!(w.normalize().cross(&axis.normalize()).norm() < 1e-12);
        }
    }

    #[test]
    fn log_is_accurate_on_both_sides_of_its_small_angle_series() {
        let axis = Vector3::new(0.3, 0.4, -0.2).normalize();
        for angle in [1e-6, 1e-3, 0.01, 0.0499, 0.05, 0.0501, 0.1] {
            let w = log_rotation(&rodrigues(&axis, angle));
            let error = (w - axis * angle).norm() / angle;
            assert!(error < 1e-14, "angle {angle}: {error:e} relative");
        }
    }

    #[test]
    fn log_of_identity_and_tiny_rotations_is_the_scaled_axis() {
        assert_eq!(log_rotation(&Matrix3::<f64>::identity()), Vector3::zeros());
        let w = log_rotation(&rodrigues(&Vector3::new(0.3, 0.4, -0.2), 1e-9));
        assert!((w - Vector3::new(0.3, 0.4, -0.2).normalize() * 1e-9).norm() < 1e-20);
    }

    #[test]
    fn log_works_in_f32() {
        let r =
            Rotation3::from_axis_angle(&Unit::new_normalize(Vector3::new(1.0f32, 2.0, 3.0)), 3.0);
        let w = log_rotation(r.matrix());
        assert!((w - Vector3::new(1.0f32, 2.0, 3.0).normalize() * 3.0).norm() < 1e-5);
    }

    #[test]
    fn pose_error_is_position_difference_and_rotation_still_to_make() {
        let mut rng = Rng::new(42);
        for _ in 0..50 {
            let (current, target) = (rng.pose(), rng.pose());
            let e = pose_error(&target, &current);
            let dp = target.translation.vector - current.translation.vector;
            assert!((e.fixed_rows::<3>(0) - dp).norm() < 1e-15);
            // Rotating the current frame by the error's rotation vector, in {B}, gives the target.
            let w: Vector3<f64> = e.fixed_rows::<3>(3).into_owned();
            let turned = rodrigues(&w, w.norm()) * current.rotation.matrix();
            assert!((turned - target.rotation.matrix()).norm() < 1e-12);
        }
    }

    #[test]
    fn poses_that_are_not_rigid_are_refused() {
        let tol = orthonormal_tolerance::<f64>();
        let good = IsometryMatrix3::from_parts(
            Translation3::new(0.1, 0.2, 0.3),
            Rotation3::from_scaled_axis(Vector3::new(0.3, -1.0, 2.0)),
        );
        assert!(is_valid_pose(&good, tol));
        let scaled = Rotation3::from_matrix_unchecked(good.rotation.matrix() * 1.001);
        assert!(!is_valid_pose(
            &IsometryMatrix3::from_parts(good.translation, scaled),
            tol
        ));
        let mirror = Rotation3::from_matrix_unchecked(-good.rotation.matrix());
        assert!(!is_valid_pose(
            &IsometryMatrix3::from_parts(good.translation, mirror),
            tol
        ));
        let far =
            IsometryMatrix3::from_parts(Translation3::new(f64::INFINITY, 0.0, 0.0), good.rotation);
        assert!(!is_valid_pose(&far, tol));
        let mut nan = *good.rotation.matrix();
        nan.m12 = f64::NAN;
        let nan =
            IsometryMatrix3::from_parts(good.translation, Rotation3::from_matrix_unchecked(nan));
        assert!(!is_valid_pose(&nan, tol));
    }
}
