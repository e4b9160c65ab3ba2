//! The chapter's third problem: a 3R arm of which, for a while, only the tip position
//! (px, py) matters. Each question is answered from computed values.

use jacobian::nalgebra::{Vector2, Vector3};
use jacobian::redundancy::{damped_least_squares, min_norm_rates, null_space_projector, pseudo_inverse, rank};
use jacobian_suite::ThreeLinkPosition;

/// `[0.1234, -0.5678, 0.9012]`
fn show(v: &Vector3<f64>) -> String {
    format!("[{:.4}, {:.4}, {:.4}]", v[0], v[1], v[2])
}

fn main() {
    let arm = ThreeLinkPosition::new(1.0, 0.8, 0.4);
    let q = [0.3, 0.7, -0.5];
    let j = arm.task_jacobian(&q);
    let task = ThreeLinkPosition::SYMBOLIC.task.expect("task declared");

    println!("a) What is the dimension of the Jacobian?");
    println!("   {} x {}: rows [{}], one column per joint", j.nrows(), j.ncols(), task.rows.join(", "));
    for (name, row) in task.rows.iter().zip(task.jacobian) {
        println!("     {name}: [{}]", row.join(", "));
    }

    println!("b) What is its maximal rank?");
    let max_rank = (0..50).map(|k| {
        let q = [0.1 * k as f64, 1.0 - 0.05 * k as f64, 0.3];
        rank(&arm.task_jacobian(&q), 1e-9)
    }).max().unwrap_or(0);
    println!("   {max_rank} (at most min(2, 3)); manipulability = {}", task.manipulability.unwrap_or("?"));
    println!("   = {:.4} here, and {:.1e} when stretched out (q2 = q3 = 0: rank {})", arm.manipulability(&q), arm.manipulability(&[0.3, 0.0, 0.0]), rank(&arm.task_jacobian(&[0.3, 0.0, 0.0]), 1e-9));

    println!("c) How can joint rates for a desired tip velocity be found? Are they unique?");
    let v = Vector2::new(0.2, -0.1);
    let qd_min = min_norm_rates(&j, &v);
    let projector = null_space_projector(&j, 1e-9);
    let qd_other = qd_min + projector * Vector3::new(0.5, -0.2, 0.3);
    println!("   minimum-norm rates J+ v = {}", show(&qd_min));
    println!("   another solution        = {}", show(&qd_other));
    println!("   both give J qd - v = {:.1e} and {:.1e}: not unique (J+ v plus any null-space motion)", (j * qd_min - v).norm(), (j * qd_other - v).norm());
    let j_pinv = pseudo_inverse(&j, 1e-9);
    println!("   J J+ J = J to {:.1e}; near singularities, damped least squares (lambda = 0.05): {}", (j * j_pinv * j - j).amax(), damped_least_squares(&j, &v, 0.05).map(|x| show(&x)).unwrap_or_default());

    println!("d) With the tip at rest, must the joints be at rest?");
    let null_motion = projector * Vector3::new(1.0, 0.0, 0.0);
    println!("   no: qd = {} moves the joints while J qd = {:.1e}", show(&null_motion), (j * null_motion).norm());

    println!("e) What is such a manipulator called?");
    println!("   kinematically redundant (for this task): {} joints for {} task dimensions, a {}-dimensional null space", j.ncols(), j.nrows(), j.ncols() - rank(&j, 1e-9));
}
