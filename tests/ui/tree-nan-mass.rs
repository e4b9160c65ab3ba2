// A mass that is not a number.
jacobian::robot! {
    pub struct Biped;
    urdf: "../../../../tests/ui/urdf/nan-mass.urdf", base: "body";
    tips: [left = "foot1", right = "foot2"];
}

fn main() {}
