// A tip that is not below the base: the error names where the path up from it ends.
jacobian::robot! {
    pub struct Leg;
    urdf: "../../../../tests/trees/solo12.urdf", base: "FL_UPPER_LEG";
    tips: [foot = "FL_FOOT", other = "FR_FOOT"];
}

fn main() {}
