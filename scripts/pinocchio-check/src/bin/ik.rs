//! Dumps inverse-kinematics answers of the `robot!` solver for `ik_check.py` to verify with
//! Pinocchio: for each arm, poses from joint vectors drawn within the limits, solved from the
//! middle of the limits; one JSON line per solved pose with the URDF, the base and tip links,
//! the joint names, the answer `q` and the target as a 4 x 4 matrix.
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

fn main() {
    let file = std::env::args().nth(1).unwrap_or_else(|| "ik.jsonl".to_string());
    let mut out = String::new();
    dump(&mut out, &Ur5::new(), &Ur5::JOINT_LIMITS, Ur5::SYMBOLIC.joints, "../../tests/corpus/ur5.urdf", "world", "ee_link", 1);
    dump(&mut out, &Panda::new(), &Panda::JOINT_LIMITS, Panda::SYMBOLIC.joints, "../../tests/corpus/panda.urdf", "panda_link0", "panda_hand_tcp", 2);
    dump(&mut out, &Xarm7::new(), &Xarm7::JOINT_LIMITS, Xarm7::SYMBOLIC.joints, "../../tests/corpus/xarm7.urdf", "world", "link_eef", 3);
    dump(&mut out, &Gen3::new(), &Gen3::JOINT_LIMITS, Gen3::SYMBOLIC.joints, "../../tests/corpus/kinova_gen3.urdf", "base_link", "end_effector_link", 4);
    dump(&mut out, &Iiwa14::new(), &Iiwa14::JOINT_LIMITS, Iiwa14::SYMBOLIC.joints, "../../tests/corpus/kuka_iiwa14.urdf", "base_link", "tool0", 5);
    dump(&mut out, &Puma560::new(), &Puma560::JOINT_LIMITS, Puma560::SYMBOLIC.joints, "../../tests/corpus/puma560.urdf", "link1", "link7", 6);
    std::fs::File::create(&file).and_then(|mut f| f.write_all(out.as_bytes())).unwrap_or_else(|e| panic!("{file}: {e}"));
    println!("wrote {} answers to {file}", out.lines().count());
}
