//! Dumps the `robot!` macro's tree kinematics for random configurations as JSON lines
//! (one line per robot and configuration), for `check.py` to compare against Pinocchio.
//!
//! Usage: `cargo run --release [-- out.jsonl]` (default `out.jsonl`), `N` configurations each.

use jacobian::nalgebra::{IsometryMatrix3, Matrix3, Rotation3, SMatrix, SVector, Translation3};
use std::f64::consts::PI;
use std::fmt::Write as _;
use std::io::Write as _;

const N: usize = 50;
const GRAVITY: [f64; 3] = [0.3, -0.2, -9.81];

jacobian::robot! {
    pub struct Solo;
    urdf: "../../tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"];
    floating_base;
}

jacobian::robot! {
    pub struct SoloFixed;
    urdf: "../../tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"];
}

jacobian::robot! {
    pub struct Anymal;
    urdf: "../../tests/trees/anymal_b.urdf", base: "base";
    tips: [lf = "LF_FOOT", rf = "RF_FOOT", lh = "LH_FOOT", rh = "RH_FOOT"];
    floating_base;
}

jacobian::robot! {
    pub struct Go1;
    urdf: "../../tests/trees/go1.urdf", base: "base";
    tips: [fr = "FR_foot", fl = "FL_foot", rr = "RR_foot", rl = "RL_foot"];
    floating_base;
}

jacobian::robot! {
    pub struct G1;
    urdf: "../../tests/trees/g1_29dof.urdf", base: "pelvis";
    tips: [left_foot = "left_ankle_roll_link", right_foot = "right_ankle_roll_link", left_hand = "left_rubber_hand", right_hand = "right_rubber_hand"];
    floating_base;
}

jacobian::robot! {
    pub struct Talos;
    urdf: "../../tests/trees/talos_reduced.urdf", base: "base_link";
    tips: [left_sole = "left_sole_link", right_sole = "right_sole_link", left_gripper = "gripper_left_base_link", right_gripper = "gripper_right_base_link"];
    floating_base;
}

jacobian::robot! {
    pub struct Baxter;
    urdf: "../../tests/trees/baxter.urdf", base: "base";
    tips: [left = "left_gripper", right = "right_gripper"];
}

jacobian::robot! {
    pub struct TiagoDual;
    urdf: "../../tests/trees/tiago_dual.urdf", base: "base_footprint";
    tips: [left_wheel = "wheel_left_link", right_wheel = "wheel_right_link", left_hand = "hand_left_grasping_frame", right_hand = "hand_right_grasping_frame"];
    floating_base;
}

jacobian::robot! {
    pub struct AnymalKinova;
    urdf: "../../tests/trees/anymal_kinova.urdf", base: "base";
    tips: [lf = "LF_FOOT", rf = "RF_FOOT", lh = "LH_FOOT", rh = "RH_FOOT", hand = "j2s6s200_end_effector"];
    floating_base;
}

/// SplitMix64.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.unit()
    }
}

/// A uniformly random rotation (Shoemake) and a translation in [-2, 2]^3.
fn random_base(rng: &mut Rng) -> IsometryMatrix3<f64> {
    let (u1, u2, u3) = (rng.unit(), rng.uniform(0.0, 2.0 * PI), rng.uniform(0.0, 2.0 * PI));
    let (a, b) = ((1.0 - u1).sqrt(), u1.sqrt());
    let (x, y, z, w) = (a * u2.sin(), a * u2.cos(), b * u3.sin(), b * u3.cos());
    let r = Matrix3::new(
        1.0 - 2.0 * (y * y + z * z), 2.0 * (x * y - z * w), 2.0 * (x * z + y * w),
        2.0 * (x * y + z * w), 1.0 - 2.0 * (x * x + z * z), 2.0 * (y * z - x * w),
        2.0 * (x * z - y * w), 2.0 * (y * z + x * w), 1.0 - 2.0 * (x * x + y * y),
    );
    let t = Translation3::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0));
    IsometryMatrix3::from_parts(t, Rotation3::from_matrix_unchecked(r))
}

fn num(s: &mut String, x: f64) {
    assert!(x.is_finite(), "non-finite output");
    write!(s, "{x:?}").unwrap();
}

fn list(s: &mut String, xs: impl IntoIterator<Item = f64>) {
    s.push('[');
    for (i, x) in xs.into_iter().enumerate() {
        if i > 0 {
            s.push(',');
        }
        num(s, x);
    }
    s.push(']');
}

/// Row-major nested list.
fn matrix<const R: usize, const C: usize>(s: &mut String, m: &SMatrix<f64, R, C>) {
    s.push('[');
    for r in 0..R {
        if r > 0 {
            s.push(',');
        }
        list(s, (0..C).map(|c| m[(r, c)]));
    }
    s.push(']');
}

/// {"R": row-major 3x3, "p": [x, y, z]}
fn pose(s: &mut String, p: &IsometryMatrix3<f64>) {
    s.push_str("{\"R\":");
    matrix(s, p.rotation.matrix());
    s.push_str(",\"p\":");
    list(s, p.translation.vector.iter().copied());
    s.push('}');
}

fn strings(s: &mut String, xs: &[&str]) {
    s.push('[');
    for (i, x) in xs.iter().enumerate() {
        if i > 0 {
            s.push(',');
        }
        write!(s, "\"{x}\"").unwrap();
    }
    s.push(']');
}

macro_rules! dump {
    ($out:ident, $rng:ident, $robot:ident, $name:literal, $urdf:literal, $base_link:literal, [$($tip:literal),*], floating = $floating:tt) => {{
        let robot = $robot::<f64>::new();
        let g = SVector::<f64, 3>::from(GRAVITY);
        for _ in 0..N {
            let q: [f64; $robot::DOF] = std::array::from_fn(|i| match $robot::JOINT_LIMITS[i] {
                Some((lo, hi)) => $rng.uniform(lo, hi),
                None => $rng.uniform(-PI, PI),
            });
            let base = if $floating { random_base(&mut $rng) } else { IsometryMatrix3::identity() };
            dump!(@call robot, base, q, $floating, frame_poses, poses);
            dump!(@call robot, base, q, $floating, frame_jacobians, jacs);
            dump!(@call robot, base, q, $floating, center_of_mass, com);
            dump!(@call robot, base, q, $floating, com_jacobian, jcom);
            dump!(@call robot, base, q, $floating, gravity_torques, tau, &g);
            let mut s = String::new();
            write!(s, "{{\"robot\":\"{}\",\"urdf\":\"{}\",\"floating\":{},\"joints\":", $name, $urdf, $floating).unwrap();
            strings(&mut s, &$robot::JOINTS);
            s.push_str(",\"frames\":");
            strings(&mut s, &$robot::FRAMES);
            write!(s, ",\"base_link\":\"{}\",\"tip_links\":", $base_link).unwrap();
            strings(&mut s, &[$($tip),*]);
            s.push_str(",\"q\":");
            list(&mut s, q.iter().copied());
            s.push_str(",\"base\":");
            pose(&mut s, &base);
            s.push_str(",\"poses\":[");
            for (k, p) in poses.iter().enumerate() {
                if k > 0 {
                    s.push(',');
                }
                pose(&mut s, p);
            }
            s.push_str("],\"jacobians\":[");
            for (k, j) in jacs.iter().enumerate() {
                if k > 0 {
                    s.push(',');
                }
                matrix(&mut s, j);
            }
            s.push_str("],\"com\":");
            list(&mut s, com.iter().copied());
            s.push_str(",\"com_jacobian\":");
            matrix(&mut s, &jcom);
            s.push_str(",\"gravity\":");
            list(&mut s, GRAVITY);
            s.push_str(",\"gravity_torques\":");
            list(&mut s, tau.iter().copied());
            s.push_str(",\"total_mass\":");
            num(&mut s, $robot::TOTAL_MASS);
            s.push('}');
            writeln!($out, "{s}").unwrap();
        }
    }};
    (@call $robot:ident, $base:ident, $q:ident, true, $method:ident, $o:ident $(, $extra:expr)*) => { let $o = $robot.$method(&$base, &$q $(, $extra)*); };
    (@call $robot:ident, $base:ident, $q:ident, false, $method:ident, $o:ident $(, $extra:expr)*) => { let $o = $robot.$method(&$q $(, $extra)*); };
}

fn main() {
    let path = std::env::args().nth(1).unwrap_or_else(|| "out.jsonl".into());
    let mut out = std::io::BufWriter::new(std::fs::File::create(&path).expect("output file"));
    let mut rng = Rng(20240607);
    dump!(out, rng, Solo, "solo12_floating", "../../tests/trees/solo12.urdf", "base_link", ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"], floating = true);
    dump!(out, rng, SoloFixed, "solo12_fixed", "../../tests/trees/solo12.urdf", "base_link", ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"], floating = false);
    dump!(out, rng, Anymal, "anymal_b", "../../tests/trees/anymal_b.urdf", "base", ["LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT"], floating = true);
    dump!(out, rng, Go1, "go1", "../../tests/trees/go1.urdf", "base", ["FR_foot", "FL_foot", "RR_foot", "RL_foot"], floating = true);
    dump!(out, rng, G1, "g1_29dof", "../../tests/trees/g1_29dof.urdf", "pelvis", ["left_ankle_roll_link", "right_ankle_roll_link", "left_rubber_hand", "right_rubber_hand"], floating = true);
    dump!(out, rng, Talos, "talos", "../../tests/trees/talos_reduced.urdf", "base_link", ["left_sole_link", "right_sole_link", "gripper_left_base_link", "gripper_right_base_link"], floating = true);
    dump!(out, rng, Baxter, "baxter_fixed", "../../tests/trees/baxter.urdf", "base", ["left_gripper", "right_gripper"], floating = false);
    dump!(out, rng, TiagoDual, "tiago_dual", "../../tests/trees/tiago_dual.urdf", "base_footprint", ["wheel_left_link", "wheel_right_link", "hand_left_grasping_frame", "hand_right_grasping_frame"], floating = true);
    dump!(out, rng, AnymalKinova, "anymal_kinova", "../../tests/trees/anymal_kinova.urdf", "base", ["LF_FOOT", "RF_FOOT", "LH_FOOT", "RH_FOOT", "j2s6s200_end_effector"], floating = true);
    out.flush().unwrap();
    eprintln!("wrote {path}");
}
