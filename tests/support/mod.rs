//! Shared by the integration tests: a deterministic random source and the gallery's tables
//! rebuilt by hand as numeric chains (an independent path from the macro's parser and
//! algebra to the same robot).
#![allow(dead_code)]

use jacobian::kinematics::finite_difference_jacobian;
use jacobian::nalgebra::{IsometryMatrix3, SMatrix};
use jacobian::{Convention, DhChain, DhLink, Joint, Kinematics};
use std::f64::consts::FRAC_PI_2;

/// xorshift64*: reproducible configurations without a dependency.
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) | 1)
    }

    pub fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (x >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in [lo, hi).
    pub fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }

    /// Joint angles in [-pi, pi), and prismatic variables in [0.1, 1) where `prismatic[i]`.
    pub fn config<const N: usize>(&mut self, prismatic: &[usize]) -> [f64; N] {
        std::array::from_fn(|i| {
            if prismatic.contains(&i) {
                self.uniform(0.1, 1.0)
            } else {
                self.uniform(-std::f64::consts::PI, std::f64::consts::PI)
            }
        })
    }
}

pub fn max_abs_diff<const R: usize, const C: usize>(a: &SMatrix<f64, R, C>, b: &SMatrix<f64, R, C>) -> f64 {
    (a - b).amax()
}

pub fn pose_diff(a: &IsometryMatrix3<f64>, b: &IsometryMatrix3<f64>) -> f64 {
    let dp = (a.translation.vector - b.translation.vector).amax();
    let dr = (a.rotation.matrix() - b.rotation.matrix()).amax();
    dp.max(dr)
}

pub fn revolute(alpha: f64, a: f64, d: f64, theta: f64) -> DhLink<f64> {
    DhLink { alpha, a, d, theta, joint: Joint::Revolute }
}

pub fn prismatic(alpha: f64, a: f64, d: f64, theta: f64) -> DhLink<f64> {
    DhLink { alpha, a, d, theta, joint: Joint::Prismatic }
}

pub fn two_link_chain(l1: f64, l2: f64) -> DhChain<f64, 2> {
    DhChain::new(Convention::Modified, [revolute(0.0, 0.0, 0.0, 0.0), revolute(0.0, l1, 0.0, 0.0)])
        .with_tool(IsometryMatrix3::translation(l2, 0.0, 0.0))
}

pub fn three_link_chain(l1: f64, l2: f64, l3: f64) -> DhChain<f64, 3> {
    DhChain::new(
        Convention::Modified,
        [revolute(0.0, 0.0, 0.0, 0.0), revolute(0.0, l1, 0.0, 0.0), revolute(0.0, l2, 0.0, 0.0)],
    )
    .with_tool(IsometryMatrix3::translation(l3, 0.0, 0.0))
}

/// Craig's PUMA 560 table (alpha_{i-1}, a_{i-1}, d_i, theta_i).
pub fn puma_chain(a2: f64, a3: f64, d3: f64, d4: f64) -> DhChain<f64, 6> {
    DhChain::new(
        Convention::Modified,
        [
            revolute(0.0, 0.0, 0.0, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.0, 0.0),
            revolute(0.0, a2, d3, 0.0),
            revolute(-FRAC_PI_2, a3, d4, 0.0),
            revolute(FRAC_PI_2, 0.0, 0.0, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.0, 0.0),
        ],
    )
}

pub const PUMA: [f64; 4] = [0.4318, 0.0203, 0.15005, 0.4318];

/// Spong's Stanford arm (standard: theta_i, d_i, a_i, alpha_i), joint 3 prismatic.
pub fn stanford_chain(d1: f64, d2: f64, d6: f64) -> DhChain<f64, 6> {
    DhChain::new(
        Convention::Standard,
        [
            revolute(-FRAC_PI_2, 0.0, d1, 0.0),
            revolute(FRAC_PI_2, 0.0, d2, 0.0),
            prismatic(0.0, 0.0, 0.0, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.0, 0.0),
            revolute(FRAC_PI_2, 0.0, 0.0, 0.0),
            revolute(0.0, 0.0, d6, 0.0),
        ],
    )
}

pub fn scara_chain(a1: f64, a2: f64, d1: f64, d4: f64) -> DhChain<f64, 4> {
    DhChain::new(
        Convention::Standard,
        [
            revolute(0.0, a1, d1, 0.0),
            revolute(std::f64::consts::PI, a2, 0.0, 0.0),
            prismatic(0.0, 0.0, 0.0, 0.0),
            revolute(0.0, 0.0, d4, 0.0),
        ],
    )
}

/// Franka's published (Craig) parameters, to the flange.
pub fn panda_chain() -> DhChain<f64, 7> {
    DhChain::new(
        Convention::Modified,
        [
            revolute(0.0, 0.0, 0.333, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.0, 0.0),
            revolute(FRAC_PI_2, 0.0, 0.316, 0.0),
            revolute(FRAC_PI_2, 0.0825, 0.0, 0.0),
            revolute(-FRAC_PI_2, -0.0825, 0.384, 0.0),
            revolute(FRAC_PI_2, 0.0, 0.0, 0.0),
            revolute(FRAC_PI_2, 0.088, 0.0, 0.0),
        ],
    )
    .with_tool(IsometryMatrix3::translation(0.0, 0.0, 0.107))
}

pub fn ur5_chain() -> DhChain<f64, 6> {
    DhChain::new(
        Convention::Standard,
        [
            revolute(FRAC_PI_2, 0.0, 0.089159, 0.0),
            revolute(0.0, -0.425, 0.0, 0.0),
            revolute(0.0, -0.39225, 0.0, 0.0),
            revolute(FRAC_PI_2, 0.0, 0.10915, 0.0),
            revolute(-FRAC_PI_2, 0.0, 0.09465, 0.0),
            revolute(0.0, 0.0, 0.0823, 0.0),
        ],
    )
}

pub const CONFIGS: usize = 100;

/// Generated code == numeric chain, and == finite differences, at random configurations;
/// the chain's velocity propagation == J qdot.
pub fn agree<const N: usize, K: Kinematics<f64, N>>(robot: &K, chain: &DhChain<f64, N>, prismatic: &[usize], seed: u64) {
    let mut rng = Rng::new(seed);
    let (mut worst_pose, mut worst_j, mut worst_jt, mut worst_fd, mut worst_vel) = (0f64, 0f64, 0f64, 0f64, 0f64);
    for _ in 0..CONFIGS {
        let q: [f64; N] = rng.config(prismatic);
        let qd: [f64; N] = std::array::from_fn(|_| rng.uniform(-1.0, 1.0));
        worst_pose = worst_pose.max(pose_diff(&robot.forward(&q), &chain.forward(&q)));
        let j = robot.jacobian(&q);
        worst_j = worst_j.max(max_abs_diff(&j, &chain.jacobian(&q)));
        worst_jt = worst_jt.max(max_abs_diff(&robot.jacobian_tool(&q), &chain.jacobian_tool(&q)));
        let fd = finite_difference_jacobian(robot, &q, 1e-6);
        worst_fd = worst_fd.max(max_abs_diff(&j, &fd));
        let v = chain.velocities(&q, &qd);
        let twist = j * jacobian::nalgebra::SVector::<f64, N>::from_column_slice(&qd);
        let propagated = v.tool_base.to_vector();
        worst_vel = worst_vel.max((twist - propagated).amax());
    }
    assert!(worst_pose < 1e-9, "pose differs from the chain by {worst_pose:e}");
    assert!(worst_j < 1e-9, "base Jacobian differs from the chain by {worst_j:e}");
    assert!(worst_jt < 1e-9, "tool Jacobian differs from the chain by {worst_jt:e}");
    // Central differences with h = 1e-6 are accurate to about 1e-10 here.
    assert!(worst_fd < 1e-8, "Jacobian differs from finite differences of forward by {worst_fd:e}");
    assert!(worst_vel < 1e-9, "velocity propagation differs from J qdot by {worst_vel:e}");
}

