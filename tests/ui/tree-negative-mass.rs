// A negative mass: one error naming the link, and the uses of the robot add none.
jacobian::robot! {
    pub struct Biped;
    urdf: "../../../../tests/ui/urdf/bad-mass.urdf", base: "body";
    tips: [left = "foot1", right = "foot2"];
}

fn main() {
    let _ = Biped::new().gravity_torques(&[0.0; 2], &jacobian::nalgebra::Vector3::new(0.0, 0.0, -9.81));
}
