//! Tokens -> [`RobotInput`]. Only the shape is checked here; meaning is `check.rs`'s job, so
//! that as many mistakes as possible are reported together.

use crate::ast::{Entry, RobotInput, Row, Table, TaskInput};
use crate::symbol;
use syn::parse::{Parse, ParseStream};
use syn::punctuated::Punctuated;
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
        if input.peek(syn::token::Brace) || input.peek(Token![<]) {
            return Err(input.error(
                "write the robot's struct as `struct Name;`: its fields are the `params`, and it is generic over the scalar type by itself",
            ));
        }
        input.parse::<Token![;]>()?;
        let mut entries = Vec::new();
        while !input.is_empty() {
            entries.push(parse_entry(input)?);
        }
        Ok(RobotInput { attrs, vis, name, entries })
    }
}

fn parse_entry(input: ParseStream) -> syn::Result<Entry> {
    let key: Ident = input.call(syn::ext::IdentExt::parse_any)?;
    let known = symbol::KEYS.iter().any(|k| key == k);
    if !known {
        let hint = crate::check::nearest(&key.to_string(), symbol::KEYS.iter().copied())
            .map(|k| format!("; did you mean `{k}`?"))
            .unwrap_or_default();
        return Err(syn::Error::new(
            key.span(),
            format!(
                "unknown entry `{key}`: expected one of `convention`, `params`, `links`, `tool`, `base`, `task`{hint}"
            ),
        ));
    }
    input.parse::<Token![:]>()?;
    let entry = match key.to_string().as_str() {
        symbol::CONVENTION => Entry::Convention(input.call(syn::ext::IdentExt::parse_any)?),
        symbol::PARAMS => {
            let list = Punctuated::<Ident, Token![,]>::parse_separated_nonempty(input)?;
            Entry::Params(list.into_iter().collect())
        }
        symbol::LINKS => Entry::Links(parse_table(input, &key)?),
        symbol::TOOL => Entry::Tool(parse_row(input)?),
        symbol::BASE => Entry::Base(parse_row(input)?),
        symbol::URDF => Entry::Urdf(parse_urdf(input)?),
        _ => Entry::Task(parse_task(input, &key)?),
    };
    input.parse::<Token![;]>().map_err(|e| {
        syn::Error::new(e.span(), format!("expected `;` after the `{key}` entry"))
    })?;
    Ok(entry)
}

/// `"robots/panda.urdf", base: "panda_link0", tip: "panda_hand"`
fn parse_urdf(input: ParseStream) -> syn::Result<crate::urdf::UrdfInput> {
    let example = "write `urdf: \"robots/arm.urdf\", base: \"base_link\", tip: \"tool0\";` (the path relative to the crate's Cargo.toml)";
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
    let tip = named(symbol::TIP)?;
    Ok(crate::urdf::UrdfInput { file, base, tip })
}

fn parse_row(input: ParseStream) -> syn::Result<Row> {
    if !input.peek(syn::token::Paren) {
        return Err(input.error("expected a parenthesised row of cells, e.g. `(0, l1, 0, q2)`"));
    }
    let content;
    let paren = parenthesized!(content in input);
    let cells = Punctuated::<Expr, Token![,]>::parse_terminated(&content)?;
    Ok(Row { cells: cells.into_iter().collect(), span: paren.span.join() })
}

fn parse_table(input: ParseStream, key: &Ident) -> syn::Result<Table> {
    if !input.peek(syn::token::Bracket) {
        return Err(input.error(
            "expected the DH table in brackets: `links: [ (alpha, a, d, theta), (0, 0, 0, q1), ... ]`",
        ));
    }
    let content;
    let bracket = bracketed!(content in input);
    let mut rows = Vec::new();
    while !content.is_empty() {
        rows.push(parse_row(&content)?);
        if content.is_empty() {
            break;
        }
        content.parse::<Token![,]>()?;
    }
    let header = match rows.first() {
        Some(first) if is_header(first) => Some(rows.remove(0)),
        _ => None,
    };
    Ok(Table { key_span: key.span(), header, rows, bracket_span: bracket.span.join() })
}

/// A header row is made of bare identifiers only, at least one of which is a column name.
fn is_header(row: &Row) -> bool {
    let names: Vec<String> = row.cells.iter().filter_map(bare_ident).collect();
    names.len() == row.cells.len() && names.iter().any(|n| symbol::COLUMNS.contains(&n.as_str()))
}

pub fn bare_ident(e: &Expr) -> Option<String> {
    match e {
        Expr::Path(p) if p.qself.is_none() => p.path.get_ident().map(|i| i.to_string()),
        _ => None,
    }
}

fn parse_task(input: ParseStream, key: &Ident) -> syn::Result<TaskInput> {
    if !input.peek(syn::token::Bracket) {
        return Err(input.error("expected the task rows in brackets, e.g. `task: [vx, vy] in base;`"));
    }
    let content;
    bracketed!(content in input);
    let rows = Punctuated::<Ident, Token![,]>::parse_terminated(&content)?;
    let frame = if input.peek(Token![in]) {
        input.parse::<Token![in]>()?;
        Some(input.call(syn::ext::IdentExt::parse_any)?)
    } else {
        None
    };
    Ok(TaskInput { key_span: key.span(), rows: rows.into_iter().collect(), frame })
}
