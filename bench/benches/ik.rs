//! Inverse kinematics on TRAC-IK's protocol (Beeson and Ames 2015): for each arm, 10,000
//! poses from joint vectors drawn uniformly within the limits (continuous joints within one
//! turn), each solved from the middle of the limits, failures counted and timed; then the
//! same poses tracked, the seed at the answer plus up to 0.05 rad of noise per joint. k's
//! Jacobian solver runs on the first 1,000 of the same poses, at the same tolerances (1e-5 m,
//! 1e-5 rad) with 100 tries.
//!
//! Every answer is checked before anything is reported: the pose of each returned `q` is
//! computed again by k from the same URDF (an implementation this crate did not write), and
//! must be within the tolerances of the target; and every `q` is within the URDF's limits.
//!
//! Then the same protocol on one frame of each of four trees (`inverse_kinematics_<frame>`):
//! Baxter's left arm (a fixed torso), Solo-12's front-left foot and G1's left hand (floating
//! bases, held at a random pose per target) and TIAGo++'s left hand (a wheeled base, held, and
//! a lift the two arms share). Every joint of the tree is drawn, the target is the frame's
//! pose, and the seed is the middle of every joint's limits. k has no tree solver with a held
//! base; each answer is checked by k's forward kinematics of the whole tree, base included.
//!
//! A mean time is per pose, failures included, over the median of 3 runs through the poses (5
//! when tracking); k's is over one run.
//!
//! With `--features ik-geo` (which needs cmake, to build nlopt), the UR5's poses are also
//! solved by IK-Geo's analytic solver (every solution of each pose), for scale; its model is
//! read from the same URDF by k and checked against our forward kinematics first, and a pose
//! counts as solved when one of its solutions is within the limits and, by k, the tolerances.
//!
//! `cargo bench -p jacobian-bench --bench ik` prints the tables (release profile).

use std::path::Path;
use std::time::{Duration, Instant};

use jacobian::ik::{IkError, IkOptions, IkRobot, IkSolution};
use k::InverseKinematicsSolver;
use jacobian::nalgebra::{IsometryMatrix3, Rotation3, Translation3, Vector3};

jacobian::robot! {
    /// Universal Robots UR5, `world` to `ee_link`.
    pub struct Ur5;
    urdf: "../tests/corpus/ur5.urdf", base: "world", tip: "ee_link";
    generate: ;
}

jacobian::robot! {
    /// Franka Panda to its TCP.
    pub struct Panda;
    urdf: "../tests/corpus/panda.urdf", base: "panda_link0", tip: "panda_hand_tcp";
    generate: ;
}

jacobian::robot! {
    /// UFactory xArm7 to its end effector.
    pub struct Xarm7;
    urdf: "../tests/corpus/xarm7.urdf", base: "world", tip: "link_eef";
    generate: ;
}

jacobian::robot! {
    /// Kinova Gen3 (7 joints) to its end effector.
    pub struct Gen3;
    urdf: "../tests/corpus/kinova_gen3.urdf", base: "base_link", tip: "end_effector_link";
    generate: ;
}

jacobian::robot! {
    /// KUKA LBR iiwa 14 R820 to `tool0`.
    pub struct Iiwa14;
    urdf: "../tests/corpus/kuka_iiwa14.urdf", base: "base_link", tip: "tool0";
    generate: ;
}

jacobian::robot! {
    /// Unimation PUMA 560.
    pub struct Puma560;
    urdf: "../tests/corpus/puma560.urdf", base: "link1", tip: "link7";
    generate: ;
}

#[path = "robots/trees.rs"]
mod tree_robots;
use tree_robots::{Baxter, Solo, TiagoDual, G1};

const POSES: usize = 10_000;
const K_POSES: usize = 1_000;
const NOISE: f64 = 0.05;
/// Runs over the poses, of which the median run's time is reported (see [`rounds`]).
const COLD_ROUNDS: usize = 3;
const TRACKING_ROUNDS: usize = 5;

/// xorshift64*: the same poses on every run.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Each joint's (lower, upper), a continuous joint's one turn.
fn ranges<const N: usize>(limits: &[Option<(f64, f64)>]) -> [(f64, f64); N] {
    std::array::from_fn(|i| limits.get(i).copied().flatten().unwrap_or((-std::f64::consts::PI, std::f64::consts::PI)))
}

/// The joint of `file` whose child link is `tip`, for k (which finds nodes by joint).
fn joint_to(file: &str, tip: &str) -> String {
    let text = std::fs::read_to_string(file).unwrap_or_else(|e| panic!("{file}: {e}"));
    for block in text.split("<joint").skip(1) {
        let attr = |key: &str, within: &str| within.split(&format!("{key}=\"")).nth(1).and_then(|r| r.split('"').next()).map(str::to_string);
        let name = attr("name", block.split('>').next().unwrap_or(""));
        let child = block.split("<child").nth(1).and_then(|c| attr("link", c));
        if child.as_deref() == Some(tip) {
            return name.unwrap_or_default();
        }
    }
    panic!("{file}: no joint to {tip}")
}

fn k_arm(file: &str, tip: &str, dof: usize) -> k::SerialChain<f64> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
    let tree = k::Chain::<f64>::from_urdf_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let end = tree.find(&joint_to(path.to_str().unwrap_or_default(), tip)).unwrap_or_else(|| panic!("{file}: no end"));
    let arm = k::SerialChain::from_end(end);
    assert_eq!(arm.dof(), dof, "{file}");
    arm
}

fn to_k(p: &IsometryMatrix3<f64>) -> k::nalgebra::Isometry3<f64> {
    let t = p.translation.vector;
    let r = p.rotation.matrix();
    let m = k::nalgebra::Matrix3::new(r[(0, 0)], r[(0, 1)], r[(0, 2)], r[(1, 0)], r[(1, 1)], r[(1, 2)], r[(2, 0)], r[(2, 1)], r[(2, 2)]);
    let rotation = k::nalgebra::UnitQuaternion::from_rotation_matrix(&k::nalgebra::Rotation3::from_matrix_unchecked(m));
    k::nalgebra::Isometry3::from_parts(k::nalgebra::Translation3::new(t.x, t.y, t.z), rotation)
}

/// The distance [m] and angle [rad] between k's pose of `q` and `target`.
fn k_error(arm: &k::SerialChain<f64>, q: &[f64], target: &IsometryMatrix3<f64>) -> (f64, f64) {
    arm.set_joint_positions_unchecked(q);
    arm.update_transforms();
    let pose = arm.end_transform();
    let goal = to_k(target);
    let dp = (pose.translation.vector - goal.translation.vector).norm();
    (dp, pose.rotation.angle_to(&goal.rotation))
}

struct Row {
    name: &'static str,
    solved: usize,
    mean: Duration,
    tracking_solved: usize,
    tracking_mean: Duration,
    /// Mean iterations per tracked pose.
    tracking_iterations: f64,
    k_solved: usize,
    k_mean: Duration,
}

type ArmPoses<const N: usize> = ([(f64, f64); N], Rng, Vec<[f64; N]>, Vec<IsometryMatrix3<f64>>);

/// An arm's joint ranges, its poses' generator (to draw the tracking seeds with next), the
/// joint vectors drawn uniformly within the ranges and their poses.
fn arm_poses<R: jacobian::Kinematics<f64, N>, const N: usize>(name: &str, robot: &R, limits: &[Option<(f64, f64)>]) -> ArmPoses<N> {
    let range = ranges::<N>(limits);
    let mut rng = Rng(0x1234_5678_9abc_def1 ^ name.len() as u64);
    let goals: Vec<[f64; N]> = (0..POSES).map(|_| range.map(|(lo, hi)| lo + (hi - lo) * rng.uniform())).collect();
    let targets = goals.iter().map(|q| robot.forward(q)).collect();
    (range, rng, goals, targets)
}

fn run<R: IkRobot<f64, N> + jacobian::Kinematics<f64, N>, const N: usize>(name: &'static str, robot: &R, limits: &[Option<(f64, f64)>], file: &str, tip: &str) -> Row {
    let (range, mut rng, goals, targets) = arm_poses(name, robot, limits);
    let mid: [f64; N] = range.map(|(lo, hi)| 0.5 * (lo + hi));
    let options = IkOptions::default();
    let arm = k_arm(file, tip, N);
    let check = |q: &[f64; N], target: &IsometryMatrix3<f64>| {
        let (dp, angle) = k_error(&arm, q, target);
        assert!(dp <= 1.01e-5 && angle <= 1.01e-5, "{name}: k puts the answer {dp:e} m and {angle:e} rad from the target");
        for (i, (&x, &(lo, hi))) in q.iter().zip(&range).enumerate() {
            if limits.get(i).copied().flatten().is_some() {
                assert!(lo - 1e-12 <= x && x <= hi + 1e-12, "{name}: joint {i} at {x} outside [{lo}, {hi}]");
            }
        }
    };
    // Cold: from the middle of the limits.
    let (answers, mean) = rounds(COLD_ROUNDS, || targets.iter().map(|t| jacobian::ik::solve(robot, t, &mid, &options)).collect());
    let solved = answers.iter().filter(|a| a.is_ok()).count();
    for (a, t) in answers.iter().zip(&targets) {
        if let Ok(s) = a {
            check(&s.q, t);
        }
    }
    // Tracking: from the answer plus noise.
    let seeds: Vec<[f64; N]> = goals.iter().map(|q| q.map(|x| x + NOISE * (2.0 * rng.uniform() - 1.0))).collect();
    let (tracked, tracking_mean) = rounds(TRACKING_ROUNDS, || targets.iter().zip(&seeds).map(|(t, s)| jacobian::ik::solve(robot, t, s, &options)).collect());
    let tracking_solved = tracked.iter().filter(|a| a.is_ok()).count();
    let tracking_iterations = tracked.iter().map(iterations).sum::<usize>() as f64 / POSES as f64;
    for (a, t) in tracked.iter().zip(&targets) {
        if let Ok(s) = a {
            check(&s.q, t);
        }
    }
    // k's Jacobian solver on the first poses, from the same middle.
    let solver = k::JacobianIkSolver::new(1e-5, 1e-5, 0.5, 100);
    let mut k_solved = 0;
    let start = Instant::now();
    for t in targets.iter().take(K_POSES) {
        arm.set_joint_positions_unchecked(&mid);
        if solver.solve(&arm, &to_k(t)).is_ok() {
            k_solved += 1;
        }
    }
    let k_mean = start.elapsed() / K_POSES as u32;
    Row { name, solved, mean, tracking_solved, tracking_mean, tracking_iterations, k_solved, k_mean }
}

/// IK-Geo's analytic solver (Elias and Wen 2022; the `ik-geo` crate), for scale on the UR5:
/// every pose's whole set of solutions, built from the same URDF as ours.
#[cfg(feature = "ik-geo")]
mod analytic {
    use super::*;
    use ik_geo::nalgebra as geo;
    use ik_geo::robot::IKSolver;

    /// Our nalgebra's 3 x 3 matrix and 3-vector as IK-Geo's (another version of the crate).
    fn matrix(m: &jacobian::nalgebra::Matrix3<f64>) -> geo::Matrix3<f64> {
        geo::Matrix3::from_fn(|i, j| m[(i, j)])
    }

    fn vector(v: &jacobian::nalgebra::Vector3<f64>) -> geo::Vector3<f64> {
        geo::Vector3::new(v.x, v.y, v.z)
    }

    /// k's (a third version).
    fn k_vector(v: &k::nalgebra::Vector3<f64>) -> geo::Vector3<f64> {
        geo::Vector3::new(v.x, v.y, v.z)
    }

    /// The UR5 of `file` as IK-Geo's product of exponentials: each joint's axis `h_i` and the
    /// offsets `p_i` between the joints' origins at zero, read from k's chain of the URDF
    /// (not from our code); and the tool's rotation at zero, which IK-Geo's poses leave out.
    pub fn ur5(file: &str, tip: &str) -> (ik_geo::robot::Robot, geo::Matrix3<f64>) {
        let arm = k_arm(file, tip, 6);
        arm.set_joint_positions_unchecked(&[0.0; 6]);
        arm.update_transforms();
        let (mut h, mut p) = (geo::Matrix3x6::zeros(), geo::SMatrix::<f64, 3, 7>::zeros());
        let mut last = geo::Vector3::zeros();
        let movable = arm.iter().filter(|n| n.joint().is_movable());
        for (i, node) in movable.enumerate() {
            let pose = node.world_transform().unwrap_or_else(|| panic!("{file}: no transform"));
            let k::JointType::Rotational { axis } = node.joint().joint_type else { panic!("{file}: a joint that does not turn") };
            let (axis, origin) = (pose.rotation * axis.into_inner(), k_vector(&pose.translation.vector));
            h.set_column(i, &k_vector(&axis));
            p.set_column(i, &(origin - last));
            last = origin;
        }
        let end = arm.end_transform();
        p.set_column(6, &(k_vector(&end.translation.vector) - last));
        let r = end.rotation.to_rotation_matrix();
        let home = geo::Matrix3::from_fn(|i, j| r[(i, j)]);
        (ik_geo::robot::three_parallel_two_intersecting(h, p), home)
    }

    /// Panics unless IK-Geo's forward kinematics of `robot` is `forward` at each of `qs`.
    pub fn check_model(robot: &ik_geo::robot::Robot, home: &geo::Matrix3<f64>, qs: &[[f64; 6]], forward: &dyn Fn(&[f64; 6]) -> IsometryMatrix3<f64>) {
        for q in qs {
            let ((r, t), ours) = (robot.fk(q), forward(q));
            let rotation = r * home - matrix(ours.rotation.matrix());
            assert!(rotation.norm() < 1e-9 && (t - vector(&ours.translation.vector)).norm() < 1e-9, "IK-Geo's model of the UR5 is not the URDF's");
        }
    }

    /// How many of `targets` IK-Geo solves (a solution that is not a least-squares
    /// approximation, within `limits`, whose pose by k is within the tolerances), and its mean
    /// time per pose.
    pub fn solve_all(robot: &ik_geo::robot::Robot, home: &geo::Matrix3<f64>, targets: &[IsometryMatrix3<f64>], limits: &[(f64, f64); 6], k: &k::SerialChain<f64>) -> (usize, Duration) {
        let (answers, mean) = super::rounds_of(COLD_ROUNDS, targets.len(), || {
            targets
                .iter()
                .map(|t| robot.ik(matrix(t.rotation.matrix()) * home.transpose(), vector(&t.translation.vector)))
                .collect::<Vec<_>>()
        });
        let solved = answers
            .iter()
            .zip(targets)
            .filter(|(solutions, target)| {
                solutions.iter().any(|(q, least_squares)| {
                    let q: [f64; 6] = std::array::from_fn(|i| q[i]);
                    let within = q.iter().zip(limits).all(|(x, (lo, hi))| lo <= x && x <= hi);
                    let (dp, angle) = k_error(k, &q, target);
                    !least_squares && within && dp <= 1e-5 && angle <= 1e-5
                })
            })
            .count();
        (solved, mean)
    }
}

/// A tree frame's pose at (base, q).
type Forward<'a, const N: usize> = &'a dyn Fn(&IsometryMatrix3<f64>, &[f64; N]) -> IsometryMatrix3<f64>;
/// A tree frame's solver at (base, target, seed, options).
type Solve<'a, const N: usize> = &'a dyn Fn(&IsometryMatrix3<f64>, &IsometryMatrix3<f64>, &[f64; N], &IkOptions<f64>) -> Answer<N>;
type Answer<const N: usize> = Result<IkSolution<f64, N>, IkError<f64, N>>;

/// One frame of a tree: its forward kinematics and its solver, both given the base's pose
/// (which a fixed-base tree ignores).
struct TreeFrame<'a, const N: usize> {
    name: &'static str,
    file: &'static str,
    /// The frame's link.
    tip: &'static str,
    joints: &'a [&'static str; N],
    limits: &'a [Option<(f64, f64)>],
    floating: bool,
    forward: Forward<'a, N>,
    solve: Solve<'a, N>,
}

/// A random base pose (rotation by a vector in the unit ball times pi, translation in [-2, 2]^3).
fn random_base(rng: &mut Rng) -> IsometryMatrix3<f64> {
    let mut u = || 2.0 * rng.uniform() - 1.0;
    let axis = Vector3::new(u(), u(), u()) * std::f64::consts::PI / 3f64.sqrt();
    let t = Translation3::new(2.0 * u(), 2.0 * u(), 2.0 * u());
    IsometryMatrix3::from_parts(t, Rotation3::from_scaled_axis(axis))
}

/// k's forward kinematics of the whole tree, to check answers with.
struct KTree {
    tree: k::Chain<f64>,
    /// For each of k's joints, our column, if it is one of ours (else it stays at 0).
    ours: Vec<Option<usize>>,
    tip: String,
}

impl KTree {
    fn new(file: &str, tip: &str, joints: &[&str]) -> Self {
        let path = Path::new(env!("CARGO_MANIFEST_DIR")).join(file);
        let tree = k::Chain::<f64>::from_urdf_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let ours = tree.iter_joints().map(|j| joints.iter().position(|n| *n == j.name)).collect();
        assert!(tree.find_link(tip).is_some(), "{file}: k has no link {tip}");
        KTree { tree, ours, tip: tip.to_string() }
    }

    /// The distance [m] and angle [rad] between k's pose of the tip at (`base`, `q`) and `target`.
    fn error(&self, base: &IsometryMatrix3<f64>, q: &[f64], target: &IsometryMatrix3<f64>) -> (f64, f64) {
        let positions: Vec<f64> = self.ours.iter().map(|i| i.map_or(0.0, |i| q[i])).collect();
        self.tree.set_origin(to_k(base));
        self.tree.set_joint_positions_unchecked(&positions);
        self.tree.update_transforms();
        let node = self.tree.find_link(&self.tip).unwrap_or_else(|| panic!("no link {}", self.tip));
        let pose = node.world_transform().unwrap_or_else(|| panic!("k has no transform of {}", self.tip));
        let goal = to_k(target);
        ((pose.translation.vector - goal.translation.vector).norm(), pose.rotation.angle_to(&goal.rotation))
    }
}

fn run_tree<const N: usize>(f: &TreeFrame<N>) -> Row {
    let range = ranges::<N>(f.limits);
    let mid: [f64; N] = range.map(|(lo, hi)| 0.5 * (lo + hi));
    let mut rng = Rng(0x0fed_cba9_8765_4321 ^ f.name.len() as u64);
    let goals: Vec<[f64; N]> = (0..POSES).map(|_| range.map(|(lo, hi)| lo + (hi - lo) * rng.uniform())).collect();
    let bases: Vec<IsometryMatrix3<f64>> =
        (0..POSES).map(|_| if f.floating { random_base(&mut rng) } else { IsometryMatrix3::identity() }).collect();
    let targets: Vec<IsometryMatrix3<f64>> = goals.iter().zip(&bases).map(|(q, b)| (f.forward)(b, q)).collect();
    let options = IkOptions::default();
    let k = KTree::new(f.file, f.tip, f.joints);
    let check = |q: &[f64; N], base: &IsometryMatrix3<f64>, target: &IsometryMatrix3<f64>| {
        let (dp, angle) = k.error(base, q, target);
        assert!(dp <= 1.01e-5 && angle <= 1.01e-5, "{}: k puts the answer {dp:e} m and {angle:e} rad from the target", f.name);
        for (i, (&x, &(lo, hi))) in q.iter().zip(&range).enumerate() {
            if f.limits.get(i).copied().flatten().is_some() {
                assert!(lo - 1e-12 <= x && x <= hi + 1e-12, "{}: joint {i} at {x} outside [{lo}, {hi}]", f.name);
            }
        }
    };
    let timed = |count: usize, seeds: &dyn Fn(usize) -> [f64; N]| {
        let (answers, mean) = rounds(count, || (0..POSES).map(|i| (f.solve)(&bases[i], &targets[i], &seeds(i), &options)).collect());
        for (i, a) in answers.iter().enumerate() {
            if let Ok(s) = a {
                check(&s.q, &bases[i], &targets[i]);
            }
        }
        (answers, mean)
    };
    let (answers, mean) = timed(COLD_ROUNDS, &|_| mid);
    let solved = answers.iter().filter(|a| a.is_ok()).count();
    let seeds: Vec<[f64; N]> = goals.iter().map(|q| q.map(|x| x + NOISE * (2.0 * rng.uniform() - 1.0))).collect();
    let (tracked, tracking_mean) = timed(TRACKING_ROUNDS, &|i| seeds[i]);
    let tracking_solved = tracked.iter().filter(|a| a.is_ok()).count();
    let tracking_iterations = tracked.iter().map(iterations).sum::<usize>() as f64 / POSES as f64;
    Row { name: f.name, solved, mean, tracking_solved, tracking_mean, tracking_iterations, k_solved: 0, k_mean: Duration::ZERO }
}

/// The answers of `solve_all` (every pose once, the same answers each time: the solver is
/// deterministic) and the mean time per pose of its median run of `count`. One run alone
/// carries whatever the machine did meanwhile, and on these shared machines a first run
/// has been 10-40% slower than the next ones.
fn rounds<const N: usize>(count: usize, solve_all: impl FnMut() -> Vec<Answer<N>>) -> (Vec<Answer<N>>, Duration) {
    rounds_of(count, POSES, solve_all)
}

/// [`rounds`] of any solver's answers to `poses` poses.
fn rounds_of<A>(count: usize, poses: usize, mut solve_all: impl FnMut() -> Vec<A>) -> (Vec<A>, Duration) {
    let mut times = Vec::with_capacity(count);
    let mut answers = Vec::new();
    for _ in 0..count.max(1) {
        let start = Instant::now();
        let run = std::hint::black_box(solve_all());
        times.push(start.elapsed() / poses.max(1) as u32);
        // The last run's answers are freed here, outside the timing.
        answers = run;
    }
    times.sort();
    (answers, times[times.len() / 2])
}

fn iterations<const N: usize>(a: &Answer<N>) -> usize {
    match a {
        Ok(s) => s.iterations,
        Err(IkError::NotConverged(s)) => s.iterations,
        Err(_) => 0,
    }
}

fn percent(n: usize, of: usize) -> String {
    format!("{:.2}%", 100.0 * n as f64 / of as f64)
}

fn micros(d: Duration) -> String {
    format!("{:.2} us", d.as_secs_f64() * 1e6)
}

// `IkError::NotConverged` carries the best answer found, as the solver returns it.
#[allow(clippy::result_large_err)]
fn main() {
    if std::env::args().any(|a| a == "--list") {
        println!("ik: bench");
        return;
    }
    let rows = [
        run("UR5", &Ur5::new(), &Ur5::JOINT_LIMITS, "../tests/corpus/ur5.urdf", "ee_link"),
        run("Panda", &Panda::new(), &Panda::JOINT_LIMITS, "../tests/corpus/panda.urdf", "panda_hand_tcp"),
        run("xArm7", &Xarm7::new(), &Xarm7::JOINT_LIMITS, "../tests/corpus/xarm7.urdf", "link_eef"),
        run("Kinova Gen3", &Gen3::new(), &Gen3::JOINT_LIMITS, "../tests/corpus/kinova_gen3.urdf", "end_effector_link"),
        run("KUKA iiwa 14", &Iiwa14::new(), &Iiwa14::JOINT_LIMITS, "../tests/corpus/kuka_iiwa14.urdf", "tool0"),
        run("PUMA 560", &Puma560::new(), &Puma560::JOINT_LIMITS, "../tests/corpus/puma560.urdf", "link7"),
    ];
    println!("| arm | solved from the middle ({POSES} poses) | mean time | tracking solved | tracking mean | tracking iterations | k solved ({K_POSES} poses) | k mean |");
    println!("|---|---:|---:|---:|---:|---:|---:|---:|");
    for r in rows {
        println!(
            "| {} | {} | {} | {} | {} | {:.2} | {} | {} |",
            r.name,
            percent(r.solved, POSES),
            micros(r.mean),
            percent(r.tracking_solved, POSES),
            micros(r.tracking_mean),
            r.tracking_iterations,
            percent(r.k_solved, K_POSES),
            micros(r.k_mean)
        );
    }
    #[cfg(feature = "ik-geo")]
    {
        let ur5 = Ur5::new();
        let (range, _, goals, targets) = arm_poses("UR5", &ur5, &Ur5::JOINT_LIMITS);
        let (geo, home) = analytic::ur5("../tests/corpus/ur5.urdf", "ee_link");
        // The model is k's reading of the URDF: its forward kinematics must be ours.
        analytic::check_model(&geo, &home, &goals[..100], &|q| ur5.forward(q));
        let (solved, mean) = analytic::solve_all(&geo, &home, &targets, &range, &k_arm("../tests/corpus/ur5.urdf", "ee_link", 6));
        println!();
        println!("IK-Geo (analytic: every solution of each pose) on the UR5's {POSES} poses: {} solved, {} mean", percent(solved, POSES), micros(mean));
    }
    let (baxter, solo, g1, tiago) = (Baxter::<f64>::new(), Solo::<f64>::new(), G1::<f64>::new(), TiagoDual::<f64>::new());
    let trees = [
        run_tree(&TreeFrame {
            name: "Baxter, left arm (of 14 joints)",
            file: "../tests/trees/baxter.urdf",
            tip: "left_gripper",
            joints: &Baxter::JOINTS,
            limits: &Baxter::JOINT_LIMITS,
            floating: false,
            forward: &|_, q| baxter.forward_left(q),
            solve: &|_, t, s, o| baxter.inverse_kinematics_left(t, s, o),
        }),
        run_tree(&TreeFrame {
            name: "Solo-12, front-left foot (of 12), floating",
            file: "../tests/trees/solo12.urdf",
            tip: "FL_FOOT",
            joints: &Solo::JOINTS,
            limits: &Solo::JOINT_LIMITS,
            floating: true,
            forward: &|b, q| solo.forward_fl(b, q),
            solve: &|b, t, s, o| solo.inverse_kinematics_fl(b, t, s, o),
        }),
        run_tree(&TreeFrame {
            name: "G1, left hand (of 29), floating",
            file: "../tests/trees/g1_29dof.urdf",
            tip: "left_rubber_hand",
            joints: &G1::JOINTS,
            limits: &G1::JOINT_LIMITS,
            floating: true,
            forward: &|b, q| g1.forward_left_hand(b, q),
            solve: &|b, t, s, o| g1.inverse_kinematics_left_hand(b, t, s, o),
        }),
        run_tree(&TreeFrame {
            name: "TIAGo++, left hand (of 15), wheeled base",
            file: "../tests/trees/tiago_dual.urdf",
            tip: "hand_left_grasping_frame",
            joints: &TiagoDual::JOINTS,
            limits: &TiagoDual::JOINT_LIMITS,
            floating: true,
            forward: &|b, q| tiago.forward_left_hand(b, q),
            solve: &|b, t, s, o| tiago.inverse_kinematics_left_hand(b, t, s, o),
        }),
    ];
    println!();
    println!("| tree frame | solved from the middle ({POSES} poses) | mean time | tracking solved | tracking mean | tracking iterations |");
    println!("|---|---:|---:|---:|---:|---:|");
    for r in trees {
        println!(
            "| {} | {} | {} | {} | {} | {:.2} |",
            r.name,
            percent(r.solved, POSES),
            micros(r.mean),
            percent(r.tracking_solved, POSES),
            micros(r.tracking_mean),
            r.tracking_iterations
        );
    }
}
