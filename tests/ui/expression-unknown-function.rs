jacobian::robot! {
    pub struct Gimbal;
    joints: [pan, tilt];
    forward: [ax = cosh(pan)*cos(tilt), ay = sin(pan)*cos(tilt)];
}

fn main() {
    let _ = Gimbal::new().jacobian(&[0.1, 0.2]);
}
