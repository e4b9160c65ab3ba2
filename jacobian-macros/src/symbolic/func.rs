//! Functions of polynomials that the ring holds as atoms: `sqrt(u)`, `1/u`, `tan(u)`,
//! `atan2(y, x)`, `exp`, `ln`, `atan`, `asin`, `acos`, and `sin(u)`, `cos(u)` of an argument
//! that is not an integer sum of base angles (`sin(l*th)`, the sine of a prismatic variable).
//!
//! Each is interned for the expansion by its kind and its arguments in normal form, so that
//! equal functions of equal arguments are one atom and equality stays decidable up to the
//! functions' own identities. Products apply the ones that keep expressions short:
//! `sqrt(u)^2 = u`, `(1/u) u = 1` when u is a single atom, `sin(u)^2 = 1 - cos(u)^2`.
//! Derivatives follow the chain rule, each in terms of atoms of this table again.
//!
//! The table lives for one expansion (`lib.rs` empties it at the start and the end, as the
//! recombination memo), and an atom whose entry is gone reads as 0, never a panic.

use super::number::Number;
use super::poly::{Atom, Poly};
use std::cell::RefCell;

/// What function an atom is.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub enum Kind {
    Sqrt,
    Recip,
    Tan,
    Atan2,
    Sin,
    Cos,
    Exp,
    Ln,
    Atan,
    Asin,
    Acos,
}

impl Kind {
    /// The function's name as the input writes it (and the runtime's `__private` names it).
    pub fn name(self) -> &'static str {
        match self {
            Kind::Sqrt => "sqrt",
            Kind::Recip => "recip",
            Kind::Tan => "tan",
            Kind::Atan2 => "atan2",
            Kind::Sin => "sin",
            Kind::Cos => "cos",
            Kind::Exp => "exp",
            Kind::Ln => "ln",
            Kind::Atan => "atan",
            Kind::Asin => "asin",
            Kind::Acos => "acos",
        }
    }

    /// The value at numbers (y, x for atan2).
    pub fn apply(self, args: &[f64]) -> f64 {
        let x = args.first().copied().unwrap_or(f64::NAN);
        match self {
            Kind::Sqrt => x.sqrt(),
            Kind::Recip => 1.0 / x,
            Kind::Tan => x.tan(),
            Kind::Atan2 => x.atan2(args.get(1).copied().unwrap_or(f64::NAN)),
            Kind::Sin => x.sin(),
            Kind::Cos => x.cos(),
            Kind::Exp => x.exp(),
            Kind::Ln => x.ln(),
            Kind::Atan => x.atan(),
            Kind::Asin => x.asin(),
            Kind::Acos => x.acos(),
        }
    }
}

/// One interned function: its kind and arguments (two for `atan2`: y, then x).
#[derive(Clone, PartialEq, Eq, Debug)]
pub struct Func {
    pub kind: Kind,
    pub args: Vec<Poly>,
}

/// The most functions one expansion may intern (the atom's index is a u16).
const MAX_FUNCTIONS: usize = u16::MAX as usize;

thread_local! {
    static TABLE: RefCell<Vec<Func>> = const { RefCell::new(Vec::new()) };
}

/// Empties the table (at each expansion's start and end).
pub fn forget() {
    TABLE.with(|t| t.borrow_mut().clear());
}

/// The function atom `id` stands for.
pub fn get(id: u16) -> Option<Func> {
    TABLE.with(|t| t.borrow().get(id as usize).cloned())
}

/// The kind of atom `id`, without cloning its arguments.
pub fn kind(id: u16) -> Option<Kind> {
    TABLE.with(|t| t.borrow().get(id as usize).map(|f| f.kind))
}

/// The atom for `kind(args)`, interned; `None` when the table is full.
fn intern(kind: Kind, args: Vec<Poly>) -> Option<Atom> {
    TABLE.with(|t| {
        let mut table = t.borrow_mut();
        if let Some(i) = table.iter().position(|f| f.kind == kind && f.args == args) {
            return Some(Atom::Func(i as u16));
        }
        if table.len() >= MAX_FUNCTIONS {
            return None;
        }
        table.push(Func { kind, args });
        Some(Atom::Func((table.len() - 1) as u16))
    })
}

fn atom_or_nan(kind: Kind, args: Vec<Poly>) -> Poly {
    match intern(kind, args) {
        Some(a) => Poly::atom(a),
        None => Poly::constant(Number::approx(f64::NAN, 0.0)),
    }
}

/// A constant's value as a number: the f64 result, with a bound of a few ulps.
fn numeric(x: f64) -> Poly {
    Poly::constant(Number::approx(x, 4.0 * f64::EPSILON * x.abs()))
}

pub fn sqrt(u: &Poly) -> Poly {
    match u.as_constant() {
        Some(c) => numeric(c.to_f64().sqrt()),
        None => atom_or_nan(Kind::Sqrt, vec![u.clone()]),
    }
}

/// `1/u`: a number for a constant, the argument back for `1/(1/v)`, else the atom of u with
/// its leading coefficient pulled out (so that 1/(2x) and 1/x share an atom).
pub fn recip(u: &Poly) -> Poly {
    if let Some(c) = u.as_constant() {
        return match c.recip() {
            Some(r) => Poly::constant(r),
            None => Poly::constant(Number::approx(f64::NAN, 0.0)),
        };
    }
    if let Some(Atom::Func(id)) = single_atom(u) {
        if let Some(Func { kind: Kind::Recip, args }) = get(id) {
            return args.into_iter().next().unwrap_or_default();
        }
    }
    let lead = u.terms().next().map(|(_, c)| c).unwrap_or(Number::ONE);
    let Some(inverse) = lead.recip() else { return atom_or_nan(Kind::Recip, vec![u.clone()]) };
    atom_or_nan(Kind::Recip, vec![u.scale(inverse)]).scale(inverse)
}

/// A function of one argument (not `Recip`, whose constructor normalises): a number for a
/// constant argument, else its atom.
pub fn unary(kind: Kind, u: &Poly) -> Poly {
    if kind == Kind::Recip {
        return recip(u);
    }
    match u.as_constant() {
        Some(c) => numeric(kind.apply(&[c.to_f64()])),
        None => atom_or_nan(kind, vec![u.clone()]),
    }
}

pub fn atan2(y: &Poly, x: &Poly) -> Poly {
    match (y.as_constant(), x.as_constant()) {
        (Some(a), Some(b)) => numeric(a.to_f64().atan2(b.to_f64())),
        _ => atom_or_nan(Kind::Atan2, vec![y.clone(), x.clone()]),
    }
}

pub fn sin(u: &Poly) -> Poly {
    unary(Kind::Sin, u)
}

pub fn cos(u: &Poly) -> Poly {
    unary(Kind::Cos, u)
}

/// The atom when `p` is exactly one atom with coefficient 1.
pub fn single_atom(p: &Poly) -> Option<Atom> {
    let mut terms = p.terms();
    let (m, c) = terms.next()?;
    (terms.next().is_none() && c.is_one() && m.len() == 1 && m[0].1 == 1).then(|| m[0].0)
}

/// d f(args) / dx by the chain rule, for the derivative `Poly::derivative` is taking (`atom`
/// the variable's own atom, `rates` its rates of the base angles).
pub fn derivative(id: u16, atom: Option<Atom>, rates: &[i8]) -> Poly {
    let Some(f) = get(id) else { return Poly::zero() };
    let d = |p: &Poly| p.derivative(atom, rates);
    let this = Poly::atom(Atom::Func(id));
    let first = f.args.first().cloned().unwrap_or_default();
    match f.kind {
        // sqrt(u)' = u' / (2 sqrt(u))
        Kind::Sqrt => &d(&first).scale(Number::one_over(2)) * &recip(&this),
        // (1/u)' = -u' (1/u)^2
        Kind::Recip => -&(&d(&first) * &(&this * &this)),
        // tan(u)' = u' (1 + tan(u)^2)
        Kind::Tan => &d(&first) * &(&Poly::int(1) + &(&this * &this)),
        // atan2(y, x)' = (x y' - y x') / (x^2 + y^2)
        Kind::Atan2 => {
            let x = f.args.get(1).cloned().unwrap_or_default();
            let numerator = &(&x * &d(&first)) - &(&first * &d(&x));
            &numerator * &recip(&(&(&x * &x) + &(&first * &first)))
        }
        Kind::Sin => &d(&first) * &cos(&first),
        Kind::Cos => -&(&d(&first) * &sin(&first)),
        Kind::Exp => &d(&first) * &this,
        // ln(u)' = u'/u
        Kind::Ln => &d(&first) * &recip(&first),
        // atan(u)' = u'/(1 + u^2)
        Kind::Atan => &d(&first) * &recip(&(&Poly::int(1) + &(&first * &first))),
        // asin(u)' = u'/sqrt(1 - u^2), acos(u)' = -u'/sqrt(1 - u^2)
        Kind::Asin => &d(&first) * &recip(&sqrt(&(&Poly::int(1) - &(&first * &first)))),
        Kind::Acos => -&(&d(&first) * &recip(&sqrt(&(&Poly::int(1) - &(&first * &first))))),
    }
}

/// Whether an atom moves with the configuration: every atom but a parameter, and a function
/// of parameters only.
pub fn moves(a: Atom) -> bool {
    match a {
        Atom::Param(_) => false,
        Atom::Func(id) => get(id).is_some_and(|f| f.args.iter().any(|p| p.atoms().into_iter().any(moves))),
        _ => true,
    }
}

/// Whether `p` is a single reciprocal atom `1/u`.
pub fn is_reciprocal(p: &Poly) -> bool {
    matches!(single_atom(p), Some(Atom::Func(id)) if kind(id) == Some(Kind::Recip))
}

/// The divisors u of every reciprocal `1/u` in `p`, also inside other functions' arguments.
pub fn divisors(p: &Poly, out: &mut Vec<Poly>) {
    for a in p.atoms() {
        let Atom::Func(id) = a else { continue };
        let Some(f) = get(id) else { continue };
        if f.kind == Kind::Recip && !out.contains(&f.args[0]) {
            out.push(f.args[0].clone());
        }
        for arg in &f.args {
            divisors(arg, out);
        }
    }
}

/// Whether function `id` depends on the given joint (through its arguments).
pub fn depends_on_joint(id: u16, joint: usize) -> bool {
    get(id).is_some_and(|f| f.args.iter().any(|a| a.depends_on_joint(joint)))
}

/// The value of function `id` at the given atom values.
pub fn eval(id: u16, value: &dyn Fn(Atom) -> f64) -> f64 {
    let Some(f) = get(id) else { return 0.0 };
    let args: Vec<f64> = f.args.iter().map(|a| a.eval(value)).collect();
    f.kind.apply(&args)
}

/// The product rules of the module doc, for `Poly`'s multiplication: `Some(replacement)`
/// when the monomial `m` (with coefficient `c`) contains a function atom one of them applies
/// to, as the polynomial it equals.
pub fn reduce(m: &[(Atom, u32)], c: Number) -> Option<Poly> {
    for (i, &(a, e)) in m.iter().enumerate() {
        let Atom::Func(id) = a else { continue };
        let Some(f) = get(id) else { continue };
        let rest = |drop: u32| -> Vec<(Atom, u32)> {
            let mut r = m.to_vec();
            r[i].1 -= drop;
            r.retain(|&(_, e)| e > 0);
            r
        };
        match f.kind {
            Kind::Sqrt if e >= 2 => return Some(&Poly::monomial(rest(2), c) * &f.args[0]),
            Kind::Sin if e >= 2 => {
                let cos2 = &cos(&f.args[0]) * &cos(&f.args[0]);
                return Some(&Poly::monomial(rest(2), c) * &(&Poly::int(1) - &cos2));
            }
            Kind::Recip => {
                let Some(inner) = single_atom(&f.args[0]) else { continue };
                if let Some(j) = m.iter().position(|&(b, _)| b == inner) {
                    let mut r = m.to_vec();
                    r[i].1 -= 1;
                    r[j].1 -= 1;
                    r.retain(|&(_, e)| e > 0);
                    return Some(Poly::monomial(r, c));
                }
            }
            _ => {}
        }
    }
    None
}

/// The atom's text: `sqrt(..)`, `1/(..)`, `tan(..)`, `atan2(.., ..)`, `sin(..)`, `cos(..)`,
/// each argument printed by `show`.
pub fn text(id: u16, show: &dyn Fn(&Poly) -> String) -> String {
    let Some(f) = get(id) else { return "?".to_string() };
    let args: Vec<String> = f.args.iter().map(show).collect();
    match f.kind {
        Kind::Recip => format!("1/({})", args[0]),
        Kind::Atan2 => format!("atan2({}, {})", args[0], args.get(1).map(String::as_str).unwrap_or("")),
        kind => format!("{}({})", kind.name(), args[0]),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn x() -> Poly {
        Poly::atom(Atom::Slide(0))
    }

    #[test]
    fn identities_of_products() {
        forget();
        let u = &(&x() * &x()) + &Poly::int(1);
        let r = sqrt(&u);
        assert_eq!(&r * &r, u);
        let inv = recip(&r);
        assert_eq!(&inv * &r, Poly::int(1));
        assert_eq!(recip(&recip(&x())), x());
        // 1/(2x) is half of 1/x: one atom.
        assert_eq!(recip(&x().scale(Number::int(2))), recip(&x()).scale(Number::one_over(2)));
        let s = sin(&(&x() * &x()));
        let c = cos(&(&x() * &x()));
        assert_eq!(&(&s * &s) + &(&c * &c), Poly::int(1));
        forget();
    }

    #[test]
    fn derivatives_match_differences() {
        forget();
        let u = &(&x() * &x()) + &Poly::int(2);
        let y = &x() + &Poly::int(1);
        let half = x().scale(Number::one_over(3));
        let cases = [sqrt(&u), recip(&u), unary(Kind::Tan, &x()), atan2(&y, &u), sin(&u), &cos(&u) * &sqrt(&u), unary(Kind::Exp, &y), unary(Kind::Ln, &u), unary(Kind::Atan, &u), unary(Kind::Asin, &half), unary(Kind::Acos, &half)];
        for f in cases {
            let df = f.derivative(Some(Atom::Slide(0)), &[]);
            for x0 in [-1.3, 0.2, 0.9] {
                let at = |v: f64| move |a: Atom| if a == Atom::Slide(0) { v } else { 0.0 };
                let h = 1e-6;
                let numeric = (f.eval(&at(x0 + h)) - f.eval(&at(x0 - h))) / (2.0 * h);
                assert!((df.eval(&at(x0)) - numeric).abs() < 1e-6, "{x0}: {} vs {numeric}", df.eval(&at(x0)));
            }
        }
        forget();
    }
}
