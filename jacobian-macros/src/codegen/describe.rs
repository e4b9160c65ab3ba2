//! The closed forms as text: the `SYMBOLIC` description and the rustdoc of every method.

use super::{Model, Ops};
use crate::formulas::present;
use crate::check::model::{Convention, Offset, TaskFrame};
use crate::lower::model::{AngleSource};
use crate::symbol::TASK_ROWS;
use crate::symbolic::display::Names;
use crate::symbolic::matrix::{Factored, Matrix};
use crate::symbolic::trig::recombine;
use crate::derive::euler::Denom;
use crate::derive::task::SquareTask;
use proc_macro2::TokenStream;
use quote::quote;

pub fn factored_text(names: &Names, f: &Factored) -> String {
    if f.is_zero() {
        return "0".to_string();
    }
    let mut parts: Vec<String> = Vec::new();
    let c = f.constant;
    if !c.abs().is_one() || f.factors.is_empty() {
        parts.push(c.abs().to_string());
    }
    let mut factors: Vec<&(crate::symbolic::poly::Poly, u32)> = f.factors.iter().collect();
    factors.sort_by_cached_key(|(p, _)| names.factor_order(p));
    for (p, e) in factors {
        let base = names.factor(p);
        parts.push(if *e == 1 { base } else { format!("{base}^{e}") });
    }
    let sign = if c.is_negative() { "-" } else { "" };
    format!("{sign}{}", parts.join("*"))
}

fn offset_text(names: &Names, o: &Offset) -> String {
    let mut parts = Vec::new();
    if !o.radians.is_zero() {
        parts.push(o.radians.to_string());
    }
    if !o.pi.is_zero() {
        parts.push(format!("{}*pi", o.pi));
    }
    for (p, k) in &o.params {
        let name = names.params.get(*p).cloned().unwrap_or_default();
        parts.push(if k.is_one() { name } else { format!("{k}*{name}") });
    }
    parts.join(" + ")
}

/// `s2, c2: th2 = q2` and the like, one per base angle.
pub(super) fn angle_definitions(model: &Model, names: &Names) -> Vec<String> {
    model
        .robot
        .angles
        .iter()
        .map(|a| {
            let label = &a.label;
            match &a.source {
                AngleSource::Joint { joint, sign, offset } => {
                    let q = joint_text(model, *joint);
                    let q = if *sign < 0 { format!("-{q}") } else { q };
                    let off = if offset.is_zero() { String::new() } else { format!(" + {}", offset_text(names, offset)) };
                    format!("s{label}, c{label} = sin, cos of th{label} = {q}{off}")
                }
                AngleSource::Constant(offset) => {
                    format!("s{label}, c{label} = sin, cos of {label} = {}", offset_text(names, offset))
                }
            }
        })
        .collect()
}

/// A joint's position in the variables: `q2`, or `-1*finger_joint1 + 0.1` for a mimic joint.
fn joint_text(model: &Model, joint: usize) -> String {
    let Some(j) = model.robot.joints.get(joint) else { return String::new() };
    let d = j.drive;
    if d.is_own() && model.robot.direct() {
        return j.name.to_string();
    }
    let q = model.robot.variables.get(d.variable).map(|v| v.name.to_string()).unwrap_or_default();
    let scaled = if d.multiplier == crate::symbolic::number::Number::ONE { q } else { format!("{}*{q}", d.multiplier) };
    if d.offset.is_zero() { scaled } else { format!("({scaled} + {})", d.offset) }
}

pub(super) fn matrix_text(names: &Names, m: &Matrix) -> Vec<Vec<String>> {
    present(m).iter().map(|row| row.iter().map(|p| names.poly(p)).collect()).collect()
}

/// The task's rows as text, Euler rows over their denominator: `(r11*wx + ...)/D`.
pub(super) fn task_text(names: &Names, task: &crate::derive::task::TaskAnalysis) -> Vec<Vec<String>> {
    matrix_text(names, &task.jacobian)
        .into_iter()
        .zip(&task.denoms)
        .map(|(row, denom)| {
            row.into_iter()
                .map(|e| match (denom, e.as_str()) {
                    (_, "0") | (Denom::One, _) => e,
                    (Denom::Square, _) => format!("({e})/D"),
                    (Denom::Root, _) => format!("({e})/sqrt(D)"),
                })
                .collect()
        })
        .collect()
}

/// det of a task; with Euler rows, det(numerators) over the rows' denominators, with the
/// powers of D cancelled and D printed by name.
pub(super) fn task_det_text(names: &Names, task: &crate::derive::task::TaskAnalysis, sq: &SquareTask) -> String {
    let Some(set) = task.euler.as_ref().filter(|_| task.is_rational()) else {
        return factored_text(names, &sq.det);
    };
    // Net power of D, in halves: the numerator's factor D^e over D^squares * sqrt(D)^roots.
    let mut rest = sq.det.clone();
    let mut halves: i64 = 0;
    rest.factors.retain(|(f, e)| {
        let is_d = f.to_normal() == set.d;
        if is_d {
            halves += 2 * i64::from(*e);
        }
        !is_d
    });
    for d in &task.denoms {
        halves -= match d {
            Denom::One => 0,
            Denom::Square => 2,
            Denom::Root => 1,
        };
    }
    let body = factored_text(names, &rest);
    let power = |h: i64| match (h / 2, h % 2) {
        (0, 1) => "sqrt(D)".to_string(),
        (1, 0) => "D".to_string(),
        (k, 0) => format!("D^{k}"),
        (k, _) => format!("D^{k}*sqrt(D)"),
    };
    let d_def = format!("D = {}", set.d_text);
    match halves {
        0 => body,
        h if h > 0 => format!("{body}*{}   ({d_def})", power(h)),
        h => format!("{body} / {}   ({d_def})", power(-h)),
    }
}

pub(super) fn rows_tokens(rows: &[Vec<String>]) -> TokenStream {
    let rows = rows.iter().map(|r| quote!(&[#(#r),*]));
    quote!(&[#(#rows),*])
}

fn task_rows(model: &Model) -> Vec<&'static str> {
    model.robot.task.as_ref().map(|t| t.rows.iter().map(|&r| TASK_ROWS[r]).collect()).unwrap_or_default()
}

/// A `SymbolicTask`: the task Jacobian, and for a square one its det, adjugate, how it is
/// inverted and its singular conditions, for a redundant one its manipulability.
pub(super) fn symbolic_task(names: &Names, t: &crate::derive::task::TaskAnalysis, rows: &[String], frame: &str, lu: bool, not_square: &str) -> TokenStream {
    let jac = rows_tokens(&task_text(names, t));
    let (det, adj, method, sing) = match &t.square {
        Some(sq) => {
            let det = task_det_text(names, t, sq);
            let adj = match &sq.adjugate {
                Some(a) => {
                    let r = rows_tokens(&a.iter().map(|row| row.iter().map(|p| names.poly(p)).collect()).collect::<Vec<_>>());
                    quote!(Some(#r))
                }
                None => quote!(None),
            };
            let method = inverse_method_text(sq, lu);
            let sing = sq.singular.iter().map(|s| {
                let (f, c) = (&s.text, &s.condition);
                quote!(::jacobian::__private::SymbolicSingularity { factor: #f, condition: #c })
            });
            (quote!(Some(#det)), adj, method, quote!(&[#(#sing),*]))
        }
        None => (quote!(None), quote!(None), not_square.to_string(), quote!(&[])),
    };
    let manipulability = match &t.minors {
        Some(m) => {
            let text = manipulability_text(names, m);
            quote!(Some(#text))
        }
        None => quote!(None),
    };
    quote!(::jacobian::__private::SymbolicTask {
        rows: &[#(#rows),*], frame: #frame, jacobian: #jac, det: #det, adjugate: #adj,
        inverse_method: #method, singularities: #sing, manipulability: #manipulability,
    })
}

/// The `Symbolic` value.
/// `lu`: the square task's inverse is the run-time LU (see `formulas::Solve`).
pub fn symbolic(model: &Model, costs: &[(String, Ops)], lu: bool) -> TokenStream {
    let costs = costs.iter().map(|(name, o)| {
        let (add, mul, div, neg, sc) = (o.add, o.mul, o.div, o.neg, o.sin_cos);
        quote!(::jacobian::__private::Cost { method: #name, add: #add, mul: #mul, div: #div, neg: #neg, sin_cos: #sc })
    });
    let names = model.robot.names();
    let name = model.robot.name.to_string();
    let notes = notes(model);
    let convention = match model.robot.convention {
        _ if model.robot.expressions.is_some() => "transform",
        Convention::Modified => "modified",
        Convention::Standard => "standard",
        Convention::Urdf => "urdf",
    };
    let joints: Vec<String> = model.robot.variables.iter().map(|v| v.name.to_string()).collect();
    let angles = angle_definitions(model, &names);
    let snapped = &model.robot.snapped;
    let Some(derived) = &model.derived else { return chain_symbolic(model, &name, convention, &joints, &angles, costs.collect()) };
    let pose = &derived.pose;
    let position: Vec<String> = pose.p.iter().map(|p| names.poly(&recombine(p))).collect();
    let rotation: Vec<TokenStream> = pose
        .r
        .iter()
        .map(|row| {
            let row: Vec<String> = row.iter().map(|p| names.poly(&recombine(p))).collect();
            quote!([#(#row),*])
        })
        .collect();
    let jacobian = rows_tokens(&matrix_text(&names, &derived.jacobian));
    let jacobian_tool = rows_tokens(&matrix_text(&names, &derived.jacobian_tool));
    let torques = torques_text(&names, &derived.jacobian);
    let torques_tool = torques_text(&names, &derived.jacobian_tool);
    let jacobian_dot = match jacobian_dot_rows(model) {
        Some(rows) => rows_tokens(&rows),
        None => quote!(&[]),
    };
    let task = match (&model.task, &model.robot.task) {
        (Some(t), Some(decl)) => {
            let rows: Vec<String> = task_rows(model).iter().map(|r| r.to_string()).collect();
            let frame = match decl.frame {
                TaskFrame::Base => "base",
                TaskFrame::Tool => "tool",
            };
            let not_square = "none: the task is not square; use jacobian::redundancy for the pseudo-inverse";
            let task = symbolic_task(&names, t, &rows, frame, lu, not_square);
            quote!(Some(#task))
        }
        _ => quote!(None),
    };
    quote!(::jacobian::__private::Symbolic {
        name: #name, convention: #convention, joints: &[#(#joints),*], angles: &[#(#angles),*], snapped: &[#(#snapped),*],
        position: [#(#position),*], rotation: [#(#rotation),*],
        jacobian: #jacobian, jacobian_tool: #jacobian_tool,
        joint_torques: &[#(#torques),*], joint_torques_tool: &[#(#torques_tool),*], jacobian_dot: #jacobian_dot, task: #task,
        notes: &[#(#notes),*], costs: &[#(#costs),*],
    })
}

/// What the derivation noticed about expressions: each joint that appears in none of them.
pub(super) fn notes(model: &Model) -> Vec<String> {
    let Some(e) = &model.robot.expressions else { return Vec::new() };
    let names = model.robot.names();
    let unused = e.unused.iter().map(|&j| format!("joint `{}` appears in no expression: its Jacobian column is zero", model.robot.joints[j].name));
    let divisors = model.divisors.iter().map(|u| format!("the expressions (or their derivatives) divide by {}: undefined where it is zero", names.poly(u)));
    unused.chain(divisors).collect()
}

/// J_dot of a small arm (`Derived::jacobian_dot`) as text, the rates named after the joints
/// (`q1` -> `qd1`, `theta` -> `theta_dot`).
pub fn jacobian_dot_rows(model: &Model) -> Option<Vec<Vec<String>>> {
    let dot = model.derived.as_ref()?.jacobian_dot.as_ref()?;
    let mut names = model.robot.names();
    names.params.extend(model.robot.variables.iter().map(|v| rate_name(&v.name.to_string())));
    Some(dot.iter().map(|row| row.iter().map(|e| names.poly(e)).collect()).collect())
}

/// `qd1` for `q1`, `theta_dot` for `theta`.
fn rate_name(q: &str) -> String {
    match q.strip_prefix('q') {
        Some(rest) if !rest.is_empty() && rest.chars().all(|c| c.is_ascii_digit()) => format!("qd{rest}"),
        _ => format!("{q}_dot"),
    }
}

/// What a chain without closed forms prints: each quantity in terms of the chain's own
/// (Whitney's column z_i x (p - o_i), with z_i and o_i joint i's axis and its frame's origin
/// in {B}, and p the tool origin), which the generated code computes link by link.
fn chain_symbolic(model: &Model, name: &str, convention: &str, joints: &[String], angles: &[String], costs: Vec<TokenStream>) -> TokenStream {
    let snapped = &model.robot.snapped;
    let n = model.robot.dof();
    let note = format!("not in closed form: the closed forms of this {n}-joint chain are too long to print; the code composes T = T_01 T_12 ... T_N-1,N T_NT link by link");
    let position = [note.clone(), note.clone(), note.clone()];
    let rotation: Vec<TokenStream> = (0..3).map(|_| quote!([#note, #note, #note])).collect();
    // Joint j's column, and each variable's as the sum of its joints' (the chain rule).
    let joint_column = |r: usize, j: usize, tool: bool| {
        let axis = ["x", "y", "z"][r % 3];
        let revolute = model.robot.joints[j].kind == crate::check::model::JointKind::Revolute;
        let base = match (r < 3, revolute) {
            (true, true) => format!("(z{0} x (p - o{0})).{axis}", j + 1),
            (true, false) | (false, true) => format!("z{}.{axis}", j + 1),
            (false, false) => "0".to_string(),
        };
        if tool && base != "0" { format!("(R_BT^T {base})") } else { base }
    };
    let column = |r: usize, i: usize, tool: bool| {
        let terms: Vec<String> = (0..model.robot.joints.len())
            .filter(|&j| model.robot.joints[j].drive.variable == i)
            .map(|j| (model.robot.joints[j].drive.multiplier, joint_column(r, j, tool)))
            .filter(|(_, t)| t != "0")
            .map(|(m, t)| if m == crate::symbolic::number::Number::ONE { t } else { format!("{m}*{t}") })
            .collect();
        if terms.is_empty() { "0".to_string() } else { terms.join(" + ") }
    };
    let rows = |tool: bool| -> Vec<Vec<String>> { (0..6).map(|r| (0..n).map(|i| column(r, i, tool)).collect()).collect() };
    let jacobian = rows_tokens(&rows(false));
    let jacobian_tool = rows_tokens(&rows(true));
    let torques: Vec<String> = (0..n).map(|i| format!("J[:, {i}] . [fx, fy, fz, nx, ny, nz]")).collect();
    let task = match &model.robot.task {
        Some(decl) => {
            let rows = task_rows(model);
            let frame = if decl.frame == TaskFrame::Tool { "tool" } else { "base" };
            let square = decl.rows.len() == n;
            let (det, method, sing) = if square {
                (quote!(Some("det J, by LU at run time")), "LU decomposition with partial pivoting (fixed size, no allocation); singular when |det J| <= tol * product of the column norms", quote!(&[::jacobian::__private::SymbolicSingularity { factor: "det J", condition: "det J = 0" }]))
            } else {
                (quote!(None), "none: the task is not square; use jacobian::redundancy for the pseudo-inverse", quote!(&[]))
            };
            let jac = rows_tokens(&decl.rows.iter().map(|&r| (0..n).map(|i| column(r, i, decl.frame == TaskFrame::Tool)).collect()).collect::<Vec<_>>());
            quote!(Some(::jacobian::__private::SymbolicTask {
                rows: &[#(#rows),*], frame: #frame, jacobian: #jac, det: #det, adjugate: None,
                inverse_method: #method, singularities: #sing, manipulability: None,
            }))
        }
        None => quote!(None),
    };
    quote!(::jacobian::__private::Symbolic {
        name: #name, convention: #convention, joints: &[#(#joints),*], angles: &[#(#angles),*], snapped: &[#(#snapped),*],
        position: [#(#position),*], rotation: [#(#rotation),*],
        jacobian: #jacobian, jacobian_tool: #jacobian_tool,
        joint_torques: &[#(#torques),*], joint_torques_tool: &[#(#torques),*], jacobian_dot: &[], task: #task,
        notes: &[], costs: &[#(#costs),*],
    })
}

/// `lu`: the formulas chose the run-time LU (over a closed form that costs more).
pub(super) fn inverse_method_text(sq: &SquareTask, lu: bool) -> String {
    if lu {
        return LU_TEXT.to_string();
    }
    if let Some(sp) = &sq.triangular {
        return triangular_method_text(sp);
    }
    match sq.adjugate {
        Some(_) => "closed form: adjugate / det".to_string(),
        None => LU_TEXT.to_string(),
    }
}

const LU_TEXT: &str = "LU decomposition with partial pivoting (fixed size, no allocation), after the closed-form det check";

pub(super) fn ops_text(ops: Ops) -> String {
    format!(
        "Cost: {} additions, {} multiplications, {} divisions, {} negations/abs, {} `sin_cos` ({} ops counting sin and cos as one op each, as SymForce does).",
        ops.add, ops.mul, ops.div, ops.neg, ops.sin_cos, ops.total()
    )
}

pub(super) fn angles_text(model: &Model) -> String {
    let names = model.robot.names();
    let defs = angle_definitions(model, &names);
    format!("Notation: {}.", defs.join("; "))
}

pub(super) fn code_block(lines: &[String]) -> String {
    format!("```text\n{}\n```", lines.join("\n"))
}

pub fn forward_doc(model: &Model, ops: Ops) -> String {
    let names = model.robot.names();
    let Some(derived) = &model.derived else {
        return format!("The pose of the tool frame {{T}} in the base frame {{B}} at joint positions `q`, composed link by link (the closed forms of this chain are too long to print).\n\n{}\n\n{}", angles_text(model), ops_text(ops));
    };
    let pose = &derived.pose;
    let mut lines = Vec::new();
    for (axis, p) in ["px", "py", "pz"].iter().zip(&pose.p) {
        lines.push(format!("{axis} = {}", names.poly(&recombine(p))));
    }
    for (i, row) in pose.r.iter().enumerate() {
        let row: Vec<String> = row.iter().map(|p| names.poly(&recombine(p))).collect();
        lines.push(format!("R[{i}] = [{}]", row.join(", ")));
    }
    format!(
        "The pose of the tool frame {{T}} in the base frame {{B}} at joint positions `q` (radians for revolute joints, the table's length unit for prismatic ones).\n\n{}\n\n{}\n\n{}",
        code_block(&lines),
        angles_text(model),
        ops_text(ops)
    )
}

pub fn jacobian_doc(model: &Model, m: Option<&Matrix>, frame: &str, ops: Ops) -> String {
    let names = model.robot.names();
    let text = match (&model.task, frame, m) {
        (Some(t), "task", _) => task_text(&names, t),
        (_, _, Some(m)) => matrix_text(&names, m),
        _ => Vec::new(),
    };
    let row_names: Vec<&str> = if frame == "task" { task_rows(model) } else { TASK_ROWS.to_vec() };
    let lines: Vec<String> = row_names.iter().zip(&text).map(|(r, row)| format!("{r}: [{}]", row.join(", "))).collect();
    let what = match frame {
        "base" => "The geometric Jacobian in the base frame {B} (Craig's 0J): rows [vx, vy, vz, wx, wy, wz], the linear velocity of the tool frame's origin and the angular velocity of the tool, per unit joint rate.".to_string(),
        "tool" => "The geometric Jacobian expressed in the tool frame {T} (Craig's NJ, Robotics Toolbox's jacobe): rows [vx, vy, vz, wx, wy, wz] of the tool origin's velocity.".to_string(),
        _ => {
            let frame = model.robot.task.as_ref().map(|t| if t.frame == TaskFrame::Tool { "tool frame {T}" } else { "base frame {B}" }).unwrap_or("base frame {B}");
            format!("The task Jacobian: rows [{}] of the tool origin's velocity, in the {frame}.", row_names.join(", "))
        }
    };
    if lines.is_empty() {
        return format!("{what} Composed link by link: column i is [z_i x (p - o_i); z_i] (revolute) or [z_i; 0] (prismatic), with z_i and o_i joint i's axis and its frame's origin and p the tool origin (the closed forms of this chain are too long to print).\n\n{}\n\n{}", angles_text(model), ops_text(ops));
    }
    format!("{what}\n\n{}\n\n{}\n\n{}", code_block(&lines), angles_text(model), ops_text(ops))
}

const WRENCH: [&str; 6] = ["fx", "fy", "fz", "nx", "ny", "nz"];

/// tau_i = sum_r J[r][i] * F_r, as text: `l1*s2*fx + (l1*c2 + l2)*fy`.
pub fn torques_text(names: &Names, m: &Matrix) -> Vec<String> {
    let p = present(m);
    let n = p.first().map(Vec::len).unwrap_or(0);
    (0..n)
        .map(|c| {
            let mut out = String::new();
            for (r, row) in p.iter().enumerate() {
                let e = &row[c];
                if e.is_zero() {
                    continue;
                }
                let (negative, body) = match (e.len(), e.leading_is_negative()) {
                    (1, true) => (true, names.poly(&-e)),
                    (1, false) => (false, names.poly(e)),
                    _ => (false, format!("({})", names.poly(e))),
                };
                let term = if body == "1" { WRENCH[r].to_string() } else { format!("{body}*{}", WRENCH[r]) };
                match (out.is_empty(), negative) {
                    (true, false) => out.push_str(&term),
                    (true, true) => out.push_str(&format!("-{term}")),
                    (false, false) => out.push_str(&format!(" + {term}")),
                    (false, true) => out.push_str(&format!(" - {term}")),
                }
            }
            if out.is_empty() {
                "0".to_string()
            } else {
                out
            }
        })
        .collect()
}

pub fn torques_doc(model: &Model, m: Option<&Matrix>, frame: &str, ops: Option<Ops>) -> String {
    let names = model.robot.names();
    let lines: Vec<String> = match m {
        Some(m) => torques_text(&names, m).iter().enumerate().map(|(i, t)| format!("tau{} = {t}", i + 1)).collect(),
        None => vec!["tau = J^T F, J composed link by link".to_string()],
    };
    let how = match ops {
        Some(ops) => ops_text(ops),
        None => format!("Computed as the transpose of `{}`'s result times the wrench, which costs fewer operations for this robot than the closed form above.", if frame == "tool" { "jacobian_tool" } else { "jacobian" }),
    };
    let frame = if frame == "tool" { "the tool frame {T}" } else { "the base frame {B}" };
    format!(
        "The static joint torques (forces, for prismatic joints) that balance a wrench `[fx, fy, fz, nx, ny, nz]` exerted by the tool on its environment at the tool origin, expressed in {frame}: tau = J^T F (principle of virtual work).\n\n{}\n\n{}\n\n{}",
        code_block(&lines),
        angles_text(model),
        how
    )
}

pub fn combined_doc(with_det: bool, ops: Ops) -> String {
    let what = if with_det { "the pose, the base-frame Jacobian and the task's det" } else { "the pose and the base-frame Jacobian" };
    format!("Computes {what} together, paying for each sine and cosine once: the same values as `forward`, `jacobian`{} called separately.\n\n{}", if with_det { " and `det`" } else { "" }, ops_text(ops))
}

pub fn jacobian_sin_cos_doc(ops: Ops) -> String {
    format!("`jacobian` for control loops that already have each joint's sine and cosine: `sin_cos[i]` must be `q[i].sin_cos()` for every revolute joint (it is ignored for prismatic joints, whose `q[i]` is used). Constant offsets in the table are folded in by the addition formulas.\n\n{}", ops_text(ops))
}

pub fn det_doc(model: &Model, sq: &SquareTask, ops: Ops) -> String {
    let names = model.robot.names();
    format!(
        "The determinant of the task Jacobian, in closed form and factored:\n\n{}\n\nIt was {}.\n\n{}\n\n{}",
        code_block(&[format!("det = {}", model.task.as_ref().map(|t| task_det_text(&names, t, sq)).unwrap_or_else(|| factored_text(&names, &sq.det)))]),
        sq.det_where,
        angles_text(model),
        ops_text(ops)
    )
}

fn tolerance_text() -> &'static str {
    "Returns `None` when the configuration is singular: |det| <= tol * scale, where tol = sqrt(epsilon) of T (1.5e-8 for f64, 3.5e-4 for f32) and scale is the product over det's factors of the sum of their terms' magnitudes with every sine and cosine replaced by 1 and every prismatic variable by the robot's reach, the sum of its constant lengths (for the 2R arm, |l1|*|l2|): a tolerance relative to the robot's own lengths, never to a joint variable. Returns `None`, never inf or NaN, also for a NaN in `q` or `v` that reaches the result."
}

pub fn inverse_doc(model: &Model, sq: &SquareTask, ops: Option<Ops>, method: &str) -> String {
    let names = model.robot.names();
    let how = match &sq.adjugate {
        Some(adj) => {
            let lines: Vec<String> = adj.iter().map(|row| format!("[{}]", row.iter().map(|p| names.poly(p)).collect::<Vec<_>>().join(", "))).collect();
            format!("Closed form: the adjugate over the factored determinant, inverse = adj / ({}):\n\n{}", factored_text(&names, &sq.det), code_block(&lines))
        }
        None => format!("Computed by {method}: {} (the task is too large for a closed-form adjugate; the determinant check is closed-form).", inverse_method_text(sq, method == "LU")),
    };
    let cost = ops.map(ops_text).unwrap_or_default();
    format!("The inverse of the task Jacobian.\n\n{how}\n\n{}\n\n{cost}", tolerance_text())
}

pub fn joint_rates_doc(sq: &SquareTask, ops: Option<Ops>, method: &str) -> String {
    let how = match &sq.adjugate {
        Some(_) => "Closed form: adj(J) v / det, straight-line.".to_string(),
        None => format!("Solved by {method} ({}).", inverse_method_text(sq, method == "LU")),
    };
    let cost = ops.map(ops_text).unwrap_or_default();
    format!("The joint rates that produce the task velocity `v` (in the task's rows and frame): J(q)^-1 v.\n\n{how}\n\n{}\n\n{cost}", tolerance_text())
}

pub fn triangular_inverse_doc(model: &Model, sp: &crate::derive::task::TriangularInverse, ops: Ops) -> String {
    let names = model.robot.names();
    let mut lines = vec!["M =".to_string()];
    lines.extend(sp.m.iter().map(|r| format!("[{}]", r.iter().map(|p| names.poly(p)).collect::<Vec<_>>().join(", "))));
    lines.push("solved for, in order:".into());
    for b in &sp.blocks {
        let unknowns: Vec<String> = b.cols.iter().map(|&c| model.robot.variables.get(c).map_or_else(|| format!("qd{}", c + 1), |v| rate_name(&v.name.to_string()))).collect();
        let rows: Vec<String> = b.rows.iter().map(|r| ["vx", "vy", "vz", "wx", "wy", "wz"][*r].to_string()).collect();
        lines.push(format!("  {} from rows {} (det {})", unknowns.join(", "), rows.join(", "), factored_text(&names, &b.det)));
    }
    let guard = if sp.blocks.iter().all(|b| b.det.factors.is_empty()) { tolerance_text().to_string() } else { tolerance_text().replace("|det| <= tol * scale", "|det B| <= tol * scale(B) for a block B") };
    format!(
        "The inverse of the task Jacobian (or, for `joint_rates`, its product with `v`), in closed form: {}. J_task = [[I, -skew(d)], [0, I]] blockdiag(R, R) M with R the frame's orientation and d the offset from the point to the tool origin, so qd = M^-1 [u; w] with [u; w] = blockdiag(R^T, R^T) [v + d x w_task; w_task], and M^-1 is applied block by block along M's zero pattern, each block by its adjugate over its determinant (det J is their product, up to sign).\n\n{}\n\n{}\n\n{}",
        triangular_method_text(sp),
        code_block(&lines),
        guard,
        ops_text(ops)
    )
}

fn triangular_method_text(sp: &crate::derive::task::TriangularInverse) -> String {
    let at = if sp.point <= 6 { format!("the origin of {{{}}}", sp.point) } else { "the tool origin".to_string() };
    format!("closed form: a triangular solve over the blocks of M, the Jacobian about {at} in frame {{{}}}, where it splits finest", sp.k)
}

pub fn singularity_doc(sq: &SquareTask) -> String {
    let lines: Vec<String> = sq.singular.iter().map(|s| s.condition.clone()).collect();
    let list = if lines.is_empty() { "det has no factor that depends on the configuration: the task is never singular.".to_string() } else { code_block(&lines) };
    format!(
        "Which factor of det J vanishes at `q`, if any: the first factor f with |f| <= tol * scale(f), where scale(f) is the sum of its terms' magnitudes with sines and cosines replaced by 1 and prismatic variables by the robot's reach. The singular conditions, derived from the factored determinant:\n\n{list}"
    )
}

pub fn singular_factors_doc(sq: &SquareTask) -> String {
    let lines: Vec<String> = sq.singular.iter().enumerate().map(|(i, s)| format!("[{i}] {}", s.text)).collect();
    format!(
        "The value of each configuration-dependent factor of det J at `q`, divided by its scale (the sum of its terms' magnitudes with sines and cosines replaced by 1 and prismatic variables by the robot's reach), so in [-1, 1] while the variables stay within the reach and 0 exactly on that singular locus. The scale of a factor with no parameter or prismatic variable is a constant; the values are finite whenever the robot's lengths are not all zero.\n\n{}",
        code_block(&lines)
    )
}

/// `sqrt((l1*l2*s2)^2 + ...)`.
pub fn manipulability_text(names: &Names, minors: &[Factored]) -> String {
    let terms: Vec<String> = minors.iter().filter(|f| !f.is_zero()).map(|f| format!("({})^2", factored_text(names, f))).collect();
    if terms.is_empty() {
        "0".to_string()
    } else {
        format!("sqrt({})", terms.join(" + "))
    }
}

pub fn manipulability_doc(model: &Model, minors: &[Factored], ops: Ops) -> String {
    let names = model.robot.names();
    format!(
        "Yoshikawa's manipulability sqrt(det(J J^T)) of the task Jacobian, in closed form as the root of the sum of its squared maximal minors (Cauchy-Binet); zero exactly where the task loses rank. (`jacobian::redundancy` has the pseudo-inverse, damped least squares and the null-space projector for this redundant task.)\n\n{}\n\n{}\n\n{}",
        code_block(&[format!("manipulability = {}", manipulability_text(&names, minors))]),
        angles_text(model),
        ops_text(ops)
    )
}

pub fn new_doc(model: &Model) -> String {
    let params: Vec<String> = model.robot.params.iter().map(|p| format!("`{p}`")).collect();
    let name = model.robot.name.to_string();
    let typed = format!("\n\nName the type where the robot is made, `let robot: {name} = {name}::new(..);` (`{name}` is `{name}<f64>` in a type; in an expression the scalar is left to inference), or `{name}::<f32>::new(..)` for f32.");
    if params.is_empty() {
        format!("Creates the robot (its table has no symbolic parameters).{typed}")
    } else {
        format!("Creates the robot from its link parameters {}, in the order declared.{typed}", params.join(", "))
    }
}

#[cfg(test)]
mod tests {
    /// The triangular solve's rustdoc names each unknown after its variable (the UR5 with
    /// its joints named as a URDF names them), not by its column.
    #[test]
    fn the_triangular_solve_names_the_rates_after_the_variables() {
        let ur5 = quote::quote! {
            pub struct Ur5Named;
            convention: standard;
            links: [
                (theta,    d,        a,        alpha),
                (pan,      0.089159, 0,        90deg),
                (lift,     0,        -0.425,   0),
                (elbow,    0,        -0.39225, 0),
                (wrist1,   0.10915,  0,        90deg),
                (wrist2,   0.09465,  0,        -90deg),
                (wrist3,   0.0823,   0,        0),
            ];
            task: [vx, vy, vz, wx, wy, wz] in base;
        };
        let out = crate::expand(ur5).expect("the UR5 expands").to_string();
        let docs = out.split("solved for, in order:").nth(1).expect("the triangular solve's doc");
        let listed = docs.split("|det").next().unwrap_or_default();
        for rate in ["pan_dot", "lift_dot", "elbow_dot", "wrist1_dot", "wrist2_dot", "wrist3_dot"] {
            assert!(listed.contains(rate), "{rate} missing from {listed}");
        }
        assert!(!listed.contains("qd"), "{listed}");
    }
}
