//! Derived model -> the generated struct, its methods and its symbolic description. The
//! mathematics arrives finished (see `derive.rs`): this stage lowers expressions to an
//! arena (`dag`), chooses between the closed forms and the link-by-link chain (`staged`),
//! and emits tokens (`emit`).

mod block;
pub(crate) mod dag;
mod describe;
mod emit;
mod hygiene;
mod numeric;
pub(crate) mod staged;

pub use crate::derive::Model;
pub use hygiene::absolute_paths;
use crate::model::TaskFrame;
use crate::symbolic::matrix::{Factored, Matrix};
use crate::symbolic::poly::{Atom, Poly};
use crate::symbolic::number::Number;
use crate::symbolic::trig::recombine;
use crate::euler::Denom;
use crate::task::{SquareTask, TaskAnalysis};
pub use dag::Ops;
use dag::{Dag, Id, Node, Signed};
use emit::body;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

fn present(m: &Matrix) -> Matrix {
    m.iter().map(|row| row.iter().map(recombine).collect()).collect()
}

/// `SMatrix::from_array_storage(ArrayStorage([[col 0], [col 1], ...]))` from row-major outputs.
fn matrix_tokens(outputs: &[TokenStream], rows: usize, cols: usize) -> TokenStream {
    let columns = (0..cols).map(|c| {
        let entries = (0..rows).map(|r| &outputs[r * cols + c]);
        quote!([#(#entries),*])
    });
    quote!(::jacobian::__private::SMatrix::from_array_storage(::jacobian::__private::ArrayStorage([#(#columns),*])))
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

/// Nodes for a factored determinant: constant * product of factors.
fn factored_node(dag: &mut Dag, f: &Factored) -> Id {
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
/// |coefficient| * product of |parameter| and |prismatic variable| (sines and cosines count as
/// 1). It scales singularity tolerances to the robot's own link lengths.
fn scale_node(dag: &mut Dag, p: &Poly) -> Id {
    let mut sum: Option<Id> = None;
    for (m, c) in p.terms() {
        let mut term = dag.lit(c.abs());
        for (a, e) in m {
            let leaf = match a {
                Atom::Param(i) => dag.add_node(Node::Param(*i)),
                Atom::Slide(j) => dag.add_node(Node::Joint(*j)),
                Atom::Trig(..) => continue,
            };
            let abs = dag.add_node(Node::Abs(leaf));
            for _ in 0..*e {
                term = dag.mul(term, abs);
            }
        }
        sum = Some(match sum {
            None => term,
            Some(s) => dag.add_node(Node::Add(s, term)),
        });
    }
    sum.unwrap_or_else(|| dag.lit(Number::ONE))
}

fn factored_scale(dag: &mut Dag, f: &Factored) -> Id {
    let mut acc = dag.lit(f.constant.abs());
    for (p, e) in &f.factors {
        let s = scale_node(dag, p);
        for _ in 0..*e {
            acc = dag.mul(acc, s);
        }
    }
    acc
}

/// The nodes of a task's Euler denominators: D, sqrt(D) and their reciprocals.
struct Denoms {
    d: Id,
    root: Id,
    inv_d: Id,
    inv_root: Id,
}

impl Denoms {
    fn new(dag: &mut Dag, task: &TaskAnalysis) -> Option<Denoms> {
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
    fn reciprocal(&self, denom: Denom) -> Option<Id> {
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
fn euler_entry(dag: &mut Dag, coefficients: &[Poly; 3], w: &[&Poly]) -> Id {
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
fn guard_tokens(pairs: &[(&TokenStream, &TokenStream)]) -> TokenStream {
    let checks = pairs.iter().map(|(v, s)| {
        quote! {
            if ::jacobian::__private::is_negligible(#v, #s, ::jacobian::__private::default_tolerance::<T>()) {
                return None;
            }
        }
    });
    quote!(#(#checks)*)
}

pub(crate) struct Method {
    name: String,
    doc: String,
    tokens: TokenStream,
    /// What the body costs, when it is straight-line closed-form code.
    ops: Option<Ops>,
}

impl Model<'_> {
    fn n_lit(&self) -> Literal {
        Literal::usize_unsuffixed(self.robot.dof())
    }

    /// The cheaper of the expanded closed forms and the staged chain (see `staged.rs`). Both
    /// are built into one arena; the unchosen one's nodes are simply not reachable. (Choosing
    /// output by output was tried: on the gallery it never beat the whole-method choice.)
    fn cheaper(&self, expanded: impl Fn(&mut Dag) -> Vec<Id>, staged: impl Fn(&mut Dag) -> Vec<Id>, given_trig: bool) -> (Dag, Vec<Id>) {
        let mut dag = Dag::default();
        let a = expanded(&mut dag);
        let b = staged(&mut dag);
        let cost = |r: &[Id]| {
            let ops = dag.count_ops(&dag.reachable(r));
            if given_trig { ops.total() - 2 * ops.sin_cos } else { ops.total() }
        };
        let choice = if cost(&b) < cost(&a) { b } else { a };
        (dag, choice)
    }

    /// The cheaper of the closed forms (when the model has them) and the staged chain.
    fn closed_or_staged(&self, expanded: impl Fn(&mut Dag) -> Vec<Id>, staged: impl Fn(&mut Dag) -> Vec<Id>, given_trig: bool) -> (Dag, Vec<Id>) {
        if self.derived.is_some() {
            return self.cheaper(expanded, staged, given_trig);
        }
        let mut dag = Dag::default();
        let roots = staged(&mut dag);
        (dag, roots)
    }

    /// The staged rows of the base or tool Jacobian (row-major, N per row).
    fn staged_rows(&self, dag: &mut Dag, frame: TaskFrame, rows: &[usize]) -> Vec<Id> {
        let n = self.robot.dof();
        let all = match frame {
            TaskFrame::Base => staged::jacobian(dag, self.robot, &self.chain, self.derived.as_ref()),
            TaskFrame::Tool => staged::jacobian_tool(dag, self.robot, &self.chain, self.derived.as_ref()),
        };
        rows.iter().flat_map(|&r| all.get(r * n..(r + 1) * n).unwrap_or(&[]).to_vec()).collect()
    }

    fn pose_roots(&self, dag: &mut Dag) -> Vec<Id> {
        let Some(derived) = &self.derived else { return Vec::new() };
        let pose = &derived.pose;
        let mut polys: Vec<Poly> = pose.p.iter().map(recombine).collect();
        polys.extend(pose.r.iter().flatten().map(recombine));
        roots_of(dag, &polys)
    }

    fn jacobian_roots(&self, dag: &mut Dag) -> Vec<Id> {
        let Some(derived) = &self.derived else { return Vec::new() };
        let polys: Vec<Poly> = present(&derived.jacobian).into_iter().flatten().collect();
        roots_of(dag, &polys)
    }

    fn forward(&self) -> Method {
        let (dag, roots) = self.closed_or_staged(|d| self.pose_roots(d), |d| staged::pose(d, self.robot, &self.chain, self.derived.as_ref()), false);
        let b = body(self.robot, &dag, &roots, &[], false);
        let (stmts, o) = (b.statements, &b.outputs);
        let n = self.n_lit();
        let (px, py, pz) = (&o[0], &o[1], &o[2]);
        let r = &o[3..12];
        let tokens = quote! {
            pub fn forward(&self, q: &[T; #n]) -> ::jacobian::__private::IsometryMatrix3<T> {
                #stmts
                ::jacobian::__private::IsometryMatrix3::from_parts(
                    ::jacobian::__private::Translation3::new(#px, #py, #pz),
                    ::jacobian::__private::Rotation3::from_matrix_unchecked(
                        ::jacobian::__private::Matrix3::new(#(#r),*)),
                )
            }
        };
        Method { name: "forward".into(), doc: describe::forward_doc(self, b.ops), tokens, ops: Some(b.ops) }
    }

    /// `jacobian`, `jacobian_tool` or `task_jacobian` (geometric rows `rows` in `frame`);
    /// `m` the closed forms when the model has them.
    fn jacobian_method(&self, name: &str, m: Option<&Matrix>, frame: TaskFrame, rows: &[usize]) -> Method {
        let expanded = |dag: &mut Dag| {
            let polys: Vec<Poly> = m.map(present).unwrap_or_default().into_iter().flatten().collect();
            roots_of(dag, &polys)
        };
        let staged = |dag: &mut Dag| self.staged_rows(dag, frame, rows);
        // Euler-rate rows (6..) exist only as closed forms.
        let geometric = rows.iter().all(|&r| r < 6);
        let (dag, roots) = match (m, geometric) {
            (Some(_), true) => self.closed_or_staged(expanded, staged, false),
            (Some(_), false) => {
                let mut dag = Dag::default();
                let roots = expanded(&mut dag);
                (dag, roots)
            }
            (None, _) => self.closed_or_staged(|_| Vec::new(), staged, false),
        };
        let b = body(self.robot, &dag, &roots, &[], false);
        let stmts = b.statements;
        let n = self.n_lit();
        let rows_lit = Literal::usize_unsuffixed(rows.len());
        let value = matrix_tokens(&b.outputs, rows.len(), self.robot.dof());
        let ident = format_ident!("{}", name);
        let tokens = quote! {
            pub fn #ident(&self, q: &[T; #n]) -> ::jacobian::__private::SMatrix<T, #rows_lit, #n> {
                #stmts
                #value
            }
        };
        let frame_name = match (name, frame) {
            ("task_jacobian", _) => "task",
            (_, TaskFrame::Base) => "base",
            (_, TaskFrame::Tool) => "tool",
        };
        Method { name: name.into(), doc: describe::jacobian_doc(self, m, frame_name, b.ops), tokens, ops: Some(b.ops) }
    }

    /// tau = J^T F for a wrench F = [f; n] at the tool origin, in the frame of `m`.
    fn torques_method(&self, name: &str, m: Option<&Matrix>, frame: TaskFrame) -> Method {
        let mut dag = Dag::default();
        let dof = self.robot.dof();
        // Each entry of J: the closed form, or (without closed forms) the staged chain's node.
        let entries: Vec<Vec<Signed>> = match m {
            Some(m) => present(m).iter().map(|row| row.iter().map(|e| dag.poly(e)).collect()).collect(),
            None => {
                let ids = self.staged_rows(&mut dag, frame, &[0, 1, 2, 3, 4, 5]);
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
        let b = body(self.robot, &dag, &roots, &[format_ident!("wrench")], false);
        let (stmts, outs) = (b.statements, &b.outputs);
        let n = self.n_lit();
        let ident = format_ident!("{}", name);
        let tokens = quote! {
            pub fn #ident(&self, q: &[T; #n], wrench: &::jacobian::__private::SVector<T, 6>) -> ::jacobian::__private::SVector<T, #n> {
                #stmts
                ::jacobian::__private::SVector::from_array_storage(::jacobian::__private::ArrayStorage([[#(#outs),*]]))
            }
        };
        let frame = if frame == TaskFrame::Base { "base" } else { "tool" };
        Method { name: name.into(), doc: describe::torques_doc(self, m, frame, b.ops), tokens, ops: Some(b.ops) }
    }

    /// The pose and the base Jacobian (and, for a square task, det) from one set of sines and
    /// cosines: cheaper than the separate calls, which each compute them.
    fn combined_method(&self) -> Method {
        // A task with Euler rows has a det that can be undefined: it is not bundled here.
        let square = self.task.as_ref().filter(|t| !t.is_rational()).and_then(|t| t.square.as_ref());
        let with_det = |dag: &mut Dag, mut roots: Vec<Id>| {
            if let Some(sq) = square {
                roots.push(factored_node(dag, &sq.det));
            }
            roots
        };
        let (dag, roots) = self.closed_or_staged(
            |d| {
                let mut r = self.pose_roots(d);
                r.extend(self.jacobian_roots(d));
                with_det(d, r)
            },
            |d| {
                let mut r = staged::pose(d, self.robot, &self.chain, self.derived.as_ref());
                r.extend(staged::jacobian(d, self.robot, &self.chain, self.derived.as_ref()));
                with_det(d, r)
            },
            false,
        );
        let b = body(self.robot, &dag, &roots, &[], false);
        let (stmts, o) = (b.statements, &b.outputs);
        let n = self.n_lit();
        let (px, py, pz) = (&o[0], &o[1], &o[2]);
        let r = &o[3..12];
        let jac = matrix_tokens(&o[12..12 + 6 * self.robot.dof()], 6, self.robot.dof());
        let pose_tokens = quote! {
            ::jacobian::__private::IsometryMatrix3::from_parts(
                ::jacobian::__private::Translation3::new(#px, #py, #pz),
                ::jacobian::__private::Rotation3::from_matrix_unchecked(::jacobian::__private::Matrix3::new(#(#r),*)),
            )
        };
        let tokens = match square {
            Some(_) => {
                let det = &o[12 + 6 * self.robot.dof()];
                quote! {
                    pub fn forward_jacobian_det(&self, q: &[T; #n]) -> (::jacobian::__private::IsometryMatrix3<T>, ::jacobian::__private::SMatrix<T, 6, #n>, T) {
                        #stmts
                        (#pose_tokens, #jac, #det)
                    }
                }
            }
            None => quote! {
                pub fn forward_and_jacobian(&self, q: &[T; #n]) -> (::jacobian::__private::IsometryMatrix3<T>, ::jacobian::__private::SMatrix<T, 6, #n>) {
                    #stmts
                    (#pose_tokens, #jac)
                }
            },
        };
        let name = if square.is_some() { "forward_jacobian_det" } else { "forward_and_jacobian" };
        Method { name: name.into(), doc: describe::combined_doc(square.is_some(), b.ops), tokens, ops: Some(b.ops) }
    }

    /// The base Jacobian from sines and cosines the caller already has: `sin_cos[i]` is
    /// (sin q_i, cos q_i) for each revolute joint (ignored for prismatic ones).
    fn jacobian_sin_cos_method(&self) -> Method {
        let (dag, roots) = self.closed_or_staged(|d| self.jacobian_roots(d), |d| staged::jacobian(d, self.robot, &self.chain, self.derived.as_ref()), true);
        let b = body(self.robot, &dag, &roots, &[], true);
        let prologue = emit::given_sin_cos_statements(self.robot, &dag, &roots);
        let stmts = b.statements;
        let n = self.n_lit();
        let value = matrix_tokens(&b.outputs, 6, self.robot.dof());
        let tokens = quote! {
            pub fn jacobian_sin_cos(&self, q: &[T; #n], sin_cos: &[(T, T); #n]) -> ::jacobian::__private::SMatrix<T, 6, #n> {
                #prologue
                #stmts
                #value
            }
        };
        Method { name: "jacobian_sin_cos".into(), doc: describe::jacobian_sin_cos_doc(b.ops), tokens, ops: Some(b.ops) }
    }

    /// The task Jacobian of a task with Euler-rate rows: `None` at the representation's
    /// singularity, where those rows are infinite.
    fn rational_task_jacobian(&self, task: &TaskAnalysis) -> Method {
        let mut dag = Dag::default();
        let denoms = Denoms::new(&mut dag, task);
        let mut roots = Vec::new();
        let rows = self.robot.task.as_ref().map(|t| t.rows.clone()).unwrap_or_default();
        for ((row, denom), &which) in present(&task.jacobian).iter().zip(&task.denoms).zip(&rows) {
            for (col, e) in row.iter().enumerate() {
                let id = match (&task.euler, which) {
                    // Euler rows are emitted as c . w from the rotation and the angular rows,
                    // which the method computes anyway, instead of their expanded products.
                    (Some(set), 6..) if e.as_constant().is_none() => {
                        let w: Vec<&Poly> = (3..6).map(|r| self.derived.as_ref().map(|d| &d.jacobian[r][col]).unwrap_or(e)).collect();
                        euler_entry(&mut dag, &set.coefficients[(which - 6) % 3], &w)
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
        let one = dag.lit(Number::ONE);
        let d = denoms.as_ref().map(|d| d.d).unwrap_or(one);
        let mut all = vec![d, one];
        all.extend(&roots);
        let b = body(self.robot, &dag, &all, &[], false);
        let guard = guard_tokens(&[(&b.outputs[0], &b.outputs[1])]);
        let stmts = b.statements;
        let n = self.n_lit();
        let m = task.jacobian.len();
        let rows_lit = Literal::usize_unsuffixed(m);
        let value = matrix_tokens(&b.outputs[2..], m, self.robot.dof());
        let tokens = quote! {
            pub fn task_jacobian(&self, q: &[T; #n]) -> Option<::jacobian::__private::SMatrix<T, #rows_lit, #n>> {
                #stmts
                #guard
                Some(#value)
            }
        };
        Method { name: "task_jacobian".into(), doc: describe::jacobian_doc(self, Some(&task.jacobian), "task", b.ops), tokens, ops: Some(b.ops) }
    }

    fn det_method(&self, task: &TaskAnalysis, sq: &SquareTask) -> Method {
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
    fn inverse_methods(&self, task: &TaskAnalysis, sq: &SquareTask) -> [Method; 2] {
        let n = self.n_lit();
        let dof = self.robot.dof();
        let mut dag = Dag::default();
        let det = factored_node(&mut dag, &sq.det);
        let scale = factored_scale(&mut dag, &sq.det);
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
                Some(#value)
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
                Some(::jacobian::__private::SVector::from_array_storage(::jacobian::__private::ArrayStorage([[#(#rates),*]])))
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
            let (da, sa) = (factored_node(&mut dag, &blk.det_a), factored_scale(&mut dag, &blk.det_a));
            let (dc, sc) = (factored_node(&mut dag, &blk.det_c), factored_scale(&mut dag, &blk.det_c));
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
                Some(::jacobian::__private::SVector::from_array_storage(::jacobian::__private::ArrayStorage([[#(#rates),*]])))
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
                Some(#value)
            }
        };
        [
            Method { name: "inverse".into(), doc: describe::block_inverse_doc(self, sq, blk, iops), tokens: inverse, ops: Some(iops) },
            Method { name: "joint_rates".into(), doc: describe::block_inverse_doc(self, sq, blk, rops), tokens: joint_rates, ops: Some(rops) },
        ]
    }

    fn singularity_methods(&self, sq: &SquareTask) -> [Method; 2] {
        let n = self.n_lit();
        let mut dag = Dag::default();
        let mut roots = Vec::new();
        for f in &sq.singular {
            let s = dag.poly(&f.factor);
            roots.push(dag.resolve(s));
            roots.push(scale_node(&mut dag, &f.factor));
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
    fn manipulability_method(&self, minors: &[Factored]) -> Method {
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

    fn methods(&self) -> Vec<Method> {
        let derived = self.derived.as_ref();
        let mut out = vec![
            self.forward(),
            self.jacobian_method("jacobian", derived.map(|d| &d.jacobian), TaskFrame::Base, &[0, 1, 2, 3, 4, 5]),
            self.jacobian_method("jacobian_tool", derived.map(|d| &d.jacobian_tool), TaskFrame::Tool, &[0, 1, 2, 3, 4, 5]),
            self.combined_method(),
            self.jacobian_sin_cos_method(),
            self.torques_method("joint_torques", derived.map(|d| &d.jacobian), TaskFrame::Base),
            self.torques_method("joint_torques_tool", derived.map(|d| &d.jacobian_tool), TaskFrame::Tool),
        ];
        let Some(decl) = &self.robot.task else { return out };
        match &self.task {
            Some(task) if task.is_rational() => out.push(self.rational_task_jacobian(task)),
            task => out.push(self.jacobian_method("task_jacobian", task.as_ref().map(|t| &t.jacobian), decl.frame, &decl.rows)),
        }
        if let Some(minors) = self.task.as_ref().and_then(|t| t.minors.as_ref()) {
            out.push(self.manipulability_method(minors));
        }
        let wanted = self.robot.outputs;
        let methods = match self.task.as_ref().map(|t| (t, t.square.as_ref())) {
            Some((task, Some(sq))) => {
                let [inverse, joint_rates] = self.inverse_methods(task, sq);
                let [singularity, factors] = self.singularity_methods(sq);
                [self.det_method(task, sq), inverse, joint_rates, singularity, factors]
            }
            // A square task without a closed-form determinant (within the budget, or without
            // closed forms at all): LU at run time.
            _ if decl.rows.len() == self.robot.dof() => numeric::methods(self),
            _ => return out,
        };
        let [det, inverse, joint_rates, singularity, factors] = methods;
        out.extend([(wanted.det, det), (wanted.inverse, inverse), (wanted.joint_rates, joint_rates)].into_iter().filter(|w| w.0).map(|w| w.1));
        if wanted.singularity {
            out.extend([singularity, factors]);
        }
        out
    }
}

/// The whole expansion for a checked robot.
pub fn generate(model: &Model) -> TokenStream {
    let robot = model.robot;
    let name = &robot.name;
    let vis = &robot.vis;
    let attrs = &robot.attrs;
    let n = model.n_lit();
    let params = &robot.params;
    let fields = if params.is_empty() {
        quote!({ _scalar: ::core::marker::PhantomData<T> })
    } else {
        let docs = params.iter().map(|p| format!("The link parameter `{p}` of the DH table (the table's length unit, or radians in an angle column)."));
        quote!({ #( #[doc = #docs] pub #params: T, )* })
    };
    let constructor_body = if params.is_empty() {
        quote!(Self { _scalar: ::core::marker::PhantomData })
    } else {
        quote!(Self { #(#params),* })
    };
    let methods = model.methods();
    let method_tokens = methods.iter().map(|m| {
        let doc = &m.doc;
        let t = &m.tokens;
        quote!(#[doc = #doc] #[inline] #t)
    });
    let costs: Vec<(String, Ops)> = methods.iter().filter_map(|m| m.ops.map(|o| (m.name.clone(), o))).collect();
    let symbolic = describe::symbolic(&model, &costs);
    let default_impl = params.is_empty().then(|| {
        quote! {
            impl<T: ::jacobian::__private::Real> ::core::default::Default for #name<T> {
                fn default() -> Self { Self::new() }
            }
        }
    });
    let new_doc = describe::new_doc(&model);
    let dof_doc = format!("The number of joints: {}.", robot.dof());
    // A URDF robot: the file is a dependency of the build, and its joint limits are constants.
    let urdf_items = robot.urdf.as_ref().map(|u| {
        let file = &u.file;
        let limits = u.limits.iter().map(|l| match l {
            Some((lo, hi)) => quote!(Some((#lo, #hi))),
            None => quote!(None),
        });
        let doc = format!("Each joint's (lower, upper) position limit from `{file}` [rad, or m for prismatic joints]; `None` for continuous joints and joints without a <limit>.");
        (
            quote! { const _: &[u8] = ::core::include_bytes!(#file); },
            quote! { #[doc = #doc] pub const JOINT_LIMITS: [Option<(f64, f64)>; #n] = [#(#limits),*]; },
        )
    });
    let (urdf_dependency, urdf_limits) = match urdf_items {
        Some((a, b)) => (a, b),
        None => (TokenStream::new(), TokenStream::new()),
    };
    let tokens = quote! {
        #(#attrs)*
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq)]
        #vis struct #name<T = f64> #fields

        impl<T: ::jacobian::__private::Real> #name<T> {

            #[doc = #new_doc]
            pub const fn new(#(#params: T),*) -> Self {
                #constructor_body
            }

            #(#method_tokens)*
        }

        impl #name<f64> {
            #[doc = #dof_doc]
            pub const DOF: usize = #n;

            #urdf_limits

            /// The closed forms derived from the table, as text (`Display` prints them all).
            pub const SYMBOLIC: ::jacobian::__private::Symbolic = #symbolic;
        }

        impl<T: ::jacobian::__private::Real> ::jacobian::__private::Kinematics<T, #n> for #name<T> {
            fn forward(&self, q: &[T; #n]) -> ::jacobian::__private::IsometryMatrix3<T> {
                #name::forward(self, q)
            }
            fn jacobian(&self, q: &[T; #n]) -> ::jacobian::__private::SMatrix<T, 6, #n> {
                #name::jacobian(self, q)
            }
            fn jacobian_tool(&self, q: &[T; #n]) -> ::jacobian::__private::SMatrix<T, 6, #n> {
                #name::jacobian_tool(self, q)
            }
        }

        #default_impl

        #urdf_dependency
    };
    hygiene::absolute_paths(tokens)
}

