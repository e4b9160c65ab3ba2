//! The macro input as written: plain structs that keep every token, so that errors can
//! point at the offending cell. Produced by `parse.rs`, checked by `check.rs`.

use proc_macro2::Span;
use syn::{Attribute, Expr, Ident, Visibility};

/// `robot! { ... }`
pub struct RobotInput {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    /// Every `key: value;` entry in the order written.
    pub entries: Vec<Entry>,
}

pub enum Entry {
    Convention(Ident),
    Params(Vec<Ident>),
    Links(Table),
    Tool(Row),
    Base(Row),
    Task(TaskInput),
    Urdf(crate::urdf::UrdfInput),
}

impl Entry {
    pub fn key(&self) -> &'static str {
        use crate::symbol::*;
        match self {
            Entry::Convention(_) => CONVENTION,
            Entry::Params(_) => PARAMS,
            Entry::Links(_) => LINKS,
            Entry::Tool(_) => TOOL,
            Entry::Base(_) => BASE,
            Entry::Task(_) => TASK,
            Entry::Urdf(_) => URDF,
        }
    }
}

/// `links: [ (alpha, a, d, theta), (0, 0, 0, q1), ... ]`: a header row, then the rows.
pub struct Table {
    pub key_span: Span,
    pub header: Option<Row>,
    pub rows: Vec<Row>,
    pub bracket_span: Span,
}

/// A parenthesised row of cells.
pub struct Row {
    pub cells: Vec<Expr>,
    pub span: Span,
}

/// `task: [vx, vy] in base;`
pub struct TaskInput {
    pub key_span: Span,
    pub rows: Vec<Ident>,
    pub frame: Option<Ident>,
}
