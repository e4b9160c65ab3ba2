// Two frames with one name: the error is at the second name.
jacobian::robot! {
    pub struct Solo;
    urdf: "../../../../tests/trees/solo12.urdf", base: "base_link";
    tips: [foot = "FL_FOOT", foot = "FR_FOOT"];
}

fn main() {}
