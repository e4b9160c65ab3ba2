// A chain's method asked of a tree: the error lists a tree's optional methods.
jacobian::robot! {
    pub struct Solo;
    urdf: "../../../../tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT"];
    generate: frame_poses, hessian;
}

fn main() {}
