//! Forward kinematics given as expressions (`joints:` with `forward:` or `transform:`): the
//! rules on the names, the functions and the transform, and the checked expressions with
//! every name resolved.
//!
//! Rules, each an error at its token:
//! - every name is a parameter, a joint or `pi` (else "unknown name", with a suggestion);
//! - every function is one the engine can differentiate, with its number of arguments, and a
//!   constant argument is in its domain (`sqrt(-1)` is an error);
//! - a sine or cosine of an integer sum of revolute joints plus a constant angle
//!   (`cos(th1 + th2 - 30deg)`) is the algebra's own trig, which recombines as the textbook
//!   writes it (c12); any other argument, `tan`, `sqrt`, `atan2` and a division by an
//!   expression are function atoms of the engine (`symbolic::func`);
//! - a transform is 4 x 4 with last row 0 0 0 1 as written, and its rotation is orthonormal
//!   with determinant +1, checked at sample configurations (the message names the entries).

use super::Ctxt;
use crate::check::model::{Joint, JointKind};
use crate::parse::expr::{BinOp, Expr};
use crate::symbol;
use crate::symbolic::number::Number;
use proc_macro2::Span;
use std::collections::BTreeMap;
use syn::Ident;

/// A checked expression: names resolved, numbers exact where written so.
#[derive(Clone, Debug)]
pub enum Checked {
    /// `radians + pi * pi_multiple`: degrees and `pi` stay exact multiples of pi.
    Const { radians: Number, pi: Number },
    Param(usize),
    Joint(usize),
    Neg(Box<Checked>),
    Add(Box<Checked>, Box<Checked>),
    Sub(Box<Checked>, Box<Checked>),
    Mul(Box<Checked>, Box<Checked>),
    /// Divided by a non-zero constant.
    Scale(Box<Checked>, Number),
    Pow(Box<Checked>, u32),
    Sin(Angle),
    Cos(Angle),
    /// Divided by an expression of the joints or parameters.
    Div(Box<Checked>, Box<Checked>),
    /// `tan`, `sqrt`, `atan2` (y, x), or `sin`/`cos` of an argument that is not an angle sum.
    Func(crate::symbolic::func::Kind, Vec<Checked>),
}

/// The argument of a sine or cosine: integer multiples of revolute joints plus a constant.
#[derive(Clone, Debug, Default)]
pub struct Angle {
    pub joints: BTreeMap<usize, i8>,
    pub radians: Number,
    pub pi: Number,
}

/// What the expressions give.
pub enum Form {
    /// `forward:`: each output's name and expression.
    Outputs(Vec<(Ident, Checked)>),
    /// `transform:`: rows 1 to 3 of the 4 x 4 pose, 4 entries each.
    Transform(Vec<Vec<Checked>>),
}

/// The checked expression input.
pub struct Expressions {
    pub form: Form,
    /// Joints (by index) that appear in no output: their Jacobian columns are zero.
    pub unused: Vec<usize>,
    /// Revolute joints whose value appears outside a sine or cosine of an angle sum (`phi =
    /// th1 + th2`): the outputs are not 2 pi periodic in them, so inverse kinematics must not
    /// wrap them.
    pub angle_values: Vec<usize>,
}

/// Whether joint `j`'s value appears outside the algebra's own sines and cosines.
pub fn uses_value(c: &Checked, j: usize) -> bool {
    match c {
        Checked::Joint(i) => *i == j,
        Checked::Const { .. } | Checked::Param(_) | Checked::Sin(_) | Checked::Cos(_) => false,
        Checked::Neg(x) | Checked::Scale(x, _) | Checked::Pow(x, _) => uses_value(x, j),
        Checked::Add(a, b) | Checked::Sub(a, b) | Checked::Mul(a, b) | Checked::Div(a, b) => uses_value(a, j) || uses_value(b, j),
        Checked::Func(_, args) => args.iter().any(|a| uses_value(a, j)),
    }
}

/// The names an expression may use.
pub struct Scope<'a> {
    pub params: &'a [Ident],
    pub joints: &'a [Joint],
}

/// Rule: `joints:` names each joint once, as a field-free identifier that is no parameter,
/// each `revolute` (the default) or `prismatic`.
pub fn check_joints(list: &[crate::parse::ast::JointDecl], span: Span, params: &[Ident], cx: &mut Ctxt) -> Vec<Joint> {
    let mut out: Vec<Joint> = Vec::new();
    for (name, kind) in list {
        let kind = match kind.as_ref().map(|k| k.to_string()) {
            None => JointKind::Revolute,
            Some(k) if k == symbol::REVOLUTE => JointKind::Revolute,
            Some(k) if k == symbol::PRISMATIC => JointKind::Prismatic,
            Some(k) => {
                let hint = symbol::nearest(&k, [symbol::REVOLUTE, symbol::PRISMATIC]).map(|s| format!("did you mean `{s}`? ")).unwrap_or_default();
                cx.error(kind.as_ref().map_or(name.span(), Ident::span), format!("unknown joint kind `{k}`: {hint}write `{name}: revolute` or `{name}: prismatic`"));
                JointKind::Revolute
            }
        };
        if out.iter().any(|j| j.name == *name) {
            cx.error(name.span(), format!("joint `{name}` is named twice: remove this `{name}`"));
        } else if params.iter().any(|p| p == name) {
            cx.error(name.span(), format!("`{name}` is both a parameter and a joint: name one of them differently"));
        } else if *name == symbol::PI {
            cx.error(name.span(), "`pi` is the constant 3.14159...; name the joint differently");
        } else {
            let index = out.len();
            out.push(Joint { name: name.clone(), kind, sign: 1, drive: crate::check::model::Drive::own(index) });
        }
    }
    if out.is_empty() && list.is_empty() {
        cx.error(span, "`joints:` is empty: name the joint variables, e.g. `joints: [th1, d2: prismatic, th3];`");
    }
    if out.len() > symbol::MAX_JOINTS {
        cx.error(span, format!("{} joints: the macro supports at most {}", out.len(), symbol::MAX_JOINTS));
    }
    out
}

/// The checked expression, or its errors pushed to `cx`.
pub fn check(e: &Expr, scope: &Scope, cx: &mut Ctxt) -> Option<Checked> {
    match resolve(e, scope) {
        Ok(c) => Some(c),
        Err(err) => {
            cx.push(err);
            None
        }
    }
}

fn resolve(e: &Expr, scope: &Scope) -> syn::Result<Checked> {
    Ok(match e {
        Expr::Number { .. } => {
            let (radians, pi) = constant(e)?;
            Checked::Const { radians, pi }
        }
        Expr::Name(name) => name_of(name, scope)?,
        Expr::Neg(x, _) => Checked::Neg(Box::new(resolve(x, scope)?)),
        Expr::Binary { op, left, right } => {
            let (l, r) = (resolve(left, scope)?, resolve(right, scope)?);
            match op {
                BinOp::Add => Checked::Add(Box::new(l), Box::new(r)),
                BinOp::Sub => Checked::Sub(Box::new(l), Box::new(r)),
                BinOp::Mul => Checked::Mul(Box::new(l), Box::new(r)),
                BinOp::Div => divide(l, r, right)?,
            }
        }
        Expr::Pow { base, exponent, .. } => {
            let b = resolve(base, scope)?;
            match (u32::try_from(*exponent), constant_value(&b)) {
                (Ok(k), _) => Checked::Pow(Box::new(b), k),
                // A constant to a negative power is a number.
                (Err(_), Some(c)) => match pow_number(c, *exponent) {
                    Some(v) => Checked::Const { radians: v, pi: Number::ZERO },
                    None => return Err(e.error("this power is zero or beyond the range of f64")),
                },
                (Err(_), None) => {
                    let one = Checked::Const { radians: Number::ONE, pi: Number::ZERO };
                    Checked::Div(Box::new(one), Box::new(Checked::Pow(Box::new(b), exponent.unsigned_abs())))
                }
            }
        }
        Expr::Call { func, args, .. } => call(e, func, args, scope)?,
    })
}

/// `pi`, a parameter or a joint.
fn name_of(name: &Ident, scope: &Scope) -> syn::Result<Checked> {
    let text = name.to_string();
    if text == symbol::PI {
        return Ok(Checked::Const { radians: Number::ZERO, pi: Number::ONE });
    }
    if let Some(i) = scope.params.iter().position(|p| *p == text) {
        return Ok(Checked::Param(i));
    }
    if let Some(j) = scope.joints.iter().position(|j| j.name == text) {
        return Ok(Checked::Joint(j));
    }
    let names: Vec<String> = scope.params.iter().map(|p| p.to_string()).chain(scope.joints.iter().map(|j| j.name.to_string())).collect();
    let hint = match symbol::nearest(&text, names.iter().map(String::as_str)) {
        Some(n) => format!("did you mean `{n}`?"),
        None => "declare it in `params:` (a constant of the robot) or `joints:` (a variable)".to_string(),
    };
    Err(syn::Error::new(name.span(), format!("unknown name `{text}`: {hint}")))
}

/// A number literal as (radians or length, multiple of pi).
fn constant(e: &Expr) -> syn::Result<(Number, Number)> {
    let Expr::Number { digits, suffix, span } = e else { return Ok((Number::ZERO, Number::ZERO)) };
    let Some(value) = Number::parse_decimal(digits) else {
        return Err(syn::Error::new(*span, "this number is beyond the range of f64 (about 1.8e308)"));
    };
    match suffix.as_str() {
        "" | symbol::RAD | "f64" | "f32" => Ok((value, Number::ZERO)),
        symbol::DEG => Ok((Number::ZERO, value * Number::one_over(180))),
        other => Err(syn::Error::new(*span, format!("unknown unit `{other}`: write `{digits}deg` for degrees, or a plain number for radians and lengths"))),
    }
}

/// The value of a constant expression, as a number (`pi` rounded to f64).
fn constant_value(c: &Checked) -> Option<Number> {
    match c {
        Checked::Const { radians, pi } => Some(constant_number(*radians, *pi)),
        Checked::Neg(x) => constant_value(x).map(|v| -v),
        Checked::Add(a, b) => Some(constant_value(a)? + constant_value(b)?),
        Checked::Sub(a, b) => Some(constant_value(a)? - constant_value(b)?),
        Checked::Mul(a, b) => Some(constant_value(a)? * constant_value(b)?),
        Checked::Scale(a, k) => Some(constant_value(a)? * *k),
        Checked::Pow(a, k) => pow_number(constant_value(a)?, *k as i32),
        Checked::Div(a, b) => constant_value(a)?.checked_div(constant_value(b)?),
        Checked::Func(kind, args) => {
            let values: Option<Vec<f64>> = args.iter().map(|a| constant_value(a).map(Number::to_f64)).collect();
            let v = kind.apply(&values?);
            v.is_finite().then(|| Number::approx(v, 4.0 * f64::EPSILON * v.abs()))
        }
        _ => None,
    }
}

/// `radians + pi * multiple` as a number: exact without `pi`, else with pi's f64 (and its
/// rounding in the error bound).
pub fn constant_number(radians: Number, pi: Number) -> Number {
    if pi.is_zero() {
        return radians;
    }
    let value = pi.to_f64() * std::f64::consts::PI;
    radians + Number::approx(value, 4.0 * f64::EPSILON * value.abs().max(1.0))
}

fn pow_number(c: Number, k: i32) -> Option<Number> {
    let base = if k < 0 { c.recip()? } else { c };
    let v = (0..k.unsigned_abs()).fold(Number::ONE, |acc, _| acc * base);
    v.is_finite().then_some(v)
}

/// Rule: a constant divisor is not zero. A divisor of the joints or parameters is a function
/// atom (its zeros are listed among the singularities).
fn divide(left: Checked, right: Checked, right_expr: &Expr) -> syn::Result<Checked> {
    let Some(divisor) = constant_value(&right) else { return Ok(Checked::Div(Box::new(left), Box::new(right))) };
    match divisor.recip() {
        Some(r) => Ok(Checked::Scale(Box::new(left), r)),
        None => Err(right_expr.error("division by zero")),
    }
}

/// Rule: a known function with its number of arguments; sin and cos of an angle the closed
/// forms hold.
fn call(e: &Expr, func: &Ident, args: &[Expr], scope: &Scope) -> syn::Result<Checked> {
    let name = func.to_string();
    let Some(&(known, arity)) = symbol::FUNCTIONS.iter().find(|(f, _)| *f == name) else {
        let list = symbol::FUNCTIONS.iter().map(|(f, _)| format!("`{f}`")).collect::<Vec<_>>().join(", ");
        let hint = symbol::nearest(&name, symbol::FUNCTIONS.iter().map(|(f, _)| *f)).map(|f| format!("did you mean `{f}`? ")).unwrap_or_default();
        return Err(syn::Error::new(func.span(), format!("unknown function `{name}`: the engine cannot differentiate it; {hint}the expressions may call {list}")));
    };
    if args.len() != arity {
        return Err(e.error(format!("`{known}` takes {arity} argument{}, not {}", if arity == 1 { "" } else { "s" }, args.len())));
    }
    use crate::symbolic::func::Kind;
    let checked: Vec<Checked> = args.iter().map(|a| resolve(a, scope)).collect::<syn::Result<_>>()?;
    let kind = match known {
        "sin" | "cos" => {
            // The algebra's own trig where the argument is an angle sum of revolute joints.
            let mut angle = Angle::default();
            if linear(&checked[0], Number::ONE, &mut angle, scope).is_ok() {
                return Ok(if known == "sin" { Checked::Sin(angle) } else { Checked::Cos(angle) });
            }
            if known == "sin" { Kind::Sin } else { Kind::Cos }
        }
        "tan" => Kind::Tan,
        "sqrt" => Kind::Sqrt,
        "exp" => Kind::Exp,
        "ln" | "log" => Kind::Ln,
        "atan" => Kind::Atan,
        "asin" => Kind::Asin,
        "acos" => Kind::Acos,
        _ => Kind::Atan2,
    };
    // Rule: a constant argument is in the function's domain.
    let values: Option<Vec<f64>> = checked.iter().map(|c| constant_value(c).map(Number::to_f64)).collect();
    if let Some(v) = values {
        if !kind.apply(&v).is_finite() {
            return Err(e.error(format!("`{known}` of {} is not a finite number", v.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(", "))));
        }
    }
    Ok(Checked::Func(kind, checked))
}

/// Adds `k * c` to `angle`, or says why `c` is not such a sum.
fn linear(c: &Checked, k: Number, angle: &mut Angle, scope: &Scope) -> Result<(), String> {
    match c {
        Checked::Const { radians, pi } => {
            angle.radians = angle.radians + *radians * k;
            angle.pi = angle.pi + *pi * k;
        }
        Checked::Joint(j) => {
            let joint = &scope.joints[*j];
            if joint.kind == JointKind::Prismatic {
                return Err(format!("`{}` is a prismatic joint", joint.name));
            }
            let Some(step) = integer(k) else { return Err(format!("`{}` has the multiple {}, not an integer", joint.name, k.to_f64())) };
            let next = i128::from(angle.joints.get(j).copied().unwrap_or(0)) + step;
            let Ok(next) = i8::try_from(next).map_err(|_| ()).and_then(|n| if n.unsigned_abs() <= 16 { Ok(n) } else { Err(()) }) else {
                return Err(format!("the multiple of `{}` is beyond 16", joint.name));
            };
            angle.joints.insert(*j, next);
            angle.joints.retain(|_, m| *m != 0);
        }
        Checked::Param(p) => return Err(format!("`{}` is a parameter", scope.params[*p])),
        Checked::Neg(x) => linear(x, -k, angle, scope)?,
        Checked::Add(a, b) => {
            linear(a, k, angle, scope)?;
            linear(b, k, angle, scope)?;
        }
        Checked::Sub(a, b) => {
            linear(a, k, angle, scope)?;
            linear(b, -k, angle, scope)?;
        }
        Checked::Scale(a, s) => linear(a, k * *s, angle, scope)?,
        Checked::Mul(a, b) => match (constant_value(a), constant_value(b)) {
            (Some(x), _) => linear(b, k * x, angle, scope)?,
            (_, Some(x)) => linear(a, k * x, angle, scope)?,
            _ => return Err("it multiplies two expressions of the joints".to_string()),
        },
        Checked::Pow(a, e) => match constant_value(a) {
            Some(x) => linear(&Checked::Const { radians: pow_number(x, *e as i32).ok_or("a power beyond f64")?, pi: Number::ZERO }, k, angle, scope)?,
            None => return Err("it has a power of a joint".to_string()),
        },
        Checked::Sin(_) | Checked::Cos(_) => return Err("it has a sine or cosine inside".to_string()),
        Checked::Div(..) | Checked::Func(..) => return Err("it has a function of the joints inside".to_string()),
    }
    Ok(())
}

fn integer(k: Number) -> Option<i128> {
    if !k.is_integer() {
        return None;
    }
    let v = k.to_f64();
    (v.abs() < 1e6).then_some(v.round() as i128)
}

/// Whether a checked expression uses joint `j`.
pub fn uses_joint(c: &Checked, j: usize) -> bool {
    match c {
        Checked::Joint(i) => *i == j,
        Checked::Const { .. } | Checked::Param(_) => false,
        Checked::Neg(x) | Checked::Scale(x, _) | Checked::Pow(x, _) => uses_joint(x, j),
        Checked::Add(a, b) | Checked::Sub(a, b) | Checked::Mul(a, b) => uses_joint(a, j) || uses_joint(b, j),
        Checked::Sin(a) | Checked::Cos(a) => a.joints.contains_key(&j),
        Checked::Div(a, b) => uses_joint(a, j) || uses_joint(b, j),
        Checked::Func(_, args) => args.iter().any(|a| uses_joint(a, j)),
    }
}

/// The value in f64 at the given parameters and joints (the transform's sample check).
pub fn eval(c: &Checked, params: &[f64], q: &[f64]) -> f64 {
    let angle = |a: &Angle| a.radians.to_f64() + a.pi.to_f64() * std::f64::consts::PI + a.joints.iter().map(|(&j, &k)| f64::from(k) * q[j]).sum::<f64>();
    match c {
        Checked::Const { radians, pi } => radians.to_f64() + pi.to_f64() * std::f64::consts::PI,
        Checked::Param(i) => params[*i],
        Checked::Joint(j) => q[*j],
        Checked::Neg(x) => -eval(x, params, q),
        Checked::Add(a, b) => eval(a, params, q) + eval(b, params, q),
        Checked::Sub(a, b) => eval(a, params, q) - eval(b, params, q),
        Checked::Mul(a, b) => eval(a, params, q) * eval(b, params, q),
        Checked::Scale(a, k) => eval(a, params, q) * k.to_f64(),
        Checked::Pow(a, k) => eval(a, params, q).powi(*k as i32),
        Checked::Sin(a) => angle(a).sin(),
        Checked::Cos(a) => angle(a).cos(),
        Checked::Div(a, b) => eval(a, params, q) / eval(b, params, q),
        Checked::Func(kind, args) => kind.apply(&args.iter().map(|a| eval(a, params, q)).collect::<Vec<_>>()),
    }
}

/// Rule: the transform is 4 rows of 4 entries and its last row is exactly `0, 0, 0, 1`.
/// Returns the first three rows' checked entries when every entry checked.
pub fn check_transform_shape(rows: &[crate::parse::ast::TransformRow], span: Span, scope: &Scope, cx: &mut Ctxt) -> Option<Vec<Vec<Checked>>> {
    if rows.len() != 4 {
        cx.error(span, format!("a transform has 4 rows of 4 entries ([R p], then [0, 0, 0, 1]); this one has {} rows", rows.len()));
        return None;
    }
    let mut out = Vec::new();
    let before = cx.count();
    for (r, (cells, row_span)) in rows.iter().enumerate() {
        if cells.len() != 4 {
            cx.error(*row_span, format!("row {} of the transform has {} entries; each row has 4", r + 1, cells.len()));
            continue;
        }
        let mut row = Vec::new();
        for (c, cell) in cells.iter().enumerate() {
            let checked = match cell {
                Ok(e) => check(e, scope, cx),
                Err(err) => {
                    cx.push(err.clone());
                    None
                }
            };
            if let (3, Some(value), Ok(e)) = (r, &checked, cell) {
                let wanted = if c == 3 { Number::ONE } else { Number::ZERO };
                if constant_value(value) != Some(wanted) {
                    cx.push(e.error(format!("the last row of a transform is `0, 0, 0, 1`: this entry must be {}", if c == 3 { 1 } else { 0 })));
                }
            }
            row.extend(checked);
        }
        out.push(row);
    }
    if cx.count() > before {
        return None;
    }
    out.truncate(3);
    Some(out)
}

/// Rule: the rotation R (the first three rows' first three entries) is orthonormal with
/// determinant +1: R R^T = I at sample configurations and parameter values, to 1e-9. The
/// error names the entries whose rows fail.
pub fn check_rotation(rows: &[Vec<Checked>], scope: &Scope, row_spans: &[Span], cx: &mut Ctxt) {
    let span = |i: usize| row_spans.get(i).copied().unwrap_or_else(Span::call_site);
    let samples: [(f64, f64); 4] = [(0.37, 0.61), (-1.13, 1.7), (2.29, 0.83), (-0.71, 1.21)];
    for (k, (q0, p0)) in samples.iter().enumerate() {
        let q: Vec<f64> = (0..scope.joints.len()).map(|j| q0 + 0.53 * j as f64 * (k as f64 + 1.0)).collect();
        let params: Vec<f64> = (0..scope.params.len()).map(|i| p0 + 0.17 * i as f64).collect();
        let r: Vec<Vec<f64>> = rows.iter().map(|row| row[..3].iter().map(|c| eval(c, &params, &q)).collect()).collect();
        for i in 0..3 {
            for j in i..3 {
                let dot: f64 = (0..3).map(|m| r[i][m] * r[j][m]).sum();
                let wanted = if i == j { 1.0 } else { 0.0 };
                if (dot - wanted).abs() > 1e-9 || !dot.is_finite() {
                    let at = scope.joints.iter().zip(&q).map(|(j, v)| format!("{} = {v:.3}", j.name)).collect::<Vec<_>>().join(", ");
                    let what = match i == j {
                        true => format!("row {} of the rotation (r{0}1, r{0}2, r{0}3) has squared length {dot:.6}, not 1", i + 1),
                        false => format!("rows {} and {} of the rotation (r{0}1..r{0}3 and r{1}1..r{1}3) are not orthogonal: their dot product is {dot:.6}", i + 1, j + 1),
                    };
                    cx.push(crate::parse::expr::spanning(span(i), span(j), format!("the transform's rotation is not orthonormal: {what} at {at}")));
                    return;
                }
            }
        }
        let det = r[0][0] * (r[1][1] * r[2][2] - r[1][2] * r[2][1]) - r[0][1] * (r[1][0] * r[2][2] - r[1][2] * r[2][0]) + r[0][2] * (r[1][0] * r[2][1] - r[1][1] * r[2][0]);
        if det < 0.0 {
            cx.push(crate::parse::expr::spanning(span(0), span(2), "the transform's rotation has determinant -1: it is a reflection, not a rotation (swap two columns' signs or order)"));
            return;
        }
    }
}

/// The expression input's rules (see the module doc), with what parsed.
pub fn check_outputs(outputs: &[crate::parse::ast::ForwardOutput], span: Span, scope: &Scope, cx: &mut Ctxt) -> Option<Vec<(Ident, Checked)>> {
    if outputs.is_empty() {
        cx.error(span, "`forward:` is empty: give each output as `name = expression`, e.g. `forward: [px = l1*cos(th1), py = l1*sin(th1)];`");
        return None;
    }
    let before = cx.count();
    let mut out: Vec<(Ident, Checked)> = Vec::new();
    for o in outputs {
        if out.iter().any(|(n, _)| *n == o.name) {
            cx.error(o.name.span(), format!("output `{}` is given twice: remove one", o.name));
        }
        let checked = match &o.expr {
            Ok(e) => check(e, scope, cx),
            Err(err) => {
                cx.push(err.clone());
                None
            }
        };
        if let Some(c) = checked {
            out.push((o.name.clone(), c));
        }
    }
    (cx.count() == before).then_some(out)
}

/// The joints that no expression uses.
pub fn unused_joints(all: &[&Checked], joints: usize) -> Vec<usize> {
    (0..joints).filter(|&j| !all.iter().any(|c| uses_joint(c, j))).collect()
}
