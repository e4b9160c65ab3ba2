//! A URDF file read by the parse stage (`parse/urdf.rs`), checked: the chain from base to
//! tip, the tree, the joints' types, numbers and axes, into a [`UrdfPath`] of plain origins and axes; `lower/urdf.rs` turns that into link
//! transforms as products of elementary steps, the same model a DH table gives.
//!
//! Frames: URDF puts each joint's frame at `<origin xyz rpy>` in its parent link, and the
//! joint moves about (or along) `<axis>` in that frame. Here link frame {i} is joint i's frame
//! turned by a constant rotation C_i so that its z axis is the joint axis (a quarter turn for
//! an axis along x, y or z; for an oblique axis the rotation about z x axis, as numbers);
//! C_i is undone at the start of the next link. So T_{i-1,i} = C_{i-1}^-1 Trans(xyz)
//! Rz(yaw) Ry(pitch) Rx(roll) C_i Rz(q_i) (or Tz(q_i) for a prismatic joint), and the
//! Jacobian's columns are those of the modified convention. Fixed joints are folded into the
//! next link (or the tool). Numbers are read as in a DH table (exact where their digits fit,
//! else the f64 written); angles within 1e-6 rad of a multiple of 90 degrees are taken as
//! that multiple exactly, and only the joints of the requested chain are read strictly.

use crate::check::model::{ConstAngle, Drive, Joint, JointAxis, JointKind, Origin, UrdfPath, UrdfSegment, Variable};
use crate::check::snap::Snap;
use crate::parse::urdf::{error, Document, RawJoint, RawOrigin, UrdfInput, Written};
use proc_macro2::Span;
use syn::LitStr;

/// The joints from `base` down to `tip`.
pub(super) fn chain<'a>(joints: &'a [RawJoint], links: &[String], base: &LitStr, tip_lit: &LitStr, file: &str) -> syn::Result<Vec<&'a RawJoint>> {
    for lit in [base, tip_lit] {
        let name = lit.value();
        if !links.contains(&name) {
            let hint = crate::symbol::nearest(&name, links.iter().map(String::as_str)).map(|n| format!("; did you mean `{n}`?")).unwrap_or_default();
            return Err(error(lit.span(), file, format!("no <link name=\"{name}\">{hint}")));
        }
    }
    let (base_lit, base, tip) = (base, base.value(), tip_lit.value());
    let mut out: Vec<&RawJoint> = Vec::new();
    let mut current = tip.clone();
    while current != base {
        let j = parent_joint(joints, &current, tip_lit, file)?.ok_or_else(|| {
            error(tip_lit.span(), file, format!("link `{tip}` is not below `{base}`: going up from it the chain ends at `{current}`, which has no parent joint"))
        })?;
        if out.iter().any(|k| k.child == j.parent) || j.parent == tip {
            return Err(error(tip_lit.span(), file, format!("the joints form a loop: going up from `{tip}`, joint `{}` leads back to `{}`; a URDF is a tree", j.name, j.parent)));
        }
        out.push(j);
        current = j.parent.clone();
    }
    // Above the base the file must still be a tree: no loop back into the chain.
    let mut above = base.clone();
    let mut steps = 0;
    while let Some(j) = parent_joint(joints, &above, base_lit, file)? {
        if j.parent == tip || out.iter().any(|k| k.child == j.parent) || steps > joints.len() {
            return Err(error(base_lit.span(), file, format!("the joints form a loop through `{base}`: joint `{}` makes `{}` a parent of the base; a URDF is a tree", j.name, j.parent)));
        }
        above = j.parent.clone();
        steps += 1;
    }
    out.reverse();
    Ok(out)
}

/// The joint whose child is `link`, or `None` at the root. Rule: a link has at most one
/// parent joint (a URDF is a tree); two are an error naming both, at `at`.
pub(super) fn parent_joint<'a>(joints: &'a [RawJoint], link: &str, at: &LitStr, file: &str) -> syn::Result<Option<&'a RawJoint>> {
    let mut parents = joints.iter().filter(|j| j.child == link);
    let first = parents.next();
    if let (Some(a), Some(b)) = (first, parents.next()) {
        return Err(error(at.span(), file, format!("link `{link}` has two parent joints, `{}` and `{}`; a URDF is a tree, so one of them must go", a.name, b.name)));
    }
    Ok(first)
}

/// An axis as a unit vector, a coordinate axis where it is within rounding of one (`snap.rs`);
/// `None` for a zero or non-finite one.
pub(super) fn joint_axis(joint: &str, written: [Written; 3], snap: Snap, snapped: &mut Vec<String>) -> Option<JointAxis> {
    // Scaled by its largest component first, so that `1e308 1e308 0` is a direction too.
    let largest = written.iter().map(|w| w.value.to_f64().abs()).fold(0.0_f64, f64::max);
    if !largest.is_finite() || largest < 1e-12 {
        return None;
    }
    let axis = written.map(|w| w.value.to_f64() / largest);
    let norm = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    let unit = axis.map(|a| a / norm);
    let Some((axis_index, negative)) = snap.coordinate_axis(unit, written.map(|w| w.unit / largest / norm)) else {
        return Some(JointAxis::Oblique(unit));
    };
    let exact = (0..3).all(|i| i == axis_index || written[i].value.is_zero());
    if !exact {
        let text = written.map(|w| w.value.to_string()).join(" ");
        let name = format!("{}{}", if negative { "-" } else { "" }, ["x", "y", "z"][axis_index]);
        snapped.push(format!("joint `{joint}`: axis ({text}) as {name}"));
    }
    Some(JointAxis::Coordinate { axis: axis_index, negative })
}

/// An origin with its rpy angles through the snapping rule.
pub(super) fn origin(joint: &str, raw: &RawOrigin, snap: Snap, snapped: &mut Vec<String>) -> Origin {
    let rpy = std::array::from_fn(|i| {
        let w = raw.rpy[i];
        let radians = w.value.to_f64();
        match snap.quarter_turns(radians, w.unit) {
            Some(k) => {
                if !crate::check::snap::is_f64_quarter_turn(radians) {
                    snapped.push(format!("joint `{joint}`: rpy {} {} as {}", ["roll", "pitch", "yaw"][i], w.value, quarter_text(radians)));
                }
                ConstAngle::Quarter(k)
            }
            None => ConstAngle::Radians(w.value),
        }
    });
    Origin { xyz: raw.xyz, rpy }
}

/// `pi/2`, `-pi`, `0`: the multiple of 90 degrees nearest `radians`, as text.
pub fn quarter_text(radians: f64) -> &'static str {
    match (radians / std::f64::consts::FRAC_PI_2).round() as i64 {
        0 => "0",
        1 => "pi/2",
        -1 => "-pi/2",
        2 => "pi",
        -2 => "-pi",
        3 => "3*pi/2",
        -3 => "-3*pi/2",
        _ => "a multiple of pi/2",
    }
}

/// A joint's name as an identifier for the docs and `SYMBOLIC`: the name itself when it is a
/// Rust identifier (`panda_joint1`, `関節1`), else with `_` for each character that cannot be
/// in one (`joint-2` is `joint_2`) and a leading `j` before a digit.
pub(super) fn rust_name(name: &str) -> String {
    if syn::parse_str::<syn::Ident>(name).is_ok() {
        return name.to_string();
    }
    let mut s: String = name.chars().map(|c| if c.is_alphanumeric() || c == '_' { c } else { '_' }).collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'j');
    }
    if syn::parse_str::<syn::Ident>(&s).is_err() {
        // A keyword (`type`) or a character no identifier may hold: keep it apart.
        s.insert(0, 'j');
        s = s.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' }).collect();
    }
    s
}

/// Rule: the names the methods' variables and joints are written with are distinct.
/// `joint-2` and `joint_2` -> "would both be written `joint_2`".
pub(super) fn check_distinct_names<'a>(names: impl IntoIterator<Item = &'a str>, span: Span, file: &str) -> syn::Result<()> {
    let mut seen: Vec<(&str, String)> = Vec::new();
    for name in names {
        let written = rust_name(name);
        if let Some((other, _)) = seen.iter().find(|(n, w)| *w == written && *n != name) {
            return Err(error(span, file, format!("joints `{other}` and `{name}` would both be written `{written}` (a name that is not a Rust identifier is written with `_` for each character an identifier cannot hold): rename one of them")));
        }
        seen.push((name, written));
    }
    Ok(())
}

/// Rule: a URDF's links and joints each have a name of their own. Two `<link name="arm">`
/// -> "two links named `arm`".
pub(super) fn check_unique(doc: &Document, span: Span, file: &str) -> syn::Result<()> {
    let twice = |names: &[&str]| names.iter().enumerate().find(|(i, n)| names[..*i].contains(n)).map(|(_, n)| n.to_string());
    let links: Vec<&str> = doc.links.iter().map(String::as_str).collect();
    if let Some(name) = twice(&links) {
        return Err(error(span, file, format!("two <link name=\"{name}\">: every link of a URDF has a name of its own")));
    }
    let joints: Vec<&str> = doc.joints.iter().map(|j| j.name.as_str()).collect();
    if let Some(name) = twice(&joints) {
        return Err(error(span, file, format!("two <joint name=\"{name}\">: every joint of a URDF has a name of its own")));
    }
    Ok(())
}

/// Rule: a mimic joint's own limits hold wherever its leader's allow it to go: the image of
/// the leader's range under `multiplier * q + offset` lies within the mimic's `<limit>`.
pub(super) fn check_mimic_limits(mimic: &RawJoint, leader: &RawJoint, multiplier: f64, offset: f64, span: Span, file: &str) -> syn::Result<()> {
    let limits = |j: &RawJoint| if j.kind == "continuous" { None } else { j.geometry.as_ref().ok().and_then(|g| g.limits) };
    let (Some((lo, hi)), Some((leader_lo, leader_hi))) = (limits(mimic), limits(leader)) else { return Ok(()) };
    let (a, b) = (multiplier * leader_lo + offset, multiplier * leader_hi + offset);
    let (from, to) = (a.min(b), a.max(b));
    let slack = 1e-9 * (1.0 + lo.abs().max(hi.abs()));
    if from < lo - slack || to > hi + slack {
        return Err(error(span, file, format!("<joint name=\"{}\">: its <limit> [{lo}, {hi}] does not hold where its leader `{}` can take it: {multiplier} * [{leader_lo}, {leader_hi}] + {offset} = [{from}, {to}]; widen the mimic's limits or narrow the leader's", mimic.name, leader.name)));
    }
    Ok(())
}

/// The check stage's part: the chain from `base` to `tip` (a path in a tree), its movable
/// joints and their geometry, fixed joints folded into the next movable one (or the tip),
/// and the methods' variables: one per movable joint, except that a `<mimic>` joint moves
/// with its leader's (the leader's own when it is on the chain, else one named after the
/// leader, at the first of its mimics).
pub fn check(input: &UrdfInput, tip: &LitStr, snap: Snap) -> syn::Result<(Vec<Joint>, Vec<Variable>, UrdfPath)> {
    let doc = input.document.as_ref().map_err(Clone::clone)?;
    let file = input.file.value();
    let span = input.file.span();
    check_unique(doc, span, &file)?;
    let path_joints = chain(&doc.joints, &doc.links, &input.base, tip, &file)?;
    let mut movable: Vec<(&RawJoint, JointKind)> = Vec::new();
    let mut segments = Vec::new();
    let mut fixed: Vec<Origin> = Vec::new();
    let mut snapped = Vec::new();
    for j in path_joints {
        let g = j.geometry.as_ref().map_err(Clone::clone)?;
        let placed = origin(&j.name, &g.origin, snap, &mut snapped);
        let Some(kind) = joint_kind(j, span, &file)? else {
            fixed.push(placed);
            continue;
        };
        let Some(axis) = joint_axis(&j.name, g.axis, snap, &mut snapped) else {
            let text = g.axis.map(|w| w.value.to_string()).join(" ");
            return Err(error(span, &file, format!("<joint name=\"{}\">: the axis ({text}) has no direction: write a non-zero vector", j.name)));
        };
        segments.push(UrdfSegment { fixed: std::mem::take(&mut fixed), origin: placed, axis });
        movable.push((j, kind));
    }
    if movable.is_empty() {
        return Err(error(tip.span(), &file, "no movable joint between the base and the tip"));
    }
    if movable.len() > crate::symbol::MAX_JOINTS {
        return Err(error(span, &file, format!("{} joints: the macro supports at most {}", movable.len(), crate::symbol::MAX_JOINTS)));
    }
    let (joints, variables, limits) = drives(doc, &movable, span, &file)?;
    Ok((joints, variables, UrdfPath { file: doc.path.clone(), segments, tail: fixed, limits, snapped }))
}

/// The methods' variables and the chain's movable joints, counted without checking the
/// joints' numbers or the rules on them: the shape of the stub emitted on bad input, so that
/// a mistake in the file leaves the robot's API in place.
pub fn size(input: &UrdfInput) -> Option<(usize, usize)> {
    let doc = input.document.as_ref().ok()?;
    let movable: Vec<&RawJoint> = chain(&doc.joints, &doc.links, &input.base, input.tip.as_ref()?, "").ok()?.into_iter().filter(|j| j.kind != "fixed").collect();
    Some((variable_count(&movable), movable.len()))
}

/// How many variables move `movable`: one per joint, but a mimic joint moves with its
/// leader's (counted once, and only if the leader is not itself among them).
pub(super) fn variable_count(movable: &[&RawJoint]) -> usize {
    let mut owners: Vec<&str> = Vec::new();
    for j in movable {
        let name = match j.mimic.as_ref().and_then(|m| m.as_ref().ok()) {
            None => j.name.as_str(),
            Some(m) if movable.iter().any(|k| k.name == m.leader) => continue,
            Some(m) => m.leader.as_str(),
        };
        if !owners.contains(&name) {
            owners.push(name);
        }
    }
    owners.len()
}

/// Rule: a chain's joints are revolute, continuous, prismatic or fixed (`None`).
pub(super) fn joint_kind(j: &RawJoint, span: Span, file: &str) -> syn::Result<Option<JointKind>> {
    match j.kind.as_str() {
        "revolute" | "continuous" => Ok(Some(JointKind::Revolute)),
        "prismatic" => Ok(Some(JointKind::Prismatic)),
        "fixed" => Ok(None),
        other => Err(error(span, file, format!("<joint name=\"{}\" type=\"{other}\">: only revolute, continuous, prismatic and fixed joints make a serial chain: choose `base` and `tip` below it, or make it fixed", j.name))),
    }
}

/// A joint's (lower, upper) position limits, if the file gives them.
type Limits = Option<(f64, f64)>;

/// The joints' drives, the variables and each variable's limits. Rule: a mimic joint's
/// leader is a movable joint of the file that is not itself a mimic joint.
pub(super) fn drives(doc: &Document, movable: &[(&RawJoint, JointKind)], span: Span, file: &str) -> syn::Result<(Vec<Joint>, Vec<Variable>, Vec<Limits>)> {
    // The joints whose variables these are, in order.
    let mut owners: Vec<(&RawJoint, JointKind)> = Vec::new();
    let mut leaders = Vec::new();
    for &(j, kind) in movable {
        let Some(mimic) = &j.mimic else {
            owners.push((j, kind));
            leaders.push(None);
            continue;
        };
        let mimic = mimic.as_ref().map_err(Clone::clone)?;
        let leader = doc.joints.iter().find(|l| l.name == mimic.leader).ok_or_else(|| {
            let hint = crate::symbol::nearest(&mimic.leader, doc.joints.iter().map(|k| k.name.as_str())).map(|n| format!("; did you mean `{n}`?")).unwrap_or_default();
            error(span, file, format!("<joint name=\"{}\">: <mimic joint=\"{}\">: no joint of that name{hint}", j.name, mimic.leader))
        })?;
        let leader_kind = joint_kind(leader, span, file)?.ok_or_else(|| error(span, file, format!("<joint name=\"{}\">: it mimics `{}`, a fixed joint: a leader moves", j.name, leader.name)))?;
        if leader.name == j.name {
            return Err(error(span, file, format!("<joint name=\"{}\">: it mimics itself: name another joint as the leader in <mimic joint=...>, or remove the <mimic>", j.name)));
        }
        if leader.mimic.is_some() {
            return Err(error(span, file, format!("<joint name=\"{}\">: it mimics `{}`, which mimics another joint: name that joint as the leader (with the multipliers and offsets combined)", j.name, leader.name)));
        }
        let on_chain = movable.iter().any(|(m, _)| m.name == leader.name);
        if !on_chain && !owners.iter().any(|(o, _)| o.name == leader.name) {
            owners.push((leader, leader_kind));
        }
        check_mimic_limits(j, leader, mimic.multiplier.to_f64(), mimic.offset.to_f64(), span, file)?;
        leaders.push(Some((leader, mimic)));
    }
    check_distinct_names(owners.iter().map(|(o, _)| o.name.as_str()).chain(movable.iter().map(|(j, _)| j.name.as_str())), span, file)?;
    let variable_of = |name: &str| owners.iter().position(|(o, _)| o.name == name).unwrap_or(0);
    let mut joints = Vec::new();
    for (&(j, kind), leader) in movable.iter().zip(leaders) {
        let drive = match leader {
            None => Drive::own(variable_of(&j.name)),
            Some((leader, mimic)) => Drive { variable: variable_of(&leader.name), multiplier: mimic.multiplier, offset: mimic.offset },
        };
        joints.push(Joint { name: syn::Ident::new(&rust_name(&j.name), span), kind, sign: 1, drive });
    }
    let variables = owners.iter().map(|(o, kind)| Variable { name: syn::Ident::new(&rust_name(&o.name), span), kind: *kind }).collect();
    let limits = owners.iter().map(|(o, _)| if o.kind == "continuous" { None } else { o.geometry.as_ref().ok().and_then(|g| g.limits) }).collect();
    Ok((joints, variables, limits))
}
