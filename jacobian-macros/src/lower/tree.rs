//! A checked tree -> each link's constant transforms as numbers (`model::Tree`), with the
//! frames of a URDF chain (`urdf.rs`): C turns a joint's frame so that its axis is z, and
//! U = C^-1 turns it back, folded into each child's constant transform.

use super::urdf::{align, origin_steps};
use crate::check::model::{Joint, JointKind, Motion, TreePath};
use crate::lower::model::{AngleSource, BaseAngle, Tree, TreeLink};
use crate::lower::transform::steps_transform;
use crate::symbolic::frame::Frame;
use crate::symbolic::poly::Poly;

/// The tree's links; each revolute joint gets a named angle in `angles`, in the joints' order.
pub fn lower(path: TreePath, joints: &[Joint], angles: &mut Vec<BaseAngle>) -> Tree {
    for (index, joint) in joints.iter().enumerate() {
        if joint.kind == JointKind::Revolute {
            angles.push(BaseAngle { label: (index + 1).to_string(), source: AngleSource::Joint { joint: index, sign: 1, offset: Default::default() } });
        }
    }
    let mut links: Vec<TreeLink> = Vec::new();
    for link in path.links {
        let (parent, fixed, joint, unturn) = match &link.parent {
            None => (None, Frame::identity(), None, Frame::identity()),
            Some((parent, origin, motion)) => {
                let mut steps = origin_steps(origin);
                let (joint, c_inv) = match *motion {
                    Motion::Locked => (None, Vec::new()),
                    Motion::Moves { joint, axis } => {
                        let (c, c_inv) = align(axis);
                        steps.extend(c);
                        (Some(joint), c_inv)
                    }
                };
                let fixed = links[*parent].unturn.compose(&steps_transform(&steps));
                (Some(*parent), fixed, joint, steps_transform(&c_inv))
            }
        };
        let com = link.com.map(Poly::constant);
        let turned = [0, 1, 2].map(|a| (0..3).fold(Poly::zero(), |acc, k| &acc + &(&unturn.r[a][k] * &com[k])));
        let com = turned.map(|p| p.as_constant().unwrap_or_default());
        links.push(TreeLink { name: link.name, parent, fixed, joint, unturn, mass: link.mass, com });
    }
    Tree { file: path.file, links, tips: path.tips, floating: path.floating, composed: None, limits: path.limits, joint_names: path.joint_names, outputs: path.outputs }
}

/// A DH table with named frames or masses as a tree: {B}, {0} (the `base:` transform), the
/// link frames {1}..{N} (each `fixed` the row's whole transform, its motion included), and
/// one link per named frame, rigidly attached to its link frame.
pub fn of_table(robot: &crate::lower::model::Robot) -> Tree {
    use crate::lower::transform::{fixed_transform, link_transform};
    let link = |name: String, parent: Option<usize>, fixed: Frame, joint: Option<usize>, mass: (f64, [crate::symbolic::number::Number; 3])| TreeLink { name, parent, fixed, joint, unturn: Frame::identity(), mass: mass.0, com: mass.1 };
    let none = (0.0, [crate::symbolic::number::Number::ZERO; 3]);
    let mut links = vec![link("{B}".into(), None, Frame::identity(), None, none), link("{0}".into(), Some(0), fixed_transform(robot.convention, &robot.base), None, none)];
    for (i, l) in robot.links.iter().enumerate() {
        let mass = robot.masses.as_ref().and_then(|m| m.get(i).copied()).unwrap_or(none);
        links.push(link(format!("{{{}}}", i + 1), Some(i + 1), link_transform(robot.convention, l), Some(i), mass));
    }
    let mut tips = Vec::new();
    for (name, on, part) in &robot.named_frames {
        tips.push((name.clone(), links.len()));
        links.push(link(name.to_string(), Some(on + 1), fixed_transform(robot.convention, std::slice::from_ref(part)), None, none));
    }
    let outputs = crate::check::model::TreeOutputs { frame_poses: true, frame_jacobians: true, center_of_mass: robot.masses.is_some(), com_jacobian: robot.masses.is_some(), gravity_torques: robot.masses.is_some() };
    Tree {
        file: String::new(),
        links,
        tips,
        floating: false,
        composed: Some(robot.convention),
        limits: robot.limits.clone().unwrap_or_default(),
        joint_names: robot.variables.iter().map(|v| v.name.to_string()).collect(),
        outputs,
    }
}
