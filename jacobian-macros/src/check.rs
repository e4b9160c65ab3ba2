//! [`RobotInput`] -> [`Robot`]: the rules across cells and rows. Every rule is a small
//! `check_*` function; errors are collected in a [`Ctxt`] so that a user sees every bad cell
//! of a table at once, each pointing at its own tokens. A rule that depends on another part
//! of the input (the generate entry on the task, a row on the header) is skipped when that
//! part is already in error, so that one mistake gives one message.

use crate::ast::{Cell, RobotInput, Row, Table, TaskInput, Value};
use crate::cell::{self, Linear};
use crate::model::*;
use crate::symbol::{self, column_alias, letters, nearest, typo_of};
use crate::symbolic::poly::{Atom, Poly, MAX_ANGLES};
use crate::symbolic::number::Number;
use proc_macro2::{Span, TokenStream, TokenTree};
use std::collections::BTreeMap;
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
    tool: Option<&'a Row>,
    base: Option<&'a Row>,
    task: Option<&'a TaskInput>,
    generate: Option<&'a [Ident]>,
    urdf: Option<&'a crate::urdf::UrdfInput>,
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
            Value::Urdf(u) => out.urdf = Some(u),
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

/// Rule: the table opens with a header row naming the four columns in the order used.
/// Books print them in different orders (Craig: alpha, a, d, theta; many standard tables:
/// theta, d, a, alpha), so the order is never assumed. Returns, for alpha, a, d and theta,
/// the position of its cell in the rows.
fn check_header(table: &Table, cx: &mut Ctxt) -> Option<[usize; 4]> {
    let Some(header) = &table.header else {
        let first = table.rows.first()?;
        cx.error(
            first.span,
            "the table's first row must name the columns: add a header row such as `(alpha, a, d, theta),` in the order the rows use (books order them differently, so the macro never assumes one)",
        );
        return None;
    };
    let mut positions = [usize::MAX; 4];
    let mut ok = true;
    for (at, cell) in header.cells.iter().enumerate() {
        let name = crate::parse::bare_ident(cell).unwrap_or_default();
        match symbol::COLUMNS.iter().position(|c| *c == name) {
            Some(col) if positions[col] == usize::MAX => positions[col] = at,
            Some(_) => {
                let missing: Vec<&str> = (0..4).filter(|&c| positions[c] == usize::MAX).map(|c| symbol::COLUMNS[c]).collect();
                cx.push(cell.error(format!("column `{name}` is named twice in the header; the header names each of `alpha`, `a`, `d`, `theta` once (missing: {})", list(&missing))));
                ok = false;
            }
            None => {
                let hint = column_alias(&name).map(|k| format!("did you mean `{k}`? ")).unwrap_or_default();
                cx.push(cell.error(format!("unknown column `{name}`: {hint}the columns are `alpha`, `a`, `d` and `theta`")));
                ok = false;
            }
        }
    }
    if !ok {
        return None;
    }
    let missing: Vec<&str> = (0..4).filter(|&c| positions[c] == usize::MAX).map(|c| symbol::COLUMNS[c]).collect();
    if !missing.is_empty() {
        cx.error(
            header.span,
            format!("the header names {} columns and lacks {}: it names all four of `alpha`, `a`, `d`, `theta`, in the order the rows use", header.cells.len(), list(&missing)),
        );
        return None;
    }
    Some(positions)
}

/// The header's column order as written, for messages: `theta, d, a, alpha`.
fn order_text(order: &[usize; 4]) -> String {
    let mut cols: Vec<(usize, &str)> = order.iter().zip(symbol::COLUMNS).map(|(&at, c)| (at, c)).collect();
    cols.sort();
    cols.iter().map(|(_, c)| *c).collect::<Vec<_>>().join(", ")
}

/// Rule: a row has one cell per column. `(0, l1, q2)` -> "row 2 has 3 cells ...".
fn check_row_width<'a>(row: &'a Row, order: &[usize; 4], what: &str, cx: &mut Ctxt) -> Option<[&'a Cell; 4]> {
    let n = row.cells.len();
    let columns = order_text(order);
    if n < 4 {
        cx.error(
            row.span,
            format!("{what} has {n} cell{} but the header names 4 columns ({columns}): write one cell per column, `0` for an empty one", if n == 1 { "" } else { "s" }),
        );
        return None;
    }
    if n > 4 {
        let extra = &row.cells[4..];
        let first = extra.first().and_then(|c| c.tokens.clone().into_iter().next()).map(|t| t.span()).unwrap_or(row.span);
        let last = extra.last().and_then(|c| c.tokens.clone().into_iter().last()).map(|t| t.span()).unwrap_or(row.span);
        cx.push(error_from_to(
            first,
            last,
            format!("{what} has {n} cells but the header names 4 columns ({columns}): remove the extra cell{}", if n == 5 { "" } else { "s" }),
        ));
        return None;
    }
    Some(order.map(|at| &row.cells[at]))
}

/// A row whose cells all evaluated, in the order alpha, a, d, theta.
struct Scanned<'a> {
    what: String,
    row: &'a Row,
    lins: [Linear; 4],
}

/// Evaluates the four cells; every bad cell is reported.
fn scan<'a>(row: &'a Row, order: &[usize; 4], what: String, cx: &mut Ctxt) -> Option<Scanned<'a>> {
    let cells = check_row_width(row, order, &what, cx)?;
    let mut lins = Vec::new();
    for c in cells {
        match cell::evaluate_cell(c) {
            Ok(l) => lins.push(l),
            Err(e) => cx.push(e),
        }
    }
    let lins: [Linear; 4] = lins.try_into().ok()?;
    Some(Scanned { what, row, lins })
}

/// A name in a cell that is not a declared parameter.
#[derive(Clone)]
struct Name {
    name: String,
    span: Span,
    column: usize,
    coef: Number,
}

fn unknown_names(s: &Scanned, params: &[Ident]) -> Vec<Name> {
    let mut out = Vec::new();
    for (column, lin) in s.lins.iter().enumerate() {
        for (name, &(coef, span)) in &lin.symbols {
            if !params.iter().any(|p| p == name) {
                out.push(Name { name: name.clone(), span, column, coef });
            }
        }
    }
    out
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

    /// A length cell (`a`, `d`): constants and parameters, plus the prismatic joint variable.
    fn length(&mut self, lin: &Linear, column: usize, joint: Option<usize>, cx: &mut Ctxt) -> Poly {
        if !lin.pi.is_zero() {
            let span = lin.angle_span.unwrap_or_else(Span::call_site);
            let col = symbol::COLUMNS[column];
            cx.error(span, format!("an angle in the `{col}` column: `a` and `d` are lengths, so write a number or a parameter here (angles go in `alpha` and `theta`)"));
        }
        let mut p = Poly::constant(lin.constant);
        for (name, (coef, _)) in &lin.symbols {
            let atom = match self.param_index(name) {
                Some(i) => Atom::Param(i as u16),
                None => match joint {
                    Some(j) => Atom::Slide(j as u16),
                    None => continue, // reported by the caller
                },
            };
            p = &p + &Poly::atom(atom).scale(*coef);
        }
        p
    }

    /// An angle cell. A joint's cell gets a base angle (its offset computed with it at run
    /// time, quarter turns kept exact); a constant cell is exact quarter turns or numbers
    /// (see [`TrigCell::constant`]); only an angle involving a parameter gets a symbol.
    fn angle(&mut self, lin: &Linear, joint: Option<(usize, i8)>) -> TrigCell {
        let mut offset = Offset { radians: lin.constant, pi: lin.pi, params: Vec::new() };
        for (name, (coef, _)) in &lin.symbols {
            if let Some(i) = self.param_index(name) {
                offset.params.push((i, *coef));
            }
        }
        // Exactly a multiple of 90 degrees: folded into the trig, exact (cos 90deg = 0).
        let quarter = (offset.pi * Number::int(2)).rem_euclid_int(4);
        let exact = offset.radians.is_zero() && offset.params.is_empty();
        let (quarter_turns, residual) = match (exact, quarter) {
            (true, Some(k)) => (k as u8, Offset::default()),
            _ => (0, offset),
        };
        let source = match joint {
            Some((joint, sign)) => AngleSource::Joint { joint, sign, offset: residual },
            None if residual.is_zero() => return TrigCell::quarter(quarter_turns),
            None if residual.params.is_empty() => return TrigCell::constant(residual.radians, residual.pi),
            None => AngleSource::Constant(residual),
        };
        let label = match &source {
            AngleSource::Joint { joint, .. } => (joint + 1).to_string(),
            AngleSource::Constant(_) => format!("k{}", self.angles.len() + 1),
        };
        if self.angles.len() < MAX_ANGLES {
            self.angles.push(BaseAngle { label, source });
        } else {
            // Counted only; `check` reports the table as too large.
            self.angles.push(BaseAngle { label, source: AngleSource::Constant(Offset::default()) });
        }
        TrigCell::of_base(self.angles.len() - 1, quarter_turns)
    }

    /// The link of a row whose names are all parameters except `joint` (name, column, sign).
    fn link(&mut self, s: &Scanned, joint: Option<(usize, usize, i8)>, cx: &mut Ctxt) -> Link {
        let alpha = self.angle(&s.lins[0], None);
        let a = self.length(&s.lins[1], 1, None, cx);
        let slide = joint.filter(|j| j.1 == 2).map(|j| j.0);
        let turn = joint.filter(|j| j.1 == 3).map(|j| (j.0, j.2));
        let d = self.length(&s.lins[2], 2, slide, cx);
        let theta = self.angle(&s.lins[3], turn);
        Link { alpha, a, d, theta }
    }
}

/// Where each name first appears in a `d` or `theta` cell of the table: that row owns it as
/// its joint variable.
fn owners(scans: &[Option<Scanned>], params: &[Ident]) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    for (i, s) in scans.iter().enumerate() {
        let Some(s) = s else { continue };
        for n in unknown_names(s, params) {
            if n.column >= 2 {
                out.entry(n.name).or_insert(i);
            }
        }
    }
    out
}

/// The example parameter list with `name` added, for "declare it" hints.
fn declare_hint(name: &str, params: &[Ident]) -> String {
    let mut all: Vec<String> = params.iter().map(|p| p.to_string()).collect();
    all.push(name.to_string());
    format!("`params: {};`", all.join(", "))
}

/// Rule: `alpha` and `a` are constants of the link: every name there is a parameter.
/// `(0, l11, 0, q2)` -> "unknown name `l11` ...: did you mean the parameter `l1`?";
/// `(q1, 0, 0, 0)` -> "joint variables go in `theta` or `d`".
fn check_constant_name(n: &Name, owner: Option<usize>, row_has_joint: bool, params: &[Ident], what: &str, cx: &mut Ctxt) {
    let col = symbol::COLUMNS[n.column];
    let message = match (typo_of(&n.name, params), owner) {
        (Some(p), _) => format!("unknown name `{}` in the `{col}` column: did you mean the parameter `{p}`?", n.name),
        (None, Some(row)) => format!(
            "`{}` is the joint variable of row {}, but `{col}` is a constant of the link (a joint moves only `theta` or `d`): write a number or a declared parameter here",
            n.name,
            row + 1
        ),
        (None, None) if !row_has_joint => format!(
            "`{}` in the `{col}` column: a joint variable goes in `theta` (revolute) or `d` (prismatic); if `{}` is a constant, declare it: {}",
            n.name,
            n.name,
            declare_hint(&n.name, params)
        ),
        (None, None) => format!(
            "unknown name `{}` in the `{col}` column of {what}: declare it as a link parameter, {}",
            n.name,
            declare_hint(&n.name, params)
        ),
    };
    cx.error(n.span, message);
}

/// Rule: a `tool:` or `base:` row is a constant transform: every name is a parameter.
fn check_frame_names(s: &Scanned, owners: &BTreeMap<String, usize>, params: &[Ident], cx: &mut Ctxt) -> bool {
    let names = unknown_names(s, params);
    for n in &names {
        let col = symbol::COLUMNS[n.column];
        let message = match (typo_of(&n.name, params), owners.get(&n.name)) {
            (Some(p), _) => format!("unknown name `{}` in {}: did you mean the parameter `{p}`?", n.name, s.what),
            (None, Some(row)) => format!(
                "`{}` is the joint variable of row {}, but {} is a constant transform: write numbers or parameters in its `{col}` cell",
                n.name,
                row + 1,
                s.what
            ),
            (None, None) => format!("unknown name `{}` in {}: declare it as a link parameter, {}", n.name, s.what, declare_hint(&n.name, params)),
        };
        cx.error(n.span, message);
    }
    names.is_empty()
}

/// Where a constant transform written as a row of the table can go instead.
fn constant_row_advice(index: usize, rows: usize, row: &Row) -> String {
    let text = |c: &Cell| {
        let t = c.tokens.to_string();
        t.strip_prefix("- ").map(|rest| format!("-{rest}")).unwrap_or(t)
    };
    let cells: Vec<String> = row.cells.iter().map(text).collect();
    let cells = cells.join(", ");
    if index == 0 && rows > 1 {
        format!("if this row is a constant transform before the first joint, write it as `base: ({cells});` after the table")
    } else if index + 1 == rows {
        format!("if this row is a constant transform after the last joint, write it as `tool: ({cells});` after the table")
    } else {
        "a constant transform between two joints cannot be a row of its own: every row of the table is one joint".to_string()
    }
}

/// Rule: each row has exactly one joint variable, in `theta` (revolute) or `d` (prismatic),
/// as `q` or `-q` plus constants; it is not another row's variable, and every other name is
/// a declared parameter.
/// `(0, l1, d3, q3 + q4)` -> "row 3 has two joint variables"; `(0, l1, 0, 0)` -> "no joint
/// variable"; `q2` in rows 2 and 3 -> "`q2` is already the joint variable of row 2".
fn check_row(b: &mut Builder, index: usize, s: &Scanned, ctx: &RowContext, cx: &mut Ctxt) -> Option<Link> {
    let names = unknown_names(s, b.params);
    let errors_before = cx.count();
    let (constants, movers): (Vec<Name>, Vec<Name>) = names.into_iter().partition(|n| n.column < 2);
    // Names another row owns are that row's joint variable, reused here.
    let (own, reused): (Vec<Name>, Vec<Name>) = movers.into_iter().partition(|n| ctx.owners.get(&n.name) == Some(&index));
    for n in &reused {
        let row = ctx.owners.get(&n.name).copied().unwrap_or(0);
        let fix = fresh_name(&n.name, index, ctx.owners);
        cx.error(n.span, format!("`{}` is already the joint variable of row {}: give each joint its own variable{fix}", n.name, row + 1));
    }
    let mut own = own;
    if own.len() >= 2 {
        // With two candidates, one that is a misspelt parameter is not a joint variable.
        let (typos, rest): (Vec<Name>, Vec<Name>) = own.iter().cloned().partition(|n| typo_of(&n.name, b.params).is_some());
        if rest.len() <= 1 {
            for n in &typos {
                let p = typo_of(&n.name, b.params).map(|p| p.to_string()).unwrap_or_default();
                cx.error(n.span, format!("unknown name `{}` in the `{}` column: did you mean the parameter `{p}`?", n.name, symbol::COLUMNS[n.column]));
            }
            own = rest;
        }
    }
    for n in &constants {
        check_constant_name(n, ctx.owners.get(&n.name).copied(), !own.is_empty(), b.params, &s.what, cx);
    }
    let joint = match own.as_slice() {
        [] => {
            if cx.count() == errors_before {
                report_no_joint(index, s, ctx, cx);
            }
            return None;
        }
        [one] => one.clone(),
        [first, second, ..] if first.name == second.name => {
            cx.error(
                second.span,
                format!("`{}` is in both `d` and `theta`: a joint is revolute (its variable in `theta`) or prismatic (in `d`), not both", first.name),
            );
            return None;
        }
        [first, second, ..] => {
            // Call the one in `theta` the joint (revolute joints are the common case).
            let (joint, other) = if second.column == 3 && first.column != 3 { (second, first) } else { (first, second) };
            cx.error(
                other.span,
                format!(
                    "{} has two joint variables, `{}` and `{}`: a row is one joint; if `{}` is a link constant, declare it: {}",
                    s.what,
                    joint.name,
                    other.name,
                    other.name,
                    declare_hint(&other.name, b.params)
                ),
            );
            return None;
        }
    };
    let sign = if joint.coef == Number::ONE {
        1
    } else if joint.coef == -Number::ONE {
        -1
    } else {
        let col = symbol::COLUMNS[joint.column];
        cx.error(
            joint.span,
            format!("the joint variable `{0}` must appear as `{0}` or `-{0}` (plus constants) in `{col}`: the table's joint variable is the joint's own displacement", joint.name),
        );
        return None;
    };
    let kind = if joint.column == 3 { JointKind::Revolute } else { JointKind::Prismatic };
    let index = b.joints.len();
    b.joints.push(Joint { name: ident(&joint.name, joint.span), kind, sign });
    if cx.count() != errors_before {
        return None;
    }
    Some(b.link(s, Some((index, joint.column, sign)), cx))
}

/// `q3` for a reused `q2` in row 3, when nothing else is called that.
fn fresh_name(name: &str, index: usize, owners: &BTreeMap<String, usize>) -> String {
    let stem = letters(name);
    let fresh = format!("{stem}{}", index + 1);
    if stem.is_empty() || fresh == name || owners.contains_key(&fresh) {
        String::new()
    } else {
        format!(", e.g. `{fresh}`")
    }
}

/// What every row's check needs to know about the whole table.
struct RowContext<'a> {
    owners: &'a BTreeMap<String, usize>,
    rows: usize,
    /// For each parameter, in how many rows (and tool/base rows) it appears.
    uses: &'a BTreeMap<String, usize>,
    params_decl: &'a [Ident],
}

/// A row without a joint variable: either a parameter shadows the intended joint variable,
/// or the row is a constant transform.
fn report_no_joint(index: usize, s: &Scanned, ctx: &RowContext, cx: &mut Ctxt) {
    for column in [3, 2] {
        for (name, (coef, _)) in &s.lins[column].symbols {
            let once = ctx.uses.get(name) == Some(&1);
            if once && coef.abs() == Number::ONE {
                if let Some(decl) = ctx.params_decl.iter().find(|p| *p == name) {
                    cx.error(
                        decl.span(),
                        format!(
                            "parameter `{name}` shadows the joint variable of row {}: joint variables are not declared; remove `{name}` from `params`",
                            index + 1
                        ),
                    );
                    return;
                }
            }
        }
    }
    cx.error(
        s.row.span,
        format!(
            "{} has no joint variable: write the joint's variable in `theta` (revolute, e.g. `q{}`) or `d` (prismatic); {}",
            s.what,
            index + 1,
            constant_row_advice(index, ctx.rows, s.row)
        ),
    );
}

/// How many scanned rows use each name.
fn name_uses(scans: &[&Scanned]) -> BTreeMap<String, usize> {
    let mut out = BTreeMap::new();
    for s in scans {
        let mut names: Vec<&String> = s.lins.iter().flat_map(|l| l.symbols.keys()).collect();
        names.sort();
        names.dedup();
        for n in names {
            *out.entry(n.clone()).or_insert(0) += 1;
        }
    }
    out
}

/// Rule: the task names rows of [vx, vy, vz, wx, wy, wz], each once, in `base` or `tool`.
/// `task: [vx, vw]` -> "unknown task row `vw` ...".
fn check_task(task: &TaskInput, cx: &mut Ctxt) -> Option<Task> {
    let before = cx.count();
    let mut rows = Vec::new();
    for r in &task.rows {
        let name = r.to_string();
        match symbol::TASK_ROWS.iter().position(|t| *t == name) {
            Some(i) if rows.contains(&i) => cx.error(r.span(), format!("task row `{name}` is named twice: remove this `{name}`")),
            Some(i) => rows.push(i),
            None => {
                let hint = nearest(&name, symbol::TASK_ROWS).map(|k| format!("did you mean `{k}`? ")).unwrap_or_default();
                cx.error(r.span(), format!("unknown task row `{name}`: {hint}the rows are `vx`, `vy`, `vz` (linear velocity), `wx`, `wy`, `wz` (angular velocity), and Euler-angle rates `roll`, `pitch`, `yaw` or `phi`, `theta`, `psi` (ZYZ)"));
            }
        }
    }
    if task.rows.is_empty() {
        cx.error(task.bracket_span, "the task names no rows: list some of `vx, vy, vz, wx, wy, wz`, or remove the `task` entry");
    }
    let sets: Vec<usize> = rows.iter().filter(|&&r| r >= 6).map(|&r| (r - 6) / 3).collect();
    if sets.windows(2).any(|w| w[0] != w[1]) {
        cx.error(task.bracket_span, "the task mixes roll-pitch-yaw rates (`roll, pitch, yaw`) with ZYZ rates (`phi, theta, psi`): use one set of Euler angles");
    }
    let euler = !sets.is_empty();
    let frame = match task.frame.as_ref() {
        None => TaskFrame::Base,
        Some(f) if f == symbol::FRAME_BASE => TaskFrame::Base,
        Some(f) if f == symbol::FRAME_TOOL => TaskFrame::Tool,
        Some(f) => {
            let hint = nearest(&f.to_string(), [symbol::FRAME_BASE, symbol::FRAME_TOOL]).map(|k| format!("did you mean `in {k}`? ")).unwrap_or_default();
            cx.error(f.span(), format!("unknown frame `{f}`: {hint}a task is expressed `in base` (the fixed frame) or `in tool`"));
            TaskFrame::Base
        }
    };
    if euler && frame == TaskFrame::Tool {
        let span = task.frame.as_ref().map(|i| i.span()).unwrap_or(task.bracket_span);
        cx.error(span, "Euler-angle rates describe the tool's orientation in the base frame: write the task `in base`");
    }
    (cx.count() == before).then_some(Task { rows, frame })
}

/// A square task to suggest for `dof` joints.
fn example_task(dof: usize) -> Option<&'static str> {
    ["[wz]", "[vx, vy]", "[vx, vy, wz]", "[vx, vy, vz, wz]", "[vx, vy, vz, wx, wy]", "[vx, vy, vz, wx, wy, wz]"].get(dof.checked_sub(1)?).copied()
}

/// Rule: `generate:` names optional methods, each once, and each needs a square task (as many
/// rows as joints). `generate: det;` with `task: [vx, vy]` on 3 joints -> "`det` needs a square
/// task: [vx, vy] has 2 rows for 3 joints".
fn check_generate(items: &[Ident], task: Option<&TaskInput>, task_known: bool, dof: Option<usize>, cx: &mut Ctxt) -> Outputs {
    let mut out = Outputs { det: false, inverse: false, joint_rates: false, singularity: false };
    let mut seen: Vec<&str> = Vec::new();
    for item in items {
        let name = item.to_string();
        let Some(known) = symbol::OUTPUTS.iter().copied().find(|k| *k == name) else {
            let hint = symbol::output_alias(&name).map(|k| format!("did you mean `{k}`? ")).unwrap_or_default();
            cx.error(item.span(), format!("unknown method `{name}` in `generate`: {hint}the optional methods are {}", list(&symbol::OUTPUTS)));
            continue;
        };
        if seen.contains(&known) {
            cx.error(item.span(), format!("`{name}` is named twice in `generate`: remove this `{name}`"));
            continue;
        }
        seen.push(known);
        match known {
            symbol::DET => out.det = true,
            symbol::INVERSE => out.inverse = true,
            symbol::JOINT_RATES => out.joint_rates = true,
            _ => out.singularity = true,
        }
        let Some(n) = dof else { continue };
        if let Some(why) = not_square(&name, task, task_known, n) {
            cx.error(item.span(), why);
        }
    }
    out
}

/// What to call instead of `method` on a task with fewer rows than joints.
fn redundant_alternative(method: &str) -> &'static str {
    match method {
        symbol::DET => "`jacobian::redundancy::manipulability(&arm.task_jacobian(&q))` measures how far it is from a singularity",
        symbol::INVERSE => "`jacobian::redundancy::pseudo_inverse(&arm.task_jacobian(&q), 1e-10)` gives the pseudo-inverse",
        symbol::JOINT_RATES => "`jacobian::redundancy::min_norm_rates(&arm.task_jacobian(&q), &v)` gives the minimum-norm rates (`damped_least_squares` near singularities)",
        _ => "`jacobian::redundancy::manipulability` or `rank` of `arm.task_jacobian(&q)` detects singular configurations",
    }
}

/// Why `method` cannot be generated for this task, if it cannot.
fn not_square(method: &str, task: Option<&TaskInput>, task_known: bool, n: usize) -> Option<String> {
    let instead = redundant_alternative(method);
    let Some(task) = task else {
        return Some(match example_task(n) {
            Some(example) => format!(
                "`{method}` needs a square task, and there is no `task:` entry: add one with as many rows as joints ({n}), e.g. `task: {example} in base;`"
            ),
            None => format!(
                "`{method}` needs a square task, but a robot with {n} joints has none (a task has at most 6 rows): remove `{method}`; with a `task:` entry, {instead}"
            ),
        });
    };
    let m = task.rows.len();
    if !task_known || m == n {
        return None;
    }
    let rows = task.rows.iter().map(|r| r.to_string()).collect::<Vec<_>>().join(", ");
    let plural = if m == 1 { "row" } else { "rows" };
    let joints = if n == 1 { "joint" } else { "joints" };
    Some(if m < n {
        format!("`{method}` needs a square task: [{rows}] has {m} {plural} for {n} {joints}; remove `{method}`: for this redundant arm {instead}")
    } else {
        format!("`{method}` needs a square task: [{rows}] has {m} {plural} for {n} {joints}; keep {n} of the rows, or remove `{method}` and use `jacobian::redundancy::min_norm_rates` for least-squares rates")
    })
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

/// The table's rows and the tool and base rows, checked and built.
#[derive(Default)]
struct Built {
    links: Vec<Link>,
    tool: Option<Link>,
    base: Option<Link>,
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
            if crate::parse::is_header(row) {
                row_cx.error(row.span, "a second header row: the header comes once, first in the table");
                return (None, row_cx);
            }
            (scan(row, &order, format!("row {}", i + 1), &mut row_cx), row_cx)
        })
        .unzip();
    let mut frame_cx = Ctxt::default();
    let frame_rows: Vec<(&str, Scanned)> = [(symbol::TOOL, e.tool), (symbol::BASE, e.base)]
        .into_iter()
        .filter_map(|(what, row)| Some((what, scan(row?, &order, format!("the {what} row"), &mut frame_cx)?)))
        .collect();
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
            let link = b.link(s, None, cx);
            match *what {
                symbol::TOOL => out.tool = Some(link),
                _ => out.base = Some(link),
            }
        }
    }
    out
}

/// Rule: a robot comes from a URDF or from a DH table, not both; with a URDF only `task`
/// may be given besides.
fn check_urdf(input: &RobotInput, entries: &Entries, urdf: &crate::urdf::UrdfInput, mut cx: Ctxt) -> syn::Result<Robot> {
    let table_only = [
        (entries.convention.map(|c| c.span()), symbol::CONVENTION),
        (entries.links.map(|t| t.bracket_span), symbol::LINKS),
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
    let dof = loaded.as_ref().map(|l| l.joints.len());
    let outputs = match entries.generate {
        Some(generate) => check_generate(generate, entries.task, task.is_some() || entries.task.is_none(), dof, &mut cx),
        None => Outputs::ALL,
    };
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
        bases: Robot::identity_bases(&loaded.angles),
        angles: loaded.angles,
        links: Vec::new(),
        tool: None,
        base: None,
        task,
        outputs,
        urdf: Some(loaded.chain),
    })
}

/// Checks the whole input and builds the robot, reporting every independent mistake, in
/// the order of the input.
pub fn check(input: &RobotInput) -> syn::Result<Robot> {
    let mut cx = Ctxt::default();
    let entries = collect_entries(input, &mut cx);
    if let Some(urdf) = entries.urdf {
        return check_urdf(input, &entries, urdf, cx);
    }
    let convention = check_convention(input, &entries, &mut cx);
    let params = check_params(entries.params.unwrap_or(&[]), &mut cx);
    let mut b = Builder { params: &params, joints: Vec::new(), angles: Vec::new() };
    let built = match entries.links {
        Some(table) => check_table(table, &entries, &mut b, &mut cx),
        None => {
            if !entries.broken.contains(&symbol::LINKS) {
                cx.error(input.name.span(), "missing the DH table: add `links: [ (alpha, a, d, theta), (0, 0, 0, q1), ... ];`");
            }
            Built::default()
        }
    };
    if b.angles.len() > MAX_ANGLES {
        let span = entries.links.map(|t| t.bracket_span).unwrap_or_else(|| input.name.span());
        cx.error(
            span,
            format!(
                "the table needs {} angles (one per revolute joint, plus each constant angle that is not a multiple of 90 degrees) and the macro supports at most {MAX_ANGLES}: write constant angles as multiples of 90 degrees where the robot allows it, or use a `jacobian::DhChain` at run time",
                b.angles.len()
            ),
        );
    }
    let task = entries.task.and_then(|t| check_task(t, &mut cx));
    let outputs = match entries.generate {
        Some(generate) => {
            let task_known = entries.task.is_some() && task.is_some();
            let dof = entries.links.map(|t| t.rows.len()).filter(|&n| n > 0 && !entries.broken.contains(&symbol::TASK));
            check_generate(generate, entries.task, task_known, dof, &mut cx)
        }
        None => Outputs::ALL,
    };
    cx.finish()?;
    Ok(Robot {
        attrs: input.attrs.clone(),
        vis: input.vis.clone(),
        name: input.name.clone(),
        convention,
        params: params.clone(),
        joints: b.joints,
        bases: Robot::identity_bases(&b.angles),
        angles: b.angles,
        links: built.links,
        tool: built.tool,
        base: built.base,
        task,
        outputs,
        urdf: None,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn check_str(source: &str) -> syn::Result<Robot> {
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
        assert_eq!(outputs, Some(Outputs { det: true, inverse: false, joint_rates: true, singularity: false }));
        let none = check_str(&format!("{TWO_LINK} generate: ;")).map(|r| r.outputs).ok();
        assert_eq!(none, Some(Outputs { det: false, inverse: false, joint_rates: false, singularity: false }));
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
        assert_eq!(robot.joint_sign(0), -1);
    }

    #[test]
    fn generate_needs_a_square_task() {
        let source = TWO_LINK.replace("[vx, vy]", "[vx]") + " generate: inverse;";
        let m = messages(&source);
        assert!(m.len() == 1 && m[0].contains("`inverse` needs a square task: [vx] has 1 row for 2 joints"), "{m:?}");
    }
}
