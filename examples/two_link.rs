//! Craig's planar two-link arm (chapter 3): its closed-form Jacobians, printed as the
//! textbook writes them, and their values at a sample configuration.

use jacobian::nalgebra::Vector2;

jacobian::robot! {
    /// Craig's planar two-link arm: link lengths l1, l2; frame {3} at the tip.
    pub struct TwoLink;
    convention: modified;
    params: l1, l2;
    links: [
        (alpha, a,  d, theta),
        (0,     0,  0, q1),
        (0,     l1, 0, q2),
    ];
    tool: (0, l2, 0, 0);
    task: [vx, vy] in base;
}

fn main() {
    println!("{}", TwoLink::SYMBOLIC);

    let arm = TwoLink::new(1.0, 0.5);
    let q = [30f64.to_radians(), 60f64.to_radians()];
    println!("At l1 = 1, l2 = 0.5, theta1 = 30deg, theta2 = 60deg:");
    println!("tip position: {:.4}", arm.forward(&q).translation.vector.transpose());
    println!("0J (base frame):{:.4}", arm.jacobian(&q).fixed_rows::<2>(0));
    println!("3J (tool frame):{:.4}", arm.jacobian_tool(&q).fixed_rows::<2>(0));
    println!("det = {:.4}  (l1*l2*s2 = {:.4})", arm.det(&q), 1.0 * 0.5 * q[1].sin());
    let rates = arm.joint_rates(&q, &Vector2::new(1.0, 0.0));
    println!("joint rates for the tip moving along X at 1 m/s: {:.4?}", rates.map(|r| r.transpose()));
}
