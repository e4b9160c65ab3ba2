//! 6x6 Cartesian transformations of twists and wrenches between rigidly attached frames
//! (Craig, section 3.5).
//!
//! Twists are stacked `[v; w]`: linear velocity of a frame's origin \[m/s\] over angular velocity
//! \[rad/s\]. Wrenches are stacked `[f; n]`: force \[N\] over moment about a frame's origin \[N m\].
//! Every function takes `pose_a_b`, the pose of frame {B} in frame {A}: its rotation is
//! `^A_B R` and its translation is `^A P_BORG` \[m\].

use nalgebra::{IsometryMatrix3, Matrix3, Matrix6, Rotation3, SMatrix, SVector, Vector3};

use crate::Real;

/// The cross-product matrix of `p`: `skew(p) * x == p.cross(x)` for every `x`.
///
/// Units are those of `p`; the frame is whichever `p` and `x` are both expressed in.
pub fn skew<T: Real>(p: &Vector3<T>) -> Matrix3<T> {
    let zero = T::zero();
    #[rustfmt::skip]
    let m = Matrix3::new(
        zero, -p.z,  p.y,
        p.z,  zero, -p.x,
        -p.y, p.x,  zero,
    );
    m
}

/// Craig's velocity transformation `^B_A T_v`.
///
/// Maps the twist `[v; w]` of a rigid body, taken at the origin of {A} and expressed in {A},
/// to the twist of the same body at the origin of {B}, expressed in {B}:
/// `[[R^T, -R^T skew(P)], [0, R^T]]` with `R = ^A_B R` and `P = ^A P_BORG` from `pose_a_b`.
pub fn velocity_transform<T: Real>(pose_a_b: &IsometryMatrix3<T>) -> Matrix6<T> {
    let r_t = pose_a_b.rotation.matrix().transpose();
    let p = pose_a_b.translation.vector;
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&r_t);
    m.fixed_view_mut::<3, 3>(0, 3)
        .copy_from(&(-(r_t * skew(&p))));
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&r_t);
    m
}

/// Craig's force transformation `^A_B T_f`.
///
/// Maps the wrench `[f; n]` acting at the origin of {B}, expressed in {B}, to the equivalent
/// wrench at the origin of {A}, expressed in {A}: `[[R, 0], [skew(P) R, R]]` with `R = ^A_B R`
/// and `P = ^A P_BORG` from `pose_a_b`. It is the transpose of `velocity_transform(pose_a_b)`,
/// which is what makes power (`wrench . twist`) the same in both frames.
pub fn force_transform<T: Real>(pose_a_b: &IsometryMatrix3<T>) -> Matrix6<T> {
    let r = *pose_a_b.rotation.matrix();
    let p = pose_a_b.translation.vector;
    let mut m = Matrix6::zeros();
    m.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
    m.fixed_view_mut::<3, 3>(3, 0).copy_from(&(skew(&p) * r));
    m.fixed_view_mut::<3, 3>(3, 3).copy_from(&r);
    m
}

/// `velocity_transform(pose_a_b) * twist_a` without building the 6x6 matrix.
///
/// `twist_a` is `[v; w]` of a rigid body at the origin of {A}, in {A} \[m/s; rad/s\]; the result
/// is the body's twist at the origin of {B}, in {B}.
pub fn transform_twist<T: Real>(
    pose_a_b: &IsometryMatrix3<T>,
    twist_a: &SVector<T, 6>,
) -> SVector<T, 6> {
    let v_a: Vector3<T> = twist_a.fixed_rows::<3>(0).into_owned();
    let w_a: Vector3<T> = twist_a.fixed_rows::<3>(3).into_owned();
    let rot = &pose_a_b.rotation;
    let v_b = rot.inverse_transform_vector(&(v_a + w_a.cross(&pose_a_b.translation.vector)));
    let w_b = rot.inverse_transform_vector(&w_a);
    stack(&v_b, &w_b)
}

/// `force_transform(pose_a_b) * wrench_b` without building the 6x6 matrix.
///
/// `wrench_b` is `[f; n]` at the origin of {B}, in {B} \[N; N m\]; the result is the equivalent
/// wrench at the origin of {A}, in {A}.
pub fn transform_wrench<T: Real>(
    pose_a_b: &IsometryMatrix3<T>,
    wrench_b: &SVector<T, 6>,
) -> SVector<T, 6> {
    let f_b: Vector3<T> = wrench_b.fixed_rows::<3>(0).into_owned();
    let n_b: Vector3<T> = wrench_b.fixed_rows::<3>(3).into_owned();
    let f_a = pose_a_b.rotation * f_b;
    let n_a = pose_a_b.rotation * n_b + pose_a_b.translation.vector.cross(&f_a);
    stack(&f_a, &n_a)
}

/// Re-expresses a Jacobian given in {B} in frame {A}: `^A J = [[R, 0], [0, R]] ^B J` with
/// `rot_a_b = ^A_B R`.
///
/// Only the coordinates change, not the reference point: the linear rows still give the velocity
/// of the same point \[m/s per joint unit\], the angular rows the same angular velocity
/// \[rad/s per joint unit\].
pub fn change_jacobian_frame<T: Real, const N: usize>(
    rot_a_b: &Rotation3<T>,
    jacobian_b: &SMatrix<T, 6, N>,
) -> SMatrix<T, 6, N> {
    let r = rot_a_b.matrix();
    let mut out = SMatrix::<T, 6, N>::zeros();
    out.fixed_rows_mut::<3>(0)
        .copy_from(&(r * jacobian_b.fixed_rows::<3>(0)));
    out.fixed_rows_mut::<3>(3)
        .copy_from(&(r * jacobian_b.fixed_rows::<3>(3)));
    out
}

/// Stacks two 3-vectors into `[top; bottom]`.
pub(crate) fn stack<T: Real>(top: &Vector3<T>, bottom: &Vector3<T>) -> SVector<T, 6> {
    SVector::<T, 6>::new(top.x, top.y, top.z, bottom.x, bottom.y, bottom.z)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::fixtures::{self, Rng};
    use crate::chain::DhChain;
    use nalgebra::{Translation3, Vector6};

    fn random_vector6(rng: &mut Rng) -> Vector6<f64> {
        Vector6::from_fn(|_, _| rng.uniform(-2.0, 2.0))
    }

    #[test]
    fn skew_times_x_is_cross_product() {
        let mut rng = Rng::new(1);
        for _ in 0..20 {
            let p = rng.vector3(3.0);
            let x = rng.vector3(3.0);
            assert!((skew(&p) * x - p.cross(&x)).norm() < 1e-14);
            // Skew-symmetric: S + S^T = 0.
            assert!((skew(&p) + skew(&p).transpose()).norm() == 0.0);
        }
    }

    #[test]
    fn transform_twist_agrees_with_velocity_transform_and_round_trips() {
        let mut rng = Rng::new(2);
        for _ in 0..20 {
            let pose_a_b = rng.pose();
            let twist_a = random_vector6(&mut rng);
            let twist_b = transform_twist(&pose_a_b, &twist_a);
            assert!((velocity_transform(&pose_a_b) * twist_a - twist_b).norm() < 1e-12);
            let back = transform_twist(&pose_a_b.inverse(), &twist_b);
            assert!((back - twist_a).norm() < 1e-12);
        }
    }

    #[test]
    fn transform_wrench_agrees_with_force_transform_and_round_trips() {
        let mut rng = Rng::new(3);
        for _ in 0..20 {
            let pose_a_b = rng.pose();
            let wrench_b = random_vector6(&mut rng);
            let wrench_a = transform_wrench(&pose_a_b, &wrench_b);
            assert!((force_transform(&pose_a_b) * wrench_b - wrench_a).norm() < 1e-12);
            let back = transform_wrench(&pose_a_b.inverse(), &wrench_a);
            assert!((back - wrench_b).norm() < 1e-12);
        }
    }

    #[test]
    fn force_transform_is_transpose_of_velocity_transform() {
        let mut rng = Rng::new(4);
        for _ in 0..20 {
            let pose_a_b = rng.pose();
            let diff = force_transform(&pose_a_b) - velocity_transform(&pose_a_b).transpose();
            assert!(diff.norm() < 1e-14);
        }
    }

    #[test]
    fn force_transform_is_inverse_transpose_of_reverse_velocity_transform() {
        let mut rng = Rng::new(5);
        for _ in 0..20 {
            let pose_a_b = rng.pose();
            // velocity_transform(pose_b_a) is ^A_B T_v.
            let inverse = velocity_transform(&pose_a_b.inverse())
                .try_inverse()
                .expect("a velocity transform is always invertible");
            assert!((force_transform(&pose_a_b) - inverse.transpose()).norm() < 1e-12);
        }
    }

    #[test]
    fn power_is_the_same_in_both_frames() {
        let mut rng = Rng::new(6);
        for _ in 0..20 {
            let pose_a_b = rng.pose();
            let twist_a = random_vector6(&mut rng);
            let wrench_b = random_vector6(&mut rng);
            let power_a = transform_wrench(&pose_a_b, &wrench_b).dot(&twist_a);
            let power_b = wrench_b.dot(&transform_twist(&pose_a_b, &twist_a));
            assert!((power_a - power_b).abs() < 1e-12);
        }
    }

    #[test]
    fn velocity_of_rigidly_attached_point_matches_differentiated_motion() {
        // A body moves by the screw motion exp(t [v; w]) (in {A} at t = 0). The origin of {B},
        // rigidly attached, then moves along p(t); differentiating p(t) is an independent truth
        // for the linear part of the transformed twist.
        let mut rng = Rng::new(7);
        for _ in 0..10 {
            let pose_a_b = rng.pose();
            let v = rng.vector3(1.0);
            let w = rng.vector3(1.0);
            let at = |t: f64| {
                // Rotation about the axis through the origin of {A}, plus a drift v t: the body's
                // point at A's origin moves with velocity v and the body spins with w.
                let motion = IsometryMatrix3::from_parts(
                    Translation3::from(v * t),
                    Rotation3::from_scaled_axis(w * t),
                );
                motion * pose_a_b
            };
            let h = 1e-6;
            let velocity_in_a = (at(h).translation.vector - at(-h).translation.vector) / (2.0 * h);
            let twist_b = transform_twist(&pose_a_b, &stack(&v, &w));
            let expected_b = pose_a_b.rotation.inverse_transform_vector(&velocity_in_a);
            assert!((twist_b.fixed_rows::<3>(0) - expected_b).norm() < 1e-8);
            let expected_w = pose_a_b.rotation.inverse_transform_vector(&w);
            assert!((twist_b.fixed_rows::<3>(3) - expected_w).norm() < 1e-14);
        }
    }

    #[test]
    fn tool_jacobian_is_base_jacobian_rotated_into_tool_frame() {
        let mut rng = Rng::new(8);
        let puma = fixtures::puma560()
            .with_base(rng.pose())
            .with_tool(rng.pose());
        let stanford = fixtures::stanford().with_tool(rng.pose());
        for _ in 0..10 {
            for chain in [&puma, &stanford] {
                let q = rng.joints::<6>();
                let rot_t_b = chain.forward(&q).rotation.inverse();
                let moved = change_jacobian_frame(&rot_t_b, &chain.jacobian(&q));
                assert!((moved - chain.jacobian_tool(&q)).norm() < 1e-12);
            }
        }
    }

    #[test]
    fn chain_tool_twist_moves_like_velocity_transform() {
        // The chain propagates velocities link by link; a tool offset must act on the last
        // link's twist exactly as the 6x6 velocity transform says.
        let mut rng = Rng::new(9);
        let bare = fixtures::puma560();
        let tool = rng.pose();
        let tooled = bare.clone().with_tool(tool);
        for _ in 0..10 {
            let q = rng.joints::<6>();
            let qd = rng.joints::<6>();
            let twist_n = bare.velocities(&q, &qd).tool.to_vector();
            let twist_t = tooled.velocities(&q, &qd).tool.to_vector();
            assert!((transform_twist(&tool, &twist_n) - twist_t).norm() < 1e-12);
        }
    }

    #[test]
    fn force_sensor_wrench_maps_to_same_torques_as_chain_ending_at_sensor() {
        // Craig's force-sensing wrist: the sensor frame {S} measures the wrench the hand exerts,
        // at its own origin and in its own coordinates; ^T F_T = ^T_S T_f ^S F_S. Torques from
        // tau = ^T J^T ^T F_T must equal the inward force iteration of a chain whose last frame
        // is the sensor itself.
        let mut rng = Rng::new(10);
        let tool = rng.pose();
        let pose_t_s = rng.pose();
        let chain: DhChain<f64, 6> = fixtures::puma560().with_tool(tool);
        let chain_to_sensor = fixtures::puma560().with_tool(tool * pose_t_s);
        for _ in 0..10 {
            let q = rng.joints::<6>();
            let wrench_s = random_vector6(&mut rng);
            let wrench_t = force_transform(&pose_t_s) * wrench_s;
            let torques = chain.jacobian_tool(&q).transpose() * wrench_t;
            let expected = chain_to_sensor.static_forces(&q, &wrench_s).torques;
            assert!((torques - expected).norm() < 1e-12);
        }
    }

    #[test]
    fn transforms_work_in_f32() {
        let pose = IsometryMatrix3::from_parts(
            Translation3::new(0.1f32, -0.2, 0.3),
            Rotation3::from_euler_angles(0.3, -0.4, 0.5),
        );
        let twist = SVector::<f32, 6>::new(0.1, 0.2, 0.3, -0.4, 0.5, -0.6);
        let back = transform_twist(&pose.inverse(), &transform_twist(&pose, &twist));
        assert!((back - twist).norm() < 1e-5);
        let diff = force_transform(&pose) - velocity_transform(&pose).transpose();
        assert!(diff.norm() < 1e-6);
    }
}
