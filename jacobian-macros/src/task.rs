//! The declared task: its Jacobian, and for square tasks the factored determinant, the
//! adjugate and the singular conditions.

use crate::kinematics::Derived;
use crate::model::{AngleSource, Robot};
use crate::symbolic::display::Names;
use crate::symbolic::matrix::{adjugate, det_factored, Factored, Matrix};
use crate::symbolic::poly::{Atom, Poly, TrigFn};
use crate::symbolic::trig::recombine;

/// Tasks up to this size get a closed-form adjugate; larger ones an LU solve.
pub const MAX_ADJUGATE: usize = 3;

pub struct TaskAnalysis {
    /// M x N, normal form.
    pub jacobian: Matrix,
    pub square: Option<SquareTask>,
}

pub struct SquareTask {
    pub det: Factored,
    /// Where det was computed, for the docs.
    pub det_where: String,
    /// adj(J) in presentation form, when M <= MAX_ADJUGATE.
    pub adjugate: Option<Matrix>,
    pub singular: Vec<SingularFactor>,
}

pub struct SingularFactor {
    pub factor: Poly,
    pub text: String,
    pub condition: String,
}

impl TaskAnalysis {
    pub fn new(robot: &Robot, derived: &Derived) -> Option<TaskAnalysis> {
        let jacobian = derived.task_jacobian(robot)?;
        let m = jacobian.len();
        let square = (m == robot.dof()).then(|| square_task(robot, derived, &jacobian));
        Some(TaskAnalysis { jacobian, square })
    }
}

fn square_task(robot: &Robot, derived: &Derived, jacobian: &Matrix) -> SquareTask {
    let n = robot.dof();
    let (det, det_where) = if jacobian.len() == 6 {
        // All six rows: det is the same in every frame and about every point.
        let (f, k, point) = derived.full_determinant(robot);
        let at = if point <= n { format!("the origin of frame {{{point}}}") } else { "the tool origin".to_string() };
        (f, format!("computed in frame {{{k}}} about {at}, where the Jacobian is sparsest (the determinant does not depend on the frame or the reference point)"))
    } else {
        (det_factored(jacobian), "computed directly from the task Jacobian".to_string())
    };
    let adjugate = (jacobian.len() <= MAX_ADJUGATE)
        .then(|| adjugate(jacobian).iter().map(|row| row.iter().map(recombine).collect()).collect());
    let names = robot.names();
    let singular = det.configuration_factors().map(|f| singular_factor(robot, &names, f)).collect();
    SquareTask { det, det_where, adjugate, singular }
}

fn singular_factor(robot: &Robot, names: &Names, f: &Poly) -> SingularFactor {
    let text = names.poly(f);
    let atoms: Vec<Atom> = f.atoms().into_iter().collect();
    let single = f.len() == 1 && atoms.len() == 1;
    let condition = match (single, atoms.first()) {
        (true, Some(Atom::Trig(angle, func))) if angle.as_base().is_some() => {
            let base = angle.as_base().unwrap_or(0);
            let what = angle_meaning(robot, base);
            match func {
                TrigFn::Sin => format!("{text} = 0: {what} = 0 or pi"),
                TrigFn::Cos => format!("{text} = 0: {what} = pi/2 or -pi/2"),
            }
        }
        _ => format!("{text} = 0"),
    };
    SingularFactor { factor: f.clone(), text, condition }
}

fn angle_meaning(robot: &Robot, base: usize) -> String {
    match robot.angles.get(base).map(|a| &a.source) {
        Some(AngleSource::Joint { joint, .. }) => format!("th{}", joint + 1),
        _ => robot.angles.get(base).map(|a| a.label.clone()).unwrap_or_default(),
    }
}
