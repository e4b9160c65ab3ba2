//! The test firmware: every method's values for the host to compare, then checks on the
//! chip against closed forms and identities the values must satisfy. The tolerances are in
//! f32 terms (machine epsilon 1.2e-7) relative to the quantity's own magnitude.

use crate::methods::{puma, two_link, Results, PUMA_CASES, PUMA_PARAMS, PUMA_V, SINGULAR_TOL, TWO_LINK_CASES, TWO_LINK_PARAMS, TWO_LINK_V};
use crate::robots::{Puma560, TwoLink};
use crate::Report;
use jacobian::nalgebra::{ComplexField, Matrix3, SMatrix, SVector};

pub fn run(report: &mut Report) {
    run_two_link(report);
    run_puma(report);
    run_solo(report);
    run_polar(report);
}

/// Kinematics given as expressions, with square roots, atan2, a tangent and a division: the
/// outputs, their Jacobian, det, joint rates and inverse kinematics in f32 against the same
/// code in f64 on the chip (the host tests hold the f64 code to sympy and finite
/// differences).
fn run_polar(report: &mut Report) {
    use crate::robots::Polar;
    const NAME: &str = "Polar";
    report.comment("Polar: outputs given as expressions (sqrt, atan2, tan, a division), f32 against f64 on the chip");
    let (r32, r64) = (Polar::<f32>::new(0.7), Polar::<f64>::new(0.7));
    let cases: [[f32; 2]; 4] = [[0.3, 0.5], [-1.1, 0.9], [2.0, 0.2], [0.7, 1.4]];
    for (case, q) in (0u32..).zip(cases) {
        let q64 = q.map(f64::from);
        let (j32, j64) = (r32.jacobian(&q), r64.jacobian(&q64));
        let error = (j32.map(f64::from) - j64).amax() / j64.amax().max(1.0);
        report.within(NAME, case, "jacobian f32 vs f64", error as f32, 1e-5);
        let (d32, d64) = (r32.det(&q), r64.det(&q64));
        report.within(NAME, case, "det f32 vs f64", ((f64::from(d32) - d64).abs() / d64.abs().max(1.0)) as f32, 1e-5);
        let v = SVector::<f32, 2>::new(0.1, -0.2);
        if let (Some(a), Some(b)) = (r32.joint_rates(&q, &v), r64.joint_rates(&q64, &v.map(f64::from))) {
            report.within(NAME, case, "joint_rates f32 vs f64", ((a.map(f64::from) - b).amax() / b.amax().max(1.0)) as f32, 1e-4);
        }
        // Inverse kinematics of the outputs at q, from a seed off it.
        let options = jacobian::ik::IkOptions { position_tolerance: 1e-4, ..jacobian::ik::IkOptions::default() };
        let target = r32.forward(&q);
        let reached = r32.inverse_kinematics(&target, &[q[0] + 0.2, q[1] + 0.1], &options).map(|s| (r32.forward(&s.q) - target).amax());
        report.within(NAME, case, "inverse_kinematics: outputs reached", reached.unwrap_or(f32::INFINITY), 1e-4);
    }
}

/// Solo-12's four feet's Jacobians and gravity torques in f32 against the same code in f64
/// on the chip: the f32 error, normwise, relative to the result's magnitude (the host tests
/// hold the f64 code to the URDF specification and to Pinocchio).
fn run_solo(report: &mut Report) {
    use crate::methods::solo;
    use crate::robots::Solo;
    const NAME: &str = "Solo";
    report.comment("Solo: Solo-12 (a quadruped), floating base: four feet's Jacobians and gravity torques, f32 against f64 on the chip");
    let (r32, r64) = (Solo::<f32>::new(), Solo::<f64>::new());
    let (g32, g64) = (SVector::<f32, 3>::new(0.0, 0.0, -9.81), SVector::<f64, 3>::new(0.0, 0.0, -9.81));
    for (case, (q, b)) in (0u32..).zip(solo::CASES) {
        let q64 = q.map(f64::from);
        let (j32, j64) = (solo::frame_jacobians(&r32, &solo::base(b), &q), solo::frame_jacobians_f64(&r64, &solo::base(b), &q64));
        let scale = j64.iter().map(|m| m.amax()).fold(1.0, f64::max);
        let error = j32.iter().zip(&j64).map(|(a, b)| (a.map(f64::from) - b).amax()).fold(0.0, f64::max);
        report.within(NAME, case, "frame_jacobians f32 vs f64", (error / scale) as f32, 1e-6);
        let (t32, t64) = (solo::gravity_torques(&r32, &solo::base(b), &q, &g32), solo::gravity_torques_f64(&r64, &solo::base(b), &q64, &g64));
        let error = (t32.map(f64::from) - t64).amax() / t64.amax().max(1.0);
        report.within(NAME, case, "gravity_torques f32 vs f64", error as f32, 1e-6);
    }
}

fn run_two_link(report: &mut Report) {
    const NAME: &str = "TwoLink";
    let [l1, l2] = TWO_LINK_PARAMS;
    let arm = TwoLink::<f32>::new(l1, l2);
    report.comment("TwoLink: Craig's planar 2R arm, l1 = 1, l2 = 0.5 [m], task [vx, vy]");
    report.scalar(NAME, None, "l1", arm.l1);
    report.scalar(NAME, None, "l2", arm.l2);
    for (case, (q, singular)) in (0u32..).zip(TWO_LINK_CASES) {
        let v = SVector::from(TWO_LINK_V);
        let res = two_link::call(&arm, &q, &v, SINGULAR_TOL);
        print(report, NAME, case, &q, &v, &res);
        check_common(report, NAME, case, &res, &v, singular);
        // The closed forms of Craig's chapter 5.
        let (l1, l2) = (arm.l1, arm.l2);
        let (s1, c1) = q[0].sin_cos();
        let (s2, _) = q[1].sin_cos();
        let (s12, c12) = (q[0] + q[1]).sin_cos();
        let p = res.pose.translation.vector;
        let expected = SVector::<f32, 3>::new(l1 * c1 + l2 * c12, l1 * s1 + l2 * s12, 0.0);
        report.within(NAME, case, "forward.translation vs l1*c1 + l2*c12, l1*s1 + l2*s12", (p - expected).amax() / (l1 + l2), 1e-6);
        let rz = Matrix3::new(c12, -s12, 0.0, s12, c12, 0.0, 0.0, 0.0, 1.0);
        report.within(NAME, case, "forward.rotation vs Rz(q1 + q2)", (res.pose.rotation.matrix() - rz).amax(), 1e-6);
        let mut j = SMatrix::<f32, 6, 2>::zeros();
        j.set_row(0, &SMatrix::<f32, 1, 2>::new(-l1 * s1 - l2 * s12, -l2 * s12));
        j.set_row(1, &SMatrix::<f32, 1, 2>::new(l1 * c1 + l2 * c12, l2 * c12));
        j.set_row(5, &SMatrix::<f32, 1, 2>::new(1.0, 1.0));
        report.within(NAME, case, "jacobian vs the textbook's", (res.jacobian - j).amax() / (l1 + l2), 1e-6);
        let task_rows = res.jacobian.fixed_rows::<2>(0).into_owned();
        report.within(NAME, case, "task_jacobian vs rows vx, vy of jacobian", (res.task_jacobian - task_rows).amax(), 0.0);
        report.within(NAME, case, "det vs l1*l2*s2", (res.det - l1 * l2 * s2).abs() / (l1 * l2), 1e-6);
    }
}

fn run_puma(report: &mut Report) {
    const NAME: &str = "Puma560";
    let [a2, a3, d3, d4] = PUMA_PARAMS;
    let arm = Puma560::<f32>::new(a2, a3, d3, d4);
    report.comment("Puma560: Craig's table, a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318 [m], all six task rows");
    if let Some(det) = Puma560::SYMBOLIC.task.and_then(|t| t.det) {
        let mut line = crate::report::Line::new();
        line.str("# det J = ").str(det);
        report.comment_line(&mut line);
    }
    report.scalar(NAME, None, "a2", arm.a2);
    report.scalar(NAME, None, "a3", arm.a3);
    report.scalar(NAME, None, "d3", arm.d3);
    report.scalar(NAME, None, "d4", arm.d4);
    for (case, (q, singular)) in (0u32..).zip(PUMA_CASES) {
        let v = SVector::from(PUMA_V);
        let res = puma::call(&arm, &q, &v, SINGULAR_TOL);
        print(report, NAME, case, &q, &v, &res);
        check_common(report, NAME, case, &res, &v, singular);
        // Craig's closed forms (chapter 3): the wrist centre and the factored determinant.
        let (a2, a3, d3, d4) = (arm.a2, arm.a3, arm.d3, arm.d4);
        let (s1, c1) = q[0].sin_cos();
        let (s2, c2) = q[1].sin_cos();
        let (s3, c3) = q[2].sin_cos();
        let (s5, _) = q[4].sin_cos();
        let (s23, c23) = (q[1] + q[2]).sin_cos();
        let reach = a2 * c2 + a3 * c23 - d4 * s23;
        let expected = SVector::<f32, 3>::new(c1 * reach - d3 * s1, s1 * reach + d3 * c1, -a3 * s23 - a2 * s2 - d4 * c23);
        let length = a2 + a3 + d3 + d4;
        let p = res.pose.translation.vector;
        report.within(NAME, case, "forward.translation vs Craig's px, py, pz", (p - expected).amax() / length, 1e-6);
        let closed = -a2 * s5 * (a3 * s3 + d4 * c3) * reach;
        let scale = a2 * (a3 + d4) * (a2 + a3 + d4);
        report.within(NAME, case, "det vs -a2*s5*(a3*s3 + d4*c3)*(a2*c2 + a3*c23 - d4*s23)", (res.det - closed).abs() / scale, 1e-6);
        report.within(NAME, case, "task_jacobian vs jacobian", (res.task_jacobian - res.jacobian).amax(), 0.0);
        // Inverse kinematics on the chip: the pose of this configuration from a seed 0.2 rad
        // off in every joint, the answer checked by the generated forward kinematics.
        let error = match puma::inverse_kinematics(&arm, &res.pose, &q.map(|x| x + 0.2)) {
            Ok(s) => {
                let pose = puma::forward(&arm, &s.q);
                (pose.translation.vector - res.pose.translation.vector).amax().max((pose.rotation.matrix() - res.pose.rotation.matrix()).amax())
            }
            Err(_) => f32::INFINITY,
        };
        report.within(NAME, case, "inverse_kinematics of forward(q), its pose vs the target", error, 2e-4);
    }
}

/// The values, as `<robot> c<case> <name> = ...` lines.
fn print<const N: usize, const K: usize>(report: &mut Report, robot: &str, case: u32, q: &[f32; N], v: &SVector<f32, N>, res: &Results<N, K>) {
    let c = Some(case);
    report.array(robot, c, "q", q);
    report.array(robot, c, "v", v.as_slice());
    report.scalar(robot, c, "tol", SINGULAR_TOL);
    report.array(robot, c, "forward.translation", res.pose.translation.vector.as_slice());
    report.matrix(robot, c, "forward.rotation", res.pose.rotation.matrix());
    report.matrix(robot, c, "jacobian", &res.jacobian);
    report.matrix(robot, c, "jacobian_tool", &res.jacobian_tool);
    report.matrix(robot, c, "task_jacobian", &res.task_jacobian);
    report.scalar(robot, c, "det", res.det);
    match &res.inverse {
        Some(inv) => report.matrix(robot, c, "inverse", inv),
        None => report.text(robot, c, "inverse", "None"),
    }
    match &res.joint_rates {
        Some(rates) => report.array(robot, c, "joint_rates", rates.as_slice()),
        None => report.text(robot, c, "joint_rates", "None"),
    }
    match &res.singularity {
        Some(s) => {
            report.int(robot, c, "singularity.index", s.index as u32);
            report.text(robot, c, "singularity.factor", s.factor);
            report.scalar(robot, c, "singularity.relative_value", s.relative_value);
        }
        None => report.text(robot, c, "singularity", "None"),
    }
    report.array(robot, c, "singular_factors", &res.singular_factors);
}

/// Identities every arm's results satisfy, and the singular cases' `None`s.
fn check_common<const N: usize, const K: usize>(report: &mut Report, robot: &str, case: u32, res: &Results<N, K>, v: &SVector<f32, N>, singular: Option<usize>) {
    let (pose, j, jt) = &res.via_trait;
    let same = *pose == res.pose && *j == res.jacobian && *jt == res.jacobian_tool;
    report.holds(robot, case, "Kinematics trait = inherent methods", same);
    let r = res.pose.rotation.matrix();
    report.within(robot, case, "forward.rotation orthonormal: |R^T R - I|", (r.transpose() * r - Matrix3::identity()).amax(), 1e-6);
    // The tool-frame Jacobian is the base-frame one with both halves rotated by R^T.
    let (j, jt) = (&res.jacobian, &res.jacobian_tool);
    let linear = r.transpose() * j.fixed_rows::<3>(0) - jt.fixed_rows::<3>(0);
    let angular = r.transpose() * j.fixed_rows::<3>(3) - jt.fixed_rows::<3>(3);
    let err = linear.amax().max(angular.amax()) / j.amax();
    report.within(robot, case, "jacobian_tool vs R^T jacobian", err, 1e-6);
    report.holds(robot, case, "singularity as expected", res.singularity.as_ref().map(|s| s.index) == singular);
    report.holds(robot, case, "inverse is None exactly when singular", res.inverse.is_none() == singular.is_some());
    report.holds(robot, case, "joint_rates is None exactly when singular", res.joint_rates.is_none() == singular.is_some());
    if let Some(s) = &res.singularity {
        let same = res.singular_factors.get(s.index).is_some_and(|&f| f == s.relative_value);
        report.holds(robot, case, "singular_factors[index] = singularity.relative_value", same);
    }
    // inverse * J = I and J * joint_rates = v, to f32 precision times J's conditioning
    // at these (well-conditioned) configurations.
    if let Some(inv) = &res.inverse {
        let err = (inv * res.task_jacobian - SMatrix::<f32, N, N>::identity()).amax();
        report.within(robot, case, "|inverse * task_jacobian - I|", err, 1e-5);
    }
    if let Some(rates) = &res.joint_rates {
        let err = (res.task_jacobian * rates - v).amax() / v.amax();
        report.within(robot, case, "|task_jacobian * joint_rates - v| / |v|", err, 1e-5);
    }
}
