// `floating_base` on a chain, and `tips:` beside `tip`: each is an error of its own.
jacobian::robot! {
    pub struct Arm;
    urdf: "../../../../tests/urdf/ur5.urdf", base: "base_link", tip: "tool0";
    floating_base;
}

jacobian::robot! {
    pub struct Both;
    urdf: "../../../../tests/urdf/ur5.urdf", base: "base_link", tip: "tool0";
    tips: [hand = "tool0"];
}

fn main() {}
