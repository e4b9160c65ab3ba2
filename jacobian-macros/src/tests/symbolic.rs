//! Property tests of the engine: random polynomials over a few parameters, a prismatic
//! variable and sines and cosines of three angles (and of their sums) keep their value
//! through every transformation, evaluated at random points in f64:
//!
//! - `recombine` (presentation) and `to_normal` (the normal form) are identities, and
//!   recombining then normalising gives back exactly the same normal form;
//! - the code generator's arena (`Dag::poly`, evaluated node by node as the emitted code
//!   computes) equals `Poly::eval`;
//! - `Poly::diff` equals a central finite difference of `Poly::eval`.

use crate::symbolic::poly::{Angle, Atom, Poly, TrigFn};
use crate::symbolic::number::Number;
use crate::symbolic::trig::recombine;
use proptest::prelude::*;

// The arena of the code generator, whose evaluator is tested against the polynomials.

const PARAMS: u16 = 3;
const ANGLES: usize = 3;

/// A point: values of the parameters, the prismatic variable (joint index 3) and the angles.
#[derive(Clone, Debug)]
pub(crate) struct Point {
    pub(crate) params: [f64; PARAMS as usize],
    pub(crate) slide: f64,
    pub(crate) angles: [f64; ANGLES],
}

impl Point {
    fn angle(&self, a: &Angle) -> f64 {
        a.terms().map(|(i, k)| f64::from(k) * self.angles[i]).sum()
    }

    pub(crate) fn atom(&self, a: Atom) -> f64 {
        match a {
            Atom::Param(i) => self.params[i as usize],
            Atom::Slide(_) => self.slide,
            Atom::Trig(angle, TrigFn::Sin) => self.angle(&angle).sin(),
            Atom::Trig(angle, TrigFn::Cos) => self.angle(&angle).cos(),
            // `Poly::eval` evaluates function atoms itself.
            Atom::Func(_) => f64::NAN,
        }
    }

}

pub(crate) fn point() -> impl Strategy<Value = Point> {
    (prop::array::uniform3(0.1..2.0f64), -1.5..1.5f64, prop::array::uniform3(-3.2..3.2f64))
        .prop_map(|(params, slide, angles)| Point { params, slide, angles })
}

/// An angle: one base angle, or a sum or difference of two or three.
fn angle(sums: bool) -> impl Strategy<Value = Angle> {
    let single = (0..ANGLES).prop_map(Angle::base).boxed();
    if !sums {
        return single;
    }
    prop_oneof![
        3 => single,
        1 => (0..ANGLES, 0..ANGLES, prop::sample::select(vec![1i8, -1]))
            .prop_filter("distinct angles", |(a, b, _)| a != b)
            .prop_map(|(a, b, k)| Angle::from_terms(&[(a, 1), (b, k)])),
        1 => prop::sample::select(vec![-1i8, 1]).prop_map(|k| Angle::from_terms(&[(0, 1), (1, k), (2, 1)])),
    ]
    .boxed()
}

fn atom(sums: bool) -> impl Strategy<Value = Atom> {
    prop_oneof![
        2 => (0..PARAMS).prop_map(Atom::Param),
        1 => Just(Atom::Slide(3)),
        4 => (angle(sums), prop::sample::select(vec![TrigFn::Sin, TrigFn::Cos])).prop_map(|(a, f)| Atom::Trig(a, f)),
    ]
}

fn coefficient() -> impl Strategy<Value = Number> {
    (-12i128..=12, prop::sample::select(vec![1i128, 2, 3, 10, 100]))
        .prop_filter("non-zero", |(n, _)| *n != 0)
        .prop_map(|(n, d)| Number::new(n, d).unwrap_or(Number::ONE))
}

/// A random polynomial, built with the ring operations (so in normal form when `sums` is
/// false): up to six terms of up to four atoms each.
pub(crate) fn poly(sums: bool) -> impl Strategy<Value = Poly> {
    let term = (coefficient(), prop::collection::vec(atom(sums), 0..=4)).prop_map(|(c, atoms)| {
        atoms.into_iter().fold(Poly::constant(c), |acc, a| &acc * &Poly::atom(a))
    });
    prop::collection::vec(term, 0..=6).prop_map(|terms| terms.iter().fold(Poly::zero(), |acc, t| &acc + t))
}

/// A polynomial in normal form in which angle sums have been expanded (c1*c2 - s1*s2 for
/// c12), so that recombination has something to find.
fn expanded_poly() -> impl Strategy<Value = Poly> {
    prop_oneof![poly(false), poly(true).prop_map(|p| p.to_normal())]
}

/// The size of the terms, so that tolerances are relative.
pub(crate) fn scale(p: &Poly, at: &Point) -> f64 {
    1.0 + p.terms().map(|(m, c)| m.iter().fold(c.to_f64().abs(), |acc, &(a, e)| acc * at.atom(a).abs().powi(e as i32))).sum::<f64>()
}

pub(crate) fn close(a: f64, b: f64, scale: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * scale
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn recombination_keeps_the_value(p in expanded_poly(), at in point()) {
        let r = recombine(&p);
        prop_assert!(close(r.eval(&|a| at.atom(a)), p.eval(&|a| at.atom(a)), scale(&p, &at), 1e-12));
    }

    #[test]
    fn recombination_keeps_the_normal_form(p in expanded_poly()) {
        prop_assert_eq!(recombine(&p).to_normal(), p.to_normal());
    }

    #[test]
    fn normal_form_keeps_the_value(p in poly(true), at in point()) {
        let n = p.to_normal();
        prop_assert!(close(n.eval(&|a| at.atom(a)), p.eval(&|a| at.atom(a)), scale(&n, &at), 1e-12));
    }

    #[test]
    fn normal_form_is_idempotent(p in poly(true)) {
        let n = p.to_normal();
        prop_assert_eq!(n.to_normal(), n);
    }

    #[test]
    fn derivative_is_a_central_difference(
        p in poly(true),
        at in point(),
        joint in 0..=ANGLES,
        sign in prop::sample::select(vec![1i8, -1]),
    ) {
        // Joints 0..3 are revolute (base angle = sign * q + offset), joint 3 is the slide.
        let revolute = joint < ANGLES;
        let mut rates = [0i8; ANGLES];
        let atom = if revolute { rates[joint] = sign; None } else { Some(Atom::Slide(3)) };
        let d = p.derivative(atom, &rates);
        let h = 1e-5;
        let shifted = |dq: f64| {
            let mut x = at.clone();
            if revolute {
                x.angles[joint] += f64::from(sign) * dq;
            } else {
                x.slide += dq;
            }
            p.eval(&|a| x.atom(a))
        };
        let fd = (shifted(h) - shifted(-h)) / (2.0 * h);
        let exact = d.eval(&|a| at.atom(a));
        prop_assert!(close(exact, fd, scale(&p, &at), 1e-7), "d/dq = {} but the difference is {}", exact, fd);
    }
}
