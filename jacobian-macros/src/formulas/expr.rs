//! The second-order methods of kinematics given as expressions, from their closed-form
//! second derivatives (`Model::second`), and the methods of `forward:`'s outputs.
//!
//! A chain's J_dot and Hessian are built from its joint axes (`second_order`); expressions
//! have no axes, so theirs are the derivatives themselves: H_u = dJ/dq_u, J_dot = sum_u
//! qd_u H_u and J_dot qd, each entry a polynomial in presentation form.

use super::dag::{Dag, Id, Node};
use super::{present, roots_of, task, Formula};
use crate::derive::Model;
use crate::symbolic::matrix::Matrix;
use crate::symbolic::poly::Poly;

/// `hessian`: N matrices with J's rows, entry u the derivative by variable u, row-major each.
pub fn hessian(second: &[Matrix]) -> Formula {
    let mut dag = Dag::default();
    let polys: Vec<Poly> = second.iter().flat_map(|m| present(m).into_iter().flatten()).collect();
    let outputs = roots_of(&mut dag, &polys);
    Formula::new(dag, outputs)
}

/// sum_u qd_u H_u[r][v] for each entry, `qd` the method's input 0.
fn dot_entries(dag: &mut Dag, second: &[Matrix]) -> Vec<Vec<Option<Id>>> {
    let (rows, cols) = (second.first().map_or(0, Vec::len), second.first().and_then(|m| m.first()).map_or(0, Vec::len));
    let mut out = vec![vec![None; cols]; rows];
    for (u, m) in second.iter().enumerate() {
        let qd = dag.add_node(Node::Input(0, u as u16));
        for (r, row) in present(m).iter().enumerate() {
            for (v, e) in row.iter().enumerate().filter(|(_, e)| !e.is_zero()) {
                let s = dag.poly(e);
                let x = dag.resolve(s);
                let t = dag.mul(x, qd);
                out[r][v] = Some(match out[r][v] {
                    None => t,
                    Some(a) => dag.add_node(Node::Add(a, t)),
                });
            }
        }
    }
    out
}

fn zero_or(dag: &mut Dag, x: Option<Id>) -> Id {
    x.unwrap_or_else(|| dag.lit(crate::symbolic::number::Number::ZERO))
}

/// `jacobian_dot`: J_dot for the rates `qd`, row-major.
pub fn jacobian_dot(second: &[Matrix]) -> Formula {
    let mut dag = Dag::default();
    let entries = dot_entries(&mut dag, second);
    let outputs = entries.into_iter().flatten().collect::<Vec<_>>().into_iter().map(|x| zero_or(&mut dag, x)).collect();
    Formula::new(dag, outputs)
}

/// `jacobian_dot_qd`: J_dot qd (the same arena serves the `_sin_cos` variant, whose sines
/// and cosines the caller gives).
pub fn jacobian_dot_qd(second: &[Matrix]) -> Formula {
    let mut dag = Dag::default();
    let entries = dot_entries(&mut dag, second);
    let mut outputs = Vec::new();
    for row in entries {
        let mut acc: Option<Id> = None;
        for (v, e) in row.into_iter().enumerate() {
            let Some(e) = e else { continue };
            let qd = dag.add_node(Node::Input(0, v as u16));
            let t = dag.mul(e, qd);
            acc = Some(match acc {
                None => t,
                Some(a) => dag.add_node(Node::Add(a, t)),
            });
        }
        outputs.push(zero_or(&mut dag, acc));
    }
    Formula::new(dag, outputs)
}

/// Every method of `forward:`'s outputs.
pub struct OutputFormulas {
    /// The outputs, in order.
    pub forward: Formula,
    /// dy/dq, M x N row-major.
    pub jacobian: Formula,
    pub square: Option<task::SquareFormulas>,
    pub manipulability: Option<Formula>,
    pub hessian: Option<Formula>,
    pub jacobian_dot: Option<Formula>,
    pub jacobian_dot_qd: Option<Formula>,
}

/// The formulas of a robot given by `forward:`; `outputs` its outputs.
pub fn outputs(model: &Model, outputs: &[Poly]) -> OutputFormulas {
    let mut dag = Dag::default();
    let presented: Vec<Poly> = outputs.iter().map(crate::symbolic::trig::recombine).collect();
    let roots = roots_of(&mut dag, &presented);
    let forward = Formula::new(dag, roots).with_free_negations();
    let analysis = model.task.as_ref();
    let mut dag = Dag::default();
    let polys: Vec<Poly> = analysis.map(|t| present(&t.jacobian).into_iter().flatten().collect()).unwrap_or_default();
    let roots = roots_of(&mut dag, &polys);
    let jacobian = Formula::new(dag, roots).with_free_negations();
    let wanted = model.robot.outputs.second_order;
    let second = model.second.as_deref().unwrap_or(&[]);
    OutputFormulas {
        forward,
        jacobian,
        square: analysis.and_then(|t| t.square.as_ref().map(|sq| task::square(model, t, sq).map(&mut Formula::with_free_negations))),
        manipulability: analysis.and_then(|t| t.minors.as_deref()).map(task::manipulability).and_then(super::within_bound),
        hessian: wanted.hessian.then(|| hessian(second).with_free_negations()),
        jacobian_dot: wanted.jacobian_dot.then(|| jacobian_dot(second).with_free_negations()),
        jacobian_dot_qd: wanted.jacobian_dot_qd.then(|| jacobian_dot_qd(second).with_free_negations()),
    }
}
