//! The parse stage. In: the macro's tokens (and the URDF file they name). Out: [`RobotInput`],
//! plain structs that keep every token (`ast`; the file as read: `urdf`).
//!
//! Only the shape is checked here; meaning is `check`'s job, so
//! that as many mistakes as possible are reported together. For the same reason the parser
//! recovers where the input has natural boundaries: an entry that does not parse is skipped
//! to its `;`, and a cell that does not parse is kept as an error in its row.

pub mod ast;
pub mod expr;
pub mod urdf;

use crate::parse::ast::{Cell, Entry, RobotInput, Row, Table, TaskInput, Value};
use crate::symbol;
use proc_macro2::{Span, TokenStream, TokenTree};
use syn::ext::IdentExt;
use syn::parse::{Parse, ParseStream};
use syn::{bracketed, parenthesized, Attribute, Expr, Ident, Token, Visibility};

impl Parse for RobotInput {
    fn parse(input: ParseStream) -> syn::Result<Self> {
        let attrs = input.call(Attribute::parse_outer)?;
        let vis: Visibility = input.parse()?;
        if !input.peek(Token![struct]) {
            return Err(input.error("expected `struct Name;` first, e.g. `pub struct TwoLink;`"));
        }
        input.parse::<Token![struct]>()?;
        let name: Ident = input.parse()?;
        if input.peek(syn::token::Brace) || input.peek(Token![<]) || input.peek(syn::token::Paren) {
            return Err(input.error(
                "write the robot's struct as `struct Name;`: its fields are the `params`, and it is generic over the scalar type by itself",
            ));
        }
        if !input.peek(Token![;]) {
            return Err(input.error(format!("expected `;` after `struct {name}`")));
        }
        input.parse::<Token![;]>()?;
        let mut entries = Vec::new();
        let mut broken = Vec::new();
        while !input.is_empty() {
            let key = known_key(input);
            match parse_entry(input) {
                Ok(entry) => entries.push(entry),
                Err(e) => {
                    broken.push((key, e));
                    skip_past_semicolon(input);
                }
            }
        }
        Ok(RobotInput { attrs, vis, name, entries, broken })
    }
}

/// The keyword the next entry starts with, or means when misspelt (`parms`).
fn known_key(input: ParseStream) -> Option<&'static str> {
    let key = input.fork().call(Ident::parse_any).ok()?.to_string();
    symbol::KEYS.iter().copied().find(|k| key == *k).or_else(|| crate::symbol::nearest(&key, symbol::KEYS))
}

/// Error recovery: drops tokens up to and including the next top-level `;`.
fn skip_past_semicolon(input: ParseStream) {
    let _ = input.step(|cursor| {
        let mut rest = *cursor;
        while let Some((tt, next)) = rest.token_tree() {
            rest = next;
            if matches!(&tt, TokenTree::Punct(p) if p.as_char() == ';') {
                break;
            }
        }
        Ok(((), rest))
    });
}

fn parse_entry(input: ParseStream) -> syn::Result<Entry> {
    let key: Ident = input.call(Ident::parse_any)?;
    let Some(known) = symbol::KEYS.iter().copied().find(|k| key == k) else {
        let list = symbol::KEYS.map(|k| format!("`{k}`")).join(", ");
        let hint = crate::symbol::nearest(&key.to_string(), symbol::KEYS)
            .map(|k| format!("; did you mean `{k}`?"))
            .unwrap_or_default();
        return Err(syn::Error::new(key.span(), format!("unknown entry `{key}`: expected one of {list}{hint}")));
    };
    if known == symbol::FLOATING_BASE {
        if !input.peek(Token![;]) {
            return Err(input.error("`floating_base` takes no value: write `floating_base;`"));
        }
        input.parse::<Token![;]>()?;
        return Ok(Entry { value: Value::FloatingBase(key.span()), key });
    }
    if !input.peek(Token![:]) {
        return Err(input.error(format!("expected `:` after `{key}`, as in `{key}: ...;`")));
    }
    input.parse::<Token![:]>()?;
    let value = match known {
        symbol::CONVENTION => Value::Convention(parse_word(input, "`convention: modified;` or `convention: standard;`")?),
        symbol::PARAMS => Value::Params(parse_list(input, &key, "`params: l1, l2;`")?),
        symbol::LINKS => Value::Links(parse_table(input)?),
        symbol::TOOL => Value::Tool(parse_fixed(input, symbol::TOOL)?),
        symbol::BASE => Value::Base(parse_fixed(input, symbol::BASE)?),
        symbol::TASK => Value::Task(parse_task(input)?),
        symbol::URDF => Value::Urdf(parse_urdf(input)?),
        symbol::LIMITS => parse_limits(input)?,
        symbol::SNAP => Value::Snap(parse_value_cell(input)?),
        symbol::TIPS => Value::Tips(parse_tips(input)?),
        symbol::FRAMES => parse_frames(input)?,
        symbol::MASSES => parse_masses(input)?,
        symbol::JOINTS => parse_joints(input)?,
        symbol::FORWARD => parse_forward(input)?,
        symbol::TRANSFORM => parse_transform(input)?,
        _ => Value::Generate(parse_list(input, &key, "`generate: det, joint_rates;`")?),
    };
    if !input.peek(Token![;]) {
        return Err(input.error(format!("expected `;` after the `{key}` entry")));
    }
    input.parse::<Token![;]>()?;
    Ok(Entry { key, value })
}

/// A constant transform: one row `(0, l2, 0, 0)`, rows in brackets, or an origin
/// `xyz(..) rpy(..)`.
fn parse_fixed(input: ParseStream, key: &str) -> syn::Result<crate::parse::ast::FixedInput> {
    use crate::parse::ast::{FixedForm as Fixed, FixedInput};
    let example = format!("`{key}: (0, 0.1, 0, 0);` (a row in the table's columns), `{key}: [(..), (..)];` (rows applied in order) or `{key}: xyz(0.06, 0.26, 0.12) rpy(0, 0, 45deg);` (as a URDF origin)");
    if input.peek(syn::token::Paren) {
        let row = parse_row(input, &example)?;
        let span = row.span;
        return Ok(FixedInput { form: Fixed::Rows(vec![row]), span });
    }
    if input.peek(syn::token::Bracket) {
        let content;
        let bracket = bracketed!(content in input);
        let mut rows = Vec::new();
        while !content.is_empty() {
            rows.push(parse_row(&content, &example)?);
            if content.is_empty() {
                break;
            }
            content.parse::<Token![,]>()?;
        }
        if rows.is_empty() {
            return Err(syn::Error::new(bracket.span.join(), format!("no rows: write {example}")));
        }
        return Ok(FixedInput { form: Fixed::Rows(rows), span: bracket.span.join() });
    }
    let (mut xyz, mut rpy) = (None, None);
    let mut span = None;
    while input.peek(Ident) {
        let word: Ident = input.call(Ident::parse_any)?;
        let slot = match word.to_string().as_str() {
            symbol::XYZ => &mut xyz,
            symbol::RPY => &mut rpy,
            other => return Err(syn::Error::new(word.span(), format!("unknown part `{other}` of an origin: write `xyz(x, y, z)` and/or `rpy(roll, pitch, yaw)`"))),
        };
        if slot.is_some() {
            return Err(syn::Error::new(word.span(), format!("`{word}` is given twice")));
        }
        *slot = Some(parse_row(input, &example)?);
        span.get_or_insert(word.span());
    }
    match span {
        Some(span) => Ok(FixedInput { form: Fixed::Origin { xyz, rpy }, span }),
        None => Err(input.error(format!("expected a constant transform: {example}"))),
    }
}

/// `[camera = 4 xyz(0.05, 0, 0.1) rpy(0, 0, 90deg), ...]`
fn parse_frames(input: ParseStream) -> syn::Result<Value> {
    let example = "write `frames: [camera = 4 xyz(0.05, 0, 0.1) rpy(0, 0, 90deg)];`: each frame's name, the number of the link frame it is attached to, and its origin in that frame";
    let content;
    let bracket = bracketed!(content in input);
    let mut frames = Vec::new();
    while !content.is_empty() {
        let name: Ident = content.call(Ident::parse_any).map_err(|e| syn::Error::new(e.span(), format!("expected a frame's name: {example}")))?;
        content.parse::<Token![=]>().map_err(|e| syn::Error::new(e.span(), format!("expected `=` after `{name}`: {example}")))?;
        let link: syn::LitInt = content.parse().map_err(|e| syn::Error::new(e.span(), format!("expected the number of a link frame (0 for the table's base): {example}")))?;
        let fixed = parse_fixed(&content, symbol::FRAMES)?;
        frames.push(crate::parse::ast::FrameInput { name, link, fixed });
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>().map_err(|e| syn::Error::new(e.span(), format!("expected `,` between the frames: {example}")))?;
    }
    Ok(Value::Frames(frames, bracket.span.join()))
}

/// `[(2.0, 0, 0, 0.1), ...]`: one (mass, cx, cy, cz) row per link.
fn parse_masses(input: ParseStream) -> syn::Result<Value> {
    let example = "`masses: [(2.0, 0, 0, 0.1), ...];`, one (mass [kg], centre x, y, z in the link's frame) per link";
    if !input.peek(syn::token::Bracket) {
        return Err(input.error(format!("expected the masses in brackets: {example}")));
    }
    let content;
    let bracket = bracketed!(content in input);
    let mut rows = Vec::new();
    while !content.is_empty() {
        rows.push(parse_row(&content, example)?);
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>()?;
    }
    Ok(Value::Masses(rows, bracket.span.join()))
}

/// `[(-170deg, 170deg), (-2, 2), ...]`: one (lower, upper) row per joint.
fn parse_limits(input: ParseStream) -> syn::Result<Value> {
    let example = "`limits: [(-170deg, 170deg), (-120deg, 120deg), ...];`, one (lower, upper) per joint";
    if !input.peek(syn::token::Bracket) {
        return Err(input.error(format!("expected the limits in brackets: {example}")));
    }
    let content;
    let bracket = bracketed!(content in input);
    let mut rows = Vec::new();
    while !content.is_empty() {
        rows.push(parse_row(&content, example)?);
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>()?;
    }
    Ok(Value::Limits(rows, bracket.span.join()))
}

/// `[fl = "FL_FOOT", fr = "FR_FOOT"]`
fn parse_tips(input: ParseStream) -> syn::Result<crate::parse::ast::TipsInput> {
    let example = "write `tips: [fl = \"FL_FOOT\", fr = \"FR_FOOT\"];`: each frame's name, then the URDF link it is";
    let content;
    let bracket = bracketed!(content in input);
    let mut tips = Vec::new();
    while !content.is_empty() {
        let name: Ident = content.call(Ident::parse_any).map_err(|e| syn::Error::new(e.span(), format!("expected a frame's name: {example}")))?;
        content.parse::<Token![=]>().map_err(|e| syn::Error::new(e.span(), format!("expected `=` after `{name}`: {example}")))?;
        let link: syn::LitStr = content.parse().map_err(|e| syn::Error::new(e.span(), format!("expected the link's name as a string: {example}")))?;
        tips.push((name, link));
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>().map_err(|e| syn::Error::new(e.span(), format!("expected `,` between the frames: {example}")))?;
    }
    Ok(crate::parse::ast::TipsInput { tips, bracket_span: bracket.span.join() })
}

/// `"robots/panda.urdf", base: "panda_link0", tip: "panda_hand"`, or without the tip for a
/// tree (whose frames a `tips:` entry names).
fn parse_urdf(input: ParseStream) -> syn::Result<crate::parse::urdf::UrdfInput> {
    let example = "write `urdf: \"robots/arm.urdf\", base: \"base_link\", tip: \"tool0\";` for a chain, or `urdf: \"robots/dog.urdf\", base: \"base_link\";` with a `tips:` entry for a tree (the path relative to the crate's Cargo.toml)";
    let file: syn::LitStr = input.parse().map_err(|e| syn::Error::new(e.span(), format!("expected the URDF file's path as a string: {example}")))?;
    let named = |key: &str| -> syn::Result<syn::LitStr> {
        input.parse::<Token![,]>().map_err(|e| syn::Error::new(e.span(), format!("expected `, {key}: \"...\"`: {example}")))?;
        let k: Ident = input.call(syn::ext::IdentExt::parse_any)?;
        if k != key {
            return Err(syn::Error::new(k.span(), format!("expected `{key}`: {example}")));
        }
        input.parse::<Token![:]>()?;
        input.parse::<syn::LitStr>().map_err(|e| syn::Error::new(e.span(), format!("expected the {key} link's name as a string: {example}")))
    };
    let base = named(symbol::BASE)?;
    let tip = if input.peek(Token![;]) { None } else { Some(named(symbol::TIP)?) };
    // The file is part of the input: read here, so that checking it is pure.
    let document = crate::parse::urdf::read(&file);
    Ok(crate::parse::urdf::UrdfInput { file, base, tip, document })
}

/// `[th1, d2: prismatic, th3]`.
fn parse_joints(input: ParseStream) -> syn::Result<Value> {
    let example = "`joints: [th1, d2: prismatic, th3];`";
    if !input.peek(syn::token::Bracket) {
        return Err(input.error(format!("expected the joints in brackets, e.g. {example}")));
    }
    let content;
    let bracket = bracketed!(content in input);
    let mut joints = Vec::new();
    while !content.is_empty() {
        let name = content.call(Ident::parse_any).map_err(|e| syn::Error::new(e.span(), format!("expected a joint's name, e.g. {example}")))?;
        let kind = match content.peek(Token![:]) {
            true => {
                content.parse::<Token![:]>()?;
                Some(content.call(Ident::parse_any).map_err(|e| syn::Error::new(e.span(), "expected `revolute` or `prismatic` after the `:`"))?)
            }
            false => None,
        };
        joints.push((name, kind));
        if content.peek(Token![,]) {
            content.parse::<Token![,]>()?;
        } else if !content.is_empty() {
            return Err(content.error(format!("expected `,` between the joints, e.g. {example}")));
        }
    }
    Ok(Value::Joints(joints, bracket.span.join()))
}

/// `[px = expr, py = expr]`: each output's expression is kept as an error when it does not
/// parse, so that the others are still checked.
fn parse_forward(input: ParseStream) -> syn::Result<Value> {
    let example = "`forward: [px = l1*cos(th1) + l2*cos(th1 + th2), py = ..];`";
    if !input.peek(syn::token::Bracket) {
        return Err(input.error(format!("expected the outputs in brackets, e.g. {example}")));
    }
    let content;
    let bracket = bracketed!(content in input);
    let tokens: TokenStream = content.parse()?;
    let mut outputs = Vec::new();
    for (tokens, after) in crate::parse::expr::split_commas(tokens, bracket.span.close()) {
        let mut iter = tokens.into_iter();
        let name = match iter.next() {
            Some(TokenTree::Ident(name)) => name,
            other => return Err(syn::Error::new(other.map(|t| t.span()).unwrap_or(after), format!("expected an output's name, e.g. {example}"))),
        };
        match iter.next() {
            Some(TokenTree::Punct(p)) if p.as_char() == '=' => {}
            other => return Err(syn::Error::new(other.map(|t| t.span()).unwrap_or(name.span()), format!("expected `=` after `{name}`, e.g. {example}"))),
        }
        let expr = crate::parse::expr::parse(iter.collect(), after);
        outputs.push(crate::parse::ast::ForwardOutput { name, expr });
    }
    Ok(Value::Forward(outputs, bracket.span.join()))
}

/// `[[r11, r12, r13, px], [..], [..], [0, 0, 0, 1]]` (rows in brackets or parentheses).
fn parse_transform(input: ParseStream) -> syn::Result<Value> {
    let example = "`transform: [[r11, r12, r13, px], [r21, r22, r23, py], [r31, r32, r33, pz], [0, 0, 0, 1]];`";
    if !input.peek(syn::token::Bracket) {
        return Err(input.error(format!("expected the 4 x 4 transform as rows in brackets, e.g. {example}")));
    }
    let content;
    let bracket = bracketed!(content in input);
    let tokens: TokenStream = content.parse()?;
    let mut rows = Vec::new();
    for (row, after) in crate::parse::expr::split_commas(tokens, bracket.span.close()) {
        let mut iter = row.into_iter();
        let group = match (iter.next(), iter.next()) {
            (Some(TokenTree::Group(g)), None) if g.delimiter() != proc_macro2::Delimiter::Brace && g.delimiter() != proc_macro2::Delimiter::None => g,
            (first, _) => return Err(syn::Error::new(first.map(|t| t.span()).unwrap_or(after), format!("expected a row in brackets, e.g. {example}"))),
        };
        let cells = crate::parse::expr::split_commas(group.stream(), group.span_close()).into_iter().map(|(t, after)| crate::parse::expr::parse(t, after)).collect();
        rows.push((cells, group.span()));
    }
    Ok(Value::Transform(rows, bracket.span.join()))
}

/// One cell up to the entry's `;`: `snap: 1e-6;`.
fn parse_value_cell(input: ParseStream) -> syn::Result<Cell> {
    let mut tokens = TokenStream::new();
    while !input.is_empty() && !input.peek(Token![;]) {
        tokens.extend([input.parse::<TokenTree>()?]);
    }
    Ok(make_cell(tokens, input.span()))
}

fn parse_word(input: ParseStream, example: &str) -> syn::Result<Ident> {
    input.call(Ident::parse_any).map_err(|e| syn::Error::new(e.span(), format!("expected a name, e.g. {example}")))
}

/// `a, b, c` up to the `;` (possibly empty). Keywords are accepted here and rejected by
/// `check.rs` with a message that says why.
fn parse_list(input: ParseStream, key: &Ident, example: &str) -> syn::Result<Vec<Ident>> {
    if input.peek(syn::token::Bracket) || input.peek(syn::token::Paren) {
        return Err(input.error(format!("write the names without brackets, e.g. {example}")));
    }
    let mut out = Vec::new();
    while !input.is_empty() && !input.peek(Token![;]) {
        let name = input
            .call(Ident::parse_any)
            .map_err(|e| syn::Error::new(e.span(), format!("expected a name in the `{key}` list, e.g. {example}")))?;
        out.push(name);
        if input.peek(Token![,]) {
            input.parse::<Token![,]>()?;
        } else if !input.is_empty() && !input.peek(Token![;]) {
            return Err(input.error(format!("expected `,` between the names of the `{key}` list, or `;` after it")));
        }
    }
    Ok(out)
}

fn parse_row(input: ParseStream, example: &str) -> syn::Result<Row> {
    if !input.peek(syn::token::Paren) {
        return Err(input.error(format!("expected a parenthesised row of cells, e.g. {example}")));
    }
    let content;
    let paren = parenthesized!(content in input);
    let tokens: TokenStream = content.parse()?;
    Ok(Row { cells: split_cells(tokens, paren.span.close()), span: paren.span.join() })
}

/// The cells of a row, split at its top-level commas. A trailing comma is allowed; an empty
/// cell or one that does not parse as an expression is kept as an error.
fn split_cells(tokens: TokenStream, close: Span) -> Vec<Cell> {
    let mut cells = Vec::new();
    let mut current = TokenStream::new();
    let mut iter = tokens.into_iter().peekable();
    while let Some(tt) = iter.next() {
        match tt {
            TokenTree::Punct(p) if p.as_char() == ',' => {
                let cell = std::mem::take(&mut current);
                cells.push(make_cell(cell, p.span()));
            }
            other => current.extend([other]),
        }
        if iter.peek().is_none() && !current.is_empty() {
            cells.push(make_cell(std::mem::take(&mut current), close));
        }
    }
    cells
}

fn make_cell(tokens: TokenStream, after: Span) -> Cell {
    if tokens.is_empty() {
        let expr = Err(syn::Error::new(after, "empty cell: write `0` for a zero entry"));
        return Cell { tokens, expr };
    }
    let expr = syn::parse2::<Expr>(tokens.clone()).map_err(|e| cell_syntax_error(&tokens, e));
    Cell { tokens, expr }
}

/// A clearer message for the common ways a cell fails to parse.
fn cell_syntax_error(tokens: &TokenStream, e: syn::Error) -> syn::Error {
    let trees: Vec<TokenTree> = tokens.clone().into_iter().collect();
    for pair in trees.windows(2) {
        if let [TokenTree::Literal(lit), TokenTree::Ident(unit)] = pair {
            if unit == symbol::DEG || unit == symbol::RAD {
                return syn::Error::new(unit.span(), format!("write the unit without a space: `{lit}{unit}`"));
            }
        }
    }
    if let Some(TokenTree::Punct(p)) = trees.iter().find(|t| matches!(t, TokenTree::Punct(p) if p.as_char() == ';')) {
        return syn::Error::new(p.span(), "cells are separated by `,`, not `;`");
    }
    // syn reports a cell that stops mid-expression (`l1 +`) at the end of its input, which
    // is the whole macro call: point at the cell instead.
    if e.to_string().starts_with("unexpected end of input") {
        return syn::Error::new_spanned(tokens, format!("this cell ends in the middle of an expression: complete `{tokens}`, e.g. `l1 + 0.1`"));
    }
    syn::Error::new(
        e.span(),
        format!("{e}: a cell is a number, an angle (`-90deg`, `pi/2`), a name or a sum such as `q2 - 90deg`"),
    )
}

fn parse_table(input: ParseStream) -> syn::Result<Table> {
    if !input.peek(syn::token::Bracket) {
        return Err(input.error(
            "expected the DH table in brackets: `links: [ (alpha, a, d, theta), (0, 0, 0, q1), ... ]`",
        ));
    }
    let content;
    let bracket = bracketed!(content in input);
    let mut rows = Vec::new();
    while !content.is_empty() {
        rows.push(parse_row(&content, "`(0, l1, 0, q2)`")?);
        if content.is_empty() {
            break;
        }
        if !content.peek(Token![,]) {
            return Err(content.error("expected `,` between the rows of the table"));
        }
        content.parse::<Token![,]>()?;
    }
    let header = match rows.first() {
        Some(first) if first.is_header() => Some(rows.remove(0)),
        _ => None,
    };
    Ok(Table { header, rows, bracket_span: bracket.span.join() })
}

/// A header row is made of bare identifiers only, at least one of which is a column name.
fn parse_task(input: ParseStream) -> syn::Result<TaskInput> {
    if !input.peek(syn::token::Bracket) {
        return Err(input.error("expected the task rows in brackets, e.g. `task: [vx, vy] in base;`"));
    }
    let content;
    let bracket = bracketed!(content in input);
    let mut rows = Vec::new();
    while !content.is_empty() {
        let row = content
            .call(Ident::parse_any)
            .map_err(|e| syn::Error::new(e.span(), "expected a task row: one of `vx`, `vy`, `vz`, `wx`, `wy`, `wz`"))?;
        rows.push(row);
        if content.is_empty() {
            break;
        }
        if !content.peek(Token![,]) {
            return Err(content.error("expected `,` between the task rows"));
        }
        content.parse::<Token![,]>()?;
    }
    let frame = if input.peek(Token![in]) {
        input.parse::<Token![in]>()?;
        Some(parse_word(input, "`in base` or `in tool`")?)
    } else {
        if input.peek(Ident::peek_any) {
            return Err(input.error("expected `in base` or `in tool` after the task rows"));
        }
        None
    };
    Ok(TaskInput { rows, bracket_span: bracket.span.join(), frame })
}

/// The place of the last digit of a decimal as written: 1e-4 for `1.5708`, 1 for `2`, 1e-20
/// for `2.2204E-16`; 0 for text that is not a decimal (then only exact values snap).
pub fn last_digit_unit(text: &str) -> f64 {
    let t = text.trim().trim_start_matches(['+', '-']).replace('_', "");
    let (mantissa, exponent) = match t.find(['e', 'E']) {
        Some(at) => (&t[..at], t[at + 1..].parse::<i32>().unwrap_or(0)),
        None => (t.as_str(), 0),
    };
    let decimals = mantissa.split_once('.').map(|(_, frac)| frac.len() as i32).unwrap_or(0);
    if !mantissa.bytes().any(|b| b.is_ascii_digit()) {
        return 0.0;
    }
    // Through the parser, which rounds correctly (`powi` does not).
    format!("1e{}", exponent - decimals).parse().unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::last_digit_unit;

    #[test]
    fn last_digits() {
        assert_eq!(last_digit_unit("1.5708"), 1e-4);
        assert_eq!(last_digit_unit("-2"), 1.0);
        assert_eq!(last_digit_unit("2.2204E-16"), 1e-20);
        assert_eq!(last_digit_unit("15e-1"), 0.1);
    }
}
