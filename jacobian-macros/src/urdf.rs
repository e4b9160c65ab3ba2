//! A URDF file -> the same model a DH table gives: joints, base angles and, for each movable
//! joint, its link transform as a product of elementary steps.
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

use crate::model::{AngleSource, BaseAngle, Joint, JointKind, Offset, Step, TrigCell, UrdfChain};
use crate::symbolic::poly::{Atom, Poly, MAX_ANGLES};
use crate::symbolic::number::Number;
use proc_macro2::Span;
use syn::LitStr;

/// `urdf: "robots/panda.urdf", base: "panda_link0", tip: "panda_hand";`
pub struct UrdfInput {
    pub file: LitStr,
    pub base: LitStr,
    pub tip: LitStr,
}

/// Angles this close to a multiple of 90 degrees are taken as exactly that multiple.
const QUARTER_TOLERANCE: f64 = 1e-6;

pub struct Loaded {
    pub joints: Vec<Joint>,
    pub angles: Vec<BaseAngle>,
    pub chain: UrdfChain,
}

struct RawJoint {
    name: String,
    kind: String,
    parent: String,
    child: String,
    /// Read for every joint but reported only for the joints of the requested chain: a bad
    /// number elsewhere in the file does not block this chain.
    geometry: syn::Result<Geometry>,
}

struct Geometry {
    xyz: [Number; 3],
    rpy: [(f64, Number); 3],
    axis: [f64; 3],
    limits: Option<(f64, f64)>,
}

fn error(span: Span, file: &str, message: impl std::fmt::Display) -> syn::Error {
    syn::Error::new(span, format!("in URDF `{file}`: {message}"))
}

fn parse_number(text: &str) -> Option<Number> {
    let t = text.trim();
    let (negative, digits) = match t.strip_prefix('-') {
        Some(rest) => (true, rest),
        None => (false, t.strip_prefix('+').unwrap_or(t)),
    };
    let r = Number::parse_decimal(digits)?;
    Some(if negative { -r } else { r })
}

fn parse_triple(text: Option<&str>, default: [&str; 3]) -> Result<[Number; 3], String> {
    let parts: Vec<&str> = match text {
        Some(t) => t.split_whitespace().collect(),
        None => default.to_vec(),
    };
    if parts.len() != 3 {
        return Err(format!("expected three numbers, found `{}`", text.unwrap_or("")));
    }
    let mut out = [Number::ZERO; 3];
    for (slot, p) in out.iter_mut().zip(&parts) {
        *slot = parse_number(p).ok_or_else(|| format!("malformed number `{p}`: write a decimal number such as `0.333` or `-1.5707963267948966`"))?;
    }
    Ok(out)
}

fn read_joints(doc: &roxmltree::Document, file: &str, span: Span) -> syn::Result<Vec<RawJoint>> {
    let mut out = Vec::new();
    for j in doc.root_element().children().filter(|n| n.has_tag_name("joint")) {
        let name = j.attribute("name").unwrap_or("?").to_string();
        let kind = j.attribute("type").unwrap_or("").to_string();
        let child_attr = |tag: &str| j.children().find(|n| n.has_tag_name(tag)).and_then(|n| n.attribute("link")).map(str::to_string);
        let (Some(parent), Some(child)) = (child_attr("parent"), child_attr("child")) else {
            return Err(error(span, file, format!("<joint name=\"{name}\"> needs <parent link=...> and <child link=...>")));
        };
        let geometry = read_geometry(j, &name, file, span);
        out.push(RawJoint { name, kind, parent, child, geometry });
    }
    Ok(out)
}

fn read_geometry(j: roxmltree::Node, name: &str, file: &str, span: Span) -> syn::Result<Geometry> {
    let origin = j.children().find(|n| n.has_tag_name("origin"));
    let bad = |what: &str, e: String| error(span, file, format!("<joint name=\"{name}\">: {what}: {e}"));
    let xyz = parse_triple(origin.and_then(|o| o.attribute("xyz")), ["0", "0", "0"]).map_err(|e| bad("<origin xyz>", e))?;
    let rpy_exact = parse_triple(origin.and_then(|o| o.attribute("rpy")), ["0", "0", "0"]).map_err(|e| bad("<origin rpy>", e))?;
    let rpy = rpy_exact.map(|r| (r.to_f64(), r));
    let axis_text = j.children().find(|n| n.has_tag_name("axis")).and_then(|a| a.attribute("xyz"));
    // URDF's default axis is x.
    let axis = parse_triple(axis_text, ["1", "0", "0"]).map_err(|e| bad("<axis xyz>", e))?.map(|r| r.to_f64());
    let limit = j.children().find(|n| n.has_tag_name("limit"));
    let limit_value = |attr: &str| limit.and_then(|l| l.attribute(attr)).map(|t| parse_number(t).map(|r| r.to_f64()));
    let limits = match (limit_value("lower"), limit_value("upper")) {
        (Some(Some(lo)), Some(Some(hi))) if lo > hi => {
            return Err(bad("<limit>", format!("lower=\"{lo}\" is above upper=\"{hi}\"; swap them")));
        }
        (Some(Some(lo)), Some(Some(hi))) => Some((lo, hi)),
        (Some(None), _) | (_, Some(None)) => return Err(bad("<limit>", "malformed lower or upper".into())),
        _ => None,
    };
    Ok(Geometry { xyz, rpy, axis, limits })
}

/// The joints from `base` down to `tip`.
fn chain<'a>(joints: &'a [RawJoint], links: &[String], input: &UrdfInput, file: &str) -> syn::Result<Vec<&'a RawJoint>> {
    for lit in [&input.base, &input.tip] {
        let name = lit.value();
        if !links.contains(&name) {
            let hint = crate::symbol::nearest(&name, links.iter().map(String::as_str)).map(|n| format!("; did you mean `{n}`?")).unwrap_or_default();
            return Err(error(lit.span(), file, format!("no <link name=\"{name}\">{hint}")));
        }
    }
    let (base, tip) = (input.base.value(), input.tip.value());
    let mut out: Vec<&RawJoint> = Vec::new();
    let mut current = tip.clone();
    while current != base {
        let j = parent_joint(joints, &current, input, file)?.ok_or_else(|| {
            error(input.tip.span(), file, format!("link `{tip}` is not below `{base}`: going up from it the chain ends at `{current}`, which has no parent joint"))
        })?;
        if out.iter().any(|k| k.child == j.parent) || j.parent == tip {
            return Err(error(input.tip.span(), file, format!("the joints form a loop: going up from `{tip}`, joint `{}` leads back to `{}`; a URDF is a tree", j.name, j.parent)));
        }
        out.push(j);
        current = j.parent.clone();
    }
    // Above the base the file must still be a tree: no loop back into the chain.
    let mut above = base.clone();
    let mut steps = 0;
    while let Some(j) = parent_joint(joints, &above, input, file)? {
        if j.parent == tip || out.iter().any(|k| k.child == j.parent) || steps > joints.len() {
            return Err(error(input.base.span(), file, format!("the joints form a loop through `{base}`: joint `{}` makes `{}` a parent of the base; a URDF is a tree", j.name, j.parent)));
        }
        above = j.parent.clone();
        steps += 1;
    }
    out.reverse();
    Ok(out)
}

/// The joint whose child is `link`, or `None` at the root. Rule: a link has at most one
/// parent joint (a URDF is a tree); two are an error naming both.
fn parent_joint<'a>(joints: &'a [RawJoint], link: &str, input: &UrdfInput, file: &str) -> syn::Result<Option<&'a RawJoint>> {
    let mut parents = joints.iter().filter(|j| j.child == link);
    let first = parents.next();
    if let (Some(a), Some(b)) = (first, parents.next()) {
        return Err(error(input.tip.span(), file, format!("link `{link}` has two parent joints, `{}` and `{}`; a URDF is a tree, so one of them must go", a.name, b.name)));
    }
    Ok(first)
}

/// sin/cos cell of a constant angle: exact quarter turns within [`QUARTER_TOLERANCE`], else
/// the file's number as it is (its sine and cosine are numbers of the algebra).
fn angle_cell(value: f64, exact: Number) -> TrigCell {
    let quarters = value / std::f64::consts::FRAC_PI_2;
    let k = quarters.round();
    if (quarters - k).abs() * std::f64::consts::FRAC_PI_2 < QUARTER_TOLERANCE {
        return TrigCell::quarter((k as i64).rem_euclid(4) as u8);
    }
    TrigCell::constant(exact, Number::ZERO)
}

fn quarter(axis: usize, turns: u8) -> Step {
    Step::Rot(axis, TrigCell::quarter(turns))
}

/// An axis this close (as a unit vector) to a coordinate axis is taken as exactly that axis.
const AXIS_TOLERANCE: f64 = 1e-9;

/// C, which turns z onto the joint axis, and C^-1: exact quarter turns for the coordinate
/// axes, else the rotation about z x u by the angle between them (Rodrigues), as numbers.
/// `None` for a zero or non-finite axis.
fn align(axis: [f64; 3]) -> Option<(Vec<Step>, Vec<Step>)> {
    let norm = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    if !norm.is_finite() || norm < 1e-12 {
        return None;
    }
    let unit = axis.map(|a| a / norm);
    let close = |v: [f64; 3]| (0..3).all(|i| (unit[i] - v[i]).abs() < AXIS_TOLERANCE);
    let (c, inv) = if close([0.0, 0.0, 1.0]) {
        (vec![], vec![])
    } else if close([0.0, 0.0, -1.0]) {
        (vec![quarter(0, 2)], vec![quarter(0, 2)])
    } else if close([1.0, 0.0, 0.0]) {
        (vec![quarter(1, 1)], vec![quarter(1, 3)])
    } else if close([-1.0, 0.0, 0.0]) {
        (vec![quarter(1, 3)], vec![quarter(1, 1)])
    } else if close([0.0, 1.0, 0.0]) {
        (vec![quarter(0, 3)], vec![quarter(0, 1)])
    } else if close([0.0, -1.0, 0.0]) {
        (vec![quarter(0, 1)], vec![quarter(0, 3)])
    } else {
        let m = turn_z_onto(unit);
        let t: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]));
        let number = |m: [[f64; 3]; 3]| m.map(|row| row.map(|x| Number::approx(x, 4.0 * f64::EPSILON)));
        (vec![Step::Matrix(Box::new(number(m)))], vec![Step::Matrix(Box::new(number(t)))])
    };
    Some((c, inv))
}

/// The rotation taking z onto the unit vector `u` (not +-z) about their common normal.
fn turn_z_onto(u: [f64; 3]) -> [[f64; 3]; 3] {
    // k = z x u / |z x u|, cos = u_z, sin = |z x u|; R = I cos + sin [k]x + (1 - cos) k k^T.
    let s = (u[0] * u[0] + u[1] * u[1]).sqrt();
    let (kx, ky, c) = (-u[1] / s, u[0] / s, u[2]);
    [
        [c + (1.0 - c) * kx * kx, (1.0 - c) * kx * ky, s * ky],
        [(1.0 - c) * kx * ky, c + (1.0 - c) * ky * ky, -s * kx],
        [-s * ky, s * kx, c],
    ]
}

/// Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll), skipping identities.
fn origin_steps(j: &Geometry) -> Vec<Step> {
    let mut steps = Vec::new();
    if j.xyz.iter().any(|c| !c.is_zero()) {
        steps.push(Step::Trans(j.xyz.map(Poly::constant)));
    }
    for (axis, index) in [(2, 2), (1, 1), (0, 0)] {
        let (value, exact) = j.rpy[index];
        if value != 0.0 {
            steps.push(Step::Rot(axis, angle_cell(value, exact)));
        }
    }
    steps
}

fn rust_name(name: &str) -> String {
    let mut s: String = name.chars().map(|c| if c.is_ascii_alphanumeric() || c == '_' { c } else { '_' }).collect();
    if s.is_empty() || s.starts_with(|c: char| c.is_ascii_digit()) {
        s.insert(0, 'j');
    }
    s
}

pub fn load(input: &UrdfInput) -> syn::Result<Loaded> {
    let file = input.file.value();
    let span = input.file.span();
    let dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    let path = std::path::Path::new(&dir).join(&file);
    let text = std::fs::read_to_string(&path).map_err(|e| error(span, &file, format!("cannot read `{}`: {e} (the path is relative to the directory of the crate's Cargo.toml)", path.display())))?;
    let doc = roxmltree::Document::parse(&text).map_err(|e| error(span, &file, format!("not well-formed XML: {e}")))?;
    if !doc.root_element().has_tag_name("robot") {
        return Err(error(span, &file, "the root element must be <robot>"));
    }
    let links: Vec<String> = doc.root_element().children().filter(|n| n.has_tag_name("link")).filter_map(|n| n.attribute("name")).map(str::to_string).collect();
    let raw = read_joints(&doc, &file, span)?;
    let path_joints = chain(&raw, &links, input, &file)?;

    let mut joints = Vec::new();
    let mut angles = Vec::new();
    let mut link_steps = Vec::new();
    let mut limits = Vec::new();
    let mut pending: Vec<Step> = Vec::new();
    for j in path_joints {
        let g = j.geometry.as_ref().map_err(Clone::clone)?;
        let kind = match j.kind.as_str() {
            "revolute" | "continuous" => JointKind::Revolute,
            "prismatic" => JointKind::Prismatic,
            "fixed" => {
                pending.extend(origin_steps(g));
                continue;
            }
            other => {
                return Err(error(span, &file, format!("<joint name=\"{}\" type=\"{other}\">: only revolute, continuous, prismatic and fixed joints make a serial chain: choose `base` and `tip` below it, or make it fixed", j.name)));
            }
        };
        let Some((c, c_inv)) = align(g.axis) else {
            return Err(error(span, &file, format!("<joint name=\"{}\">: the axis ({} {} {}) has no direction: write a non-zero vector", j.name, g.axis[0], g.axis[1], g.axis[2])));
        };
        let index = joints.len();
        let mut steps = std::mem::take(&mut pending);
        steps.extend(origin_steps(g));
        steps.extend(c);
        match kind {
            JointKind::Revolute => {
                angles.push(BaseAngle { label: (index + 1).to_string(), source: AngleSource::Joint { joint: index, sign: 1, offset: Offset::default() } });
                steps.push(Step::Rot(2, TrigCell::of_base(angles.len() - 1, 0)));
            }
            JointKind::Prismatic => steps.push(Step::Trans([Poly::zero(), Poly::zero(), Poly::atom(Atom::Slide(index as u16))])),
        }
        pending = c_inv;
        link_steps.push(steps);
        limits.push(if j.kind == "continuous" { None } else { g.limits });
        joints.push(Joint { name: syn::Ident::new(&rust_name(&j.name), span), kind, sign: 1 });
    }
    if joints.is_empty() {
        return Err(error(input.tip.span(), &file, "no movable joint between the base and the tip"));
    }
    if joints.len() > crate::symbol::MAX_JOINTS || angles.len() > MAX_ANGLES {
        return Err(error(span, &file, format!("{} joints and {} angles: the macro supports at most {} joints and {MAX_ANGLES} angles", joints.len(), angles.len(), crate::symbol::MAX_JOINTS)));
    }
    let file = path.to_string_lossy().into_owned();
    Ok(Loaded { joints, angles, chain: UrdfChain { file, links: link_steps, tool: pending, limits } })
}
