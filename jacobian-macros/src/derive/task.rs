//! The declared task: its Jacobian, and for square tasks the factored determinant, the
//! adjugate and the singular conditions.

use crate::symbolic::budget::{Budget, Spent};
use crate::derive::euler::{euler_set, Denom, EulerSet};
use crate::derive::kinematics::Derived;
use crate::lower::model::{AngleSource, Robot};
use crate::symbolic::display::Names;
use crate::symbolic::matrix::{adjugate, det_factored, submatrix, triangular_blocks, Factored, Matrix};
use crate::symbolic::poly::{Atom, Poly, TrigFn};
use crate::symbolic::number::Number;
use crate::symbolic::trig::recombine;

/// Every set of `m` geometric rows (of vx, vy, vz, wx, wy, wz), in order.
pub fn row_sets(m: usize) -> Vec<Vec<usize>> {
    (0u32..64).filter(|mask| mask.count_ones() as usize == m).map(|mask| (0..6).filter(|r| mask & (1 << r) != 0).collect()).collect()
}

/// Tasks up to this size get a closed-form adjugate; larger ones an LU solve.
pub const MAX_ADJUGATE: usize = 3;

pub struct TaskAnalysis {
    /// M x N, normal form; for Euler-rate rows, the numerators.
    pub jacobian: Matrix,
    /// What each row is divided by (always `One` without Euler rows).
    pub denoms: Vec<Denom>,
    /// The Euler set the task's angle rows use, if any.
    pub euler: Option<EulerSet>,
    pub square: Option<SquareTask>,
    /// For a redundant task (M < N, M <= 3, no Euler rows): the M x M minors of J, whose
    /// squares sum to det(J J^T) (Cauchy-Binet); manipulability = sqrt of that sum.
    pub minors: Option<Vec<Factored>>,
    /// d(minor i)/dq_v for every minor and variable, `[i][v]`, when `manipulability_gradient`
    /// is wanted and the minors have closed forms.
    pub minor_gradients: Option<Vec<Vec<Poly>>>,
}

/// Each minor's derivative by each variable, in normal form.
fn minor_gradients(robot: &Robot, minors: &[Factored], budget: &Budget) -> Result<Vec<Vec<Poly>>, Spent> {
    minors
        .iter()
        .map(|f| {
            let poly = f.expand();
            (0..robot.dof())
                .map(|v| {
                    budget.spend(4 * poly.len() as u64)?;
                    Ok(crate::derive::kinematics::variable_derivative(robot, &poly, v))
                })
                .collect()
        })
        .collect()
}

/// Redundant tasks up to this many rows get a closed-form manipulability.
pub const MAX_MANIPULABILITY_ROWS: usize = 3;

/// How many minors are derived between two looks at their formula's size.
const MINORS_PER_CHECK: usize = 16;

/// The M x M minors of an M x N matrix, over column subsets in lexicographic order; `None`
/// once their manipulability is beyond what the formulas stage emits
/// ([`crate::formulas::MAX_FUNCTION_OPS`]), since nothing would use them then (the run-time
/// manipulability takes over, and the closed-form gradient, larger still, is not built). A
/// planar chain of 16 joints with a three-row task has 560 minors: deriving them all took a
/// second of the build, and the formula was then refused.
fn minors(jacobian: &Matrix, n: usize, budget: &Budget) -> Result<Option<Vec<Factored>>, Spent> {
    let m = jacobian.len();
    let mut out = Vec::new();
    let mut formula = crate::formulas::Manipulability::default();
    let mut cols: Vec<usize> = (0..m).collect();
    loop {
        let sub: Matrix = jacobian.iter().map(|row| cols.iter().map(|&c| row[c].clone()).collect()).collect();
        let minor = det_factored(&sub, budget)?;
        formula.push(&minor);
        out.push(minor);
        if out.len() % MINORS_PER_CHECK == 0 && formula.ops() > crate::formulas::MAX_FUNCTION_OPS {
            return Ok(None);
        }
        // next combination
        let Some(i) = (0..m).rev().find(|&i| cols[i] < n - m + i) else { break };
        cols[i] += 1;
        for j in i + 1..m {
            cols[j] = cols[j - 1] + 1;
        }
    }
    Ok(Some(out))
}

impl TaskAnalysis {
    /// Whether any row has a denominator (then task_jacobian, det and friends can fail at the
    /// representation's singularity and return `Option`).
    pub fn is_rational(&self) -> bool {
        self.denoms.iter().any(|d| *d != Denom::One)
    }
}

pub struct SquareTask {
    pub det: Factored,
    /// The closed-form inverse of a 6 x 6 geometric task, by the triangular solve in the
    /// frame where its Jacobian splits finest (when within budget).
    pub triangular: Option<TriangularInverse>,
    /// Where det was computed, for the docs.
    pub det_where: String,
    /// adj(J) in presentation form, when M <= MAX_ADJUGATE.
    pub adjugate: Option<Matrix>,
    pub singular: Vec<SingularFactor>,
}

/// The closed-form inverse of a 6 x 6 task, in the frame and about the point where its
/// Jacobian M splits finest by its zero pattern: J_task = [[I, -skew(d)], [0, I]]
/// blockdiag(R, R) M, so qd = M^-1 [R^T (v + d x w); R^T w], and M^-1 is applied as a
/// triangular solve over M's diagonal blocks (`matrix::triangular_blocks`), each block by its
/// own adjugate over its factored determinant. A spherical wrist splits about its centre
/// (the PUMA 560 in {3} about the origin of {4}: blocks of 1 and 2 unknowns for the arm,
/// then 2 and 1 for the wrist); the UR5, without one, in {4} about the origin of {4} into
/// blocks of 2, 1, 2 and 1; an arm whose M does not split gets one 6 x 6 adjugate, if that is
/// within the budget. Either is a fraction of a run-time LU, whose pivoting branches and
/// divisions dominate at this size.
pub struct TriangularInverse {
    pub k: usize,
    pub point: usize,
    /// M, presentation form.
    pub m: Matrix,
    /// In solve order.
    pub blocks: Vec<SolveBlock>,
    pub rot: [[Poly; 3]; 3],
    pub offset: [Poly; 3],
}

/// One step of the triangular solve: M[rows, cols] x[cols] = b[rows] - M[rows, earlier] x[earlier].
pub struct SolveBlock {
    pub rows: Vec<usize>,
    pub cols: Vec<usize>,
    /// adj(M[rows, cols]), presentation form.
    pub adj: Matrix,
    pub det: Factored,
}

/// What the triangular inverse may spend: the UR5's takes about 20,000 units.
const TRIANGULAR_WORK: u64 = 400_000;

/// How many of the finest-splitting frames and points the triangular inverse is tried in.
const TRIANGULAR_CANDIDATES: usize = 6;

fn triangular_inverse(robot: &Robot, derived: &Derived, everywhere: &[(usize, usize, Matrix)], budget: &Budget) -> Result<Option<TriangularInverse>, Spent> {
    let Some(task) = robot.task.as_ref().filter(|t| t.rows == [0, 1, 2, 3, 4, 5] && robot.dof() == 6) else { return Ok(None) };
    let size = |m: &Matrix| m.iter().flatten().map(Poly::len).sum::<usize>();
    let split = |m: &Matrix| triangular_blocks(m).iter().map(|(r, _)| r.len() * r.len()).sum::<usize>();
    let mut candidates: Vec<&(usize, usize, Matrix)> = everywhere.iter().collect();
    // The finest split first (the sum of the blocks' squared sizes), then the sparsest, then
    // the smallest entries.
    candidates.sort_by_cached_key(|(k, point, m)| (split(m), m.iter().flatten().filter(|e| !e.is_zero()).count(), size(m), *k, *point));
    let present = |x: &Matrix| -> Matrix { x.iter().map(|r| r.iter().map(recombine).collect()).collect() };
    let mut best: Option<(usize, TriangularInverse)> = None;
    for (k, point, m) in candidates.into_iter().take(TRIANGULAR_CANDIDATES) {
        let mut blocks = Vec::new();
        for (rows, cols) in triangular_blocks(m) {
            let block = submatrix(m, &rows, &cols);
            blocks.push(SolveBlock { adj: present(&adjugate(&block, budget)?), det: det_factored(&block, budget)?, rows, cols });
        }
        if blocks.iter().any(|b| b.det.is_zero()) {
            // Structurally singular everywhere: nothing to solve (LU then says so).
            continue;
        }
        let (rot, offset) = frame_change(derived, task.frame, *k, *point);
        // What the solve evaluates: M, the blocks' cofactors and determinants, R and d.
        let cost = size(m)
            + blocks.iter().map(|b| size(&b.adj) + b.det.factors.iter().map(|(f, _)| f.len()).sum::<usize>()).sum::<usize>()
            + rot.iter().flatten().chain(&offset).map(Poly::len).sum::<usize>();
        if best.as_ref().is_some_and(|(c, _)| *c <= cost) {
            continue;
        }
        let inverse = TriangularInverse {
            k: *k,
            point: *point,
            m: present(m),
            blocks,
            rot: rot.map(|r| r.map(|e| recombine(&e))),
            offset: offset.map(|e| recombine(&e)),
        };
        best = Some((cost, inverse));
    }
    Ok(best.map(|(_, inverse)| inverse))
}

/// R, frame {k}'s orientation in the task's frame, and d, the offset from `point` (a frame
/// origin, or N+1 for the tool origin) to the tool origin in the task's frame.
fn frame_change(derived: &Derived, frame: crate::check::model::TaskFrame, k: usize, point: usize) -> ([[Poly; 3]; 3], [Poly; 3]) {
    let in_base = &derived.frames_in_base[k];
    let d_base: [Poly; 3] = {
        let o = derived.point_in_base(point);
        std::array::from_fn(|i| &derived.pose.p[i] - &o[i])
    };
    match frame {
        crate::check::model::TaskFrame::Base => (in_base.r.clone(), d_base),
        crate::check::model::TaskFrame::Tool => {
            // R_Tk = R_BT^T R_Bk, d_T = R_BT^T d
            let rt = &derived.pose;
            let rot = std::array::from_fn(|i| {
                std::array::from_fn(|j| {
                    let col: crate::symbolic::frame::Vec3 = std::array::from_fn(|r| in_base.r[r][j].clone());
                    crate::symbolic::frame::dot3(&crate::symbolic::frame::column(&rt.r, i), &col)
                })
            });
            (rot, rt.rotate_inverse(&d_base))
        }
    }
}

pub struct SingularFactor {
    pub factor: Poly,
    pub text: String,
    pub condition: String,
}

/// What the task's closed forms may spend beyond the kinematics: a 6 x 6 determinant of a
/// generic arm (odd twists) has too many terms to be worth deriving, and gets LU at run time
/// instead. The gallery's largest (the UR5's) needs about 300,000.
const TASK_WORK: u64 = 1_500_000;

impl TaskAnalysis {
    pub fn new(robot: &Robot, derived: &Derived, budget: &Budget) -> Option<TaskAnalysis> {
        let task = robot.task.as_ref()?;
        let source = match task.frame {
            crate::check::model::TaskFrame::Base => &derived.jacobian,
            crate::check::model::TaskFrame::Tool => &derived.jacobian_tool,
        };
        let euler = task
            .rows
            .iter()
            .find(|&&r| r >= 6)
            .map(|&r| euler_set(derived, if r < 9 { "rpy" } else { "zyz" }));
        let mut jacobian = Vec::new();
        let mut denoms = Vec::new();
        for &r in &task.rows {
            match (&euler, r) {
                (Some(set), 6..) => {
                    let (numer, denom) = &set.rows[(r - 6) % 3];
                    jacobian.push(numer.clone());
                    denoms.push(*denom);
                }
                _ => {
                    jacobian.push(source[r].clone());
                    denoms.push(Denom::One);
                }
            }
        }
        Some(TaskAnalysis::of_rows(robot, Some(derived), jacobian, denoms, euler, budget))
    }

    /// The analysis of a task Jacobian given row by row: `forward:`'s outputs (no `derived`
    /// kinematics, all rows plain), or the rows a declared task picks.
    pub fn of_rows(robot: &Robot, derived: Option<&Derived>, jacobian: Matrix, denoms: Vec<Denom>, euler: Option<EulerSet>, budget: &Budget) -> TaskAnalysis {
        let geometric = euler.is_none();
        let square_rows = jacobian.len() == robot.dof();
        let square = square_rows
            .then(|| budget.attempt(TASK_WORK, |b| square_task(robot, derived, &jacobian, geometric, euler.as_ref(), &denoms, b)).ok())
            .flatten();
        let redundant = jacobian.len() < robot.dof() && jacobian.len() <= MAX_MANIPULABILITY_ROWS && geometric;
        let minors = redundant.then(|| budget.attempt(TASK_WORK, |b| minors(&jacobian, robot.dof(), b)).ok().flatten()).flatten();
        // A square task whose determinant has no closed form within the budget gets det,
        // inverse and joint rates from LU at run time (`codegen/numeric.rs`).
        let wanted = robot.outputs.second_order.manipulability_gradient;
        let minor_gradients = match (&minors, wanted) {
            (Some(m), true) => budget.attempt(TASK_WORK, |b| minor_gradients(robot, m, b)).ok(),
            _ => None,
        };
        TaskAnalysis { jacobian, denoms, euler, square, minors, minor_gradients }
    }
}

fn square_task(robot: &Robot, derived: Option<&Derived>, jacobian: &Matrix, geometric: bool, euler: Option<&EulerSet>, denoms: &[Denom], budget: &Budget) -> Result<SquareTask, Spent> {
    let n = robot.dof();
    // The frames to look for a sparser Jacobian in are a chain's: expressions have none.
    let chain = derived.filter(|d| !d.links.is_empty());
    let everywhere = match chain {
        Some(d) if jacobian.len() == 6 => d.jacobians_everywhere(robot, budget)?,
        _ => Vec::new(),
    };
    let split = match (euler, derived) {
        (Some(set), Some(d)) => euler_block_det(robot, d, set, &everywhere, budget)?,
        _ => None,
    };
    let (det, det_where) = if let Some(f) = split {
        (f, "computed as det(E^-1 block) * det(geometric J), the latter in the frame and about the point where J is sparsest".to_string())
    } else if let (true, Some(derived)) = (jacobian.len() == 6 && geometric, derived) {
        // All six rows: det is the same in every frame and about every point, for the rows
        // in the order vx..wz; a task that lists them in another order has the sign of that
        // permutation on top.
        let (mut f, k, point) = derived.full_determinant(&everywhere, budget)?;
        let rows = robot.task.as_ref().map(|t| t.rows.clone()).unwrap_or_default();
        f.constant = f.constant * Number::int(permutation_sign(&rows));
        let at = if point <= n { format!("the origin of frame {{{point}}}") } else { "the tool origin".to_string() };
        (f, format!("computed in frame {{{k}}} about {at}, where the Jacobian is sparsest (the determinant does not depend on the frame or the reference point)"))
    } else {
        (det_factored(jacobian, budget)?, "computed directly from the task Jacobian".to_string())
    };
    let adjugate = match jacobian.len() <= MAX_ADJUGATE {
        true => Some(adjugate(jacobian, budget)?.iter().map(|row| row.iter().map(recombine).collect()).collect()),
        false => None,
    };
    let names = robot.names();
    let rational = euler.filter(|_| denoms.iter().any(|d| *d != Denom::One));
    let is_d = |f: &Poly| rational.map(|set| f.to_normal() == set.d).unwrap_or(false);
    let mut factors: Vec<&Poly> = det.configuration_factors().filter(|f| !is_d(f)).collect();
    factors.sort_by_cached_key(|f| names.factor_order(f));
    let mut singular: Vec<SingularFactor> = factors.into_iter().map(|f| singular_factor(robot, &names, f)).collect();
    if let Some(set) = rational {
        let d = recombine(&set.d);
        let text = set.d_text.to_string();
        singular.push(SingularFactor { condition: format!("D = {text} = 0: the {} angles' own singularity, {}", set.name, set.singular_when), text, factor: d });
    }
    // Six rows: the triangular solve where J splits finest; beyond its budget, LU.
    let triangular = match (geometric && adjugate.is_none(), derived) {
        (true, Some(derived)) => budget.attempt(TRIANGULAR_WORK, |b| triangular_inverse(robot, derived, &everywhere, b)).ok().flatten(),
        _ => None,
    };
    // A determinant whose coefficients left f64's range (lengths of 1e200) is left to LU.
    if !det.constant.is_finite() || det.factors.iter().any(|(p, _)| p.terms().any(|(_, c)| !c.is_finite())) {
        return Err(Spent);
    }
    Ok(SquareTask { det, triangular, det_where, adjugate, singular })
}

fn singular_factor(robot: &Robot, names: &Names, f: &Poly) -> SingularFactor {
    let text = names.poly(f);
    let atoms: Vec<Atom> = f.atoms().into_iter().collect();
    let single = f.len() == 1 && atoms.len() == 1;
    let condition = match (single, atoms.first()) {
        (true, Some(Atom::Trig(angle, func))) if names.named(angle).as_base().is_some() => {
            let named = names.named(angle).as_base().unwrap_or(0);
            let what = angle_meaning(robot, named);
            match func {
                TrigFn::Sin => format!("{text} = 0: {what} = 0 or pi"),
                TrigFn::Cos => format!("{text} = 0: {what} = pi/2 or -pi/2"),
            }
        }
        _ => format!("{text} = 0"),
    };
    SingularFactor { factor: f.clone(), text, condition }
}

/// What a named angle is, in the condition's words: `th2`, or a constant angle's label
/// (for expressions, the joint's own name).
fn angle_meaning(robot: &Robot, named: usize) -> String {
    match robot.angles.get(named).map(|a| &a.source) {
        Some(AngleSource::Joint { joint, .. }) if robot.expressions.is_some() => robot.joints[*joint].name.to_string(),
        Some(AngleSource::Joint { .. }) => format!("th{}", robot.angles[named].label),
        _ => robot.angles.get(named).map(|a| a.label.clone()).unwrap_or_default(),
    }
}

/// det of a task made of vx, vy, vz and all three rates of one Euler set, as
/// det(M) * det(J): M is the 3 x 3 block mapping (wx, wy, wz) to the rates' numerators, and
/// J the geometric Jacobian (factored in its sparsest frame). `None` for other tasks.
fn euler_block_det(robot: &Robot, derived: &Derived, set: &EulerSet, everywhere: &[(usize, usize, Matrix)], budget: &Budget) -> Result<Option<Factored>, Spent> {
    let Some(task) = robot.task.as_ref().filter(|t| t.rows.len() == 6 && robot.dof() == 6) else { return Ok(None) };
    let linear: Vec<usize> = task.rows.iter().copied().filter(|&r| r < 3).collect();
    let euler: Vec<usize> = task.rows.iter().copied().filter(|&r| r >= 6).collect();
    if linear.len() != 3 || euler.len() != 3 {
        return Ok(None);
    }
    // G: the task with its Euler rows replaced by wx, wy, wz in order; N = B G.
    let mut w = 3..6;
    let g_rows: Vec<usize> = task.rows.iter().map(|&r| if r >= 6 { w.next().unwrap_or(5) } else { r }).collect();
    let m: Matrix = euler.iter().map(|&r| set.coefficients[(r - 6) % 3].to_vec()).collect();
    let det_m = crate::symbolic::matrix::det(&m, budget)?;
    let mut block = match (1..=3).find(|&k| det_m == set.d.pow(k) || det_m == -&set.d.pow(k)) {
        Some(k) => Factored { constant: if det_m == set.d.pow(k) { Number::ONE } else { -Number::ONE }, factors: vec![(recombine(&set.d), k)] },
        None => Factored::of_poly(&det_m),
    };
    let (geo, _, _) = derived.full_determinant(everywhere, budget)?;
    block.constant = block.constant * geo.constant * Number::int(permutation_sign(&g_rows));
    block.factors.extend(geo.factors);
    Ok(Some(block))
}

/// The sign of the permutation taking `rows` to sorted order.
fn permutation_sign(rows: &[usize]) -> i128 {
    let mut inversions = 0;
    for i in 0..rows.len() {
        for j in i + 1..rows.len() {
            if rows[i] > rows[j] {
                inversions += 1;
            }
        }
    }
    if inversions % 2 == 0 { 1 } else { -1 }
}
