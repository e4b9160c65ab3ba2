//! Polynomials with exact-or-f64 coefficients (`Number`) over the atoms of the kinematics:
//! parameters, variables, and sin/cos of integer combinations of base angles.
//!
//! The engine knows no robot: `Param(i)` and `Slide(j)` are the caller's i-th parameter and
//! j-th variable that enters polynomially (a prismatic joint's, in the kinematics), base
//! angle b is whatever the caller says it is (`lower.rs` makes it a running sum of joint
//! angles), and derivatives take the caller's rates of each base angle. The atoms keep the
//! kinematics' names because every caller is the kinematics and the display prints them.
//!
//! **Normal form.** Every angle is a single base angle (one joint, or one constant angle), and
//! no `sin` appears squared: `s^2` is always rewritten to `1 - c^2`. The quotient ring
//! Q[params, d, s_i, c_i] / (s_i^2 + c_i^2 - 1) has exactly these monomials as a basis, so two
//! expressions are equal iff their normal forms are identical, and "cancels to zero" is
//! decidable. Multiplication keeps products in normal form; [`Poly::to_normal`] expands angle
//! sums (c12) back into single-joint products. Presentation (recombining into c12, factoring)
//! is a separate pass in `trig.rs`.

use super::number::Number;
use std::cmp::Ordering;
use std::collections::BTreeMap;
use std::ops::{Add, Mul, Neg, Sub};

/// How many base angles (joint angles plus constant non-quarter-turn angles) one robot may use.
pub const MAX_ANGLES: usize = 24;

/// An integer combination of base angles, e.g. theta2 + theta3.
#[derive(Clone, Copy, PartialEq, Eq, Hash, Debug)]
pub struct Angle {
    coef: [i8; MAX_ANGLES],
}

impl Angle {
    pub fn zero() -> Angle {
        Angle { coef: [0; MAX_ANGLES] }
    }

    pub fn base(index: usize) -> Angle {
        let mut coef = [0; MAX_ANGLES];
        coef[index] = 1;
        Angle { coef }
    }

    /// The angle with the given (base, coefficient) pairs; zero coefficients are dropped.
    pub fn from_terms(terms: &[(usize, i8)]) -> Angle {
        let mut coef = [0; MAX_ANGLES];
        for &(i, k) in terms {
            if let Some(slot) = coef.get_mut(i) {
                *slot = k;
            }
        }
        Angle { coef }
    }

    /// The base angle's index, when this angle is a single base angle with coefficient 1.
    pub fn as_base(&self) -> Option<usize> {
        let mut found = None;
        for (i, &k) in self.coef.iter().enumerate() {
            match (k, found) {
                (0, _) => {}
                (1, None) => found = Some(i),
                _ => return None,
            }
        }
        found
    }

    /// The (base index, coefficient) pairs with non-zero coefficient, in index order.
    pub fn terms(&self) -> impl Iterator<Item = (usize, i8)> + '_ {
        self.coef.iter().enumerate().filter(|(_, &k)| k != 0).map(|(i, &k)| (i, k))
    }

    pub fn coefficient(&self, base: usize) -> i8 {
        self.coef[base]
    }

    pub fn is_zero(&self) -> bool {
        self.coef.iter().all(|&k| k == 0)
    }

    /// `self + sign * other`, or `None` if a coefficient leaves the i8 range or bases overlap
    /// (recombination only joins angles over disjoint joints).
    pub fn combine_disjoint(&self, other: &Angle, sign: i8) -> Option<Angle> {
        let mut coef = self.coef;
        for (i, k) in other.terms() {
            if coef[i] != 0 {
                return None;
            }
            coef[i] = k.checked_mul(sign)?;
        }
        Some(Angle { coef })
    }
}

impl Ord for Angle {
    fn cmp(&self, other: &Self) -> Ordering {
        // Fewer joints first (s1 before s12), then by joint index: the textbook's order. This
        // is the order of the (index, coefficient) sequences, found in one scan: at the first
        // index where the angles differ, the one with a term there comes first, or the smaller
        // coefficient when both have one. (Hot: every monomial comparison goes through here.)
        let count = |a: &Angle| a.coef.iter().filter(|&&k| k != 0).count();
        count(self).cmp(&count(other)).then_with(|| {
            for (&a, &b) in self.coef.iter().zip(&other.coef) {
                if a != b {
                    return match (a, b) {
                        (0, _) => Ordering::Greater,
                        (_, 0) => Ordering::Less,
                        _ => a.cmp(&b),
                    };
                }
            }
            Ordering::Equal
        })
    }
}

impl PartialOrd for Angle {
    fn partial_cmp(&self, other: &Self) -> Option<Ordering> {
        Some(self.cmp(other))
    }
}

#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum TrigFn {
    Sin,
    Cos,
}

/// A variable of the polynomial ring.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub enum Atom {
    /// A symbolic link parameter, by declaration index.
    Param(u16),
    /// A prismatic joint's variable, by joint index.
    Slide(u16),
    /// sin or cos of an angle.
    Trig(Angle, TrigFn),
    /// A function of polynomials (`sqrt(u)`, `1/u`, ..), by its index in `func`'s table.
    Func(u16),
}

impl Atom {
    pub fn sin(angle: Angle) -> Atom {
        Atom::Trig(angle, TrigFn::Sin)
    }
    pub fn cos(angle: Angle) -> Atom {
        Atom::Trig(angle, TrigFn::Cos)
    }
}

/// A product of atoms with positive exponents, sorted by atom.
pub type Monomial = Vec<(Atom, u32)>;

/// A polynomial: monomial -> non-zero coefficient.
#[derive(Clone, PartialEq, Eq, Hash, Debug, Default, PartialOrd, Ord)]
pub struct Poly {
    terms: BTreeMap<Monomial, Number>,
}

fn mul_monomials(a: &Monomial, b: &Monomial) -> Monomial {
    let mut out = Vec::with_capacity(a.len() + b.len());
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        match a[i].0.cmp(&b[j].0) {
            Ordering::Less => {
                out.push(a[i]);
                i += 1;
            }
            Ordering::Greater => {
                out.push(b[j]);
                j += 1;
            }
            Ordering::Equal => {
                out.push((a[i].0, a[i].1 + b[j].1));
                i += 1;
                j += 1;
            }
        }
    }
    out.extend_from_slice(&a[i..]);
    out.extend_from_slice(&b[j..]);
    out
}

impl Poly {
    pub fn zero() -> Poly {
        Poly::default()
    }

    pub fn constant(c: Number) -> Poly {
        let mut p = Poly::zero();
        p.add_term(Vec::new(), c);
        p
    }

    pub fn int(n: i128) -> Poly {
        Poly::constant(Number::int(n))
    }

    pub fn atom(a: Atom) -> Poly {
        Poly::monomial(vec![(a, 1)], Number::ONE)
    }

    pub fn monomial(m: Monomial, c: Number) -> Poly {
        let mut p = Poly::zero();
        p.add_term(m, c);
        p
    }

    pub fn is_zero(&self) -> bool {
        self.terms.is_empty()
    }

    /// The value when the polynomial is a constant.
    pub fn as_constant(&self) -> Option<Number> {
        match self.terms.len() {
            0 => Some(Number::ZERO),
            1 => self.terms.get(&Vec::new()).copied(),
            _ => None,
        }
    }

    pub fn len(&self) -> usize {
        self.terms.len()
    }

    pub fn terms(&self) -> impl Iterator<Item = (&Monomial, Number)> + '_ {
        self.terms.iter().map(|(m, &c)| (m, c))
    }

    pub fn coefficient(&self, m: &Monomial) -> Number {
        self.terms.get(m).copied().unwrap_or(Number::ZERO)
    }

    /// Adds `c * m`, keeping the map free of zero coefficients. Does not reduce `m`.
    pub fn add_term(&mut self, m: Monomial, c: Number) {
        if c.is_zero() {
            return;
        }
        let entry = self.terms.entry(m);
        match entry {
            std::collections::btree_map::Entry::Vacant(v) => {
                v.insert(c);
            }
            std::collections::btree_map::Entry::Occupied(mut o) => {
                let sum = *o.get() + c;
                if sum.is_zero() {
                    o.remove();
                } else {
                    *o.get_mut() = sum;
                }
            }
        }
    }

    /// Adds `c * m` after rewriting every `sin(A)^2` in `m` as `1 - cos(A)^2`.
    fn add_reduced(&mut self, m: Monomial, c: Number) {
        let squared = m.iter().enumerate().find_map(|(i, &(a, e))| match a {
            Atom::Trig(angle, TrigFn::Sin) if e >= 2 => Some((i, angle)),
            _ => None,
        });
        let Some((at, angle)) = squared else {
            // sqrt(u)^2 = u and the like (`func::reduce`); the replacement is a product,
            // already reduced.
            if m.iter().any(|(a, _)| matches!(a, Atom::Func(_))) {
                if let Some(p) = super::func::reduce(&m, c) {
                    for (tm, tc) in p.terms() {
                        self.add_term(tm.clone(), tc);
                    }
                    return;
                }
            }
            self.add_term(m, c);
            return;
        };
        let mut rest = m;
        rest[at].1 -= 2;
        if rest[at].1 == 0 {
            rest.remove(at);
        }
        let cos2 = vec![(Atom::cos(angle), 2)];
        self.add_reduced(rest.clone(), c);
        self.add_reduced(mul_monomials(&rest, &cos2), -c);
    }

    pub fn scale(&self, c: Number) -> Poly {
        let mut out = Poly::zero();
        for (m, k) in self.terms() {
            out.add_term(m.clone(), k * c);
        }
        out
    }

    pub fn pow(&self, n: u32) -> Poly {
        (0..n).fold(Poly::int(1), |acc, _| &acc * self)
    }

    /// The atoms that occur anywhere in the polynomial.
    pub fn atoms(&self) -> std::collections::BTreeSet<Atom> {
        self.terms.keys().flat_map(|m| m.iter().map(|&(a, _)| a)).collect()
    }

    /// Whether any atom depends on the given base angle or prismatic joint.
    pub fn depends_on_joint(&self, joint: usize) -> bool {
        self.atoms().iter().any(|a| match a {
            Atom::Slide(j) => *j as usize == joint,
            Atom::Trig(angle, _) => angle.coefficient(joint) != 0,
            Atom::Param(_) => false,
            Atom::Func(id) => super::func::depends_on_joint(*id, joint),
        })
    }

    /// Expands every sin/cos of an angle sum into products of single-angle sin/cos and
    /// reduces, giving the normal form that decides equality.
    pub fn to_normal(&self) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in self.terms() {
            let mut term = Poly::constant(c);
            for &(a, e) in m {
                let factor = match a {
                    Atom::Trig(angle, f) if angle.as_base().is_none() => trig_of_sum(&angle, f),
                    _ => Poly::atom(a),
                };
                term = &term * &factor.pow(e);
            }
            out = &out + &term;
        }
        out
    }

    /// Substitutes polynomials for atoms (atoms not in the map stay).
    pub fn substitute(&self, map: &BTreeMap<Atom, Poly>) -> Poly {
        let mut out = Poly::zero();
        for (m, c) in self.terms() {
            let mut term = Poly::constant(c);
            for &(a, e) in m {
                let factor = map.get(&a).cloned().unwrap_or_else(|| Poly::atom(a));
                term = &term * &factor.pow(e);
            }
            out = &out + &term;
        }
        out
    }

    /// The partial derivative with respect to a variable `x`: `atom` is the atom that is `x`
    /// itself, if any (a prismatic joint's variable), and `angle_rates[b]` is d(base angle
    /// b)/dx (a revolute joint moves every base angle whose sum holds its angle).
    pub fn derivative(&self, atom: Option<Atom>, angle_rates: &[i8]) -> Poly {
        let rate = |angle: &Angle| -> i32 { angle.terms().map(|(b, k)| i32::from(k) * i32::from(angle_rates.get(b).copied().unwrap_or(0))).sum() };
        let mut out = Poly::zero();
        for (m, c) in self.terms() {
            for (at, &(a, e)) in m.iter().enumerate() {
                if let Atom::Func(id) = a {
                    // The chain rule through the function's arguments.
                    let inner = super::func::derivative(id, atom, angle_rates);
                    if inner.is_zero() {
                        continue;
                    }
                    let mut rest = m.clone();
                    rest[at].1 -= 1;
                    rest.retain(|&(_, e)| e > 0);
                    out = &out + &(&Poly::monomial(rest, c * Number::int(i128::from(e))) * &inner);
                    continue;
                }
                let (factor, replacement) = match a {
                    _ if Some(a) == atom => (Number::ONE, None),
                    Atom::Trig(angle, f) if rate(&angle) != 0 => {
                        let k = Number::int(i128::from(rate(&angle)));
                        match f {
                            TrigFn::Sin => (k, Some(Atom::cos(angle))),
                            TrigFn::Cos => (-k, Some(Atom::sin(angle))),
                        }
                    }
                    _ => continue,
                };
                let mut rest = m.clone();
                rest[at].1 -= 1;
                if rest[at].1 == 0 {
                    rest.remove(at);
                }
                let mut rest = Poly::monomial(rest, c * factor * Number::int(i128::from(e)));
                if let Some(r) = replacement {
                    rest = &rest * &Poly::atom(r);
                }
                out = &out + &rest;
            }
        }
        out
    }

    /// Evaluates with the given atom values (the fast zero test and the property tests).
    pub fn eval(&self, value: &dyn Fn(Atom) -> f64) -> f64 {
        self.terms()
            .map(|(m, c)| {
                m.iter().fold(c.to_f64(), |acc, &(a, e)| {
                    let v = match a {
                        Atom::Func(id) => super::func::eval(id, value),
                        _ => value(a),
                    };
                    acc * v.powi(e as i32)
                })
            })
            .sum()
    }

    /// The monomial that divides every term (lowest exponent of each atom) and the rational
    /// gcd of the coefficients, with the sign of the first term: `P = content * rest`.
    pub fn content(&self) -> (Number, Monomial) {
        let mut iter = self.terms();
        let Some((first_m, first_c)) = iter.next() else {
            return (Number::ONE, Vec::new());
        };
        let mut common: Monomial = first_m.clone();
        let mut g = first_c.abs();
        for (m, c) in iter {
            g = g.gcd(c);
            common.retain_mut(|(a, e)| match m.iter().find(|(b, _)| b == a) {
                Some(&(_, f)) => {
                    *e = (*e).min(f);
                    true
                }
                None => false,
            });
        }
        let sign = if self.leading_is_negative() { -Number::ONE } else { Number::ONE };
        (g * sign, common)
    }

    /// Divides every term by `c * m`; `m` must divide every term (see [`Poly::content`]).
    /// `None` when `c` is (or may be) zero.
    pub fn divide_monomial(&self, c: Number, m: &Monomial) -> Option<Poly> {
        let inverse = c.recip()?;
        let mut out = Poly::zero();
        for (tm, tc) in self.terms() {
            let mut rest = tm.clone();
            for &(a, e) in m {
                if let Some(slot) = rest.iter_mut().find(|(b, _)| *b == a) {
                    slot.1 -= e.min(slot.1);
                }
            }
            rest.retain(|&(_, e)| e > 0);
            out.add_term(rest, tc * inverse);
        }
        Some(out)
    }

    /// Whether the term printed first is negative (its sign is pulled out of factors).
    pub fn leading_is_negative(&self) -> bool {
        self.terms().next().map(|(_, c)| c.is_negative()).unwrap_or(false)
    }
}

/// sin or cos of a sum of base angles (integer coefficients), in normal form.
pub fn trig_of_sum(angle: &Angle, f: TrigFn) -> Poly {
    let (mut s, mut c) = (Poly::zero(), Poly::int(1));
    for (base, k) in angle.terms() {
        let (sb, cb) = (Poly::atom(Atom::sin(Angle::base(base))), Poly::atom(Atom::cos(Angle::base(base))));
        let sb = if k < 0 { -&sb } else { sb };
        for _ in 0..k.unsigned_abs() {
            // sin(x + y) = sx cy + cx sy, cos(x + y) = cx cy - sx sy
            let ns = &(&s * &cb) + &(&c * &sb);
            let nc = &(&c * &cb) - &(&s * &sb);
            s = ns;
            c = nc;
        }
    }
    match f {
        TrigFn::Sin => s,
        TrigFn::Cos => c,
    }
}

impl Add for &Poly {
    type Output = Poly;
    fn add(self, o: &Poly) -> Poly {
        let mut out = self.clone();
        for (m, c) in o.terms() {
            out.add_term(m.clone(), c);
        }
        out
    }
}

impl Sub for &Poly {
    type Output = Poly;
    fn sub(self, o: &Poly) -> Poly {
        let mut out = self.clone();
        for (m, c) in o.terms() {
            out.add_term(m.clone(), -c);
        }
        out
    }
}

impl Neg for &Poly {
    type Output = Poly;
    fn neg(self) -> Poly {
        self.scale(-Number::ONE)
    }
}

impl Mul for &Poly {
    type Output = Poly;
    fn mul(self, o: &Poly) -> Poly {
        let mut out = Poly::zero();
        for (a, ca) in self.terms() {
            for (b, cb) in o.terms() {
                out.add_reduced(mul_monomials(a, b), ca * cb);
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn s(i: usize) -> Poly {
        Poly::atom(Atom::sin(Angle::base(i)))
    }
    fn c(i: usize) -> Poly {
        Poly::atom(Atom::cos(Angle::base(i)))
    }
    fn p(i: u16) -> Poly {
        Poly::atom(Atom::Param(i))
    }

    #[test]
    fn sin_squared_plus_cos_squared_is_one() {
        let one = &(&s(0) * &s(0)) + &(&c(0) * &c(0));
        assert_eq!(one, Poly::int(1));
    }

    #[test]
    fn det_of_2r_reduces_to_l1_l2_s2() {
        // (-l1 s1 - l2 s12) l2 c12 - (-l2 s12)(l1 c1 + l2 c12), with s12, c12 expanded.
        let a12 = Angle::base(0).combine_disjoint(&Angle::base(1), 1).unwrap();
        let s12 = trig_of_sum(&a12, TrigFn::Sin);
        let c12 = trig_of_sum(&a12, TrigFn::Cos);
        let (l1, l2) = (p(0), p(1));
        let j11 = &(-&(&l1 * &s(0))) - &(&l2 * &s12);
        let j12 = -&(&l2 * &s12);
        let j21 = &(&l1 * &c(0)) + &(&l2 * &c12);
        let j22 = &l2 * &c12;
        let det = &(&j11 * &j22) - &(&j12 * &j21);
        assert_eq!(det, &(&l1 * &l2) * &s(1));
    }

    #[test]
    fn angle_sum_expands_by_the_addition_formulas() {
        let a12 = Angle::base(0).combine_disjoint(&Angle::base(1), 1).unwrap();
        let expected = &(&c(0) * &c(1)) - &(&s(0) * &s(1));
        assert_eq!(trig_of_sum(&a12, TrigFn::Cos), expected);
        let diff = Angle::base(0).combine_disjoint(&Angle::base(1), -1).unwrap();
        let expected = &(&s(0) * &c(1)) - &(&c(0) * &s(1));
        assert_eq!(trig_of_sum(&diff, TrigFn::Sin), expected);
    }

    #[test]
    fn derivative_of_sin_is_cos_and_of_a_slide_is_one() {
        let e = &(&p(0) * &s(0)) + &Poly::atom(Atom::Slide(1));
        assert_eq!(e.derivative(None, &[1]), &p(0) * &c(0));
        assert_eq!(e.derivative(Some(Atom::Slide(1)), &[]), Poly::int(1));
        assert_eq!(c(0).derivative(None, &[-1]), s(0));
        // A base angle that is a sum of joints moves with each of them: d s(th1 + th2)/dq2.
        assert_eq!(s(1).derivative(None, &[0, 1]), c(1));
    }

    #[test]
    fn content_pulls_out_common_factors_with_the_sign() {
        // -2 l1 s2 - 4 l1 l2 s2 c3 = -2 l1 s2 (1 + 2 l2 c3)
        let e = &(&p(0) * &s(1)).scale(Number::int(-2))
            - &(&(&p(0) * &p(1)) * &(&s(1) * &c(2))).scale(Number::int(4));
        let (k, m) = e.content();
        assert_eq!(k, Number::int(-2));
        assert_eq!(m, vec![(Atom::Param(0), 1), (Atom::sin(Angle::base(1)), 1)]);
        let rest = e.divide_monomial(k, &m).unwrap();
        assert_eq!(rest, &Poly::int(1) + &(&p(1) * &c(2)).scale(Number::int(2)));
    }
}
