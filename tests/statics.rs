//! Static forces and frame changes: tau = J^T F from the generated code against Craig's
//! inward force iteration in the numeric chain, the principle of virtual work, the
//! textbook's 2R result, and the 6x6 frame transforms of the runtime.

mod support;

use jacobian::nalgebra::{SVector, Vector6};
use jacobian::transform::{change_jacobian_frame, force_transform, transform_wrench};
use jacobian::DhChain;
use jacobian_suite::*;
use support::*;

#[test]
fn two_link_torques_are_craigs_result() {
    // Craig: tau1 = l1 s2 fx + (l2 + l1 c2) fy, tau2 = l2 fy for a force [fx, fy] in {3}. The
    // generated form also has the moment term nz that a general wrench adds.
    let t = TwoLink::SYMBOLIC.joint_torques_tool;
    assert_eq!(t[0], "l1*s2*fx + (l1*c2 + l2)*fy + nz");
    assert_eq!(t[1], "l2*fy + nz");
    let (l1, l2) = (0.8, 0.5);
    let arm = TwoLink::new(l1, l2);
    let q: [f64; 2] = [0.3, 0.9];
    let (fx, fy) = (2.0, -1.5);
    let tau = arm.joint_torques_tool(&q, &Vector6::new(fx, fy, 0.0, 0.0, 0.0, 0.0));
    let (s2, c2) = q[1].sin_cos();
    assert!((tau[0] - (l1 * s2 * fx + (l2 + l1 * c2) * fy)).abs() < 1e-12);
    assert!((tau[1] - l2 * fy).abs() < 1e-12);
}

/// Generated J^T F (tool and base frames) == the chain's inward iteration, and virtual work.
fn torques_agree<const N: usize>(
    tool: impl Fn(&[f64; N], &Vector6<f64>) -> SVector<f64, N>,
    base: impl Fn(&[f64; N], &Vector6<f64>) -> SVector<f64, N>,
    jacobian: impl Fn(&[f64; N]) -> jacobian::nalgebra::SMatrix<f64, 6, N>,
    chain: &DhChain<f64, N>,
    prismatic: &[usize],
    seed: u64,
) {
    let mut rng = Rng::new(seed);
    for _ in 0..100 {
        let q: [f64; N] = rng.config(prismatic);
        let w = Vector6::from_fn(|_, _| rng.uniform(-10.0, 10.0));
        let inward = chain.static_forces(&q, &w).torques;
        assert!((tool(&q, &w) - inward).amax() < 1e-9, "J^T F differs from the inward iteration");
        // The same wrench expressed in {B}: [R f; R n].
        let r = chain.forward(&q).rotation;
        let wb = Vector6::from_iterator((r * w.fixed_rows::<3>(0)).iter().chain((r * w.fixed_rows::<3>(3)).iter()).copied());
        assert!((base(&q, &wb) - inward).amax() < 1e-9, "base-frame torques differ");
        // Virtual work: F . (J qdot) == tau . qdot.
        let qd = SVector::<f64, N>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let power_cartesian = wb.dot(&(jacobian(&q) * qd));
        let power_joint = base(&q, &wb).dot(&qd);
        assert!((power_cartesian - power_joint).abs() < 1e-9 * power_joint.abs().max(1.0));
    }
}

#[test]
fn joint_torques_equal_inward_force_propagation() {
    let arm = TwoLink::new(0.7, 0.4);
    torques_agree(|q, w| arm.joint_torques_tool(q, w), |q, w| arm.joint_torques(q, w), |q| arm.jacobian(q), &two_link_chain(0.7, 0.4), &[], 31);
    let [a2, a3, d3, d4] = PUMA;
    let puma = Puma560::new(a2, a3, d3, d4);
    torques_agree(|q, w| puma.joint_torques_tool(q, w), |q, w| puma.joint_torques(q, w), |q| puma.jacobian(q), &puma_chain(a2, a3, d3, d4), &[], 32);
    let stanford = Stanford::new(0.412, 0.154, 0.263);
    torques_agree(|q, w| stanford.joint_torques_tool(q, w), |q, w| stanford.joint_torques(q, w), |q| stanford.jacobian(q), &stanford_chain(0.412, 0.154, 0.263), &[2], 33);
}

#[test]
fn changing_the_jacobians_frame_gives_the_generated_tool_jacobian() {
    let [a2, a3, d3, d4] = PUMA;
    let puma = Puma560::new(a2, a3, d3, d4);
    let mut rng = Rng::new(34);
    for _ in 0..100 {
        let q: [f64; 6] = rng.config(&[]);
        // ^T J = blockdiag(^T_B R) ^B J, with ^T_B R the inverse of the tool's orientation.
        let rot_t_b = puma.forward(&q).rotation.inverse();
        let changed = change_jacobian_frame(&rot_t_b, &puma.jacobian(&q));
        assert!((changed - puma.jacobian_tool(&q)).amax() < 1e-12);
    }
}

#[test]
fn force_sensor_wrench_maps_to_tool_then_to_joint_torques() {
    // A force-sensing wrist {S} a few centimetres behind the tool point {T}: the measured wrench
    // is mapped to {T} with ^T_S T_f and then to joint torques with ^T J^T.
    let [a2, a3, d3, d4] = PUMA;
    let puma = Puma560::new(a2, a3, d3, d4);
    let pose_t_s = jacobian::nalgebra::IsometryMatrix3::new(jacobian::nalgebra::Vector3::new(0.0, 0.01, -0.06), jacobian::nalgebra::Vector3::new(0.0, 0.0, 0.3));
    let f_s = Vector6::new(1.0, -2.0, 5.0, 0.1, 0.0, -0.2);
    let f_t = force_transform(&pose_t_s) * f_s;
    assert!((f_t - transform_wrench(&pose_t_s, &f_s)).amax() < 1e-15);
    let q = [0.2, -0.5, 0.4, 1.0, 0.7, -0.3];
    let tau = puma.joint_torques_tool(&q, &f_t);
    // Independent: the chain ending at the sensor, holding the same wrench there.
    let chain = puma_chain(a2, a3, d3, d4).with_tool(pose_t_s); // {S} in {6}, as {T} = {6} here
    let tau_sensor = chain.static_forces(&q, &f_s).torques;
    assert!((tau - tau_sensor).amax() < 1e-12, "{tau} vs {tau_sensor}");
}

#[test]
fn combined_and_precomputed_trig_methods_equal_the_separate_ones() {
    let [a2, a3, d3, d4] = PUMA;
    let puma = Puma560::new(a2, a3, d3, d4);
    let mut rng = Rng::new(35);
    for _ in 0..20 {
        let q: [f64; 6] = rng.config(&[]);
        let (pose, j, det) = puma.forward_jacobian_det(&q);
        assert!(pose_diff(&pose, &puma.forward(&q)) < 1e-15);
        assert!((j - puma.jacobian(&q)).amax() < 1e-15);
        assert!((det - puma.det(&q)).abs() < 1e-15);
        let sc = q.map(f64::sin_cos);
        assert!((puma.jacobian_sin_cos(&q, &sc) - puma.jacobian(&q)).amax() < 1e-15);
    }
    let panda = Panda::new();
    let q: [f64; 7] = rng.config(&[]);
    let (pose, j) = panda.forward_and_jacobian(&q);
    assert!(pose_diff(&pose, &panda.forward(&q)) < 1e-15);
    assert!((j - panda.jacobian(&q)).amax() < 1e-15);
}
