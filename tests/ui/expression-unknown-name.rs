jacobian::robot! {
    pub struct Planar;
    params: l1, l2;
    joints: [th1, th2];
    forward: [px = l1*cos(th1) + l3*cos(th1 + th2),
              py = l1*sin(th1) + l2*sin(th1 + th3)];
}

fn main() {
    // One error per mistake: the uses of the robot add none.
    let arm = Planar::new(0.5, 0.4);
    let _ = (arm.forward(&[0.1, 0.2]), arm.jacobian(&[0.1, 0.2]), arm.det(&[0.1, 0.2]));
}
