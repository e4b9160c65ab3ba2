//! The one method table: which methods a robot of a given [`Shape`] has, and each one's
//! signature. The generated methods take their signatures from here, and so does the stub
//! emitted on bad input (`stub.rs`), so that a robot with a mistake has exactly the API it
//! would have without it and its uses add no errors of their own.

use crate::check::model::Outputs;
use crate::lower::model::Robot;
use crate::symbol;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

/// What decides a robot's methods and their signatures.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Shape {
    /// The methods' variables.
    pub dof: usize,
    /// The chain's link frames (the variables, but for mimic joints).
    pub links: usize,
    pub task: Option<TaskShape>,
    /// What `generate:` asks for.
    pub outputs: Outputs,
    /// `forward:`'s number of outputs, for kinematics given as output expressions: then
    /// `forward` returns them as a vector, `jacobian` is their M x N Jacobian and they are
    /// the task (the square methods when M = N).
    pub forward_outputs: Option<usize>,
}

/// The declared task: how many rows, and whether any is an Euler-angle rate (then its
/// methods return `Option`: the representation has singularities of its own).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TaskShape {
    pub rows: usize,
    pub euler: bool,
}

impl Shape {
    pub fn of(robot: &Robot) -> Shape {
        let forward_outputs = robot.expressions.as_ref().and_then(|e| e.outputs.as_ref()).map(Vec::len);
        let task = robot.task.as_ref().map(|t| TaskShape { rows: t.rows.len(), euler: t.rows.iter().any(|&r| r >= 6) });
        let task = task.or(forward_outputs.map(|rows| TaskShape { rows, euler: false }));
        Shape { dof: robot.dof(), links: robot.joints.len(), task, outputs: robot.outputs, forward_outputs }
    }

    /// A task with as many rows as variables.
    pub fn square(&self) -> Option<TaskShape> {
        self.task.filter(|t| t.rows == self.dof)
    }

    /// A task of fewer rows than variables, all geometric: it has a manipulability.
    pub fn redundant_geometric(&self) -> bool {
        self.task.is_some_and(|t| t.rows < self.dof && !t.euler)
    }

    /// `forward_jacobian_det` (a square geometric task) or `forward_and_jacobian`.
    pub fn combined(&self) -> &'static str {
        match self.square() {
            Some(t) if !t.euler => "forward_jacobian_det",
            _ => "forward_and_jacobian",
        }
    }

    /// Every method this shape has, in the order the docs list them. `singular_factors`,
    /// whose array length is the number of singular factors, is known only after derivation
    /// and is not in the table (the stub leaves it out).
    pub fn methods(&self) -> Vec<&'static str> {
        if self.forward_outputs.is_some() {
            return self.output_methods();
        }
        let second = self.outputs.second_order;
        let mut out = vec!["forward", "jacobian", "jacobian_tool", self.combined(), "jacobian_sin_cos", "joint_torques", "joint_torques_tool"];
        let wanted = [
            (second.jacobian_dot, symbol::JACOBIAN_DOT),
            (second.jacobian_dot_qd, symbol::JACOBIAN_DOT_QD),
            (second.jacobian_dot_qd, "jacobian_dot_qd_sin_cos"),
            (second.hessian || (second.manipulability_gradient && self.redundant_geometric()), symbol::HESSIAN),
            (second.link_poses, symbol::LINK_POSES),
            (second.link_jacobians, symbol::LINK_JACOBIANS),
            (second.manipulability_gradient && self.redundant_geometric(), symbol::MANIPULABILITY_GRADIENT),
        ];
        out.extend(wanted.iter().filter(|w| w.0).map(|w| w.1));
        if self.task.is_some() {
            out.push("task_jacobian");
        }
        if self.redundant_geometric() {
            out.push("manipulability");
        }
        if self.square().is_some() {
            let o = self.outputs;
            let square = [(o.det, symbol::DET), (o.inverse, symbol::INVERSE), (o.joint_rates, symbol::JOINT_RATES), (o.singularity, symbol::SINGULARITY)];
            out.extend(square.iter().filter(|w| w.0).map(|w| w.1));
        }
        out.push("within_limits");
        out.push("inverse_kinematics");
        out
    }

    /// The methods of `forward:`'s outputs: the outputs, their Jacobian, the square methods
    /// when there are as many outputs as joints (the manipulability of fewer, up to three),
    /// the second-order methods.
    fn output_methods(&self) -> Vec<&'static str> {
        let (second, o) = (self.outputs.second_order, self.outputs);
        let mut out = vec!["forward", "jacobian"];
        let wanted = [(second.jacobian_dot, symbol::JACOBIAN_DOT), (second.jacobian_dot_qd, symbol::JACOBIAN_DOT_QD), (second.hessian, symbol::HESSIAN)];
        out.extend(wanted.iter().filter(|w| w.0).map(|w| w.1));
        if self.redundant_geometric() {
            out.push("manipulability");
        }
        if self.square().is_some() {
            let square = [(o.det, symbol::DET), (o.inverse, symbol::INVERSE), (o.joint_rates, symbol::JOINT_RATES), (o.singularity, symbol::SINGULARITY)];
            out.extend(square.iter().filter(|w| w.0).map(|w| w.1));
        }
        out.push("within_limits");
        // The solver sees up to three outputs as a position.
        if self.forward_outputs.is_some_and(|m| m <= 3) {
            out.push("inverse_kinematics");
        }
        out
    }

    /// The signature of method `name` (without its body), or `None` for a name this shape
    /// does not have.
    pub fn signature(&self, name: &str) -> Option<TokenStream> {
        if name != "singular_factors" && !self.methods().contains(&name) {
            return None;
        }
        if let Some(m) = self.forward_outputs {
            let (p, n, m) = (quote!(::jacobian::__private), Literal::usize_unsuffixed(self.dof), Literal::usize_unsuffixed(m));
            let (q, jac) = (quote!(q: &[T; #n]), quote!(#p::SMatrix<T, #m, #n>));
            match name {
                "forward" => return Some(quote!(pub fn forward(&self, #q) -> #p::SVector<T, #m>)),
                "jacobian" => return Some(quote!(pub fn jacobian(&self, #q) -> #jac)),
                "jacobian_dot" => return Some(quote!(pub fn jacobian_dot(&self, #q, qd: &[T; #n]) -> #jac)),
                "jacobian_dot_qd" => return Some(quote!(pub fn jacobian_dot_qd(&self, #q, qd: &[T; #n]) -> #p::SVector<T, #m>)),
                "hessian" => return Some(quote!(pub fn hessian(&self, #q) -> [#jac; #n])),
                "inverse_kinematics" => {
                    return Some(quote!(pub fn inverse_kinematics(&self, target: &#p::SVector<T, #m>, seed: &[T; #n], options: &#p::IkOptions<T>) -> ::core::result::Result<#p::IkSolution<T, #n>, #p::IkError<T, #n>>))
                }
                _ => {}
            }
        }
        let p = quote!(::jacobian::__private);
        let n = Literal::usize_unsuffixed(self.dof);
        let links = Literal::usize_unsuffixed(self.links);
        let q = quote!(q: &[T; #n]);
        let iso = quote!(#p::IsometryMatrix3<T>);
        let jac = quote!(#p::SMatrix<T, 6, #n>);
        let euler = self.task.is_some_and(|t| t.euler);
        let maybe = |t: TokenStream| if euler { quote!(::core::option::Option<#t>) } else { t };
        let rows = Literal::usize_unsuffixed(self.task.map_or(0, |t| t.rows));
        Some(match name {
            "forward" => quote!(pub fn forward(&self, #q) -> #iso),
            "jacobian" => quote!(pub fn jacobian(&self, #q) -> #jac),
            "jacobian_tool" => quote!(pub fn jacobian_tool(&self, #q) -> #jac),
            "forward_jacobian_det" => quote!(pub fn forward_jacobian_det(&self, #q) -> (#iso, #jac, T)),
            "forward_and_jacobian" => quote!(pub fn forward_and_jacobian(&self, #q) -> (#iso, #jac)),
            "jacobian_sin_cos" => quote!(pub fn jacobian_sin_cos(&self, #q, sin_cos: &[(T, T); #n]) -> #jac),
            "joint_torques" => quote!(pub fn joint_torques(&self, #q, wrench: &#p::SVector<T, 6>) -> #p::SVector<T, #n>),
            "joint_torques_tool" => quote!(pub fn joint_torques_tool(&self, #q, wrench: &#p::SVector<T, 6>) -> #p::SVector<T, #n>),
            "jacobian_dot" => quote!(pub fn jacobian_dot(&self, #q, qd: &[T; #n]) -> #jac),
            "jacobian_dot_qd" => quote!(pub fn jacobian_dot_qd(&self, #q, qd: &[T; #n]) -> #p::SVector<T, 6>),
            "jacobian_dot_qd_sin_cos" => quote!(pub fn jacobian_dot_qd_sin_cos(&self, #q, sin_cos: &[(T, T); #n], qd: &[T; #n]) -> #p::SVector<T, 6>),
            "hessian" => quote!(pub fn hessian(&self, #q) -> [#jac; #n]),
            "link_poses" => quote!(pub fn link_poses(&self, #q) -> [#iso; #links]),
            "link_jacobians" => quote!(pub fn link_jacobians(&self, #q) -> [#jac; #links]),
            "manipulability_gradient" => quote!(pub fn manipulability_gradient(&self, #q) -> ::core::option::Option<#p::SVector<T, #n>>),
            "task_jacobian" => {
                let m = maybe(quote!(#p::SMatrix<T, #rows, #n>));
                quote!(pub fn task_jacobian(&self, #q) -> #m)
            }
            "manipulability" => quote!(pub fn manipulability(&self, #q) -> T),
            "det" => {
                let t = maybe(quote!(T));
                quote!(pub fn det(&self, #q) -> #t)
            }
            "inverse" => quote!(pub fn inverse(&self, #q) -> ::core::option::Option<#p::SMatrix<T, #n, #n>>),
            "joint_rates" => quote!(pub fn joint_rates(&self, #q, v: &#p::SVector<T, #n>) -> ::core::option::Option<#p::SVector<T, #n>>),
            "singularity" => quote!(pub fn singularity(&self, #q, tol: T) -> ::core::option::Option<#p::Singularity<T>>),
            "within_limits" => quote!(pub fn within_limits(&self, #q) -> bool),
            "inverse_kinematics" => quote!(pub fn inverse_kinematics(&self, target: &#iso, seed: &[T; #n], options: &#p::IkOptions<T>) -> ::core::result::Result<#p::IkSolution<T, #n>, #p::IkError<T, #n>>),
            _ => return None,
        })
    }

    /// `singular_factors`' signature, for `count` factors.
    pub fn singular_factors(&self, count: usize) -> TokenStream {
        let (n, k) = (Literal::usize_unsuffixed(self.dof), Literal::usize_unsuffixed(count));
        quote!(pub fn singular_factors(&self, q: &[T; #n]) -> [T; #k])
    }
}

/// What decides a tree's methods (`tips:`) and their signatures.
#[derive(Clone, Debug, PartialEq)]
pub struct TreeShape {
    /// The joints' variables.
    pub dof: usize,
    /// The frames' names, in `tips:` order.
    pub frames: Vec<String>,
    pub floating: bool,
    /// What `generate:` asks for, the mass properties only where the file has masses.
    pub outputs: crate::check::model::TreeOutputs,
}

impl TreeShape {
    /// The Jacobians' columns: the joints', after the base's six with a floating base.
    pub fn columns(&self) -> usize {
        self.dof + if self.floating { 6 } else { 0 }
    }

    /// Every method, in the order the docs list them.
    pub fn methods(&self) -> Vec<String> {
        let mut out: Vec<String> = Vec::new();
        for f in &self.frames {
            out.push(format!("forward_{f}"));
            out.push(format!("jacobian_{f}"));
            out.push(format!("inverse_kinematics_{f}"));
        }
        let o = self.outputs;
        let wanted = [
            (o.frame_poses, symbol::FRAME_POSES),
            (o.frame_jacobians, symbol::FRAME_JACOBIANS),
            (o.center_of_mass, symbol::CENTER_OF_MASS),
            (o.com_jacobian, symbol::COM_JACOBIAN),
            (o.gravity_torques, symbol::GRAVITY_TORQUES),
        ];
        out.extend(wanted.iter().filter(|w| w.0).map(|w| w.1.to_string()));
        out.push("within_limits".into());
        out
    }

    /// The signature of method `name` (without its body), or `None` for a name this shape
    /// does not have.
    pub fn signature(&self, name: &str) -> Option<TokenStream> {
        if !self.methods().iter().any(|m| m == name) {
            return None;
        }
        let p = quote!(::jacobian::__private);
        let n = Literal::usize_unsuffixed(self.dof);
        let v = Literal::usize_unsuffixed(self.columns());
        let k = Literal::usize_unsuffixed(self.frames.len());
        let iso = quote!(#p::IsometryMatrix3<T>);
        let args = if self.floating { quote!(base: &#iso, q: &[T; #n]) } else { quote!(q: &[T; #n]) };
        let ident = proc_macro2::Ident::new(name, proc_macro2::Span::call_site());
        let jac = |rows: usize| {
            let rows = Literal::usize_unsuffixed(rows);
            quote!(#p::SMatrix<T, #rows, #v>)
        };
        Some(match name {
            symbol::FRAME_POSES => quote!(pub fn frame_poses(&self, #args) -> [#iso; #k]),
            symbol::FRAME_JACOBIANS => {
                let j = jac(6);
                quote!(pub fn frame_jacobians(&self, #args) -> [#j; #k])
            }
            symbol::CENTER_OF_MASS => quote!(pub fn center_of_mass(&self, #args) -> #p::SVector<T, 3>),
            symbol::COM_JACOBIAN => {
                let j = jac(3);
                quote!(pub fn com_jacobian(&self, #args) -> #j)
            }
            symbol::GRAVITY_TORQUES => quote!(pub fn gravity_torques(&self, #args, gravity: &#p::SVector<T, 3>) -> #p::SVector<T, #v>),
            "within_limits" => quote!(pub fn within_limits(&self, q: &[T; #n]) -> bool),
            _ if name.starts_with("inverse_kinematics_") => {
                let base = if self.floating { quote!(base: &#iso,) } else { quote!() };
                quote!(pub fn #ident(&self, #base target: &#iso, seed: &[T; #n], options: &#p::IkOptions<T>) -> ::core::result::Result<#p::IkSolution<T, #n>, #p::IkError<T, #n>>)
            }
            _ if name.starts_with("forward_") => quote!(pub fn #ident(&self, #args) -> #iso),
            _ => {
                let j = jac(6);
                quote!(pub fn #ident(&self, #args) -> #j)
            }
        })
    }
}
