//! The check stage. In: [`RobotInput`]. Out: [`Checked`] (`model`), or every mistake at once.
//!
//! The rules across cells and rows (`rows`, `frames`, `task`, a cell's value in `cell`, a
//! URDF chain in `urdf`). Every rule is a small
//! `check_*` function; errors are collected in a [`Ctxt`] so that a user sees every bad cell
//! of a table at once, each pointing at its own tokens. A rule that depends on another part
//! of the input (the generate entry on the task, a row on the header) is skipped when that
//! part is already in error, so that one mistake gives one message.

use crate::parse::ast::{Cell, FixedForm, FixedInput, RobotInput, Row, Table, TaskInput, Value};
use cell::Linear;
use crate::check::model::*;
use crate::symbol::{self, column_alias, letters, nearest, typo_of};
use crate::symbolic::poly::MAX_ANGLES;
use crate::symbolic::number::Number;
use proc_macro2::{Span, TokenStream, TokenTree};
use std::collections::BTreeMap;
use syn::Ident;

pub mod cell;
pub mod expr;
mod frames;
pub mod model;
mod named;
pub mod snap;
pub mod tree;
pub mod urdf;
mod rows;
mod task;

use frames::*;
use rows::*;
use task::*;

/// Collects errors; [`Ctxt::finish`] combines them into one `syn::Error`.
#[derive(Default)]
pub struct Ctxt {
    errors: Vec<syn::Error>,
}

impl Ctxt {
    pub fn error(&mut self, span: Span, message: impl std::fmt::Display) {
        self.errors.push(syn::Error::new(span, message));
    }

    pub fn push(&mut self, e: syn::Error) {
        self.errors.push(e);
    }

    fn count(&self) -> usize {
        self.errors.len()
    }

    fn append(&mut self, other: Ctxt) {
        self.errors.extend(other.errors);
    }

    pub fn finish(self) -> syn::Result<()> {
        let mut iter = self.errors.into_iter();
        match iter.next() {
            None => Ok(()),
            Some(mut first) => {
                first.extend(iter);
                Err(first)
            }
        }
    }
}

/// An error covering the source from `first` to `last` (several rows or cells).
fn error_from_to(first: Span, last: Span, message: impl std::fmt::Display) -> syn::Error {
    let tokens: TokenStream = [first, last].iter().map(|&s| TokenTree::Ident(Ident::new("x", s))).collect();
    syn::Error::new_spanned(tokens, message)
}

/// An identifier for a name taken from a cell (raw identifiers keep their `r#`).
fn ident(name: &str, span: Span) -> Ident {
    match name.strip_prefix("r#") {
        Some(raw) => Ident::new_raw(raw, span),
        None => Ident::new(name, span),
    }
}

fn list(names: &[&str]) -> String {
    names.iter().map(|n| format!("`{n}`")).collect::<Vec<_>>().join(", ")
}

/// The entries of the input, each at most once.
#[derive(Default)]
struct Entries<'a> {
    convention: Option<&'a Ident>,
    params: Option<&'a [Ident]>,
    links: Option<&'a Table>,
    tool: Option<&'a FixedInput>,
    base: Option<&'a FixedInput>,
    task: Option<&'a TaskInput>,
    generate: Option<&'a [Ident]>,
    urdf: Option<&'a crate::parse::urdf::UrdfInput>,
    limits: Option<(&'a [Row], Span)>,
    snap: Option<&'a Cell>,
    tips: Option<&'a crate::parse::ast::TipsInput>,
    floating_base: Option<Span>,
    frames: Option<(&'a [crate::parse::ast::FrameInput], Span)>,
    masses: Option<(&'a [Row], Span)>,
    joints: Option<(&'a [crate::parse::ast::JointDecl], Span)>,
    forward: Option<(&'a [crate::parse::ast::ForwardOutput], Span)>,
    transform: Option<(&'a [crate::parse::ast::TransformRow], Span)>,
    /// Keys whose entry did not parse (already reported).
    broken: Vec<&'static str>,
}

/// Rule: each entry is given at most once (`links: [...]; links: [...];` is an error at the
/// second `links`). Entries that did not parse are reported here, once.
fn collect_entries<'a>(input: &'a RobotInput, cx: &mut Ctxt) -> Entries<'a> {
    let mut out = Entries::default();
    for (key, e) in &input.broken {
        cx.push(e.clone());
        out.broken.extend(key);
    }
    let mut seen: Vec<&'static str> = Vec::new();
    for entry in &input.entries {
        let key = entry.key();
        if seen.contains(&key) || out.broken.contains(&key) {
            cx.error(entry.key.span(), format!("`{key}` is given twice; keep one"));
            continue;
        }
        seen.push(key);
        match &entry.value {
            Value::Convention(c) => out.convention = Some(c),
            Value::Params(p) => out.params = Some(p),
            Value::Links(t) => out.links = Some(t),
            Value::Tool(r) => out.tool = Some(r),
            Value::Base(r) => out.base = Some(r),
            Value::Task(t) => out.task = Some(t),
            Value::Generate(g) => out.generate = Some(g),
            Value::Limits(rows, span) => out.limits = Some((rows, *span)),
            Value::Urdf(u) => out.urdf = Some(u),
            Value::Snap(c) => out.snap = Some(c),
            Value::Tips(t) => out.tips = Some(t),
            Value::FloatingBase(span) => out.floating_base = Some(*span),
            Value::Frames(frames, span) => out.frames = Some((frames, *span)),
            Value::Masses(rows, span) => out.masses = Some((rows, *span)),
            Value::Joints(j, span) => out.joints = Some((j, *span)),
            Value::Forward(f, span) => out.forward = Some((f, *span)),
            Value::Transform(t, span) => out.transform = Some((t, *span)),
        }
    }
    out
}

/// Rule: the convention is named, and is `modified` (Craig) or `standard`.
/// `convention: craig;` -> "unknown convention `craig`: ... write `modified`".
fn check_convention(input: &RobotInput, e: &Entries, cx: &mut Ctxt) -> Convention {
    let Some(c) = e.convention else {
        if !e.broken.contains(&symbol::CONVENTION) {
            cx.error(
                input.name.span(),
                "missing the convention: add `convention: modified;` (Craig's alpha_{i-1}, a_{i-1}, d_i, theta_i) or `convention: standard;` after the struct",
            );
        }
        return Convention::Modified;
    };
    let name = c.to_string();
    match name.as_str() {
        symbol::MODIFIED => return Convention::Modified,
        symbol::STANDARD => return Convention::Standard,
        _ => {}
    }
    let modified = "`modified` (Craig's: Rx(alpha) Tx(a) Rz(theta) Tz(d))";
    let standard = "`standard` (Rz(theta) Tz(d) Tx(a) Rx(alpha))";
    let lower = name.to_lowercase();
    let message = match lower.as_str() {
        "craig" | "proximal" | "mdh" | "modified_dh" => {
            format!("unknown convention `{name}`: that is {modified}; write `convention: modified;`")
        }
        "classic" | "classical" | "distal" | "dh" | "spong" | "paul" => {
            format!("unknown convention `{name}`: that is {standard}; write `convention: standard;`")
        }
        _ => match nearest(&lower, [symbol::MODIFIED, symbol::STANDARD]) {
            Some(k) => format!("unknown convention `{name}`: did you mean `convention: {k};`?"),
            None => format!("unknown convention `{name}`: write {modified} or {standard}"),
        },
    };
    cx.error(c.span(), message);
    Convention::Modified
}

/// The largest `snap:` tolerance: beyond a hundredth of a radian (0.6 degrees) the entry would
/// change the robot rather than undo the rounding of its file.
const MAX_SNAP: f64 = 0.01;

/// Rule: `snap:` is one constant angle, in radians (or `deg`), above 0 and at most
/// [`MAX_SNAP`]. `snap: 1e-6;` snaps every constant angle within 1e-6 rad of a quarter turn.
fn check_snap(cell: Option<&Cell>, cx: &mut Ctxt) -> snap::Snap {
    let Some(cell) = cell else { return snap::Snap::default() };
    let lin = match cell::evaluate_cell(cell) {
        Ok(lin) => lin,
        Err(e) => {
            cx.push(e);
            return snap::Snap::default();
        }
    };
    let radians = lin.constant.to_f64() + lin.pi.to_f64() * std::f64::consts::PI;
    if !(lin.symbols.is_empty() && radians > 0.0 && radians <= MAX_SNAP) {
        cx.push(cell.error(format!("`snap:` is how far from a quarter turn a constant angle may be and still be taken as one: a number of radians above 0 and at most {MAX_SNAP}, e.g. `snap: 1e-6;`")));
        return snap::Snap::default();
    }
    snap::Snap { tolerance: Some(radians) }
}

/// Rule: parameters are declared once, are not `pi`, and can name a field (not a keyword).
/// `params: l1, l1;` -> "parameter `l1` is declared twice" at the second `l1`.
fn check_params(params: &[Ident], cx: &mut Ctxt) -> Vec<Ident> {
    let mut out: Vec<Ident> = Vec::new();
    for p in params {
        let name = p.to_string();
        if out.iter().any(|q| *q == name) {
            cx.error(p.span(), format!("parameter `{name}` is declared twice: remove this `{name}`"));
        } else if name == symbol::PI {
            cx.error(p.span(), "`pi` is the constant 3.14159...; name the parameter differently");
        } else if syn::parse_str::<Ident>(&name).is_err() {
            cx.error(p.span(), format!("`{name}` is a Rust keyword and cannot name the parameter's field; write `r#{name}` or another name"));
        } else {
            out.push(p.clone());
        }
    }
    out
}

/// Rule: the table is not empty and has at most `MAX_JOINTS` rows.
fn check_table_size(table: &Table, cx: &mut Ctxt) {
    if table.rows.is_empty() {
        let message = match table.header {
            None => "the DH table is empty: write a header row and one row per joint, e.g. `links: [(alpha, a, d, theta), (0, 0, 0, q1)];`",
            Some(_) => "the DH table has a header but no rows: add one row per joint, e.g. `(0, 0, 0, q1),`",
        };
        cx.error(table.bracket_span, message);
    }
    let n = table.rows.len();
    if n > symbol::MAX_JOINTS {
        let (first, last) = (table.rows[symbol::MAX_JOINTS].span, table.rows[n - 1].span);
        cx.push(error_from_to(
            first,
            last,
            format!(
                "this table has {n} joints and the macro supports at most {}: for a longer chain, build a `jacobian::DhChain` at run time",
                symbol::MAX_JOINTS
            ),
        ));
    }
}

/// The table's rows and the tool and base rows, checked.
#[derive(Default)]
struct Built {
    links: Vec<Cells>,
    tool: Vec<FrameCells>,
    base: Vec<FrameCells>,
}

/// How many angles the algebra will need (see `lower`): one per revolute joint, and one per
/// other angle cell that involves a parameter (other constant angles are numbers).
fn angle_count(built: &Built, joints: &[Joint]) -> usize {
    let revolute = joints.iter().filter(|j| j.kind == JointKind::Revolute).count();
    let rows = built.links.iter().zip(joints).map(|(c, j)| (c, j.kind == JointKind::Revolute));
    let symbolic = |o: &Offset| usize::from(!o.params.is_empty());
    let frames = built.tool.iter().chain(&built.base).map(|part| match part {
        FrameCells::Row(c) => symbolic(&c.alpha) + symbolic(&c.theta),
        FrameCells::Origin { rpy, .. } => rpy.iter().map(symbolic).sum(),
    });
    revolute + rows.map(|(c, turns)| symbolic(&c.alpha) + if turns { 0 } else { symbolic(&c.theta) }).sum::<usize>() + frames.sum::<usize>()
}

fn check_table(table: &Table, e: &Entries, b: &mut Builder, cx: &mut Ctxt) -> Built {
    let mut out = Built::default();
    check_table_size(table, cx);
    let Some(order) = check_header(table, cx) else { return out };
    // Every row is scanned first (the rules across rows need all of them); each row's errors
    // are kept with it so that they come out in the order of the table.
    let rows = table.rows.iter().take(symbol::MAX_JOINTS);
    let (scans, mut scan_errors): (Vec<Option<Scanned>>, Vec<Ctxt>) = rows
        .enumerate()
        .map(|(i, row)| {
            let mut row_cx = Ctxt::default();
            if row.is_header() {
                row_cx.error(row.span, "a second header row: the header comes once, first in the table");
                return (None, row_cx);
            }
            (scan(row, &order, format!("row {}", i + 1), &mut row_cx), row_cx)
        })
        .unzip();
    let mut frame_cx = Ctxt::default();
    let mut frame_rows: Vec<(&str, Scanned)> = Vec::new();
    for (what, fixed) in [(symbol::TOOL, e.tool), (symbol::BASE, e.base)] {
        let Some(FixedForm::Rows(rows)) = fixed.map(|f| &f.form) else { continue };
        for (k, row) in rows.iter().enumerate() {
            let name = if rows.len() == 1 { format!("the {what} row") } else { format!("{what} row {}", k + 1) };
            frame_rows.extend(scan(row, &order, name, &mut frame_cx).map(|s| (what, s)));
        }
    }
    // Without the parameter list every name check would be a guess.
    let names_known = !e.broken.contains(&symbol::PARAMS);
    let owners = owners(&scans, b.params);
    let all: Vec<&Scanned> = scans.iter().flatten().chain(frame_rows.iter().map(|(_, s)| s)).collect();
    let uses = name_uses(&all);
    let ctx = RowContext { owners: &owners, rows: table.rows.len(), uses: &uses, params_decl: e.params.unwrap_or(&[]) };
    for (i, s) in scans.iter().enumerate() {
        cx.append(std::mem::take(&mut scan_errors[i]));
        if let (Some(s), true) = (s, names_known) {
            out.links.extend(check_row(b, i, s, &ctx, cx));
        }
    }
    cx.append(frame_cx);
    for (what, s) in &frame_rows {
        if names_known && check_frame_names(s, &owners, b.params, cx) {
            let part = FrameCells::Row(b.cells(s, cx));
            match *what {
                symbol::TOOL => out.tool.push(part),
                _ => out.base.push(part),
            }
        }
    }
    for (what, fixed) in [(symbol::TOOL, e.tool), (symbol::BASE, e.base)] {
        let Some(FixedForm::Origin { xyz, rpy }) = fixed.map(|f| &f.form) else { continue };
        if let (true, Some(part)) = (names_known, check_origin(what, xyz.as_ref(), rpy.as_ref(), &owners, b, cx)) {
            if what == symbol::TOOL { out.tool.push(part) } else { out.base.push(part) }
        }
    }
    out
}

/// Rule: the entries that belong to a DH table are not given with a URDF.
fn check_not_table(entries: &Entries, cx: &mut Ctxt) {
    let table_only = [
        (entries.convention.map(|c| c.span()), symbol::CONVENTION),
        (entries.links.map(|t| t.bracket_span), symbol::LINKS),
        (entries.params.and_then(|p| p.first()).map(|p| p.span()), symbol::PARAMS),
        (entries.tool.map(|r| r.span), symbol::TOOL),
        (entries.base.map(|r| r.span), symbol::BASE),
        (entries.limits.map(|l| l.1), symbol::LIMITS),
        (entries.frames.map(|f| f.1), symbol::FRAMES),
        (entries.masses.map(|m| m.1), symbol::MASSES),
    ];
    for (span, key) in table_only {
        if let Some(span) = span {
            cx.error(span, format!("`{key}` belongs to a DH table, but this robot comes from a URDF: remove it (the URDF gives the chain, and `tip` names the tool frame)"));
        }
    }
}

/// Rule: a URDF robot is a chain (`tip:` in the `urdf` entry) or a tree (a `tips:` entry),
/// and `floating_base` is a tree's.
fn check_urdf_form(urdf: &crate::parse::urdf::UrdfInput, entries: &Entries, cx: &mut Ctxt) {
    match (&urdf.tip, entries.tips) {
        (None, None) => cx.push(crate::parse::urdf::error(urdf.base.span(), &urdf.file.value(), "name the tool frame, as in `urdf: \"arm.urdf\", base: \"base_link\", tip: \"tool0\";`, or the frames of a tree with a `tips: [fl = \"FL_FOOT\", ...];` entry")),
        (Some(tip), Some(_)) => cx.error(tip.span(), "this robot names both a `tip` (a chain) and `tips:` (a tree): keep one"),
        _ => {}
    }
    if let (Some(span), None) = (entries.floating_base, entries.tips) {
        cx.error(span, "`floating_base` is for a tree: name its frames with a `tips:` entry (a chain's base is fixed)");
    }
}

/// Rule: a robot comes from a URDF or from a DH table, not both; with a URDF only `task`
/// may be given besides.
fn check_urdf(input: &RobotInput, entries: &Entries, urdf: &crate::parse::urdf::UrdfInput, mut cx: Ctxt) -> syn::Result<Checked> {
    check_not_table(entries, &mut cx);
    check_urdf_form(urdf, entries, &mut cx);
    if let Some(tips) = entries.tips.filter(|_| urdf.tip.is_none()) {
        return check_tree(input, entries, urdf, tips, cx);
    }
    let task = entries.task.and_then(|t| check_task(t, &mut cx));
    let snap = check_snap(entries.snap, &mut cx);
    let loaded = urdf.tip.as_ref().and_then(|tip| crate::check::urdf::check(urdf, tip, snap).map_err(|e| cx.push(e)).ok());
    let dof = loaded.as_ref().map(|(_, variables, _)| variables.len());
    let outputs = match entries.generate {
        Some(generate) => check_generate(generate, entries.task, task.is_some() || entries.task.is_none(), dof, &mut cx),
        None => Outputs::ALL,
    };
    cx.finish()?;
    let Some((joints, variables, mut path)) = loaded else {
        return Err(syn::Error::new(urdf.file.span(), "the URDF could not be loaded"));
    };
    if let Some(t) = &task {
        let mut lengths = Lengths::default();
        let file = quote::ToTokens::to_token_stream(&urdf.file);
        let origins = path.segments.iter().flat_map(|s| s.fixed.iter().chain([&s.origin])).chain(&path.tail);
        for xyz in origins.flat_map(|o| o.xyz) {
            lengths.add(xyz.to_f64(), &file);
        }
        let mut range = Ctxt::default();
        check_range(&lengths, t, &mut range, || urdf.file.span());
        range.finish()?;
    }
    let snapped = std::mem::take(&mut path.snapped);
    Ok(Checked {
        attrs: input.attrs.clone(),
        vis: input.vis.clone(),
        name: input.name.clone(),
        convention: Convention::Urdf,
        params: Vec::new(),
        joints,
        variables,
        task,
        outputs,
        limits: None,
        geometry: Geometry::Urdf(path),
        snapped,
        frames: Vec::new(),
        masses: None,
    })
}

/// A tree (`tips:`): the URDF's part in `tree.rs`. Rule: a tree has no `task` (each frame's
/// Jacobian is its own method).
fn check_tree(input: &RobotInput, entries: &Entries, urdf: &crate::parse::urdf::UrdfInput, tips: &crate::parse::ast::TipsInput, mut cx: Ctxt) -> syn::Result<Checked> {
    if let Some(t) = entries.task {
        cx.error(t.bracket_span, "a tree has no `task:`: each frame's Jacobian is a method of its own (`jacobian_<frame>`), whose rows you can select");
    }
    let snap = check_snap(entries.snap, &mut cx);
    let loaded = crate::check::tree::check(urdf, tips, entries.floating_base.is_some(), entries.generate, snap).map_err(|e| cx.push(e)).ok();
    cx.finish()?;
    let Some((joints, variables, mut path)) = loaded else {
        return Err(syn::Error::new(urdf.file.span(), "the URDF could not be loaded"));
    };
    let snapped = std::mem::take(&mut path.snapped);
    Ok(Checked {
        attrs: input.attrs.clone(),
        vis: input.vis.clone(),
        name: input.name.clone(),
        convention: Convention::Urdf,
        params: Vec::new(),
        joints,
        variables,
        task: None,
        outputs: Outputs::NONE,
        limits: None,
        geometry: Geometry::Tree(path),
        snapped,
        frames: Vec::new(),
        masses: None,
    })
}

/// Checks the whole input, reporting every independent mistake, in
/// the order of the input.
pub fn check(input: &RobotInput) -> syn::Result<Checked> {
    let mut cx = Ctxt::default();
    let entries = collect_entries(input, &mut cx);
    let expression_keys = [symbol::JOINTS, symbol::FORWARD, symbol::TRANSFORM];
    if entries.joints.is_some() || entries.forward.is_some() || entries.transform.is_some() || entries.broken.iter().any(|k| expression_keys.contains(k)) {
        return check_expressions(input, &entries, cx);
    }
    if let Some(urdf) = entries.urdf {
        return check_urdf(input, &entries, urdf, cx);
    }
    if let Some(tips) = entries.tips {
        cx.error(tips.bracket_span, "`tips:` names the frames of a tree read from a URDF: give a `urdf: \"robot.urdf\", base: \"base_link\";` entry (a DH table's tool frame is `tool:`)");
    }
    if let Some(span) = entries.floating_base {
        cx.error(span, "`floating_base` is for a tree read from a URDF (`urdf:` with `tips:`)");
    }
    let convention = check_convention(input, &entries, &mut cx);
    let params = check_params(entries.params.unwrap_or(&[]), &mut cx);
    let snap = check_snap(entries.snap, &mut cx);
    let mut b = Builder { params: &params, joints: Vec::new(), snap, snapped: Vec::new(), lengths: Lengths::default() };
    let built = match entries.links {
        Some(table) => check_table(table, &entries, &mut b, &mut cx),
        None => {
            if !entries.broken.contains(&symbol::LINKS) {
                cx.error(input.name.span(), "missing the DH table: add `links: [ (alpha, a, d, theta), (0, 0, 0, q1), ... ];`");
            }
            Built::default()
        }
    };
    let angles = angle_count(&built, &b.joints);
    if angles > MAX_ANGLES {
        let span = entries.links.map(|t| t.bracket_span).unwrap_or_else(|| input.name.span());
        cx.error(
            span,
            format!(
                "the table needs {} angles (one per revolute joint, plus each constant angle cell with a parameter in it, such as `l3 + 0.05` in `alpha`) and the macro supports at most {MAX_ANGLES}: write constant angles as numbers where the robot allows it (a number is not an angle of its own), or use a `jacobian::DhChain` at run time",
                angles
            ),
        );
    }
    let task = entries.task.and_then(|t| check_task(t, &mut cx));
    if let (Some(t), true) = (&task, cx.count() == 0) {
        check_range(&b.lengths, t, &mut cx, || input.name.span());
    }
    let limits = entries.limits.and_then(|(rows, span)| check_limits(rows, span, entries.links.map(|t| t.rows.len()), &b.joints, &mut cx));
    let rows = entries.links.map_or(0, |t| t.rows.len());
    let frames = entries.frames.map(|(f, _)| named::check_frames(f, rows, &mut b, &mut cx)).unwrap_or_default();
    let masses = entries.masses.and_then(|(m, span)| named::check_masses(m, span, rows, &mut cx));
    let outputs = match entries.generate {
        Some(generate) => {
            // No task, or one that checked: `generate:` can be checked against it.
            let task_known = entries.task.is_none() || task.is_some();
            let dof = entries.links.map(|t| t.rows.len()).filter(|&n| n > 0 && !entries.broken.contains(&symbol::TASK));
            check_generate(generate, entries.task, task_known, dof, &mut cx)
        }
        None => Outputs::ALL,
    };
    cx.finish()?;
    Ok(Checked {
        attrs: input.attrs.clone(),
        vis: input.vis.clone(),
        name: input.name.clone(),
        convention,
        params: params.clone(),
        variables: b.joints.iter().map(|j| Variable { name: j.name.clone(), kind: j.kind }).collect(),
        joints: b.joints,
        task,
        outputs,
        limits,
        geometry: Geometry::Table { links: built.links, tool: built.tool, base: built.base },
        snapped: b.snapped,
        frames,
        masses,
    })
}

/// The kinematics given as expressions (`check/expr.rs`): `joints:` and exactly one of
/// `forward:` and `transform:`, with `params:`, `limits:`, `generate:` and (for a transform)
/// `task:`; the table's and the URDF's entries do not apply.
fn check_expressions(input: &RobotInput, e: &Entries, mut cx: Ctxt) -> syn::Result<Checked> {
    let given = |key: &str| input.entries.iter().find(|en| en.key() == key).map(|en| en.key.span());
    for key in [symbol::CONVENTION, symbol::LINKS, symbol::TOOL, symbol::BASE, symbol::URDF, symbol::SNAP, symbol::TIPS, symbol::FLOATING_BASE, symbol::FRAMES, symbol::MASSES] {
        if let Some(span) = given(key) {
            cx.error(span, format!("`{key}` is for a DH table or a URDF; this robot's kinematics are given as expressions (`forward:` or `transform:`): remove it"));
        }
    }
    let params = check_params(e.params.unwrap_or(&[]), &mut cx);
    let joints = match e.joints {
        Some((list, span)) => expr::check_joints(list, span, &params, &mut cx),
        None => {
            if !e.broken.contains(&symbol::JOINTS) {
                cx.error(input.name.span(), "missing the joint variables: add `joints: [th1, d2: prismatic, th3];` before the expressions");
            }
            Vec::new()
        }
    };
    let scope = expr::Scope { params: &params, joints: &joints };
    let form = match (e.forward, e.transform) {
        (Some(_), Some((_, span))) => {
            cx.error(span, "give the kinematics once: either `forward:` (the outputs) or `transform:` (the pose), not both");
            None
        }
        (Some((outputs, span)), None) => expr::check_outputs(outputs, span, &scope, &mut cx).map(expr::Form::Outputs),
        (None, Some((rows_in, span))) => {
            let rows = expr::check_transform_shape(rows_in, span, &scope, &mut cx);
            if let Some(r) = &rows {
                let spans: Vec<Span> = rows_in.iter().map(|(_, s)| *s).collect();
                expr::check_rotation(r, &scope, &spans, &mut cx);
            }
            rows.map(expr::Form::Transform)
        }
        (None, None) => {
            if !e.broken.contains(&symbol::FORWARD) && !e.broken.contains(&symbol::TRANSFORM) {
                cx.error(input.name.span(), "missing the kinematics: add `forward: [px = .., py = ..];` (the outputs as expressions) or `transform: [[..], [..], [..], [0, 0, 0, 1]];` (the pose)");
            }
            None
        }
    };
    let task = match (e.task, &form) {
        (Some(t), Some(expr::Form::Outputs(_))) => {
            cx.error(t.bracket_span, "`task:` selects rows of a pose's Jacobian: the outputs of `forward:` are the task already (write only the ones wanted)");
            None
        }
        (Some(t), _) => check_task(t, &mut cx),
        (None, _) => None,
    };
    let limits = e.limits.and_then(|(rows, span)| check_limits(rows, span, Some(joints.len()), &joints, &mut cx));
    let outputs = match e.generate {
        Some(generate) => {
            let square_outputs = match &form {
                Some(expr::Form::Outputs(o)) => Some(o.len()),
                _ => None,
            };
            match square_outputs {
                // The outputs are the task: `generate:` is checked as for a task of as many rows.
                Some(rows) => check_generate_for_rows(generate, rows, joints.len(), &mut cx),
                None => check_generate(generate, e.task, e.task.is_none() || task.is_some(), Some(joints.len()).filter(|&n| n > 0), &mut cx),
            }
        }
        None => Outputs::ALL,
    };
    if let Some(span) = given(symbol::GENERATE).filter(|_| outputs.second_order.link_poses || outputs.second_order.link_jacobians) {
        if e.generate.is_some_and(|g| g.iter().any(|i| i == symbol::LINK_POSES || i == symbol::LINK_JACOBIANS)) {
            cx.error(span, "`link_poses` and `link_jacobians` need the links of a table or a URDF; expressions give only the tool's kinematics");
        }
    }
    cx.finish()?;
    let Some(form) = form else { return Err(syn::Error::new(input.name.span(), "missing the kinematics")) };
    let all: Vec<&expr::Checked> = match &form {
        expr::Form::Outputs(o) => o.iter().map(|(_, c)| c).collect(),
        expr::Form::Transform(rows) => rows.iter().flatten().collect(),
    };
    let unused = expr::unused_joints(&all, joints.len());
    let angle_values = (0..joints.len()).filter(|&j| joints[j].kind == JointKind::Revolute && all.iter().any(|c| expr::uses_value(c, j))).collect();
    let mut outputs = outputs;
    // Expressions give the tool alone: no link frames.
    outputs.second_order.link_poses = false;
    outputs.second_order.link_jacobians = false;
    Ok(Checked {
        attrs: input.attrs.clone(),
        vis: input.vis.clone(),
        name: input.name.clone(),
        convention: Convention::Modified,
        params,
        variables: joints.iter().map(|j| Variable { name: j.name.clone(), kind: j.kind }).collect(),
        joints,
        task,
        outputs,
        limits,
        geometry: Geometry::Expressions(expr::Expressions { form, unused, angle_values }),
        snapped: Vec::new(),
        frames: Vec::new(),
        masses: None,
    })
}

/// `generate:` for `forward:`'s outputs, which are the task: the square methods when there
/// are as many outputs as joints, the second-order ones always.
fn check_generate_for_rows(items: &[Ident], rows: usize, joints: usize, cx: &mut Ctxt) -> Outputs {
    let mut out = Outputs::NONE;
    for item in items {
        let name = item.to_string();
        let square = [symbol::DET, symbol::INVERSE, symbol::JOINT_RATES, symbol::SINGULARITY].contains(&name.as_str());
        match name.as_str() {
            _ if square && rows != joints => cx.error(item.span(), format!("`{name}` needs as many outputs as joints; this robot has {rows} outputs and {joints} joints")),
            symbol::DET => out.det = true,
            symbol::INVERSE => out.inverse = true,
            symbol::JOINT_RATES => out.joint_rates = true,
            symbol::SINGULARITY => out.singularity = true,
            symbol::JACOBIAN_DOT => out.second_order.jacobian_dot = true,
            symbol::JACOBIAN_DOT_QD => out.second_order.jacobian_dot_qd = true,
            symbol::HESSIAN => out.second_order.hessian = true,
            _ => {
                let known = [symbol::DET, symbol::INVERSE, symbol::JOINT_RATES, symbol::SINGULARITY, symbol::JACOBIAN_DOT, symbol::JACOBIAN_DOT_QD, symbol::HESSIAN];
                let hint = symbol::nearest(&name, known).map(|k| format!("did you mean `{k}`? ")).unwrap_or_default();
                cx.error(item.span(), format!("unknown method `{name}` for outputs given as expressions: {hint}`generate:` may name {}", list(&known)));
            }
        }
    }
    out
}

/// Rule: the closed forms stay within f64's range. Their entries are bounded by the robot's
/// reach R (the sum of its lengths' magnitudes), and a square task's determinant by
/// M! R^L, with L its linear rows (vx, vy, vz): `a: 1e105` with a 3-row position task is
/// 6 * 1e315, beyond f64. The error points at the largest length.
fn check_range(lengths: &Lengths, task: &Task, cx: &mut Ctxt, at: impl FnOnce() -> Span) {
    let linear = task.rows.iter().filter(|&&r| r < 3).count() as i32;
    let permutations: f64 = (1..=task.rows.len()).map(|k| k as f64).product();
    let bound = permutations * (1.0 + lengths.reach).powi(linear.max(1));
    // A margin for the sums of such products in the adjugate and the minors.
    if bound.is_finite() && bound < 1e300 {
        return;
    }
    let message = format!(
        "the robot's lengths add up to {:e}: the {}-row task's determinant, a sum of {} products of up to {linear} of them, leaves the range of f64 (about 1.8e308); write the lengths in a unit that keeps their sum below about {:.0e}",
        lengths.reach,
        task.rows.len(),
        permutations,
        (1e300 / permutations).powf(1.0 / f64::from(linear.max(1)))
    );
    match &lengths.largest {
        Some((_, tokens)) => cx.push(syn::Error::new_spanned(tokens, message)),
        None => cx.error(at(), message),
    }
}

/// Rule: `limits:` holds one (lower, upper) pair of constants per joint, lower <= upper, in
/// radians (or degrees, `170deg`) for a revolute joint and the table's length unit for a
/// prismatic one. `limits: [(90deg, -90deg)]` -> "lower 1.5707963267948966 is above upper
/// -1.5707963267948966".
fn check_limits(rows: &[Row], span: Span, joints: Option<usize>, kinds: &[Joint], cx: &mut Ctxt) -> Option<Vec<Option<(f64, f64)>>> {
    let mut out = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        let [lower, upper] = row.cells.as_slice() else {
            cx.error(row.span, format!("a joint's limits are two cells, (lower, upper); this row has {}", row.cells.len()));
            continue;
        };
        let prismatic = kinds.get(i).is_some_and(|j| j.kind == JointKind::Prismatic);
        let value = |cell: &Cell, cx: &mut Ctxt| match cell::evaluate_cell(cell) {
            // Rule: a prismatic joint's limits are lengths (no `deg`, no `pi`); a revolute
            // one's beyond a full turn without a unit are almost surely degrees.
            Ok(lin) if prismatic && !lin.pi.is_zero() => {
                cx.push(cell.error(format!("joint {} is prismatic: its limits are lengths, in the table's length unit; write them without `deg` or `pi`", i + 1)));
                None
            }
            Ok(lin) if lin.symbols.is_empty() => {
                if !prismatic {
                    rows::check_angle_unit(&lin, cell, cx);
                }
                // Through degrees, so that `170deg` is exactly 170f64.to_radians().
                Some(lin.constant.to_f64() + (lin.pi * Number::int(180)).to_f64().to_radians())
            }
            Ok(_) => {
                cx.push(cell.error("a limit is a number (`-170deg`, `2.9`), not a name"));
                None
            }
            Err(e) => {
                cx.push(e);
                None
            }
        };
        let (Some(lo), Some(hi)) = (value(lower, cx), value(upper, cx)) else { continue };
        if lo > hi {
            cx.error(row.span, format!("the lower limit {lo} is above the upper limit {hi}: write (lower, upper)"));
            continue;
        }
        out.push(Some((lo, hi)));
    }
    if let Some(n) = joints.filter(|&n| n != rows.len()) {
        cx.error(span, format!("{} limits for {n} joints: give one (lower, upper) pair per joint, in the table's order", rows.len()));
        return None;
    }
    (out.len() == rows.len()).then_some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_str(source: &str) -> syn::Result<Checked> {
        let input: RobotInput = syn::parse_str(source)?;
        check(&input)
    }

    const TWO_LINK: &str = "struct TwoLink; convention: modified; params: l1, l2; \
        links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, l1, 0, q2)]; tool: (0, l2, 0, 0); task: [vx, vy] in base;";

    fn messages(source: &str) -> Vec<String> {
        match check_str(source) {
            Ok(_) => Vec::new(),
            Err(e) => e.into_iter().map(|e| e.to_string()).collect(),
        }
    }

    #[test]
    fn without_generate_every_method_is_wanted() {
        assert_eq!(check_str(TWO_LINK).map(|r| r.outputs).ok(), Some(Outputs::ALL));
    }

    #[test]
    fn generate_names_the_methods_wanted() {
        let source = format!("{TWO_LINK} generate: joint_rates, det;");
        let outputs = check_str(&source).map(|r| r.outputs).ok();
        assert_eq!(outputs, Some(Outputs { det: true, joint_rates: true, ..Outputs::NONE }));
        let none = check_str(&format!("{TWO_LINK} generate: ;")).map(|r| r.outputs).ok();
        assert_eq!(none, Some(Outputs::NONE));
        let second = check_str(&format!("{TWO_LINK} generate: jacobian_dot_qd, link_poses;")).map(|r| r.outputs).ok();
        assert_eq!(second.map(|o| o.second_order), Some(crate::check::model::SecondOrder { jacobian_dot_qd: true, link_poses: true, ..crate::check::model::SecondOrder::NONE }));
    }

    #[test]
    fn independent_mistakes_are_reported_together() {
        let source = "struct Arm; convention: modified; params: l1; \
            links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, l11, 0, q2), (90dg, 0, 0, q3), (0, l1, q4)];";
        let m = messages(source);
        assert_eq!(m.len(), 3, "{m:?}");
        assert!(m[0].contains("`l11`") && m[1].contains("`dg`") && m[2].contains("row 4 has 3 cells"), "{m:?}");
    }

    #[test]
    fn a_broken_entry_is_reported_once() {
        // `parms` is not an entry; the names it declares are then unknown, but saying so
        // would be a second message for one mistake.
        let m = messages(&TWO_LINK.replace("params:", "parms:"));
        assert_eq!(m.len(), 1, "{m:?}");
        assert!(m[0].contains("did you mean `params`?"));
    }

    #[test]
    fn a_negated_slide_keeps_its_sign() {
        let source = "struct Slide; convention: standard; links: [(theta, d, a, alpha), (0, -q1 + 0.5, 0, 0)];";
        let robot = check_str(source).map_err(|e| e.to_string()).expect("valid");
        assert_eq!((robot.joints[0].kind, robot.joints[0].sign), (JointKind::Prismatic, -1));
    }

    #[test]
    fn generate_needs_a_square_task() {
        let source = TWO_LINK.replace("[vx, vy]", "[vx]") + " generate: inverse;";
        let m = messages(&source);
        assert!(m.len() == 1 && m[0].contains("`inverse` needs a square task: [vx] has 1 row for 2 joints"), "{m:?}");
    }
}
