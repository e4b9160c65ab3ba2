//! The two benchmarked robots three ways: the `robot!`-generated code from the gallery, the
//! runtime's numeric `DhChain`, and the `k` crate built from a URDF written from the same DH
//! table; and the check that all three compute the same kinematics.
//!
//! Shared by `benches/kinematics.rs` (which checks agreement before it measures anything)
//! and `tests/agreement.rs`.
#![allow(dead_code)] // each includer uses a different part

pub mod symforce;

use std::f64::consts::{FRAC_PI_2, PI};
use std::path::Path;

use jacobian::nalgebra::{Matrix4, SMatrix, SVector};
use jacobian::{Convention, DhChain, DhLink, Joint};
use jacobian_suite::{Panda, Puma560Numeric};

/// One robot three ways.
pub struct Robot<G, const N: usize> {
    pub generated: G,
    pub chain: DhChain<f64, N>,
    pub k: k::SerialChain<f64>,
}

fn revolute(alpha: f64, a: f64, d: f64) -> DhLink<f64> {
    DhLink { alpha, a, d, theta: 0.0, joint: Joint::Revolute }
}

/// What the benchmarks call on a generated robot; the methods are inherent, this names them
/// for generic code (static dispatch to the same inlined bodies).
pub trait Generated<const N: usize>: jacobian::Kinematics<f64, N> {
    /// The base Jacobian from the caller's (sin q_i, cos q_i).
    fn jacobian_sin_cos(&self, q: &[f64; N], sin_cos: &[(f64, f64); N]) -> SMatrix<f64, 6, N>;
    /// J_dot qd, the tool's velocity-product acceleration.
    fn jacobian_dot_qd(&self, q: &[f64; N], qd: &[f64; N]) -> jacobian::nalgebra::SVector<f64, 6>;
}

impl Generated<6> for Puma560Numeric {
    fn jacobian_sin_cos(&self, q: &[f64; 6], sin_cos: &[(f64, f64); 6]) -> SMatrix<f64, 6, 6> {
        Puma560Numeric::jacobian_sin_cos(self, q, sin_cos)
    }
    fn jacobian_dot_qd(&self, q: &[f64; 6], qd: &[f64; 6]) -> jacobian::nalgebra::SVector<f64, 6> {
        Puma560Numeric::jacobian_dot_qd(self, q, qd)
    }
}

impl Generated<7> for Panda {
    fn jacobian_sin_cos(&self, q: &[f64; 7], sin_cos: &[(f64, f64); 7]) -> SMatrix<f64, 6, 7> {
        Panda::jacobian_sin_cos(self, q, sin_cos)
    }
    fn jacobian_dot_qd(&self, q: &[f64; 7], qd: &[f64; 7]) -> jacobian::nalgebra::SVector<f64, 6> {
        Panda::jacobian_dot_qd(self, q, qd)
    }
}

/// A serial chain from `urdf/<file>`, from its root to the joint named `end`.
fn k_chain(file: &str, end: &str, dof: usize) -> k::SerialChain<f64> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("urdf").join(file);
    let tree = k::Chain::<f64>::from_urdf_file(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()));
    let end = tree.find(end).unwrap_or_else(|| panic!("{}: no joint {end}", path.display()));
    let arm = k::SerialChain::from_end(end);
    assert_eq!(arm.dof(), dof, "{}: wrong number of movable joints", path.display());
    arm
}

/// The PUMA 560 with Craig's numbers (a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318);
/// the tool frame is frame {6}.
pub fn puma560() -> Robot<Puma560Numeric, 6> {
    let chain = DhChain::new(
        Convention::Modified,
        [
            revolute(0.0, 0.0, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.0),
            revolute(0.0, 0.4318, 0.15005),
            revolute(-FRAC_PI_2, 0.0203, 0.4318),
            revolute(FRAC_PI_2, 0.0, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.0),
        ],
    );
    Robot { generated: Puma560Numeric::new(), chain, k: k_chain("puma560.urdf", "joint6", 6) }
}

/// The Panda to its flange, Franka's published (Craig) parameters.
pub fn panda() -> Robot<Panda, 7> {
    let chain = DhChain::new(
        Convention::Modified,
        [
            revolute(0.0, 0.0, 0.333),
            revolute(-FRAC_PI_2, 0.0, 0.0),
            revolute(FRAC_PI_2, 0.0, 0.316),
            revolute(FRAC_PI_2, 0.0825, 0.0),
            revolute(-FRAC_PI_2, -0.0825, 0.384),
            revolute(FRAC_PI_2, 0.0, 0.0),
            revolute(FRAC_PI_2, 0.088, 0.0),
        ],
    )
    .with_tool(jacobian::nalgebra::IsometryMatrix3::translation(0.0, 0.0, 0.107));
    Robot { generated: Panda::new(), chain, k: k_chain("panda.urdf", "flange", 7) }
}

/// k's pose of the chain's end in its root, at the joint positions last set, as a 4x4
/// homogeneous matrix of our nalgebra (k links its own, older one).
pub fn k_pose(arm: &k::SerialChain<f64>) -> Matrix4<f64> {
    Matrix4::from_column_slice(arm.end_transform().to_homogeneous().as_slice())
}

/// k's 6xN Jacobian of the end's origin in the root frame, rows (v, w), converted from
/// k's heap `DMatrix` to a fixed-size matrix of our nalgebra.
pub fn k_jacobian<const N: usize>(arm: &k::SerialChain<f64>) -> SMatrix<f64, 6, N> {
    let j = k::jacobian(arm);
    assert_eq!(j.shape(), (6, N));
    SMatrix::from_column_slice(j.as_slice())
}

/// xorshift64*: the same configurations on every run, without a dependency.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        lo + (hi - lo) * ((x >> 11) as f64 / (1u64 << 53) as f64)
    }

    pub fn joints<const N: usize>(&mut self) -> [f64; N] {
        std::array::from_fn(|_| self.uniform(-PI, PI))
    }
}

/// The largest differences between the three implementations over a set of configurations.
#[derive(Debug, Default)]
pub struct Disagreement {
    /// max |pose entry| difference, generated vs chain and generated vs k.
    pub pose: [f64; 2],
    /// max |Jacobian entry| difference, generated vs chain and generated vs k.
    pub jacobian: [f64; 2],
}

impl Disagreement {
    pub fn worst(&self) -> f64 {
        self.pose.iter().chain(&self.jacobian).fold(0.0, |a, &b| a.max(b))
    }
}

/// How far the three disagree on the pose and the base Jacobian of the tool point.
pub fn disagreement<G, const N: usize>(robot: &Robot<G, N>, configs: usize, seed: u64) -> Disagreement
where
    G: jacobian::Kinematics<f64, N>,
{
    let mut rng = Rng::new(seed);
    let mut worst = Disagreement::default();
    for _ in 0..configs {
        let q: [f64; N] = rng.joints();
        robot.k.set_joint_positions_unchecked(&q);
        let generated = robot.generated.forward(&q).to_homogeneous();
        let chain = robot.chain.forward(&q).to_homogeneous();
        worst.pose[0] = worst.pose[0].max((generated - chain).amax());
        worst.pose[1] = worst.pose[1].max((generated - k_pose(&robot.k)).amax());
        let generated = robot.generated.jacobian(&q);
        worst.jacobian[0] = worst.jacobian[0].max((generated - robot.chain.jacobian(&q)).amax());
        worst.jacobian[1] = worst.jacobian[1].max((generated - k_jacobian::<N>(&robot.k)).amax());
    }
    worst
}

/// The largest entry difference between `ours` and `peer` over `configs` random
/// configurations (SymForce's Jacobians against the generated ones).
pub fn peer_disagreement<const N: usize>(
    ours: impl Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
    peer: impl Fn(&[f64; N]) -> SMatrix<f64, 6, N>,
    configs: usize,
    seed: u64,
) -> f64 {
    let mut rng = Rng::new(seed);
    (0..configs).map(|_| rng.joints::<N>()).map(|q| (ours(&q) - peer(&q)).amax()).fold(0.0, f64::max)
}

/// The PUMA's square task three ways at one configuration: det and the joint rates for `v`.
pub struct SquareTask {
    /// det J: generated (factored closed form), chain, k (nalgebra's LU of their Jacobians).
    pub det: [f64; 3],
    /// J^-1 v: generated, chain, k; `None` where one calls the configuration singular.
    pub rates: [Option<SVector<f64, 6>>; 3],
}

pub fn square_task(robot: &Robot<Puma560Numeric, 6>, q: &[f64; 6], v: &SVector<f64, 6>) -> SquareTask {
    robot.k.set_joint_positions_unchecked(q);
    let (jc, jk) = (robot.chain.jacobian(q), k_jacobian::<6>(&robot.k));
    SquareTask {
        det: [robot.generated.det(q), jc.determinant(), jk.determinant()],
        rates: [robot.generated.joint_rates(q, v), jc.lu().solve(v), jk.lu().solve(v)],
    }
}
