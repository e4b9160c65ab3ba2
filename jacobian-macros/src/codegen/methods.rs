//! [`Formulas`] -> the methods' tokens: each formula's arena becomes `let` statements
//! (`emit`), its guards `return None` checks, and its outputs the returned value, inside the
//! method's signature. No mathematics here: what a method computes was decided in
//! `formulas`; this module only says how it is called and what it returns.

use super::emit::body;
use super::{describe, numeric, Method, Model};
use crate::formulas::dag::Ops;
use crate::formulas::{Formula, Formulas, Solve, SquareFormulas};
use crate::symbolic::matrix::Matrix;
use crate::derive::task::SquareTask;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote, ToTokens};

/// `SMatrix::from_array_storage(ArrayStorage([[col 0], [col 1], ...]))` from row-major outputs.
pub(super) fn matrix_tokens(outputs: &[TokenStream], rows: usize, cols: usize) -> TokenStream {
    let columns = (0..cols).map(|c| {
        let entries = (0..rows).map(|r| &outputs[r * cols + c]);
        quote!([#(#entries),*])
    });
    quote!(::jacobian::__private::SMatrix::from_array_storage(::jacobian::__private::ArrayStorage([#(#columns),*])))
}

/// `count` matrices of `rows` x `cols` (row-major, one after another in `outputs`; one
/// matrix, not an array, for `None`), as zero matrices into which the entries that are not the
/// constant zero (`zero[i]`) are written.
///
/// For the large and sparse results of trees (a humanoid's four 6 x 34 Jacobians, mostly the
/// zero columns of the other limbs): built as one array expression, LLVM assembles such a value
/// in stack temporaries and copies it twice before it reaches the caller, and on x86-64 those
/// copies took more time than the arithmetic (a third of TALOS's `frame_jacobians`). Zeroed in
/// place, the zeros are one `memset` and each other entry one store.
///
/// On bare metal (`target_os = "none"`) the value is built whole as before: there `memset` is
/// a loop of word stores, and zeroing first and then writing cost Solo-12's four feet 10% more
/// instructions on the Cortex-M4F. A result with fewer than a quarter of its entries zero (a
/// floating base's CoM Jacobian, a single frame's Jacobians) gains nothing from zeroing and is
/// built whole everywhere.
pub(super) fn zeroed_matrices_tokens(outputs: &[TokenStream], zero: &[bool], rows: usize, cols: usize, count: Option<usize>) -> TokenStream {
    let size = rows * cols;
    let whole = match count {
        Some(k) => {
            let ms = (0..k).map(|i| matrix_tokens(&outputs[size * i..size * i + size], rows, cols));
            quote!([#(#ms),*])
        }
        None => matrix_tokens(outputs, rows, cols),
    };
    if 4 * zero.iter().filter(|z| **z).count() < size * count.unwrap_or(1) {
        return whole;
    }
    let writes = (0..count.unwrap_or(1)).flat_map(|k| {
        (0..size).filter(move |&i| !zero[k * size + i]).map(move |i| {
            let (r, c) = (i / cols, i % cols);
            let x = &outputs[k * size + i];
            let at = count.map(|_| quote!([#k]));
            quote!(m #at .data.0[#c][#r] = #x;)
        })
    });
    let matrix = quote!(::jacobian::__private::SMatrix::<T, #rows, #cols>::zeros());
    let init = match count {
        Some(k) => quote!([#matrix; #k]),
        None => matrix,
    };
    quote!({
        #[cfg(not(target_os = "none"))]
        let m = {
            let mut m = #init;
            #(#writes)*
            m
        };
        #[cfg(target_os = "none")]
        let m = #whole;
        m
    })
}

pub(super) fn vector_tokens(outputs: &[TokenStream]) -> TokenStream {
    quote!(::jacobian::__private::SVector::from_array_storage(::jacobian::__private::ArrayStorage([[#(#outputs),*]])))
}

/// A formula as code: the statements (with the guards' checks after them) and one
/// expression per output.
pub(super) struct Emitted {
    pub(super) statements: TokenStream,
    pub(super) outputs: Vec<TokenStream>,
    pub(super) ops: Ops,
    /// The base angles the statements read the sine and cosine of.
    pub(super) bases: Vec<u16>,
}

/// A body that several methods share, as one private `#[inline(always)]` helper that each
/// calls after its own prologue. rustc type-checks and borrow-checks the body once instead
/// of once per method, and checking the emitted statements is most of what a robot costs
/// `cargo check`; inlined, each method's machine code is what it was with the body written
/// out. Used for the body of `formulas::share` (`emit::SHARED_BODY`) and for methods that
/// differ only in where their sines and cosines come from (`jacobian` and
/// `jacobian_sin_cos`, `jacobian_dot_qd` and its `_sin_cos` twin).
pub(super) struct Shared {
    /// The helper's definition, emitted after the method that owns it.
    pub(super) helper: TokenStream,
    ident: proc_macro2::Ident,
    inputs: Vec<proc_macro2::Ident>,
    /// `o0`, `o1`, ..: the outputs after the call.
    pub(super) outputs: Vec<TokenStream>,
    /// What the body costs, its sines and cosines included.
    pub(super) ops: Ops,
    /// The base angles the body reads the sine and cosine of, in the order it takes them.
    pub(super) bases: Vec<u16>,
}

impl Shared {
    /// `let [o0, ..]: [T; K] = self.__name(q, .., [(s1, c1), ..]);`, after a prologue that
    /// computed the sines and cosines of [`Shared::bases`].
    pub(super) fn call(&self, robot: &crate::lower::model::Robot) -> TokenStream {
        let (ident, inputs, outputs) = (&self.ident, &self.inputs, &self.outputs);
        let (k, trig) = (Literal::usize_unsuffixed(outputs.len()), super::emit::trig_pairs(robot, &self.bases));
        quote!(let [#(#outputs),*]: [T; #k] = self.#ident(q, #(#inputs,)* [#(#trig),*]);)
    }
}

impl Model<'_> {
    /// Method `name`'s signature from the method table (`table.rs`).
    pub(super) fn signature(&self, name: &str) -> TokenStream {
        super::table::Shape::of(self.robot).signature(name).unwrap_or_default()
    }

    pub(super) fn n_lit(&self) -> Literal {
        Literal::usize_unsuffixed(self.robot.dof())
    }

    /// `inputs`: the names of the method's vector arguments, in `Node::Input` order.
    pub(super) fn emit(&self, f: &Formula, inputs: &[&str], given_trig: bool) -> Emitted {
        let inputs: Vec<_> = inputs.iter().map(|i| format_ident!("{}", i)).collect();
        let b = body(self.robot, &f.dag, &f.roots(), &inputs, given_trig, f.host.as_ref());
        let (guards, outputs) = b.outputs.split_at(2 * f.guards.len());
        let checks = guards.chunks(2).map(|pair| {
            let (v, s) = (&pair[0], &pair[1]);
            quote! {
                if ::jacobian::__private::is_negligible(#v, #s, ::jacobian::__private::default_tolerance::<T>()) {
                    return None;
                }
            }
        });
        let statements = b.statements;
        Emitted { statements: quote!(#statements #(#checks)*), outputs: outputs.to_vec(), ops: b.ops, bases: b.bases }
    }

    /// The helper holding the body that methods share (`formulas::share`): its outputs and
    /// the values other methods read from it.
    pub(super) fn shared_body(&self, sharing: &crate::formulas::share::Sharing) -> TokenStream {
        self.shared(super::emit::SHARED_BODY, &sharing.body, &[]).helper
    }

    /// `f`'s arithmetic as a [`Shared`] helper named `name`, taking `q`, the vector inputs
    /// `inputs` (each `&[T; N]`, in `Node::Input` order) and the sines and cosines. `f` has
    /// no guards: the methods that share a body return what it computes.
    pub(super) fn shared(&self, name: &str, f: &Formula, inputs: &[&str]) -> Shared {
        let e = self.emit(f, inputs, true);
        let (n, k) = (self.n_lit(), Literal::usize_unsuffixed(e.outputs.len()));
        let ident = format_ident!("{}", name);
        let trig = super::emit::trig_pairs(self.robot, &e.bases);
        let b = Literal::usize_unsuffixed(trig.len());
        let inputs: Vec<_> = inputs.iter().map(|i| format_ident!("{}", i)).collect();
        let (stmts, values) = (&e.statements, &e.outputs);
        let helper = quote! {
            #[inline(always)]
            fn #ident(&self, q: &[T; #n], #(#inputs: &[T; #n],)* trig: [(T, T); #b]) -> [T; #k] {
                let [#(#trig),*] = trig;
                #stmts
                [#(#values),*]
            }
        };
        let outputs: Vec<TokenStream> = (0..e.outputs.len()).map(|i| format_ident!("o{}", i).into_token_stream()).collect();
        let mut ops = e.ops;
        ops.sin_cos = e.bases.len();
        Shared { helper, ident, inputs, outputs, ops, bases: e.bases }
    }

    fn forward(&self, f: &Formula) -> Method {
        let e = self.emit(f, &[], false);
        let (stmts, sig, pose) = (&e.statements, self.signature("forward"), pose_tokens(&e.outputs));
        let tokens = quote! {
            #sig {
                #stmts
                #pose
            }
        };
        Method { name: "forward".into(), doc: describe::forward_doc(self, e.ops), tokens, ops: Some(e.ops) }
    }

    /// `jacobian`, `jacobian_tool` or `task_jacobian` (`rows` rows); `m` the closed forms
    /// for the docs.
    fn jacobian_method(&self, name: &str, f: &Formula, m: Option<&Matrix>, frame: &str, rows: usize) -> Method {
        let e = self.emit(f, &[], false);
        let (stmts, sig) = (&e.statements, self.signature(name));
        let value = matrix_tokens(&e.outputs, rows, self.robot.dof());
        // Euler-rate rows: `None` at the representation's singularity (the table makes every
        // Euler task's methods return `Option`, even where the guard folds away).
        let value = match self.euler_task() && name == "task_jacobian" {
            true => quote!(::core::option::Option::Some(#value)),
            false => value,
        };
        let tokens = quote! {
            #sig {
                #stmts
                #value
            }
        };
        Method { name: name.into(), doc: describe::jacobian_doc(self, m, frame, e.ops), tokens, ops: Some(e.ops) }
    }

    /// `task_jacobian` as a call of `jacobian` or `jacobian_tool` when the task is all six
    /// rows, in order, of one of them: the same values, and a firmware that calls both
    /// carries the code once (the PUMA's is 504 bytes on the Cortex-M4F).
    fn full_jacobian_of(&self, decl: &crate::check::model::Task, f: &Formula, methods: &[Method]) -> Option<Method> {
        if decl.rows != [0, 1, 2, 3, 4, 5] || !f.guards.is_empty() {
            return None;
        }
        let full = match decl.frame {
            crate::check::model::TaskFrame::Base => "jacobian",
            crate::check::model::TaskFrame::Tool => "jacobian_tool",
        };
        let same = methods.iter().find(|m| m.name == full)?;
        let (sig, ident) = (self.signature("task_jacobian"), format_ident!("{}", full));
        let tokens = quote! {
            #sig {
                self.#ident(q)
            }
        };
        let doc = format!("{}\n\nThe same as `{full}`, which it calls.", describe::jacobian_doc(self, None, "task", same.ops.unwrap_or_default()));
        Some(Method { name: "task_jacobian".into(), doc, tokens, ops: same.ops })
    }

    fn torques_method(&self, name: &str, f: Option<&Formula>, m: Option<&Matrix>, frame: &str) -> Method {
        let sig = self.signature(name);
        let Some(f) = f else {
            // J^T w on the Jacobian method's result: fewer operations than the closed form.
            let jacobian = format_ident!("{}", if frame == "tool" { "jacobian_tool" } else { "jacobian" });
            let tokens = quote!(#sig { self.#jacobian(q).transpose() * wrench });
            let doc = describe::torques_doc(self, m, frame, None);
            return Method { name: name.into(), doc, tokens, ops: None };
        };
        let e = self.emit(f, &["wrench"], false);
        let (stmts, value) = (&e.statements, vector_tokens(&e.outputs));
        let tokens = quote! {
            #sig {
                #stmts
                #value
            }
        };
        Method { name: name.into(), doc: describe::torques_doc(self, m, frame, Some(e.ops)), tokens, ops: Some(e.ops) }
    }

    /// `forward_jacobian_det` (a square task: det from the closed form, or by LU) or
    /// `forward_and_jacobian`.
    fn combined_method(&self, f: &Formula) -> Method {
        let e = self.emit(f, &[], false);
        let (stmts, o) = (&e.statements, &e.outputs);
        let pose = pose_tokens(o);
        let jac = matrix_tokens(&o[12..12 + 6 * self.robot.dof()], 6, self.robot.dof());
        // A square task whose det has no closed form bundles the LU det, so that the method
        // set does not depend on how large the closed forms came out.
        let name = super::table::Shape::of(self.robot).combined();
        let numeric_det = name == "forward_jacobian_det" && self.closed_det().is_none();
        let det = match (self.closed_det(), numeric_det) {
            (Some(_), _) => Some(o[12 + 6 * self.robot.dof()].clone()),
            (None, true) => Some(quote!(::jacobian::__private::det_and_scale(&self.task_jacobian(q)).0)),
            (None, false) => None,
        };
        let sig = self.signature(name);
        let tokens = match &det {
            Some(det) => quote!(#sig { #stmts (#pose, #jac, #det) }),
            None => quote!(#sig { #stmts (#pose, #jac) }),
        };
        let ops = (!numeric_det).then_some(e.ops);
        Method { name: name.into(), doc: describe::combined_doc(det.is_some(), e.ops), tokens, ops }
    }

    /// `jacobian` and `jacobian_sin_cos`, through one [`Shared`] body when their arithmetic
    /// is the same (it differs where the cheaper of the closed forms and the staged chain is
    /// another once the sines and cosines are given).
    fn base_jacobians(&self, f: &Formulas) -> [Method; 2] {
        let m = self.derived.as_ref().map(|d| &d.jacobian);
        if !f.jacobian.same_as(&f.jacobian_sin_cos) {
            return [self.jacobian_method("jacobian", &f.jacobian, m, "base", 6), self.jacobian_sin_cos_method(&f.jacobian_sin_cos)];
        }
        let shared = self.shared("__jacobian_body", &f.jacobian, &[]);
        let Shared { helper, outputs, ops, bases, .. } = &shared;
        let (value, call) = (matrix_tokens(outputs, 6, self.robot.dof()), shared.call(self.robot));
        let (sig, prologue) = (self.signature("jacobian"), super::emit::sin_cos_prologue(self.robot, bases));
        let tokens = quote!(#sig { #prologue #call #value } #helper);
        let jacobian = Method { name: "jacobian".into(), doc: describe::jacobian_doc(self, m, "base", *ops), tokens, ops: Some(*ops) };
        let (sig, prologue) = (self.signature("jacobian_sin_cos"), super::emit::given_sin_cos_statements(self.robot, bases));
        let tokens = quote!(#sig { #prologue #call #value });
        let given = Ops { sin_cos: 0, ..*ops };
        let jacobian_sin_cos = Method { name: "jacobian_sin_cos".into(), doc: describe::jacobian_sin_cos_doc(given), tokens, ops: Some(given) };
        [jacobian, jacobian_sin_cos]
    }

    /// The base Jacobian from sines and cosines the caller already has: `sin_cos[i]` is
    /// (sin q_i, cos q_i) for each revolute joint (ignored for prismatic ones).
    fn jacobian_sin_cos_method(&self, f: &Formula) -> Method {
        let e = self.emit(f, &[], true);
        let prologue = super::emit::given_sin_cos_statements(self.robot, &e.bases);
        let (stmts, sig) = (&e.statements, self.signature("jacobian_sin_cos"));
        let value = matrix_tokens(&e.outputs, 6, self.robot.dof());
        let tokens = quote! {
            #sig {
                #prologue
                #stmts
                #value
            }
        };
        Method { name: "jacobian_sin_cos".into(), doc: describe::jacobian_sin_cos_doc(e.ops), tokens, ops: Some(e.ops) }
    }

    pub(super) fn manipulability_method(&self, f: &Formula, minors: &[crate::symbolic::matrix::Factored]) -> Method {
        let e = self.emit(f, &[], false);
        let (stmts, out, sig) = (&e.statements, &e.outputs[0], self.signature("manipulability"));
        let tokens = quote! {
            #sig {
                #stmts
                #out
            }
        };
        Method { name: "manipulability".into(), doc: describe::manipulability_doc(self, minors, e.ops), tokens, ops: Some(e.ops) }
    }

    /// `manipulability` of a redundant task whose minors have no closed form (more than
    /// three rows, or beyond the budget): from the task Jacobian's singular values at run
    /// time.
    pub(super) fn run_time_manipulability(&self) -> Method {
        let sig = self.signature("manipulability");
        let tokens = quote!(#sig { ::jacobian::redundancy::manipulability(&self.task_jacobian(q)) });
        let doc = "Yoshikawa's manipulability sqrt(det(J J^T)) of the task Jacobian: zero exactly where the task loses rank. This task's minors have no closed form (more than three rows, or too large to derive), so it is computed from the task Jacobian at run time (`jacobian::redundancy::manipulability`).".to_string();
        Method { name: "manipulability".into(), doc, tokens, ops: None }
    }

    /// Whether the task has Euler-angle rows (then its methods return `Option`).
    pub(super) fn euler_task(&self) -> bool {
        self.robot.task.as_ref().is_some_and(|t| t.rows.iter().any(|&r| r >= 6))
    }

    /// `within_limits`: every variable within its limits, bounds included, and finite (false
    /// for a NaN or an infinity on every joint, with limits or without).
    fn within_limits_method(&self) -> Method {
        within_limits_method(self.robot, self.signature("within_limits"))
    }

    /// [det, inverse, joint_rates, singularity, singular_factors] of a square task with a
    /// closed-form det.
    pub(super) fn square_methods(&self, sq: &SquareTask, f: &SquareFormulas) -> [Method; 5] {
        let det = self.emit(&f.det, &[], false);
        let (stmts, out, sig) = (&det.statements, &det.outputs[0], self.signature("det"));
        let det_tokens = match self.euler_task() {
            false => quote!(#sig { #stmts #out }),
            true => quote!(#sig { #stmts ::core::option::Option::Some(#out) }),
        };
        let det = Method { name: "det".into(), doc: describe::det_doc(self, sq, det.ops), tokens: det_tokens, ops: Some(det.ops) };
        let [inverse, joint_rates] = self.solve_methods(sq, &f.solve);
        let [singularity, factors] = self.singularity_methods(sq, &f.singular);
        [det, inverse, joint_rates, singularity, factors]
    }

    fn solve_methods(&self, sq: &SquareTask, solve: &Solve) -> [Method; 2] {
        let (inverse_sig, rates_sig) = (self.signature("inverse"), self.signature("joint_rates"));
        let (inverse, joint_rates, how) = match solve {
            Solve::Adjugate { inverse, joint_rates } => (inverse, joint_rates, "adjugate"),
            Solve::Triangular { inverse, joint_rates } => (inverse, joint_rates, "triangular"),
            Solve::Lu { guarded_jacobian } => {
                // The guard and the matrix from one set of sines and cosines, then LU.
                let dof = self.robot.dof();
                let e = self.emit(guarded_jacobian, &[], false);
                let (stmts, j) = (&e.statements, matrix_tokens(&e.outputs, dof, dof));
                let (inverse_ops, rates_ops) = (e.ops + crate::formulas::lu_ops(dof, dof), e.ops + crate::formulas::lu_ops(dof, 1));
                return [
                    Method {
                        name: "inverse".into(),
                        ops: Some(inverse_ops),
                        doc: describe::inverse_doc(self, sq, Some(inverse_ops), "LU"),
                        tokens: quote!(#inverse_sig { #stmts ::jacobian::__private::lu_inverse(#j) }),
                    },
                    Method {
                        name: "joint_rates".into(),
                        ops: Some(rates_ops),
                        doc: describe::joint_rates_doc(sq, Some(rates_ops), "LU"),
                        tokens: quote!(#rates_sig { #stmts ::jacobian::__private::lu_solve(#j, v) }),
                    },
                ];
            }
        };
        let dof = self.robot.dof();
        let ei = self.emit(inverse, &[], false);
        let (stmts, value) = (&ei.statements, matrix_tokens(&ei.outputs, dof, dof));
        let inverse_tokens = quote!(#inverse_sig { #stmts ::jacobian::__private::finite(#value) });
        let er = self.emit(joint_rates, &["v"], false);
        let (stmts, value) = (&er.statements, vector_tokens(&er.outputs));
        let rates_tokens = quote!(#rates_sig { #stmts ::jacobian::__private::finite(#value) });
        let (inverse_doc, rates_doc) = match (how, &sq.triangular) {
            ("triangular", Some(sp)) => (describe::triangular_inverse_doc(self, sp, ei.ops), describe::triangular_inverse_doc(self, sp, er.ops)),
            _ => (describe::inverse_doc(self, sq, Some(ei.ops), how), describe::joint_rates_doc(sq, Some(er.ops), how)),
        };
        [
            Method { name: "inverse".into(), doc: inverse_doc, tokens: inverse_tokens, ops: Some(ei.ops) },
            Method { name: "joint_rates".into(), doc: rates_doc, tokens: rates_tokens, ops: Some(er.ops) },
        ]
    }

    /// `singularity` and `singular_factors`, which read the same (value, scale) pairs from one
    /// [`Shared`] body.
    fn singularity_methods(&self, sq: &SquareTask, f: &Formula) -> [Method; 2] {
        let shared = self.shared("__singular_pairs", f, &[]);
        let prologue = super::emit::sin_cos_prologue(self.robot, &shared.bases);
        let call = shared.call(self.robot);
        let (stmts, helper) = (quote!(#prologue #call), &shared.helper);
        let e = Emitted { statements: stmts.clone(), outputs: shared.outputs.clone(), ops: shared.ops, bases: shared.bases.clone() };
        let pairs: Vec<(&TokenStream, &TokenStream)> = e.outputs.chunks(2).map(|p| (&p[0], &p[1])).collect();
        let checks = sq.singular.iter().zip(&pairs).enumerate().map(|(i, (factor, (v, s)))| {
            let idx = Literal::usize_unsuffixed(i);
            let (text, cond) = (&factor.text, &factor.condition);
            quote! {
                if ::jacobian::__private::is_negligible(#v, #s, tol) {
                    return ::core::option::Option::Some(::jacobian::__private::Singularity { index: #idx, factor: #text, condition: #cond, relative_value: #v / #s });
                }
            }
        });
        let values = pairs.iter().map(|(v, s)| quote!(#v / #s));
        let (sig, factors_sig) = (self.signature("singularity"), super::table::Shape::of(self.robot).singular_factors(sq.singular.len()));
        let tokens = quote! {
            #sig {
                #stmts
                #(#checks)*
                ::core::option::Option::None
            }
            #helper
        };
        let factors = quote! {
            #factors_sig {
                #stmts
                [#(#values),*]
            }
        };
        [
            Method { name: "singularity".into(), doc: describe::singularity_doc(sq), tokens, ops: Some(e.ops) },
            Method { name: "singular_factors".into(), doc: describe::singular_factors_doc(sq), tokens: factors, ops: Some(e.ops) },
        ]
    }

    /// Every method, in the order the docs list them.
    pub(super) fn methods(&self, f: &Formulas) -> Vec<Method> {
        let derived = self.derived.as_ref();
        let [jacobian, jacobian_sin_cos] = self.base_jacobians(f);
        let mut out = vec![
            self.forward(&f.forward),
            jacobian,
            self.jacobian_method("jacobian_tool", &f.jacobian_tool, derived.map(|d| &d.jacobian_tool), "tool", 6),
            self.combined_method(&f.combined),
            jacobian_sin_cos,
            self.torques_method("joint_torques", f.joint_torques.as_ref(), derived.map(|d| &d.jacobian), "base"),
            self.torques_method("joint_torques_tool", f.joint_torques_tool.as_ref(), derived.map(|d| &d.jacobian_tool), "tool"),
        ];
        out.extend(self.second_order_methods(f));
        let (Some(decl), Some(task_jacobian)) = (&self.robot.task, &f.task_jacobian) else { return out };
        let square = decl.rows.len() == self.robot.dof();
        let analysis = self.task.as_ref();
        let task_method = match self.full_jacobian_of(decl, task_jacobian, &out) {
            Some(full) => full,
            None => self.jacobian_method("task_jacobian", task_jacobian, analysis.map(|t| &t.jacobian), "task", decl.rows.len()),
        };
        let task_ops = task_method.ops;
        out.push(task_method);
        match (&f.manipulability, analysis.and_then(|t| t.minors.as_ref())) {
            (Some(formula), Some(minors)) => out.push(self.manipulability_method(formula, minors)),
            _ if super::table::Shape::of(self.robot).redundant_geometric() => out.push(self.run_time_manipulability()),
            _ => {}
        }
        let methods = match (analysis.and_then(|t| t.square.as_ref()), &f.square) {
            (Some(sq), Some(formulas)) => self.square_methods(sq, formulas),
            // A square task without a closed-form determinant (within the budget, or without
            // closed forms at all): LU at run time.
            _ if square => numeric::methods(self, task_ops),
            _ => return out,
        };
        let wanted = self.robot.outputs;
        let [det, inverse, joint_rates, singularity, factors] = methods;
        out.extend([(wanted.det, det), (wanted.inverse, inverse), (wanted.joint_rates, joint_rates)].into_iter().filter(|w| w.0).map(|w| w.1));
        if wanted.singularity {
            out.extend([singularity, factors]);
        }
        out
    }

    /// Every method, the method table's and `singular_factors`.
    pub(super) fn all_methods(&self, f: &Formulas) -> Vec<Method> {
        let mut out = self.methods(f);
        out.push(self.within_limits_method());
        out.push(self.inverse_kinematics_method());
        out
    }

    /// `inverse_kinematics`: the runtime's solver (`jacobian::ik::solve`) on this robot's
    /// `IkRobot` impl, which gives it the pose and Jacobian in one call.
    fn inverse_kinematics_method(&self) -> Method {
        let sig = self.signature("inverse_kinematics");
        let tokens = quote!(#sig { ::jacobian::__private::solve_ik(self, target, seed, options) });
        let rows = self.ik_rows().iter().map(|&r| crate::symbol::TASK_ROWS[r]).collect::<Vec<_>>().join(", ");
        let frame = if self.ik_frame_is_tool() { "{T}" } else { "{B}" };
        let doc = format!(
            "Joint positions within `JOINT_LIMITS` that put the tool frame {{T}} at `target` (a pose in {{B}}), from `seed`: damped Gauss-Newton (Levenberg-Marquardt) on this robot's `forward_and_jacobian`, with restarts from pseudo-random configurations within the limits (`jacobian::ik` says how it solves). The rows solved are [{rows}] in {frame} (the task's, or the whole pose without one), to `options`' tolerances [m, rad]. `Err(IkError::InvalidInput)` for a non-finite target or seed or a rotation that is not orthonormal; `Err(IkError::NotConverged(best))` with the best configuration found when the pose is not reached. No allocation, no panic; never a NaN in `q`."
        );
        Method { name: "inverse_kinematics".into(), doc, tokens, ops: None }
    }

    /// The task rows the solver matches: the task's geometric rows, its Euler rates as the
    /// three angular rows when all three are there (a partial set of Euler rates constrains
    /// no fixed set of angular rows, and is left to the geometric rows), all six without a
    /// task.
    pub(super) fn ik_rows(&self) -> Vec<usize> {
        let Some(task) = &self.robot.task else { return (0..6).collect() };
        let mut rows: Vec<usize> = task.rows.iter().copied().filter(|&r| r < 6).collect();
        if task.rows.iter().filter(|&&r| r >= 6).count() == 3 {
            rows.extend(3..6);
        }
        rows.sort_unstable();
        rows.dedup();
        rows
    }

    /// Whether the solver's rows are taken in the tool frame.
    pub(super) fn ik_frame_is_tool(&self) -> bool {
        self.robot.task.as_ref().is_some_and(|t| t.frame == crate::check::model::TaskFrame::Tool)
    }
}

/// `within_limits` (signature `sig`): every variable within its limits, bounds included, and
/// finite (false for a NaN or an infinity on every joint, with limits or without).
pub(super) fn within_limits_method(robot: &crate::lower::model::Robot, sig: TokenStream) -> Method {
    let limits = robot.joint_limits();
    let checks = (0..robot.dof()).map(|i| {
        let at = Literal::usize_unsuffixed(i);
        match limits.and_then(|l| l.get(i).copied().flatten()) {
            Some((lo, hi)) => quote!(::jacobian::__private::lit::<T>(#lo) <= q[#at] && q[#at] <= ::jacobian::__private::lit::<T>(#hi)),
            None => quote!(q[#at].is_finite()),
        }
    });
    let tokens = quote!(#sig { #(#checks)&&* });
    let doc = "Whether every joint of `q` is within its limits (`JOINT_LIMITS`, bounds included) and finite: false for a NaN or an infinity, also on a joint without limits (a continuous joint).".to_string();
    Method { name: "within_limits".into(), doc, tokens, ops: None }
}

/// The pose from outputs [px, py, pz, r00 .. r22].
pub(super) fn pose_tokens(o: &[TokenStream]) -> TokenStream {
    let (px, py, pz) = (&o[0], &o[1], &o[2]);
    let r = &o[3..12];
    quote! {
        ::jacobian::__private::IsometryMatrix3::from_parts(
            ::jacobian::__private::Translation3::new(#px, #py, #pz),
            ::jacobian::__private::Rotation3::from_matrix_unchecked(::jacobian::__private::Matrix3::new(#(#r),*)),
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(n: usize) -> Vec<TokenStream> {
        (0..n).map(|i| format_ident!("x{i}").into_token_stream()).collect()
    }

    /// Zeroed matrices write exactly their entries that are not zero, at (column, row).
    #[test]
    fn zeroed_matrices_write_only_the_entries_that_are_not_zero() {
        // Two 2 x 3 matrices, row-major: the first has x1 at (0, 1) and x5 at (1, 2).
        let zero: Vec<bool> = (0..12).map(|i| ![1, 5, 6, 7, 8, 9, 10, 11].contains(&i)).collect();
        let code = zeroed_matrices_tokens(&names(12), &zero, 2, 3, Some(2)).to_string();
        let (zeroed, bare_metal) = code.split_once("# [cfg (target_os = \"none\")]").expect("a bare-metal form");
        assert!(zeroed.contains("# [cfg (not (target_os = \"none\"))]"), "{code}");
        // On bare metal, the whole array, as two matrices of their own would be.
        let whole = [matrix_tokens(&names(12)[..6], 2, 3), matrix_tokens(&names(12)[6..], 2, 3)];
        assert!(bare_metal.contains(&quote!([#(#whole),*]).to_string()), "{code}");
        let code = zeroed;
        assert!(code.contains("SMatrix :: < T , 2usize , 3usize > :: zeros ()") && code.contains("; 2usize]"), "{code}");
        assert!(code.contains("m [0usize] . data . 0 [1usize] [0usize] = x1 ;"), "{code}");
        assert!(code.contains("m [0usize] . data . 0 [2usize] [1usize] = x5 ;"), "{code}");
        assert!(code.contains("m [1usize] . data . 0 [0usize] [0usize] = x6 ;"), "{code}");
        assert_eq!(code.matches(" = x").count(), 8, "{code}");
        assert!(!code.contains("x0") && !code.contains("x2 "), "{code}");
    }

    /// A matrix, or an array of them, with few zeros is written whole, as `matrix_tokens`
    /// writes it.
    #[test]
    fn a_dense_matrix_is_written_whole() {
        let mut zero = vec![false; 6];
        zero[4] = true;
        let outputs = names(6);
        let code = zeroed_matrices_tokens(&outputs, &zero, 2, 3, None).to_string();
        assert_eq!(code, matrix_tokens(&outputs, 2, 3).to_string());
        zero[0] = true;
        let code = zeroed_matrices_tokens(&outputs, &zero, 2, 3, None).to_string();
        assert!(code.contains("zeros ()") && code.contains(&matrix_tokens(&outputs, 2, 3).to_string()), "{code}");
        // Two matrices with two zeros between them: fewer than a quarter of 12.
        let (outputs, mut zero) = (names(12), vec![false; 12]);
        zero[0] = true;
        zero[7] = true;
        let whole = [matrix_tokens(&outputs[..6], 2, 3), matrix_tokens(&outputs[6..], 2, 3)];
        assert_eq!(zeroed_matrices_tokens(&outputs, &zero, 2, 3, Some(2)).to_string(), quote!([#(#whole),*]).to_string());
    }
}
