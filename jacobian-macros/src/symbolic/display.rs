//! Printing polynomials the way the textbook writes them: `-l1*s1 - l2*s12`.

use super::poly::{Angle, Atom, Monomial, Poly, TrigFn};
use super::number::Number;

/// What the atoms are called.
#[derive(Clone, Debug, Default)]
pub struct Names {
    /// Symbolic parameters, by declaration index.
    pub params: Vec<String>,
    /// Each named angle's short label: "1".."9" for joint angles (so that theta1 + theta2
    /// prints as s12), a name for constant angles.
    pub angles: Vec<String>,
    /// Each base angle of the algebra as a sum of named angles (empty: base i is named
    /// angle i).
    pub bases: Vec<Vec<(usize, i8)>>,
    /// Each joint's variable as the user wrote it (prismatic joints print it).
    pub joints: Vec<String>,
}

impl Names {
    fn angle_label(&self, i: usize) -> &str {
        self.angles.get(i).map(String::as_str).unwrap_or("?")
    }

    /// An angle over the algebra's base angles as a sum of named angles: with theta_2 +
    /// theta_3 as base 2, base 2 minus base 1 is theta_3.
    pub fn named(&self, angle: &Angle) -> Angle {
        if self.bases.is_empty() {
            return *angle;
        }
        let mut coef = vec![0i32; self.angles.len()];
        for (b, k) in angle.terms() {
            for &(a, j) in self.bases.get(b).map(Vec::as_slice).unwrap_or(&[]) {
                if let Some(slot) = coef.get_mut(a) {
                    *slot += i32::from(k) * i32::from(j);
                }
            }
        }
        let terms: Vec<(usize, i8)> = coef.iter().enumerate().filter(|(_, &k)| k != 0).map(|(a, &k)| (a, k.clamp(-127, 127) as i8)).collect();
        Angle::from_terms(&terms)
    }

    /// `s12` when the angle is a plain sum of single-digit joint labels, else `sin(q1 - q2)`.
    #[cfg(test)]
    pub fn trig(&self, angle: &Angle, f: TrigFn) -> String {
        self.trig_named(&self.named(angle), f)
    }

    /// An atom over the named angles, with its first named angle positive (sin(-x) is
    /// -sin(x)), and whether that flipped the sign.
    fn named_atom(&self, a: Atom) -> (Atom, bool) {
        let Atom::Trig(angle, f) = a else { return (a, false) };
        let named = self.named(&angle);
        if named.terms().next().is_none_or(|(_, k)| k > 0) {
            return (Atom::Trig(named, f), false);
        }
        let flipped: Vec<(usize, i8)> = named.terms().map(|(i, k)| (i, -k)).collect();
        (Atom::Trig(Angle::from_terms(&flipped), f), f == TrigFn::Sin)
    }

    /// The terms of `p` over the named angles, in the order of the named atoms (the
    /// textbook's: s1 before s23), each with its sign.
    fn named_terms(&self, p: &Poly) -> Vec<(Monomial, Number)> {
        let mut terms: Vec<(Monomial, Number)> = p
            .terms()
            .map(|(m, c)| {
                let mut negate = false;
                let mut named: Monomial = m
                    .iter()
                    .map(|&(a, e)| {
                        let (n, flip) = self.named_atom(a);
                        negate ^= flip && e % 2 == 1;
                        (n, e)
                    })
                    .collect();
                named.sort();
                (named, if negate { -c } else { c })
            })
            .collect();
        terms.sort_by(|a, b| a.0.cmp(&b.0));
        terms
    }

    /// The order factors are printed in: single atoms first (l1, s2, s5), then longer
    /// factors, each by its terms over the named angles.
    pub fn factor_order(&self, p: &Poly) -> (usize, Vec<(Monomial, Number)>) {
        (p.len(), self.named_terms(p))
    }

    /// `trig` of an angle already over the named angles.
    fn trig_named(&self, angle: &Angle, f: TrigFn) -> String {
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

    /// An atom whose angle is already over the named angles.
    fn named_atom_text(&self, a: &Atom) -> String {
        match a {
            Atom::Param(i) => self.params.get(*i as usize).cloned().unwrap_or_default(),
            Atom::Slide(j) => self.joints.get(*j as usize).cloned().unwrap_or_default(),
            Atom::Trig(angle, f) => self.trig_named(angle, *f),
            Atom::Func(id) => super::func::text(*id, &|p| self.poly(&super::trig::recombine(p))),
        }
    }

    /// A monomial over the named angles.
    fn monomial(&self, m: &Monomial) -> String {
        let parts: Vec<String> = m
            .iter()
            .map(|(a, e)| match e {
                1 => self.named_atom_text(a),
                _ => format!("{}^{e}", self.named_atom_text(a)),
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
        for (n, (m, c)) in self.named_terms(p).into_iter().enumerate() {
            let body = self.term_magnitude(&m, c);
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
            bases: Vec::new(),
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
        assert_eq!(n.poly(&Poly::atom(Atom::sin(Angle::base(2)))), "sin(alpha0)");
        let half = Poly::constant(Number::new(1, 2).unwrap());
        assert_eq!(n.poly(&(&half + &Poly::atom(Atom::Slide(2)))), "0.5 + d3");
        assert_eq!(n.poly(&Poly::zero()), "0");
    }
}
