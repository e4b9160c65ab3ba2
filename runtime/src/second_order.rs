//! The numeric chain's second-order kinematics, by the recursive (link-to-link) formulas: the
//! reference the generated `jacobian_dot`, `hessian` and `link_jacobians` are tested against.
//!
//! Velocities are propagated outward along the chain as in [`DhChain::velocities`]: the body
//! carrying joint k's axis turns at w_k = sum of the rates of the revolute joints before k
//! times their axes, and the point o_k on the axis moves at v_k, with
//! v_{k+1} = v_k + (w_k + qd_k z_k) x (o_{k+1} - o_k) (+ qd_k z_k for a prismatic joint k). A
//! revolute column [z x (p - o); z] then changes at [z' x (p - o) + z x (v_p - v_k); z'] with
//! z' = w_k x z, a prismatic column [z; 0] at [w_k x z; 0]. No Hessian is formed, so this
//! shares nothing with the closed forms' cross-product Hessian.

use nalgebra::{SMatrix, Vector3};

use crate::chain::{DhChain, Joint};
use crate::transform::stack;
use crate::Real;

impl<T: Real, const N: usize> DhChain<T, N> {
    /// dJ/dt of the base Jacobian ([`DhChain::jacobian`]) along a motion through `q` with joint
    /// rates `qd` \[rad/s or m/s\]: rows as the Jacobian's, per second.
    pub fn jacobian_dot(&self, q: &[T; N], qd: &[T; N]) -> SMatrix<T, 6, N> {
        let frames = self.link_frames(q);
        let tip = (frames.last().copied().unwrap_or(self.base) * self.tool).translation.vector;
        // Each joint's axis z_k and point o_k in {B}.
        let axes: [(Vector3<T>, Vector3<T>); N] = core::array::from_fn(|k| {
            let f = self.axis_frame(&frames, k);
            (f.rotation * Vector3::z(), f.translation.vector)
        });
        // Outward: (w_k, v_k) of the body before joint k at o_k, then the tip's velocity.
        let mut before = [(Vector3::zeros(), Vector3::zeros()); N];
        let (mut w, mut v) = (Vector3::<T>::zeros(), Vector3::<T>::zeros());
        for k in 0..N {
            before[k] = (w, v);
            let (z, o) = axes[k];
            let next = if k + 1 < N { axes[k + 1].1 } else { tip };
            let (w_after, slide) = match self.links[k].joint {
                Joint::Revolute => (w + z * qd[k], Vector3::zeros()),
                Joint::Prismatic => (w, z * qd[k]),
            };
            v = v + slide + w_after.cross(&(next - o));
            w = w_after;
        }
        let v_tip = v;
        let mut out = SMatrix::<T, 6, N>::zeros();
        for k in 0..N {
            let ((z, o), (w_k, v_k)) = (axes[k], before[k]);
            let z_dot = w_k.cross(&z);
            let (linear, angular) = match self.links[k].joint {
                Joint::Revolute => (z_dot.cross(&(tip - o)) + z.cross(&(v_tip - v_k)), z_dot),
                Joint::Prismatic => (z_dot, Vector3::zeros()),
            };
            out.fixed_view_mut::<6, 1>(0, k).copy_from(&stack(&linear, &angular));
        }
        out
    }

    /// The Jacobian of each link frame's origin: element m-1 is frame {m}'s, `[v; w]` of {m}'s
    /// origin and orientation in {B} per unit joint rate; the columns of joints after joint m
    /// are zero.
    pub fn link_jacobians(&self, q: &[T; N]) -> [SMatrix<T, 6, N>; N] {
        let frames = self.link_frames(q);
        core::array::from_fn(|m| {
            let point = frames[m].translation.vector;
            let mut j = SMatrix::<T, 6, N>::zeros();
            for k in 0..=m {
                let axis = self.axis_frame(&frames, k);
                let z = axis.rotation * Vector3::z();
                let (linear, angular) = match self.links[k].joint {
                    Joint::Revolute => (z.cross(&(point - axis.translation.vector)), z),
                    Joint::Prismatic => (z, Vector3::zeros()),
                };
                j.fixed_view_mut::<6, 1>(0, k).copy_from(&stack(&linear, &angular));
            }
            j
        })
    }
}

#[cfg(test)]
mod tests {
    use crate::chain::fixtures::{puma560, stanford, two_link, Rng};
    use crate::DhChain;

    fn along<const N: usize>(q: &[f64; N], qd: &[f64; N], t: f64) -> [f64; N] {
        core::array::from_fn(|i| q[i] + t * qd[i])
    }

    /// dJ/dt by central differences of the chain's own Jacobian along the motion.
    fn check_jacobian_dot<const N: usize>(chain: &DhChain<f64, N>, seed: u64) {
        let mut rng = Rng::new(seed);
        for _ in 0..20 {
            let q: [f64; N] = rng.joints();
            let qd: [f64; N] = rng.joints();
            let h = 1e-6;
            let numeric = (chain.jacobian(&along(&q, &qd, h)) - chain.jacobian(&along(&q, &qd, -h))) / (2.0 * h);
            let error = (chain.jacobian_dot(&q, &qd) - numeric).amax();
            assert!(error < 1e-7, "{error:e}");
        }
    }

    #[test]
    fn jacobian_dot_is_the_jacobians_time_derivative() {
        check_jacobian_dot(&two_link(1.0, 0.5), 1);
        check_jacobian_dot(&puma560(), 2);
        check_jacobian_dot(&stanford(), 3);
    }

    #[test]
    fn the_last_links_jacobian_is_the_jacobian_without_a_tool() {
        let mut rng = Rng::new(4);
        let chain = puma560();
        let q: [f64; 6] = rng.joints();
        let links = chain.link_jacobians(&q);
        let bare = DhChain::new(chain.convention, chain.links);
        assert!((links[5] - bare.jacobian(&q)).amax() < 1e-15);
        // Frame {2}'s origin does not move with joints 3 to 6.
        assert!(links[1].columns(2, 4).amax() == 0.0);
        let truncated = DhChain::new(chain.convention, [chain.links[0], chain.links[1]]);
        assert!((links[1].columns(0, 2) - truncated.jacobian(&[q[0], q[1]])).amax() < 1e-15);
    }
}
