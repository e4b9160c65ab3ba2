//! The formulas stage. In: the derived [`Model`]. Out: [`Formulas`]: every generated method's outputs as expressions, one
//! arena per method ([`dag`]), built before a single token exists.
//!
//! What comes in is exact mathematics (`derive`: normal forms, factored determinants,
//! adjugates, blocks, Euler sets); what goes out is the arithmetic the code will run: the
//! kinematics either as the expanded closed forms or composed link by link ([`staged`]),
//! and the task's quantities assembled from them (adjugate times v over det, the triangular
//! solve, Euler denominators, the singular scale: [`task`]). `codegen` only wraps these in
//! signatures and turns each arena into `let` statements.
//!
//! Where both the closed forms and the staged chain exist, the method takes the one with
//! fewer operations; both come from the same model, and the crate's property tests hold them
//! equal on random tables (`dh_proptests`) and on every gallery robot.

mod triangular;
pub mod dag;
pub mod expr;
pub mod share;
mod second_order;
pub mod staged;
pub mod tree;
mod task;

/// Builds the manipulability a minor at a time: the derivation stops deriving minors whose
/// formula could not be emitted (`derive::task`).
pub use task::Manipulability;

use crate::derive::Model;
use crate::check::model::TaskFrame;
use crate::symbolic::matrix::Matrix;
use crate::symbolic::number::Number;
use crate::symbolic::poly::Poly;
use crate::symbolic::trig::recombine;
use crate::derive::task::{SquareTask, TaskAnalysis};
use dag::{Dag, Id, Node, Signed};
pub use task::{Solve, SquareFormulas};

/// One method's arithmetic: an arena and the nodes the method returns.
#[derive(Clone)]
pub struct Formula {
    pub dag: Dag,
    /// (value, scale) pairs the method checks first: it returns `None` where
    /// |value| <= tolerance * scale (a singular task, an Euler set's own singularity).
    pub guards: Vec<(Id, Id)>,
    /// The method's results, row-major for matrices.
    pub outputs: Vec<Id>,
    /// What it takes from the body that methods share ([`Node::Host`] leaves), if anything.
    pub host: Option<share::HostPart>,
}

impl Formula {
    fn new(dag: Dag, outputs: Vec<Id>) -> Formula {
        Formula { dag, guards: Vec::new(), outputs, host: None }
    }

    /// The same values with negations pushed down to where they are free
    /// ([`dag::NegationFolder`]), when that costs fewer operations.
    pub(crate) fn with_free_negations(self) -> Formula {
        let roots = self.roots();
        let (folded, folded_roots) = dag::NegationFolder::fold(&self.dag, &roots);
        let before = self.dag.count_ops(&self.dag.reachable(&roots)).total();
        let after = folded.count_ops(&folded.reachable(&folded_roots)).total();
        if after >= before {
            return self;
        }
        let (guards, outputs) = folded_roots.split_at(2 * self.guards.len());
        Formula { dag: folded, guards: guards.chunks(2).map(|g| (g[0], g[1])).collect(), outputs: outputs.to_vec(), host: None }
    }

    /// The guards' values and scales, then the outputs: what the emitted body computes.
    /// Whether `other` is the same arithmetic, node for node: then two methods that differ
    /// only in where their sines and cosines come from share one body.
    pub fn same_as(&self, other: &Formula) -> bool {
        self.outputs == other.outputs && self.guards == other.guards && self.dag.nodes == other.dag.nodes
    }

    pub fn roots(&self) -> Vec<Id> {
        let mut roots: Vec<Id> = self.guards.iter().flat_map(|&(v, s)| [v, s]).collect();
        roots.extend(&self.outputs);
        roots
    }
}

/// Every method's formula for one robot.
pub struct Formulas {
    /// [px, py, pz, r00 .. r22] of the tool in {B}.
    pub forward: Formula,
    pub jacobian: Formula,
    pub jacobian_tool: Formula,
    /// The pose, the base Jacobian and (when [`Model::closed_det`] has one) det.
    pub combined: Formula,
    /// The base Jacobian, with the caller's sines and cosines.
    pub jacobian_sin_cos: Formula,
    /// J^T w, w the method's input `wrench`.
    /// `None` where J^T w on `jacobian`'s (or `jacobian_tool`'s) result costs fewer
    /// operations than the closed form: then the method calls that one and multiplies, and
    /// the robot's build carries one copy of the Jacobian's arithmetic instead of two.
    pub joint_torques: Option<Formula>,
    pub joint_torques_tool: Option<Formula>,
    /// The declared task's Jacobian, guarded by D for Euler-rate rows.
    pub task_jacobian: Option<Formula>,
    /// sqrt(det(J J^T)) of a redundant task with closed-form minors.
    pub manipulability: Option<Formula>,
    /// det, inverse, joint rates and singular factors of a square task with a closed-form det
    /// (a square task without one gets LU at run time: `codegen/numeric.rs`).
    pub square: Option<SquareFormulas>,
    /// dJ/dt for the rates `qd` (input 0), 6 x N. The second-order formulas are built only
    /// for the methods `generate:` asks for (all without the entry).
    pub jacobian_dot: Option<Formula>,
    /// J_dot qd, and the same from the caller's sines and cosines.
    pub jacobian_dot_qd: Option<(Formula, Formula)>,
    /// dJ/dq_a for every variable a: N matrices 6 x N (`None` where the method table has
    /// `hessian` and it is computed at run time: beyond [`MAX_FUNCTION_OPS`]).
    pub hessian: Option<Formula>,
    /// Every link frame's pose, and the Jacobian of its origin.
    pub link_poses: Option<Formula>,
    pub link_jacobians: Option<Formula>,
    /// The gradient of manipulability where its minors have closed forms (else, for a
    /// redundant task, it is computed from `hessian` at run time).
    pub manipulability_gradient: Option<Formula>,
    /// The body that methods share, when [`share::share`] has run.
    pub sharing: Option<share::Sharing>,
}

impl Model<'_> {
    /// The square task's closed forms when it has no Euler rows (then its det is a plain
    /// value), which `forward_jacobian_det` bundles.
    pub fn closed_det(&self) -> Option<&SquareTask> {
        self.task.as_ref().filter(|t| t.euler.is_none()).and_then(|t| t.square.as_ref())
    }
}

/// The formulas of every method of `model`, each with its negations folded where that is
/// cheaper.
pub fn formulas(model: &Model) -> Formulas {
    built(model).map(Formula::with_free_negations)
}

impl Formulas {
    /// Every formula through `f`.
    fn map(self, f: impl Fn(Formula) -> Formula) -> Formulas {
        self.map_mut(&mut |g| f(g))
    }

    /// Every formula through `f`, in the order of the fields.
    fn map_mut(self, f: &mut impl FnMut(Formula) -> Formula) -> Formulas {
        Formulas {
            forward: f(self.forward),
            jacobian: f(self.jacobian),
            jacobian_tool: f(self.jacobian_tool),
            combined: f(self.combined),
            jacobian_sin_cos: f(self.jacobian_sin_cos),
            joint_torques: self.joint_torques.map(&mut *f),
            joint_torques_tool: self.joint_torques_tool.map(&mut *f),
            task_jacobian: self.task_jacobian.map(&mut *f),
            manipulability: self.manipulability.map(&mut *f),
            square: self.square.map(|sq| sq.map(&mut *f)),
            jacobian_dot: self.jacobian_dot.map(&mut *f),
            jacobian_dot_qd: self.jacobian_dot_qd.map(|(a, b)| (f(a), f(b))),
            hessian: self.hessian.map(&mut *f),
            link_poses: self.link_poses.map(&mut *f),
            link_jacobians: self.link_jacobians.map(&mut *f),
            manipulability_gradient: self.manipulability_gradient.map(&mut *f),
            sharing: self.sharing,
        }
    }
}

/// The most operations (and so `let` statements) one emitted function may hold. rustc's
/// debug info nests a scope per `let`, and LLVM walks those scopes recursively: a function of
/// about 5,000 statements overflowed its stack in a plain `cargo build` (the Hessian of an
/// 18-joint chain). A formula beyond this is computed at run time instead, from the
/// Jacobian's columns (`hessian`) or its singular values (`manipulability` and its
/// gradient), which at that size is also the cheaper code.
pub const MAX_FUNCTION_OPS: usize = 3000;

/// `f` if it is within [`MAX_FUNCTION_OPS`].
fn within_bound(f: Formula) -> Option<Formula> {
    (f.dag.count_ops(&f.dag.reachable(&f.roots())).total() <= MAX_FUNCTION_OPS).then_some(f)
}

/// The formulas as built, before negations are folded.
fn built(model: &Model) -> Formulas {
    let derived = model.derived.as_ref();
    let all_rows = [0, 1, 2, 3, 4, 5];
    let task_jacobian = task_jacobian(model);
    let wanted = model.robot.outputs.second_order;
    let closed_gradient = wanted.manipulability_gradient.then(|| second_order::manipulability_gradient(model)).flatten().and_then(within_bound);
    // Without closed-form minors the gradient is computed from `hessian` at run time.
    // A redundant geometric task's gradient comes with `hessian` (the method table's rule),
    // which it is computed from where its minors have no closed form.
    let redundant = model.robot.task.as_ref().is_some_and(|t| t.rows.len() < model.robot.dof() && t.rows.iter().all(|&r| r < 6));
    let gradient_needs_hessian = wanted.manipulability_gradient && redundant;
    let analysis = model.task.as_ref();
    // Built once: the second-order methods start from copies of these.
    let base = jacobian(model, derived.map(|d| &d.jacobian), TaskFrame::Base, &all_rows);
    let base_sin_cos = jacobian_sin_cos(model);
    let tool = jacobian(model, derived.map(|d| &d.jacobian_tool), TaskFrame::Tool, &all_rows);
    Formulas {
        forward: forward(model),
        combined: combined(model),
        joint_torques: closed_torques(model, torques(model, derived.map(|d| &d.jacobian), TaskFrame::Base), &base),
        joint_torques_tool: closed_torques(model, torques(model, derived.map(|d| &d.jacobian_tool), TaskFrame::Tool), &tool),
        task_jacobian,
        manipulability: analysis.and_then(|t| t.minors.as_deref()).map(task::manipulability).and_then(within_bound),
        square: analysis.and_then(|t| t.square.as_ref().map(|sq| task::square(model, t, sq))),
        jacobian_dot: wanted.jacobian_dot.then(|| match &model.second {
            Some(h) => expr::jacobian_dot(h),
            None => second_order::jacobian_dot(model, &base),
        }),
        jacobian_dot_qd: wanted.jacobian_dot_qd.then(|| match &model.second {
            Some(h) => (expr::jacobian_dot_qd(h), expr::jacobian_dot_qd(h)),
            None => (second_order::jacobian_dot_qd(model, &base), second_order::jacobian_dot_qd(model, &base_sin_cos)),
        }),
        // Beyond the bound, `hessian` is computed from the Jacobian's columns at run time,
        // which needs one column per variable (no mimic joints).
        hessian: (wanted.hessian || gradient_needs_hessian)
            .then(|| match &model.second {
                Some(h) => expr::hessian(h),
                None => second_order::hessian(model, &base),
            })
            .and_then(|f| if model.robot.direct() { within_bound(f) } else { Some(f) }),
        link_poses: wanted.link_poses.then(|| second_order::link_poses(model)),
        link_jacobians: wanted.link_jacobians.then(|| second_order::link_jacobians(model)),
        manipulability_gradient: closed_gradient,
        jacobian: base,
        jacobian_tool: tool,
        jacobian_sin_cos: base_sin_cos,
        sharing: None,
    }
}

/// The closed-form torques `closed`, or `None` where the Jacobian `full` followed by the
/// product J^T w (6N multiplications, 5N additions) costs fewer operations.
fn closed_torques(model: &Model, closed: Formula, full: &Formula) -> Option<Formula> {
    let n = model.robot.dof();
    let cost = |f: &Formula| f.dag.count_ops(&f.dag.reachable(&f.roots())).total();
    (cost(&closed) <= cost(full) + 11 * n).then_some(closed)
}

/// The declared task's Jacobian: the geometric rows, or the Euler-rate rows guarded by D.
fn task_jacobian(model: &Model) -> Option<Formula> {
    let decl = model.robot.task.as_ref()?;
    Some(match &model.task {
        Some(task) if task.is_rational() => rational_task_jacobian(model, task),
        task => jacobian(model, task.as_ref().map(|t| &t.jacobian), decl.frame, &decl.rows),
    })
}

/// What `__private::lu_solve_many` (Gaussian elimination with partial pivoting) costs for an
/// N x N matrix and K right-hand sides, counted as the arenas are: per column k of the
/// elimination N - k - 1 divisions, (N - k - 1)(N - k + K) multiply-subtracts and
/// 2(N - k - 1) plus one absolute values for the pivot search and check (and N^2 for the
/// scale); back substitution K N divisions and K N (N - 1) / 2 multiply-subtracts.
pub fn lu_ops(n: usize, k: usize) -> dag::Ops {
    // The scale |J|_max: an absolute value per entry.
    let mut ops = dag::Ops { neg: n * n, ..dag::Ops::default() };
    for col in 0..n {
        let below = n - col - 1;
        ops.div += below;
        ops.mul += below * (n - col + k);
        ops.neg += 2 * below + 1;
    }
    ops.div += k * n;
    ops.mul += k * n * n.saturating_sub(1) / 2;
    ops.add = ops.mul;
    ops
}

/// The singularity scale of a run-time LU and its determinant: the column norms' product
/// (N^2 multiplications, N (N - 1) additions, N square roots counted as divisions, N
/// products) and the pivots' product (counted with the elimination's multiplications).
pub fn hadamard_ops(n: usize) -> dag::Ops {
    dag::Ops { mul: n * n + n, add: n * n.saturating_sub(1), div: n, ..dag::Ops::default() }
}

/// What `__private::det_and_scale` costs for an N x N matrix: [`hadamard_ops`] and the
/// elimination of [`lu_ops`] without right-hand sides, with the pivots' product.
pub fn det_and_scale_ops(n: usize) -> dag::Ops {
    let mut ops = hadamard_ops(n);
    for col in 0..n {
        let below = n - col - 1;
        ops.div += below;
        ops.mul += below * (n - col) + 1;
        ops.add += below * (n - col);
        ops.neg += 2 * below + 1;
    }
    ops
}

/// A matrix in presentation form (angle sums recombined: c12, s23).
pub fn present(m: &Matrix) -> Matrix {
    m.iter().map(|row| row.iter().map(recombine).collect()).collect()
}

fn roots_of(dag: &mut Dag, polys: &[Poly]) -> Vec<Id> {
    polys
        .iter()
        .map(|p| {
            let s = dag.poly(p);
            dag.resolve(s)
        })
        .collect()
}

/// The cheaper of the expanded closed forms and the staged chain. Both are built into one
/// arena; the unchosen one's nodes are simply not reachable. (Choosing output by output was
/// tried: on the gallery it never beat the whole-method choice.) `given_trig`: the method
/// receives its sines and cosines, so they cost nothing.
fn cheaper(expanded: impl Fn(&mut Dag) -> Vec<Id>, staged: impl Fn(&mut Dag) -> Vec<Id>, given_trig: bool) -> Formula {
    let mut dag = Dag::default();
    let a = expanded(&mut dag);
    let b = staged(&mut dag);
    let cost = |r: &[Id]| {
        let ops = dag.count_ops(&dag.reachable(r));
        if given_trig { ops.total() - 2 * ops.sin_cos } else { ops.total() }
    };
    let choice = if cost(&b) < cost(&a) { b } else { a };
    Formula::new(dag, choice)
}

/// The cheaper of the closed forms (when the model has them) and the staged chain.
fn closed_or_staged(model: &Model, expanded: impl Fn(&mut Dag) -> Vec<Id>, staged: impl Fn(&mut Dag) -> Vec<Id>, given_trig: bool) -> Formula {
    // Expressions have no chain to stage.
    if model.second.is_some() {
        let mut dag = Dag::default();
        let roots = expanded(&mut dag);
        return Formula::new(dag, roots);
    }
    if model.derived.is_some() {
        return cheaper(expanded, staged, given_trig);
    }
    let mut dag = Dag::default();
    let roots = staged(&mut dag);
    Formula::new(dag, roots)
}

/// The staged rows of the base or tool Jacobian (row-major, N per row).
fn staged_rows(model: &Model, dag: &mut Dag, frame: TaskFrame, rows: &[usize]) -> Vec<Id> {
    let n = model.robot.dof();
    let all = match frame {
        TaskFrame::Base => staged::jacobian(dag, model.robot, &model.chain, model.derived.as_ref()),
        TaskFrame::Tool => staged::jacobian_tool(dag, model.robot, &model.chain, model.derived.as_ref()),
    };
    rows.iter().flat_map(|&r| all.get(r * n..(r + 1) * n).unwrap_or(&[]).to_vec()).collect()
}

fn pose_roots(model: &Model, dag: &mut Dag) -> Vec<Id> {
    let Some(derived) = &model.derived else { return Vec::new() };
    let pose = &derived.pose;
    let mut polys: Vec<Poly> = pose.p.iter().map(recombine).collect();
    polys.extend(pose.r.iter().flatten().map(recombine));
    roots_of(dag, &polys)
}

fn jacobian_roots(model: &Model, dag: &mut Dag) -> Vec<Id> {
    let Some(derived) = &model.derived else { return Vec::new() };
    let polys: Vec<Poly> = present(&derived.jacobian).into_iter().flatten().collect();
    roots_of(dag, &polys)
}

fn forward(model: &Model) -> Formula {
    closed_or_staged(model, |d| pose_roots(model, d), |d| staged::pose(d, &model.chain, model.derived.as_ref()), false)
}

/// The geometric rows `rows` of the Jacobian in `frame`; `m` the closed forms when the model
/// has them.
fn jacobian(model: &Model, m: Option<&Matrix>, frame: TaskFrame, rows: &[usize]) -> Formula {
    let expanded = |dag: &mut Dag| {
        let polys: Vec<Poly> = m.map(present).unwrap_or_default().into_iter().flatten().collect();
        roots_of(dag, &polys)
    };
    let staged = |dag: &mut Dag| staged_rows(model, dag, frame, rows);
    // Euler-rate rows (6..) exist only as closed forms.
    let geometric = rows.iter().all(|&r| r < 6);
    match (m, geometric) {
        (Some(_), true) => closed_or_staged(model, expanded, staged, false),
        (Some(_), false) => {
            let mut dag = Dag::default();
            let roots = expanded(&mut dag);
            Formula::new(dag, roots)
        }
        (None, _) => closed_or_staged(model, |_| Vec::new(), staged, false),
    }
}

/// tau = J^T F for a wrench F = [f; n] at the tool origin, in the frame of `m`.
fn torques(model: &Model, m: Option<&Matrix>, frame: TaskFrame) -> Formula {
    let mut dag = Dag::default();
    let dof = model.robot.dof();
    // Each entry of J: the closed form, or (without closed forms) the staged chain's node.
    let entries: Vec<Vec<Signed>> = match m {
        Some(m) => present(m).iter().map(|row| row.iter().map(|e| dag.poly(e)).collect()).collect(),
        None => {
            let ids = staged_rows(model, &mut dag, frame, &[0, 1, 2, 3, 4, 5]);
            ids.chunks(dof).map(|row| row.iter().map(|&id| Signed { id, negated: false }).collect()).collect()
        }
    };
    let mut roots = Vec::new();
    for c in 0..dof {
        let mut acc: Option<Signed> = None;
        for (r, row) in entries.iter().enumerate() {
            if matches!(dag.nodes[row[c].id], Node::Lit(x) if x.is_zero()) {
                continue;
            }
            let e = row[c];
            let w = dag.add_node(Node::Input(0, r as u16));
            let t = Signed { id: dag.mul(e.id, w), negated: e.negated };
            acc = Some(match acc {
                None => t,
                Some(a) => dag.add_signed(a, t),
            });
        }
        let s = acc.unwrap_or(Signed { id: dag.lit(Number::ZERO), negated: false });
        roots.push(dag.resolve(s));
    }
    Formula::new(dag, roots)
}

/// The pose and the base Jacobian (and, for a square task, det) from one set of sines and
/// cosines: cheaper than the separate calls, which each compute them.
fn combined(model: &Model) -> Formula {
    let with_det = |dag: &mut Dag, mut roots: Vec<Id>| {
        if let Some(sq) = model.closed_det() {
            roots.push(task::factored_node(dag, &sq.det));
        }
        roots
    };
    closed_or_staged(
        model,
        |d| {
            let mut r = pose_roots(model, d);
            r.extend(jacobian_roots(model, d));
            with_det(d, r)
        },
        |d| {
            let mut r = staged::pose(d, &model.chain, model.derived.as_ref());
            r.extend(staged::jacobian(d, model.robot, &model.chain, model.derived.as_ref()));
            with_det(d, r)
        },
        false,
    )
}

fn jacobian_sin_cos(model: &Model) -> Formula {
    closed_or_staged(model, |d| jacobian_roots(model, d), |d| staged::jacobian(d, model.robot, &model.chain, model.derived.as_ref()), true)
}

/// The task Jacobian of a task with Euler-rate rows, guarded by D (the representation's
/// singularity, where those rows are infinite).
fn rational_task_jacobian(model: &Model, analysis: &TaskAnalysis) -> Formula {
    let mut dag = Dag::default();
    let denoms = task::Denoms::new(&mut dag, analysis);
    let mut roots = Vec::new();
    let rows = model.robot.task.as_ref().map(|t| t.rows.clone()).unwrap_or_default();
    for ((row, denom), &which) in present(&analysis.jacobian).iter().zip(&analysis.denoms).zip(&rows) {
        for (col, e) in row.iter().enumerate() {
            let id = match (&analysis.euler, which) {
                // Euler rows are emitted as c . w from the rotation and the angular rows,
                // which the method computes anyway, instead of their expanded products.
                (Some(set), 6..) if e.as_constant().is_none() => {
                    let w: Vec<&Poly> = (3..6).map(|r| model.derived.as_ref().map(|d| &d.jacobian[r][col]).unwrap_or(e)).collect();
                    task::euler_entry(&mut dag, &set.coefficients[(which - 6) % 3], &w)
                }
                _ => {
                    let s = dag.poly(e);
                    dag.resolve(s)
                }
            };
            roots.push(match denoms.as_ref().and_then(|d| d.reciprocal(*denom)) {
                Some(f) => dag.mul(id, f),
                None => id,
            });
        }
    }
    let guards = denoms.as_ref().map(|d| d.guard(&mut dag)).into_iter().collect();
    Formula { dag, guards, outputs: roots, host: None }
}
