//! The macro input as written: plain structs that keep every token, so that errors can
//! point at the offending cell. Produced by `parse.rs`, checked by `check.rs`.

use proc_macro2::{Span, TokenStream};
use syn::{Attribute, Expr, Ident, Visibility};

/// `robot! { ... }`
pub struct RobotInput {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    /// Every `key: value;` entry that parsed, in the order written.
    pub entries: Vec<Entry>,
    /// Entries that did not parse: the error, and the entry's key when it was a known one
    /// (so that `check` reports the error once instead of also calling the entry missing).
    pub broken: Vec<(Option<&'static str>, syn::Error)>,
}

/// `key: value;`
pub struct Entry {
    pub key: Ident,
    pub value: Value,
}

pub enum Value {
    Convention(Ident),
    Params(Vec<Ident>),
    Links(Table),
    Tool(FixedInput),
    Base(FixedInput),
    Task(TaskInput),
    Generate(Vec<Ident>),
    Urdf(crate::parse::urdf::UrdfInput),
    /// `limits: [(lower, upper), ...];`, one pair per joint.
    Limits(Vec<Row>, proc_macro2::Span),
    /// `snap: 1e-6;`: how far from a quarter turn a constant angle may be and still be one.
    Snap(Cell),
    /// `tips: [fl = "FL_FOOT", fr = "FR_FOOT"];`: a URDF read as a tree, with the frames wanted.
    Tips(TipsInput),
    /// `floating_base;` (the keyword's span).
    FloatingBase(Span),
    /// `frames: [camera = 4 xyz(..) rpy(..), ...];`: a DH table's named frames.
    Frames(Vec<FrameInput>, Span),
    /// `masses: [(mass, cx, cy, cz), ...];`: each link's mass and centre in its frame.
    Masses(Vec<Row>, Span),
    /// `joints: [th1, d2: prismatic, th3];`: the variables of `forward:` or `transform:`,
    /// each with its kind when written.
    Joints(Vec<JointDecl>, Span),
    /// `forward: [px = l1*cos(th1), ...];`: the outputs of the forward kinematics.
    Forward(Vec<ForwardOutput>, Span),
    /// `transform: [[r11, r12, r13, px], .., [0, 0, 0, 1]];`: the tool's pose, each row with
    /// its brackets' span.
    Transform(Vec<TransformRow>, Span),
}

/// A joint of `joints:` and its kind when written (`d2: prismatic`).
pub type JointDecl = (Ident, Option<Ident>);

/// A row of `transform:`: its entries and its brackets' span.
pub type TransformRow = (Vec<syn::Result<crate::parse::expr::Expr>>, Span);

/// `px = l1*cos(th1) + l2*cos(th1 + th2)`.
pub struct ForwardOutput {
    pub name: Ident,
    pub expr: syn::Result<crate::parse::expr::Expr>,
}

/// `camera = 4 xyz(0.05, 0, 0.1) rpy(0, 0, 90deg)`: a frame rigidly attached to link frame {4}.
pub struct FrameInput {
    pub name: Ident,
    /// The link frame's number ({0} the table's base, {N} the last link's), and its token.
    pub link: syn::LitInt,
    pub fixed: FixedInput,
}

/// `tips: [name = "link", ...];`
pub struct TipsInput {
    /// Each frame's name as written and the link it is.
    pub tips: Vec<(Ident, syn::LitStr)>,
    pub bracket_span: Span,
}

impl Entry {
    /// The keyword, as in `symbol::KEYS`.
    pub fn key(&self) -> &'static str {
        use crate::symbol::*;
        match self.value {
            Value::Convention(_) => CONVENTION,
            Value::Params(_) => PARAMS,
            Value::Links(_) => LINKS,
            Value::Tool(_) => TOOL,
            Value::Base(_) => BASE,
            Value::Task(_) => TASK,
            Value::Generate(_) => GENERATE,
            Value::Limits(..) => LIMITS,
            Value::Urdf(_) => URDF,
            Value::Snap(_) => SNAP,
            Value::Tips(_) => TIPS,
            Value::FloatingBase(_) => FLOATING_BASE,
            Value::Frames(..) => FRAMES,
            Value::Masses(..) => MASSES,
            Value::Joints(..) => JOINTS,
            Value::Forward(..) => FORWARD,
            Value::Transform(..) => TRANSFORM,
        }
    }
}

/// `links: [ (alpha, a, d, theta), (0, 0, 0, q1), ... ]`: a header row, then the rows.
pub struct Table {
    pub header: Option<Row>,
    pub rows: Vec<Row>,
    pub bracket_span: Span,
}

/// A constant transform, `tool:` or `base:`.
pub struct FixedInput {
    pub form: FixedForm,
    /// The whole entry's value, for errors about it as a whole.
    pub span: Span,
}

pub enum FixedForm {
    /// `(0, l2, 0, 0)` or `[(0, 0, 0.1, 0), (90deg, 0, 0, 0)]`: rows in the table's columns,
    /// applied in order.
    Rows(Vec<Row>),
    /// `xyz(0.06, 0.26, 0.12) rpy(0, 0, 45deg)`, as a URDF `<origin>`: Trans(xyz) Rz(yaw)
    /// Ry(pitch) Rx(roll). Either part may be left out.
    Origin { xyz: Option<Row>, rpy: Option<Row> },
}

/// A parenthesised row of cells.
pub struct Row {
    pub cells: Vec<Cell>,
    /// The parentheses (and everything between them).
    pub span: Span,
}

/// One cell: its tokens (for errors spanning the whole cell) and the expression they parse
/// to, or why they do not.
pub struct Cell {
    pub tokens: TokenStream,
    pub expr: syn::Result<Expr>,
}

impl Row {
    /// Whether the row names columns (`(alpha, a, d, theta)`, or a misspelling of one) rather
    /// than holding values.
    pub fn is_header(&self) -> bool {
        let names: Vec<String> = self.cells.iter().filter_map(Cell::bare_ident).collect();
        !names.is_empty()
            && names.len() == self.cells.len()
            && names.iter().any(|n| crate::symbol::COLUMNS.contains(&n.as_str()) || crate::symbol::column_alias(n).is_some())
    }
}

impl Cell {
    /// The cell's name when it is a single identifier (`alpha`, `q1`).
    pub fn bare_ident(&self) -> Option<String> {
        match &self.expr {
            Ok(Expr::Path(p)) if p.qself.is_none() && p.attrs.is_empty() => p.path.get_ident().map(|i| i.to_string()),
            _ => None,
        }
    }

    /// An error covering the cell's tokens.
    pub fn error(&self, message: impl std::fmt::Display) -> syn::Error {
        syn::Error::new_spanned(&self.tokens, message)
    }
}

/// `task: [vx, vy] in base;`
pub struct TaskInput {
    pub rows: Vec<Ident>,
    pub bracket_span: Span,
    pub frame: Option<Ident>,
}
