//! Inverse kinematics: joint positions that put the tool frame {T} at a target pose in {B},
//! within the joint limits, by a damped Gauss-Newton (Levenberg-Marquardt) iteration on the
//! robot's own forward kinematics and Jacobian.
//!
//! [`solve`] is written once for every robot that implements [`IkRobot`]: [`DhChain`] here, and
//! each `robot!` struct, whose `inverse_kinematics` method calls it; a tree's (or a table's
//! named frames') `inverse_kinematics_<frame>` solves each frame through [`Frame`], or through
//! [`PathFrame`] over the joints of the frame's path. It runs on the stack,
//! allocates nothing and does not panic, in `f32` and `f64`.
//!
//! Frames and units as in [`crate::chain`]: {B} the fixed base frame, {T} the tool frame;
//! positions in \[m\] (or the table's length unit), angles in \[rad\], joint positions in
//! \[rad\] (revolute) or \[m\] (prismatic).
//!
//! # How it solves
//!
//! Each iteration evaluates the pose and the Jacobian in one call (so the trigonometry is paid
//! once), takes the error to the target, the position difference and the rotation vector of
//! the rotation still to make (the log map of SO(3) x R^3; why not SE(3)'s is said at
//! `pose_error`), and steps by damped least squares:
//! `dq = argmin |J dq - e|^2 + lambda |dq|^2`, the minimal-norm step for a redundant arm.
//!
//! The damping follows Sugihara (2011), "Solvability-unconcerned inverse kinematics by the
//! Levenberg-Marquardt method" (IEEE T-RO 27(5)): `lambda = c |e|^2 + bias`. Tied to the error,
//! it is large far from the target or at an unreachable one, where it keeps steps short and the
//! iteration stable across singularities, and it vanishes near a solution, where the
//! convergence becomes quadratic even when the solutions are not isolated, as for a redundant
//! arm (Yamashita and Fukushima 2001, the result Sugihara builds on); plain damped least
//! squares with a fixed lambda converges only linearly there, and Gauss-Newton without
//! damping is unstable at singularities. Sugihara keeps the bias fixed; here it adapts as in
//! Levenberg-Marquardt proper (Nielsen 1999): a step that does not lower the error is refused
//! and the bias raised, a step that does lowers it, so no iterate is worse than the last.
//!
//! Joint limits: every iterate is projected onto them (the projected Levenberg-Marquardt method
//! of Kanzow, Yamashita and Fukushima 2004), and a joint that a step would push through a limit
//! is held at it while the step is solved again for the others (Baerlocher and Boulic's
//! clamping loop, 2004), so that the others make up what it cannot do; continuous joints are
//! wrapped to (-pi, pi]. An attempt that stops making progress (a local minimum) ends early,
//! and the solver restarts from a pseudo-random configuration within the limits, drawn from a
//! generator seeded by [`IkOptions::restart_seed`]: random restarts are what make a local method
//! solve almost every reachable pose (Beeson and Ames 2015, TRAC-IK).

mod joints;
mod pose;
mod solver;
mod step;

use core::fmt;

use nalgebra::{IsometryMatrix3, SMatrix};

use crate::chain::{DhChain, Joint};
use crate::Real;

/// Every row of the geometric Jacobian, `[vx, vy, vz, wx, wy, wz]`: the full pose.
pub const ALL_ROWS: [usize; 6] = [0, 1, 2, 3, 4, 5];

/// The frame whose coordinates a task's rows are taken in.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum TaskFrame {
    /// The fixed base frame {B}.
    Base,
    /// The tool frame {T}: `[vx, vy, vz, wx, wy]` lets the tool turn freely about its own z.
    Tool,
}

/// What [`solve`] needs of a robot: its pose and Jacobian in one call, its joints and limits,
/// and the task to solve.
///
/// A `robot!` struct implements it in a few lines from what it already has
/// (`forward_and_jacobian`, `JOINT_LIMITS` and its `task:`); [`DhChain`] implements it here.
pub trait IkRobot<T: Real, const N: usize> {
    /// The pose of {T} in {B} and the geometric Jacobian in {B} at joint positions `q`, as
    /// [`crate::Kinematics::forward`] and [`crate::Kinematics::jacobian`] give them: rows
    /// `[vx, vy, vz, wx, wy, wz]`, the velocity of {T}'s origin \[m/s\] and the angular
    /// velocity of {T} \[rad/s\] per unit joint rate.
    fn forward_and_jacobian(&self, q: &[T; N]) -> (IsometryMatrix3<T>, SMatrix<T, 6, N>);

    /// Each joint's kind: a revolute joint without limits is continuous (the solver wraps it
    /// to (-pi, pi]), a prismatic joint without limits is unbounded.
    fn joints(&self) -> [Joint; N];

    /// Each joint's (lower, upper) position limit \[rad or m\], as [`crate::RobotInfo`]'s
    /// `JOINT_LIMITS`: entry i is joint i's, `None` (or a missing entry) means none. Entries
    /// beyond N are ignored. The default: no limits.
    fn joint_limits(&self) -> &[Option<(f64, f64)>] {
        &[]
    }

    /// The rows of `[vx, vy, vz, wx, wy, wz]` (indices 0 to 5) the task holds, in
    /// [`IkRobot::task_frame`]: `[0, 1, 2]` places the tool origin and leaves its orientation
    /// free. The default: [`ALL_ROWS`], the full pose.
    fn task_rows(&self) -> &[usize] {
        &ALL_ROWS
    }

    /// The frame of [`IkRobot::task_rows`]. The default: [`TaskFrame::Base`].
    fn task_frame(&self) -> TaskFrame {
        TaskFrame::Base
    }
}

impl<T: Real, const N: usize> IkRobot<T, N> for DhChain<T, N> {
    fn forward_and_jacobian(&self, q: &[T; N]) -> (IsometryMatrix3<T>, SMatrix<T, 6, N>) {
        (self.forward(q), self.jacobian(q))
    }

    fn joints(&self) -> [Joint; N] {
        self.links.map(|link| link.joint)
    }
}

impl<T: Real, const N: usize> DhChain<T, N> {
    /// Joint positions that put {T} at `target` (in {B}), starting from `seed`: see [`solve`].
    /// A chain has no joint limits: wrap it in [`Restricted`] to give it some.
    pub fn inverse_kinematics(
        &self,
        target: &IsometryMatrix3<T>,
        seed: &[T; N],
        options: &IkOptions<T>,
    ) -> Result<IkSolution<T, N>, IkError<T, N>> {
        solve(self, target, seed, options)
    }
}

/// Kinematics given as up to three outputs (`robot!`'s `forward:`), seen by [`solve`] as a
/// position: the outputs are the translation of a pose whose rotation is the identity, their
/// Jacobian its linear rows, and the task those rows. The solver then drives the outputs to
/// the target within [`IkOptions::position_tolerance`], in the outputs' own units (an angle
/// output in radians), with the joint limits, restarts and guarantees of any robot.
pub struct Outputs<'a, F, const M: usize, const N: usize> {
    outputs: F,
    joints: [Joint; N],
    limits: &'a [Option<(f64, f64)>],
}

impl<'a, F, const M: usize, const N: usize> Outputs<'a, F, M, N> {
    /// `outputs(q)` gives the outputs and their M x N Jacobian at `q`; M is at most 3.
    pub fn new(outputs: F, joints: [Joint; N], limits: &'a [Option<(f64, f64)>]) -> Self {
        Outputs { outputs, joints, limits }
    }
}

impl<T: Real, F, const M: usize, const N: usize> IkRobot<T, N> for Outputs<'_, F, M, N>
where
    F: Fn(&[T; N]) -> (nalgebra::SVector<T, M>, SMatrix<T, M, N>),
{
    fn forward_and_jacobian(&self, q: &[T; N]) -> (IsometryMatrix3<T>, SMatrix<T, 6, N>) {
        let (y, j) = (self.outputs)(q);
        (position(&y), SMatrix::<T, 6, N>::from_fn(|r, c| if r < M && r < 3 { j[(r, c)] } else { T::zero() }))
    }

    fn joints(&self) -> [Joint; N] {
        self.joints
    }

    fn joint_limits(&self) -> &[Option<(f64, f64)>] {
        self.limits
    }

    fn task_rows(&self) -> &[usize] {
        ALL_ROWS.get(..M.min(3)).unwrap_or(&ALL_ROWS[..0])
    }
}

/// Up to three outputs as the translation of a pose without rotation.
fn position<T: Real, const M: usize>(y: &nalgebra::SVector<T, M>) -> IsometryMatrix3<T> {
    let at = |i: usize| if i < M { y[i] } else { T::zero() };
    IsometryMatrix3::translation(at(0), at(1), at(2))
}

/// Joint positions at which `robot`'s outputs are `target`, starting from `seed` (see
/// [`Outputs`] and [`solve`]). More than three outputs are [`IkError::InvalidInput`].
pub fn solve_outputs<T: Real, F, const M: usize, const N: usize>(
    robot: &Outputs<'_, F, M, N>,
    target: &nalgebra::SVector<T, M>,
    seed: &[T; N],
    options: &IkOptions<T>,
) -> Result<IkSolution<T, N>, IkError<T, N>>
where
    F: Fn(&[T; N]) -> (nalgebra::SVector<T, M>, SMatrix<T, M, N>),
{
    if M > 3 || M == 0 {
        return Err(IkError::InvalidInput);
    }
    solve(robot, &position(target), seed, options)
}

/// One frame of a robot with several (a tree's tips, a table's `frames:`), seen by [`solve`]
/// as the tool: `kinematics(q)` gives the frame's pose and its 6 x N Jacobian over the
/// joints, as `forward_<frame>` and `jacobian_<frame>` do. A joint off the frame's path has a
/// zero column, so the solver's minimal-norm steps and its restarts leave it where the seed
/// has it. A generated `inverse_kinematics_<frame>` solves through this.
pub struct Frame<'a, F, const N: usize> {
    kinematics: F,
    joints: [Joint; N],
    limits: &'a [Option<(f64, f64)>],
}

impl<'a, F, const N: usize> Frame<'a, F, N> {
    /// `kinematics(q)` gives the frame's pose and Jacobian at `q`.
    pub fn new(kinematics: F, joints: [Joint; N], limits: &'a [Option<(f64, f64)>]) -> Self {
        Frame { kinematics, joints, limits }
    }
}

impl<T: Real, F, const N: usize> IkRobot<T, N> for Frame<'_, F, N>
where
    F: Fn(&[T; N]) -> (IsometryMatrix3<T>, SMatrix<T, 6, N>),
{
    fn forward_and_jacobian(&self, q: &[T; N]) -> (IsometryMatrix3<T>, SMatrix<T, 6, N>) {
        (self.kinematics)(q)
    }

    fn joints(&self) -> [Joint; N] {
        self.joints
    }

    fn joint_limits(&self) -> &[Option<(f64, f64)>] {
        self.limits
    }
}

/// One frame of a tree whose pose depends on P of the robot's N joints, its path: as
/// [`Frame`], but `kinematics(q)` gives the Jacobian's P columns of the path's joints
/// (`path[k]` is column k's joint) and [`solve_path`] steps over those joints only.
///
/// The other joints have zero columns, so [`solve`] on a [`Frame`] leaves them at the seed
/// too; but it pays for them in every step: G1's hand has 10 joints on its path of the
/// humanoid's 29. A generated `inverse_kinematics_<frame>` solves through this when the
/// frame's path is not every joint.
pub struct PathFrame<'a, F, const N: usize, const P: usize> {
    kinematics: F,
    path: [usize; P],
    joints: [Joint; N],
    limits: &'a [Option<(f64, f64)>],
}

impl<'a, F, const N: usize, const P: usize> PathFrame<'a, F, N, P> {
    /// `kinematics(q)` gives the frame's pose and the 6 x P Jacobian of its path's joints at
    /// the N joint positions `q`; `path` names each column's joint, `joints` and `limits` are
    /// all N joints' (as [`IkRobot::joints`] and [`IkRobot::joint_limits`]).
    pub fn new(kinematics: F, path: [usize; P], joints: [Joint; N], limits: &'a [Option<(f64, f64)>]) -> Self {
        PathFrame { kinematics, path, joints, limits }
    }
}

/// The path's joints as a robot of their own: the other joints held at `held`.
struct OnPath<'f, 'a, T, F, const N: usize, const P: usize> {
    frame: &'f PathFrame<'a, F, N, P>,
    held: [T; N],
    limits: [Option<(f64, f64)>; P],
}

impl<T: Real, F, const N: usize, const P: usize> IkRobot<T, P> for OnPath<'_, '_, T, F, N, P>
where
    F: Fn(&[T; N]) -> (IsometryMatrix3<T>, SMatrix<T, 6, P>),
{
    fn forward_and_jacobian(&self, q: &[T; P]) -> (IsometryMatrix3<T>, SMatrix<T, 6, P>) {
        (self.frame.kinematics)(&self.frame.joined(&self.held, q))
    }

    fn joints(&self) -> [Joint; P] {
        let mut kinds = [Joint::Revolute; P];
        for (kind, &i) in kinds.iter_mut().zip(&self.frame.path) {
            *kind = self.frame.joints.get(i).copied().unwrap_or(Joint::Revolute);
        }
        kinds
    }

    fn joint_limits(&self) -> &[Option<(f64, f64)>] {
        &self.limits
    }
}

impl<F, const N: usize, const P: usize> PathFrame<'_, F, N, P> {
    /// `held` with the path's joints at `q`.
    fn joined<T: Copy>(&self, held: &[T; N], q: &[T; P]) -> [T; N] {
        let mut all = *held;
        for (&i, &x) in self.path.iter().zip(q) {
            if let Some(slot) = all.get_mut(i) {
                *slot = x;
            }
        }
        all
    }

    /// Whether every column names a joint, and no joint twice.
    fn path_is_valid(&self) -> bool {
        let mut seen = [false; N];
        self.path.iter().all(|&i| seen.get_mut(i).is_some_and(|s| !core::mem::replace(s, true)))
    }
}

/// Joint positions that put `frame` at `target`, starting from `seed`: [`solve`] over the
/// path's joints, every other joint kept at its seed (moved within its limits if it is
/// outside them, by whole turns where that is enough, else to the nearer limit, and a
/// continuous joint wrapped: as [`solve`] does with the seed). Its steps are those of
/// [`solve`] on the [`Frame`] of all N columns, whose other columns are zero; a restart draws
/// its configuration for the path's joints only, so once one has restarted the two may part.
/// A path that names a joint beyond N, or one twice, is [`IkError::InvalidInput`].
pub fn solve_path<T: Real, F, const N: usize, const P: usize>(
    frame: &PathFrame<'_, F, N, P>,
    target: &IsometryMatrix3<T>,
    seed: &[T; N],
    options: &IkOptions<T>,
) -> Result<IkSolution<T, N>, IkError<T, N>>
where
    F: Fn(&[T; N]) -> (IsometryMatrix3<T>, SMatrix<T, 6, P>),
{
    if !frame.path_is_valid() || !seed.iter().all(|x| x.is_finite()) {
        return Err(IkError::InvalidInput);
    }
    let mut held = *seed;
    for (i, (q, &joint)) in held.iter_mut().zip(&frame.joints).enumerate() {
        let range = joints::Range::new(joint, frame.limits.get(i).copied().flatten()).ok_or(IkError::InvalidInput)?;
        *q = range.project(*q);
    }
    let mut limits = [None; P];
    let mut path_seed = [T::zero(); P];
    for ((limit, q), &i) in limits.iter_mut().zip(&mut path_seed).zip(&frame.path) {
        *limit = frame.limits.get(i).copied().flatten();
        *q = seed.get(i).copied().unwrap_or_else(T::zero);
    }
    let robot = OnPath { frame, held, limits };
    let widen = |s: IkSolution<T, P>| IkSolution {
        q: frame.joined(&held, &s.q),
        iterations: s.iterations,
        restarts: s.restarts,
        position_error: s.position_error,
        orientation_error: s.orientation_error,
    };
    match solve(&robot, target, &path_seed, options) {
        Ok(s) => Ok(widen(s)),
        Err(IkError::NotConverged(s)) => Err(IkError::NotConverged(widen(s))),
        Err(IkError::InvalidInput) => Err(IkError::InvalidInput),
    }
}

/// A robot seen with the joint limits, or the task, the caller chooses instead of its own:
/// tighter limits than the URDF's for one job, limits for a [`DhChain`] (which has none), or a
/// position-only task for an arm that declares the full pose.
#[derive(Clone, Copy, Debug)]
pub struct Restricted<'a, R: ?Sized> {
    robot: &'a R,
    limits: Option<&'a [Option<(f64, f64)>]>,
    task: Option<(&'a [usize], TaskFrame)>,
}

impl<'a, R: ?Sized> Restricted<'a, R> {
    /// `robot` with its own limits and task.
    pub fn new(robot: &'a R) -> Self {
        Restricted {
            robot,
            limits: None,
            task: None,
        }
    }

    /// The same with these joint limits instead, as [`IkRobot::joint_limits`].
    pub fn with_limits(mut self, limits: &'a [Option<(f64, f64)>]) -> Self {
        self.limits = Some(limits);
        self
    }

    /// The same with this task instead, as [`IkRobot::task_rows`] and [`IkRobot::task_frame`].
    pub fn with_task(mut self, rows: &'a [usize], frame: TaskFrame) -> Self {
        self.task = Some((rows, frame));
        self
    }
}

impl<T: Real, R: IkRobot<T, N> + ?Sized, const N: usize> IkRobot<T, N> for Restricted<'_, R> {
    fn forward_and_jacobian(&self, q: &[T; N]) -> (IsometryMatrix3<T>, SMatrix<T, 6, N>) {
        self.robot.forward_and_jacobian(q)
    }

    fn joints(&self) -> [Joint; N] {
        self.robot.joints()
    }

    fn joint_limits(&self) -> &[Option<(f64, f64)>] {
        self.limits.unwrap_or_else(|| self.robot.joint_limits())
    }

    fn task_rows(&self) -> &[usize] {
        self.task
            .map_or_else(|| self.robot.task_rows(), |(rows, _)| rows)
    }

    fn task_frame(&self) -> TaskFrame {
        self.task
            .map_or_else(|| self.robot.task_frame(), |(_, frame)| frame)
    }
}

/// How hard [`solve`] tries, and what counts as solved.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkOptions<T> {
    /// Largest distance accepted between {T}'s origin and the target's \[m\] (over the task's
    /// position rows). Default `1e-5`.
    pub position_tolerance: T,
    /// Largest rotation angle accepted between {T} and the target frame \[rad\] (over the
    /// task's orientation rows). Default `1e-5`.
    pub orientation_tolerance: T,
    /// Iterations of one attempt, each one evaluation of the pose and the Jacobian. Default 100.
    pub max_iterations: usize,
    /// Attempts from pseudo-random configurations after the one from the seed. Default 50.
    pub max_restarts: usize,
    /// Seeds the generator of the restart configurations: the same seed, the same answer.
    pub restart_seed: u64,
    /// How strongly a redundant arm is pulled towards the seed in the Jacobian's null space,
    /// in \[0, 1\]. Once an attempt has reached the tolerances it goes on stepping, each step
    /// moving the joints by this fraction of their distance to the seed where the task does not
    /// see it (and correcting the task), until the pull has little left to move; the answer is
    /// the last configuration within the tolerances. Default 0, no pull: the answer is where
    /// the minimal-norm steps from the seed first reach the target.
    pub null_space_pull: T,
    /// Wall-clock budget from the start of the call: when it is spent the solver returns what
    /// it has (as [`IkError::NotConverged`] unless it has converged). Default `None`.
    #[cfg(feature = "std")]
    pub deadline: Option<std::time::Duration>,
}

impl<T: Real> Default for IkOptions<T> {
    fn default() -> Self {
        IkOptions {
            position_tolerance: T::lit(1e-5),
            orientation_tolerance: T::lit(1e-5),
            max_iterations: 100,
            max_restarts: 50,
            restart_seed: 0x5eed,
            null_space_pull: T::zero(),
            #[cfg(feature = "std")]
            deadline: None,
        }
    }
}

/// Joint positions that reach a target, and how they were found.
///
/// The errors are those of `q` over the task's rows: the distance between {T}'s origin and the
/// target's \[m\], and the angle of the rotation that takes {T} to the target frame \[rad\] (the
/// norm of its rotation vector, restricted to the task's orientation rows in the task's frame).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IkSolution<T, const N: usize> {
    /// Joint positions \[rad or m\], within the limits; continuous joints in (-pi, pi].
    pub q: [T; N],
    /// Iterations over all attempts, each one evaluation of the pose and the Jacobian.
    pub iterations: usize,
    /// Attempts after the first, from pseudo-random configurations.
    pub restarts: usize,
    /// Remaining position error \[m\].
    pub position_error: T,
    /// Remaining orientation error \[rad\].
    pub orientation_error: T,
}

/// Why [`solve`] returned no solution.
#[derive(Clone, Copy, Debug, PartialEq)]
#[non_exhaustive]
pub enum IkError<T, const N: usize> {
    /// A target or seed with an entry that is not finite, a target rotation that is not
    /// orthonormal with determinant +1, options out of range (a tolerance or pull that is
    /// negative or not finite, a pull above 1), or a robot whose limits are not intervals
    /// or whose task names a row beyond 5.
    InvalidInput,
    /// No attempt reached the tolerances within the budget: the best configuration found
    /// (the one of least error, within the limits and finite) and its errors.
    NotConverged(IkSolution<T, N>),
}

impl<T: Real, const N: usize> fmt::Display for IkError<T, N> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            IkError::InvalidInput => f.write_str(
                "invalid inverse kinematics input: a target or seed that is not finite, a \
                 rotation that is not orthonormal, or options or robot data out of range",
            ),
            IkError::NotConverged(best) => write!(
                f,
                "inverse kinematics did not converge: best position error {} m, orientation \
                 error {} rad after {} iterations and {} restarts",
                best.position_error, best.orientation_error, best.iterations, best.restarts
            ),
        }
    }
}

#[cfg(feature = "std")]
impl<T: Real, const N: usize> std::error::Error for IkError<T, N> {}

/// Joint positions that put {T} at `target` (a pose in {B}), starting from `seed` \[rad or m\].
///
/// Solves the robot's task ([`IkRobot::task_rows`]) to within the options' tolerances, by the
/// damped iteration of the [module documentation](self), from `seed` (projected onto the
/// limits) and then, while that has not converged, from up to `max_restarts` pseudo-random
/// configurations within the limits. The returned `q` is always within the limits and finite.
///
/// # Errors
///
/// [`IkError::InvalidInput`] for a target or seed that is not finite, a rotation that is not
/// orthonormal, or options or robot data out of range; [`IkError::NotConverged`], holding the
/// best configuration found, when no attempt reached the tolerances (an unreachable pose, or a
/// budget too small).
pub fn solve<T: Real, R: IkRobot<T, N> + ?Sized, const N: usize>(
    robot: &R,
    target: &IsometryMatrix3<T>,
    seed: &[T; N],
    options: &IkOptions<T>,
) -> Result<IkSolution<T, N>, IkError<T, N>> {
    solver::Problem::new(robot, target, seed, options)
        .ok_or(IkError::InvalidInput)?
        .solve()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::fixtures::{self, Rng};
    use core::f64::consts::PI;

    const L1: f64 = 0.7;
    const L2: f64 = 0.45;

    #[test]
    fn planar_two_link_position_task_lands_on_a_closed_form_solution() {
        // Craig's 2R arm, task (vx, vy): the law of cosines gives the two answers,
        // q2 = +-acos((x^2 + y^2 - l1^2 - l2^2) / (2 l1 l2)),
        // q1 = atan2(y, x) - atan2(l2 s2, l1 + l2 c2).
        let arm = fixtures::two_link(L1, L2);
        let planar = Restricted::new(&arm).with_task(&[0, 1], TaskFrame::Base);
        let mut rng = Rng::new(61);
        for _ in 0..50 {
            let (radius, heading) = (
                rng.uniform(L1 - L2 + 0.01, L1 + L2 - 0.01),
                rng.uniform(-PI, PI),
            );
            let (x, y) = (radius * heading.cos(), radius * heading.sin());
            let target = IsometryMatrix3::translation(x, y, 0.0);
            let s = solve(&planar, &target, &[0.3, 0.5], &IkOptions::default()).unwrap();
            let c2 = (x * x + y * y - L1 * L1 - L2 * L2) / (2.0 * L1 * L2);
            let matches = [1.0, -1.0].iter().any(|sign| {
                let q2 = sign * c2.acos();
                let q1 = y.atan2(x) - (L2 * q2.sin()).atan2(L1 + L2 * q2.cos());
                joints::wrap(s.q[0] - q1).abs() < 1e-4 && joints::wrap(s.q[1] - q2).abs() < 1e-4
            });
            assert!(matches, "{:?} for ({x}, {y})", s.q);
            assert!(s.position_error <= 1e-5 && s.orientation_error == 0.0);
        }
    }

    #[test]
    fn unequal_tolerances_are_each_met() {
        // Orientation rows weighted by 1e-4 / 1e-2: both tolerances hold, measured apart.
        let puma = fixtures::puma560();
        let options = IkOptions {
            position_tolerance: 1e-4,
            orientation_tolerance: 1e-2,
            ..IkOptions::default()
        };
        let mut rng = Rng::new(62);
        for _ in 0..50 {
            let target = puma.forward(&rng.joints::<6>());
            let s = solve(&puma, &target, &[0.0; 6], &options).unwrap();
            let reached = puma.forward(&s.q);
            let dp = (reached.translation.vector - target.translation.vector).norm();
            let angle = reached.rotation.rotation_to(&target.rotation).angle();
            assert!(dp <= 1e-4 && angle <= 1e-2 + 1e-9, "{dp} m, {angle} rad");
        }
    }

    #[test]
    fn a_chain_without_joints_is_solved_only_where_it_is() {
        let (base, tool) = (
            IsometryMatrix3::translation(0.1, 0.2, 0.3),
            IsometryMatrix3::translation(0.0, 0.0, 0.5),
        );
        let fixed = DhChain::<f64, 0>::new(crate::chain::Convention::Modified, [])
            .with_base(base)
            .with_tool(tool);
        let s = solve(&fixed, &(base * tool), &[], &IkOptions::default()).unwrap();
        assert_eq!((s.iterations, s.restarts), (0, 0));
        let elsewhere = IsometryMatrix3::translation(1.0, 0.0, 0.0);
        let options = IkOptions {
            max_restarts: 3,
            ..IkOptions::default()
        };
        assert!(matches!(
            solve(&fixed, &elsewhere, &[], &options),
            Err(IkError::NotConverged(_))
        ));
    }

    /// The PUMA's six joints as columns 1, 2, 4, 5, 6, 7 of a robot of nine.
    const PATH: [usize; 6] = [1, 2, 4, 5, 6, 7];

    /// The pose and the full 6 x 9 Jacobian of [`PATH`]'s robot (zero columns off the path).
    fn puma_in_nine(q: &[f64; 9]) -> (IsometryMatrix3<f64>, SMatrix<f64, 6, 9>) {
        let (pose, j) = puma_on_path(q);
        let mut wide = SMatrix::<f64, 6, 9>::zeros();
        for (k, &i) in PATH.iter().enumerate() {
            wide.set_column(i, &j.column(k));
        }
        (pose, wide)
    }

    /// The pose and the path's six columns.
    fn puma_on_path(q: &[f64; 9]) -> (IsometryMatrix3<f64>, SMatrix<f64, 6, 6>) {
        let (puma, own) = (fixtures::puma560(), PATH.map(|i| q[i]));
        (puma.forward(&own), puma.jacobian(&own))
    }

    #[test]
    fn a_path_frame_solves_as_the_frame_of_all_columns_does() {
        let (joints, limits) = ([Joint::Revolute; 9], [Some((-1.0, 1.0)); 9]);
        let (frame, on_path) = (Frame::new(puma_in_nine, joints, &limits), PathFrame::new(puma_on_path, PATH, joints, &limits));
        let mut rng = Rng::new(64);
        let options = IkOptions::default();
        for _ in 0..30 {
            let goal: [f64; 9] = core::array::from_fn(|_| rng.uniform(-1.0, 1.0));
            let target = frame.forward_and_jacobian(&goal).0;
            // The other joints' seeds outside their limits, as a caller may give them.
            let seed: [f64; 9] = core::array::from_fn(|i| if PATH.contains(&i) { goal[i] * 0.8 } else { rng.uniform(-3.0, 3.0) });
            let (a, b) = (solve(&frame, &target, &seed, &options), solve_path(&on_path, &target, &seed, &options));
            let (a, b) = (a.unwrap(), b.unwrap());
            for (i, ((x, y), s)) in a.q.iter().zip(&b.q).zip(&seed).enumerate() {
                assert!((x - y).abs() < 1e-6, "joint {i}: {:?} against {:?}", a.q, b.q);
                // No whole turn brings [-3, 3] within [-1, 1]: a seed outside is clamped.
                assert!(PATH.contains(&i) || *y == s.clamp(-1.0, 1.0), "joint {i} is off the path");
            }
            let reached = frame.forward_and_jacobian(&b.q).0;
            assert!((reached.translation.vector - target.translation.vector).norm() <= 1e-5);
            assert_eq!((a.restarts, b.restarts), (0, 0));
        }
    }

    #[test]
    fn a_path_frame_refuses_a_bad_path_or_seed_and_widens_its_best_answer() {
        let (path, columns) = (puma_on_path, PATH);
        let (joints, limits) = ([Joint::Revolute; 9], [None; 9]);
        let options = IkOptions::default();
        let target = fixtures::puma560().forward(&[0.1; 6]);
        let seed = [0.2; 9];
        let mut nan = seed;
        nan[0] = f64::NAN; // off the path
        assert!(matches!(solve_path(&PathFrame::new(&path, columns, joints, &limits), &target, &nan, &options), Err(IkError::InvalidInput)));
        for bad in [[1, 2, 4, 5, 6, 9], [1, 2, 4, 5, 6, 6]] {
            assert!(matches!(solve_path(&PathFrame::new(&path, bad, joints, &limits), &target, &seed, &options), Err(IkError::InvalidInput)));
        }
        let far = IsometryMatrix3::translation(5.0, 0.0, 0.0);
        let few = IkOptions { max_restarts: 2, ..options };
        match solve_path(&PathFrame::new(&path, columns, joints, &limits), &far, &seed, &few) {
            Err(IkError::NotConverged(best)) => {
                assert!(best.position_error > 1.0);
                // Continuous joints off the path are wrapped; these stay at the seed.
                for i in [0, 3, 8] {
                    assert_eq!(best.q[i], 0.2);
                }
            }
            other => panic!("a pose 5 m away: {other:?}"),
        }
    }

    #[test]
    fn a_seed_already_at_the_target_takes_no_iteration() {
        let puma = fixtures::puma560();
        let q = [0.1, -0.4, 0.3, 0.2, 0.5, -0.6];
        let s = solve(&puma, &puma.forward(&q), &q, &IkOptions::default()).unwrap();
        assert_eq!((s.q, s.iterations, s.restarts), (q, 0, 0));
    }

    #[test]
    fn a_prismatic_joint_without_limits_is_solved_unwrapped() {
        // The Stanford arm's third joint slides; a target far along it needs a value beyond pi.
        let stanford = fixtures::stanford();
        let q = [0.4, -0.7, 4.2, 0.3, 0.9, -0.2];
        let target = stanford.forward(&q);
        let s = solve(
            &stanford,
            &target,
            &[0.0, 0.0, 1.0, 0.0, 0.0, 0.0],
            &IkOptions::default(),
        )
        .unwrap();
        let reached = stanford.forward(&s.q);
        assert!((reached.translation.vector - target.translation.vector).norm() <= 1e-5);
        assert!(s.q[2] > PI);
    }

    #[test]
    fn tasks_with_rows_beyond_five_or_limits_that_are_not_intervals_are_invalid() {
        let puma = fixtures::puma560();
        let target = puma.forward(&[0.0; 6]);
        let options = IkOptions::default();
        let bad_row = Restricted::new(&puma).with_task(&[0, 6], TaskFrame::Base);
        assert_eq!(
            solve(&bad_row, &target, &[0.0; 6], &options),
            Err(IkError::InvalidInput)
        );
        let reversed = [Some((1.0, -1.0)); 6];
        let bad_limits = Restricted::new(&puma).with_limits(&reversed);
        assert_eq!(
            solve(&bad_limits, &target, &[0.0; 6], &options),
            Err(IkError::InvalidInput)
        );
        let pull = IkOptions {
            null_space_pull: 1.5,
            ..IkOptions::default()
        };
        assert_eq!(
            solve(&puma, &target, &[0.0; 6], &pull),
            Err(IkError::InvalidInput)
        );
        let tolerance = IkOptions {
            position_tolerance: -1.0,
            ..IkOptions::default()
        };
        assert_eq!(
            solve(&puma, &target, &[0.0; 6], &tolerance),
            Err(IkError::InvalidInput)
        );
    }

    #[test]
    fn errors_say_what_went_wrong() {
        let invalid: IkError<f64, 1> = IkError::InvalidInput;
        assert!(std::format!("{invalid}").starts_with("invalid inverse kinematics input"));
        let best = IkSolution {
            q: [0.5],
            iterations: 12,
            restarts: 3,
            position_error: 0.25,
            orientation_error: 0.5,
        };
        let text = std::format!("{}", IkError::NotConverged(best));
        assert!(
            text.contains("0.25 m") && text.contains("0.5 rad") && text.contains("12 iterations")
        );
    }
}
