//! Expressions as a textbook writes them, for `forward:` and `transform:`:
//! `l1*cos(th1) + l2*cos(th1 + th2)`, `(d2 + l3)*sin(th1)`, `x^2`, `atan2(y, x)`, `30deg`.
//!
//! Parsed here by precedence climbing over the tokens rather than as Rust expressions: Rust
//! gives `^` a lower precedence than `+` (`x^2 + 1` would be `x^(2 + 1)`), and the textbook's
//! `^` binds tighter than `*`. Every node keeps the span of its first and last token, so
//! that `check` can point at exactly the sub-expression a rule is about.

use proc_macro2::{Delimiter, Span, TokenStream, TokenTree};
use quote::quote_spanned;
use syn::Ident;

/// Deeper expressions are refused rather than risking the macro's stack.
const MAX_DEPTH: usize = 64;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum BinOp {
    Add,
    Sub,
    Mul,
    Div,
}

/// One parsed expression; `first` and `last` are the spans of its outermost tokens.
#[derive(Clone, Debug)]
pub enum Expr {
    /// A number as written (`0.4318`, `1e-3`) with its unit suffix (``, `deg`, `rad`).
    Number { digits: String, suffix: String, span: Span },
    /// A parameter, a joint or `pi`.
    Name(Ident),
    Neg(Box<Expr>, Span),
    Binary { op: BinOp, left: Box<Expr>, right: Box<Expr> },
    /// `base^k` (or `base**k`) with an integer exponent.
    Pow { base: Box<Expr>, exponent: i32, last: Span },
    /// `f(args)`.
    Call { func: Ident, args: Vec<Expr>, last: Span },
}

impl Expr {
    pub fn first(&self) -> Span {
        match self {
            Expr::Number { span, .. } | Expr::Neg(_, span) => *span,
            Expr::Name(i) => i.span(),
            Expr::Binary { left, .. } => left.first(),
            Expr::Pow { base, .. } => base.first(),
            Expr::Call { func, .. } => func.span(),
        }
    }

    pub fn last(&self) -> Span {
        match self {
            Expr::Number { span, .. } => *span,
            Expr::Name(i) => i.span(),
            Expr::Neg(e, _) => e.last(),
            Expr::Binary { right, .. } => right.last(),
            Expr::Pow { last, .. } | Expr::Call { last, .. } => *last,
        }
    }

    /// An error covering the whole expression.
    pub fn error(&self, message: impl std::fmt::Display) -> syn::Error {
        spanning(self.first(), self.last(), message)
    }
}

/// An error from the token at `first` to the one at `last` (`syn` takes a spanned value's
/// first and last token; two placeholder tokens carry the spans).
pub fn spanning(first: Span, last: Span, message: impl std::fmt::Display) -> syn::Error {
    let a = quote_spanned!(first=> _);
    let b = quote_spanned!(last=> _);
    syn::Error::new_spanned(quote::quote!(#a #b), message)
}

/// Parses one expression from all of `tokens`; `after` is where an empty one is reported.
pub fn parse(tokens: TokenStream, after: Span) -> syn::Result<Expr> {
    let tokens: Vec<TokenTree> = tokens.into_iter().collect();
    if tokens.is_empty() {
        return Err(syn::Error::new(after, "empty expression: write `0` for a zero entry"));
    }
    let mut p = Parser { tokens: &tokens, at: 0, depth: 0 };
    let e = p.sum()?;
    match p.peek() {
        None => Ok(e),
        Some(t) => Err(syn::Error::new(t.span(), "expected an operator (`+ - * / ^`) or the end of the expression here")),
    }
}

/// Splits `tokens` at its top-level commas (a trailing comma is allowed), each piece with the
/// span of the comma (or `close`) after it.
pub fn split_commas(tokens: TokenStream, close: Span) -> Vec<(TokenStream, Span)> {
    let mut out = Vec::new();
    let mut current = TokenStream::new();
    for tt in tokens {
        match tt {
            TokenTree::Punct(p) if p.as_char() == ',' => out.push((std::mem::take(&mut current), p.span())),
            other => current.extend([other]),
        }
    }
    if !current.is_empty() {
        out.push((current, close));
    }
    out
}

struct Parser<'a> {
    tokens: &'a [TokenTree],
    at: usize,
    depth: usize,
}

impl Parser<'_> {
    fn peek(&self) -> Option<&TokenTree> {
        self.tokens.get(self.at)
    }

    fn punct(&self, c: char) -> bool {
        matches!(self.peek(), Some(TokenTree::Punct(p)) if p.as_char() == c)
    }

    /// `**`: two joint `*` tokens.
    fn double_star(&self) -> bool {
        let star = |t: Option<&TokenTree>| matches!(t, Some(TokenTree::Punct(p)) if p.as_char() == '*');
        star(self.peek()) && star(self.tokens.get(self.at + 1)) && matches!(self.peek(), Some(TokenTree::Punct(p)) if p.spacing() == proc_macro2::Spacing::Joint)
    }

    fn deeper(&mut self) -> syn::Result<()> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            let span = self.peek().map(TokenTree::span).unwrap_or_else(Span::call_site);
            return Err(syn::Error::new(span, "this expression is nested too deeply"));
        }
        Ok(())
    }

    /// sum := product (('+' | '-') product)*
    fn sum(&mut self) -> syn::Result<Expr> {
        let mut left = self.product()?;
        loop {
            let op = match () {
                _ if self.punct('+') => BinOp::Add,
                _ if self.punct('-') => BinOp::Sub,
                _ => return Ok(left),
            };
            self.at += 1;
            let right = self.product()?;
            left = Expr::Binary { op, left: Box::new(left), right: Box::new(right) };
        }
    }

    /// product := unary (('*' | '/') unary)*
    fn product(&mut self) -> syn::Result<Expr> {
        let mut left = self.unary()?;
        loop {
            let op = match () {
                _ if self.double_star() => return Ok(left),
                _ if self.punct('*') => BinOp::Mul,
                _ if self.punct('/') => BinOp::Div,
                _ => return Ok(left),
            };
            self.at += 1;
            let right = self.unary()?;
            left = Expr::Binary { op, left: Box::new(left), right: Box::new(right) };
        }
    }

    /// unary := ('-' | '+') unary | power. As in the textbook, `-x^2` is `-(x^2)`.
    fn unary(&mut self) -> syn::Result<Expr> {
        self.deeper()?;
        let out = if self.punct('-') {
            let span = self.tokens[self.at].span();
            self.at += 1;
            Expr::Neg(Box::new(self.unary()?), span)
        } else if self.punct('+') {
            self.at += 1;
            self.unary()?
        } else {
            self.power()?
        };
        self.depth -= 1;
        Ok(out)
    }

    /// power := atom (('^' | '**') ['-'] integer)?
    fn power(&mut self) -> syn::Result<Expr> {
        let base = self.atom()?;
        let star = self.double_star();
        if !self.punct('^') && !star {
            return Ok(base);
        }
        let op_span = self.tokens[self.at].span();
        self.at += if star { 2 } else { 1 };
        let negative = self.punct('-');
        if negative {
            self.at += 1;
        }
        let exponent = match self.peek() {
            Some(TokenTree::Literal(l)) => {
                let lit = syn::Lit::new(l.clone());
                let span = l.span();
                self.at += 1;
                match lit {
                    syn::Lit::Int(i) if i.suffix().is_empty() => match i.base10_parse::<i32>() {
                        Ok(k) if k <= 64 => (if negative { -k } else { k }, span),
                        _ => return Err(syn::Error::new(span, "an exponent is an integer of at most 64")),
                    },
                    _ => return Err(syn::Error::new(span, "an exponent is an integer, e.g. `x^2` (write `sqrt(x)` for x^0.5)")),
                }
            }
            _ => return Err(syn::Error::new(op_span, "expected an integer exponent after the power, e.g. `x^2`")),
        };
        Ok(Expr::Pow { base: Box::new(base), exponent: exponent.0, last: exponent.1 })
    }

    /// atom := number | name | name '(' args ')' | '(' sum ')'
    fn atom(&mut self) -> syn::Result<Expr> {
        let Some(token) = self.peek().cloned() else {
            let span = self.tokens.last().map(TokenTree::span).unwrap_or_else(Span::call_site);
            return Err(syn::Error::new(span, "expected a number, a name or `(` after this"));
        };
        self.at += 1;
        match token {
            TokenTree::Literal(l) => number(l),
            TokenTree::Ident(func) if matches!(self.peek(), Some(TokenTree::Group(g)) if g.delimiter() == Delimiter::Parenthesis) => {
                let Some(TokenTree::Group(g)) = self.peek().cloned() else { return unreachable_call(&func) };
                self.at += 1;
                let mut args = Vec::new();
                for (tokens, after) in split_commas(g.stream(), g.span_close()) {
                    self.deeper()?;
                    let mut inner = Parser { tokens: &tokens.into_iter().collect::<Vec<_>>(), at: 0, depth: self.depth };
                    if inner.tokens.is_empty() {
                        return Err(syn::Error::new(after, "empty argument"));
                    }
                    let e = inner.sum()?;
                    if let Some(t) = inner.peek() {
                        return Err(syn::Error::new(t.span(), "expected an operator or `,` here"));
                    }
                    self.depth -= 1;
                    args.push(e);
                }
                Ok(Expr::Call { func, args, last: g.span_close() })
            }
            TokenTree::Ident(name) => Ok(Expr::Name(name)),
            TokenTree::Group(g) if g.delimiter() == Delimiter::Parenthesis => {
                self.deeper()?;
                let tokens: Vec<TokenTree> = g.stream().into_iter().collect();
                if tokens.is_empty() {
                    return Err(syn::Error::new(g.span(), "empty parentheses"));
                }
                let mut inner = Parser { tokens: &tokens, at: 0, depth: self.depth };
                let e = inner.sum()?;
                if let Some(t) = inner.peek() {
                    return Err(syn::Error::new(t.span(), "expected an operator or `)` here"));
                }
                self.depth -= 1;
                Ok(e)
            }
            other => Err(syn::Error::new(other.span(), "expected a number, a name, a function call such as `cos(th1)` or `(`")),
        }
    }
}

/// A function name followed by its parentheses was peeked and is always there; never reached.
fn unreachable_call(func: &Ident) -> syn::Result<Expr> {
    Err(syn::Error::new(func.span(), "expected the function's arguments in parentheses"))
}

fn number(l: proc_macro2::Literal) -> syn::Result<Expr> {
    let span = l.span();
    match syn::Lit::new(l) {
        syn::Lit::Int(i) => Ok(Expr::Number { digits: i.base10_digits().to_string(), suffix: i.suffix().to_string(), span }),
        syn::Lit::Float(f) => Ok(Expr::Number { digits: f.base10_digits().to_string(), suffix: f.suffix().to_string(), span }),
        _ => Err(syn::Error::new(span, "expected a number, not this literal")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn show(e: &Expr) -> String {
        match e {
            Expr::Number { digits, suffix, .. } => format!("{digits}{suffix}"),
            Expr::Name(i) => i.to_string(),
            Expr::Neg(e, _) => format!("(-{})", show(e)),
            Expr::Binary { op, left, right } => {
                let o = match op {
                    BinOp::Add => "+",
                    BinOp::Sub => "-",
                    BinOp::Mul => "*",
                    BinOp::Div => "/",
                };
                format!("({} {o} {})", show(left), show(right))
            }
            Expr::Pow { base, exponent, .. } => format!("({})^{exponent}", show(base)),
            Expr::Call { func, args, .. } => format!("{func}({})", args.iter().map(show).collect::<Vec<_>>().join(", ")),
        }
    }

    fn parsed(s: &str) -> String {
        show(&parse(s.parse().unwrap(), Span::call_site()).unwrap())
    }

    #[test]
    fn powers_bind_tighter_than_products_and_sums() {
        assert_eq!(parsed("x^2 + 1"), "((x)^2 + 1)");
        assert_eq!(parsed("2*x**3"), "(2 * (x)^3)");
        assert_eq!(parsed("-x^2"), "(-(x)^2)");
        assert_eq!(parsed("a - b - c"), "((a - b) - c)");
        assert_eq!(parsed("a / b * c"), "((a / b) * c)");
        assert_eq!(parsed("x^-1"), "(x)^-1");
    }

    #[test]
    fn calls_units_and_parentheses() {
        assert_eq!(parsed("l1*cos(th1 + th2)"), "(l1 * cos((th1 + th2)))");
        assert_eq!(parsed("atan2(y, x - 1)"), "atan2(y, (x - 1))");
        assert_eq!(parsed("(d2 + l3)*sin(th1 - 30deg)"), "((d2 + l3) * sin((th1 - 30deg)))");
    }

    #[test]
    fn malformed_expressions_are_errors() {
        for bad in ["x +", "x y", "x^y", "x^2.5", "f(,)", "()", "[x]", "x^100"] {
            assert!(parse(bad.parse().unwrap(), Span::call_site()).is_err(), "{bad}");
        }
    }
}
