//! The generated forward kinematics and Jacobians against independent truths: the numeric
//! DH chain built by hand from the same published tables, central finite differences of
//! `forward`, and Craig's outward velocity propagation.

mod support;

use jacobian_suite::*;
use support::*;

#[test]
fn two_link_matches_chain_and_finite_differences() {
    agree(&TwoLink::new(0.7, 0.4), &two_link_chain(0.7, 0.4), &[], 1);
}

#[test]
fn three_link_matches_chain_and_finite_differences() {
    agree(&ThreeLink::new(0.5, 0.4, 0.2), &three_link_chain(0.5, 0.4, 0.2), &[], 2);
}

#[test]
fn puma_560_matches_chain_and_finite_differences() {
    let [a2, a3, d3, d4] = PUMA;
    agree(&Puma560::new(a2, a3, d3, d4), &puma_chain(a2, a3, d3, d4), &[], 3);
    agree(&Puma560Numeric::new(), &puma_chain(a2, a3, d3, d4), &[], 4);
}

#[test]
fn stanford_arm_with_a_prismatic_joint_matches_chain() {
    agree(&Stanford::new(0.412, 0.154, 0.263), &stanford_chain(0.412, 0.154, 0.263), &[2], 5);
}

#[test]
fn scara_matches_chain_and_finite_differences() {
    agree(&Scara::new(0.35, 0.3, 0.4, 0.1), &scara_chain(0.35, 0.3, 0.4, 0.1), &[2], 6);
}

#[test]
fn panda_and_ur5_match_chain() {
    agree(&Panda::new(), &panda_chain(), &[], 7);
    agree(&Ur5::new(), &ur5_chain(), &[], 8);
}

#[test]
fn f32_instances_agree_with_f64_to_f32_precision() {
    let mut rng = Rng::new(9);
    let (a2, a3, d3, d4) = (0.4318f32, 0.0203f32, 0.15005f32, 0.4318f32);
    let r32 = Puma560::<f32>::new(a2, a3, d3, d4);
    let r64 = Puma560::new(a2 as f64, a3 as f64, d3 as f64, d4 as f64);
    let mut worst = 0f64;
    for _ in 0..CONFIGS {
        let q: [f64; 6] = rng.config(&[]);
        let q32 = q.map(|x| x as f32);
        let q64 = q32.map(f64::from);
        let j32 = r32.jacobian(&q32).map(f64::from);
        worst = worst.max((j32 - r64.jacobian(&q64)).amax());
        let p32 = r32.forward(&q32).translation.vector.map(f64::from);
        worst = worst.max((p32 - r64.forward(&q64).translation.vector).amax());
    }
    // Entries are at most about 1 (metres); f32 keeps about 7 digits.
    assert!(worst < 1e-5, "f32 differs from f64 by {worst:e}");
    let two = TwoLink::<f32>::new(1.0, 0.5);
    let d = two.det(&[0.3, 1.1]);
    assert!((f64::from(d) - 0.5 * 1.1f64.sin()).abs() < 1e-6);
}

#[test]
fn craig_velocity_propagation_example_for_the_2r_arm() {
    // Craig: 3v3 = (l1 s2 t1d, l1 c2 t1d + l2 (t1d + t2d), 0) = 3J qdot.
    let (l1, l2) = (0.7, 0.4);
    let arm = TwoLink::new(l1, l2);
    let (q, qd): ([f64; 2], [f64; 2]) = ([0.3, -1.2], [0.5, 2.0]);
    let v = arm.jacobian_tool(&q) * jacobian::nalgebra::Vector2::new(qd[0], qd[1]);
    let (s2, c2) = q[1].sin_cos();
    assert!((v[0] - l1 * s2 * qd[0]).abs() < 1e-12);
    assert!((v[1] - (l1 * c2 * qd[0] + l2 * (qd[0] + qd[1]))).abs() < 1e-12);
    assert!(v[2].abs() < 1e-15);
    assert!((v[5] - (qd[0] + qd[1])).abs() < 1e-15);
}
