//! Craig's chapter 3, result by result: the closed forms must come out as the textbook
//! prints them (the expected strings are the book's, not the macro's output), and the
//! numbers must agree with independent computations.

mod support;

use jacobian::nalgebra::{Matrix2, SMatrix, Vector2, Vector3};
use jacobian_suite::*;
use support::*;

fn rows(m: &[&[&str]]) -> Vec<Vec<String>> {
    m.iter().map(|r| r.iter().map(|s| s.to_string()).collect()).collect()
}

#[test]
fn two_link_base_jacobian_is_craigs_0j() {
    let j = TwoLink::SYMBOLIC.jacobian;
    assert_eq!(rows(&j[..2]), rows(&[&["-l1*s1 - l2*s12", "-l2*s12"], &["l1*c1 + l2*c12", "l2*c12"]]));
    assert_eq!(j[5], ["1", "1"]);
    assert!(j[2..5].iter().all(|r| r.iter().all(|e| *e == "0")));
}

#[test]
fn two_link_tool_jacobian_is_craigs_3j() {
    let j = TwoLink::SYMBOLIC.jacobian_tool;
    assert_eq!(rows(&j[..2]), rows(&[&["l1*s2", "0"], &["l1*c2 + l2", "l2"]]));
    assert_eq!(j[5], ["1", "1"]);
}

#[test]
fn three_link_forward_kinematics_is_the_problems_closed_form() {
    let s = ThreeLink::SYMBOLIC;
    assert_eq!(s.position[0], "l1*c1 + l2*c12 + l3*c123");
    assert_eq!(s.position[1], "l1*s1 + l2*s12 + l3*s123");
    // phi = theta1 + theta2 + theta3: the rotation is Rz(theta123).
    assert_eq!(s.rotation[0], ["c123", "-s123", "0"]);
    assert_eq!(s.jacobian[0], ["-l1*s1 - l2*s12 - l3*s123", "-l2*s12 - l3*s123", "-l3*s123"]);
    assert_eq!(s.jacobian[1], ["l1*c1 + l2*c12 + l3*c123", "l2*c12 + l3*c123", "l3*c123"]);
    assert_eq!(s.jacobian[5], ["1", "1", "1"]);
}

#[test]
fn det_of_2r_and_3r_planar_arms_is_l1_l2_s2() {
    assert_eq!(TwoLink::SYMBOLIC.task.unwrap().det, Some("l1*l2*s2"));
    assert_eq!(ThreeLink::SYMBOLIC.task.unwrap().det, Some("l1*l2*s2"));
    let sing = TwoLink::SYMBOLIC.task.unwrap().singularities;
    assert_eq!(sing.len(), 1);
    assert_eq!(sing[0].factor, "s2");
    assert_eq!(sing[0].condition, "s2 = 0: th2 = 0 or pi");
}

/// The textbook's factors, up to sign and order: the wrist (s5), the elbow
/// (d4*c3 + a3*s3) and the shoulder (a2*c2 + a3*c23 - d4*s23), times a2; no theta1,
/// theta4, theta6 or d3.
#[test]
fn det_of_puma_560_factors_into_wrist_elbow_and_shoulder() {
    let det = Puma560::SYMBOLIC.task.unwrap().det.unwrap();
    let body = det.trim_start_matches('-');
    let mut factors: Vec<&str> = split_factors(body);
    factors.sort();
    let mut expected = vec!["a2", "s5", "(a3*s3 + d4*c3)", "(a2*c2 + a3*c23 - d4*s23)"];
    expected.sort();
    assert_eq!(factors, expected, "det = {det}");
    for absent in ["s1", "c1", "s4", "c4", "s6", "c6", "d3"] {
        assert!(!det.contains(absent), "det = {det} mentions {absent}");
    }
    let conditions: Vec<&str> = Puma560::SYMBOLIC.task.unwrap().singularities.iter().map(|s| s.condition).collect();
    assert!(conditions.contains(&"s5 = 0: th5 = 0 or pi"), "{conditions:?}");
    assert!(conditions.contains(&"a3*s3 + d4*c3 = 0"), "{conditions:?}");
    assert!(conditions.contains(&"a2*c2 + a3*c23 - d4*s23 = 0"), "{conditions:?}");
}

/// Splits `a*b*(c + d)*e` at the top-level `*`.
fn split_factors(s: &str) -> Vec<&str> {
    let (mut out, mut depth, mut start) = (Vec::new(), 0, 0);
    for (i, ch) in s.char_indices() {
        match ch {
            '(' => depth += 1,
            ')' => depth -= 1,
            '*' if depth == 0 => {
                out.push(&s[start..i]);
                start = i + 1;
            }
            _ => {}
        }
    }
    out.push(&s[start..]);
    out
}

#[test]
fn two_link_inverse_is_the_textbooks_adjugate_over_det() {
    let adj = TwoLink::SYMBOLIC.task.unwrap().adjugate.unwrap();
    assert_eq!(rows(adj), rows(&[&["l2*c12", "l2*s12"], &["-l1*c1 - l2*c12", "-l1*s1 - l2*s12"]]));
    let (l1, l2) = (0.9, 0.6);
    let arm = TwoLink::new(l1, l2);
    let q: [f64; 2] = [0.4, 1.3];
    let (s1, c1) = q[0].sin_cos();
    let (s12, c12) = (q[0] + q[1]).sin_cos();
    let s2 = q[1].sin();
    let book = Matrix2::new(l2 * c12, l2 * s12, -l1 * c1 - l2 * c12, -l1 * s1 - l2 * s12) / (l1 * l2 * s2);
    assert!((arm.inverse(&q).unwrap() - book).amax() < 1e-12);
}

#[test]
fn tip_along_x_gives_craigs_joint_rates_which_blow_up_at_theta2_zero() {
    let (l1, l2) = (1.0, 0.8);
    let arm = TwoLink::new(l1, l2);
    let v = Vector2::new(1.0, 0.0);
    let mut previous = 0.0;
    for theta2 in [0.5f64, 0.1, 0.01, 1e-4, 1e-6] {
        let q = [0.3, theta2];
        let rates = arm.joint_rates(&q, &v).expect("not singular yet");
        let (c1, c12, s2) = (q[0].cos(), (q[0] + q[1]).cos(), q[1].sin());
        assert!((rates[0] - c12 / (l1 * s2)).abs() <= 1e-9 * rates[0].abs().max(1.0));
        assert!((rates[1] - (-c1 / (l2 * s2) - c12 / (l1 * s2))).abs() <= 1e-9 * rates[1].abs().max(1.0));
        assert!(rates.norm() > previous, "rates grow as theta2 -> 0");
        previous = rates.norm();
    }
    assert_eq!(arm.joint_rates(&[0.3, 0.0], &v), None);
    assert_eq!(arm.inverse(&[0.3, 0.0]), None);
    assert_eq!(arm.joint_rates(&[0.3, std::f64::consts::PI], &v), None, "folded back is singular too");
    let s = arm.singularity(&[0.3, 0.0], 1e-9).expect("singular");
    assert_eq!(s.factor, "s2");
    assert!(arm.singularity(&[0.3, 0.5], 1e-9).is_none());
}

#[test]
fn puma_560_loses_a_degree_of_freedom_when_theta5_is_zero() {
    let [a2, a3, d3, d4] = PUMA;
    let puma = Puma560::new(a2, a3, d3, d4);
    let q = [0.1, -0.4, 0.3, 0.7, 0.0, -0.2];
    assert_eq!(puma.det(&q), 0.0);
    assert_eq!(puma.inverse(&q), None);
    assert_eq!(puma.joint_rates(&q, &SMatrix::<f64, 6, 1>::repeat(1.0)), None);
    assert_eq!(puma.singularity(&q, 1e-9).map(|s| s.factor), Some("s5"));
    // Joints 4 and 6 line up: their columns of J are equal.
    let j = puma.jacobian(&q);
    assert!((j.column(3) - j.column(5)).amax() < 1e-12);
    // The elbow singularity: d4*c3 + a3*s3 = 0 at theta3 = atan2(-d4, a3) (near -90deg).
    let theta3 = (-d4).atan2(a3);
    let q = [0.1, -0.4, theta3, 0.7, 0.5, -0.2];
    assert_eq!(puma.singularity(&q, 1e-9).map(|s| s.factor), Some("a3*s3 + d4*c3"));
    assert_eq!(puma.inverse(&q), None);
}

/// det == nalgebra's determinant of the chain's Jacobian, and inverse * J == I, at 100 random
/// configurations of every square task.
fn det_and_inverse_agree<const N: usize>(rows: &[usize], det: impl Fn(&[f64; N]) -> f64, inverse: impl Fn(&[f64; N]) -> Option<SMatrix<f64, N, N>>, task: impl Fn(&[f64; N]) -> SMatrix<f64, N, N>, chain: &jacobian::DhChain<f64, N>, prismatic: &[usize], seed: u64)
{
    let mut rng = Rng::new(seed);
    for _ in 0..100 {
        let q: [f64; N] = rng.config(prismatic);
        let full = chain.jacobian(&q);
        let reference = SMatrix::<f64, N, N>::from_fn(|r, c| full[(rows[r], c)]);
        assert!((task(&q) - reference).amax() < 1e-9);
        let d = jacobian::nalgebra::DMatrix::from_fn(N, N, |r, c| reference[(r, c)]).determinant();
        assert!((det(&q) - d).abs() < 1e-9 * d.abs().max(1.0), "det {} vs {d}", det(&q));
        if let Some(inv) = inverse(&q) {
            assert!((inv * reference - SMatrix::<f64, N, N>::identity()).amax() < 1e-9 * inv.amax().max(1.0));
        }
    }
}

#[test]
fn determinants_and_inverses_agree_with_the_numeric_chain() {
    let arm = TwoLink::new(0.7, 0.4);
    det_and_inverse_agree(&[0, 1], |q| arm.det(q), |q| arm.inverse(q), |q| arm.task_jacobian(q), &two_link_chain(0.7, 0.4), &[], 11);
    let arm = ThreeLink::new(0.5, 0.4, 0.2);
    det_and_inverse_agree(&[0, 1, 5], |q| arm.det(q), |q| arm.inverse(q), |q| arm.task_jacobian(q), &three_link_chain(0.5, 0.4, 0.2), &[], 12);
    let [a2, a3, d3, d4] = PUMA;
    let arm = Puma560::new(a2, a3, d3, d4);
    let all = [0, 1, 2, 3, 4, 5];
    det_and_inverse_agree(&all, |q| arm.det(q), |q| arm.inverse(q), |q| arm.task_jacobian(q), &puma_chain(a2, a3, d3, d4), &[], 13);
    let arm = Puma560Numeric::new();
    det_and_inverse_agree(&all, |q| arm.det(q), |q| arm.inverse(q), |q| arm.task_jacobian(q), &puma_chain(a2, a3, d3, d4), &[], 14);
    let arm = Stanford::new(0.412, 0.154, 0.263);
    det_and_inverse_agree(&all, |q| arm.det(q), |q| arm.inverse(q), |q| arm.task_jacobian(q), &stanford_chain(0.412, 0.154, 0.263), &[2], 15);
    let arm = Scara::new(0.35, 0.3, 0.4, 0.1);
    det_and_inverse_agree(&[0, 1, 2, 5], |q| arm.det(q), |q| arm.inverse(q), |q| arm.task_jacobian(q), &scara_chain(0.35, 0.3, 0.4, 0.1), &[2], 16);
    let arm = Ur5::new();
    det_and_inverse_agree(&all, |q| arm.det(q), |q| arm.inverse(q), |q| arm.task_jacobian(q), &ur5_chain(), &[], 17);
}

#[test]
fn joint_rates_reproduce_the_task_velocity() {
    let [a2, a3, d3, d4] = PUMA;
    let arm = Puma560::new(a2, a3, d3, d4);
    let mut rng = Rng::new(21);
    for _ in 0..100 {
        let q: [f64; 6] = rng.config(&[]);
        let v = SMatrix::<f64, 6, 1>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        if let Some(qd) = arm.joint_rates(&q, &v) {
            assert!((arm.task_jacobian(&q) * qd - v).amax() < 1e-8 * qd.amax().max(1.0));
        }
    }
    let arm = ThreeLink::new(0.5, 0.4, 0.2);
    let q = [0.2, 0.9, -0.4];
    let v = Vector3::new(0.1, -0.3, 0.5);
    let qd = arm.joint_rates(&q, &v).unwrap();
    assert!((arm.task_jacobian(&q) * qd - v).amax() < 1e-12);
}

jacobian::robot! {
    /// A spherical wrist on its own, its joints named as on the arm (q4, q5, q6).
    pub struct Wrist;
    convention: modified;
    links: [
        (alpha,  a, d, theta),
        (0,      0, 0, q4),
        (90deg,  0, 0, q5),
        (-90deg, 0, 0, q6),
    ];
    task: [wx, wy, wz] in base;
}

/// Formulas use the user's joint numbers: the wrist's middle joint q5 prints as s5, and its
/// singularity (joints 4 and 6 aligned) as th5 = 0 or pi, not as "s2".
#[test]
fn formulas_use_the_joint_names_numbers() {
    let task = Wrist::SYMBOLIC.task.as_ref().expect("a square task");
    let det = task.det.unwrap_or_default();
    assert!(det == "s5" || det == "-s5", "{det}");
    let conditions: Vec<&str> = task.singularities.iter().map(|s| s.condition).collect();
    assert_eq!(conditions, ["s5 = 0: th5 = 0 or pi"]);
    // The numbers are the names': the det vanishes exactly where sin(q5) does.
    let wrist: Wrist = Wrist::new();
    assert!(wrist.det(&[0.4, 0.0, -1.2]).abs() < 1e-15);
    assert!((wrist.det(&[0.4, 0.7, -1.2]).abs() - 0.7f64.sin()).abs() < 1e-15);
}
