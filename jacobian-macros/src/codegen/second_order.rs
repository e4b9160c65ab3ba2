//! The second-order methods' tokens and docs: `jacobian_dot`, `jacobian_dot_qd` (and its
//! `_sin_cos` variant), `hessian`, `link_poses`, `link_jacobians` and, for redundant tasks,
//! `manipulability_gradient`. Their arithmetic comes from `formulas::second_order`.

use super::describe::{angles_text, code_block, ops_text};
use super::methods::{matrix_tokens, pose_tokens, vector_tokens, Shared};
use crate::formulas::dag::Ops;
use super::{Method, Model};
use crate::formulas::{Formula, Formulas};
use crate::check::model::TaskFrame;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

const BASE: &str = "in the base frame {B}, rows [vx, vy, vz, wx, wy, wz] as `jacobian`'s";

impl Model<'_> {
    /// Every second-order method for this robot.
    /// The second-order methods `generate:` asks for (all of them without the entry).
    pub(super) fn second_order_methods(&self, f: &Formulas) -> Vec<Method> {
        let wanted = self.robot.outputs.second_order;
        let mut out = Vec::new();
        out.extend(f.jacobian_dot.as_ref().map(|f| self.jacobian_dot_method(f)));
        match &f.jacobian_dot_qd {
            Some((plain, given)) if plain.same_as(given) => out.extend(self.shared_jacobian_dot_qd(plain)),
            Some((plain, given)) => {
                out.push(self.jacobian_dot_qd_method(plain, false));
                out.push(self.jacobian_dot_qd_method(given, true));
            }
            None => {}
        }
        // (Also when only the manipulability gradient asked for it.)
        if super::table::Shape::of(self.robot).methods().contains(&"hessian") {
            out.push(match &f.hessian {
                Some(f) => self.hessian_method(f),
                None => self.run_time_hessian_method(),
            });
        }
        out.extend(f.link_poses.as_ref().map(|f| self.link_poses_method(f)));
        out.extend(f.link_jacobians.as_ref().map(|f| self.link_jacobians_method(f)));
        if wanted.manipulability_gradient {
            out.extend(self.manipulability_gradient_method(f.manipulability_gradient.as_ref()));
        }
        out
    }

    fn links_lit(&self) -> Literal {
        Literal::usize_unsuffixed(self.robot.joints.len())
    }

    fn jacobian_dot_method(&self, f: &Formula) -> Method {
        let e = self.emit(f, &["qd"], false);
        let (stmts, n) = (&e.statements, self.n_lit());
        let value = matrix_tokens(&e.outputs, 6, self.robot.dof());
        let tokens = quote! {
            pub fn jacobian_dot(&self, q: &[T; #n], qd: &[T; #n]) -> ::jacobian::__private::SMatrix<T, 6, #n> {
                #stmts
                #value
            }
        };
        let doc = format!(
            "dJ/dt of the geometric Jacobian {BASE}, along a motion through `q` with joint rates `qd` [rad/s, or the length unit per second for prismatic joints]: the term of the tool's acceleration that does not come from the joint accelerations, [a; alpha] = J qdd + J_dot qd.\n\nComputed from the Jacobian's own columns J_k = [v_k; w_k], without differentiating: with W_k = sum over a <= k of qd_a w_a and V_k = sum over a > k of qd_a v_a,\n\n{}\n\n{}{}\n\n{}",
            code_block(&["J_dot column k = [W_k x v_k + w_k x V_k; W_(k-1) x w_k]".to_string()]),
            self.jacobian_dot_text(),
            angles_text(self),
            ops_text(e.ops)
        );
        Method { name: "jacobian_dot".into(), doc, tokens, ops: Some(e.ops) }
    }

    /// The symbolic J_dot of small arms, for the doc.
    fn jacobian_dot_text(&self) -> String {
        let Some(rows) = crate::codegen::describe::jacobian_dot_rows(self) else { return String::new() };
        let lines: Vec<String> = ["vx", "vy", "vz", "wx", "wy", "wz"].iter().zip(&rows).filter(|(_, r)| r.iter().any(|e| e != "0")).map(|(n, r)| format!("{n}: [{}]", r.join(", "))).collect();
        format!("For this arm, in closed form:\n\n{}\n\n", code_block(&lines))
    }

    /// `jacobian_dot_qd` and `jacobian_dot_qd_sin_cos` through one shared body.
    fn shared_jacobian_dot_qd(&self, f: &Formula) -> [Method; 2] {
        let shared = self.shared("__jacobian_dot_qd_body", f, &["qd"]);
        let Shared { helper, outputs, ops, bases, .. } = &shared;
        let call = shared.call(self.robot);
        let (n, value) = (self.n_lit(), vector_tokens(outputs));
        let prologue = super::emit::sin_cos_prologue(self.robot, bases);
        let tokens = quote! {
            pub fn jacobian_dot_qd(&self, q: &[T; #n], qd: &[T; #n]) -> ::jacobian::__private::SVector<T, 6> {
                #prologue
                #call
                #value
            }
            #helper
        };
        let plain = Method { name: "jacobian_dot_qd".into(), doc: jacobian_dot_qd_doc(false, *ops), tokens, ops: Some(*ops) };
        let prologue = super::emit::given_sin_cos_statements(self.robot, bases);
        let tokens = quote! {
            pub fn jacobian_dot_qd_sin_cos(&self, q: &[T; #n], sin_cos: &[(T, T); #n], qd: &[T; #n]) -> ::jacobian::__private::SVector<T, 6> {
                #prologue
                #call
                #value
            }
        };
        let given = Ops { sin_cos: 0, ..*ops };
        [plain, Method { name: "jacobian_dot_qd_sin_cos".into(), doc: jacobian_dot_qd_doc(true, given), tokens, ops: Some(given) }]
    }

    fn jacobian_dot_qd_method(&self, f: &Formula, given_trig: bool) -> Method {
        let e = self.emit(f, &["qd"], given_trig);
        let (stmts, n) = (&e.statements, self.n_lit());
        let value = vector_tokens(&e.outputs);
        let (name, tokens) = if given_trig {
            let prologue = super::emit::given_sin_cos_statements(self.robot, &e.bases);
            let tokens = quote! {
                pub fn jacobian_dot_qd_sin_cos(&self, q: &[T; #n], sin_cos: &[(T, T); #n], qd: &[T; #n]) -> ::jacobian::__private::SVector<T, 6> {
                    #prologue
                    #stmts
                    #value
                }
            };
            ("jacobian_dot_qd_sin_cos", tokens)
        } else {
            let tokens = quote! {
                pub fn jacobian_dot_qd(&self, q: &[T; #n], qd: &[T; #n]) -> ::jacobian::__private::SVector<T, 6> {
                    #stmts
                    #value
                }
            };
            ("jacobian_dot_qd", tokens)
        };
        Method { name: name.into(), doc: jacobian_dot_qd_doc(given_trig, e.ops), tokens, ops: Some(e.ops) }
    }

    fn hessian_method(&self, f: &Formula) -> Method {
        let e = self.emit(f, &[], false);
        let (stmts, n, dof) = (&e.statements, self.n_lit(), self.robot.dof());
        let slabs = e.outputs.chunks(6 * dof).map(|c| matrix_tokens(c, 6, dof));
        let tokens = quote! {
            pub fn hessian(&self, q: &[T; #n]) -> [::jacobian::__private::SMatrix<T, 6, #n>; #n] {
                #stmts
                [#(#slabs),*]
            }
        };
        let doc = format!(
            "The kinematic Hessian: entry a is dJ/dq_a, the derivative of the geometric Jacobian {BASE} by joint a (Robotics Toolbox's `hessian0` layout, the joint differentiated by first). From the Jacobian's columns J_k = [v_k; w_k]:\n\n{}\n\nso `jacobian_dot` = sum over a of hessian[a] * qd[a].\n\n{}",
            code_block(&["a <= k: dJ_k/dq_a = [w_a x v_k; w_a x w_k]   (zero angular part for a = k)".to_string(), "a >  k: dJ_k/dq_a = [w_k x v_a; 0]           (the linear rows are symmetric in a, k)".to_string()]),
            ops_text(e.ops)
        );
        Method { name: "hessian".into(), doc, tokens, ops: Some(e.ops) }
    }

    /// `hessian` of a chain whose closed form would exceed `formulas::MAX_FUNCTION_OPS`:
    /// the same formulas on the Jacobian's columns, at run time.
    fn run_time_hessian_method(&self) -> Method {
        let sig = self.signature("hessian");
        let tokens = quote!(#sig { ::jacobian::__private::hessian_from_jacobian(&self.jacobian(q)) });
        let doc = format!(
            "The kinematic Hessian: entry a is dJ/dq_a, the derivative of the geometric Jacobian {BASE} by joint a (Robotics Toolbox's `hessian0` layout). From the Jacobian's columns J_k = [v_k; w_k], at run time (this chain's closed form would be too large a function):\n\n{}\n\nso `jacobian_dot` = sum over a of hessian[a] * qd[a].",
            code_block(&["a <= k: dJ_k/dq_a = [w_a x v_k; w_a x w_k]   (zero angular part for a = k)".to_string(), "a >  k: dJ_k/dq_a = [w_k x v_a; 0]           (the linear rows are symmetric in a, k)".to_string()])
        );
        Method { name: "hessian".into(), doc, tokens, ops: None }
    }

    fn link_poses_method(&self, f: &Formula) -> Method {
        let e = self.emit(f, &[], false);
        let (stmts, n, links) = (&e.statements, self.n_lit(), self.links_lit());
        let poses = e.outputs.chunks(12).map(pose_tokens);
        let tokens = quote! {
            pub fn link_poses(&self, q: &[T; #n]) -> [::jacobian::__private::IsometryMatrix3<T>; #links] {
                #stmts
                [#(#poses),*]
            }
        };
        let doc = format!(
            "The pose of every link frame {{1}}..{{{}}} in the base frame {{B}} (element i-1 is frame {{i}}; the tool frame is `forward`'s), composed link by link from one set of sines and cosines.\n\n{}",
            self.robot.joints.len(),
            ops_text(e.ops)
        );
        Method { name: "link_poses".into(), doc, tokens, ops: Some(e.ops) }
    }

    fn link_jacobians_method(&self, f: &Formula) -> Method {
        let e = self.emit(f, &[], false);
        let (stmts, n, links, dof) = (&e.statements, self.n_lit(), self.links_lit(), self.robot.dof());
        let slabs = e.outputs.chunks(6 * dof).map(|c| matrix_tokens(c, 6, dof));
        let tokens = quote! {
            pub fn link_jacobians(&self, q: &[T; #n]) -> [::jacobian::__private::SMatrix<T, 6, #n>; #links] {
                #stmts
                [#(#slabs),*]
            }
        };
        let doc = format!(
            "The geometric Jacobian of every link frame's origin {BASE}: element i-1 is frame {{i}}'s, [v; w] of its origin and orientation per unit joint rate, column k = [z_k x (o_i - o_k); z_k] (revolute) or [z_k; 0] (prismatic) for the joints before frame {{i}} and zero after, as whole-body control and collision avoidance need them. One set of sines and cosines for all of them.\n\n{}",
            ops_text(e.ops)
        );
        Method { name: "link_jacobians".into(), doc, tokens, ops: Some(e.ops) }
    }

    /// For a redundant geometric task (fewer rows than joints): in closed form from the
    /// minors when they have one, else from `hessian` at run time.
    fn manipulability_gradient_method(&self, closed: Option<&Formula>) -> Option<Method> {
        let task = self.robot.task.as_ref()?;
        let redundant = task.rows.len() < self.robot.dof() && task.rows.iter().all(|&r| r < 6);
        if !redundant {
            return None;
        }
        let n = self.n_lit();
        let signature = quote!(pub fn manipulability_gradient(&self, q: &[T; #n]) -> ::core::option::Option<::jacobian::__private::SVector<T, #n>>);
        if let Some(f) = closed {
            let e = self.emit(f, &[], false);
            let (stmts, value) = (&e.statements, vector_tokens(&e.outputs));
            let tokens = quote!(#signature { #stmts ::jacobian::__private::finite(#value) });
            let doc = format!(
                "The gradient of `manipulability` w = sqrt(sum of the squared maximal minors m_i of the task Jacobian) by the joints, in closed form: dw/dq = (sum of m_i dm_i/dq) / w, the minors differentiated symbolically. `None` where w is negligible against its scale (w = 0, a singularity, has no gradient); the direction that increases manipulability fastest, for null-space optimisation.\n\n{}",
                ops_text(e.ops)
            );
            return Some(Method { name: "manipulability_gradient".into(), doc, tokens, ops: Some(e.ops) });
        }
        let rows = task.rows.iter().map(|&r| Literal::usize_unsuffixed(r));
        let h = match task.frame {
            TaskFrame::Base => quote!(self.hessian(q)),
            TaskFrame::Tool => quote!(::jacobian::__private::hessian_in_tool(&self.hessian(q), &self.jacobian(q), &self.forward(q).rotation)),
        };
        let tokens: TokenStream = quote! {
            #signature {
                let h = ::jacobian::__private::rows_of(&#h, [#(#rows),*]);
                ::jacobian::__private::manipulability_gradient(&self.task_jacobian(q), &h)
            }
        };
        let doc = "The gradient of Yoshikawa's manipulability w = sqrt(det(J J^T)) of the task Jacobian by the joints, from `hessian` (the task's rows of it): dw/dq_a = w tr((J J^T)^-1 J H_a^T). `None` where J J^T is singular to within sqrt(epsilon) of its scale (w = 0 has no gradient). The minors of this task have no closed form, so this runs an LU of the M x M J J^T.".to_string();
        Some(Method { name: "manipulability_gradient".into(), doc, tokens, ops: None })
    }
}

fn jacobian_dot_qd_doc(given_trig: bool, ops: Ops) -> String {
    let what = if given_trig { "`jacobian_dot_qd` from sines and cosines the caller already has (`sin_cos[i]` = `q[i].sin_cos()` for each revolute joint, as `jacobian_sin_cos` takes them)" } else { "J_dot qd" };
    format!(
        "{what}: the tool's velocity-product acceleration [linear; angular] {BASE}, what the tool accelerates at with zero joint accelerations (resolved-acceleration control solves J qdd = a_desired - J_dot qd). Cheaper than forming `jacobian_dot`: sum over k of qd_k times its column.\n\n{}",
        ops_text(ops)
    )
}
