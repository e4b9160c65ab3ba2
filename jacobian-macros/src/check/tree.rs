//! A URDF read as a tree (`tips:`), checked: every link below `base`, the joints on the
//! tips' paths (the variables), every other joint locked at zero, and each link's mass.
//!
//! The frames are those of a URDF chain (`urdf.rs`). The variables are the movable joints on
//! the union of the tips' paths from `base`, depth first with children in the file's order
//! (the order Pinocchio and most URDF consumers give them), a `<mimic>` joint moving with its
//! leader's as in a chain. A joint off every path is locked at zero, and its links still count
//! for the mass. With a fixed base, the links rigidly attached to it (no variable between
//! them and the base) carry no joint's load and are not counted, as in Pinocchio's fixed-base
//! models; with a floating base every link counts.

use super::urdf::{chain, check_unique, drives, joint_axis, joint_kind, origin, rust_name};
use crate::check::model::{Joint, JointKind, Motion, Origin, TreeLink, TreeOutputs, TreePath, Variable};
use crate::check::snap::Snap;
use crate::parse::ast::TipsInput;
use crate::parse::urdf::{error, Document, RawJoint, UrdfInput};
use crate::symbol;
use crate::symbolic::number::Number;
use proc_macro2::Span;
use syn::Ident;

/// The check stage's part for a tree: `Err` with every mistake of the tips (each at its own
/// name or link), else the first one of the file.
pub fn check(input: &UrdfInput, tips: &TipsInput, floating: bool, generate: Option<&[Ident]>, snap: Snap) -> syn::Result<(Vec<Joint>, Vec<Variable>, TreePath)> {
    let doc = input.document.as_ref().map_err(Clone::clone)?;
    let file = input.file.value();
    let span = input.file.span();
    check_unique(doc, span, &file)?;
    let paths = tip_paths(doc, input, tips, &file)?;
    let on_path: Vec<&str> = paths.iter().flatten().map(|j| j.name.as_str()).collect();
    let outputs = outputs(generate)?;
    let below = subtree(doc, input, &file)?;
    let mut links: Vec<TreeLink> = Vec::new();
    let mut movable: Vec<(&RawJoint, JointKind)> = Vec::new();
    let mut snapped = Vec::new();
    for (link, joint) in &below {
        let parent = match joint {
            None => None,
            Some(j) => {
                let parent = links.iter().position(|l| l.name == j.parent).unwrap_or(0);
                let on = on_path.contains(&j.name.as_str());
                Some((parent, placed(j, on, outputs.mass(), snap, &mut snapped)?, moves(j, on, movable.len(), snap, &mut snapped, span, &file)?))
            }
        };
        if let (Some(j), Some((_, _, Motion::Moves { .. }))) = (joint, &parent) {
            movable.push((j, joint_kind(j, span, &file)?.unwrap_or(JointKind::Revolute)));
        }
        links.push(TreeLink { name: link.to_string(), parent, mass: 0.0, com: [Number::ZERO; 3] });
    }
    if movable.is_empty() {
        return Err(error(tips.bracket_span, &file, format!("no movable joint between `{}` and the tips", input.base.value())));
    }
    if movable.len() > symbol::MAX_TREE_JOINTS {
        return Err(error(tips.bracket_span, &file, format!("the tips' paths move {} joints: the macro supports trees of at most {} (name fewer tips, or split the robot)", movable.len(), symbol::MAX_TREE_JOINTS)));
    }
    let (joints, variables, limits) = drives(doc, &movable, span, &file)?;
    let mut outputs = outputs;
    if outputs.mass() {
        masses(doc, &mut links, floating)?;
        if links.iter().all(|l| l.mass == 0.0) && generate.is_none() {
            // Without `generate:`, a file without masses has no mass properties.
            outputs.center_of_mass = false;
            outputs.com_jacobian = false;
            outputs.gravity_torques = false;
        } else if links.iter().all(|l| l.mass == 0.0) {
            let counted = if floating { "below" } else { "moved by the joints below" };
            let at = generate.and_then(|g| g.iter().find(|i| [symbol::CENTER_OF_MASS, symbol::COM_JACOBIAN, symbol::GRAVITY_TORQUES].contains(&i.to_string().as_str()))).map_or(span, |i| i.span());
            return Err(error(at, &file, format!("the mass properties need the links' masses, and no link {counted} `{}` has an <inertial> with a mass: add them to the file, or leave `center_of_mass`, `com_jacobian` and `gravity_torques` out of `generate:`", input.base.value())));
        }
    }
    let tips = tips.tips.iter().zip(&paths).map(|((name, lit), _)| (name.clone(), links.iter().position(|l| l.name == lit.value()).unwrap_or(0))).collect();
    let joint_names = variables.iter().map(|v| doc.joints.iter().find(|j| v.name == rust_name(&j.name)).map_or_else(|| v.name.to_string(), |j| j.name.clone())).collect();
    Ok((joints, variables, TreePath { file: doc.path.clone(), links, tips, floating, limits, joint_names, snapped, outputs }))
}

/// Each tip's path from the base. Rules: at least one tip and at most [`symbol::MAX_TIPS`];
/// each frame's name is its own (`fl` twice is an error at the second); each tip is a link
/// below the base (the chain's rules, at the tip's string).
fn tip_paths<'a>(doc: &'a Document, input: &UrdfInput, tips: &TipsInput, file: &str) -> syn::Result<Vec<Vec<&'a RawJoint>>> {
    if tips.tips.is_empty() {
        return Err(error(tips.bracket_span, file, "name at least one frame, as in `tips: [hand = \"tool0\"];`"));
    }
    if tips.tips.len() > symbol::MAX_TIPS {
        return Err(error(tips.bracket_span, file, format!("{} tips: the macro supports at most {}", tips.tips.len(), symbol::MAX_TIPS)));
    }
    let mut cx = crate::check::Ctxt::default();
    let mut paths = Vec::new();
    for (k, (name, lit)) in tips.tips.iter().enumerate() {
        if tips.tips[..k].iter().any(|(n, _)| n == name) {
            cx.error(name.span(), format!("two frames named `{name}`: give each tip a name of its own"));
        }
        match chain(&doc.joints, &doc.links, &input.base, lit, file) {
            Ok(path) => paths.push(path),
            Err(e) => cx.push(e),
        }
    }
    cx.finish()?;
    Ok(paths)
}

/// The base and every link below it, depth first with children in the file's order, each
/// with the joint from its parent. Rule: a link has one parent joint, and no joint leads back
/// up (a URDF is a tree).
fn subtree<'a>(doc: &'a Document, input: &UrdfInput, file: &str) -> syn::Result<Vec<(&'a str, Option<&'a RawJoint>)>> {
    let base = input.base.value();
    let Some(base) = doc.links.iter().find(|l| **l == base) else {
        let hint = symbol::nearest(&base, doc.links.iter().map(String::as_str)).map(|n| format!("; did you mean `{n}`?")).unwrap_or_default();
        return Err(error(input.base.span(), file, format!("no <link name=\"{base}\">{hint}")));
    };
    let mut out: Vec<(&str, Option<&RawJoint>)> = Vec::new();
    let mut stack: Vec<(&str, Option<&RawJoint>)> = vec![(base.as_str(), None)];
    while let Some((link, joint)) = stack.pop() {
        if out.iter().any(|(l, _)| *l == link) {
            let j = joint.map_or("?", |j| j.name.as_str());
            return Err(error(input.base.span(), file, format!("link `{link}` is reached twice below `{base}` (again through joint `{j}`): a URDF is a tree, so each link has one parent joint")));
        }
        out.push((link, joint));
        let children: Vec<&RawJoint> = doc.joints.iter().filter(|j| j.parent == link).collect();
        stack.extend(children.into_iter().rev().map(|j| (j.child.as_str(), Some(j))));
    }
    Ok(out)
}

/// A joint's `<origin>`. Rule: its numbers read, for a joint on a tip's path, or below the
/// base at all when the mass properties are wanted (its links are then counted).
fn placed(j: &RawJoint, on_path: bool, mass: bool, snap: Snap, snapped: &mut Vec<String>) -> syn::Result<Origin> {
    match &j.geometry {
        Ok(g) => Ok(origin(&j.name, &g.origin, snap, snapped)),
        Err(e) if on_path || mass => Err(e.clone()),
        // Nothing of it is used.
        Err(_) => Ok(Origin { xyz: [Number::ZERO; 3], rpy: [crate::check::model::ConstAngle::Quarter(0); 3] }),
    }
}

/// How a joint moves: a movable joint on a tip's path is the next joint of the tree (its axis
/// checked), everything else is locked.
fn moves(j: &RawJoint, on_path: bool, next: usize, snap: Snap, snapped: &mut Vec<String>, span: Span, file: &str) -> syn::Result<Motion> {
    if !on_path || joint_kind(j, span, file)?.is_none() {
        return Ok(Motion::Locked);
    }
    let g = j.geometry.as_ref().map_err(Clone::clone)?;
    let Some(axis) = joint_axis(&j.name, g.axis, snap, snapped) else {
        let text = g.axis.map(|w| w.value.to_string()).join(" ");
        return Err(error(span, file, format!("<joint name=\"{}\">: the axis ({text}) has no direction: write a non-zero vector", j.name)));
    };
    Ok(Motion::Moves { joint: next, axis })
}

/// Each link's mass and centre from its `<inertial>` (the rules on them: `parse/urdf.rs`);
/// with a fixed base, links without a variable between them and the base count zero.
fn masses(doc: &Document, links: &mut [TreeLink], floating: bool) -> syn::Result<()> {
    let mut moving = vec![floating; links.len()];
    for i in 0..links.len() {
        if let Some((parent, _, motion)) = &links[i].parent {
            moving[i] = moving[*parent] || matches!(motion, Motion::Moves { .. });
        }
        let Some(index) = doc.links.iter().position(|l| *l == links[i].name) else { continue };
        let Some(inertial) = doc.inertials.get(index).and_then(Option::as_ref) else { continue };
        let inertial = inertial.as_ref().map_err(Clone::clone)?;
        if moving[i] {
            links[i].mass = inertial.mass;
            links[i].com = inertial.xyz;
        }
    }
    Ok(())
}

/// Which optional methods `generate:` names. Rule: only a tree's (`frame_poses`,
/// `frame_jacobians`, `center_of_mass`, `com_jacobian`, `gravity_torques`), each once.
fn outputs(generate: Option<&[Ident]>) -> syn::Result<TreeOutputs> {
    let Some(items) = generate else { return Ok(TreeOutputs::ALL) };
    let mut out = TreeOutputs { frame_poses: false, frame_jacobians: false, center_of_mass: false, com_jacobian: false, gravity_torques: false };
    let mut cx = crate::check::Ctxt::default();
    let mut seen: Vec<String> = Vec::new();
    for item in items {
        let name = item.to_string();
        if seen.contains(&name) {
            cx.error(item.span(), format!("`{name}` is named twice in `generate`: remove this `{name}`"));
            continue;
        }
        seen.push(name.clone());
        match name.as_str() {
            symbol::FRAME_POSES => out.frame_poses = true,
            symbol::FRAME_JACOBIANS => out.frame_jacobians = true,
            symbol::CENTER_OF_MASS => out.center_of_mass = true,
            symbol::COM_JACOBIAN => out.com_jacobian = true,
            symbol::GRAVITY_TORQUES => out.gravity_torques = true,
            _ => {
                let hint = symbol::nearest(&name, symbol::TREE_OUTPUTS).map(|k| format!("did you mean `{k}`? ")).unwrap_or_default();
                let list = symbol::TREE_OUTPUTS.map(|k| format!("`{k}`")).join(", ");
                cx.error(item.span(), format!("unknown method `{name}` in `generate` of a tree: {hint}its optional methods are {list}"));
            }
        }
    }
    cx.finish()?;
    Ok(out)
}

/// The variables of a tree and its frames, counted without checking the joints' numbers:
/// the shape of the stub emitted on bad input.
pub fn size(input: &UrdfInput, tips: &TipsInput) -> Option<usize> {
    let doc = input.document.as_ref().ok()?;
    let mut movable: Vec<&RawJoint> = Vec::new();
    // A tip in error (the error being reported) adds no joints; the others keep their API.
    for (_, lit) in &tips.tips {
        for j in chain(&doc.joints, &doc.links, &input.base, lit, "").unwrap_or_default() {
            if j.kind != "fixed" && !movable.iter().any(|m| m.name == j.name) {
                movable.push(j);
            }
        }
    }
    Some(super::urdf::variable_count(&movable))
}
