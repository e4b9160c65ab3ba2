//! A numeric Denavit-Hartenberg chain: forward kinematics, geometric Jacobians, Craig's outward
//! velocity propagation and inward static force iteration, evaluated at run time.
//!
//! It serves robots whose table is known only at run time, and it is the reference that the
//! generated `robot!` code is tested against.
//!
//! Frames: {B} is the user's fixed base frame, {0} the DH base frame (at `base` in {B}),
//! {1}..{N} the DH link frames, {T} the tool frame (at `tool` in {N}). Lengths are in metres,
//! angles in radians, prismatic joint variables in metres, forces in newtons and moments in
//! newton metres; any consistent set of units works as well.

use nalgebra::{IsometryMatrix3, Matrix3, Rotation3, SMatrix, SVector, Translation3, Vector3};

use crate::transform::stack;
use crate::Real;

/// The Denavit-Hartenberg convention a table is written in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Convention {
    /// Craig's modified (proximal) convention:
    /// `T_{i-1,i} = Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i)`.
    ///
    /// Joint i acts about the z axis of frame {i}, through its origin o_i. Row i of the table holds
    /// `alpha_{i-1}, a_{i-1}, d_i, theta_i`.
    Modified,
    /// The standard (distal) convention: `T_{i-1,i} = Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i)`.
    ///
    /// Joint i acts about the z axis of frame {i-1}, through its origin o_{i-1}. Row i of the table
    /// holds `theta_i, d_i, a_i, alpha_i`.
    Standard,
}

/// The kind of a joint, and so which DH parameter its variable moves.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Joint {
    /// A rotation about the joint axis; the variable \[rad\] is added to `theta`.
    Revolute,
    /// A translation along the joint axis; the variable \[m\] is added to `d`.
    Prismatic,
}

/// One row of a DH table.
///
/// Named fields so that column order can never be confused. The joint variable `q_i` is ADDED
/// to `theta` (revolute) or `d` (prismatic): `theta` and `d` hold the constant offset.
/// Angles in \[rad\], lengths in \[m\]; see [`Convention`] for which index each parameter carries.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DhLink<T> {
    /// Twist angle about x \[rad\].
    pub alpha: T,
    /// Link length along x \[m\].
    pub a: T,
    /// Link offset along z \[m\]; the offset of the variable for a prismatic joint.
    pub d: T,
    /// Joint angle about z \[rad\]; the offset of the variable for a revolute joint.
    pub theta: T,
    /// Which of `theta` and `d` the joint variable moves.
    pub joint: Joint,
}

impl<T: Real> DhLink<T> {
    /// The link transform `T_{i-1,i}`: pose of frame {i} in frame {i-1} at joint variable `q`
    /// (\[rad\] for a revolute joint, \[m\] for a prismatic one).
    pub fn transform(&self, convention: Convention, q: T) -> IsometryMatrix3<T> {
        let (theta, d) = match self.joint {
            Joint::Revolute => (self.theta + q, self.d),
            Joint::Prismatic => (self.theta, self.d + q),
        };
        let (st, ct) = theta.sin_cos();
        let (sa, ca) = self.alpha.sin_cos();
        let zero = T::zero();
        #[rustfmt::skip]
        let (rotation, origin) = match convention {
            Convention::Modified => (
                Matrix3::new(
                    ct,      -st,      zero,
                    st * ca, ct * ca,  -sa,
                    st * sa, ct * sa,  ca,
                ),
                Vector3::new(self.a, -sa * d, ca * d),
            ),
            Convention::Standard => (
                Matrix3::new(
                    ct,   -st * ca, st * sa,
                    st,   ct * ca,  -ct * sa,
                    zero, sa,       ca,
                ),
                Vector3::new(self.a * ct, self.a * st, d),
            ),
        };
        IsometryMatrix3::from_parts(
            Translation3::from(origin),
            Rotation3::from_matrix_unchecked(rotation),
        )
    }
}

/// A serial chain of N joints described by a DH table, with base and tool offsets.
#[derive(Clone, Debug)]
pub struct DhChain<T, const N: usize> {
    /// The convention `links` is written in.
    pub convention: Convention,
    /// The DH table, joint 1 first.
    pub links: [DhLink<T>; N],
    /// Pose of the DH frame {0} in the user's base frame {B}.
    pub base: IsometryMatrix3<T>,
    /// Pose of the tool frame {T} in the last link frame {N}.
    pub tool: IsometryMatrix3<T>,
}

/// A frame's velocity relative to the fixed base {B}; both vectors are expressed in that frame's
/// own coordinates unless the owner documents otherwise.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Twist<T> {
    /// Linear velocity of the frame's origin \[m/s\].
    pub v: Vector3<T>,
    /// Angular velocity of the frame \[rad/s\].
    pub w: Vector3<T>,
}

impl<T: Real> Twist<T> {
    /// The twist stacked as `[v; w]`, the row order of the Jacobians here.
    pub fn to_vector(&self) -> SVector<T, 6> {
        stack(&self.v, &self.w)
    }

    /// The twist from a stacked `[v; w]` \[m/s; rad/s\].
    pub fn from_vector(twist: &SVector<T, 6>) -> Self {
        Twist {
            v: twist.fixed_rows::<3>(0).into_owned(),
            w: twist.fixed_rows::<3>(3).into_owned(),
        }
    }

    fn zero() -> Self {
        Twist {
            v: Vector3::zeros(),
            w: Vector3::zeros(),
        }
    }
}

/// Velocities of every frame of a chain, from [`DhChain::velocities`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Velocities<T, const N: usize> {
    /// `links[i-1]` is the twist of frame {i} relative to {B}, in {i}'s own coordinates.
    pub links: [Twist<T>; N],
    /// Twist of the tool frame {T} relative to {B}, in {T}'s coordinates: `jacobian_tool * qd`.
    pub tool: Twist<T>,
    /// Twist of the tool frame {T} (velocity of its origin) relative to {B}, in {B}'s
    /// coordinates: `jacobian * qd`.
    pub tool_base: Twist<T>,
}

/// A force and a moment acting on a body.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Wrench<T> {
    /// Force \[N\].
    pub f: Vector3<T>,
    /// Moment about the reference point the owner documents \[N m\].
    pub n: Vector3<T>,
}

impl<T: Real> Wrench<T> {
    /// The wrench stacked as `[f; n]`, the order [`DhChain::static_forces`] takes.
    pub fn to_vector(&self) -> SVector<T, 6> {
        stack(&self.f, &self.n)
    }

    /// The wrench from a stacked `[f; n]` \[N; N m\].
    pub fn from_vector(wrench: &SVector<T, 6>) -> Self {
        Wrench {
            f: wrench.fixed_rows::<3>(0).into_owned(),
            n: wrench.fixed_rows::<3>(3).into_owned(),
        }
    }

    fn zero() -> Self {
        Wrench {
            f: Vector3::zeros(),
            n: Vector3::zeros(),
        }
    }
}

/// Forces in every joint of a chain holding a wrench at its tool, from
/// [`DhChain::static_forces`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StaticForces<T, const N: usize> {
    /// `links[i-1]` is `(f_i, n_i)`, the force and moment exerted on link i by link i-1,
    /// taken at a point of joint i's axis and expressed in the frame whose z axis that is:
    /// for [`Convention::Modified`] at the origin of {i}, in {i} (Craig's `^i f_i`, `^i n_i`);
    /// for [`Convention::Standard`] at the origin of {i-1}, in {i-1}.
    pub links: [Wrench<T>; N],
    /// Joint torques \[N m\] (revolute) or forces \[N\] (prismatic) that hold the chain in static
    /// equilibrium: `tau_i = n_i . z` or `f_i . z`, positive in the direction of increasing q_i.
    pub torques: SVector<T, N>,
}

impl<T: Real, const N: usize> DhChain<T, N> {
    /// A chain from its DH table, with base and tool at identity ({B} = {0}, {T} = {N}).
    pub fn new(convention: Convention, links: [DhLink<T>; N]) -> Self {
        DhChain {
            convention,
            links,
            base: IsometryMatrix3::identity(),
            tool: IsometryMatrix3::identity(),
        }
    }

    /// Sets `base`, the pose of DH frame {0} in the user's base frame {B}.
    pub fn with_base(mut self, base: IsometryMatrix3<T>) -> Self {
        self.base = base;
        self
    }

    /// Sets `tool`, the pose of the tool frame {T} in the last link frame {N}.
    pub fn with_tool(mut self, tool: IsometryMatrix3<T>) -> Self {
        self.tool = tool;
        self
    }

    /// Number of joints, N.
    pub fn dof(&self) -> usize {
        N
    }

    /// Poses of the link frames {1}..{N} in {B} at joint positions `q` \[rad or m\]; element i-1
    /// is frame {i}.
    pub fn link_frames(&self, q: &[T; N]) -> [IsometryMatrix3<T>; N] {
        let mut frames = [IsometryMatrix3::identity(); N];
        let mut pose = self.base;
        for ((frame, link), &qi) in frames.iter_mut().zip(&self.links).zip(q) {
            pose *= link.transform(self.convention, qi);
            *frame = pose;
        }
        frames
    }

    /// Pose of the tool frame {T} in {B} at joint positions `q` \[rad or m\].
    pub fn forward(&self, q: &[T; N]) -> IsometryMatrix3<T> {
        let mut pose = self.base;
        for (link, &qi) in self.links.iter().zip(q) {
            pose *= link.transform(self.convention, qi);
        }
        pose * self.tool
    }

    /// The geometric Jacobian in {B}: `[v; w] = J qd`, the velocity of {T}'s origin \[m/s\] and the
    /// angular velocity of {T} \[rad/s\], both in {B}'s coordinates.
    ///
    /// Whitney's cross-product columns: `[z x (p_T - o); z]` for a revolute joint and `[z; 0]`
    /// for a prismatic one, where z and o are the joint's axis and a point on it.
    pub fn jacobian(&self, q: &[T; N]) -> SMatrix<T, 6, N> {
        let frames = self.link_frames(q);
        let tip = self.last_frame(&frames) * self.tool;
        self.whitney_columns(
            &frames,
            &IsometryMatrix3::identity(),
            &tip.translation.vector,
        )
    }

    /// The geometric Jacobian in {T} (Craig's `^N J`, the Robotics Toolbox's `jacobe`):
    /// `[v; w] = J qd` with both vectors in {T}'s coordinates, v the velocity of {T}'s origin.
    pub fn jacobian_tool(&self, q: &[T; N]) -> SMatrix<T, 6, N> {
        // Every axis is re-expressed in {T} before taking the cross products, so this shares no
        // final rotation with `jacobian` (the tests compare the two).
        let frames = self.link_frames(q);
        let tool_inv = (self.last_frame(&frames) * self.tool).inverse();
        self.whitney_columns(&frames, &tool_inv, &Vector3::zeros())
    }

    /// Velocities of every frame at joint positions `q` and joint rates `qd` \[rad/s or m/s\], by
    /// Craig's outward propagation from the fixed base, link by link (not through the Jacobian).
    ///
    /// With the modified convention this is Craig's equations: joint i's rate enters in frame
    /// {i}. With the standard convention joint i's rate enters in frame {i-1}, about its z axis
    /// through its origin, before moving out to the origin of {i}.
    pub fn velocities(&self, q: &[T; N], qd: &[T; N]) -> Velocities<T, N> {
        let mut links = [Twist::zero(); N];
        // Frame {0} is fixed in {B}.
        let (mut v, mut w) = (Vector3::<T>::zeros(), Vector3::<T>::zeros());
        let mut rot_b = self.base.rotation;
        let z = Vector3::z();
        for (((twist, link), &qi), &qdi) in links.iter_mut().zip(&self.links).zip(q).zip(qd) {
            let step = link.transform(self.convention, qi);
            let p = step.translation.vector;
            match self.convention {
                Convention::Modified => {
                    // ^i w_i = R^T w_{i-1} + qd Z;  ^i v_i = R^T (v_{i-1} + w_{i-1} x P) + qd Z.
                    let v_origin = v + w.cross(&p);
                    w = step.rotation.inverse_transform_vector(&w);
                    v = step.rotation.inverse_transform_vector(&v_origin);
                    match link.joint {
                        Joint::Revolute => w += z * qdi,
                        Joint::Prismatic => v += z * qdi,
                    }
                }
                Convention::Standard => {
                    match link.joint {
                        Joint::Revolute => w += z * qdi,
                        Joint::Prismatic => v += z * qdi,
                    }
                    let v_origin = v + w.cross(&p);
                    w = step.rotation.inverse_transform_vector(&w);
                    v = step.rotation.inverse_transform_vector(&v_origin);
                }
            }
            rot_b *= step.rotation;
            *twist = Twist { v, w };
        }
        // The tool is rigidly attached to the last link.
        let tool = Twist {
            v: self
                .tool
                .rotation
                .inverse_transform_vector(&(v + w.cross(&self.tool.translation.vector))),
            w: self.tool.rotation.inverse_transform_vector(&w),
        };
        rot_b *= self.tool.rotation;
        let tool_base = Twist {
            v: rot_b * tool.v,
            w: rot_b * tool.w,
        };
        Velocities {
            links,
            tool,
            tool_base,
        }
    }

    /// Joint torques and link wrenches that hold `wrench` in static equilibrium, by Craig's
    /// inward force iteration from the tool to the base (not through the Jacobian):
    /// `f_i = R f_{i+1}`, `n_i = R n_{i+1} + P x f_i` with `R`, `P` the pose of the outer frame
    /// in the inner one, and `tau_i = n_i . Z_i` (revolute) or `f_i . Z_i` (prismatic).
    ///
    /// `wrench = [f; n]` is exerted BY the tool ON the environment, at {T}'s origin, in {T}'s
    /// coordinates \[N; N m\]. The torques equal `jacobian_tool(q)^T * wrench`; see
    /// [`StaticForces`] for the frame of each link's wrench. Gravity is not included.
    pub fn static_forces(&self, q: &[T; N], wrench: &SVector<T, 6>) -> StaticForces<T, N> {
        let mut links = [Wrench::zero(); N];
        let mut torques = SVector::<T, N>::zeros();
        let Wrench { mut f, mut n } = Wrench::from_vector(wrench);
        for k in (0..N).rev() {
            // Pose, in joint k's frame, of the next frame outward (where f, n are known).
            let outer = self.outward_step(q, k);
            f = outer.rotation * f;
            n = outer.rotation * n + outer.translation.vector.cross(&f);
            links[k] = Wrench { f, n };
            torques[k] = match self.links[k].joint {
                Joint::Revolute => n.z,
                Joint::Prismatic => f.z,
            };
        }
        StaticForces { links, torques }
    }

    /// Frame {N} from the link frames, or {0} for a chain without joints.
    fn last_frame(&self, frames: &[IsometryMatrix3<T>; N]) -> IsometryMatrix3<T> {
        frames.last().copied().unwrap_or(self.base)
    }

    /// The frame whose z axis is joint k's axis (k counted from 0), as a pose in {B}:
    /// {k+1} for the modified convention, {k} for the standard one.
    pub(crate) fn axis_frame(&self, frames: &[IsometryMatrix3<T>; N], k: usize) -> IsometryMatrix3<T> {
        match self.convention {
            Convention::Modified => frames[k],
            Convention::Standard => match k.checked_sub(1) {
                Some(previous) => frames[previous],
                None => self.base,
            },
        }
    }

    /// Whitney's columns with every axis first mapped by `view` (the pose of {B} in the frame the
    /// columns are wanted in), for the point `tip` given in that frame.
    fn whitney_columns(
        &self,
        frames: &[IsometryMatrix3<T>; N],
        view: &IsometryMatrix3<T>,
        tip: &Vector3<T>,
    ) -> SMatrix<T, 6, N> {
        let mut j = SMatrix::<T, 6, N>::zeros();
        for (k, link) in self.links.iter().enumerate() {
            let axis = view * self.axis_frame(frames, k);
            let z: Vector3<T> = axis.rotation * Vector3::z();
            let (linear, angular) = match link.joint {
                Joint::Revolute => (z.cross(&(tip - axis.translation.vector)), z),
                Joint::Prismatic => (z, Vector3::zeros()),
            };
            j.fixed_view_mut::<6, 1>(0, k)
                .copy_from(&stack(&linear, &angular));
        }
        j
    }

    /// Pose, in the frame of joint k's axis (see `axis_frame`), of the next frame outward: joint
    /// k+1's axis frame, or {T} after the last joint.
    fn outward_step(&self, q: &[T; N], k: usize) -> IsometryMatrix3<T> {
        let last = k + 1 == N;
        match self.convention {
            Convention::Modified if last => self.tool,
            Convention::Modified => self.links[k + 1].transform(self.convention, q[k + 1]),
            Convention::Standard => {
                let step = self.links[k].transform(self.convention, q[k]);
                if last {
                    step * self.tool
                } else {
                    step
                }
            }
        }
    }
}

/// Robots and a deterministic random source shared by the tests of this crate.
#[cfg(test)]
pub(crate) mod fixtures {
    use super::*;
    use core::f64::consts::FRAC_PI_2;

    /// A revolute row `(alpha, a, d, theta)`.
    pub(crate) fn rev(alpha: f64, a: f64, d: f64, theta: f64) -> DhLink<f64> {
        DhLink {
            alpha,
            a,
            d,
            theta,
            joint: Joint::Revolute,
        }
    }

    /// A prismatic row `(alpha, a, d, theta)`.
    pub(crate) fn pri(alpha: f64, a: f64, d: f64, theta: f64) -> DhLink<f64> {
        DhLink {
            joint: Joint::Prismatic,
            ..rev(alpha, a, d, theta)
        }
    }

    /// Craig's planar 2R arm: frame {3} (the tool) at the tip, `^2_3 T = Tx(l2)`.
    pub(crate) fn two_link(l1: f64, l2: f64) -> DhChain<f64, 2> {
        DhChain::new(
            Convention::Modified,
            [rev(0.0, 0.0, 0.0, 0.0), rev(0.0, l1, 0.0, 0.0)],
        )
        .with_tool(IsometryMatrix3::translation(l2, 0.0, 0.0))
    }

    /// The PUMA 560 in Craig's modified table.
    pub(crate) fn puma560() -> DhChain<f64, 6> {
        let (a2, a3, d3, d4) = (0.4318, 0.0203, 0.15005, 0.4318);
        DhChain::new(
            Convention::Modified,
            [
                rev(0.0, 0.0, 0.0, 0.0),
                rev(-FRAC_PI_2, 0.0, 0.0, 0.0),
                rev(0.0, a2, d3, 0.0),
                rev(-FRAC_PI_2, a3, d4, 0.0),
                rev(FRAC_PI_2, 0.0, 0.0, 0.0),
                rev(-FRAC_PI_2, 0.0, 0.0, 0.0),
            ],
        )
    }

    /// The Stanford arm in the standard convention, joint 3 prismatic.
    pub(crate) fn stanford() -> DhChain<f64, 6> {
        // Rows given as (theta, d, a, alpha).
        let std = |theta: f64, d: f64, a: f64, alpha: f64, joint: Joint| DhLink {
            alpha,
            a,
            d,
            theta,
            joint,
        };
        DhChain::new(
            Convention::Standard,
            [
                std(0.0, 0.412, 0.0, -FRAC_PI_2, Joint::Revolute),
                std(0.0, 0.154, 0.0, FRAC_PI_2, Joint::Revolute),
                std(-FRAC_PI_2, 0.0, 0.0203, 0.0, Joint::Prismatic),
                std(0.0, 0.0, 0.0, -FRAC_PI_2, Joint::Revolute),
                std(0.0, 0.0, 0.0, FRAC_PI_2, Joint::Revolute),
                std(0.0, 0.263, 0.0, 0.0, Joint::Revolute),
            ],
        )
    }

    /// A splitmix64 generator: deterministic, so a failing case can be replayed.
    pub(crate) struct Rng(u64);

    impl Rng {
        pub(crate) fn new(seed: u64) -> Self {
            Rng(seed)
        }

        fn next_u64(&mut self) -> u64 {
            self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
            let mut z = self.0;
            z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
            z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
            z ^ (z >> 31)
        }

        /// Uniform in [lo, hi).
        pub(crate) fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
            let unit = (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
            lo + (hi - lo) * unit
        }

        /// Joint values in [-pi, pi).
        pub(crate) fn joints<const N: usize>(&mut self) -> [f64; N] {
            core::array::from_fn(|_| self.uniform(-core::f64::consts::PI, core::f64::consts::PI))
        }

        pub(crate) fn vector3(&mut self, scale: f64) -> Vector3<f64> {
            Vector3::new(
                self.uniform(-scale, scale),
                self.uniform(-scale, scale),
                self.uniform(-scale, scale),
            )
        }

        /// A pose with a rotation of any angle and a translation within 1 m.
        pub(crate) fn pose(&mut self) -> IsometryMatrix3<f64> {
            IsometryMatrix3::from_parts(
                Translation3::from(self.vector3(1.0)),
                Rotation3::from_scaled_axis(self.vector3(2.0)),
            )
        }
    }
}

#[cfg(test)]
mod tests {
    use super::fixtures::{self, pri, rev, Rng};
    use super::*;
    use crate::kinematics::finite_difference_jacobian;
    use core::f64::consts::FRAC_PI_2;
    use nalgebra::{Unit, Vector6};

    const L1: f64 = 0.7;
    const L2: f64 = 0.45;

    /// A modified-convention arm with a prismatic joint in the middle.
    fn rpr() -> DhChain<f64, 3> {
        DhChain::new(
            Convention::Modified,
            [
                rev(0.0, 0.0, 0.3, 0.0),
                pri(-FRAC_PI_2, 0.1, 0.2, 0.4),
                rev(FRAC_PI_2, 0.05, 0.1, 0.3),
            ],
        )
    }

    /// Central-difference twist of a moving frame, in {B}: (velocity of its origin, w with
    /// Rdot R^T = skew(w)).
    fn differentiate(
        pose_at: impl Fn(f64) -> IsometryMatrix3<f64>,
    ) -> (Vector3<f64>, Vector3<f64>) {
        let h = 1e-6;
        let (plus, minus, now) = (pose_at(h), pose_at(-h), pose_at(0.0));
        let v = (plus.translation.vector - minus.translation.vector) / (2.0 * h);
        let s = (plus.rotation.matrix() - minus.rotation.matrix()) / (2.0 * h)
            * now.rotation.matrix().transpose();
        let w = Vector3::new(
            s[(2, 1)] - s[(1, 2)],
            s[(0, 2)] - s[(2, 0)],
            s[(1, 0)] - s[(0, 1)],
        ) / 2.0;
        (v, w)
    }

    fn along<const N: usize>(q: &[f64; N], qd: &[f64; N], t: f64) -> [f64; N] {
        core::array::from_fn(|i| q[i] + t * qd[i])
    }

    fn elementary(
        axis: Unit<Vector3<f64>>,
        angle: f64,
        shift: Vector3<f64>,
    ) -> IsometryMatrix3<f64> {
        IsometryMatrix3::from_parts(
            Translation3::from(shift),
            Rotation3::from_axis_angle(&axis, angle),
        )
    }

    #[test]
    fn link_transforms_are_products_of_elementary_motions() {
        let mut rng = Rng::new(11);
        for _ in 0..20 {
            let (alpha, a, d, theta, q) = (
                rng.uniform(-3.0, 3.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-3.0, 3.0),
                rng.uniform(-1.0, 1.0),
            );
            let zero = Vector3::zeros();
            let rx = elementary(Vector3::x_axis(), alpha, zero);
            let tx = elementary(Vector3::x_axis(), 0.0, Vector3::new(a, 0.0, 0.0));
            for joint in [Joint::Revolute, Joint::Prismatic] {
                let (th, dd) = match joint {
                    Joint::Revolute => (theta + q, d),
                    Joint::Prismatic => (theta, d + q),
                };
                let rz = elementary(Vector3::z_axis(), th, zero);
                let tz = elementary(Vector3::z_axis(), 0.0, Vector3::new(0.0, 0.0, dd));
                let link = DhLink {
                    alpha,
                    a,
                    d,
                    theta,
                    joint,
                };
                let modified = link.transform(Convention::Modified, q);
                let standard = link.transform(Convention::Standard, q);
                assert!(
                    (modified.to_homogeneous() - (rx * tx * rz * tz).to_homogeneous()).norm()
                        < 1e-14
                );
                assert!(
                    (standard.to_homogeneous() - (rz * tz * tx * rx).to_homogeneous()).norm()
                        < 1e-14
                );
            }
        }
    }

    #[test]
    fn two_link_forward_matches_craig_closed_form() {
        let arm = fixtures::two_link(L1, L2);
        let mut rng = Rng::new(12);
        for _ in 0..20 {
            let [t1, t2] = rng.joints::<2>();
            let pose = arm.forward(&[t1, t2]);
            let expected = Vector3::new(
                L1 * t1.cos() + L2 * (t1 + t2).cos(),
                L1 * t1.sin() + L2 * (t1 + t2).sin(),
                0.0,
            );
            assert!((pose.translation.vector - expected).norm() < 1e-14);
            let rz = Rotation3::from_axis_angle(&Vector3::z_axis(), t1 + t2);
            assert!((pose.rotation.matrix() - rz.matrix()).norm() < 1e-14);
        }
    }

    #[test]
    fn two_link_base_jacobian_matches_craig_0j() {
        let arm = fixtures::two_link(L1, L2);
        let mut rng = Rng::new(13);
        for _ in 0..20 {
            let [t1, t2] = rng.joints::<2>();
            let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
            #[rustfmt::skip]
            let expected = SMatrix::<f64, 6, 2>::from_row_slice(&[
                -L1 * s1 - L2 * s12, -L2 * s12,
                L1 * c1 + L2 * c12,  L2 * c12,
                0.0, 0.0,
                0.0, 0.0,
                0.0, 0.0,
                1.0, 1.0,
            ]);
            assert!((arm.jacobian(&[t1, t2]) - expected).norm() < 1e-14);
        }
    }

    #[test]
    fn two_link_tool_jacobian_matches_craig_3j() {
        let arm = fixtures::two_link(L1, L2);
        let mut rng = Rng::new(14);
        for _ in 0..20 {
            let [t1, t2] = rng.joints::<2>();
            let (s2, c2) = t2.sin_cos();
            #[rustfmt::skip]
            let expected = SMatrix::<f64, 6, 2>::from_row_slice(&[
                L1 * s2,      0.0,
                L1 * c2 + L2, L2,
                0.0, 0.0,
                0.0, 0.0,
                0.0, 0.0,
                1.0, 1.0,
            ]);
            assert!((arm.jacobian_tool(&[t1, t2]) - expected).norm() < 1e-14);
        }
    }

    #[test]
    fn two_link_velocity_propagation_matches_craig() {
        let arm = fixtures::two_link(L1, L2);
        let mut rng = Rng::new(15);
        for _ in 0..20 {
            let [t1, t2] = rng.joints::<2>();
            let [t1d, t2d] = rng.joints::<2>();
            let vel = arm.velocities(&[t1, t2], &[t1d, t2d]);
            let (s2, c2) = t2.sin_cos();
            let v3 = Vector3::new(L1 * s2 * t1d, L1 * c2 * t1d + L2 * (t1d + t2d), 0.0);
            assert!((vel.tool.v - v3).norm() < 1e-14);
            assert!((vel.tool.w - Vector3::new(0.0, 0.0, t1d + t2d)).norm() < 1e-14);
            let (s1, c1, s12, c12) = (t1.sin(), t1.cos(), (t1 + t2).sin(), (t1 + t2).cos());
            let v0 = Vector3::new(
                -L1 * s1 * t1d - L2 * s12 * (t1d + t2d),
                L1 * c1 * t1d + L2 * c12 * (t1d + t2d),
                0.0,
            );
            assert!((vel.tool_base.v - v0).norm() < 1e-14);
            // Craig's intermediate results: ^1w_1 = t1d Z, ^2v_2 = (l1 s2 t1d, l1 c2 t1d, 0).
            assert!((vel.links[0].w - Vector3::new(0.0, 0.0, t1d)).norm() < 1e-14);
            assert!(vel.links[0].v.norm() < 1e-14);
            assert!(
                (vel.links[1].v - Vector3::new(L1 * s2 * t1d, L1 * c2 * t1d, 0.0)).norm() < 1e-14
            );
        }
    }

    fn check_velocities_equal_jacobian_times_rates<const N: usize>(
        chain: &DhChain<f64, N>,
        seed: u64,
    ) {
        let mut rng = Rng::new(seed);
        for _ in 0..20 {
            let q = rng.joints::<N>();
            let qd = rng.joints::<N>();
            let vel = chain.velocities(&q, &qd);
            let qd_vec = SVector::<f64, N>::from(qd);
            assert!((vel.tool_base.to_vector() - chain.jacobian(&q) * qd_vec).norm() < 1e-12);
            assert!((vel.tool.to_vector() - chain.jacobian_tool(&q) * qd_vec).norm() < 1e-12);
        }
    }

    #[test]
    fn velocities_equal_jacobian_times_rates() {
        let mut rng = Rng::new(16);
        check_velocities_equal_jacobian_times_rates(&fixtures::two_link(L1, L2), 1);
        check_velocities_equal_jacobian_times_rates(&fixtures::puma560(), 2);
        check_velocities_equal_jacobian_times_rates(&fixtures::stanford(), 3);
        check_velocities_equal_jacobian_times_rates(&rpr(), 4);
        let offset = fixtures::stanford()
            .with_base(rng.pose())
            .with_tool(rng.pose());
        check_velocities_equal_jacobian_times_rates(&offset, 5);
        let offset = fixtures::puma560()
            .with_base(rng.pose())
            .with_tool(rng.pose());
        check_velocities_equal_jacobian_times_rates(&offset, 6);
    }

    fn check_link_twists_match_differentiated_frames<const N: usize>(
        chain: &DhChain<f64, N>,
        seed: u64,
    ) {
        let mut rng = Rng::new(seed);
        for _ in 0..10 {
            let q = rng.joints::<N>();
            let qd = rng.joints::<N>();
            let vel = chain.velocities(&q, &qd);
            let frames = chain.link_frames(&q);
            for (i, (frame, twist)) in frames.iter().zip(&vel.links).enumerate() {
                let (v, w) = differentiate(|t| chain.link_frames(&along(&q, &qd, t))[i]);
                assert!((twist.v - frame.rotation.inverse_transform_vector(&v)).norm() < 1e-8);
                assert!((twist.w - frame.rotation.inverse_transform_vector(&w)).norm() < 1e-8);
            }
            let (v, w) = differentiate(|t| chain.forward(&along(&q, &qd, t)));
            assert!((vel.tool_base.v - v).norm() < 1e-8);
            assert!((vel.tool_base.w - w).norm() < 1e-8);
        }
    }

    #[test]
    fn link_twists_match_differentiated_link_frames() {
        let mut rng = Rng::new(17);
        check_link_twists_match_differentiated_frames(
            &fixtures::puma560().with_base(rng.pose()),
            1,
        );
        check_link_twists_match_differentiated_frames(
            &fixtures::stanford().with_base(rng.pose()),
            2,
        );
        check_link_twists_match_differentiated_frames(&rpr().with_tool(rng.pose()), 3);
    }

    fn check_jacobian_matches_finite_differences<const N: usize>(
        chain: &DhChain<f64, N>,
        seed: u64,
    ) {
        let mut rng = Rng::new(seed);
        for _ in 0..20 {
            let q = rng.joints::<N>();
            let numeric = finite_difference_jacobian(chain, &q, 1e-6);
            assert!((chain.jacobian(&q) - numeric).norm() < 1e-7);
        }
    }

    #[test]
    fn jacobian_matches_finite_differences() {
        let mut rng = Rng::new(18);
        check_jacobian_matches_finite_differences(&fixtures::two_link(L1, L2), 1);
        check_jacobian_matches_finite_differences(&fixtures::puma560(), 2);
        check_jacobian_matches_finite_differences(&fixtures::stanford(), 3);
        check_jacobian_matches_finite_differences(&rpr(), 4);
        let offset = fixtures::puma560()
            .with_base(rng.pose())
            .with_tool(rng.pose());
        check_jacobian_matches_finite_differences(&offset, 5);
        let offset = fixtures::stanford()
            .with_base(rng.pose())
            .with_tool(rng.pose());
        check_jacobian_matches_finite_differences(&offset, 6);
    }

    fn check_static_forces_equal_transposed_jacobians<const N: usize>(
        chain: &DhChain<f64, N>,
        seed: u64,
    ) {
        let mut rng = Rng::new(seed);
        for _ in 0..20 {
            let q = rng.joints::<N>();
            let wrench = Vector6::from_fn(|_, _| rng.uniform(-5.0, 5.0));
            let torques = chain.static_forces(&q, &wrench).torques;
            assert!((torques - chain.jacobian_tool(&q).transpose() * wrench).norm() < 1e-12);
            let rot = chain.forward(&q).rotation;
            let in_base = stack(
                &(rot * wrench.fixed_rows::<3>(0)),
                &(rot * wrench.fixed_rows::<3>(3)),
            );
            assert!((torques - chain.jacobian(&q).transpose() * in_base).norm() < 1e-12);
        }
    }

    #[test]
    fn static_forces_equal_transposed_jacobians() {
        let mut rng = Rng::new(19);
        check_static_forces_equal_transposed_jacobians(&fixtures::two_link(L1, L2), 1);
        check_static_forces_equal_transposed_jacobians(&fixtures::puma560(), 2);
        check_static_forces_equal_transposed_jacobians(&fixtures::stanford(), 3);
        check_static_forces_equal_transposed_jacobians(&rpr(), 4);
        let offset = fixtures::stanford()
            .with_base(rng.pose())
            .with_tool(rng.pose());
        check_static_forces_equal_transposed_jacobians(&offset, 5);
    }

    #[test]
    fn two_link_static_forces_match_craig_example() {
        let arm = fixtures::two_link(L1, L2);
        let mut rng = Rng::new(20);
        for _ in 0..20 {
            let [t1, t2] = rng.joints::<2>();
            let (fx, fy) = (rng.uniform(-5.0, 5.0), rng.uniform(-5.0, 5.0));
            let forces = arm.static_forces(&[t1, t2], &Vector6::new(fx, fy, 0.0, 0.0, 0.0, 0.0));
            let (s2, c2) = t2.sin_cos();
            let tau = SVector::<f64, 2>::new(L1 * s2 * fx + (L2 + L1 * c2) * fy, L2 * fy);
            assert!((forces.torques - tau).norm() < 1e-13);
            // Craig's intermediate results: ^2f_2, ^2n_2, ^1f_1, ^1n_1.
            let [link1, link2] = forces.links;
            assert!((link2.f - Vector3::new(fx, fy, 0.0)).norm() < 1e-13);
            assert!((link2.n - Vector3::new(0.0, 0.0, L2 * fy)).norm() < 1e-13);
            let f1 = Vector3::new(c2 * fx - s2 * fy, s2 * fx + c2 * fy, 0.0);
            assert!((link1.f - f1).norm() < 1e-13);
            let n1 = Vector3::new(0.0, 0.0, L1 * s2 * fx + L1 * c2 * fy + L2 * fy);
            assert!((link1.n - n1).norm() < 1e-13);
        }
    }

    #[test]
    fn standard_and_modified_two_link_tables_describe_the_same_arm() {
        // In the standard convention frame {2} already sits at the tip: (theta, d, a, alpha) =
        // (q1, 0, l1, 0), (q2, 0, l2, 0).
        let modified = fixtures::two_link(L1, L2);
        let standard = DhChain::new(
            Convention::Standard,
            [rev(0.0, L1, 0.0, 0.0), rev(0.0, L2, 0.0, 0.0)],
        );
        let mut rng = Rng::new(21);
        for _ in 0..20 {
            let q = rng.joints::<2>();
            let qd = rng.joints::<2>();
            let wrench = Vector6::from_fn(|_, _| rng.uniform(-5.0, 5.0));
            let (m, s) = (modified.forward(&q), standard.forward(&q));
            assert!((m.to_homogeneous() - s.to_homogeneous()).norm() < 1e-14);
            assert!((modified.jacobian(&q) - standard.jacobian(&q)).norm() < 1e-14);
            assert!((modified.jacobian_tool(&q) - standard.jacobian_tool(&q)).norm() < 1e-14);
            let (vm, vs) = (modified.velocities(&q, &qd), standard.velocities(&q, &qd));
            assert!((vm.tool.to_vector() - vs.tool.to_vector()).norm() < 1e-14);
            let (fm, fs) = (
                modified.static_forces(&q, &wrench),
                standard.static_forces(&q, &wrench),
            );
            assert!((fm.torques - fs.torques).norm() < 1e-13);
        }
    }

    #[test]
    fn link_frames_end_where_forward_does() {
        let mut rng = Rng::new(22);
        let chain = fixtures::stanford()
            .with_base(rng.pose())
            .with_tool(rng.pose());
        let q = rng.joints::<6>();
        let frames = chain.link_frames(&q);
        let tip = frames[5] * chain.tool;
        assert!((tip.to_homogeneous() - chain.forward(&q).to_homogeneous()).norm() < 1e-14);
        // Frame {1} is the first link transform applied to the base.
        let first = chain.base * chain.links[0].transform(Convention::Standard, q[0]);
        assert!((frames[0].to_homogeneous() - first.to_homogeneous()).norm() < 1e-15);
        assert_eq!(chain.dof(), 6);
    }

    #[test]
    fn chain_without_joints_is_base_times_tool() {
        let mut rng = Rng::new(23);
        let (base, tool) = (rng.pose(), rng.pose());
        let chain = DhChain::<f64, 0>::new(Convention::Modified, [])
            .with_base(base)
            .with_tool(tool);
        assert!(
            (chain.forward(&[]).to_homogeneous() - (base * tool).to_homogeneous()).norm() < 1e-15
        );
        let vel = chain.velocities(&[], &[]);
        assert_eq!(vel.tool.to_vector(), Vector6::zeros());
        assert_eq!(
            chain
                .static_forces(&[], &Vector6::repeat(1.0))
                .torques
                .len(),
            0
        );
        assert_eq!(chain.dof(), 0);
    }

    #[test]
    fn two_link_in_f32_matches_craig_closed_form() {
        let (l1, l2) = (0.7f32, 0.45f32);
        let link = |a: f32| DhLink {
            alpha: 0.0f32,
            a,
            d: 0.0,
            theta: 0.0,
            joint: Joint::Revolute,
        };
        let arm = DhChain::new(Convention::Modified, [link(0.0), link(l1)])
            .with_tool(IsometryMatrix3::translation(l2, 0.0, 0.0));
        let (t1, t2) = (0.3f32, 1.1f32);
        let j = arm.jacobian_tool(&[t1, t2]);
        let (s2, c2) = t2.sin_cos();
        assert!((j[(0, 0)] - l1 * s2).abs() < 1e-6);
        assert!((j[(1, 0)] - (l1 * c2 + l2)).abs() < 1e-6);
        assert!((j[(1, 1)] - l2).abs() < 1e-6);
        let px = l1 * t1.cos() + l2 * (t1 + t2).cos();
        assert!((arm.forward(&[t1, t2]).translation.x - px).abs() < 1e-6);
        let tau = arm.static_forces(
            &[t1, t2],
            &SVector::<f32, 6>::new(1.0, 2.0, 0.0, 0.0, 0.0, 0.0),
        );
        assert!((tau.torques[0] - (l1 * s2 + 2.0 * (l2 + l1 * c2))).abs() < 1e-5);
    }

    #[test]
    fn twist_and_wrench_round_trip_through_vectors() {
        let x = Vector6::new(1.0, 2.0, 3.0, 4.0, 5.0, 6.0);
        let twist = Twist::from_vector(&x);
        assert_eq!(twist.v, Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(twist.w, Vector3::new(4.0, 5.0, 6.0));
        assert_eq!(twist.to_vector(), x);
        let wrench = Wrench::from_vector(&x);
        assert_eq!(wrench.f, Vector3::new(1.0, 2.0, 3.0));
        assert_eq!(wrench.to_vector(), x);
    }
}
