//! The square and redundant task's methods in closed form: det, inverse and joint rates
//! (adjugate over det, or the block-triangular solve), the singularity checks, and
//! manipulability. Their mathematics (factored determinant, adjugate, blocks, Euler
//! denominators) arrives derived in `TaskAnalysis`; this module lowers it to the arena.

use super::dag::{Dag, Id, Node, Signed};
use super::emit::body;
use super::{block, describe, matrix_tokens, roots_of, staged, Method, Model};
use crate::euler::Denom;
use crate::symbolic::matrix::Factored;
use crate::symbolic::number::Number;
use crate::symbolic::poly::{Atom, Monomial, Poly};
use crate::symbolic::trig::recombine;
use crate::task::{SquareTask, TaskAnalysis};
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// Nodes for a factored determinant: constant * product of factors.
pub(super) fn factored_node(dag: &mut Dag, f: &Factored) -> Id {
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

fn factored_scale(dag: &mut Dag, f: &Factored, reach: Id) -> Id {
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
pub(super) struct Denoms {
    pub(super) d: Id,
    root: Id,
    inv_d: Id,
    inv_root: Id,
}

impl Denoms {
    pub(super) fn new(dag: &mut Dag, task: &TaskAnalysis) -> Option<Denoms> {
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
    pub(super) fn reciprocal(&self, denom: Denom) -> Option<Id> {
        match denom {
            Denom::One => None,
            Denom::Square => Some(self.inv_d),
            Denom::Root => Some(self.inv_root),
        }
    }

    /// The row's denominator itself.
    pub(super) fn value(&self, denom: Denom) -> Option<Id> {
        match denom {
            Denom::One => None,
            Denom::Square => Some(self.d),
            Denom::Root => Some(self.root),
        }
    }
}

/// sum_i c_i * w_i, each factor built from its own (recombined) polynomial.
pub(super) fn euler_entry(dag: &mut Dag, coefficients: &[Poly; 3], w: &[&Poly]) -> Id {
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

/// `if |value| <= tol * scale { return None; }` for each pair.
pub(super) fn guard_tokens(pairs: &[(&TokenStream, &TokenStream)]) -> TokenStream {
    let checks = pairs.iter().map(|(v, s)| {
        quote! {
            if ::jacobian::__private::is_negligible(#v, #s, ::jacobian::__private::default_tolerance::<T>()) {
                return None;
            }
        }
    });
    quote!(#(#checks)*)
}

impl Model<'_> {
    /// The robot's reach, the length a prismatic variable is measured against in a
    /// singularity scale: the sum of the magnitudes of every constant length of the chain
    /// (link offsets, tool and base), with |parameter| for a parameter; 1 for a chain without
    /// any (then lengths are measured in the table's unit).
    fn reach_node(&self, dag: &mut Dag) -> Id {
        let frames = self.chain.links.iter().chain([&self.chain.base, &self.chain.tool_offset]);
        let terms = frames.flat_map(|f| f.p.iter()).flat_map(|p| p.terms());
        magnitude(dag, terms, None).unwrap_or_else(|| dag.lit(Number::ONE))
    }

    pub(super) fn det_method(&self, task: &TaskAnalysis, sq: &SquareTask) -> Method {
        let mut dag = Dag::default();
        let mut root = factored_node(&mut dag, &sq.det);
        let n = self.n_lit();
        let Some(denoms) = Denoms::new(&mut dag, task) else {
            let b = body(self.robot, &dag, &[root], &[], false);
            let (stmts, out) = (b.statements, &b.outputs[0]);
            let tokens = quote! {
                pub fn det(&self, q: &[T; #n]) -> T {
                    #stmts
                    #out
                }
            };
            return Method { name: "det".into(), doc: describe::det_doc(self, sq, b.ops), tokens, ops: Some(b.ops) };
        };
        // det J_a = det(numerators) / product of the rows' denominators.
        for denom in &task.denoms {
            if let Some(f) = denoms.reciprocal(*denom) {
                root = dag.mul(root, f);
            }
        }
        let one = dag.lit(Number::ONE);
        let b = body(self.robot, &dag, &[denoms.d, one, root], &[], false);
        let guard = guard_tokens(&[(&b.outputs[0], &b.outputs[1])]);
        let (stmts, out) = (b.statements, &b.outputs[2]);
        let tokens = quote! {
            pub fn det(&self, q: &[T; #n]) -> Option<T> {
                #stmts
                #guard
                Some(#out)
            }
        };
        Method { name: "det".into(), doc: describe::det_doc(self, sq, b.ops), tokens, ops: Some(b.ops) }
    }

    /// inverse and joint_rates: the adjugate over det for small tasks, LU otherwise; `None`
    /// when |det| is below the relative tolerance.
    pub(super) fn inverse_methods(&self, task: &TaskAnalysis, sq: &SquareTask) -> [Method; 2] {
        let n = self.n_lit();
        let dof = self.robot.dof();
        let mut dag = Dag::default();
        let det = factored_node(&mut dag, &sq.det);
        let reach = self.reach_node(&mut dag);
        let scale = factored_scale(&mut dag, &sq.det, reach);
        let denoms = Denoms::new(&mut dag, task);
        let one = dag.lit(Number::ONE);
        let d = denoms.as_ref().map(|d| d.d).unwrap_or(one);
        // |det(numerators)| and |D| (the representation's singularity) must not vanish.
        let guard_roots = [det, scale, d, one];
        let n_guard = guard_roots.len();
        let task_jacobian = if task.is_rational() { quote!(self.task_jacobian(q)?) } else { quote!(self.task_jacobian(q)) };
        if let Some(blk) = &sq.block {
            return self.block_inverse_methods(sq, blk);
        }
        let Some(adj) = &sq.adjugate else {
            let b = body(self.robot, &dag, &guard_roots, &[], false);
            let o = &b.outputs;
            let checks = guard_tokens(&[(&o[0], &o[1]), (&o[2], &o[3])]);
            let stmts = b.statements;
            let guard = quote! {
                #stmts
                #checks
            };
            return [
                Method {
                    name: "inverse".into(),
                    ops: None,
                    doc: describe::inverse_doc(self, sq, None, "LU"),
                    tokens: quote! {
                        pub fn inverse(&self, q: &[T; #n]) -> Option<::jacobian::__private::SMatrix<T, #n, #n>> {
                            #guard
                            ::jacobian::__private::lu_inverse(#task_jacobian)
                        }
                    },
                },
                Method {
                    name: "joint_rates".into(),
                    ops: None,
                    doc: describe::joint_rates_doc(sq, None, "LU"),
                    tokens: quote! {
                        pub fn joint_rates(&self, q: &[T; #n], v: &::jacobian::__private::SVector<T, #n>) -> Option<::jacobian::__private::SVector<T, #n>> {
                            #guard
                            ::jacobian::__private::lu_solve(#task_jacobian, v)
                        }
                    },
                },
            ];
        };
        // Closed form: entries adj[i][j] / det, times row j's denominator for Euler rows
        // (J_a = diag(1/den) N, so J_a^-1 = adj(N) diag(den) / det N).
        let adj_polys: Vec<Poly> = adj.iter().flatten().cloned().collect();
        let mut adj_roots = roots_of(&mut dag, &adj_polys);
        if let Some(den) = &denoms {
            for (k, root) in adj_roots.iter_mut().enumerate() {
                if let Some(v) = den.value(task.denoms[k % dof]) {
                    *root = dag.mul(*root, v);
                }
            }
        }
        let inv_det = dag.add_node(Node::Div(one, det));
        let inv_roots: Vec<Id> = adj_roots.iter().map(|&a| dag.mul(a, inv_det)).collect();
        let mut rate_roots = Vec::new();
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
            rate_roots.push(dag.mul(sum, inv_det));
        }
        let guarded = |roots: &[Id], dag: &Dag| {
            let mut all = guard_roots.to_vec();
            all.extend_from_slice(roots);
            body(self.robot, dag, &all, &[format_ident!("v")], false)
        };
        let bi = guarded(&inv_roots, &dag);
        let o = &bi.outputs;
        let (stmts, checks) = (&bi.statements, guard_tokens(&[(&o[0], &o[1]), (&o[2], &o[3])]));
        let value = matrix_tokens(&bi.outputs[n_guard..], dof, dof);
        let inverse = quote! {
            pub fn inverse(&self, q: &[T; #n]) -> Option<::jacobian::__private::SMatrix<T, #n, #n>> {
                #stmts
                #checks
                ::jacobian::__private::finite(#value)
            }
        };
        let br = guarded(&rate_roots, &dag);
        let o = &br.outputs;
        let (stmts, checks) = (&br.statements, guard_tokens(&[(&o[0], &o[1]), (&o[2], &o[3])]));
        let rates = &br.outputs[n_guard..];
        let joint_rates = quote! {
            pub fn joint_rates(&self, q: &[T; #n], v: &::jacobian::__private::SVector<T, #n>) -> Option<::jacobian::__private::SVector<T, #n>> {
                #stmts
                #checks
                ::jacobian::__private::finite(::jacobian::__private::SVector::from_array_storage(::jacobian::__private::ArrayStorage([[#(#rates),*]])))
            }
        };
        [
            Method { name: "inverse".into(), doc: describe::inverse_doc(self, sq, Some(bi.ops), "adjugate"), tokens: inverse, ops: Some(bi.ops) },
            Method { name: "joint_rates".into(), doc: describe::joint_rates_doc(sq, Some(br.ops), "adjugate"), tokens: joint_rates, ops: Some(br.ops) },
        ]
    }

    /// inverse and joint_rates from the block-triangular form (spherical wrists).
    fn block_inverse_methods(&self, sq: &SquareTask, blk: &crate::task::BlockInverse) -> [Method; 2] {
        let n = self.n_lit();
        let build = |inputs: &dyn Fn(&mut Dag) -> Vec<[staged::S; 6]>| {
            let mut dag = Dag::default();
            let reach = self.reach_node(&mut dag);
            let (da, sa) = (factored_node(&mut dag, &blk.det_a), factored_scale(&mut dag, &blk.det_a, reach));
            let (dc, sc) = (factored_node(&mut dag, &blk.det_c), factored_scale(&mut dag, &blk.det_c, reach));
            let (ia, ic) = (block::reciprocal(&mut dag, da), block::reciprocal(&mut dag, dc));
            let mut roots = vec![da, sa, dc, sc];
            for v in inputs(&mut dag) {
                roots.extend(block::solve(&mut dag, blk, &v, ia, ic));
            }
            let b = body(self.robot, &dag, &roots, &[format_ident!("v")], false);
            let o = &b.outputs;
            let guard = guard_tokens(&[(&o[0], &o[1]), (&o[2], &o[3])]);
            (b.statements, guard, b.outputs[4..].to_vec(), b.ops)
        };
        let (stmts, guard, rates, rops) = build(&|dag: &mut Dag| {
            vec![std::array::from_fn(|i| Some(Signed { id: dag.add_node(Node::Input(0, i as u16)), negated: false }))]
        });
        let joint_rates = quote! {
            pub fn joint_rates(&self, q: &[T; #n], v: &::jacobian::__private::SVector<T, #n>) -> Option<::jacobian::__private::SVector<T, #n>> {
                #stmts
                #guard
                ::jacobian::__private::finite(::jacobian::__private::SVector::from_array_storage(::jacobian::__private::ArrayStorage([[#(#rates),*]])))
            }
        };
        // The inverse column by column: the joint rates for each unit task velocity.
        let (stmts, guard, columns, iops) = build(&|dag: &mut Dag| {
            (0..6).map(|m| std::array::from_fn(|i| if i == m { staged::constant(dag, Number::ONE) } else { None })).collect()
        });
        // columns is column-major (6 rates per unit vector): transpose to row-major.
        let row_major: Vec<TokenStream> = (0..6).flat_map(|r| (0..6).map(move |c| (r, c))).map(|(r, c)| columns[c * 6 + r].clone()).collect();
        let value = matrix_tokens(&row_major, 6, 6);
        let inverse = quote! {
            pub fn inverse(&self, q: &[T; #n]) -> Option<::jacobian::__private::SMatrix<T, #n, #n>> {
                #stmts
                #guard
                ::jacobian::__private::finite(#value)
            }
        };
        [
            Method { name: "inverse".into(), doc: describe::block_inverse_doc(self, sq, blk, iops), tokens: inverse, ops: Some(iops) },
            Method { name: "joint_rates".into(), doc: describe::block_inverse_doc(self, sq, blk, rops), tokens: joint_rates, ops: Some(rops) },
        ]
    }

    pub(super) fn singularity_methods(&self, sq: &SquareTask) -> [Method; 2] {
        let n = self.n_lit();
        let mut dag = Dag::default();
        let mut roots = Vec::new();
        let reach = self.reach_node(&mut dag);
        for f in &sq.singular {
            let s = dag.poly(&f.factor);
            roots.push(dag.resolve(s));
            roots.push(scale_node(&mut dag, &f.factor, reach));
        }
        let b = body(self.robot, &dag, &roots, &[], false);
        let stmts = b.statements;
        let checks = sq.singular.iter().enumerate().map(|(i, f)| {
            let (v, s) = (&b.outputs[2 * i], &b.outputs[2 * i + 1]);
            let idx = Literal::usize_unsuffixed(i);
            let (text, cond) = (&f.text, &f.condition);
            quote! {
                if ::jacobian::__private::is_negligible(#v, #s, tol) {
                    return Some(::jacobian::__private::Singularity { index: #idx, factor: #text, condition: #cond, relative_value: #v / #s });
                }
            }
        });
        let values = (0..sq.singular.len()).map(|i| {
            let (v, s) = (&b.outputs[2 * i], &b.outputs[2 * i + 1]);
            quote!(#v / #s)
        });
        let k = Literal::usize_unsuffixed(sq.singular.len());
        let tokens = quote! {
            pub fn singularity(&self, q: &[T; #n], tol: T) -> Option<::jacobian::__private::Singularity<T>> {
                #stmts
                #(#checks)*
                None
            }
        };
        let factors = quote! {
            pub fn singular_factors(&self, q: &[T; #n]) -> [T; #k] {
                #stmts
                [#(#values),*]
            }
        };
        [
            Method { name: "singularity".into(), doc: describe::singularity_doc(sq), tokens, ops: Some(b.ops) },
            Method { name: "singular_factors".into(), doc: describe::singular_factors_doc(sq), tokens: factors, ops: Some(b.ops) },
        ]
    }

    /// Yoshikawa's manipulability sqrt(det(J J^T)) of a redundant task, as the root of the
    /// sum of the squared M x M minors (Cauchy-Binet), each in factored closed form.
    pub(super) fn manipulability_method(&self, minors: &[Factored]) -> Method {
        let mut dag = Dag::default();
        let mut sum: Option<Id> = None;
        for f in minors.iter().filter(|f| !f.is_zero()) {
            let x = factored_node(&mut dag, f);
            let sq = dag.mul(x, x);
            sum = Some(match sum {
                None => sq,
                Some(acc) => dag.add_node(Node::Add(acc, sq)),
            });
        }
        let root = match sum {
            Some(s) => dag.add_node(Node::Sqrt(s)),
            None => dag.lit(Number::ZERO),
        };
        let b = body(self.robot, &dag, &[root], &[], false);
        let (stmts, out) = (b.statements, &b.outputs[0]);
        let n = self.n_lit();
        let tokens = quote! {
            pub fn manipulability(&self, q: &[T; #n]) -> T {
                #stmts
                #out
            }
        };
        Method { name: "manipulability".into(), doc: describe::manipulability_doc(self, minors, b.ops), tokens, ops: Some(b.ops) }
    }

}
