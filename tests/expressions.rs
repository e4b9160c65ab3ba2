//! Forward kinematics given as the textbook writes them (`forward:` and `transform:`),
//! checked against truths the macro did not compute: finite differences of `forward`, the
//! chapter's printed results, a DH table of the same arm derived link by link, and the
//! identities J^-1 J = I and J_dot = sum qd_j dJ/dq_j.

use jacobian::nalgebra::{Matrix3, SMatrix, SVector, Vector3};
use jacobian_suite::{RprFull, RprPartial};

jacobian::robot! {
    /// The chapter's problem 1, as printed.
    pub struct Planar3R;
    params: l1, l2, l3;
    joints: [th1, th2, th3];
    forward: [px = l1*cos(th1) + l2*cos(th1 + th2) + l3*cos(th1 + th2 + th3),
              py = l1*sin(th1) + l2*sin(th1 + th2) + l3*sin(th1 + th2 + th3),
              phi = th1 + th2 + th3];
}

jacobian::robot! {
    /// The chapter's problem 2 a, as printed: the transform of an RPR arm.
    pub struct RprTransform;
    params: l3;
    joints: [th1, d2: prismatic, th3];
    transform: [[cos(th1)*cos(th3), -cos(th1)*sin(th3), sin(th1), (d2 + l3)*sin(th1)],
                [sin(th1)*cos(th3), -sin(th1)*sin(th3), -cos(th1), -(d2 + l3)*cos(th1)],
                [sin(th3), cos(th3), 0, 0],
                [0, 0, 0, 1]];
    task: [vx, vy, vz, phi, theta, psi] in base;
}

jacobian::robot! {
    /// Problem 2 b: only px and the Euler angles phi and psi.
    pub struct RprTransformPartial;
    params: l3;
    joints: [th1, d2: prismatic, th3];
    transform: [[cos(th1)*cos(th3), -cos(th1)*sin(th3), sin(th1), (d2 + l3)*sin(th1)],
                [sin(th1)*cos(th3), -sin(th1)*sin(th3), -cos(th1), -(d2 + l3)*cos(th1)],
                [sin(th3), cos(th3), 0, 0],
                [0, 0, 0, 1]];
    task: [vx, phi, psi] in base;
}

jacobian::robot! {
    /// A mechanism without a DH table: a five-bar-like output mixing a prismatic joint,
    /// products, powers, multiples of angles and constant angles.
    pub struct Mixed;
    params: a, b;
    joints: [u, s: prismatic, w];
    forward: [x = a*cos(u) + s*cos(u - w) + b*sin(2*w + 30deg),
              y = s^2*sin(u) - a*b*cos(w)^2 / 3,
              z = u*s + 0.25*w^3 - sin(u + pi/2)];
}

jacobian::robot! {
    /// A gimbal's pointing direction (two outputs of three joints, one unused).
    pub struct Gimbal;
    joints: [pan, tilt, roll];
    forward: [ax = cos(pan)*cos(tilt), ay = sin(pan)*cos(tilt)];
}

jacobian::robot! {
    /// Functions beyond the polynomials: the polar coordinates of a point moved by a revolute
    /// and a prismatic joint (sqrt and atan2), and a tangent.
    pub struct Polar;
    params: l;
    joints: [th, x: prismatic];
    forward: [r = sqrt((l*cos(th) + x)^2 + (l*sin(th))^2),
              psi = atan2(l*sin(th), l*cos(th) + x) + tan(0.5*th)];
}

jacobian::robot! {
    /// A division by an expression that vanishes: at x = 0 the output is undefined.
    pub struct Ratio;
    joints: [th, x: prismatic];
    forward: [u = cos(th) / x, v = th + x];
}

const Q: [[f64; 3]; 6] = [[0.3, -0.7, 1.1], [-1.9, 0.4, 0.25], [2.6, 1.3, -2.2], [0.05, 2.9, -0.6], [-0.8, -2.4, 1.7], [1.4, 0.9, 3.0]];

/// The central difference of `f` by each joint, as an M x 3 matrix.
fn numeric_jacobian<const M: usize>(f: impl Fn(&[f64; 3]) -> SVector<f64, M>, q: &[f64; 3]) -> SMatrix<f64, M, 3> {
    let h = 1e-6;
    let mut out = SMatrix::<f64, M, 3>::zeros();
    for j in 0..3 {
        let (mut a, mut b) = (*q, *q);
        a[j] += h;
        b[j] -= h;
        out.set_column(j, &((f(&a) - f(&b)) / (2.0 * h)));
    }
    out
}

#[test]
fn problem_1_det_and_singularities_are_the_books() {
    let s = Planar3R::SYMBOLIC;
    let task = s.task.expect("three outputs of three joints are square");
    assert_eq!(task.det, Some("l1*l2*s2"));
    assert_eq!(task.singularities.len(), 1);
    assert!(task.singularities[0].condition.contains("th2 = 0 or pi"), "{}", task.singularities[0].condition);
    assert_eq!(s.forward, ["l1*c1 + l2*c12 + l3*c123", "l1*s1 + l2*s12 + l3*s123", "th1 + th2 + th3"]);
    assert_eq!(s.jacobian[2], ["1", "1", "1"]);
}

#[test]
fn problem_1_jacobian_is_the_derivative_of_forward() {
    let arm = Planar3R::new(0.7, 0.5, 0.3);
    for q in Q {
        let numeric = numeric_jacobian(|q| arm.forward(q), &q);
        assert!((arm.jacobian(&q) - numeric).amax() < 1e-8, "{q:?}");
        // det = l1 l2 s2 at every configuration, and J^-1 J = I away from s2 = 0.
        assert!((arm.det(&q) - 0.7 * 0.5 * q[1].sin()).abs() < 1e-12);
        let inverse = arm.inverse(&q).expect("regular");
        assert!((inverse * arm.jacobian(&q) - Matrix3::identity()).amax() < 1e-9);
        let v = Vector3::new(0.1, -0.2, 0.3);
        assert!((arm.jacobian(&q) * arm.joint_rates(&q, &v).expect("regular") - v).amax() < 1e-10);
    }
    // Stretched out (th2 = 0): singular, and `singularity` names the condition.
    let q = [0.4, 0.0, 0.3];
    assert!(arm.joint_rates(&q, &Vector3::new(1.0, 0.0, 0.0)).is_none());
    assert!(arm.singularity(&q, 1e-9).is_some_and(|s| s.condition.contains("th2 = 0 or pi")));
}

#[test]
fn second_order_methods_are_derivatives_of_the_jacobian() {
    let arm = Mixed::new(0.8, 1.3);
    for q in Q {
        let numeric = numeric_jacobian(|q| arm.forward(q), &q);
        assert!((arm.jacobian(&q) - numeric).amax() < 1e-7, "{q:?}");
        let hessian = arm.hessian(&q);
        let qd = [0.3, -1.1, 0.7];
        let mut dot = SMatrix::<f64, 3, 3>::zeros();
        for j in 0..3 {
            let h = 1e-6;
            let (mut a, mut b) = (q, q);
            a[j] += h;
            b[j] -= h;
            let column = (arm.jacobian(&a) - arm.jacobian(&b)) / (2.0 * h);
            assert!((hessian[j] - column).amax() < 1e-6, "{q:?} {j}");
            dot += hessian[j] * qd[j];
        }
        assert!((arm.jacobian_dot(&q, &qd) - dot).amax() < 1e-10);
        assert!((arm.jacobian_dot_qd(&q, &qd) - dot * SVector::<f64, 3>::from(qd)).amax() < 1e-10);
    }
}

#[test]
fn problem_2_transform_gives_the_dh_tables_jacobians() {
    let (given, table) = (RprTransform::new(0.3), RprFull::new(0.3));
    let (given_b, table_b) = (RprTransformPartial::new(0.3), RprPartial::new(0.3));
    for q in Q {
        let (t, u) = (given.forward(&q), table.forward(&q));
        assert!((t.to_homogeneous() - u.to_homogeneous()).amax() < 1e-12);
        assert!((given.jacobian(&q) - table.jacobian(&q)).amax() < 1e-12, "{q:?}");
        assert!((given.jacobian_tool(&q) - table.jacobian_tool(&q)).amax() < 1e-12, "{q:?}");
        match (given.task_jacobian(&q), table.task_jacobian(&q)) {
            (Some(a), Some(b)) => assert!((a - b).amax() < 1e-12),
            (a, b) => assert_eq!(a.is_none(), b.is_none()),
        }
        match (given_b.det(&q), table_b.det(&q)) {
            (Some(a), Some(b)) => assert!((a - b).abs() < 1e-12, "{q:?}"),
            (a, b) => assert_eq!(a.is_none(), b.is_none()),
        }
    }
    let (a, b) = (RprTransformPartial::SYMBOLIC.task.unwrap(), RprPartial::SYMBOLIC.task.unwrap());
    // The same forms; the table names the prismatic joint q2, the transform d2.
    let renamed = |rows: jacobian::symbolic::Rows| rows.iter().map(|r| r.iter().map(|e| e.replace("q2", "d2")).collect::<Vec<_>>()).collect::<Vec<_>>();
    assert_eq!(a.det.map(|d| d.replace("q2", "d2")), b.det.map(|d| d.replace("q2", "d2")));
    assert_eq!(renamed(a.jacobian), renamed(b.jacobian));
    let conditions = |t: jacobian::SymbolicTask| t.singularities.iter().map(|s| s.condition).collect::<Vec<_>>();
    assert_eq!(conditions(a), conditions(b));
}

#[test]
fn a_joint_in_no_output_has_a_zero_column_and_a_note() {
    let g = Gimbal::new();
    for q in Q {
        assert_eq!(g.jacobian(&q).column(2).amax(), 0.0);
        assert!((g.jacobian(&q) - numeric_jacobian(|q| g.forward(q), &q)).amax() < 1e-8);
    }
    assert_eq!(Gimbal::SYMBOLIC.notes.len(), 1);
    assert!(Gimbal::SYMBOLIC.notes[0].contains("`roll`"), "{}", Gimbal::SYMBOLIC.notes[0]);
    // Two outputs of three joints: the manipulability, and no square methods.
    let m = g.manipulability(&[0.3, 0.5, 0.1]);
    let j = g.jacobian(&[0.3, 0.5, 0.1]);
    assert!((m - (j * j.transpose()).determinant().sqrt()).abs() < 1e-12);
}

#[test]
fn functions_of_expressions_differentiate_by_the_chain_rule() {
    let arm = Polar::new(0.7);
    for q in Q {
        let q = [q[0] / 2.0, q[1].abs() + 0.2];
        let h = 1e-6;
        let mut numeric = SMatrix::<f64, 2, 2>::zeros();
        for j in 0..2 {
            let (mut a, mut b) = (q, q);
            a[j] += h;
            b[j] -= h;
            numeric.set_column(j, &((arm.forward(&a) - arm.forward(&b)) / (2.0 * h)));
        }
        assert!((arm.jacobian(&q) - numeric).amax() < 1e-7, "{q:?}");
        // r is |p| and psi - tan(th/2) its angle: by the definitions.
        let (px, py) = (0.7 * q[0].cos() + q[1], 0.7 * q[0].sin());
        assert!((arm.forward(&q)[0] - px.hypot(py)).abs() < 1e-12);
        assert!((arm.forward(&q)[1] - py.atan2(px) - (0.5 * q[0]).tan()).abs() < 1e-12);
        let det = arm.jacobian(&q).determinant();
        assert!((arm.det(&q) - det).abs() < 1e-9 * (1.0 + det.abs()), "{q:?}");
        if let Some(inverse) = arm.inverse(&q) {
            assert!((inverse * arm.jacobian(&q) - jacobian::nalgebra::Matrix2::identity()).amax() < 1e-8);
        }
    }
    assert!(Polar::SYMBOLIC.forward[0].contains("sqrt("), "{}", Polar::SYMBOLIC.forward[0]);
}

#[test]
fn a_division_by_a_vanishing_expression_is_a_singularity() {
    let r = Ratio::new();
    let task = Ratio::SYMBOLIC.task.expect("square");
    assert!(task.singularities.iter().any(|s| s.condition.contains("x = 0: the expressions divide by it")), "{:?}", task.singularities);
    assert!(Ratio::SYMBOLIC.notes.iter().any(|n| n.contains("divide by x")), "{:?}", Ratio::SYMBOLIC.notes);
    // Near x = 0 `singularity` names the division; away from it the Jacobian is the derivative.
    assert!(r.singularity(&[0.3, 1e-12], 1e-6).is_some_and(|s| s.condition.contains("divide")));
    let q = [0.3, 0.8];
    let j = r.jacobian(&q);
    assert!((j[(0, 0)] + 0.3f64.sin() / 0.8).abs() < 1e-12);
    assert!((j[(0, 1)] + 0.3f64.cos() / 0.64).abs() < 1e-12);
}

#[test]
fn inverse_kinematics_of_outputs_reaches_them() {
    let arm = Planar3R::new(0.7, 0.5, 0.3);
    let options = jacobian::ik::IkOptions::default();
    for q in Q {
        let target = arm.forward(&q);
        let seed = [q[0] + 0.4, q[1] - 0.3, q[2] + 0.5];
        let solution = arm.inverse_kinematics(&target, &seed, &options).expect("a reachable target");
        let miss = (arm.forward(&solution.q) - target).amax();
        assert!(miss <= options.position_tolerance, "{q:?}: {miss:e}");
    }
    // Out of reach: the best configuration found, not a value.
    let far = Vector3::new(5.0, 0.0, 0.0);
    assert!(arm.inverse_kinematics(&far, &[0.0; 3], &options).is_err());
    // Through sqrt and atan2.
    let polar = Polar::new(0.7);
    let target = polar.forward(&[0.4, 0.6]);
    let solution = polar.inverse_kinematics(&target, &[0.1, 0.3], &options).expect("reachable");
    assert!((polar.forward(&solution.q) - target).amax() <= options.position_tolerance);
}

#[test]
fn expressions_compute_in_f32_too() {
    let (a, b) = (Polar::<f32>::new(0.7), Polar::new(0.7));
    let (p, r) = (Planar3R::<f32>::new(0.7, 0.5, 0.3), Planar3R::new(0.7, 0.5, 0.3));
    for q in Q {
        let q2 = [q[0] / 2.0, q[1].abs() + 0.2];
        let single = a.jacobian(&q2.map(|x| x as f32)).map(f64::from);
        assert!((single - b.jacobian(&q2)).amax() < 1e-4, "{q2:?}");
        let single = p.jacobian(&q.map(|x| x as f32)).map(f64::from);
        assert!((single - r.jacobian(&q)).amax() < 1e-5, "{q:?}");
    }
}
