//! A URDF file, read: the file the input names, its XML, and its links and joints as
//! written ([`Document`]). Reading is the parse stage's part, so that checking (the chain from
//! base to tip, the tree, the joints' types, numbers and axes: `check/urdf.rs`) is pure.
//! Every joint's numbers are read here but reported only for the joints of the requested
//! chain (a bad number elsewhere in the file does not block this chain).

use crate::symbolic::number::Number;
use proc_macro2::Span;
use syn::LitStr;

/// `urdf: "robots/panda.urdf", base: "panda_link0", tip: "panda_hand";` (a chain), or without
/// `tip` (a tree, whose frames the `tips:` entry names).
pub struct UrdfInput {
    pub file: LitStr,
    pub base: LitStr,
    pub tip: Option<LitStr>,
    /// The file as read by the parse stage, or why it could not be.
    pub document: syn::Result<Document>,
}

/// A URDF file's links and joints, as written.
pub struct Document {
    /// The file's absolute path.
    pub path: String,
    pub links: Vec<String>,
    /// Each link's `<inertial>` (beside `links`), read likewise: reported only where used.
    pub inertials: Vec<Option<syn::Result<RawInertial>>>,
    pub joints: Vec<RawJoint>,
}

/// A link's `<inertial>`: its `<mass value>` and the centre of mass, `<origin xyz>` in the
/// link's frame (the inertia tensor does not enter kinematics or gravity).
pub struct RawInertial {
    pub mass: f64,
    pub xyz: [Number; 3],
}

pub struct RawJoint {
    pub name: String,
    pub kind: String,
    pub parent: String,
    pub child: String,
    /// Read for every joint but reported only for the joints of the requested chain: a bad
    /// number elsewhere in the file does not block this chain.
    pub geometry: syn::Result<Geometry>,
    /// `<mimic joint multiplier offset>`, read likewise.
    pub mimic: Option<syn::Result<RawMimic>>,
}

/// A mimic joint moves as `multiplier * q_leader + offset`.
pub struct RawMimic {
    pub leader: String,
    pub multiplier: Number,
    pub offset: Number,
}

pub struct Geometry {
    pub origin: RawOrigin,
    pub axis: [Written; 3],
    pub limits: Option<(f64, f64)>,
}

/// A number as the file writes it: its value (exact where its digits fit) and the place of
/// its last written digit (1e-4 for `1.5708`), which says how precisely it was written.
#[derive(Clone, Copy, Debug)]
pub struct Written {
    pub value: Number,
    pub unit: f64,
}

/// A URDF joint's `<origin>` as written.
#[derive(Clone)]
pub struct RawOrigin {
    pub xyz: [Number; 3],
    pub rpy: [Written; 3],
}

pub fn error(span: Span, file: &str, message: impl std::fmt::Display) -> syn::Error {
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

fn parse_triple(text: Option<&str>, default: [&str; 3]) -> Result<[Written; 3], String> {
    let parts: Vec<&str> = match text {
        Some(t) => t.split_whitespace().collect(),
        None => default.to_vec(),
    };
    if parts.len() != 3 {
        return Err(format!("expected three numbers, found `{}`", text.unwrap_or("")));
    }
    let mut out = [Written { value: Number::ZERO, unit: 1.0 }; 3];
    for (slot, p) in out.iter_mut().zip(&parts) {
        let value = parse_number(p).ok_or_else(|| format!("malformed number `{p}`: write a decimal number such as `0.333` or `-1.5707963267948966`"))?;
        *slot = Written { value, unit: super::last_digit_unit(p) };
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
        let mimic = j.children().find(|n| n.has_tag_name("mimic")).map(|m| read_mimic(m, &name, file, span));
        out.push(RawJoint { name, kind, parent, child, geometry, mimic });
    }
    Ok(out)
}

fn read_mimic(m: roxmltree::Node, name: &str, file: &str, span: Span) -> syn::Result<RawMimic> {
    let bad = |e: String| error(span, file, format!("<joint name=\"{name}\">: <mimic>: {e}"));
    let leader = m.attribute("joint").ok_or_else(|| bad("no `joint` attribute naming the joint it follows".into()))?.to_string();
    let number = |attr: &str, default: Number| match m.attribute(attr) {
        None => Ok(default),
        Some(t) => parse_number(t).ok_or_else(|| bad(format!("malformed {attr}=\"{t}\""))),
    };
    Ok(RawMimic { leader, multiplier: number("multiplier", Number::ONE)?, offset: number("offset", Number::ZERO)? })
}

fn read_geometry(j: roxmltree::Node, name: &str, file: &str, span: Span) -> syn::Result<Geometry> {
    let origin = j.children().find(|n| n.has_tag_name("origin"));
    let bad = |what: &str, e: String| error(span, file, format!("<joint name=\"{name}\">: {what}: {e}"));
    let xyz = parse_triple(origin.and_then(|o| o.attribute("xyz")), ["0", "0", "0"]).map_err(|e| bad("<origin xyz>", e))?.map(|w| w.value);
    let rpy = parse_triple(origin.and_then(|o| o.attribute("rpy")), ["0", "0", "0"]).map_err(|e| bad("<origin rpy>", e))?;
    let axis_text = j.children().find(|n| n.has_tag_name("axis")).and_then(|a| a.attribute("xyz"));
    // URDF's default axis is x.
    let axis = parse_triple(axis_text, ["1", "0", "0"]).map_err(|e| bad("<axis xyz>", e))?;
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
    Ok(Geometry { origin: RawOrigin { xyz, rpy }, axis, limits })
}

/// A link's `<inertial>`, if it has one. Rule: the mass is a finite number, not negative, and
/// the centre's coordinates are finite (`<mass value="nan"/>`, `-1` are errors naming the link).
fn read_inertial(link: roxmltree::Node, file: &str, span: Span) -> Option<syn::Result<RawInertial>> {
    let inertial = link.children().find(|n| n.has_tag_name("inertial"))?;
    let name = link.attribute("name").unwrap_or("?");
    let bad = |e: String| error(span, file, format!("<link name=\"{name}\">: <inertial>: {e}"));
    let read = || -> syn::Result<RawInertial> {
        let mass_text = inertial.children().find(|n| n.has_tag_name("mass")).and_then(|m| m.attribute("value")).unwrap_or("0");
        let mass = parse_number(mass_text).map(|m| m.to_f64()).filter(|m| m.is_finite()).ok_or_else(|| bad(format!("malformed <mass value=\"{mass_text}\">: write a decimal number of kilograms")))?;
        if mass < 0.0 {
            return Err(bad(format!("<mass value=\"{mass_text}\"> is negative: a link's mass is zero or more")));
        }
        let origin = inertial.children().find(|n| n.has_tag_name("origin"));
        let xyz = parse_triple(origin.and_then(|o| o.attribute("xyz")), ["0", "0", "0"]).map_err(|e| bad(format!("<origin xyz>: {e}")))?.map(|w| w.value);
        if xyz.iter().any(|c| !c.to_f64().is_finite()) {
            return Err(bad("<origin xyz>: the centre of mass must be finite".into()));
        }
        Ok(RawInertial { mass, xyz })
    };
    Some(read())
}

/// The parse stage's part: reads the file (relative to the crate's Cargo.toml) and its
/// links and joints.
pub fn read(file_lit: &LitStr) -> syn::Result<Document> {
    let file = file_lit.value();
    let span = file_lit.span();
    let dir = std::env::var("CARGO_MANIFEST_DIR").unwrap_or_else(|_| ".".into());
    let path = std::path::Path::new(&dir).join(&file);
    let text = std::fs::read_to_string(&path).map_err(|e| error(span, &file, format!("cannot read `{}`: {e} (the path is relative to the directory of the crate's Cargo.toml)", path.display())))?;
    let doc = roxmltree::Document::parse(&text).map_err(|e| error(span, &file, format!("not well-formed XML: {e}")))?;
    if !doc.root_element().has_tag_name("robot") {
        return Err(error(span, &file, "the root element must be <robot>"));
    }
    let link_nodes: Vec<roxmltree::Node> = doc.root_element().children().filter(|n| n.has_tag_name("link")).filter(|n| n.attribute("name").is_some()).collect();
    let links: Vec<String> = link_nodes.iter().filter_map(|n| n.attribute("name")).map(str::to_string).collect();
    let inertials = link_nodes.iter().map(|n| read_inertial(*n, &file, span)).collect();
    let joints = read_joints(&doc, &file, span)?;
    Ok(Document { path: path.to_string_lossy().into_owned(), links, inertials, joints })
}

