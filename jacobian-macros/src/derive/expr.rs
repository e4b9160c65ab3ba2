//! The kinematics given as expressions: differentiated, in the engine's normal form.
//!
//! - `forward:`: the outputs' Jacobian, dy_i/dq_v, is the task itself;
//! - `transform:`: the geometric Jacobian in {B}: the linear rows dp/dq_v, the angular rows
//!   from the skew matrix (dR/dq_v) R^T (exactly skew where R is orthonormal; its
//!   antisymmetric part is taken, which is the same polynomial then and averages out the
//!   rounding of a rotation written with decimals), and the same in {T} as R^T times them.
//!   The declared task (geometric and Euler rows) is analysed as for a table.
//!
//! Both get the second derivatives dJ/dq_u in closed form, from which the second-order
//! methods are built (a chain's come from its joint axes; expressions have none).

use super::kinematics::{variable_derivative, Chain, Derived};
use super::task::{SingularFactor, TaskAnalysis};
use super::{Model, ALGEBRA_TIME};
use crate::derive::euler::Denom;
use crate::lower::expr::Expressions;
use crate::lower::model::Robot;
use crate::symbolic::budget::{Budget, Spent};
use crate::symbolic::frame::Frame;
use crate::symbolic::matrix::Matrix;
use crate::symbolic::number::Number;
use crate::symbolic::poly::Poly;

/// The model of a robot given as expressions, within `budget`.
pub fn derive<'a>(robot: &'a Robot, e: &Expressions, budget: &Budget) -> syn::Result<Model<'a>> {
    let chain = Chain { links: Vec::new(), base: Frame::identity(), tool_offset: Frame::identity() };
    let derived = match &e.pose {
        Some(pose) => Some(given_pose(robot, pose, budget).map_err(|_| too_large(robot, budget))?),
        None => None,
    };
    let task = match (&e.outputs, &derived) {
        (Some(outputs), _) => {
            let jacobian = outputs_jacobian(robot, outputs, budget).map_err(|_| too_large(robot, budget))?;
            let rows = jacobian.len();
            Some(TaskAnalysis::of_rows(robot, None, jacobian, vec![Denom::One; rows], None, budget))
        }
        (None, Some(d)) => TaskAnalysis::new(robot, d, budget),
        (None, None) => None,
    };
    let source = match (&task, &derived) {
        (Some(t), None) => &t.jacobian,
        (_, Some(d)) => &d.jacobian,
        (None, None) => return Err(too_large(robot, budget)),
    };
    let second = second_derivatives(robot, source, budget).map_err(|_| too_large(robot, budget))?;
    if budget.is_spent() {
        return Err(too_large(robot, budget));
    }
    let divisors = divisors(e, source);
    let mut task = task;
    if let Some(sq) = task.as_mut().and_then(|t| t.square.as_mut()) {
        let names = robot.names();
        for u in &divisors {
            let text = names.poly(u);
            sq.singular.push(SingularFactor { condition: format!("{text} = 0: the expressions divide by it"), text, factor: u.clone() });
        }
    }
    Ok(Model { robot, chain, derived, task, second: Some(second), divisors })
}

/// Every divisor of the expressions and their Jacobian that moves with the configuration,
/// in presentation form: where one vanishes the kinematics (or their derivatives) are
/// undefined, which is a singularity of its own.
fn divisors(e: &Expressions, jacobian: &Matrix) -> Vec<Poly> {
    let mut out = Vec::new();
    let outputs = e.outputs.iter().flatten().map(|(_, p)| p);
    let pose = e.pose.iter().flat_map(|f| f.r.iter().flatten().chain(&f.p));
    for p in outputs.chain(pose).chain(jacobian.iter().flatten()) {
        crate::symbolic::func::divisors(p, &mut out);
    }
    out.retain(|u| u.atoms().into_iter().any(crate::symbolic::func::moves));
    out.iter().map(crate::symbolic::trig::recombine).collect()
}

/// dy_i/dq_v of each output.
fn outputs_jacobian(robot: &Robot, outputs: &[(syn::Ident, Poly)], budget: &Budget) -> Result<Matrix, Spent> {
    outputs
        .iter()
        .map(|(_, y)| {
            (0..robot.dof())
                .map(|v| {
                    budget.spend(4 * y.len() as u64)?;
                    Ok(variable_derivative(robot, y, v))
                })
                .collect()
        })
        .collect()
}

/// The closed forms of a given pose: its geometric Jacobians in {B} and {T}.
fn given_pose(robot: &Robot, pose: &Frame, budget: &Budget) -> Result<Derived, Spent> {
    let n = robot.dof();
    let mut jacobian: Matrix = vec![vec![Poly::zero(); n]; 6];
    let half = Number::one_over(2);
    for v in 0..n {
        let dp: Vec<Poly> = pose.p.iter().map(|x| variable_derivative(robot, x, v)).collect();
        let dr: Vec<Vec<Poly>> = pose.r.iter().map(|row| row.iter().map(|x| variable_derivative(robot, x, v)).collect()).collect();
        // W = dR R^T: W[a][b] = sum_m dR[a][m] R[b][m].
        let w = |a: usize, b: usize| -> Result<Poly, Spent> {
            let mut acc = Poly::zero();
            for m in 0..3 {
                acc = &acc + &budget.product(&dr[a][m], &pose.r[b][m])?;
            }
            Ok(acc)
        };
        let omega = [(&w(2, 1)? - &w(1, 2)?).scale(half), (&w(0, 2)? - &w(2, 0)?).scale(half), (&w(1, 0)? - &w(0, 1)?).scale(half)];
        for r in 0..3 {
            jacobian[r][v] = dp[r].clone();
            jacobian[r + 3][v] = omega[r].clone();
        }
    }
    // In {T}: R^T times the linear and the angular rows.
    let mut jacobian_tool: Matrix = vec![vec![Poly::zero(); n]; 6];
    for v in 0..n {
        for block in [0, 3] {
            for a in 0..3 {
                let mut acc = Poly::zero();
                for m in 0..3 {
                    acc = &acc + &budget.product(&pose.r[m][a], &jacobian[block + m][v])?;
                }
                jacobian_tool[block + a][v] = acc;
            }
        }
    }
    let jacobian_dot = super::kinematics::jacobian_dot(robot, &jacobian, budget)?;
    Ok(Derived { links: Vec::new(), frames_in_base: vec![Frame::identity()], tool_offset: Frame::identity(), pose: pose.clone(), jacobian, jacobian_tool, jacobian_dot })
}

/// `[u]`: dJ/dq_u, each with J's rows.
fn second_derivatives(robot: &Robot, jacobian: &Matrix, budget: &Budget) -> Result<Vec<Matrix>, Spent> {
    (0..robot.dof())
        .map(|u| {
            jacobian
                .iter()
                .map(|row| {
                    row.iter()
                        .map(|x| {
                            budget.spend(4 * x.len() as u64)?;
                            Ok(variable_derivative(robot, x, u))
                        })
                        .collect()
                })
                .collect()
        })
        .collect()
}

fn too_large(robot: &Robot, budget: &Budget) -> syn::Error {
    syn::Error::new(
        robot.name.span(),
        format!("the derivatives of these expressions are too large to derive: the algebra spent its budget ({} products in at most {} s); split them, or use fewer joints", budget.spent(), ALGEBRA_TIME.as_secs()),
    )
}
