// Masses: one row per link, (mass, cx, cy, cz) numbers, the mass not negative.
jacobian::robot! {
    pub struct Arm;
    convention: modified;
    links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, 0.5, 0, q2)];
    masses: [(-1.0, 0, 0, 0), (2.0, 0.25, 0)];
}

jacobian::robot! {
    pub struct Short;
    convention: modified;
    links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, 0.5, 0, q2)];
    masses: [(1.0, 0, 0, 0)];
}

fn main() {
    let _ = Arm::<f64>::new().gravity_torques(&[0.0; 2], &jacobian::nalgebra::Vector3::new(0.0, 0.0, -9.81));
}
