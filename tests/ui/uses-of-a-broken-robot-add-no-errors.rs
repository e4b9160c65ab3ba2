jacobian::robot! {
    pub struct TwoLink;
    convention: modified;
    params: l1, l2;
    links: [
        (alpha, a,   d, theta),
        (0,     0,   0, q1),
        (0,     l11, 0, q2),
    ];
    tool: (0, l2, 0, 0);
    task: [vx, vy] in base;
}

fn main() {
    let arm = TwoLink::new(1.0, 0.5);
    let q = [0.3, 1.1];
    let _ = arm.forward(&q);
    let _ = arm.jacobian(&q)[(0, 0)];
    let _ = arm.det(&q) + 1.0;
    let _ = arm.joint_rates(&q, &jacobian::nalgebra::Vector2::new(1.0, 0.0));
    let _ = arm.l1;
    // The constants and the other scalar type are there too.
    let _ = TwoLink::SYMBOLIC.to_string();
    let _: usize = TwoLink::DOF;
    let small = TwoLink::<f32>::new(1.0, 0.5);
    let _ = small.jacobian_tool(&[0.1, 0.2]);
    let _ = small.forward_jacobian_det(&[0.1, 0.2]).2;
    // Every scalar's constants, through the trait.
    use jacobian::RobotInfo;
    let _: usize = TwoLink::<f32>::DOF;
    let _ = TwoLink::<f32>::SYMBOLIC.to_string();
    let _ = TwoLink::<f32>::JOINT_LIMITS.len();
}
