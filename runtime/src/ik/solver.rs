//! The iteration behind [`solve`](super::solve): one solve's checked problem, its attempts
//! (reach the target, then settle towards the seed), the damped step with joints held at
//! their limits, and the restarts.
//!
//! Frames and units as in [`super`]; errors, Jacobians and the damping are in the task's
//! weighted rows (position \[m\], orientation scaled to metres by the tolerances' ratio).

use nalgebra::{IsometryMatrix3, SMatrix, SVector, Vector3, Vector6};

use super::joints::{Range, SplitMix};
use super::{pose, step, IkError, IkOptions, IkRobot, IkSolution, TaskFrame};
use crate::transform::stack;
use crate::Real;

/// The weight of the error in the damping, `lambda = ERROR_DAMPING |e|^2 + bias`.
///
/// Sugihara's is 1. On the arms of the tests (poses from the middle of the limits) 0.1 halved
/// the iterations when it was chosen (31 to 15 on the UR5, 48 to 24 on the Panda): the error
/// term still dominates far from the target, where it matters, without crawling there.
const ERROR_DAMPING: f64 = 0.1;

/// The bias of an attempt's first step \[m^2\], and its bounds. Small, so that a seed near
/// the answer (tracking) converges in two or three steps; 1e-3, Sugihara's, takes one more.
const BIAS_START: f64 = 1e-4;
/// Nearer still, the first bias is this times the squared error, so that the first steps
/// are Gauss-Newton's: seeds 0.05 rad off took 2.3 iterations instead of 2.5 on the UR5 and
/// the Panda, and cold starts, whose error is large, are as before.
const BIAS_START_PER_COST: f64 = 1e-3;
const BIAS_MIN: f64 = 1e-12;
/// Past this the step is negligible against the Jacobian's own scale (about 1 m^2 for an arm
/// of a metre): the attempt is stuck.
const BIAS_MAX: f64 = 1e4;

/// The factors of the bias after a good step and after a refused one. A refused step costs a
/// whole evaluation, so the bias rises steeply and falls slowly: on every arm of the tests 30
/// took fewer iterations and restarts than 10 (the Panda 13.2 and 0.52 against 12.5 and 0.40).
const BIAS_DOWN: f64 = 0.5;
const BIAS_UP: f64 = 30.0;

/// An attempt that has not brought its squared error below `STALL_RATIO` of what it was
/// `STALL_WINDOW` iterations earlier has stalled (a local minimum, or a slow crawl along a
/// limit): a restart from elsewhere is cheaper than waiting, since from a random start most
/// attempts converge in about ten steps.
const STALL_WINDOW: usize = 3;
const STALL_RATIO: f64 = 0.8;

/// A solved attempt with a null-space pull has settled when a step (and the steps it takes to
/// be solved again) no longer brings the joints this fraction of their distance nearer the
/// seed. With a pull of 0.5 a step halves the part of that distance the task does not see.
const SETTLED: f64 = 0.01;

/// How many steps a settling attempt may take to be solved again before it gives up and
/// keeps its last solved state. A pull of 0.5 halves its steps, so their second-order error
/// falls fourfold a step: from 5 mm (a 0.1 rad step on an arm of a metre) below 1e-5 m in five.
const SETTLE_WINDOW: usize = 8;

/// One solve's checked inputs.
pub(super) struct Problem<'a, T: Real, R: ?Sized, const N: usize> {
    robot: &'a R,
    target: IsometryMatrix3<T>,
    /// The seed, projected onto the limits.
    seed: [T; N],
    ranges: [Range<T>; N],
    /// 1 for a task row, 0 for another.
    mask: Vector6<T>,
    /// Each row's weight in the least-squares error: the mask, with the orientation rows
    /// scaled by `position_tolerance / orientation_tolerance` so that an error at either
    /// tolerance weighs the same (1 for the defaults).
    weights: Vector6<T>,
    /// Whether any weight differs from 1 (a partial task, or tolerances that differ).
    weighted: bool,
    in_tool: bool,
    options: &'a IkOptions<T>,
    clock: Clock,
}

/// One configuration and how far it is from the target, in the task's rows and frame.
#[derive(Clone, Copy)]
struct State<T, const N: usize> {
    /// The pose, and the weighted task Jacobian (rows outside the task are zero): the robot's
    /// answer, kept as it returns it so that it is written here in place.
    kinematics: (IsometryMatrix3<T>, SMatrix<T, 6, N>),
    /// The weighted task error.
    error: Vector6<T>,
    at: Outcome<T, N>,
}

impl<T: Real, const N: usize> State<T, N> {
    fn zeros() -> Self {
        State {
            kinematics: (IsometryMatrix3::identity(), SMatrix::zeros()),
            error: Vector6::zeros(),
            at: Outcome {
                q: [T::zero(); N],
                cost: T::zero(),
                position_error: T::zero(),
                orientation_error: T::zero(),
            },
        }
    }
}

/// What a state is, without its Jacobian: what an attempt hands back and the best answer
/// keeps. A whole [`State`] is several hundred bytes, and copying one (a `memcpy` reading
/// what `evaluate_into` has just stored) was a tenth of a tracked pose's time.
#[derive(Clone, Copy)]
struct Outcome<T, const N: usize> {
    q: [T; N],
    /// `|error|^2`; infinite when that is not finite.
    cost: T,
    position_error: T,
    orientation_error: T,
}

/// The current state and a trial, swapped by index on a good step. One pair serves a
/// solve's every attempt.
struct Pair<T, const N: usize> {
    states: [State<T, N>; 2],
    current: usize,
}

impl<T, const N: usize> Pair<T, N> {
    fn current(&self) -> &State<T, N> {
        &self.states[self.current & 1]
    }

    /// The current state and the trial, mutably.
    fn both(&mut self) -> (&mut State<T, N>, &mut State<T, N>) {
        let [a, b] = &mut self.states;
        if self.current & 1 == 0 {
            (a, b)
        } else {
            (b, a)
        }
    }

    fn accept_trial(&mut self) {
        self.current ^= 1;
    }
}

#[derive(Clone, Copy, Default)]
struct Counters {
    iterations: usize,
    restarts: usize,
}

impl<'a, T: Real, R: IkRobot<T, N> + ?Sized, const N: usize> Problem<'a, T, R, N> {
    /// The checked problem, or `None` for input [`IkError::InvalidInput`] describes.
    pub(super) fn new(
        robot: &'a R,
        target: &IsometryMatrix3<T>,
        seed: &[T; N],
        options: &'a IkOptions<T>,
    ) -> Option<Self> {
        let valid_target = pose::is_valid_pose(target, pose::orthonormal_tolerance());
        let valid_seed = seed.iter().all(|x| x.is_finite());
        let tolerance = |x: T| x.is_finite() && x >= T::zero();
        let pull = options.null_space_pull;
        let valid_options = tolerance(options.position_tolerance)
            && tolerance(options.orientation_tolerance)
            && tolerance(pull)
            && pull <= T::one();
        if !(valid_target && valid_seed && valid_options) {
            return None;
        }
        let ranges = joint_ranges(robot)?;
        let mask = task_mask(robot.task_rows())?;
        let scale = orientation_weight(options);
        let weights = Vector6::from_fn(|i, _| if i < 3 { mask[i] } else { mask[i] * scale });
        let mut projected = *seed;
        for (q, range) in projected.iter_mut().zip(&ranges) {
            *q = range.project(*q);
        }
        Some(Problem {
            robot,
            target: *target,
            seed: projected,
            ranges,
            mask,
            weights,
            weighted: weights.iter().any(|&w| w != T::one()),
            in_tool: robot.task_frame() == TaskFrame::Tool,
            options,
            clock: Clock::start(options),
        })
    }

    /// The attempt from the seed, then restarts while none has converged: the best answer
    /// found, and what it took.
    pub(super) fn solve(&self) -> Result<IkSolution<T, N>, IkError<T, N>> {
        let (best, counters) = self.run();
        let solution = IkSolution {
            q: best.q,
            iterations: counters.iterations,
            restarts: counters.restarts,
            position_error: best.position_error,
            orientation_error: best.orientation_error,
        };
        if self.converged(&best) {
            Ok(solution)
        } else {
            Err(IkError::NotConverged(solution))
        }
    }

    /// The attempts: the best answer and what it took.
    fn run(&self) -> (Outcome<T, N>, Counters) {
        let mut counters = Counters::default();
        let mut rng = SplitMix::new(self.options.restart_seed);
        let mut pair = Pair { states: [State::zeros(); 2], current: 0 };
        let mut best = self.attempt(self.seed, &mut pair, &mut counters);
        let mut idle: Option<[bool; N]> = None;
        while !self.converged(&best)
            && counters.restarts < self.options.max_restarts
            && !self.clock.expired()
        {
            counters.restarts += 1;
            let idle = *idle.get_or_insert_with(|| {
                let (seed, _) = pair.both();
                self.evaluate_into(seed, self.seed);
                self.idle(seed)
            });
            let mut start = self.seed;
            for ((q, range), idle) in start.iter_mut().zip(&self.ranges).zip(&idle) {
                // One draw per joint, idle or not, so that each joint's restart values do
                // not depend on which others are idle.
                let u = rng.unit();
                if !idle {
                    *q = range.sample(u, *q);
                }
            }
            let outcome = self.attempt(start, &mut pair, &mut counters);
            if outcome.cost < best.cost || self.converged(&outcome) {
                best = outcome;
            }
        }
        (best, counters)
    }

    /// The joints whose column of the task Jacobian is zero at `state`. Off the task frame's
    /// path (a tree's other limbs) or not moving the task's rows, they do not move the task:
    /// the steps leave them alone, and so do the restarts, which keep them at the seed
    /// instead of scattering them. (A revolute or prismatic joint on the path of a full-pose
    /// task always has a non-zero column: its axis.)
    fn idle(&self, state: &State<T, N>) -> [bool; N] {
        let mut idle = [false; N];
        for (flag, column) in idle.iter_mut().zip(&state.kinematics.1.data.0) {
            *flag = column.iter().all(|x| *x == T::zero());
        }
        idle
    }

    /// One attempt from `start`, in `pair`: reach the target, then, with a null-space pull,
    /// settle towards the seed; within `max_iterations` in all.
    fn attempt(&self, start: [T; N], pair: &mut Pair<T, N>, counters: &mut Counters) -> Outcome<T, N> {
        let before = counters.iterations;
        let bias = self.reach(start, pair, counters);
        let used = counters.iterations.saturating_sub(before);
        let left = self.options.max_iterations.saturating_sub(used);
        let reached = pair.current().at;
        if self.options.null_space_pull > T::zero() && self.converged(&reached) {
            self.settle(pair, bias, left, counters)
        } else {
            reached
        }
    }

    /// Damped Gauss-Newton from `start` until converged, stalled or out of iterations; the
    /// last state is `pair`'s current one. Returns the bias it ended with.
    fn reach(&self, start: [T; N], pair: &mut Pair<T, N>, counters: &mut Counters) -> T {
        let (state, _) = pair.both();
        self.evaluate_into(state, start);
        let near = T::lit(BIAS_START_PER_COST) * state.at.cost;
        let mut bias = near.clamp(T::lit(BIAS_MIN), T::lit(BIAS_START));
        let (mut window_cost, mut window) = (state.at.cost, 0);
        for _ in 0..self.options.max_iterations {
            let (state, trial) = pair.both();
            if self.converged(&state.at) || self.clock.expired() {
                break;
            }
            counters.iterations = counters.iterations.saturating_add(1);
            let lambda = T::lit(ERROR_DAMPING) * state.at.cost + bias;
            let stepped = self.limited_step(state, lambda, None).map(|next| {
                self.evaluate_into(trial, next);
            });
            if stepped.is_some() && trial.at.cost < state.at.cost {
                pair.accept_trial();
                bias = (bias * T::lit(BIAS_DOWN)).max(T::lit(BIAS_MIN));
            } else {
                bias *= T::lit(BIAS_UP);
                if bias > T::lit(BIAS_MAX) {
                    break;
                }
            }
            window += 1;
            if window == STALL_WINDOW {
                let cost = pair.current().at.cost;
                if cost > T::lit(STALL_RATIO) * window_cost {
                    break;
                }
                (window_cost, window) = (cost, 0);
            }
        }
        bias
    }

    /// From `pair`'s solved current state, steps that pull the joints towards the seed in the
    /// null space, damped by the `bias` that solved it, within `budget` iterations: the last
    /// solved state once a step (and the steps it took to be solved again) no longer brought
    /// them [`SETTLED`] nearer.
    ///
    /// Every step is taken: each moves the joints along the pull and corrects the task to
    /// first order, which leaves it off by the second order of the pull, for the next step to
    /// correct. The pull only comes after the task is solved: before, it would leak into the
    /// task wherever the damping is comparable to the Jacobian's singular values.
    fn settle(&self, pair: &mut Pair<T, N>, bias: T, budget: usize, counters: &mut Counters) -> Outcome<T, N> {
        let mut settled = pair.current().at;
        let mut unsolved_for = 0;
        let keep = T::one() - T::lit(SETTLED);
        for step in 0..budget {
            let (state, trial) = pair.both();
            if self.converged(&state.at) {
                let nearer =
                    self.distance_to_seed(&state.at.q) < keep * self.distance_to_seed(&settled.q);
                if step > 0 && !nearer {
                    break;
                }
                (settled, unsolved_for) = (state.at, 0);
            } else {
                unsolved_for += 1;
                if unsolved_for > SETTLE_WINDOW {
                    break;
                }
            }
            if self.clock.expired() {
                break;
            }
            counters.iterations = counters.iterations.saturating_add(1);
            let lambda = T::lit(ERROR_DAMPING) * state.at.cost + bias;
            let Some(next) = self.limited_step(state, lambda, self.pull(&state.at.q)) else {
                break;
            };
            self.evaluate_into(trial, next);
            pair.accept_trial();
        }
        let last = pair.current().at;
        if self.converged(&last) && self.distance_to_seed(&last.q) < self.distance_to_seed(&settled.q) {
            last
        } else {
            settled
        }
    }

    /// `|seed - q|` \[rad or m\], the short way round for continuous joints.
    fn distance_to_seed(&self, q: &[T; N]) -> T {
        let pairs = q.iter().zip(&self.seed).zip(&self.ranges);
        let squared = pairs.fold(T::zero(), |sum, ((&q, &seed), range)| {
            let d = range.difference(seed, q);
            sum + d * d
        });
        squared.sqrt()
    }

    /// The pose error and Jacobian at `q`, in the task's rows, frame and weights, into `out`.
    fn evaluate_into(&self, out: &mut State<T, N>, q: [T; N]) {
        out.kinematics = self.robot.forward_and_jacobian(&q);
        out.at.q = q;
        let (pose, jacobian) = (&out.kinematics.0, &mut out.kinematics.1);
        out.error = pose::pose_error(&self.target, pose);
        if self.in_tool {
            to_tool(pose.rotation.matrix(), jacobian, &mut out.error);
        }
        let error = &mut out.error;
        let cost = if self.weighted {
            let (position, orientation) = squares(&error.component_mul(&self.mask));
            out.at.position_error = position.sqrt();
            out.at.orientation_error = orientation.sqrt();
            error.component_mul_assign(&self.weights);
            scale_rows(jacobian, &self.weights);
            let (position, orientation) = squares(error);
            position + orientation
        } else {
            // The full pose at unit weights, the common case: nothing to scale.
            let (position, orientation) = squares(error);
            out.at.position_error = position.sqrt();
            out.at.orientation_error = orientation.sqrt();
            position + orientation
        };
        // A Jacobian that is not finite needs no test here: it gives no step.
        out.at.cost = if cost.is_finite() {
            cost
        } else {
            T::lit(f64::INFINITY)
        };
    }

    /// The configuration the damped step from `state` reaches, pulled by `pull` (see
    /// [`step::damped_step`]), with the joints it would push beyond a limit held at that limit
    /// and the step solved again for the others (an active set, as in Baerlocher and Boulic's
    /// clamping loop). Projection alone spends the part of the step a blocked joint cannot
    /// make, which the other joints then never make up: an arm reaching along a limit would
    /// creep, or stall. `None` if no step could be solved.
    fn limited_step(
        &self,
        state: &State<T, N>,
        lambda: T,
        mut pull: Option<SVector<T, N>>,
    ) -> Option<[T; N]> {
        let mut dq = step::damped_step(&state.kinematics.1, &state.error, pull.as_ref(), lambda)?;
        // Most steps stop at no limit: the step's configuration and that test in one pass.
        let (next, blocked) = self.admitted(&state.at.q, &dq);
        if !blocked {
            return Some(next);
        }
        let (mut jacobian, mut error) = (state.kinematics.1, state.error);
        let mut held: [Option<T>; N] = [None; N];
        // Each pass holds at least one more joint, so N passes hold them all. The loops zip
        // over the joints, and the Jacobian's entries are read unchecked: nalgebra's
        // `column(i)` and `column_iter_mut` keep a panicking path on Thumb (a bounds assertion,
        // a null-pointer check) that the firmware's panic-free link check refuses.
        for _ in 0..N {
            let mut blocked = false;
            let blocking = self.blocking(&state.at.q, &dq);
            for (i, ((limit, held), &q)) in blocking.iter().zip(held.iter_mut()).zip(&state.at.q).enumerate() {
                let Some(limit) = limit.filter(|_| held.is_none()) else { continue };
                let to_limit = limit - q;
                *held = Some(to_limit);
                for r in 0..6 {
                    // SAFETY: r < 6 and i < N (the enumeration of N joints): inside the 6 x N
                    // Jacobian and the 6-vector error.
                    unsafe {
                        let entry = jacobian.get_unchecked_mut((r, i));
                        *error.get_unchecked_mut(r) -= *entry * to_limit;
                        *entry = T::zero();
                    }
                }
                blocked = true;
            }
            if !blocked {
                break;
            }
            if let Some(pull) = pull.as_mut() {
                for (p, held) in pull.iter_mut().zip(&held) {
                    if held.is_some() {
                        *p = T::zero();
                    }
                }
            }
            dq = step::damped_step(&jacobian, &error, pull.as_ref(), lambda)?;
            for (d, held) in dq.iter_mut().zip(&held) {
                if let Some(to_limit) = *held {
                    *d = to_limit;
                }
            }
        }
        Some(self.admitted(&state.at.q, &dq).0)
    }

    /// `q + dq` projected onto the limits, and whether a limit stopped a joint on the way.
    fn admitted(&self, q: &[T; N], dq: &SVector<T, N>) -> ([T; N], bool) {
        let mut next = *q;
        let mut blocked = false;
        for ((x, d), range) in next.iter_mut().zip(dq.iter()).zip(&self.ranges) {
            *x = range.admit(*x + *d).unwrap_or_else(|limit| {
                blocked = true;
                limit
            });
        }
        (next, blocked)
    }

    /// For each joint, the limit that `q + dq` would push it through, if any.
    fn blocking(&self, q: &[T; N], dq: &SVector<T, N>) -> [Option<T>; N] {
        let mut out = [None; N];
        for (((slot, range), &x), &d) in out.iter_mut().zip(&self.ranges).zip(q).zip(dq.iter()) {
            *slot = range.blocking(x + d);
        }
        out
    }

    /// The null-space pull towards the seed at `q`, if there is one.
    fn pull(&self, q: &[T; N]) -> Option<SVector<T, N>> {
        let weight = self.options.null_space_pull;
        if weight == T::zero() {
            return None;
        }
        let mut z = SVector::<T, N>::zeros();
        let pairs = q.iter().zip(&self.seed).zip(&self.ranges);
        for (z, ((&q, &seed), range)) in z.iter_mut().zip(pairs) {
            *z = range.difference(seed, q) * weight;
        }
        Some(z)
    }

    fn converged(&self, state: &Outcome<T, N>) -> bool {
        state.position_error <= self.options.position_tolerance
            && state.orientation_error <= self.options.orientation_tolerance
    }
}

/// Turns the three-vectors of every column of `jacobian`, and of `error`, from {B} into {T},
/// whose rotation in {B} is `rotation`.
fn to_tool<T: Real, const N: usize>(
    rotation: &nalgebra::Matrix3<T>,
    jacobian: &mut SMatrix<T, 6, N>,
    error: &mut Vector6<T>,
) {
    let turn = |v: &Vector6<T>| {
        let (lin, ang) = (Vector3::new(v.x, v.y, v.z), Vector3::new(v.w, v.a, v.b));
        stack(&pose::transpose_mul(rotation, &lin), &pose::transpose_mul(rotation, &ang))
    };
    *error = turn(error);
    for c in 0..N {
        // SAFETY (both blocks): r < 6 and c < N, the Jacobian's size. Unchecked, and not by
        // `column_iter_mut`, whose iterator keeps a panicking path on Thumb (the firmware's
        // panic-free link check refuses it).
        let column = Vector6::from_fn(|r, _| unsafe { *jacobian.get_unchecked((r, c)) });
        let turned = turn(&column);
        for (r, x) in turned.iter().enumerate() {
            unsafe { *jacobian.get_unchecked_mut((r, c)) = *x };
        }
    }
}

/// Each row r of `jacobian` times `weights[r]`.
/// The squared norms of a pose error's linear and angular halves, by their entries
/// (nalgebra's norms of a view walk its columns by a run-time index whose bounds check
/// survives at opt-level "z" on Thumb).
fn squares<T: Real>(v: &Vector6<T>) -> (T, T) {
    (v.x * v.x + v.y * v.y + v.z * v.z, v.w * v.w + v.a * v.a + v.b * v.b)
}

fn scale_rows<T: Real, const N: usize>(jacobian: &mut SMatrix<T, 6, N>, weights: &Vector6<T>) {
    for c in 0..N {
        for (r, w) in weights.iter().enumerate() {
            // SAFETY: r < 6 and c < N, the Jacobian's size (unchecked for the reason given at
            // `to_tool`).
            unsafe { *jacobian.get_unchecked_mut((r, c)) *= *w };
        }
    }
}

/// Each joint's range from the robot's joints and limits; `None` if a limit is not an interval.
fn joint_ranges<T: Real, R: IkRobot<T, N> + ?Sized, const N: usize>(
    robot: &R,
) -> Option<[Range<T>; N]> {
    let limits = robot.joint_limits();
    let mut ranges = [Range::Free; N];
    for (i, (range, joint)) in ranges.iter_mut().zip(robot.joints()).enumerate() {
        *range = Range::new(joint, limits.get(i).copied().flatten())?;
    }
    Some(ranges)
}

/// 1 in each task row, 0 elsewhere; `None` if a row is beyond 5.
fn task_mask<T: Real>(rows: &[usize]) -> Option<Vector6<T>> {
    let mut mask = Vector6::zeros();
    for &row in rows {
        *mask.get_mut(row)? = T::one();
    }
    Some(mask)
}

/// The weight of the orientation rows, `position_tolerance / orientation_tolerance` \[m/rad\]
/// (1 when either is zero, where the ratio means nothing).
fn orientation_weight<T: Real>(options: &IkOptions<T>) -> T {
    let (p, o) = (options.position_tolerance, options.orientation_tolerance);
    if p > T::zero() && o > T::zero() {
        p / o
    } else {
        T::one()
    }
}

/// The deadline of one solve; without std there is none.
struct Clock {
    #[cfg(feature = "std")]
    deadline: Option<std::time::Instant>,
}

impl Clock {
    fn start<T>(options: &IkOptions<T>) -> Self {
        #[cfg(not(feature = "std"))]
        let _ = options;
        Clock {
            #[cfg(feature = "std")]
            deadline: options
                .deadline
                .and_then(|d| std::time::Instant::now().checked_add(d)),
        }
    }

    fn expired(&self) -> bool {
        #[cfg(feature = "std")]
        if let Some(deadline) = self.deadline {
            return std::time::Instant::now() >= deadline;
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::chain::fixtures;
    use crate::ik::Restricted;
    use nalgebra::{Rotation3, Vector3};

    #[test]
    fn a_short_limit_list_leaves_the_other_joints_free() {
        let puma = fixtures::puma560();
        let first_only = [Some((0.0, 0.1))];
        let limited = Restricted::new(&puma).with_limits(&first_only);
        let ranges = joint_ranges::<f64, _, 6>(&limited).unwrap();
        assert_eq!(
            ranges[0],
            Range::Limited {
                lo: 0.0,
                hi: 0.1,
                revolute: true
            }
        );
        assert!(ranges[1..].iter().all(|r| *r == Range::Continuous));
    }

    #[test]
    fn the_tool_frame_turns_both_halves_of_every_column() {
        let rotation = Rotation3::from_scaled_axis(Vector3::new(0.3, -1.1, 0.4));
        let mut j = SMatrix::<f64, 6, 2>::from_fn(|r, c| (r + 6 * c) as f64 * 0.1 - 0.3);
        let mut e = Vector6::new(0.1, 0.2, 0.3, -0.4, 0.5, 0.6);
        let (j0, e0) = (j, e);
        to_tool(rotation.matrix(), &mut j, &mut e);
        let back = |v: Vector6<f64>| {
            let (lin, ang) = (
                v.fixed_rows::<3>(0).into_owned(),
                v.fixed_rows::<3>(3).into_owned(),
            );
            stack(&(rotation * lin), &(rotation * ang))
        };
        assert!((back(e) - e0).norm() < 1e-15);
        for c in 0..2 {
            assert!((back(j.column(c).into_owned()) - j0.column(c)).norm() < 1e-15);
        }
    }
}
