//! The trees that the benches time, shared by `benches/trees.rs` and `benches/ik.rs`: five
//! floating-base robots with four tips each, a dual arm and a mobile manipulator, read from
//! `tests/trees/`.
#![allow(dead_code)] // each includer uses some of them

jacobian::robot! {
    /// Solo-12, a quadruped: 3 joints a leg, floating base.
    pub struct Solo;
    urdf: "../tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"];
    floating_base;
}

jacobian::robot! {
    /// ANYbotics ANYmal B: 3 joints a leg, floating base.
    pub struct Anymal;
    urdf: "../tests/trees/anymal_b.urdf", base: "base";
    tips: [lf = "LF_FOOT", rf = "RF_FOOT", lh = "LH_FOOT", rh = "RH_FOOT"];
    floating_base;
}

jacobian::robot! {
    /// Unitree Go1: 3 joints a leg, floating base.
    pub struct Go1;
    urdf: "../tests/trees/go1.urdf", base: "base";
    tips: [fr = "FR_foot", fl = "FL_foot", rr = "RR_foot", rl = "RL_foot"];
    floating_base;
}

jacobian::robot! {
    /// PAL TALOS (reduced): legs, torso and arms to the grippers, floating base.
    pub struct Talos;
    urdf: "../tests/trees/talos_reduced.urdf", base: "base_link";
    tips: [left_sole = "left_sole_link", right_sole = "right_sole_link", left_gripper = "gripper_left_base_link", right_gripper = "gripper_right_base_link"];
    floating_base;
}

jacobian::robot! {
    /// Unitree G1 (29 joints), floating base: a hand is 3 waist joints and 7 arm joints away.
    pub struct G1;
    urdf: "../tests/trees/g1_29dof.urdf", base: "pelvis";
    tips: [left_foot = "left_ankle_roll_link", right_foot = "right_ankle_roll_link", left_hand = "left_rubber_hand", right_hand = "right_rubber_hand"];
    floating_base;
}

jacobian::robot! {
    /// Rethink Baxter: two 7-joint arms on a fixed torso.
    pub struct Baxter;
    urdf: "../tests/trees/baxter.urdf", base: "base";
    tips: [left = "left_gripper", right = "right_gripper"];
}

jacobian::robot! {
    /// PAL TIAGo++: a wheeled base, a lift and two 7-joint arms.
    pub struct TiagoDual;
    urdf: "../tests/trees/tiago_dual.urdf", base: "base_footprint";
    tips: [left_hand = "hand_left_grasping_frame", right_hand = "hand_right_grasping_frame"];
    floating_base;
}
