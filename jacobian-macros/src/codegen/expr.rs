//! The generated code of kinematics given as output expressions (`forward:`): `forward`
//! (the outputs as a vector), `jacobian` (their M x N Jacobian), the square methods of a
//! square one (shared with a table's task), the second-order methods and `SYMBOLIC`.
//! A `transform:` is a pose, and goes through the chain's code generator.

use super::describe::{code_block, ops_text, rows_tokens};
use super::methods::{matrix_tokens, vector_tokens, within_limits_method};
use super::{hygiene, Method, Model, Ops};
use crate::formulas::expr::OutputFormulas;
use crate::formulas::Formula;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// The whole expansion for `forward:`'s outputs.
pub fn generate(model: &Model, f: &OutputFormulas) -> TokenStream {
    let robot = model.robot;
    let (name, vis) = (&robot.name, &robot.vis);
    let n = Literal::usize_unsuffixed(robot.dof());
    let params = &robot.params;
    let (attrs, cfgs, derives) = super::split_attributes(&robot.attrs);
    let param_doc = |p: &proc_macro2::Ident| format!("The parameter `{p}` of the expressions.");
    let super::Opening { fields, constructor, default_impl } = super::opening(robot, &param_doc, &cfgs, &derives);
    let methods = methods(model, f);
    let costs: Vec<(String, Ops)> = methods.iter().filter_map(|m| m.ops.map(|o| (m.name.clone(), o))).collect();
    let lu = f.square.as_ref().is_some_and(|sq| matches!(sq.solve, crate::formulas::Solve::Lu { .. }));
    let symbolic = hygiene::absolute_paths(symbolic(model, &costs, lu));
    let items = super::method_items(&methods);
    let new_doc = super::describe::new_doc(model);
    let dof_doc = format!("The number of joints: {}.", robot.dof());
    let joint_limits = super::joint_limits_const(robot);
    quote! {
        #(#attrs)*
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq #(, #derives)*)]
        #vis struct #name<T = f64> #fields

        #(#cfgs)*
        #[allow(clippy::approx_constant)]
        impl<T: ::jacobian::__private::Real> #name<T> {
            #[doc = #new_doc]
            pub const fn new(#(#params: T),*) -> Self {
                #constructor
            }

            #(#items)*
        }

        #(#cfgs)*
        #[allow(clippy::approx_constant)]
        impl #name<f64> {
            #[doc = #dof_doc]
            pub const DOF: usize = #n;

            #joint_limits

            /// The outputs and their derivatives as the engine derived them, as text (`Display` prints them all).
            pub const SYMBOLIC: ::jacobian::__private::SymbolicOutputs = #symbolic;
        }

        #default_impl
    }
}

/// A formula's body and outputs, `inputs` its vector arguments.
fn body(model: &Model, f: &Formula, inputs: &[&str]) -> super::methods::Emitted {
    model.emit(f, inputs, false)
}

fn methods(model: &Model, f: &OutputFormulas) -> Vec<Method> {
    let (m, n) = (model.task.as_ref().map_or(0, |t| t.jacobian.len()), model.robot.dof());
    let names = model.robot.names();
    let outputs = model.robot.expressions.as_ref().and_then(|e| e.outputs.as_ref()).map(Vec::as_slice).unwrap_or(&[]);
    let mut out = Vec::new();
    let e = body(model, &f.forward, &[]);
    let (stmts, value, sig) = (&e.statements, vector_tokens(&e.outputs), model.signature("forward"));
    let lines: Vec<String> = outputs.iter().map(|(name, p)| format!("{name} = {}", names.poly(&crate::symbolic::trig::recombine(p)))).collect();
    let doc = format!("The outputs at joint positions `q`:\n\n{}\n\n{}", code_block(&lines), ops_text(e.ops));
    out.push(Method { name: "forward".into(), doc, tokens: quote!(#sig { #stmts #value }), ops: Some(e.ops) });
    let e = body(model, &f.jacobian, &[]);
    let (stmts, value, sig) = (&e.statements, matrix_tokens(&e.outputs, m, n), model.signature("jacobian"));
    let rows: Vec<String> = match &model.task {
        Some(t) => outputs.iter().zip(&t.jacobian).map(|((name, _), row)| format!("d{name}/dq = [{}]", row.iter().map(|p| names.poly(&crate::symbolic::trig::recombine(p))).collect::<Vec<_>>().join(", "))).collect(),
        None => Vec::new(),
    };
    let doc = format!("The Jacobian of the outputs, J[i][j] = d output_i / d q_j, at `q`, differentiated symbolically:\n\n{}\n\n{}", code_block(&rows), ops_text(e.ops));
    out.push(Method { name: "jacobian".into(), doc, tokens: quote!(#sig { #stmts #value }), ops: Some(e.ops) });
    out.extend(second_order(model, f, m, n));
    let shape = super::table::Shape::of(model.robot);
    match (&f.manipulability, model.task.as_ref().and_then(|t| t.minors.as_ref())) {
        (Some(formula), Some(minors)) => out.push(model.manipulability_method(formula, minors)),
        _ if shape.redundant_geometric() => {
            let sig = model.signature("manipulability");
            let doc = "Yoshikawa's manipulability sqrt(det(J J^T)) of the outputs' Jacobian, from its singular values at run time (`jacobian::redundancy::manipulability`).".to_string();
            out.push(Method { name: "manipulability".into(), doc, tokens: quote!(#sig { ::jacobian::redundancy::manipulability(&self.jacobian(q)) }), ops: None });
        }
        _ => {}
    }
    if shape.square().is_some() {
        let jacobian_ops = out.iter().find(|m| m.name == "jacobian").and_then(|m| m.ops);
        let square = match (model.task.as_ref().and_then(|t| t.square.as_ref()), &f.square) {
            (Some(sq), Some(formulas)) => model.square_methods(sq, formulas),
            _ => super::numeric::methods(model, jacobian_ops),
        };
        let wanted = model.robot.outputs;
        let [det, inverse, joint_rates, singularity, factors] = square;
        out.extend([(wanted.det, det), (wanted.inverse, inverse), (wanted.joint_rates, joint_rates)].into_iter().filter(|w| w.0).map(|w| w.1));
        if wanted.singularity {
            out.extend([singularity, factors]);
        }
    }
    out.push(within_limits_method(model.robot, model.signature("within_limits")));
    if shape.methods().contains(&"inverse_kinematics") {
        out.push(inverse_kinematics(model));
    }
    out
}

/// `inverse_kinematics` of up to three outputs: the runtime's solver, which sees them as a
/// position (`jacobian::ik::Outputs`).
fn inverse_kinematics(model: &Model) -> Method {
    let (p, name, sig) = (quote!(::jacobian::__private), &model.robot.name, model.signature("inverse_kinematics"));
    let n = Literal::usize_unsuffixed(model.robot.dof());
    // A revolute joint whose value the outputs use outside a sine (`phi = th1 + th2`) is not
    // wrapped to (-pi, pi]: the solver sees it as unbounded, as a prismatic joint.
    let values = model.robot.expressions.as_ref().map(|e| e.angle_values.as_slice()).unwrap_or(&[]);
    let joints = model.robot.variables.iter().enumerate().map(|(j, v)| match v.kind {
        crate::check::model::JointKind::Revolute if !values.contains(&j) => quote!(#p::Joint::Revolute),
        _ => quote!(#p::Joint::Prismatic),
    });
    let tokens = quote! {
        #sig {
            let robot = #p::IkOutputs::new(|q: &[T; #n]| (self.forward(q), self.jacobian(q)), [#(#joints),*], &#name::<f64>::JOINT_LIMITS);
            #p::solve_outputs_ik(&robot, target, seed, options)
        }
    };
    let doc = "Joint positions within `JOINT_LIMITS` at which the outputs are `target`, from `seed`: the runtime's damped Gauss-Newton solver (`jacobian::ik`) on `forward` and `jacobian`, with restarts from pseudo-random configurations within the limits, to `options.position_tolerance` in the outputs' own units. `Err(IkError::InvalidInput)` for a non-finite target or seed; `Err(IkError::NotConverged(best))` with the best configuration found when the target is not reached. No allocation, no panic.".to_string();
    Method { name: "inverse_kinematics".into(), doc, tokens, ops: None }
}

/// `jacobian_dot`, `jacobian_dot_qd` and `hessian`, from the closed-form second derivatives.
fn second_order(model: &Model, f: &OutputFormulas, m: usize, n: usize) -> Vec<Method> {
    let mut out = Vec::new();
    let how = "differentiated symbolically (the second derivatives of the outputs)";
    if let Some(formula) = &f.jacobian_dot {
        let e = body(model, formula, &["qd"]);
        let (stmts, value, sig) = (&e.statements, matrix_tokens(&e.outputs, m, n), model.signature("jacobian_dot"));
        let doc = format!("dJ/dt along a motion through `q` with joint rates `qd`: sum over j of qd_j dJ/dq_j, {how}.\n\n{}", ops_text(e.ops));
        out.push(Method { name: "jacobian_dot".into(), doc, tokens: quote!(#sig { #stmts #value }), ops: Some(e.ops) });
    }
    if let Some(formula) = &f.jacobian_dot_qd {
        let e = body(model, formula, &["qd"]);
        let (stmts, value, sig) = (&e.statements, vector_tokens(&e.outputs), model.signature("jacobian_dot_qd"));
        let doc = format!("J_dot qd: the outputs' second derivative in time that does not come from the joint accelerations (y_ddot = J qdd + J_dot qd), {how}.\n\n{}", ops_text(e.ops));
        out.push(Method { name: "jacobian_dot_qd".into(), doc, tokens: quote!(#sig { #stmts #value }), ops: Some(e.ops) });
    }
    if let Some(formula) = &f.hessian {
        let e = body(model, formula, &[]);
        let slabs = e.outputs.chunks(m * n).map(|c| matrix_tokens(c, m, n));
        let (stmts, sig) = (&e.statements, model.signature("hessian"));
        let doc = format!("dJ/dq_j for every joint j (entry j of the array), {how}.\n\n{}", ops_text(e.ops));
        out.push(Method { name: "hessian".into(), doc, tokens: quote!(#sig { #stmts [#(#slabs),*] }), ops: Some(e.ops) });
    }
    out
}

/// `SYMBOLIC`: the outputs, their Jacobian and the square task's forms, as text.
fn symbolic(model: &Model, costs: &[(String, Ops)], lu: bool) -> TokenStream {
    let names = model.robot.names();
    let name = model.robot.name.to_string();
    let joints: Vec<String> = model.robot.variables.iter().map(|v| v.name.to_string()).collect();
    let outputs = model.robot.expressions.as_ref().and_then(|e| e.outputs.as_ref()).map(Vec::as_slice).unwrap_or(&[]);
    let output_names: Vec<String> = outputs.iter().map(|(n, _)| n.to_string()).collect();
    let forward: Vec<String> = outputs.iter().map(|(_, p)| names.poly(&crate::symbolic::trig::recombine(p))).collect();
    let jacobian = model.task.as_ref().map(|t| rows_tokens(&super::describe::task_text(&names, t))).unwrap_or_else(|| quote!(&[]));
    let not_square = "none: fewer outputs than joints; use jacobian::redundancy for the pseudo-inverse";
    let task = model.task.as_ref().filter(|t| t.square.is_some() || t.minors.is_some()).map(|t| {
        let task = super::describe::symbolic_task(&names, t, &output_names, "outputs", lu, not_square);
        quote!(Some(#task))
    });
    let task = task.unwrap_or_else(|| quote!(None));
    let notes = super::describe::notes(model);
    let costs = costs.iter().map(|(name, o)| {
        let (add, mul, div, neg, sc) = (o.add, o.mul, o.div, o.neg, o.sin_cos);
        quote!(::jacobian::__private::Cost { method: #name, add: #add, mul: #mul, div: #div, neg: #neg, sin_cos: #sc })
    });
    quote!(::jacobian::__private::SymbolicOutputs {
        name: #name, joints: &[#(#joints),*], outputs: &[#(#output_names),*], forward: &[#(#forward),*],
        jacobian: #jacobian, task: #task, notes: &[#(#notes),*], costs: &[#(#costs),*],
    })
}
