//! [`RobotInput`] -> [`Robot`]: the rules across cells and rows. Every rule is a small
//! `check_*` function; errors are collected in a [`Ctxt`] so that a user sees every bad cell
//! of a table at once, each pointing at its own tokens.

use crate::ast::{Entry, RobotInput, Row, Table, TaskInput};
use crate::cell::{self, Linear};
use crate::model::*;
use crate::symbol;
use crate::symbolic::poly::{Atom, Poly, MAX_ANGLES};
use crate::symbolic::rational::Rational;
use proc_macro2::Span;
use std::collections::BTreeMap;
use syn::spanned::Spanned;
use syn::Ident;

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

/// The nearest candidate within edit distance 2, for "did you mean" hints.
pub fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (levenshtein(word, c), c))
        .filter(|&(d, c)| d <= 2 && d < c.len().max(word.len()))
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
}

fn levenshtein(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut cur = vec![i + 1];
        for (j, &cb) in b.iter().enumerate() {
            let sub = prev[j] + usize::from(ca != cb);
            cur.push(sub.min(prev[j + 1] + 1).min(cur[j] + 1));
        }
        prev = cur;
    }
    prev[b.len()]
}

/// The entries of the input, each at most once.
#[derive(Default)]
struct Entries<'a> {
    convention: Option<&'a Ident>,
    params: Option<&'a [Ident]>,
    links: Option<&'a Table>,
    tool: Option<&'a Row>,
    base: Option<&'a Row>,
    task: Option<&'a TaskInput>,
    urdf: Option<&'a crate::urdf::UrdfInput>,
}

fn collect_entries<'a>(input: &'a RobotInput, cx: &mut Ctxt) -> Entries<'a> {
    let mut out = Entries::default();
    let mut seen: Vec<&'static str> = Vec::new();
    for entry in &input.entries {
        if seen.contains(&entry.key()) {
            cx.error(entry_span(entry), format!("`{}` is given twice; keep one", entry.key()));
            continue;
        }
        seen.push(entry.key());
        match entry {
            Entry::Convention(c) => out.convention = Some(c),
            Entry::Params(p) => out.params = Some(p),
            Entry::Links(t) => out.links = Some(t),
            Entry::Tool(r) => out.tool = Some(r),
            Entry::Base(r) => out.base = Some(r),
            Entry::Task(t) => out.task = Some(t),
            Entry::Urdf(u) => out.urdf = Some(u),
        }
    }
    out
}

fn entry_span(entry: &Entry) -> Span {
    match entry {
        Entry::Convention(c) => c.span(),
        Entry::Params(p) => p.first().map(|i| i.span()).unwrap_or_else(Span::call_site),
        Entry::Links(t) => t.key_span,
        Entry::Tool(r) | Entry::Base(r) => r.span,
        Entry::Task(t) => t.key_span,
        Entry::Urdf(u) => u.file.span(),
    }
}

/// Rule: the convention is named, and is `modified` (Craig) or `standard`.
fn check_convention(input: &RobotInput, c: Option<&Ident>, cx: &mut Ctxt) -> Convention {
    let Some(c) = c else {
        cx.error(
            input.name.span(),
            "missing `convention: modified;` (Craig's alpha_{i-1}, a_{i-1}, d_i, theta_i) or `convention: standard;`",
        );
        return Convention::Modified;
    };
    match c.to_string().as_str() {
        symbol::MODIFIED => Convention::Modified,
        symbol::STANDARD => Convention::Standard,
        other => {
            let hint = nearest(other, [symbol::MODIFIED, symbol::STANDARD])
                .map(|k| format!("; did you mean `{k}`?"))
                .unwrap_or_default();
            cx.error(
                c.span(),
                format!("unknown convention `{other}`: write `modified` (Craig) or `standard`{hint}"),
            );
            Convention::Modified
        }
    }
}

/// Rule: parameters are declared once and are not `pi` or a column name.
fn check_params(params: &[Ident], cx: &mut Ctxt) -> Vec<Ident> {
    let mut out: Vec<Ident> = Vec::new();
    for p in params {
        let name = p.to_string();
        if out.iter().any(|q| *q == name) {
            cx.error(p.span(), format!("parameter `{name}` is declared twice"));
        } else if name == symbol::PI {
            cx.error(p.span(), "`pi` is the constant 3.14159...; name the parameter differently");
        } else {
            out.push(p.clone());
        }
    }
    out
}

/// Rule: the table opens with a header row naming the four columns in the order used.
/// Books print them in different orders (Craig: alpha, a, d, theta; many standard tables:
/// theta, d, a, alpha), so the order is never assumed.
fn check_header(table: &Table, cx: &mut Ctxt) -> Option<[usize; 4]> {
    let example = "e.g. `(alpha, a, d, theta),` as the first row";
    let Some(header) = &table.header else {
        let span = table.rows.first().map(|r| r.span).unwrap_or(table.bracket_span);
        cx.error(
            span,
            format!("the table's first row must name its columns, {example}: column order differs between books"),
        );
        return None;
    };
    let names: Vec<String> = header.cells.iter().filter_map(crate::parse::bare_ident).collect();
    let mut order = [usize::MAX; 4];
    let mut ok = header.cells.len() == 4;
    for (cell, name) in header.cells.iter().zip(&names) {
        match symbol::COLUMNS.iter().position(|c| c == name) {
            Some(col) if order[col] == usize::MAX => order[col] = 0,
            Some(_) => {
                cx.error(cell.span(), format!("column `{name}` is named twice in the header"));
                ok = false;
            }
            None => {
                let hint = nearest(name, symbol::COLUMNS)
                    .map(|k| format!("; did you mean `{k}`?"))
                    .unwrap_or_default();
                cx.error(cell.span(), format!("unknown column `{name}`: the columns are `alpha`, `a`, `d`, `theta`{hint}"));
                ok = false;
            }
        }
    }
    if !ok || header.cells.len() != 4 {
        if header.cells.len() != 4 {
            cx.error(header.span, format!("the header names {} columns; it must name all four, {example}", header.cells.len()));
        }
        return None;
    }
    // position of each column name in the rows
    let mut positions = [0; 4];
    for (at, name) in names.iter().enumerate() {
        if let Some(col) = symbol::COLUMNS.iter().position(|c| c == name) {
            positions[col] = at;
        }
    }
    Some(positions)
}

/// The four cells of a row in the order alpha, a, d, theta.
fn row_cells<'a>(row: &'a Row, order: &[usize; 4], cx: &mut Ctxt, what: &str) -> Option<[&'a syn::Expr; 4]> {
    if row.cells.len() != 4 {
        cx.error(
            row.span,
            format!(
                "{what} has {} cells; every row needs four, one for each of `alpha`, `a`, `d` and `theta` in the header's order",
                row.cells.len()
            ),
        );
        return None;
    }
    Some(order.map(|at| &row.cells[at]))
}

struct Builder<'a> {
    params: &'a [Ident],
    joints: Vec<Joint>,
    angles: Vec<BaseAngle>,
}

impl Builder<'_> {
    fn param_index(&self, name: &str) -> Option<usize> {
        self.params.iter().position(|p| p == name)
    }

    fn unknown(&self, name: &str, span: Span, column: &str, cx: &mut Ctxt) {
        let hint = nearest(name, self.params.iter().map(|p| p.to_string()).collect::<Vec<_>>().iter().map(String::as_str))
            .map(|k| format!("did you mean the parameter `{k}`? "))
            .unwrap_or_default();
        let why = match column {
            "tool" | "base" => "a constant frame has no joint variable".to_string(),
            _ => format!("joint variables go in `theta` (revolute) or `d` (prismatic), not in `{column}`"),
        };
        cx.error(span, format!("unknown name `{name}`: {hint}declare parameters with `params: ...;`, and {why}"));
    }

    /// A length cell (`a`, `d`): constants and parameters, plus the prismatic joint variable.
    fn length(&mut self, lin: &Linear, joint: Option<usize>, cx: &mut Ctxt) -> Poly {
        if let Some(span) = lin.pi_span {
            cx.error(span, "`pi` in a length column: lengths are numbers or parameters");
        }
        let mut p = Poly::constant(lin.constant);
        for (name, (coef, _)) in &lin.symbols {
            let atom = match self.param_index(name) {
                Some(i) => Atom::Param(i as u16),
                None => match joint {
                    Some(j) => Atom::Slide(j as u16),
                    None => continue, // reported by the caller as an unknown name
                },
            };
            p = &p + &Poly::atom(atom).scale(*coef);
        }
        p
    }

    /// An angle cell: exact quarter turns, or a new base angle for anything else.
    fn angle(&mut self, lin: &Linear, joint: Option<(usize, i8)>) -> TrigCell {
        let mut offset = Offset { radians: lin.constant, pi: lin.pi, params: Vec::new() };
        for (name, (coef, _)) in &lin.symbols {
            if let Some(i) = self.param_index(name) {
                offset.params.push((i, *coef));
            }
        }
        // Exactly a multiple of 90 degrees: folded into the trig, exact (cos 90deg = 0).
        let quarter = (offset.pi * Rational::int(2)).rem_euclid_int(4);
        let exact = offset.radians.is_zero() && offset.params.is_empty();
        let (quarter_turns, residual) = match (exact, quarter) {
            (true, Some(k)) => (k as u8, Offset::default()),
            _ => (0, offset),
        };
        let source = match joint {
            Some((joint, sign)) => AngleSource::Joint { joint, sign, offset: residual },
            None if residual.is_zero() => return TrigCell { base: None, quarter_turns },
            None => AngleSource::Constant(residual),
        };
        let label = match &source {
            AngleSource::Joint { joint, .. } => (joint + 1).to_string(),
            AngleSource::Constant(_) => format!("k{}", self.angles.len() + 1),
        };
        self.angles.push(BaseAngle { label, source });
        TrigCell { base: Some(self.angles.len() - 1), quarter_turns }
    }
}

/// Rule: each row has exactly one joint variable, in `theta` (revolute) or `d` (prismatic),
/// with coefficient 1 or -1 when revolute; names are declared parameters otherwise.
fn check_row(b: &mut Builder, cells: [&syn::Expr; 4], row: &Row, constant: Option<&str>, cx: &mut Ctxt) -> Option<Link> {
    let lins: Vec<Linear> = cells.iter().filter_map(|e| cell::evaluate(e).map_err(|e| cx.push(e)).ok()).collect();
    if lins.len() != 4 {
        return None;
    }
    let mut joint_names: Vec<(String, Span, usize)> = Vec::new();
    for (col, lin) in lins.iter().enumerate() {
        for (name, (_, span)) in &lin.symbols {
            if b.param_index(name).is_some() {
                continue;
            }
            let column = constant.unwrap_or(symbol::COLUMNS[col]);
            if constant.is_some() || col == 0 || col == 1 {
                b.unknown(name, *span, column, cx);
            } else {
                joint_names.push((name.clone(), *span, col));
            }
        }
    }
    if constant.is_some() {
        let alpha = b.angle(&lins[0], None);
        let theta = b.angle(&lins[3], None);
        let a = b.length(&lins[1], None, cx);
        let d = b.length(&lins[2], None, cx);
        return Some(Link { alpha, a, d, theta });
    }
    let (name, span, col) = match joint_names.as_slice() {
        [] => {
            cx.error(
                row.span,
                "this row has no joint variable: put one in `theta` (revolute, e.g. `q2`) or `d` (prismatic); a constant frame belongs in `tool: (...)` or `base: (...)`",
            );
            return None;
        }
        [one] => one.clone(),
        [_, second, ..] => {
            cx.error(
                second.1,
                format!("a second joint variable `{}` in this row: each row is one joint; declare link parameters with `params: ...;`", second.0),
            );
            return None;
        }
    };
    if let Some(prev) = b.joints.iter().find(|j| j.name == name) {
        cx.error(span, format!("joint variable `{name}` is already the variable of an earlier row (`{}`); each joint needs its own name", prev.name));
        return None;
    }
    let index = b.joints.len();
    let kind = if col == 3 { JointKind::Revolute } else { JointKind::Prismatic };
    b.joints.push(Joint { name: Ident::new(&name, span), kind });
    let alpha = b.angle(&lins[0], None);
    let a = b.length(&lins[1], None, cx);
    let link = match kind {
        JointKind::Revolute => {
            let coef = lins[3].symbols.get(&name).map(|(c, _)| *c).unwrap_or(Rational::ONE);
            let sign = if coef == Rational::ONE {
                1
            } else if coef == -Rational::ONE {
                -1
            } else {
                cx.error(span, format!("the joint variable `{name}` must appear as `{name}` or `-{name}` (plus a constant offset)"));
                return None;
            };
            let theta = b.angle(&lins[3], Some((index, sign)));
            let d = b.length(&lins[2], None, cx);
            Link { alpha, a, d, theta }
        }
        JointKind::Prismatic => {
            let theta = b.angle(&lins[3], None);
            let d = b.length(&lins[2], Some(index), cx);
            Link { alpha, a, d, theta }
        }
    };
    Some(link)
}

/// Rule: the task names rows of [vx, vy, vz, wx, wy, wz], each once, in `base` or `tool`.
fn check_task(task: &TaskInput, cx: &mut Ctxt) -> Option<Task> {
    let mut rows = Vec::new();
    for r in &task.rows {
        let name = r.to_string();
        match symbol::TASK_ROWS.iter().position(|t| *t == name) {
            Some(i) if rows.contains(&i) => cx.error(r.span(), format!("task row `{name}` is named twice")),
            Some(i) => rows.push(i),
            None => {
                let hint = nearest(&name, symbol::TASK_ROWS).map(|k| format!("; did you mean `{k}`?")).unwrap_or_default();
                cx.error(r.span(), format!("unknown task row `{name}`: the rows are `vx`, `vy`, `vz` (linear velocity), `wx`, `wy`, `wz` (angular velocity), and Euler-angle rates `roll`, `pitch`, `yaw` or `phi`, `theta`, `psi` (ZYZ){hint}"));
            }
        }
    }
    if task.rows.is_empty() {
        cx.error(task.key_span, "the task names no rows: list some of `vx, vy, vz, wx, wy, wz`");
    }
    let sets: Vec<usize> = rows.iter().filter(|&&r| r >= 6).map(|&r| (r - 6) / 3).collect();
    if sets.windows(2).any(|w| w[0] != w[1]) {
        cx.error(task.key_span, "the task mixes roll-pitch-yaw rates (`roll, pitch, yaw`) with ZYZ rates (`phi, theta, psi`): use one set of Euler angles");
    }
    let euler = !sets.is_empty();
    let frame = match task.frame.as_ref().map(|f| f.to_string()) {
        None => TaskFrame::Base,
        Some(f) if f == symbol::FRAME_BASE => TaskFrame::Base,
        Some(f) if f == symbol::FRAME_TOOL => TaskFrame::Tool,
        Some(f) => {
            let span = task.frame.as_ref().map(|i| i.span()).unwrap_or(task.key_span);
            cx.error(span, format!("unknown frame `{f}`: a task is expressed `in base` or `in tool`"));
            TaskFrame::Base
        }
    };
    if euler && frame == TaskFrame::Tool {
        let span = task.frame.as_ref().map(|i| i.span()).unwrap_or(task.key_span);
        cx.error(span, "Euler-angle rates describe the tool's orientation in the base frame: write the task `in base`");
    }
    Some(Task { rows, frame })
}

/// Rule: a robot comes from a URDF or from a DH table, not both; with a URDF only `task`
/// may be given besides.
fn check_urdf(input: &RobotInput, entries: &Entries, urdf: &crate::urdf::UrdfInput, mut cx: Ctxt) -> syn::Result<Robot> {
    let table_only = [
        (entries.convention.map(|c| c.span()), symbol::CONVENTION),
        (entries.links.map(|t| t.key_span), symbol::LINKS),
        (entries.params.and_then(|p| p.first()).map(|p| p.span()), symbol::PARAMS),
        (entries.tool.map(|r| r.span), symbol::TOOL),
        (entries.base.map(|r| r.span), symbol::BASE),
    ];
    for (span, key) in table_only {
        if let Some(span) = span {
            cx.error(span, format!("`{key}` belongs to a DH table, but this robot comes from a URDF: remove it (the URDF gives the chain, and `tip` names the tool frame)"));
        }
    }
    let task = entries.task.and_then(|t| check_task(t, &mut cx));
    let loaded = crate::urdf::load(urdf).map_err(|e| cx.push(e)).ok();
    cx.finish()?;
    let Some(loaded) = loaded else {
        return Err(syn::Error::new(urdf.file.span(), "the URDF could not be loaded"));
    };
    Ok(Robot {
        attrs: input.attrs.clone(),
        vis: input.vis.clone(),
        name: input.name.clone(),
        convention: Convention::Urdf,
        params: Vec::new(),
        joints: loaded.joints,
        angles: loaded.angles,
        links: Vec::new(),
        tool: None,
        base: None,
        task,
        outputs: Outputs::ALL,
        urdf: Some(loaded.chain),
    })
}

/// Checks the whole input and builds the robot, reporting every independent mistake.
pub fn check(input: &RobotInput) -> syn::Result<Robot> {
    let mut cx = Ctxt::default();
    let entries = collect_entries(input, &mut cx);
    if let Some(urdf) = entries.urdf {
        return check_urdf(input, &entries, urdf, cx);
    }
    let convention = check_convention(input, entries.convention, &mut cx);
    let params = check_params(entries.params.unwrap_or(&[]), &mut cx);
    let Some(table) = entries.links else {
        cx.error(input.name.span(), "missing the DH table: `links: [ (alpha, a, d, theta), (0, 0, 0, q1), ... ];`");
        cx.finish()?;
        return Err(syn::Error::new(input.name.span(), "missing the DH table"));
    };
    let order = check_header(table, &mut cx);
    if table.rows.is_empty() {
        cx.error(table.bracket_span, "the table has no rows: a robot needs at least one joint, e.g. `(0, 0, 0, q1)`");
    }
    if table.rows.len() > symbol::MAX_JOINTS {
        cx.error(table.bracket_span, format!("{} joints: the macro supports at most {}", table.rows.len(), symbol::MAX_JOINTS));
    }
    let mut b = Builder { params: &params, joints: Vec::new(), angles: Vec::new() };
    let mut links = Vec::new();
    let mut frames = BTreeMap::new();
    if let Some(order) = order {
        for (i, row) in table.rows.iter().enumerate().take(symbol::MAX_JOINTS) {
            if let Some(cells) = row_cells(row, &order, &mut cx, &format!("row {}", i + 1)) {
                links.extend(check_row(&mut b, cells, row, None, &mut cx));
            }
        }
        for (what, row) in [("tool", entries.tool), ("base", entries.base)] {
            let Some(row) = row else { continue };
            if let Some(cells) = row_cells(row, &order, &mut cx, &format!("the {what} row")) {
                if let Some(link) = check_row(&mut b, cells, row, Some(what), &mut cx) {
                    frames.insert(what, link);
                }
            }
        }
    }
    if b.angles.len() > MAX_ANGLES {
        cx.error(table.bracket_span, format!("the table needs {} angles (joints plus constant angles that are not multiples of 90 degrees); the macro supports at most {MAX_ANGLES}", b.angles.len()));
    }
    let task = entries.task.and_then(|t| check_task(t, &mut cx));
    cx.finish()?;
    Ok(Robot {
        attrs: input.attrs.clone(),
        vis: input.vis.clone(),
        name: input.name.clone(),
        convention,
        params: params.clone(),
        joints: b.joints,
        angles: b.angles,
        links,
        tool: frames.remove("tool"),
        base: frames.remove("base"),
        task,
        outputs: Outputs::ALL,
        urdf: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nearest_suggests_close_names_only() {
        assert_eq!(nearest("l11", ["l1", "l2"]), Some("l1"));
        assert_eq!(nearest("modifed", [symbol::MODIFIED, symbol::STANDARD]), Some("modified"));
        assert_eq!(nearest("zzz", ["l1", "l2"]), None);
    }
}
