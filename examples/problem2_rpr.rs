//! The chapter's second problem: an RPR arm (theta1, d2, theta3) whose transform is
//!
//!     [ c1 c3   -c1 s3    s1   (d2 + l3) s1 ]
//!     [ s1 c3   -s1 s3   -c1  -(d2 + l3) c1 ]
//!     [ s3       c3       0    0            ]
//!
//! a) the Jacobian of all three positions and the three (ZYZ) Euler angles;
//! b) the Jacobian of px and two Euler angles only, and its singularities.
//!
//! The gallery's standard DH table (src/lib.rs: RprFull, RprPartial) reproduces that
//! transform exactly (checked at the end).

use jacobian_suite::{RprFull, RprPartial};

fn print_task(title: &str, task: jacobian::SymbolicTask) {
    println!("{title}");
    for (name, row) in task.rows.iter().zip(task.jacobian) {
        println!("  {name:>5}: [{}]", row.join(", "));
    }
}

fn main() {
    let s = RprFull::SYMBOLIC;
    println!("Forward kinematics from the table:");
    println!("  p = ({}, {}, {})", s.position[0], s.position[1], s.position[2]);
    for row in s.rotation {
        println!("  [{}]", row.join(", "));
    }
    print_task("\na) Jacobian of (px, py, pz, phi, theta, psi), ZYZ Euler angles:", s.task.expect("task"));
    println!("   theta = 90deg everywhere (r33 = 0): theta's rate row is zero, phi' = theta1', psi' = theta3'.");

    let partial = RprPartial::SYMBOLIC.task.expect("task");
    print_task("\nb) Jacobian of (px, phi, psi):", partial);
    println!("  det = {}", partial.det.unwrap_or("?"));
    for sing in partial.singularities {
        println!("  singular when {}", sing.condition);
    }
    println!("  Interpretation: at theta1 = 0 or pi the prismatic joint moves along y only, so");
    println!("  px cannot change through d2, and theta1 already serves phi: px is lost.");

    let arm = RprPartial::new(0.3);
    for q1 in [0.7, 0.0] {
        let q = [q1, 0.5, 0.2];
        println!("  theta1 = {q1}: det = {:?}, joint_rates for (1, 0, 0): {:?}", arm.det(&q), arm.joint_rates(&q, &jacobian::nalgebra::Vector3::new(1.0, 0.0, 0.0)).map(|r| r.transpose()));
    }

    // The table reproduces the problem's transform.
    let full = RprFull::new(0.3);
    let q: [f64; 3] = [0.4, 0.25, -1.1];
    let t = full.forward(&q);
    let (s1, c1, s3, c3) = (q[0].sin(), q[0].cos(), q[2].sin(), q[2].cos());
    let book = jacobian::nalgebra::Matrix3::new(c1 * c3, -c1 * s3, s1, s1 * c3, -s1 * s3, -c1, s3, c3, 0.0);
    let p = jacobian::nalgebra::Vector3::new((q[1] + 0.3) * s1, -(q[1] + 0.3) * c1, 0.0);
    let err = (t.rotation.matrix() - book).amax().max((t.translation.vector - p).amax());
    println!("\nthe DH table's transform differs from the problem's by {err:.1e}");
    assert!(err < 1e-12);
}
