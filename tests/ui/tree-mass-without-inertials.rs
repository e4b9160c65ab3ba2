// The mass properties asked for from a file without <inertial>: the error is at the method
// named in `generate:`.
jacobian::robot! {
    pub struct Solo;
    urdf: "../../../../tests/corpus/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT"];
    generate: frame_jacobians, com_jacobian;
}

fn main() {}
