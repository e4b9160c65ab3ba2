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
    Tree { file: path.file, links, tips: path.tips, floating: path.floating, limits: path.limits, joint_names: path.joint_names, outputs: path.outputs }
}
