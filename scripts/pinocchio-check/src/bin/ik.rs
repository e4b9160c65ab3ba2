//! Dumps inverse-kinematics answers of the `robot!` solver for `ik_check.py` to verify with
//! Pinocchio: for each arm, poses from joint vectors drawn within the limits, solved from the
//! middle of the limits; one JSON line per solved pose with the URDF, the base and tip links,
//! the joint names, the answer `q` and the target as a 4 x 4 matrix.
//!
//! Trees too: each frame of Baxter's two arms, Solo-12's four feet (floating base), the G1
//! humanoid's feet and hands (floating) and TIAGo's two hands (a wheeled base, floating),
//! solved by `inverse_kinematics_<frame>`; their targets are written relative to the base
//! link, which is what Pinocchio's fixed-root model of the same file gives.
//!
//! Usage: `cargo run --release --bin ik [-- ik.jsonl]` (default `ik.jsonl`).

use jacobian::ik::IkOptions;
use jacobian::nalgebra::IsometryMatrix3;
use std::fmt::Write as _;
use std::io::Write as _;

const POSES: usize = 200;

jacobian::robot! { pub struct Ur5; urdf: "../../tests/corpus/ur5.urdf", base: "world", tip: "ee_link"; generate: ; }
jacobian::robot! { pub struct Panda; urdf: "../../tests/corpus/panda.urdf", base: "panda_link0", tip: "panda_hand_tcp"; generate: ; }
jacobian::robot! { pub struct Xarm7; urdf: "../../tests/corpus/xarm7.urdf", base: "world", tip: "link_eef"; generate: ; }
jacobian::robot! { pub struct Gen3; urdf: "../../tests/corpus/kinova_gen3.urdf", base: "base_link", tip: "end_effector_link"; generate: ; }
jacobian::robot! { pub struct Iiwa14; urdf: "../../tests/corpus/kuka_iiwa14.urdf", base: "base_link", tip: "tool0"; generate: ; }
jacobian::robot! { pub struct Puma560; urdf: "../../tests/corpus/puma560.urdf", base: "link1", tip: "link7"; generate: ; }

jacobian::robot! { pub struct Baxter; urdf: "../../tests/trees/baxter.urdf", base: "base"; tips: [left = "left_gripper", right = "right_gripper"]; }
jacobian::robot! { pub struct Solo; urdf: "../../tests/trees/solo12.urdf", base: "base_link"; tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"]; floating_base; }
jacobian::robot! {
    pub struct G1;
    urdf: "../../tests/trees/g1_29dof.urdf", base: "pelvis";
    tips: [left_foot = "left_ankle_roll_link", right_foot = "right_ankle_roll_link", left_hand = "left_rubber_hand", right_hand = "right_rubber_hand"];
    floating_base;
}
jacobian::robot! {
    pub struct TiagoDual;
    urdf: "../../tests/trees/tiago_dual.urdf", base: "base_footprint";
    tips: [left_hand = "hand_left_grasping_frame", right_hand = "hand_right_grasping_frame"];
    floating_base;
}

/// Poses per frame of a tree.
const TREE_POSES: usize = 50;

struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

fn matrix(p: &IsometryMatrix3<f64>) -> String {
    let m = p.to_homogeneous();
    let rows: Vec<String> = (0..4).map(|r| format!("[{}]", (0..4).map(|c| format!("{:e}", m[(r, c)])).collect::<Vec<_>>().join(", "))).collect();
    format!("[{}]", rows.join(", "))
}

#[allow(clippy::too_many_arguments)]
fn dump<R, const N: usize>(out: &mut String, robot: &R, limits: &[Option<(f64, f64)>], joints: &[&str], urdf: &str, base: &str, tip: &str, seed: u64)
where
    R: jacobian::ik::IkRobot<f64, N> + jacobian::Kinematics<f64, N>,
{
    let range: [(f64, f64); N] = std::array::from_fn(|i| limits.get(i).copied().flatten().unwrap_or((-std::f64::consts::PI, std::f64::consts::PI)));
    let mid = range.map(|(lo, hi)| 0.5 * (lo + hi));
    let mut rng = Rng(seed);
    let path = std::fs::canonicalize(urdf).unwrap_or_else(|e| panic!("{urdf}: {e}"));
    for _ in 0..POSES {
        let goal = range.map(|(lo, hi)| lo + (hi - lo) * rng.uniform());
        let target = robot.forward(&goal);
        let Ok(solution) = jacobian::ik::solve(robot, &target, &mid, &IkOptions::default()) else { continue };
        let q = solution.q.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(", ");
        let names = joints.iter().map(|j| format!("\"{j}\"")).collect::<Vec<_>>().join(", ");
        let _ = writeln!(out, "{{\"urdf\": \"{}\", \"base\": \"{base}\", \"tip\": \"{tip}\", \"joints\": [{names}], \"q\": [{q}], \"target\": {}}}", path.display(), matrix(&target));
    }
}

/// One frame of a tree: its pose at `q` (in the world for a floating base, whose pose is
/// given) and the solver of that frame's pose from a seed.
type FrameOf<'a, const N: usize> = (
    &'a str,
    &'a dyn Fn(&IsometryMatrix3<f64>, &[f64; N]) -> IsometryMatrix3<f64>,
    &'a dyn Fn(&IsometryMatrix3<f64>, &IsometryMatrix3<f64>, &[f64; N]) -> Option<[f64; N]>,
);

/// A tree's frames, each solved from the middle of the limits (the other limbs' joints stay
/// there) for targets from joint vectors drawn within the limits; the base pose is random
/// for a floating base, and the target is written relative to the base link.
#[allow(clippy::too_many_arguments)]
fn dump_tree<const N: usize>(out: &mut String, limits: &[Option<(f64, f64)>; N], joints: &[&str; N], urdf: &str, base: &str, floating: bool, frames: &[FrameOf<'_, N>], seed: u64) {
    let range: [(f64, f64); N] = std::array::from_fn(|i| limits[i].unwrap_or((-std::f64::consts::PI, std::f64::consts::PI)));
    let mid = range.map(|(lo, hi)| 0.5 * (lo + hi));
    let mut rng = Rng(seed);
    let path = std::fs::canonicalize(urdf).unwrap_or_else(|e| panic!("{urdf}: {e}"));
    let names = joints.iter().map(|j| format!("\"{j}\"")).collect::<Vec<_>>().join(", ");
    for (tip, forward, solve) in frames {
        for _ in 0..TREE_POSES {
            let goal = range.map(|(lo, hi)| lo + (hi - lo) * rng.uniform());
            let world = if floating {
                let axis = jacobian::nalgebra::Vector3::new(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform() - 0.5);
                let t = jacobian::nalgebra::Translation3::new(rng.uniform() - 0.5, rng.uniform() - 0.5, rng.uniform());
                IsometryMatrix3::from_parts(t, jacobian::nalgebra::Rotation3::new(axis * 3.0))
            } else {
                IsometryMatrix3::identity()
            };
            let target = forward(&world, &goal);
            let Some(q) = solve(&world, &target, &mid) else { continue };
            let q = q.iter().map(|x| format!("{x:e}")).collect::<Vec<_>>().join(", ");
            let _ = writeln!(out, "{{\"urdf\": \"{}\", \"base\": \"{base}\", \"tip\": \"{tip}\", \"joints\": [{names}], \"q\": [{q}], \"target\": {}}}", path.display(), matrix(&(world.inverse() * target)));
        }
    }
}

/// The trees' frames, each through its generated `forward_<frame>` and `inverse_kinematics_<frame>`.
fn dump_trees(out: &mut String) {
    let o = IkOptions::default();
    let (b, s, g, t) = (Baxter::new(), Solo::new(), G1::new(), TiagoDual::new());
    macro_rules! fixed {
        ($r:ident, $tip:literal, $fwd:ident, $ik:ident) => {
            ($tip, &|_: &IsometryMatrix3<f64>, q: &_| $r.$fwd(q), &|_: &IsometryMatrix3<f64>, x: &IsometryMatrix3<f64>, q: &_| $r.$ik(x, q, &o).ok().map(|a| a.q))
        };
    }
    macro_rules! floating {
        ($r:ident, $tip:literal, $fwd:ident, $ik:ident) => {
            ($tip, &|w: &IsometryMatrix3<f64>, q: &_| $r.$fwd(w, q), &|w: &IsometryMatrix3<f64>, x: &IsometryMatrix3<f64>, q: &_| $r.$ik(w, x, q, &o).ok().map(|a| a.q))
        };
    }
    let baxter: [FrameOf<'_, { Baxter::DOF }>; 2] = [fixed!(b, "left_gripper", forward_left, inverse_kinematics_left), fixed!(b, "right_gripper", forward_right, inverse_kinematics_right)];
    dump_tree(out, &Baxter::JOINT_LIMITS, &Baxter::JOINTS, "../../tests/trees/baxter.urdf", "base", false, &baxter, 7);
    let solo: [FrameOf<'_, { Solo::DOF }>; 4] = [
        floating!(s, "FL_FOOT", forward_fl, inverse_kinematics_fl),
        floating!(s, "FR_FOOT", forward_fr, inverse_kinematics_fr),
        floating!(s, "HL_FOOT", forward_hl, inverse_kinematics_hl),
        floating!(s, "HR_FOOT", forward_hr, inverse_kinematics_hr),
    ];
    dump_tree(out, &Solo::JOINT_LIMITS, &Solo::JOINTS, "../../tests/trees/solo12.urdf", "base_link", true, &solo, 8);
    let g1: [FrameOf<'_, { G1::DOF }>; 4] = [
        floating!(g, "left_ankle_roll_link", forward_left_foot, inverse_kinematics_left_foot),
        floating!(g, "right_ankle_roll_link", forward_right_foot, inverse_kinematics_right_foot),
        floating!(g, "left_rubber_hand", forward_left_hand, inverse_kinematics_left_hand),
        floating!(g, "right_rubber_hand", forward_right_hand, inverse_kinematics_right_hand),
    ];
    dump_tree(out, &G1::JOINT_LIMITS, &G1::JOINTS, "../../tests/trees/g1_29dof.urdf", "pelvis", true, &g1, 9);
    let tiago: [FrameOf<'_, { TiagoDual::DOF }>; 2] = [
        floating!(t, "hand_left_grasping_frame", forward_left_hand, inverse_kinematics_left_hand),
        floating!(t, "hand_right_grasping_frame", forward_right_hand, inverse_kinematics_right_hand),
    ];
    dump_tree(out, &TiagoDual::JOINT_LIMITS, &TiagoDual::JOINTS, "../../tests/trees/tiago_dual.urdf", "base_footprint", true, &tiago, 10);
}

fn main() {
    let file = std::env::args().nth(1).unwrap_or_else(|| "ik.jsonl".to_string());
    let mut out = String::new();
    dump(&mut out, &Ur5::new(), &Ur5::JOINT_LIMITS, Ur5::SYMBOLIC.joints, "../../tests/corpus/ur5.urdf", "world", "ee_link", 1);
    dump(&mut out, &Panda::new(), &Panda::JOINT_LIMITS, Panda::SYMBOLIC.joints, "../../tests/corpus/panda.urdf", "panda_link0", "panda_hand_tcp", 2);
    dump(&mut out, &Xarm7::new(), &Xarm7::JOINT_LIMITS, Xarm7::SYMBOLIC.joints, "../../tests/corpus/xarm7.urdf", "world", "link_eef", 3);
    dump(&mut out, &Gen3::new(), &Gen3::JOINT_LIMITS, Gen3::SYMBOLIC.joints, "../../tests/corpus/kinova_gen3.urdf", "base_link", "end_effector_link", 4);
    dump(&mut out, &Iiwa14::new(), &Iiwa14::JOINT_LIMITS, Iiwa14::SYMBOLIC.joints, "../../tests/corpus/kuka_iiwa14.urdf", "base_link", "tool0", 5);
    dump(&mut out, &Puma560::new(), &Puma560::JOINT_LIMITS, Puma560::SYMBOLIC.joints, "../../tests/corpus/puma560.urdf", "link1", "link7", 6);
    dump_trees(&mut out);
    std::fs::File::create(&file).and_then(|mut f| f.write_all(out.as_bytes())).unwrap_or_else(|e| panic!("{file}: {e}"));
    println!("wrote {} answers to {file}", out.lines().count());
}
