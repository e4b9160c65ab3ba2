//! The lower stage. In: [`Checked`]. Out: [`Robot`] (`model`), the geometry in the algebra's types (`table` for DH cells,
//! `urdf` for a URDF chain's steps), then the algebra's angles chosen: where consecutive
//! revolute axes are parallel, the later joint's angle of the algebra is the running sum
//! (theta_2 + theta_3 for the PUMA's shoulder and elbow, theta_1 + ... + theta_n for a planar
//! arm), and its link's rotation is the difference of two such sums.
//!
//! Why: R_{0,3} of the PUMA contains Rz(theta_2) Rz(theta_3) = Rz(theta_2 + theta_3). With one
//! angle per joint the algebra expands that into c2*c3 - s2*s3, and a planar chain of n joints
//! into 2^(n-1) products per entry (a 10-joint planar arm never finished). With the sums as
//! angles the same entries are c23 and c12..n, and the normal form stays canonical: the sums
//! are independent variables, related to the joint angles by a unimodular change of basis.
//! The link's cell sin(psi_3 - psi_2) is expanded by the addition formulas, and the product
//! with R_{0,2} reduces back to a single c23 by s^2 + c^2 = 1.

pub mod model;
mod table;
pub mod transform;
pub mod expr;
mod tree;
mod urdf;

use transform::steps_transform;
use crate::check::model::{Checked, Convention, Geometry, JointKind};
use crate::lower::model::{Link, Robot, Step, TrigCell};
use crate::symbolic::poly::Angle;

/// Lowers the checked robot and chooses its algebra's angles (see the module doc).
pub fn lower(checked: Checked) -> Robot {
    let mut robot = in_algebra(checked);
    match (&robot.urdf, robot.convention) {
        // A tree's angles stay each joint's own: its frames are composed link by link.
        _ if robot.tree.is_some() => {}
        // Expressions name their angles' sums themselves.
        _ if robot.expressions.is_some() => {}
        (Some(_), _) => merge_urdf(&mut robot),
        (None, Convention::Standard) => merge_dh(&mut robot, false),
        (None, _) => merge_dh(&mut robot, true),
    }
    if !robot.named_frames.is_empty() || robot.masses.is_some() {
        robot.frames_tree = Some(tree::of_table(&robot));
    }
    robot
}

/// The checked geometry in the algebra's types, each named angle its own angle of the
/// algebra (identity sums).
fn in_algebra(c: Checked) -> Robot {
    let mut angles = Vec::new();
    let mut lowered_tree = None;
    let mut named = Vec::new();
    let mut expressions = None;
    let (links, tool, base, urdf) = match c.geometry {
        Geometry::Table { links, tool, base } => {
            let links: Vec<Link> = links.iter().enumerate().map(|(i, cells)| table::link(cells, c.joints.get(i).map(|j| (i, j)), &mut angles)).collect();
            let tool = tool.iter().map(|part| table::fixed(part, &mut angles)).collect();
            let base = base.iter().map(|part| table::fixed(part, &mut angles)).collect();
            named = c.frames.iter().map(|(name, link, part)| (name.clone(), *link, table::fixed(part, &mut angles))).collect();
            (links, tool, base, None)
        }
        Geometry::Urdf(path) => (Vec::new(), Vec::new(), Vec::new(), Some(urdf::steps(path, &c.joints, &mut angles))),
        Geometry::Tree(path) => {
            lowered_tree = Some(tree::lower(path, &c.joints, &mut angles));
            (Vec::new(), Vec::new(), Vec::new(), None)
        }
        Geometry::Expressions(e) => {
            angles = expr::angles(&c.joints);
            expressions = Some(expr::lower(e, &angles));
            (Vec::new(), Vec::new(), Vec::new(), None)
        }
    };
    number_joint_angles(&mut angles, &c.joints);
    Robot {
        attrs: c.attrs,
        vis: c.vis,
        name: c.name,
        convention: c.convention,
        params: c.params,
        joints: c.joints,
        variables: c.variables,
        bases: Robot::identity_bases(&angles),
        angles,
        links,
        tool,
        base,
        task: c.task,
        outputs: c.outputs,
        limits: c.limits,
        urdf,
        snapped: c.snapped,
        tree: lowered_tree,
        named_frames: named,
        masses: c.masses,
        frames_tree: None,
        expressions,
    }
}

/// Labels the joints' angles with the user's numbers where the joints' names carry distinct
/// ones (a wrist of `q4, q5, q6` prints s5 for q5, `panda_joint2` prints s2), else with
/// their positions in the chain (1, 2, ...), which the description's angle list maps to the
/// names.
fn number_joint_angles(angles: &mut [crate::lower::model::BaseAngle], joints: &[crate::check::model::Joint]) {
    let numbers: Vec<Option<u32>> = joints.iter().map(|j| trailing_number(&j.name.to_string())).collect();
    let mut distinct: Vec<u32> = numbers.iter().flatten().copied().collect();
    distinct.sort_unstable();
    distinct.dedup();
    let usable = distinct.len() == joints.len();
    for a in angles.iter_mut() {
        if let crate::lower::model::AngleSource::Joint { joint, .. } = a.source {
            a.label = match (usable, numbers.get(joint).copied().flatten()) {
                (true, Some(k)) => k.to_string(),
                _ => (joint + 1).to_string(),
            };
        }
    }
}

/// `5` for `q5`, `2` for `panda_joint2`; `None` for a name without a trailing number.
fn trailing_number(name: &str) -> Option<u32> {
    let digits = name.len() - name.trim_end_matches(|c: char| c.is_ascii_digit()).len();
    name.get(name.len() - digits..).filter(|d| !d.is_empty() && d.len() <= 4)?.parse().ok()
}

/// An exact zero twist: the axes before and after it are parallel.
fn is_zero_angle(cell: &TrigCell) -> bool {
    cell.angle.is_zero() && cell.quarter_turns == 0 && cell.fixed.is_none()
}

/// The base angle of a revolute joint's cell, when the cell is a single base angle.
fn joint_base(link: &Link) -> Option<usize> {
    link.theta.angle.as_base()
}

/// Makes base `later` the sum of base `earlier` and its own named angle, and returns the
/// cell angle `later - earlier` that its link now rotates by.
fn merge(robot: &mut Robot, earlier: usize, later: usize) -> Angle {
    let mut terms = robot.bases[earlier].terms.clone();
    terms.extend(robot.bases[later].terms.iter().copied());
    robot.bases[later].terms = terms;
    Angle::from_terms(&[(earlier, -1), (later, 1)])
}

/// DH tables: in the modified convention row i's alpha is the twist before joint i, in the
/// standard one it is the twist after it. Prismatic rows in between keep the axes parallel
/// (their constant theta is a turn about the same axis).
fn merge_dh(robot: &mut Robot, modified: bool) {
    let mut previous: Option<usize> = None;
    for i in 0..robot.links.len() {
        if modified && !is_zero_angle(&robot.links[i].alpha) {
            previous = None;
        }
        let revolute = robot.joints.get(i).map(|j| j.kind == JointKind::Revolute).unwrap_or(false);
        if let (true, Some(base)) = (revolute, joint_base(&robot.links[i])) {
            if let Some(earlier) = previous {
                robot.links[i].theta.angle = merge(robot, earlier, base);
            }
            previous = Some(base);
        }
        if !modified && !is_zero_angle(&robot.links[i].alpha) {
            previous = None;
        }
    }
}

/// URDF chains: a link ends with its joint's turn about z (after the turn C_i onto the
/// axis); two revolute joints are parallel when every constant rotation between their turns
/// multiplies to a turn about z (exactly: quarter turns are exact, so `0 0 1` axes with
/// `rpy="0 0 0.3"` between them qualify).
fn merge_urdf(robot: &mut Robot) {
    let Some(chain) = robot.urdf.as_mut() else { return };
    let mut links = std::mem::take(&mut chain.links);
    let mut previous: Option<usize> = None;
    let mut between: Vec<&Step> = Vec::new();
    let mut merges = Vec::new();
    for (i, steps) in links.iter().enumerate() {
        let turn = match steps.last() {
            Some(Step::Rot(2, cell)) if robot.joints.get(i).map(|j| j.kind == JointKind::Revolute).unwrap_or(false) => cell.angle.as_base(),
            _ => None,
        };
        let Some(base) = turn else {
            between.extend(steps.iter());
            continue;
        };
        between.extend(steps[..steps.len() - 1].iter());
        if let Some(earlier) = previous {
            if is_turn_about_z(&between) {
                merges.push((i, earlier, base));
            }
        }
        previous = Some(base);
        between.clear();
    }
    for (i, earlier, base) in merges {
        let angle = merge(robot, earlier, base);
        if let Some(Step::Rot(2, cell)) = links[i].last_mut() {
            cell.angle = angle;
        }
    }
    if let Some(chain) = robot.urdf.as_mut() {
        chain.links = std::mem::take(&mut links);
    }
}

/// Whether the rotation of these steps is exactly a turn about z.
fn is_turn_about_z(steps: &[&Step]) -> bool {
    let rotations: Vec<Step> = steps
        .iter()
        .filter_map(|s| match s {
            Step::Rot(axis, cell) => Some(Step::Rot(*axis, *cell)),
            Step::Matrix(m) => Some(Step::Matrix(m.clone())),
            Step::Trans(_) => None,
        })
        .collect();
    let r = steps_transform(&rotations).r;
    let is = |i: usize, j: usize, v: i128| r[i][j].as_constant().is_some_and(|c| c == crate::symbolic::number::Number::int(v));
    is(2, 2, 1) && is(0, 2, 0) && is(1, 2, 0) && is(2, 0, 0) && is(2, 1, 0)
}

#[cfg(test)]
mod tests {
    fn lowered(source: &str) -> crate::lower::model::Robot {
        let parsed: crate::parse::ast::RobotInput = syn::parse_str(source).unwrap();
        super::lower(crate::check::check(&parsed).unwrap())
    }

    #[test]
    fn parallel_axes_share_a_running_sum() {
        // PUMA-like: joints 2 and 3 parallel (alpha = 0 before joint 3), joint 4 twisted.
        let r = lowered("pub struct P; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0, q1), (-90deg, 0, 0, q2), (0, 0.4, 0, q3), (-90deg, 0, 0.4, q4)];");
        let sums: Vec<Vec<(usize, i8)>> = r.bases.iter().map(|b| b.terms.clone()).collect();
        assert_eq!(sums, vec![vec![(0, 1)], vec![(1, 1)], vec![(1, 1), (2, 1)], vec![(3, 1)]]);
    }

    #[test]
    fn a_planar_chain_is_one_running_sum_through_prismatic_rows() {
        let r = lowered("pub struct S; convention: standard; links: [(theta, d, a, alpha), (q1, 0, 1, 0), (q2, 0, 1, 0), (0, q3, 0, 0), (q4, 0, 0, 0)];");
        assert_eq!(r.bases[2].terms, vec![(0, 1), (1, 1), (2, 1)]);
    }
}
