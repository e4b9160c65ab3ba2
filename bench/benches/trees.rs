//! Tree kinematics of five floating-base robots: the `robot!`-generated code against the `k`
//! crate here, and against Pinocchio's C++ library in `bench/trees/` (run that first, then
//! this, on the same machine; bench/trees/README.md has the commands and a measured run).
//!
//! For each robot and each of 256 configurations (joints uniform in their limits, continuous
//! joints in [-pi, pi], a uniformly random base pose) the bench times
//! - `limbs/ours`: `frame_jacobians` (the four tips' 6 x (6 + DOF) Jacobians in one call),
//! - `com_jac/ours`: `com_jacobian`,
//! - `gravity/ours`: `gravity_torques` (gravity (0, 0, -9.81), Pinocchio's default),
//! - `limbs/k`: k 0.32's tree from the same URDF: `set_origin` (the base pose),
//!   `set_joint_positions_unchecked`, `update_transforms`, then `k::jacobian` of each tip's
//!   `SerialChain::from_end`. k has no floating base: its Jacobians are the limb's joint
//!   columns only (6 x limb DOF each, in the world frame, which the base pose enters through
//!   the root's origin), not the six base columns.
//!
//! Each iteration is one call on the next of the 256 configurations, in turn. The
//! configurations are Pinocchio's harness's (`bench/trees/pinocchio_bench.cpp`): joint values
//! come from a SplitMix64 stream keyed by (joint name, sample index), the base pose from a
//! stream keyed by the sample index, so both sides draw the same numbers in their own joint
//! order. Before measuring, the bench prints checksums (sums of all entries over all 256
//! configurations, which the column order does not change) for comparing with the harness's,
//! and checks that k's Jacobians equal the matching columns of ours (1e-9).
//!
//! At the end it prints criterion's median for each benchmark, and our three methods and k's
//! limbs timed with the C++ harness's own statistic (`pass_ns`), in ns.

use std::f64::consts::PI;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::time::Duration;

use criterion::Criterion;
use jacobian::nalgebra::{
    IsometryMatrix3, Matrix3, Rotation3, SMatrix, SVector, Translation3, UnitQuaternion,
};

#[path = "robots/trees.rs"]
mod tree_robots;
use tree_robots::{Anymal, Go1, Solo, Talos, G1};

const N_CONF: usize = 256;
const SEED: u64 = 20240607;
const TIPS: usize = 4;

/// SplitMix64's output function.
fn mix(mut z: u64) -> u64 {
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

/// SplitMix64, as in the C++ harness.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        mix(self.0)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

fn fnv1a(s: &str) -> u64 {
    s.bytes().fold(0xcbf2_9ce4_8422_2325, |h, c| (h ^ c as u64).wrapping_mul(0x100_0000_01b3))
}

/// Joint `name`'s value in sample `k`, uniform in `limits` (or [-pi, pi]).
fn joint_value(name: &str, k: usize, limits: Option<(f64, f64)>) -> f64 {
    let (lo, hi) = limits.unwrap_or((-PI, PI));
    Rng(fnv1a(name) ^ mix(SEED.wrapping_add(k as u64))).uniform(lo, hi)
}

/// Sample `k`'s base pose: Shoemake's uniform rotation, a translation in [-2, 2]^3.
fn base_pose(k: usize) -> IsometryMatrix3<f64> {
    let mut r = Rng(mix(SEED.wrapping_add(k as u64)) ^ 0xBA5E_BA5E_BA5E_BA5E);
    let (u1, u2, u3) = (r.unit(), r.uniform(0.0, 2.0 * PI), r.uniform(0.0, 2.0 * PI));
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (x, y, z, w) = (a * u2.sin(), a * u2.cos(), b * u3.sin(), b * u3.cos());
    let p = [r.uniform(-2.0, 2.0), r.uniform(-2.0, 2.0), r.uniform(-2.0, 2.0)];
    #[rustfmt::skip]
    let rot = Matrix3::new(
        1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w),
        2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w),
        2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y),
    );
    IsometryMatrix3::from_parts(Translation3::new(p[0], p[1], p[2]), Rotation3::from_matrix_unchecked(rot))
}

/// k's tree with one serial chain per tip, and the 256 configurations in k's joint order.
struct KTree {
    tree: k::Chain<f64>,
    limbs: Vec<k::SerialChain<f64>>,
    /// For each limb, our column (6 + joint index) of each of its joints.
    columns: Vec<Vec<usize>>,
    positions: Vec<Vec<f64>>,
    /// The base poses in k's nalgebra (k 0.32 links an older nalgebra than ours).
    origins: Vec<k::nalgebra::Isometry3<f64>>,
}

fn urdf_path(file: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../tests/trees").join(file)
}

impl KTree {
    fn new(file: &str, tips: &[&str], joints: &[&str], qs: &[Vec<f64>], bases: &[IsometryMatrix3<f64>]) -> Self {
        let path = urdf_path(file);
        let tree = k::Chain::<f64>::from_urdf_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
        let ours = |name: &str| joints.iter().position(|j| *j == name);
        let names: Vec<String> = tree.iter_joints().map(|j| j.name.clone()).collect();
        let positions = qs
            .iter()
            .map(|q| names.iter().map(|n| ours(n).map_or(0.0, |i| q[i])).collect())
            .collect();
        let mut limbs = Vec::new();
        let mut columns = Vec::new();
        for tip in tips {
            let node = tree.find_link(tip).unwrap_or_else(|| panic!("{}: no link {tip}", path.display()));
            let limb = k::SerialChain::from_end(node);
            let cols = limb
                .iter_joints()
                .map(|j| 6 + ours(&j.name).unwrap_or_else(|| panic!("k's joint {} is not ours", j.name)))
                .collect();
            limbs.push(limb);
            columns.push(cols);
        }
        let origins = bases
            .iter()
            .map(|b| {
                let q = UnitQuaternion::from_rotation_matrix(&b.rotation);
                let (t, c) = (b.translation.vector, q.coords);
                k::nalgebra::Isometry3::from_parts(
                    k::nalgebra::Translation3::new(t.x, t.y, t.z),
                    k::nalgebra::UnitQuaternion::new_unchecked(k::nalgebra::Quaternion::new(c.w, c.x, c.y, c.z)),
                )
            })
            .collect();
        KTree { tree, limbs, columns, positions, origins }
    }

    fn jacobians(&self, i: usize) -> [k::nalgebra::DMatrix<f64>; TIPS] {
        self.tree.set_origin(self.origins[i]);
        self.tree.set_joint_positions_unchecked(&self.positions[i]);
        self.tree.update_transforms();
        std::array::from_fn(|t| k::jacobian(&self.limbs[t]))
    }
}

fn sum<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> f64 {
    m.iter().sum()
}

macro_rules! robot_bench {
    ($c:ident, $medians:ident, $passes:ident, $robot:ident, $name:literal, $file:literal, [$($tip:literal),*]) => {{
        const DOF: usize = $robot::DOF;
        let robot = $robot::<f64>::new();
        let g = SVector::<f64, 3>::new(0.0, 0.0, -9.81);
        let qs: Vec<[f64; DOF]> = (0..N_CONF)
            .map(|k| std::array::from_fn(|i| joint_value($robot::JOINTS[i], k, $robot::JOINT_LIMITS[i])))
            .collect();
        let bases: Vec<IsometryMatrix3<f64>> = (0..N_CONF).map(base_pose).collect();

        // Checksums, as the C++ harness prints them.
        let (mut c_limbs, mut c_com, mut c_g) = (0.0, 0.0, 0.0);
        for (q, b) in qs.iter().zip(&bases) {
            c_limbs += robot.frame_jacobians(b, q).iter().map(sum).sum::<f64>();
            c_com += sum(&robot.com_jacobian(b, q));
            c_g += robot.gravity_torques(b, q, &g).iter().sum::<f64>();
        }
        println!("{:<9} ours: 6+DOF {:>2}, checksums limbs {:.12e} com_jac {:.12e} gravity {:.12e}",
                 $name, 6 + DOF, c_limbs, c_com, c_g);

        // k against ours, column by column.
        let kt = KTree::new($file, &[$($tip),*], &$robot::JOINTS,
                            &qs.iter().map(|q| q.to_vec()).collect::<Vec<_>>(), &bases);
        let mut worst = 0.0f64;
        for (i, (q, b)) in qs.iter().zip(&bases).enumerate() {
            let ours = robot.frame_jacobians(b, q);
            for (t, jk) in kt.jacobians(i).iter().enumerate() {
                for (c, &col) in kt.columns[t].iter().enumerate() {
                    for r in 0..6 {
                        worst = worst.max((jk[(r, c)] - ours[t][(r, col)]).abs());
                    }
                }
            }
        }
        assert!(worst < 1e-9, "{}: k's Jacobians differ from ours by {worst:e}", $name);
        println!("{:<9} k: limb DOF {:?}, max |k - ours| over the limbs' joint columns {:.1e}",
                 $name, kt.columns.iter().map(Vec::len).collect::<Vec<_>>(), worst);

        let mut group = $c.benchmark_group(concat!("trees/", $name));
        let mut i = 0usize;
        group.bench_function("limbs/ours", |bch| bch.iter(|| {
            i = (i + 1) % N_CONF;
            robot.frame_jacobians(black_box(&bases[i]), black_box(&qs[i]))
        }));
        group.bench_function("limbs/k", |bch| bch.iter(|| {
            i = (i + 1) % N_CONF;
            kt.jacobians(black_box(i))
        }));
        group.bench_function("com_jac/ours", |bch| bch.iter(|| {
            i = (i + 1) % N_CONF;
            robot.com_jacobian(black_box(&bases[i]), black_box(&qs[i]))
        }));
        group.bench_function("gravity/ours", |bch| bch.iter(|| {
            i = (i + 1) % N_CONF;
            robot.gravity_torques(black_box(&bases[i]), black_box(&qs[i]), black_box(&g))
        }));
        group.finish();
        $medians.push($name);

        // The C++ harness's statistic on the same calls, each result left in memory as its
        // matrices are there (not under `cargo test --benches`).
        if std::env::args().any(|a| a == "--bench") {
            let limbs = pass_ns(|i| {
                let j = robot.frame_jacobians(black_box(&bases[i]), black_box(&qs[i]));
                black_box(&j);
            });
            let com = pass_ns(|i| {
                let j = robot.com_jacobian(black_box(&bases[i]), black_box(&qs[i]));
                black_box(&j);
            });
            let gravity = pass_ns(|i| {
                let t = robot.gravity_torques(black_box(&bases[i]), black_box(&qs[i]), black_box(&g));
                black_box(&t);
            });
            let k_limbs = pass_ns(|i| {
                black_box(kt.jacobians(black_box(i)));
            });
            $passes.push(($name, [limbs, com, gravity, k_limbs]));
        }
    }};
}

/// Rounds of passes over the configurations, as `time_ns` in `bench/trees/pinocchio_bench.cpp`.
const ROUNDS: usize = 7;
const PASSES: usize = 101;

/// What `time_ns` in the C++ harness measures, the same way: after one warm-up pass, `ROUNDS`
/// rounds of `PASSES` passes of `f` over the `N_CONF` configurations; a pass's time over
/// `N_CONF` is a sample, a round's value the median of its samples, the result the best
/// round [ns per call].
fn pass_ns(mut f: impl FnMut(usize)) -> f64 {
    (0..N_CONF).for_each(&mut f);
    let mut best = f64::INFINITY;
    for _ in 0..ROUNDS {
        let mut per: Vec<f64> = (0..PASSES)
            .map(|_| {
                let start = std::time::Instant::now();
                (0..N_CONF).for_each(&mut f);
                start.elapsed().as_secs_f64() * 1e9 / N_CONF as f64
            })
            .collect();
        per.sort_by(f64::total_cmp);
        best = best.min(per[PASSES / 2]);
    }
    best
}

/// Where criterion keeps its estimates: `$CRITERION_HOME`, else `criterion/` in the target
/// directory this binary was built into (`target/release/deps/trees-*`).
fn criterion_dir() -> PathBuf {
    if let Some(home) = std::env::var_os("CRITERION_HOME") {
        return home.into();
    }
    let exe = std::env::current_exe().expect("the bench binary knows its path");
    exe.ancestors().nth(3).expect("target/<profile>/deps").join("criterion")
}

fn median_ns(dir: &Path, robot: &str, id: &str) -> Option<f64> {
    let path = dir.join(format!("trees_{robot}")).join(id.replace('/', "_")).join("new/estimates.json");
    let v: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(path).ok()?).ok()?;
    v["median"]["point_estimate"].as_f64()
}

fn main() {
    let dir = criterion_dir();
    let mut c = Criterion::default()
        .output_directory(&dir)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2))
        .sample_size(30)
        .configure_from_args();
    // `TREES_PASSES_ONLY=1` (bench/trees/alternate.sh): only the C++ harness's statistic, with
    // criterion's benchmarks filtered out.
    let passes_only = std::env::var_os("TREES_PASSES_ONLY").is_some();
    if passes_only {
        c = c.with_filter("^$");
    }
    let mut robots: Vec<&str> = Vec::new();
    let mut passes: Vec<(&str, [f64; 4])> = Vec::new();
    robot_bench!(c, robots, passes, Solo, "solo12", "solo12.urdf", ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"]);
    robot_bench!(c, robots, passes, Anymal, "anymal_b", "anymal_b.urdf", ["LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"]);
    robot_bench!(c, robots, passes, Go1, "go1", "go1.urdf", ["FR_foot", "FL_foot", "RR_foot", "RL_foot"]);
    robot_bench!(c, robots, passes, Talos, "talos", "talos_reduced.urdf",
        ["left_sole_link", "right_sole_link", "gripper_left_base_link", "gripper_right_base_link"]);
    robot_bench!(c, robots, passes, G1, "g1_29dof", "g1_29dof.urdf",
        ["left_ankle_roll_link", "right_ankle_roll_link", "left_rubber_hand", "right_rubber_hand"]);
    c.final_summary();

    if std::env::args().any(|a| a == "--bench") && !passes_only {
        println!("\ncriterion medians [ns]");
        println!("{:<9} {:>12} {:>12} {:>12} {:>12}", "robot", "limbs/ours", "limbs/k", "com_jac/ours", "gravity/ours");
        for r in robots {
            let cell = |id| median_ns(&dir, r, id).map_or("-".to_string(), |t| format!("{t:.1}"));
            println!("{:<9} {:>12} {:>12} {:>12} {:>12}", r, cell("limbs/ours"), cell("limbs/k"),
                     cell("com_jac/ours"), cell("gravity/ours"));
        }
    }
    println!("\nours, the C++ harness's statistic (best of {ROUNDS} rounds of the median of {PASSES} passes) [ns]");
    println!("{:<9} {:>12} {:>12} {:>12} {:>12}", "robot", "limbs", "com_jac", "gravity", "k_limbs");
    for (r, [limbs, com, gravity, k_limbs]) in passes {
        println!("{r:<9} {limbs:>12.1} {com:>12.1} {gravity:>12.1} {k_limbs:>12.1}");
    }
}
