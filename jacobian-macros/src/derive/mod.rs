//! The derive stage. In: the lowered [`Robot`]. Out: [`Model`] (the closed forms of
//! `kinematics`, the `task`'s analysis with its `euler` rates), or a clear error: every quantity the generated code is made from, derived
//! before a single token exists, so that a derivation's failure is an error or a fallback
//! chosen here and never a poisoned expression found after emission.
//!
//! Three tiers, each chosen by what fits the [`Budget`]:
//! - the closed forms of the kinematics (pose, both Jacobians) in normal form, which the
//!   textbook's arms and every chain of moderate size get;
//! - on top of them, the task's closed forms (factored determinant, adjugate or triangular
//!   inverse, singular conditions); a determinant too large for them (a 6-joint arm with
//!   odd twists) is left to LU at run time (`codegen/numeric.rs`);
//! - for a chain whose closed forms are too large (long chains with twists that are not
//!   parallel), only the link transforms: the emitted code composes them link by link, as
//!   Khalil and Kleinfinger's generators do, and its cost grows linearly with the joints.

pub mod euler;
pub mod expr;
pub mod kinematics;
pub mod tree;
pub mod task;

use crate::symbolic::budget::Budget;
use crate::derive::kinematics::{Chain, Derived};
use crate::lower::model::Robot;
use crate::derive::task::TaskAnalysis;
use crate::symbolic::matrix::Matrix;
use std::time::Duration;

/// Work one expansion may spend, in monomial products: the gallery's robots need from a few
/// thousand (2R) to about a million (the UR5 with its 6 x 6 determinant).
pub const ALGEBRA_WORK: u64 = 60_000_000;
/// Time one expansion may spend on algebra before it falls back (or, with nothing left to
/// fall back to, stops with an error).
pub const ALGEBRA_TIME: Duration = Duration::from_secs(4);
/// The share of the budget the closed forms of the kinematics may take before the chain is
/// composed link by link instead (work only: see `Budget::attempt`).
const CLOSED_FORM_WORK: u64 = 10_000_000;

/// Everything the generated code is made from.
pub struct Model<'a> {
    pub robot: &'a Robot,
    /// The link transforms and constant frames: always.
    pub chain: Chain,
    /// The closed forms, unless they are too large (then the code composes `chain`).
    pub derived: Option<Derived>,
    /// The declared task's analysis, when it has closed forms.
    pub task: Option<TaskAnalysis>,
    /// For kinematics given as expressions: dJ/dq_u for each variable u (J the base
    /// Jacobian of a transform, the outputs' Jacobian of `forward:`), from which the
    /// second-order methods are built; a chain's come from its joint axes instead.
    pub second: Option<Vec<Matrix>>,
    /// For expressions: every divisor that moves with the configuration (where one vanishes
    /// the kinematics are undefined); listed among a square task's singularities and in the
    /// notes.
    pub divisors: Vec<crate::symbolic::poly::Poly>,
}

/// Derives the model of `robot` within `budget`.
pub fn derive<'a>(robot: &'a Robot, budget: &Budget) -> syn::Result<Model<'a>> {
    if let Some(e) = &robot.expressions {
        return expr::derive(robot, e, budget);
    }
    let chain = Chain::new(robot);
    let derived = budget.attempt(CLOSED_FORM_WORK, |b| Derived::new(robot, &chain, b)).ok();
    if let Some(d) = &derived {
        check_finite(robot, d)?;
    }
    let task = derived.as_ref().and_then(|d| TaskAnalysis::new(robot, d, budget));
    if let (Some(d), Some(t)) = (&derived, &task) {
        check_regular(robot, d, t)?;
    }
    if derived.is_none() {
        check_chain_task(robot)?;
    }
    // What the code generator still does with the model is linear in the chain; a budget
    // already spent here means even the link-by-link form did not fit.
    if budget.is_spent() {
        return Err(too_large(robot, budget));
    }
    Ok(Model { robot, chain, derived, task, second: None, divisors: Vec::new() })
}

/// Rule: Euler-angle task rows need the closed-form rotation (their denominators are
/// polynomials in its entries), which a chain too large for closed forms does not have.
fn check_chain_task(robot: &Robot) -> syn::Result<()> {
    match &robot.task {
        Some(t) if t.rows.iter().any(|&r| r >= 6) => Err(syn::Error::new(
            robot.name.span(),
            format!(
                "Euler-angle task rows need the closed-form rotation, and the closed forms of this {}-joint chain are too large to derive: use the geometric rows `wx, wy, wz` (and `jacobian::transform` at run time)",
                robot.dof()
            ),
        )),
        _ => Ok(()),
    }
}

/// Rule: a square task is not singular everywhere. When its determinant is identically zero
/// (the tool point on the last joint's axis, two rows that no joint can tell apart), every
/// `joint_rates` would be `None`: an error that names the rows and the geometric rows of the
/// same count that would make the task regular.
fn check_regular(robot: &Robot, derived: &Derived, task: &TaskAnalysis) -> syn::Result<()> {
    let (Some(sq), Some(decl)) = (task.square.as_ref(), robot.task.as_ref()) else { return Ok(()) };
    if !sq.det.is_zero() {
        return Ok(());
    }
    let names = |rows: &[usize]| rows.iter().map(|&r| crate::symbol::TASK_ROWS[r]).collect::<Vec<_>>().join(", ");
    let jacobian = match decl.frame {
        crate::check::model::TaskFrame::Base => &derived.jacobian,
        crate::check::model::TaskFrame::Tool => &derived.jacobian_tool,
    };
    let regular: Vec<String> = task::row_sets(decl.rows.len())
        .into_iter()
        .filter(|rows| *rows != decl.rows)
        .filter(|rows| {
            let m: crate::symbolic::matrix::Matrix = rows.iter().map(|&r| jacobian[r].clone()).collect();
            let small = Budget::new(200_000, ALGEBRA_TIME);
            crate::symbolic::matrix::det_factored(&m, &small).is_ok_and(|f| !f.is_zero())
        })
        .take(4)
        .map(|rows| format!("[{}]", names(&rows)))
        .collect();
    let advice = match regular.is_empty() {
        true => format!("no {} geometric rows make a regular task for this arm: move the tool point (`tool:`) off the joint axes, or use fewer rows with `jacobian::redundancy` on `task_jacobian`", decl.rows.len()),
        false => format!("rows that make a regular task: {}; or move the tool point (`tool:`) off the joint axis it lies on", regular.join(", ")),
    };
    Err(syn::Error::new(
        decl.span,
        format!("the task [{}] is singular everywhere: its determinant is identically zero, so `joint_rates` and `inverse` would never return a value; {advice}", names(&decl.rows)),
    ))
}

/// Rule: the closed forms' coefficients are finite. Each cell is, but a product of cells
/// can leave f64's range (two lengths of 1e200); the emitted code would compute inf.
fn check_finite(robot: &Robot, d: &Derived) -> syn::Result<()> {
    let polys = d.pose.r.iter().flatten().chain(&d.pose.p).chain(d.jacobian.iter().flatten()).chain(d.jacobian_tool.iter().flatten());
    let finite = polys.into_iter().all(|p| p.terms().all(|(_, c)| c.is_finite()));
    if finite {
        return Ok(());
    }
    Err(syn::Error::new(robot.name.span(), "a product of the table's numbers leaves the range of f64 (about 1.8e308): write the lengths in a unit that keeps them within about 1e150"))
}

/// The error for a chain that did not fit the budget even link by link: what made it large
/// (its joints, and which rows have twists that are neither 0 nor quarter turns) and advice
/// that fits the input.
fn too_large(robot: &Robot, budget: &Budget) -> syn::Error {
    let odd: Vec<String> = robot
        .links
        .iter()
        .enumerate()
        .filter(|(_, l)| l.alpha.fixed.is_some() || !l.alpha.angle.is_zero())
        .map(|(i, _)| (i + 1).to_string())
        .collect();
    let twists = match odd.len() {
        0 => String::new(),
        _ => format!(", with twists that are not quarter turns in rows {}", odd.join(", ")),
    };
    let advice = match robot.urdf {
        Some(_) => "choose a `tip` nearer the `base`, or use a numeric chain at run time",
        None => "split the table, or use a `jacobian::DhChain` at run time",
    };
    syn::Error::new(
        robot.name.span(),
        format!(
            "the kinematics of this {}-joint chain{twists} are too large to derive: the algebra spent its budget ({} products in at most {} s); {advice}",
            robot.dof(),
            budget.spent(),
            ALGEBRA_TIME.as_secs()
        ),
    )
}

#[cfg(test)]
mod tests {
    use crate::symbolic::budget::Budget;
    use std::time::Duration;

    const TWO_LINK: &str = "pub struct T; convention: modified; params: l1; links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, l1, 0, q2)];";

    /// Found by the property tests: seven joints with five constant angles that are not
    /// quarter turns took minutes of algebra and then hit the old budget. Such angles are now
    /// numbers of the algebra, and the table derives.
    #[test]
    fn seven_joints_with_five_odd_angles_derive() {
        let src = "pub struct R; convention: standard; params: l1, l2, l3; links: [(a, theta, d, alpha), (0, -q1, 0, 270deg), (0, -q2, 0, 360deg), (-1.977, -q3 + 5*pi/2, -1*l1, -10deg), (0, -q4, 1.835, l3 + 0.05), (50, q5, 2*l1 + 0.05, 162deg), (l2 + -0.3, -q6 + 0.5, 0, l3 + 0.05), (308, -q7, 2*l2 + -0.3, -13deg)];";
        assert!(crate::expand(src.parse().unwrap()).is_ok());
    }

    #[test]
    fn a_spent_budget_is_an_error_that_names_the_chain() {
        for budget in [Budget::new(0, Duration::from_secs(60)), Budget::new(u64::MAX, Duration::ZERO)] {
            let err = crate::expand_within(TWO_LINK.parse().unwrap(), &budget).unwrap_err().to_string();
            assert!(err.contains("2-joint chain are too large to derive"), "{err}");
            assert!(err.contains("products"), "{err}");
            assert!(err.contains("DhChain"), "{err}");
        }
        // The budget is a value: the next expansion has its own.
        assert!(crate::expand(TWO_LINK.parse().unwrap()).is_ok());
    }

    /// Found by review: two lengths of 1e200 multiply to inf in the tool-frame Jacobian's
    /// determinant; emitting that literal panicked. Such a task is now the range error, at
    /// the largest length, and a closed form of the kinematics that overflows is an error.
    #[test]
    fn products_beyond_f64_never_panic() {
        let det = "pub struct H; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, 1e200, 0, q2)]; tool: (0, 1e200, 0, 0); task: [vx, vy] in tool;";
        let result = std::panic::catch_unwind(|| crate::expand(det.parse().unwrap()).map(|_| ()).map_err(|e| e.to_string()));
        assert!(result.as_ref().is_ok_and(|r| r.as_ref().is_err_and(|e| e.contains("range of f64"))), "{result:?}");
        let pose = "pub struct P; convention: modified; links: [(alpha, a, d, theta), (0, 1e200, 1e200, q1), (90deg, 1e200, 0, q2)]; tool: (0, 0, 1e200, 0);";
        let result = std::panic::catch_unwind(|| crate::expand(pose.parse().unwrap()).map(|_| ()).map_err(|e| e.to_string()));
        assert!(result.is_ok(), "panicked");
    }

    /// Found by users: lengths whose determinant's coefficients overflow f64 kept rustc busy
    /// forever. Every task kind at 1e150 to 1e308 now expands or is refused with the range
    /// error, quickly (the test's own time is the check that nothing loops).
    #[test]
    fn huge_lengths_expand_or_give_the_range_error_for_every_task_kind() {
        let tasks = ["", "task: [vx] in base;", "task: [vx, vy, vz] in base;", "task: [vx, vy, vz] in tool;", "task: [vx, vy, wz] in base;", "task: [vx, vy, vz, wx, wy, wz] in base;", "task: [vx, vy, vz, roll, pitch, yaw] in base;"];
        for exponent in [150, 200, 250, 300, 308] {
            for task in tasks {
                let big = format!("1e{exponent}");
                let src = format!("pub struct H; convention: modified; links: [(alpha, a, d, theta), (0, 0, {big}, q1), (-90deg, {big}, 0, q2), (0, 0.5, 0, q3), (-90deg, 0.2, {big}, q4), (90deg, 0, 0, q5), (-90deg, 0, 0, q6)]; {task}");
                let start = std::time::Instant::now();
                let result = std::panic::catch_unwind(|| crate::expand(src.parse().unwrap()).map(|_| ()).map_err(|e| e.to_string()));
                let Ok(result) = result else { panic!("panicked: {src}") };
                if let Err(e) = result {
                    assert!(e.contains("range of f64"), "{src}: {e}");
                }
                assert!(start.elapsed() < std::time::Duration::from_secs(8), "{src} took {:?}", start.elapsed());
            }
        }
    }

    /// A 3-row position task whose tool point lies on joint 3's axis can never be inverted:
    /// an error at the task, naming rows that would work.
    #[test]
    fn a_task_singular_everywhere_is_an_error_that_suggests_rows() {
        let src = "pub struct S; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0, q1), (-90deg, 0, 0, q2), (0, 0.4, 0, q3)]; task: [vx, vy, vz] in base;";
        let err = crate::expand(src.parse().unwrap()).unwrap_err().to_string();
        assert!(err.contains("the task [vx, vy, vz] is singular everywhere"), "{err}");
        assert!(err.contains("rows that make a regular task: ["), "{err}");
        // With the tool point off joint 3's axis it is regular.
        let regular = src.replace("task:", "tool: (0, 0.3, 0, 0); task:");
        assert!(crate::expand(regular.parse().unwrap()).is_ok());
    }

    #[test]
    fn euler_rows_on_a_chain_without_closed_forms_are_an_error() {
        let rows: String = (1..=14).map(|i| format!("({}, 0.1, 0.05, q{i}), ", if i % 2 == 0 { "90deg" } else { "-90deg" })).collect();
        let src = format!("pub struct S; convention: modified; links: [(alpha, a, d, theta), {rows}]; task: [vx, vy, vz, roll, pitch, yaw] in base;");
        let err = crate::expand(src.parse().unwrap()).unwrap_err().to_string();
        assert!(err.contains("Euler-angle task rows need the closed-form rotation"), "{err}");
    }

    #[test]
    fn closed_forms_too_large_fall_back_to_the_chain_not_to_an_error() {
        // Enough work for the link transforms but not for a single closed-form product.
        let robot = crate::lower::lower(crate::check::check(&syn::parse_str(TWO_LINK).unwrap()).unwrap());
        let model = super::derive(&robot, &Budget::new(u64::MAX, Duration::from_secs(60))).unwrap();
        assert!(model.derived.is_some());
        let tight = Budget::new(u64::MAX, Duration::from_secs(60));
        let derived = tight.attempt(1, |b| crate::derive::kinematics::Derived::new(&robot, &model.chain, b));
        assert!(derived.is_err());
    }
}
