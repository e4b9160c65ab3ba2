// A named frame on link frame {7} of a six-row table, one written as a DH row, and one that
// would clash with a chain method: one error each, at its own token; the uses of the robot
// (its other frames and masses) add none.
jacobian::robot! {
    pub struct Arm;
    convention: modified;
    links: [
        (alpha, a, d, theta),
        (0, 0, 0, q1), (-90deg, 0, 0, q2), (0, 0.4, 0.1, q3), (-90deg, 0.02, 0.4, q4), (90deg, 0, 0, q5), (-90deg, 0, 0, q6),
    ];
    frames: [camera = 4 xyz(0.05, 0, 0.1), flange = 7 xyz(0, 0, 0.1), grip = 6 (0, 0, 0.1, 0), tool = 6 xyz(0, 0, 0.2)];
}

fn main() {
    let arm: Arm = Arm::new();
    let _ = (Arm::FRAMES, arm.frame_jacobians(&[0.0; 6]), arm.forward_camera(&[0.0; 6]));
}
