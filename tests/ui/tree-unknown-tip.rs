// A tip that is not a link of the file: the error is at that tip's string, with a hint; the
// robot's uses add none (its frames are as written, its joints those of the other tips).
jacobian::robot! {
    pub struct Solo;
    urdf: "../../../../tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOT"];
    floating_base;
}

fn main() {
    let _ = (Solo::FRAMES, Solo::<f64>::new().frame_jacobians(&jacobian::nalgebra::IsometryMatrix3::identity(), &[0.0; Solo::DOF]));
}
