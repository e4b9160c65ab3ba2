//! Printing polynomials the way the textbook writes them: `-l1*s1 - l2*s12`.

use super::poly::{Angle, Atom, Monomial, Poly, TrigFn};
use super::number::Number;

/// What the atoms are called.
#[derive(Clone, Debug, Default)]
pub struct Names {
    /// Symbolic parameters, by declaration index.
    pub params: Vec<String>,
    /// Each base angle's short label: "1".."9" for joint angles (so that theta1 + theta2
    /// prints as s12), a name for constant angles.
    pub angles: Vec<String>,
    /// Each joint's variable as the user wrote it (prismatic joints print it).
    pub joints: Vec<String>,
}

impl Names {
    fn angle_label(&self, i: usize) -> &str {
        self.angles.get(i).map(String::as_str).unwrap_or("?")
    }

    /// `s12` when the angle is a plain sum of single-digit joint labels, else `sin(q1 - q2)`.
    pub fn trig(&self, angle: &Angle, f: TrigFn) -> String {
        let compact = angle.terms().all(|(i, k)| k == 1 && self.angle_label(i).len() == 1);
        let prefix = match f {
            TrigFn::Sin => "s",
            TrigFn::Cos => "c",
        };
        if compact {
            let labels: String = angle.terms().map(|(i, _)| self.angle_label(i)).collect();
            return format!("{prefix}{labels}");
        }
        let mut inner = String::new();
        for (n, (i, k)) in angle.terms().enumerate() {
            let name = self.angle_long(i);
            let sign = if k < 0 { "-" } else { "+" };
            let mag = if k.abs() == 1 { String::new() } else { format!("{}*", k.abs()) };
            match (n, k < 0) {
                (0, false) => inner.push_str(&format!("{mag}{name}")),
                (0, true) => inner.push_str(&format!("-{mag}{name}")),
                _ => inner.push_str(&format!(" {sign} {mag}{name}")),
            }
        }
        let func = match f {
            TrigFn::Sin => "sin",
            TrigFn::Cos => "cos",
        };
        format!("{func}({inner})")
    }

    fn angle_long(&self, i: usize) -> String {
        let label = self.angle_label(i);
        if label.chars().all(|c| c.is_ascii_digit()) {
            format!("th{label}")
        } else {
            label.to_string()
        }
    }

    pub fn atom(&self, a: &Atom) -> String {
        match a {
            Atom::Param(i) => self.params.get(*i as usize).cloned().unwrap_or_default(),
            Atom::Slide(j) => self.joints.get(*j as usize).cloned().unwrap_or_default(),
            Atom::Trig(angle, f) => self.trig(angle, *f),
        }
    }

    pub fn monomial(&self, m: &Monomial) -> String {
        let parts: Vec<String> = m
            .iter()
            .map(|(a, e)| match e {
                1 => self.atom(a),
                _ => format!("{}^{e}", self.atom(a)),
            })
            .collect();
        parts.join("*")
    }

    /// One term with its coefficient, without the sign: `2*l1*s1`, `l2`, `0.5`.
    fn term_magnitude(&self, m: &Monomial, c: Number) -> String {
        let mag = c.abs();
        match (m.is_empty(), mag.is_one()) {
            (true, _) => mag.to_string(),
            (false, true) => self.monomial(m),
            (false, false) => format!("{mag}*{}", self.monomial(m)),
        }
    }

    pub fn poly(&self, p: &Poly) -> String {
        if p.is_zero() {
            return "0".to_string();
        }
        let mut out = String::new();
        for (n, (m, c)) in p.terms().enumerate() {
            let body = self.term_magnitude(m, c);
            match (n, c.is_negative()) {
                (0, false) => out.push_str(&body),
                (0, true) => out.push_str(&format!("-{body}")),
                (_, false) => out.push_str(&format!(" + {body}")),
                (_, true) => out.push_str(&format!(" - {body}")),
            }
        }
        out
    }

    /// A polynomial as a factor of a product: parenthesised when it has several terms.
    pub fn factor(&self, p: &Poly) -> String {
        if p.len() > 1 {
            format!("({})", self.poly(p))
        } else {
            self.poly(p)
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names() -> Names {
        Names {
            params: vec!["l1".into(), "l2".into()],
            angles: vec!["1".into(), "2".into(), "alpha0".into()],
            joints: vec!["q1".into(), "q2".into(), "d3".into()],
        }
    }

    #[test]
    fn prints_textbook_forms() {
        let n = names();
        let a12 = Angle::base(0).combine_disjoint(&Angle::base(1), 1).unwrap();
        let e = &(-&(&Poly::atom(Atom::Param(0)) * &Poly::atom(Atom::sin(Angle::base(0)))))
            - &(&Poly::atom(Atom::Param(1)) * &Poly::atom(Atom::sin(a12)));
        assert_eq!(n.poly(&e), "-l1*s1 - l2*s12");
        let diff = Angle::base(0).combine_disjoint(&Angle::base(1), -1).unwrap();
        assert_eq!(n.trig(&diff, TrigFn::Cos), "cos(th1 - th2)");
        assert_eq!(n.atom(&Atom::sin(Angle::base(2))), "sin(alpha0)");
        let half = Poly::constant(Number::new(1, 2).unwrap());
        assert_eq!(n.poly(&(&half + &Poly::atom(Atom::Slide(2)))), "0.5 + d3");
        assert_eq!(n.poly(&Poly::zero()), "0");
    }
}
