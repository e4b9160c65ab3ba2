//! The task's formulas: det, inverse and joint rates (adjugate times v over det, the
//! block-triangular solve, or the guard in front of a run-time LU), the singular factors
//! with their scales, and manipulability. What comes in is derived in `TaskAnalysis`
//! (factored determinant, adjugate, triangular blocks, Euler sets); what goes out is arithmetic.
//!
//! The singularity model lives here: a value is negligible against a scale built from the
//! robot's own lengths ([`magnitude`]), so that tolerances are relative and dimensionless.

use super::dag::{Dag, Id, Node, Signed};
use super::{roots_of, staged, triangular, Formula};
use crate::derive::Model;
use crate::derive::euler::Denom;
use crate::symbolic::matrix::Factored;
use crate::symbolic::number::Number;
use crate::symbolic::poly::{Atom, Monomial, Poly};
use crate::symbolic::trig::recombine;
use crate::derive::task::{SquareTask, TaskAnalysis};

/// Nodes for a factored determinant: constant * product of factors.
pub fn factored_node(dag: &mut Dag, f: &Factored) -> Id {
    let mut acc: Option<Signed> = None;
    for (p, e) in &f.factors {
        for _ in 0..*e {
            let s = dag.poly(p);
            acc = Some(match acc {
                None => s,
                Some(a) => Signed { id: dag.mul(a.id, s.id), negated: a.negated ^ s.negated },
            });
        }
    }
    let c = f.constant;
    let acc = match acc {
        None => Signed { id: dag.lit(c.abs()), negated: c.is_negative() },
        Some(a) if c.abs().is_one() => Signed { id: a.id, negated: a.negated ^ c.is_negative() },
        Some(a) => {
            let l = dag.lit(c.abs());
            Signed { id: dag.mul(l, a.id), negated: a.negated ^ c.is_negative() }
        }
    };
    dag.resolve(acc)
}

/// The magnitude a polynomial's value is measured against: sum over terms of
/// |coefficient| * product of |parameter| (sines and cosines count as 1), with each
/// prismatic variable counted as the robot's `reach`. It scales singularity tolerances to the
/// robot's own lengths: never to a joint variable, or a factor such as a cylindrical arm's
/// det = q3 would be measured against |q3| itself and never be negligible.
fn scale_node(dag: &mut Dag, p: &Poly, reach: Id) -> Id {
    magnitude(dag, p.terms(), Some(reach)).unwrap_or_else(|| dag.lit(Number::ONE))
}

/// sum of |c| * prod |param| over `terms`, a prismatic variable counting as `reach`; without
/// a reach, the terms with a prismatic variable are left out. `None` for no terms.
fn magnitude<'a>(dag: &mut Dag, terms: impl IntoIterator<Item = (&'a Monomial, Number)>, reach: Option<Id>) -> Option<Id> {
    let mut sum: Option<Id> = None;
    'terms: for (m, c) in terms {
        let mut term = dag.lit(c.abs());
        for (a, e) in m {
            let factor = match (a, reach) {
                (Atom::Param(i), _) => {
                    let leaf = dag.add_node(Node::Param(*i));
                    dag.add_node(Node::Abs(leaf))
                }
                (Atom::Slide(_), Some(r)) => r,
                (Atom::Slide(_), None) => continue 'terms,
                (Atom::Trig(..), _) => continue,
                // A function of the configuration (`sqrt(u)`, `1/u`): its own magnitude.
                (Atom::Func(_), _) => {
                    let s = dag.atom(a);
                    let value = dag.resolve(s);
                    dag.add_node(Node::Abs(value))
                }
            };
            for _ in 0..*e {
                term = dag.mul(term, factor);
            }
        }
        sum = Some(match sum {
            None => term,
            Some(s) => dag.add_node(Node::Add(s, term)),
        });
    }
    sum
}

pub(super) fn factored_scale(dag: &mut Dag, f: &Factored, reach: Id) -> Id {
    let mut acc = dag.lit(f.constant.abs());
    for (p, e) in &f.factors {
        let s = scale_node(dag, p, reach);
        for _ in 0..*e {
            acc = dag.mul(acc, s);
        }
    }
    acc
}

/// The nodes of a task's Euler denominators: D, sqrt(D) and their reciprocals.
pub struct Denoms {
    d: Id,
    root: Id,
    inv_d: Id,
    inv_root: Id,
}

impl Denoms {
    pub fn new(dag: &mut Dag, task: &TaskAnalysis) -> Option<Denoms> {
        let set = task.euler.as_ref().filter(|_| task.is_rational())?;
        // D = u^2 + v^2 from the two rotation entries, not from its expansion.
        let d = if set.d.as_constant().is_some() {
            let s = dag.poly(&set.d);
            dag.resolve(s)
        } else {
            let (u, v) = (dag.poly(&recombine(&set.u)), dag.poly(&recombine(&set.v)));
            let (uu, vv) = (dag.mul(u.id, u.id), dag.mul(v.id, v.id));
            dag.add_node(Node::Add(uu, vv))
        };
        let root = dag.add_node(Node::Sqrt(d));
        let one = dag.lit(Number::ONE);
        let inv_d = dag.add_node(Node::Div(one, d));
        let inv_root = dag.add_node(Node::Div(one, root));
        Some(Denoms { d, root, inv_d, inv_root })
    }

    /// What a row's entries are multiplied by.
    pub fn reciprocal(&self, denom: Denom) -> Option<Id> {
        match denom {
            Denom::One => None,
            Denom::Square => Some(self.inv_d),
            Denom::Root => Some(self.inv_root),
        }
    }

    /// The row's denominator itself.
    fn value(&self, denom: Denom) -> Option<Id> {
        match denom {
            Denom::One => None,
            Denom::Square => Some(self.d),
            Denom::Root => Some(self.root),
        }
    }
}

/// sum_i c_i * w_i, each factor built from its own (recombined) polynomial.
pub fn euler_entry(dag: &mut Dag, coefficients: &[Poly; 3], w: &[&Poly]) -> Id {
    let mut acc: Option<Signed> = None;
    for (c, wi) in coefficients.iter().zip(w) {
        if c.is_zero() || wi.is_zero() {
            continue;
        }
        let (a, b) = (dag.poly(&recombine(c)), dag.poly(&recombine(wi)));
        let t = Signed { id: dag.mul(a.id, b.id), negated: a.negated ^ b.negated };
        acc = Some(match acc {
            None => t,
            Some(x) => dag.add_signed(x, t),
        });
    }
    let s = acc.unwrap_or(Signed { id: dag.lit(Number::ZERO), negated: false });
    dag.resolve(s)
}

impl Denoms {
    /// (D, 1): the Euler set's own singularity, where D vanishes.
    pub fn guard(&self, dag: &mut Dag) -> (Id, Id) {
        (self.d, dag.lit(Number::ONE))
    }
}

/// The robot's reach, the length a prismatic variable is measured against in a singularity
/// scale: the sum of the magnitudes of every constant length of the chain (link offsets,
/// tool and base), with |parameter| for a parameter; 1 for a chain without any (then
/// lengths are measured in the table's unit).
pub(super) fn reach(model: &Model, dag: &mut Dag) -> Id {
    let frames = model.chain.links.iter().chain([&model.chain.base, &model.chain.tool_offset]);
    let terms = frames.flat_map(|f| f.p.iter()).flat_map(|p| p.terms());
    magnitude(dag, terms, None).unwrap_or_else(|| dag.lit(Number::ONE))
}

/// A square task's formulas, from its closed-form det.
pub struct SquareFormulas {
    /// det (of the numerators over the rows' denominators, for Euler rows: then guarded by D).
    pub det: Formula,
    pub solve: Solve,
    /// Each singular factor's value and scale, in pairs: [v0, s0, v1, s1, ..].
    pub singular: Formula,
}

impl SquareFormulas {
    /// Every formula through `f`.
    pub(crate) fn map(self, f: &mut impl FnMut(Formula) -> Formula) -> SquareFormulas {
        let solve = match self.solve {
            Solve::Adjugate { inverse, joint_rates } => Solve::Adjugate { inverse: f(inverse), joint_rates: f(joint_rates) },
            Solve::Triangular { inverse, joint_rates } => Solve::Triangular { inverse: f(inverse), joint_rates: f(joint_rates) },
            Solve::Lu { guarded_jacobian } => Solve::Lu { guarded_jacobian: f(guarded_jacobian) },
        };
        SquareFormulas { det: f(self.det), solve, singular: f(self.singular) }
    }
}

/// How inverse and joint_rates are computed.
pub enum Solve {
    /// adj(J) / det, entry by entry (tasks up to `task::MAX_ADJUGATE` rows).
    Adjugate { inverse: Formula, joint_rates: Formula },
    /// The triangular solve of a 6 x 6 task over the blocks of its Jacobian in the frame
    /// where it splits finest (a spherical wrist, the UR arms).
    Triangular { inverse: Formula, joint_rates: Formula },
    /// The closed-form det's guards and the task Jacobian in one arena (one set of sines and
    /// cosines for both), N x N row-major; the method then runs LU on it.
    Lu { guarded_jacobian: Formula },
}

pub fn square(model: &Model, analysis: &TaskAnalysis, sq: &SquareTask) -> SquareFormulas {
    let solve = match (&sq.triangular, &sq.adjugate) {
        (Some(sp), _) => {
            // The triangular solve where it is cheaper than the Jacobian and an LU (an arm
            // whose M hardly splits has long cofactors); both are straight-line arithmetic
            // but the LU also pivots, so equal counts go to the closed form.
            let (closed, lu) = (triangular_solve(model, sp), lu_solve(model, analysis, sq));
            let cost = |f: &Formula| f.dag.count_ops(&f.dag.reachable(&f.roots())).total();
            match (&closed, &lu) {
                (Solve::Triangular { joint_rates, .. }, Solve::Lu { guarded_jacobian }) if cost(joint_rates) > cost(guarded_jacobian) + super::lu_ops(6, 1).total() => lu,
                _ => closed,
            }
        }
        (None, Some(adj)) => adjugate_solve(model, analysis, sq, adj),
        (None, None) => lu_solve(model, analysis, sq),
    };
    SquareFormulas { det: det(analysis, sq), solve, singular: singular(model, sq) }
}

/// The closed-form det's guards and the task Jacobian, which the method then solves by LU.
fn lu_solve(model: &Model, analysis: &TaskAnalysis, sq: &SquareTask) -> Solve {
    // `forward:`'s outputs are the task, with no declaration: their Jacobian as it is.
    let mut f = super::task_jacobian(model).unwrap_or_else(|| {
        let mut dag = Dag::default();
        let polys: Vec<Poly> = super::present(&analysis.jacobian).into_iter().flatten().collect();
        let outputs = super::roots_of(&mut dag, &polys);
        Formula { dag, guards: Vec::new(), outputs, host: None }
    });
    let mut guards = det_guards(model, analysis, sq, &mut f.dag);
    // An Euler task's D guard is in both: once is enough.
    for g in std::mem::take(&mut f.guards) {
        if !guards.contains(&g) {
            guards.push(g);
        }
    }
    f.guards = guards;
    Solve::Lu { guarded_jacobian: f }
}

fn det(analysis: &TaskAnalysis, sq: &SquareTask) -> Formula {
    let mut dag = Dag::default();
    let mut root = factored_node(&mut dag, &sq.det);
    let Some(denoms) = Denoms::new(&mut dag, analysis) else { return Formula { dag, guards: Vec::new(), outputs: vec![root], host: None } };
    // det J_a = det(numerators) / product of the rows' denominators.
    for denom in &analysis.denoms {
        if let Some(f) = denoms.reciprocal(*denom) {
            root = dag.mul(root, f);
        }
    }
    let guards = vec![denoms.guard(&mut dag)];
    Formula { dag, guards, outputs: vec![root], host: None }
}

/// |det(numerators)| against its scale, and |D| (the representation's singularity).
fn det_guards(model: &Model, analysis: &TaskAnalysis, sq: &SquareTask, dag: &mut Dag) -> Vec<(Id, Id)> {
    let det = factored_node(dag, &sq.det);
    let reach = reach(model, dag);
    let scale = factored_scale(dag, &sq.det, reach);
    let mut guards = vec![(det, scale)];
    guards.extend(Denoms::new(dag, analysis).map(|d| d.guard(dag)));
    guards
}

/// Closed form: entries adj[i][j] / det, times row j's denominator for Euler rows
/// (J_a = diag(1/den) N, so J_a^-1 = adj(N) diag(den) / det N); joint rates adj v / det.
fn adjugate_solve(model: &Model, analysis: &TaskAnalysis, sq: &SquareTask, adj: &[Vec<Poly>]) -> Solve {
    let dof = model.robot.dof();
    let mut dag = Dag::default();
    let guards = det_guards(model, analysis, sq, &mut dag);
    let det = guards[0].0;
    let denoms = Denoms::new(&mut dag, analysis);
    let adj_polys: Vec<Poly> = adj.iter().flatten().cloned().collect();
    let mut adj_roots = roots_of(&mut dag, &adj_polys);
    if let Some(den) = &denoms {
        for (k, root) in adj_roots.iter_mut().enumerate() {
            if let Some(v) = den.value(analysis.denoms[k % dof]) {
                *root = dag.mul(*root, v);
            }
        }
    }
    let one = dag.lit(Number::ONE);
    let inv_det = dag.add_node(Node::Div(one, det));
    let inverse: Vec<Id> = adj_roots.iter().map(|&a| dag.mul(a, inv_det)).collect();
    let mut rates = Vec::new();
    for i in 0..dof {
        let mut acc: Option<Id> = None;
        for j in 0..dof {
            let v = dag.add_node(Node::Input(0, j as u16));
            let t = dag.mul(adj_roots[i * dof + j], v);
            acc = Some(match acc {
                None => t,
                Some(a) => dag.add_node(Node::Add(a, t)),
            });
        }
        let sum = acc.unwrap_or(one);
        rates.push(dag.mul(sum, inv_det));
    }
    // One arena for both methods: each emits only what its own outputs reach.
    let inverse = Formula { dag: dag.clone(), guards: guards.clone(), outputs: inverse, host: None };
    let joint_rates = Formula { dag, guards, outputs: rates, host: None };
    Solve::Adjugate { inverse, joint_rates }
}

/// inverse and joint_rates by the triangular solve in the frame where J splits finest, guarded by each
/// block's determinant that depends on the configuration (det J is their product).
fn triangular_solve(model: &Model, sp: &crate::derive::task::TriangularInverse) -> Solve {
    let (inverse, joint_rates) = inverse_and_rates(&|dag, velocities| {
        let reach = reach(model, dag);
        let mut guards = Vec::new();
        let inv_dets: Vec<staged::S> = sp
            .blocks
            .iter()
            .map(|b| match b.det.factors.is_empty() {
                // A constant det is never zero here: `derive` leaves an arm with such a block to LU.
                true => b.det.constant.recip().and_then(|r| staged::constant(dag, r)),
                false => {
                    let det = factored_node(dag, &b.det);
                    guards.push((det, factored_scale(dag, &b.det, reach)));
                    Some(Signed { id: triangular::reciprocal(dag, det), negated: false })
                }
            })
            .collect();
        let rates = velocities.iter().flat_map(|v| triangular::solve(dag, sp, v, &inv_dets)).collect();
        (guards, rates)
    });
    Solve::Triangular { inverse, joint_rates }
}

/// The velocities a solve is applied to, and what it returns: its guards and the rates.
type SolveWith<'a> = dyn Fn(&mut Dag, &[[staged::S; 6]]) -> (Vec<(Id, Id)>, Vec<Id>) + 'a;

/// joint_rates as the solve applied to the input `v`; the inverse column by column, as the
/// solve applied to each unit task velocity (row-major out).
fn inverse_and_rates(solve: &SolveWith) -> (Formula, Formula) {
    let build = |velocities: &dyn Fn(&mut Dag) -> Vec<[staged::S; 6]>| {
        let mut dag = Dag::default();
        let v = velocities(&mut dag);
        let (guards, outputs) = solve(&mut dag, &v);
        Formula { dag, guards, outputs, host: None }
    };
    let joint_rates = build(&|dag: &mut Dag| vec![std::array::from_fn(|i| Some(Signed { id: dag.add_node(Node::Input(0, i as u16)), negated: false }))]);
    let mut inverse = build(&|dag: &mut Dag| (0..6).map(|m| std::array::from_fn(|i| if i == m { staged::constant(dag, Number::ONE) } else { None })).collect());
    // Column-major (6 rates per unit vector) to row-major.
    let columns = std::mem::take(&mut inverse.outputs);
    inverse.outputs = (0..36).map(|k| columns[(k % 6) * 6 + k / 6]).collect();
    (inverse, joint_rates)
}

/// The singular factors' values and scales, in pairs.
fn singular(model: &Model, sq: &SquareTask) -> Formula {
    let mut dag = Dag::default();
    let mut outputs = Vec::new();
    let reach = reach(model, &mut dag);
    for f in &sq.singular {
        let s = dag.poly(&f.factor);
        outputs.push(dag.resolve(s));
        outputs.push(scale_node(&mut dag, &f.factor, reach));
    }
    Formula { dag, guards: Vec::new(), outputs, host: None }
}

/// Yoshikawa's manipulability sqrt(det(J J^T)) of a redundant task, as the root of the sum
/// of the squared M x M minors (Cauchy-Binet), each in factored closed form.
pub fn manipulability(minors: &[Factored]) -> Formula {
    let mut m = Manipulability::default();
    for f in minors {
        m.push(f);
    }
    m.finish()
}

/// [`manipulability`] built one minor at a time, so that the derivation of the minors can
/// stop once the formula is too large to emit: the formula of the first minors is part of the
/// formula of them all, so its operation count only grows as minors are added.
#[derive(Default)]
pub struct Manipulability {
    dag: Dag,
    sum: Option<Id>,
}

impl Manipulability {
    /// Adds `f`'s square to the sum (a zero minor adds nothing).
    pub fn push(&mut self, f: &Factored) {
        if f.is_zero() {
            return;
        }
        let x = factored_node(&mut self.dag, f);
        let sq = self.dag.mul(x, x);
        self.sum = Some(match self.sum {
            None => sq,
            Some(acc) => self.dag.add_node(Node::Add(acc, sq)),
        });
    }

    /// The operations of the formula of the minors added so far (the sum and its root), as
    /// [`super::MAX_FUNCTION_OPS`] counts them.
    pub fn ops(&self) -> usize {
        self.sum.map_or(0, |s| self.dag.count_ops(&self.dag.reachable(&[s])).total() + 1)
    }

    pub fn finish(mut self) -> Formula {
        let root = match self.sum {
            Some(s) => self.dag.add_node(Node::Sqrt(s)),
            None => self.dag.lit(Number::ZERO),
        };
        Formula { dag: self.dag, guards: Vec::new(), outputs: vec![root], host: None }
    }
}
