//! det, inverse, joint rates and singularity checks of a square task whose determinant has
//! no closed form (too large to derive within the budget: a generic arm with odd twists, or
//! a chain without closed forms): LU with partial pivoting on the generated task Jacobian at
//! run time, singular when |det| <= tol * (product of the columns' norms), Hadamard's bound.

use super::{Method, Model, Ops};
use crate::formulas::{det_and_scale_ops, hadamard_ops, lu_ops};
use proc_macro2::TokenStream;
use quote::quote;

const CONDITION: &str = "det J = 0 (the determinant has no closed form for this robot; it is computed by LU and measured against the product of the Jacobian's column norms)";

/// [det, inverse, joint_rates, singularity, singular_factors]; `task_ops` what `task_jacobian`
/// costs, to which each method's LU is added.
pub(super) fn methods(model: &Model, task_ops: Option<Ops>) -> [Method; 5] {
    let p = quote!(::jacobian::__private);
    // An Euler-rate task's methods return `Option` (the method table's rule).
    let rational = model.euler_task();
    let j = match (rational, model.robot.task.is_none()) {
        (true, _) => quote!(self.task_jacobian(q)?),
        // `forward:`'s outputs are the task: their Jacobian is `jacobian`.
        (false, true) => quote!(self.jacobian(q)),
        (false, false) => quote!(self.task_jacobian(q)),
    };
    let det_and_scale = quote!(let (det, scale) = #p::det_and_scale(&j););
    let sig = |name: &str| model.signature(name);
    let (det_sig, inverse_sig, rates_sig, singularity_sig) = (sig("det"), sig("inverse"), sig("joint_rates"), sig("singularity"));
    let factors_sig = super::table::Shape::of(model.robot).singular_factors(1);
    let det_tokens = if rational {
        quote! {
            #det_sig {
                let j = #j;
                Some(#p::det_and_scale(&j).0)
            }
        }
    } else {
        quote! {
            #det_sig {
                let j = #j;
                #p::det_and_scale(&j).0
            }
        }
    };
    // The guard and the solve from one elimination: det J is the product of its pivots.
    let inverse = quote! {
        #inverse_sig {
            let j = #j;
            #p::lu_inverse_guarded(j, #p::default_tolerance::<T>())
        }
    };
    let joint_rates = quote! {
        #rates_sig {
            let j = #j;
            #p::lu_solve_guarded(j, v, #p::default_tolerance::<T>())
        }
    };
    let relative = quote!(if scale > T::zero() { det / scale } else { T::zero() });
    let singularity = quote! {
        #singularity_sig {
            let j = #j;
            #det_and_scale
            if #p::is_negligible(det, scale, tol) {
                return Some(#p::Singularity { index: 0, factor: "det J", condition: #CONDITION, relative_value: #relative });
            }
            None
        }
    };
    let factors = quote! {
        #factors_sig {
            let j = #j;
            #det_and_scale
            [#relative]
        }
    };
    let doc = |what: &str, ops: Option<Ops>| {
        let cost = ops.map(|o| format!("\n\nCost: {} add, {} mul, {} div, {} neg, {} sin_cos: the task Jacobian's closed-form arithmetic and the elimination's, counted as it runs.", o.add, o.mul, o.div, o.neg, o.sin_cos)).unwrap_or_default();
        format!("{what}\n\nThe determinant of this task has no closed form within the macro's budget, so this method factors the task Jacobian by LU with partial pivoting at run time (fixed size, no allocation, one set of sines and cosines). A configuration is singular when |det J| <= tol * scale, with scale the product of the Jacobian's column norms (Hadamard's bound, so the relative value is at most 1); tol is sqrt(epsilon) of T where not given. Never returns inf or NaN in `Some`.{cost}")
    };
    let dof = model.robot.dof();
    let with = |extra: Ops| task_ops.map(|t| t + det_and_scale_ops(dof) + extra);
    // The solves guard with their own elimination: the column norms and the pivots' product.
    let solving = |k: usize| task_ops.map(|t| t + lu_ops(dof, k) + hadamard_ops(dof));
    let one_div = Ops { div: 1, ..Ops::default() };
    let method = |name: &str, what: &str, tokens: TokenStream, ops: Option<Ops>| Method { name: name.into(), doc: doc(what, ops), tokens, ops };
    [
        method("det", "The determinant of the square task Jacobian.", det_tokens, with(Ops::default())),
        method("inverse", "The inverse of the square task Jacobian, or `None` at a singular configuration.", inverse, solving(dof)),
        method("joint_rates", "The joint rates that produce the task velocity `v`: J^-1 v, or `None` at a singular configuration.", joint_rates, solving(1)),
        method("singularity", "`Some` when the configuration is singular to within `tol` (relative).", singularity, with(one_div)),
        method("singular_factors", "det J divided by its scale (Hadamard's bound), in [-1, 1]: 0 at a singularity.", factors, with(one_div)),
    ]
}

