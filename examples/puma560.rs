//! The PUMA 560 from Craig's DH table: the factored determinant and the three singular
//! conditions the macro derives, and a check of the generated Jacobian against the numeric
//! DH chain built from the same table at run time.

use jacobian::nalgebra::IsometryMatrix3;
use jacobian::{Convention, DhChain, DhLink, Joint};
use std::f64::consts::FRAC_PI_2;

jacobian::robot! {
    /// The PUMA 560, Craig's (modified) DH table.
    pub struct Puma560;
    convention: modified;
    params: a2, a3, d3, d4;
    links: [
        (alpha,  a,  d,  theta),
        (0,      0,  0,  q1),
        (-90deg, 0,  0,  q2),
        (0,      a2, d3, q3),
        (-90deg, a3, d4, q4),
        (90deg,  0,  0,  q5),
        (-90deg, 0,  0,  q6),
    ];
    task: [vx, vy, vz, wx, wy, wz] in base;
}

fn main() {
    let task = Puma560::SYMBOLIC.task.expect("a task is declared");
    println!("PUMA 560, Craig's table, all six task rows in the base frame");
    println!("det J = {}", task.det.unwrap_or("?"));
    println!("singular when:");
    for s in task.singularities {
        println!("  {}", s.condition);
    }

    let (a2, a3, d3, d4) = (0.4318, 0.0203, 0.15005, 0.4318);
    let puma = Puma560::new(a2, a3, d3, d4);
    let revolute = |alpha: f64, a: f64, d: f64| DhLink { alpha, a, d, theta: 0.0, joint: Joint::Revolute };
    let chain = DhChain::new(
        Convention::Modified,
        [
            revolute(0.0, 0.0, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.0),
            revolute(0.0, a2, d3),
            revolute(-FRAC_PI_2, a3, d4),
            revolute(FRAC_PI_2, 0.0, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.0),
        ],
    )
    .with_tool(IsometryMatrix3::identity());

    println!("\nat Craig's dimensions (a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318 m):");
    println!("{:>44}  {:>10}  {:>10}", "q [rad]", "det J", "|J - J_chain|");
    for q in [
        [0.0, -0.5, 0.4, 0.3, 0.8, 0.2],
        [1.0, 0.2, -1.2, -0.7, 1.4, 2.0],
        [0.0, 0.0, 0.0, 0.0, 0.0, 0.0],
        [0.3, -0.9, (-d4).atan2(a3), 0.4, 0.6, -0.1],
    ] {
        let err = (puma.jacobian(&q) - chain.jacobian(&q)).amax();
        let qs = q.map(|x| format!("{x:5.2}")).join(" ");
        let singular = puma.singularity(&q, 1e-9).map(|s| format!("  singular: {}", s.condition)).unwrap_or_default();
        println!("{qs:>44}  {:>10.3e}  {err:>10.1e}{singular}", puma.det(&q));
    }
}
