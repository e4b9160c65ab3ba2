//! The chapter's second problem: an RPR arm (theta1, d2, theta3) whose transform is given
//!
//!     [ c1 c3   -c1 s3    s1   (d2 + l3) s1 ]
//!     [ s1 c3   -s1 s3   -c1  -(d2 + l3) c1 ]
//!     [ s3       c3       0    0            ]
//!
//! a) extract the forward kinematics and the Jacobian of all three positions and the three
//!    (ZYZ) Euler angles;
//! b) the Jacobian of px and the Euler angles phi and psi only, and its singularities.
//!
//! Both are the transform as printed; the macro differentiates it.

jacobian::robot! {
    /// Problem 2 a: the whole pose, with ZYZ Euler-angle rates.
    pub struct RprFull;
    params: l3;
    joints: [th1, d2: prismatic, th3];
    transform: [[cos(th1)*cos(th3), -cos(th1)*sin(th3), sin(th1), (d2 + l3)*sin(th1)],
                [sin(th1)*cos(th3), -sin(th1)*sin(th3), -cos(th1), -(d2 + l3)*cos(th1)],
                [sin(th3), cos(th3), 0, 0],
                [0, 0, 0, 1]];
    task: [vx, vy, vz, phi, theta, psi] in base;
}

jacobian::robot! {
    /// Problem 2 b: px, phi and psi.
    pub struct RprPartial;
    params: l3;
    joints: [th1, d2: prismatic, th3];
    transform: [[cos(th1)*cos(th3), -cos(th1)*sin(th3), sin(th1), (d2 + l3)*sin(th1)],
                [sin(th1)*cos(th3), -sin(th1)*sin(th3), -cos(th1), -(d2 + l3)*cos(th1)],
                [sin(th3), cos(th3), 0, 0],
                [0, 0, 0, 1]];
    task: [vx, phi, psi] in base;
}

fn print_task(title: &str, task: jacobian::SymbolicTask) {
    println!("{title}");
    for (name, row) in task.rows.iter().zip(task.jacobian) {
        println!("  {name:>5}: [{}]", row.join(", "));
    }
}

fn main() {
    let s = RprFull::SYMBOLIC;
    println!("a) Forward kinematics, extracted from the transform:");
    println!("  p = ({}, {}, {})", s.position[0], s.position[1], s.position[2]);
    println!("  geometric Jacobian in the base frame:");
    for (name, row) in ["vx", "vy", "vz", "wx", "wy", "wz"].iter().zip(s.jacobian) {
        println!("  {name:>5}: [{}]", row.join(", "));
    }
    print_task("\n   Jacobian of (px, py, pz, phi, theta, psi), ZYZ Euler angles:", s.task.expect("task"));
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
}
