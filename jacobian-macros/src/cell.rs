//! One table cell -> a linear form `constant + k*pi + sum(coef * name)` with exact rational
//! coefficients. Accepted: integers, decimals, `pi`, angles in degrees (`-90deg`, `12.5deg`),
//! names, `+ - * /` with at least one constant side of `*` and a constant divisor, and
//! parentheses. Everything else is an error pointing at the token.

use crate::symbol;
use crate::symbolic::rational::Rational;
use proc_macro2::Span;
use std::collections::BTreeMap;
use syn::spanned::Spanned;
use syn::{BinOp, Expr, Lit, UnOp};

#[derive(Clone, Debug, Default)]
pub struct Linear {
    pub constant: Rational,
    /// The multiple of pi (degrees are stored here: 90deg = pi/2).
    pub pi: Rational,
    /// Where `pi` was written, if anywhere (for "pi in a length" errors).
    pub pi_span: Option<Span>,
    /// name -> (coefficient, where it was written)
    pub symbols: BTreeMap<String, (Rational, Span)>,
}

impl Linear {
    fn constant(c: Rational) -> Linear {
        Linear { constant: c, ..Linear::default() }
    }

    fn is_constant(&self) -> bool {
        self.symbols.is_empty() && self.pi.is_zero()
    }

    fn scale(mut self, k: Rational) -> Linear {
        self.constant = self.constant * k;
        self.pi = self.pi * k;
        for (c, _) in self.symbols.values_mut() {
            *c = *c * k;
        }
        self.symbols.retain(|_, (c, _)| !c.is_zero());
        self
    }

    fn add(mut self, other: Linear, sign: Rational) -> Linear {
        self.constant = self.constant + other.constant * sign;
        self.pi = self.pi + other.pi * sign;
        self.pi_span = self.pi_span.or(other.pi_span);
        for (name, (c, span)) in other.symbols {
            let entry = self.symbols.entry(name).or_insert((Rational::ZERO, span));
            entry.0 = entry.0 + c * sign;
        }
        self.symbols.retain(|_, (c, _)| !c.is_zero());
        self
    }
}

pub fn evaluate(e: &Expr) -> syn::Result<Linear> {
    match e {
        Expr::Lit(lit) => literal(&lit.lit),
        Expr::Paren(p) => evaluate(&p.expr),
        Expr::Group(g) => evaluate(&g.expr),
        Expr::Unary(u) if matches!(u.op, UnOp::Neg(_)) => Ok(evaluate(&u.expr)?.scale(-Rational::ONE)),
        Expr::Path(p) if p.qself.is_none() && p.path.get_ident().is_some() => {
            let ident = p.path.get_ident().map(|i| i.to_string()).unwrap_or_default();
            if ident == symbol::PI {
                return Ok(Linear { pi: Rational::ONE, pi_span: Some(e.span()), ..Linear::default() });
            }
            let mut symbols = BTreeMap::new();
            symbols.insert(ident, (Rational::ONE, e.span()));
            Ok(Linear { symbols, ..Linear::default() })
        }
        Expr::Binary(b) => binary(b),
        _ => Err(syn::Error::new(
            e.span(),
            "unsupported cell: write a number (`0.4318`, `-90deg`, `pi/2`), a name (`l1`, `q2`) or a sum such as `q2 - 90deg`",
        )),
    }
}

fn binary(b: &syn::ExprBinary) -> syn::Result<Linear> {
    let left = evaluate(&b.left)?;
    let right = evaluate(&b.right)?;
    match b.op {
        BinOp::Add(_) => Ok(left.add(right, Rational::ONE)),
        BinOp::Sub(_) => Ok(left.add(right, -Rational::ONE)),
        BinOp::Mul(_) => match (left.is_constant(), right.is_constant()) {
            (_, true) => Ok(left.scale(right.constant)),
            (true, false) => Ok(right.scale(left.constant)),
            (false, false) => Err(syn::Error::new(
                b.span(),
                "a cell is linear: multiply a name or `pi` only by a number, e.g. `2*l1` or `pi/2`",
            )),
        },
        BinOp::Div(_) => {
            if !right.is_constant() {
                return Err(syn::Error::new(b.right.span(), "divide only by a number, e.g. `pi/2`"));
            }
            match right.constant.recip() {
                Some(r) => Ok(left.scale(r)),
                None => Err(syn::Error::new(b.right.span(), "division by zero in a cell")),
            }
        }
        _ => Err(syn::Error::new(b.op.span(), "unsupported operator: a cell may use `+`, `-`, `*` and `/`")),
    }
}

fn literal(lit: &Lit) -> syn::Result<Linear> {
    let (digits, suffix) = match lit {
        Lit::Int(i) => (i.base10_digits().to_string(), i.suffix().to_string()),
        Lit::Float(f) => (f.base10_digits().to_string(), f.suffix().to_string()),
        _ => return Err(syn::Error::new(lit.span(), "expected a number, e.g. `0.4318` or `-90deg`")),
    };
    let Some(value) = Rational::parse_decimal(&digits) else {
        return Err(syn::Error::new(lit.span(), "this number has too many digits to hold exactly; round it"));
    };
    match suffix.as_str() {
        "" | symbol::RAD | "f64" | "f32" => Ok(Linear::constant(value)),
        symbol::DEG => Ok(Linear { pi: value / Rational::int(180), ..Linear::default() }),
        other => Err(syn::Error::new(
            lit.span(),
            format!("unknown unit `{other}`: write `{digits}deg` for degrees, or a plain number (or `{digits}rad`) for radians and lengths"),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn eval(s: &str) -> syn::Result<Linear> {
        evaluate(&syn::parse_str::<Expr>(s).unwrap())
    }

    fn r(n: i128, d: i128) -> Rational {
        Rational::new(n, d).unwrap()
    }

    #[test]
    fn degrees_and_pi_are_exact_multiples_of_pi() {
        assert_eq!(eval("-90deg").unwrap().pi, r(-1, 2));
        assert_eq!(eval("pi/2").unwrap().pi, r(1, 2));
        assert_eq!(eval("2*pi").unwrap().pi, r(2, 1));
        assert_eq!(eval("12.5deg").unwrap().pi, r(5, 72));
    }

    #[test]
    fn offsets_keep_the_joint_variable() {
        let l = eval("q2 - 90deg").unwrap();
        assert_eq!(l.symbols["q2"].0, Rational::ONE);
        assert_eq!(l.pi, r(-1, 2));
        let l = eval("q3 + 0.1").unwrap();
        assert_eq!(l.constant, r(1, 10));
    }

    #[test]
    fn malformed_cells_are_errors() {
        assert!(eval("90dg").unwrap_err().to_string().contains("unknown unit `dg`"));
        assert!(eval("pi/0").unwrap_err().to_string().contains("division by zero"));
        assert!(eval("l1*l2").is_err());
        assert!(eval("f(x)").is_err());
    }
}
