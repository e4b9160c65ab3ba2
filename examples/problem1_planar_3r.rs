//! The chapter's first problem: a planar 3R arm with
//!     px = l1 c1 + l2 c12 + l3 c123,  py = l1 s1 + l2 s12 + l3 s123,  phi = theta1 + theta2 + theta3.
//! Determine its Jacobian, find its singularities and interpret them.

use jacobian::nalgebra::Vector3;

jacobian::robot! {
    /// The planar 3R arm of problem 1, its forward kinematics as the problem prints them.
    pub struct Planar3R;
    params: l1, l2, l3;
    joints: [th1, th2, th3];
    forward: [px = l1*cos(th1) + l2*cos(th1 + th2) + l3*cos(th1 + th2 + th3),
              py = l1*sin(th1) + l2*sin(th1 + th2) + l3*sin(th1 + th2 + th3),
              phi = th1 + th2 + th3];
}

fn main() {
    let s = Planar3R::SYMBOLIC;
    let task = s.task.expect("three outputs of three joints");
    println!("Forward kinematics, as given:");
    for (name, e) in s.outputs.iter().zip(s.forward) {
        println!("  {name:>3} = {e}");
    }
    println!("\nJacobian of (px, py, phi), differentiated symbolically:");
    for (name, row) in s.outputs.iter().zip(s.jacobian) {
        println!("  {name:>3}: [{}]", row.join(", "));
    }
    println!("\ndet J = {}", task.det.unwrap_or("?"));
    for sing in task.singularities {
        println!("singular when {}", sing.condition);
    }

    // The interpretation, checked on numbers.
    let arm = Planar3R::new(1.0, 0.8, 0.3);
    let stretched = [0.4, 0.0, 0.7];
    let folded = [0.4, std::f64::consts::PI, 0.7];
    let j = arm.jacobian(&stretched);
    let rank = j.rank(1e-9);
    println!("\nAt theta2 = 0 (l1 = 1, l2 = 0.8, l3 = 0.3): det = {:.2e}, rank J = {rank}", arm.det(&stretched));
    println!("At theta2 = pi: det = {:.2e}; joint_rates returns {:?}", arm.det(&folded), arm.joint_rates(&folded, &Vector3::new(1.0, 0.0, 0.0)).map(|_| "Some"));
    // At theta2 = 0 links 1 and 2 are aligned: the point where link 3 is attached (joint 3)
    // cannot move along the line of links 1 and 2, for any joint rates.
    let direction = Vector3::new(stretched[0].cos(), stretched[0].sin(), 0.0);
    let reach: f64 = (0..3).map(|c| {
        // Velocity of joint 3's axis = tip velocity + wz x (p3 - tip); along the arm's line it is zero for each joint.
        let col = j.column(c);
        let phi = stretched.iter().sum::<f64>();
        let (lever_x, lever_y) = (-0.3 * phi.cos(), -0.3 * phi.sin());
        let vx = col[0] - col[2] * lever_y;
        let vy = col[1] + col[2] * lever_x;
        (vx * direction[0] + vy * direction[1]).abs()
    }).fold(0.0, f64::max);
    println!("Largest speed of joint 3 along the line of links 1-2 from any single joint: {reach:.1e} (zero: a direction is lost)");
    println!("\nInterpretation: det = l1*l2*s2 vanishes when theta2 = 0 (links 1 and 2 stretched out) or");
    println!("theta2 = pi (folded back). Joint 3's axis is then on the boundary of its reachable annulus");
    println!("(radius l1 + l2 or |l1 - l2|) and cannot move radially: workspace-boundary singularities.");
    println!("theta3 and l3 do not appear: the last joint only turns the tool, which it can always do.");
}
