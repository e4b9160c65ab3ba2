//! The interface every kinematic model offers, and a finite-difference Jacobian to check one.

use nalgebra::{IsometryMatrix3, SMatrix, Vector3};

use crate::chain::DhChain;
use crate::transform::{change_jacobian_frame, stack};
use crate::symbolic::Symbolic;
use crate::Real;

/// What every kinematic model offers: the generated `robot!` structs and [`DhChain`] both
/// implement it, so code and tests can be generic.
///
/// Frames as in [`DhChain`]: {B} the fixed base frame, {T} the tool frame. Joint positions `q` in
/// \[rad\] (revolute) or \[m\] (prismatic); Jacobian rows are `[vx, vy, vz, wx, wy, wz]`, the velocity
/// of {T}'s origin \[m/s\] and the angular velocity of {T} \[rad/s\] per unit joint rate.
pub trait Kinematics<T: Real, const N: usize> {
    /// Pose of the tool frame {T} in {B}.
    fn forward(&self, q: &[T; N]) -> IsometryMatrix3<T>;

    /// Geometric Jacobian with both velocities expressed in {B}.
    fn jacobian(&self, q: &[T; N]) -> SMatrix<T, 6, N>;

    /// Geometric Jacobian with both velocities expressed in {T} (Craig's `^N J`).
    ///
    /// The provided body rotates [`Kinematics::jacobian`] into {T}; models with a cheaper closed
    /// form override it.
    fn jacobian_tool(&self, q: &[T; N]) -> SMatrix<T, 6, N> {
        let rot_t_b = self.forward(q).rotation.inverse();
        change_jacobian_frame(&rot_t_b, &self.jacobian(q))
    }
}

/// What a generated robot states about itself, for every scalar type.
///
/// `robot!` gives `Name<f64>` (the default, so plain `Name`) these as inherent constants,
/// `Name::DOF`, which need no annotation; this trait gives them to `Name<T>` for every `T`
/// (`Name::<f32>::DOF` with the trait in scope) and to generic code
/// (`fn joints<R: RobotInfo>() -> usize { R::DOF }`).
pub trait RobotInfo {
    /// The number of joints.
    const DOF: usize;
    /// Each joint's (lower, upper) position limit \[rad, or the length unit for prismatic
    /// joints\]: from a URDF or a table's `limits:`, `None` for a joint without (all `None`
    /// for a robot that gives no limits).
    const JOINT_LIMITS: &'static [Option<(f64, f64)>];
    /// The closed forms derived from the table, as text.
    const SYMBOLIC: Symbolic;
}

impl<T: Real, const N: usize> Kinematics<T, N> for DhChain<T, N> {
    fn forward(&self, q: &[T; N]) -> IsometryMatrix3<T> {
        DhChain::forward(self, q)
    }

    fn jacobian(&self, q: &[T; N]) -> SMatrix<T, 6, N> {
        DhChain::jacobian(self, q)
    }

    fn jacobian_tool(&self, q: &[T; N]) -> SMatrix<T, 6, N> {
        DhChain::jacobian_tool(self, q)
    }
}

/// The Jacobian in {B} by central differences of `k.forward`, with step `h` \[rad or m\].
///
/// Linear rows are `(p(q + h e_i) - p(q - h e_i)) / 2h`. Angular rows are the vector `w` of the
/// skew-symmetric part of `(R(q + h e_i) - R(q - h e_i)) / 2h * R(q)^T`, i.e. the `w` with
/// `Rdot R^T = skew(w)`. The error is O(h^2) plus rounding of O(epsilon / h): `h = 1e-6` suits
/// `f64`, `h = 1e-2` suits `f32`. A zero `h` gives non-finite entries rather than a panic.
pub fn finite_difference_jacobian<T: Real, const N: usize, K: Kinematics<T, N>>(
    k: &K,
    q: &[T; N],
    h: T,
) -> SMatrix<T, 6, N> {
    let r_t = k.forward(q).rotation.matrix().transpose();
    let two_h = h + h;
    let half = T::lit(0.5);
    let mut j = SMatrix::<T, 6, N>::zeros();
    for i in 0..N {
        let (mut plus, mut minus) = (*q, *q);
        plus[i] += h;
        minus[i] -= h;
        let (up, down) = (k.forward(&plus), k.forward(&minus));
        let dp = (up.translation.vector - down.translation.vector) / two_h;
        let s = (up.rotation.matrix() - down.rotation.matrix()) / two_h * r_t;
        let w = Vector3::new(
            s[(2, 1)] - s[(1, 2)],
            s[(0, 2)] - s[(2, 0)],
            s[(1, 0)] - s[(0, 1)],
        ) * half;
        j.fixed_view_mut::<6, 1>(0, i).copy_from(&stack(&dp, &w));
    }
    j
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::fixtures::{self, Rng};
    use nalgebra::{Rotation3, Translation3, Unit};

    /// One revolute joint about a fixed unit axis through a fixed point, carrying a tool offset:
    /// its Jacobian is known without any DH machinery.
    struct Pivot {
        axis: Unit<Vector3<f64>>,
        point: Vector3<f64>,
        tool: Vector3<f64>,
    }

    impl Kinematics<f64, 1> for Pivot {
        fn forward(&self, q: &[f64; 1]) -> IsometryMatrix3<f64> {
            let rot = Rotation3::from_axis_angle(&self.axis, q[0]);
            IsometryMatrix3::from_parts(Translation3::from(self.point + rot * self.tool), rot)
        }

        fn jacobian(&self, q: &[f64; 1]) -> SMatrix<f64, 6, 1> {
            let p = self.forward(q).translation.vector;
            stack(&self.axis.cross(&(p - self.point)), &self.axis)
        }
    }

    #[test]
    fn finite_differences_recover_a_pivots_axis_and_lever() {
        let mut rng = Rng::new(31);
        for _ in 0..10 {
            let pivot = Pivot {
                axis: Unit::new_normalize(rng.vector3(1.0)),
                point: rng.vector3(1.0),
                tool: rng.vector3(1.0),
            };
            let q = [rng.uniform(-3.0, 3.0)];
            let numeric = finite_difference_jacobian(&pivot, &q, 1e-6);
            assert!((numeric.fixed_rows::<3>(3) - pivot.axis.into_inner()).norm() < 1e-9);
            assert!((numeric - pivot.jacobian(&q)).norm() < 1e-8);
        }
    }

    #[test]
    fn finite_differences_of_two_link_arm_match_craig_0j() {
        let (l1, l2) = (0.7, 0.45);
        let arm = fixtures::two_link(l1, l2);
        let (t1, t2) = (0.4_f64, -1.2_f64);
        let numeric = finite_difference_jacobian(&arm, &[t1, t2], 1e-6);
        let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
        assert!((numeric[(0, 0)] - (-l1 * s1 - l2 * s12)).abs() < 1e-9);
        assert!((numeric[(0, 1)] - (-l2 * s12)).abs() < 1e-9);
        assert!((numeric[(1, 0)] - (l1 * c1 + l2 * c12)).abs() < 1e-9);
        assert!((numeric[(1, 1)] - l2 * c12).abs() < 1e-9);
        assert!((numeric.row(5) - SMatrix::<f64, 1, 2>::new(1.0, 1.0)).norm() < 1e-9);
        assert!(numeric.fixed_rows::<3>(2).norm() < 1e-9);
    }

    #[test]
    fn provided_tool_jacobian_matches_chain_tool_jacobian() {
        // A wrapper that only supplies forward and jacobian gets the provided jacobian_tool,
        // which must agree with the chain's own (computed from axes expressed in {T}).
        struct Wrapped(DhChain<f64, 6>);
        impl Kinematics<f64, 6> for Wrapped {
            fn forward(&self, q: &[f64; 6]) -> IsometryMatrix3<f64> {
                self.0.forward(q)
            }
            fn jacobian(&self, q: &[f64; 6]) -> SMatrix<f64, 6, 6> {
                self.0.jacobian(q)
            }
        }
        let mut rng = Rng::new(32);
        let chain = fixtures::puma560().with_tool(rng.pose());
        let wrapped = Wrapped(chain.clone());
        for _ in 0..10 {
            let q = rng.joints::<6>();
            let diff =
                Kinematics::jacobian_tool(&wrapped, &q) - Kinematics::jacobian_tool(&chain, &q);
            assert!(diff.norm() < 1e-12);
        }
    }

    #[test]
    fn generic_code_sees_the_chain_through_the_trait() {
        fn tip_speed<K: Kinematics<f64, 6>>(k: &K, q: &[f64; 6], qd: &[f64; 6]) -> f64 {
            (k.jacobian(q) * SMatrix::<f64, 6, 1>::from(*qd))
                .fixed_rows::<3>(0)
                .norm()
        }
        let chain = fixtures::stanford();
        let mut rng = Rng::new(33);
        let (q, qd) = (rng.joints::<6>(), rng.joints::<6>());
        let expected = chain.velocities(&q, &qd).tool_base.v.norm();
        assert!((tip_speed(&chain, &q, &qd) - expected).abs() < 1e-12);
    }

    #[test]
    fn finite_differences_work_in_f32() {
        let link = |a: f32| crate::chain::DhLink {
            alpha: 0.0f32,
            a,
            d: 0.0,
            theta: 0.0,
            joint: crate::chain::Joint::Revolute,
        };
        let arm = DhChain::new(crate::chain::Convention::Modified, [link(0.0), link(0.7)])
            .with_tool(IsometryMatrix3::translation(0.45f32, 0.0, 0.0));
        let q = [0.4f32, -1.2];
        let numeric = finite_difference_jacobian(&arm, &q, 1e-2);
        assert!((numeric - arm.jacobian(&q)).norm() < 1e-3);
    }
}
