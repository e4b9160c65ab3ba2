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
mod square;
pub(crate) mod staged;

pub use crate::derive::Model;
pub use hygiene::absolute_paths;
use crate::model::TaskFrame;
use crate::symbolic::matrix::Matrix;
use crate::symbolic::poly::Poly;
use crate::symbolic::number::Number;
use crate::symbolic::trig::recombine;
use crate::task::TaskAnalysis;
use square::{euler_entry, factored_node, guard_tokens, Denoms};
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
        // A square task whose det has no closed form bundles the LU det, so that the method
        // set does not depend on how large the closed forms came out.
        let numeric_det = square.is_none() && self.robot.task.as_ref().is_some_and(|t| t.rows.len() == self.robot.dof() && t.rows.iter().all(|&r| r < 6));
        let tokens = match square {
            None if numeric_det => quote! {
                pub fn forward_jacobian_det(&self, q: &[T; #n]) -> (::jacobian::__private::IsometryMatrix3<T>, ::jacobian::__private::SMatrix<T, 6, #n>, T) {
                    #stmts
                    (#pose_tokens, #jac, ::jacobian::__private::det_and_scale(&self.task_jacobian(q)).0)
                }
            },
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
        let with_det = square.is_some() || numeric_det;
        let name = if with_det { "forward_jacobian_det" } else { "forward_and_jacobian" };
        let ops = (!numeric_det).then_some(b.ops);
        Method { name: name.into(), doc: describe::combined_doc(with_det, b.ops), tokens, ops }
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
    // The emitters' own tokens get ::core paths; the user's (attributes, names) stay as written.
    let method_tokens = methods.iter().map(|m| {
        let doc = &m.doc;
        let t = hygiene::absolute_paths(m.tokens.clone());
        quote!(#[doc = #doc] #[inline] #t)
    });
    let costs: Vec<(String, Ops)> = methods.iter().filter_map(|m| m.ops.map(|o| (m.name.clone(), o))).collect();
    let symbolic = hygiene::absolute_paths(describe::symbolic(model, &costs));
    let (attrs, cfgs, derives) = split_attributes(attrs);
    let default_impl = params.is_empty().then(|| {
        quote! {
            #(#cfgs)*
            impl<T: ::jacobian::__private::Real> ::core::default::Default for #name<T> {
                fn default() -> Self { Self::new() }
            }
        }
    });
    let new_doc = describe::new_doc(model);
    let dof_doc = format!("The number of joints: {}.", robot.dof());
    // A URDF robot: the file is a dependency of the build, and its joint limits are constants.
    // A URDF robot: the file is a dependency of the build.
    let urdf_dependency = robot.urdf.as_ref().map(|u| {
        let file = &u.file;
        quote! { #(#cfgs)* const _: &[u8] = ::core::include_bytes!(#file); }
    });
    let (urdf_limits, within_limits) = limits_items(robot).unzip();
    quote! {
        #(#attrs)*
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq #(, #derives)*)]
        #vis struct #name<T = f64> #fields

        #(#cfgs)*
        // The literals are the table's own numbers (a 45-degree twist's sine is 0.7071...),
        // not approximations of `core::f64::consts` that clippy should point at.
        #[allow(clippy::approx_constant)]
        impl<T: ::jacobian::__private::Real> #name<T> {

            #[doc = #new_doc]
            pub const fn new(#(#params: T),*) -> Self {
                #constructor_body
            }

            #(#method_tokens)*

            #within_limits
        }

        #(#cfgs)*
        #[allow(clippy::approx_constant)] // a URDF's joint limits are its own numbers
        impl #name<f64> {
            #[doc = #dof_doc]
            pub const DOF: usize = #n;

            #urdf_limits

            /// The closed forms derived from the table, as text (`Display` prints them all).
            pub const SYMBOLIC: ::jacobian::__private::Symbolic = #symbolic;
        }

        #(#cfgs)*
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
    }
}

/// `JOINT_LIMITS` (from a URDF or a table's `limits:`) and `within_limits`, for robots that
/// have limits.
fn limits_items(robot: &crate::model::Robot) -> Option<(TokenStream, TokenStream)> {
    let limits = robot.joint_limits()?;
    let n = Literal::usize_unsuffixed(robot.dof());
    let entries = limits.iter().map(|l| match l {
        Some((lo, hi)) => quote!(Some((#lo, #hi))),
        None => quote!(None),
    });
    let source = match &robot.urdf {
        Some(u) => format!("from `{}`", u.file),
        None => "from the table's `limits:`".to_string(),
    };
    let doc = format!("Each joint's (lower, upper) position limit {source} [rad, or the length unit for prismatic joints]; `None` for a joint without limits (continuous).");
    let checks = limits.iter().enumerate().filter_map(|(i, l)| {
        let (lo, hi) = (*l)?;
        let i = Literal::usize_unsuffixed(i);
        Some(quote!(::jacobian::__private::lit::<T>(#lo) <= q[#i] && q[#i] <= ::jacobian::__private::lit::<T>(#hi)))
    });
    let checks: Vec<TokenStream> = checks.collect();
    let body = if checks.is_empty() { quote!(let _ = q; true) } else { quote!(#(#checks)&&*) };
    let constant = hygiene::absolute_paths(quote! { #[doc = #doc] pub const JOINT_LIMITS: [Option<(f64, f64)>; #n] = [#(#entries),*]; });
    let method = quote! {
        /// Whether every joint of `q` is within its limits (`JOINT_LIMITS`, bounds included);
        /// false for a NaN.
        #[inline]
        pub fn within_limits(&self, q: &[T; #n]) -> bool {
            #body
        }
    };
    Some((constant, method))
}

/// The user's attributes on the struct: the rest as written, the `#[cfg]`s (which must apply
/// to every item emitted for it, or a configured-out struct leaves its impls behind), and the
/// traits of the user's `#[derive]`s that the macro does not derive itself (Clone, Copy,
/// Debug and PartialEq are always derived: listing them again is no conflict).
fn split_attributes(attrs: &[syn::Attribute]) -> (Vec<&syn::Attribute>, Vec<&syn::Attribute>, Vec<syn::Path>) {
    const DERIVED: [&str; 4] = ["Clone", "Copy", "Debug", "PartialEq"];
    let (mut rest, mut cfgs, mut derives) = (Vec::new(), Vec::new(), Vec::new());
    for attr in attrs {
        if attr.path().is_ident("cfg") {
            cfgs.push(attr);
            rest.push(attr);
        } else if attr.path().is_ident("derive") {
            let parsed = attr.parse_args_with(syn::punctuated::Punctuated::<syn::Path, syn::Token![,]>::parse_terminated);
            match parsed {
                Ok(paths) => derives.extend(paths.into_iter().filter(|p| !p.segments.last().is_some_and(|s| DERIVED.contains(&s.ident.to_string().as_str())))),
                Err(_) => rest.push(attr),
            }
        } else {
            rest.push(attr);
        }
    }
    (rest, cfgs, derives)
}

