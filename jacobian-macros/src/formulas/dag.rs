//! Common-subexpression elimination for the emitted code.
//!
//! Expressions live in an arena, children before parents, hash-consed so that equal
//! subexpressions are one node (the egg layout). Every output of a method is built into one
//! arena; the method body is then one `let` per reachable node, in arena order: straight-line
//! code in which every product, every shared factor and every sin/cos is computed once.
//!
//! Polynomials enter through a Horner-style factorisation (pull out the atom shared by most
//! terms, recursively), which both saves multiplications and makes shared factors such as
//! the PUMA's `a2*c2 + a3*c23 - d4*s23` come out as the same node wherever they appear.

use crate::symbolic::poly::{Angle, Atom, Monomial, Poly, TrigFn};
use crate::symbolic::number::Number;
use std::collections::HashMap;

/// A node's place in the arena. Children always come before their parents (the arena is
/// built bottom-up, as egg's `RecExpr`), which `Dag::add_node` checks in debug builds.
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Debug)]
pub struct Id(u32);

impl Id {
    pub fn index(self) -> usize {
        self.0 as usize
    }

    pub fn from_index(i: usize) -> Id {
        Id(i as u32)
    }
}

impl std::fmt::Display for Id {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        self.0.fmt(f)
    }
}

impl std::ops::Index<Id> for Vec<Node> {
    type Output = Node;
    fn index(&self, id: Id) -> &Node {
        &self[id.index()]
    }
}

impl std::ops::Index<Id> for Vec<bool> {
    type Output = bool;
    fn index(&self, id: Id) -> &bool {
        &self[id.index()]
    }
}

impl std::ops::IndexMut<Id> for Vec<bool> {
    fn index_mut(&mut self, id: Id) -> &mut bool {
        &mut self[id.index()]
    }
}

impl Node {
    /// The node's children.
    pub fn children(&self) -> impl Iterator<Item = Id> {
        let (a, b) = match *self {
            Node::Add(a, b) | Node::Sub(a, b) | Node::Mul(a, b) | Node::Div(a, b) => (Some(a), Some(b)),
            Node::Neg(a) | Node::Abs(a) | Node::Sqrt(a) | Node::Call(_, a) => (Some(a), None),
            Node::Atan2(a, b) => (Some(a), Some(b)),
            _ => (None, None),
        };
        a.into_iter().chain(b)
    }

    /// The node with each child `c` replaced by `f(c)`; `None` where `f` gives `None`.
    pub fn with_children(&self, f: impl Fn(Id) -> Option<Id>) -> Option<Node> {
        Some(match *self {
            Node::Add(a, b) => Node::Add(f(a)?, f(b)?),
            Node::Sub(a, b) => Node::Sub(f(a)?, f(b)?),
            Node::Mul(a, b) => Node::Mul(f(a)?, f(b)?),
            Node::Div(a, b) => Node::Div(f(a)?, f(b)?),
            Node::Atan2(a, b) => Node::Atan2(f(a)?, f(b)?),
            Node::Neg(a) => Node::Neg(f(a)?),
            Node::Abs(a) => Node::Abs(f(a)?),
            Node::Sqrt(a) => Node::Sqrt(f(a)?),
            Node::Call(k, a) => Node::Call(k, f(a)?),
            ref leaf => leaf.clone(),
        })
    }
}

#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum Node {
    /// An exact constant, converted to T in the emitted code.
    Lit(Number),
    /// `self.<param>`.
    Param(u16),
    /// `q[j]`.
    Joint(u16),
    /// sin or cos of a base angle: both come from one `sin_cos` call in the prologue.
    Trig(u16, TrigFn),
    /// A value supplied by the caller (a task velocity or wrench component).
    Input(u16, u16),
    Add(Id, Id),
    Sub(Id, Id),
    Mul(Id, Id),
    Neg(Id),
    Div(Id, Id),
    Abs(Id),
    Sqrt(Id),
    /// A function of one expression (`symbolic::func`: tan, exp, sin of a non-angle, ..).
    Call(crate::symbolic::func::Kind, Id),
    /// atan2(y, x).
    Atan2(Id, Id),
    /// Value `k` of the body that methods share (`share.rs`), computed there.
    Host(u32),
}

/// An expression and whether it is to be negated (signs are folded into sums).
#[derive(Clone, Copy, Debug)]
pub struct Signed {
    pub id: Id,
    pub negated: bool,
}

#[derive(Clone, Default)]
pub struct Dag {
    pub nodes: Vec<Node>,
    index: HashMap<Node, Id>,
}

/// What the emitted code costs, counted the way SymForce counts.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ops {
    pub add: usize,
    pub mul: usize,
    pub div: usize,
    pub neg: usize,
    /// `sin_cos` calls; each is one sin and one cos.
    pub sin_cos: usize,
}

impl std::ops::Add for Ops {
    type Output = Ops;
    fn add(self, o: Ops) -> Ops {
        Ops { add: self.add + o.add, mul: self.mul + o.mul, div: self.div + o.div, neg: self.neg + o.neg, sin_cos: self.sin_cos + o.sin_cos }
    }
}

impl Ops {
    /// Total with sin and cos counted as one op each.
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.neg + 2 * self.sin_cos
    }
}

impl Dag {
    pub fn add_node(&mut self, node: Node) -> Id {
        let node = match node {
            // Commutative operations in a canonical order, so a*b and b*a are one node.
            Node::Add(a, b) if b < a => Node::Add(b, a),
            Node::Mul(a, b) if b < a => Node::Mul(b, a),
            other => other,
        };
        if let Some(&id) = self.index.get(&node) {
            return id;
        }
        debug_assert!(node.children().all(|c| c.index() < self.nodes.len()), "a child after its parent: {node:?}");
        let id = Id(u32::try_from(self.nodes.len()).unwrap_or(u32::MAX));
        self.nodes.push(node.clone());
        self.index.insert(node, id);
        id
    }

    pub fn lit(&mut self, r: Number) -> Id {
        self.add_node(Node::Lit(r))
    }

    pub fn resolve(&mut self, s: Signed) -> Id {
        if s.negated {
            match self.nodes[s.id] {
                Node::Neg(inner) => inner,
                Node::Lit(r) => self.lit(-r),
                // -(k * x) is (-k) * x: a multiplication instead of one plus a negation, when
                // k * x itself is not needed elsewhere (count_ops sees the difference).
                Node::Mul(a, b) if matches!(self.nodes[a], Node::Lit(_)) => {
                    let Node::Lit(r) = self.nodes[a] else { return s.id };
                    let l = self.lit(-r);
                    self.mul(l, b)
                }
                _ => self.add_node(Node::Neg(s.id)),
            }
        } else {
            s.id
        }
    }

    pub fn mul(&mut self, a: Id, b: Id) -> Id {
        match (&self.nodes[a], &self.nodes[b]) {
            (Node::Lit(x), _) if x.is_one() => b,
            (_, Node::Lit(y)) if y.is_one() => a,
            _ => self.add_node(Node::Mul(a, b)),
        }
    }

    pub fn add_signed(&mut self, a: Signed, b: Signed) -> Signed {
        match (a.negated, b.negated) {
            (false, false) => Signed { id: self.add_node(Node::Add(a.id, b.id)), negated: false },
            (false, true) => Signed { id: self.add_node(Node::Sub(a.id, b.id)), negated: false },
            (true, false) => Signed { id: self.add_node(Node::Sub(b.id, a.id)), negated: false },
            (true, true) => Signed { id: self.add_node(Node::Add(a.id, b.id)), negated: true },
        }
    }

    /// sin/cos of any angle: base angles are prologue values; sums are built from their
    /// parts by the addition formulas (4 multiplications and 2 additions beat a `sin_cos`).
    pub fn trig(&mut self, angle: &Angle, f: TrigFn) -> Signed {
        if let Some(b) = angle.as_base() {
            return Signed { id: self.add_node(Node::Trig(b as u16, f)), negated: false };
        }
        let terms: Vec<(usize, i8)> = angle.terms().collect();
        let Some(&(last, k)) = terms.last() else {
            // sin(0) = 0, cos(0) = 1
            let v = if f == TrigFn::Sin { Number::ZERO } else { Number::ONE };
            return Signed { id: self.lit(v), negated: false };
        };
        // angle = rest + sign(k) * last
        let step = if k > 0 { 1 } else { -1 };
        let rest = remove_one(angle, last, step);
        let (sr, cr) = (self.trig(&rest, TrigFn::Sin), self.trig(&rest, TrigFn::Cos));
        let b = Angle::base(last);
        let (sb, cb) = (self.trig(&b, TrigFn::Sin), self.trig(&b, TrigFn::Cos));
        let (sr, cr, sb, cb) = (self.resolve(sr), self.resolve(cr), self.resolve(sb), self.resolve(cb));
        let sc = Signed { id: self.mul(sr, cb), negated: false };
        let cs = Signed { id: self.mul(cr, sb), negated: false };
        let cc = Signed { id: self.mul(cr, cb), negated: false };
        let ss = Signed { id: self.mul(sr, sb), negated: false };
        match (f, step > 0) {
            (TrigFn::Sin, true) => self.add_signed(sc, cs),
            (TrigFn::Sin, false) => self.add_signed(sc, Signed { negated: true, ..cs }),
            (TrigFn::Cos, true) => self.add_signed(cc, Signed { negated: true, ..ss }),
            (TrigFn::Cos, false) => self.add_signed(cc, ss),
        }
    }

    pub fn atom(&mut self, a: &Atom) -> Signed {
        match a {
            Atom::Param(i) => Signed { id: self.add_node(Node::Param(*i)), negated: false },
            Atom::Slide(j) => Signed { id: self.add_node(Node::Joint(*j)), negated: false },
            Atom::Trig(angle, f) => self.trig(angle, *f),
            Atom::Func(id) => self.function(*id),
        }
    }

    /// A function atom: its arguments' arithmetic, then the call.
    fn function(&mut self, id: u16) -> Signed {
        use crate::symbolic::func::Kind;
        let Some(f) = crate::symbolic::func::get(id) else { return Signed { id: self.lit(Number::ZERO), negated: false } };
        let args: Vec<Id> = f.args.iter().map(|p| {
            let s = self.poly(p);
            self.resolve(s)
        }).collect();
        let x = args.first().copied().unwrap_or_else(|| self.lit(Number::ZERO));
        let node = match f.kind {
            Kind::Sqrt => Node::Sqrt(x),
            Kind::Recip => {
                let one = self.lit(Number::ONE);
                Node::Div(one, x)
            }
            Kind::Atan2 => Node::Atan2(x, args.get(1).copied().unwrap_or(x)),
            kind => Node::Call(kind, x),
        };
        Signed { id: self.add_node(node), negated: false }
    }

    fn term(&mut self, m: &Monomial, c: Number) -> Signed {
        let mut acc: Option<Id> = None;
        let mut negated = c.is_negative();
        for (a, e) in m {
            for _ in 0..*e {
                let s = self.atom(a);
                negated ^= s.negated;
                acc = Some(match acc {
                    None => s.id,
                    Some(x) => self.mul(x, s.id),
                });
            }
        }
        let mag = c.abs();
        let id = match acc {
            None => self.lit(mag),
            Some(x) if mag.is_one() => x,
            Some(x) => {
                let l = self.lit(mag);
                self.mul(l, x)
            }
        };
        Signed { id, negated }
    }

    /// A polynomial, Horner-factored.
    pub fn poly(&mut self, p: &Poly) -> Signed {
        let terms: Vec<(Monomial, Number)> = p.terms().map(|(m, c)| (m.clone(), c)).collect();
        if terms.is_empty() {
            return Signed { id: self.lit(Number::ZERO), negated: false };
        }
        self.horner(terms)
    }

    fn horner(&mut self, terms: Vec<(Monomial, Number)>) -> Signed {
        if terms.len() == 1 {
            return self.term(&terms[0].0, terms[0].1);
        }
        let mut counts: Vec<(Atom, usize)> = Vec::new();
        for (m, _) in &terms {
            for (a, _) in m {
                match counts.iter_mut().find(|(b, _)| b == a) {
                    Some(slot) => slot.1 += 1,
                    None => counts.push((*a, 1)),
                }
            }
        }
        let best = counts.iter().filter(|(_, n)| *n >= 2).max_by(|x, y| x.1.cmp(&y.1).then(y.0.cmp(&x.0)));
        let Some(&(atom, _)) = best else {
            let mut iter = terms.into_iter();
            let Some((m, c)) = iter.next() else { return Signed { id: self.lit(Number::ZERO), negated: false } };
            let mut acc = self.term(&m, c);
            for (m, c) in iter {
                let t = self.term(&m, c);
                acc = self.add_signed(acc, t);
            }
            return acc;
        };
        let (mut with, mut without) = (Vec::new(), Vec::new());
        for (m, c) in terms {
            match m.iter().position(|(a, _)| *a == atom) {
                Some(at) => {
                    let mut rest = m.clone();
                    rest[at].1 -= 1;
                    if rest[at].1 == 0 {
                        rest.remove(at);
                    }
                    with.push((rest, c));
                }
                None => without.push((m, c)),
            }
        }
        let inner = self.horner(with);
        let a = self.atom(&atom);
        let product = Signed { id: self.mul(inner.id, a.id), negated: inner.negated ^ a.negated };
        if without.is_empty() {
            return product;
        }
        let rest = self.horner(without);
        self.add_signed(product, rest)
    }

    /// Evaluates node `id` in f64, exactly as the emitted code computes it (the property
    /// tests compare this with the polynomial it was built from).
    #[cfg(test)]
    pub fn eval(&self, id: Id, leaf: &dyn Fn(&Node) -> f64) -> f64 {
        let mut values: Vec<f64> = Vec::with_capacity(id.index() + 1);
        for node in &self.nodes[..=id.index().min(self.nodes.len().saturating_sub(1))] {
            let v = |x: &Id| values.get(x.index()).copied().unwrap_or(f64::NAN);
            let value = match node {
                Node::Lit(r) => r.to_f64(),
                Node::Add(a, b) => v(a) + v(b),
                Node::Sub(a, b) => v(a) - v(b),
                Node::Mul(a, b) => v(a) * v(b),
                Node::Div(a, b) => v(a) / v(b),
                Node::Neg(a) => -v(a),
                Node::Abs(a) => v(a).abs(),
                Node::Sqrt(a) => v(a).sqrt(),
                Node::Call(kind, a) => kind.apply(&[v(a)]),
                Node::Atan2(a, b) => v(a).atan2(v(b)),
                leafnode => leaf(leafnode),
            };
            values.push(value);
        }
        values.get(id.index()).copied().unwrap_or(f64::NAN)
    }

    /// The nodes reachable from `roots`, in arena (dependency) order.
    pub fn reachable(&self, roots: &[Id]) -> Vec<bool> {
        let mut live = vec![false; self.nodes.len()];
        let mut stack: Vec<Id> = roots.to_vec();
        while let Some(id) = stack.pop() {
            if live[id] {
                continue;
            }
            live[id] = true;
            stack.extend(self.nodes[id].children());
        }
        live
    }

    /// The base angles whose sine or cosine a live node reads, sorted.
    pub fn trig_bases(&self, live: &[bool]) -> Vec<u16> {
        let mut bases: Vec<u16> = self
            .nodes
            .iter()
            .zip(live)
            .filter(|(_, &l)| l)
            .filter_map(|(n, _)| match n {
                Node::Trig(b, _) => Some(*b),
                _ => None,
            })
            .collect();
        bases.sort_unstable();
        bases.dedup();
        bases
    }

    pub fn count_ops(&self, live: &[bool]) -> Ops {
        let mut ops = Ops::default();
        let mut trig_bases: Vec<u16> = Vec::new();
        for (id, node) in self.nodes.iter().enumerate() {
            if !live[id] {
                continue;
            }
            match node {
                Node::Add(..) | Node::Sub(..) => ops.add += 1,
                Node::Mul(..) => ops.mul += 1,
                Node::Div(..) | Node::Sqrt(..) => ops.div += 1,
                // A library call each, counted as SymForce counts a sine or cosine.
                Node::Call(..) | Node::Atan2(..) => ops.div += 2,
                Node::Neg(..) | Node::Abs(..) => ops.neg += 1,
                Node::Trig(b, _) if !trig_bases.contains(b) => trig_bases.push(*b),
                _ => {}
            }
        }
        ops.sin_cos = trig_bases.len();
        ops
    }
}

/// Rebuilds a DAG with negations pushed down to where they are free: -(a - b) = b - a,
/// -(k x) = (-k) x, -(-x) = x, -(a b) = (-a) b when -a is free, -(a + b) = (-a) - b when -a
/// is free. `body` keeps whichever of the two DAGs costs less.
pub struct NegationFolder<'a> {
    old: &'a Dag,
    new: Dag,
    memo: HashMap<(Id, bool), Id>,
}

impl<'a> NegationFolder<'a> {
    pub fn fold(old: &'a Dag, roots: &[Id]) -> (Dag, Vec<Id>) {
        let mut f = NegationFolder { old, new: Dag::default(), memo: HashMap::new() };
        let roots = roots.iter().map(|&r| f.build(r, false)).collect();
        (f.new, roots)
    }

    /// Whether -node costs nothing.
    fn free(&self, id: Id) -> bool {
        match self.old.nodes[id] {
            Node::Lit(_) | Node::Neg(_) | Node::Sub(..) => true,
            Node::Mul(a, b) | Node::Add(a, b) => self.free(a) || matches!(self.old.nodes[id], Node::Mul(..)) && self.free(b),
            _ => false,
        }
    }

    fn build(&mut self, id: Id, negate: bool) -> Id {
        if let Some(&x) = self.memo.get(&(id, negate)) {
            return x;
        }
        let node = self.old.nodes[id].clone();
        let out = match (node, negate) {
            (Node::Neg(x), n) => self.build(x, !n),
            (Node::Lit(r), true) => self.new.lit(-r),
            (Node::Sub(a, b), true) => {
                let (b, a) = (self.build(b, false), self.build(a, false));
                self.new.add_node(Node::Sub(b, a))
            }
            (Node::Mul(a, b), true) if self.free(a) || self.free(b) => {
                let (na, nb) = if self.free(a) { (true, false) } else { (false, true) };
                let (a, b) = (self.build(a, na), self.build(b, nb));
                self.new.add_node(Node::Mul(a, b))
            }
            (Node::Add(a, b), true) if self.free(a) || self.free(b) => {
                // -(a + b) = (-a) - b
                let (first, second) = if self.free(a) { (a, b) } else { (b, a) };
                let (x, y) = (self.build(first, true), self.build(second, false));
                self.new.add_node(Node::Sub(x, y))
            }
            (_, true) => {
                let x = self.build(id, false);
                self.new.add_node(Node::Neg(x))
            }
            (Node::Add(a, b), false) => self.binary(a, b, Node::Add),
            (Node::Sub(a, b), false) => self.binary(a, b, Node::Sub),
            (Node::Mul(a, b), false) => self.binary(a, b, Node::Mul),
            (Node::Div(a, b), false) => self.binary(a, b, Node::Div),
            (Node::Abs(a), false) => {
                let a = self.build(a, false);
                self.new.add_node(Node::Abs(a))
            }
            (Node::Sqrt(a), false) => self.unary(a, Node::Sqrt),
            (Node::Call(kind, a), false) => {
                let a = self.build(a, false);
                self.new.add_node(Node::Call(kind, a))
            }
            (Node::Atan2(a, b), false) => self.binary(a, b, Node::Atan2),
            (leaf, false) => self.new.add_node(leaf),
        };
        self.memo.insert((id, negate), out);
        out
    }

    fn unary(&mut self, a: Id, make: fn(Id) -> Node) -> Id {
        let a = self.build(a, false);
        self.new.add_node(make(a))
    }

    fn binary(&mut self, a: Id, b: Id, make: fn(Id, Id) -> Node) -> Id {
        let (a, b) = (self.build(a, false), self.build(b, false));
        self.new.add_node(make(a, b))
    }
}

/// `angle - step * base`.
fn remove_one(angle: &Angle, base: usize, step: i8) -> Angle {
    let mut coef: Vec<(usize, i8)> = angle.terms().collect();
    if let Some(slot) = coef.iter_mut().find(|(i, _)| *i == base) {
        slot.1 -= step;
    }
    Angle::from_terms(&coef)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn leaf(node: &Node) -> f64 {
        match node {
            Node::Param(i) => 0.3 + 0.7 * f64::from(*i),
            Node::Joint(j) => 0.2 - 0.5 * f64::from(*j),
            Node::Trig(b, TrigFn::Sin) => (0.4 + f64::from(*b)).sin(),
            Node::Trig(b, TrigFn::Cos) => (0.4 + f64::from(*b)).cos(),
            _ => f64::NAN,
        }
    }

    fn atom_value(a: Atom) -> f64 {
        match a {
            Atom::Param(i) => leaf(&Node::Param(i)),
            Atom::Slide(j) => leaf(&Node::Joint(j)),
            Atom::Trig(angle, f) => {
                let x: f64 = angle.terms().map(|(b, k)| f64::from(k) * (0.4 + b as f64)).sum();
                if f == TrigFn::Sin { x.sin() } else { x.cos() }
            }
            // `Poly::eval` evaluates function atoms itself.
            Atom::Func(_) => f64::NAN,
        }
    }

    #[test]
    fn horner_and_angle_sums_keep_the_value() {
        let a = |i| Poly::atom(Atom::Param(i));
        let s = |b| Poly::atom(Atom::sin(Angle::base(b)));
        let c = |b| Poly::atom(Atom::cos(Angle::base(b)));
        let a123 = Angle::from_terms(&[(0, 1), (1, 1), (2, -1)]);
        let p = &(&(&a(0) * &c(0)) * &s(1)) + &(&(&a(0) * &s(1)) * &a(1));
        let p = &(&p - &(&a(1) * &Poly::atom(Atom::sin(a123)))) + &Poly::atom(Atom::Slide(2)).scale(Number::int(3));
        let mut dag = Dag::default();
        let root = dag.poly(&p);
        let id = dag.resolve(root);
        let expected = p.eval(&atom_value);
        assert!((dag.eval(id, &leaf) - expected).abs() < 1e-12);
        // The same through the normal form (angle sums expanded).
        assert!((p.to_normal().eval(&atom_value) - expected).abs() < 1e-12);
    }

    #[test]
    fn shared_subexpressions_are_one_node() {
        let p = &Poly::atom(Atom::Param(0)) * &Poly::atom(Atom::cos(Angle::base(1)));
        let mut dag = Dag::default();
        let x = dag.poly(&p);
        let y = dag.poly(&p);
        assert_eq!(x.id, y.id);
    }
}

/// The arena against the engine: the arithmetic emitted for a polynomial (Horner-factored,
/// hash-consed, angle sums by the addition formulas) has the polynomial's value.
#[cfg(test)]
mod proptests {
    use super::{Dag, Node};
    use crate::symbolic::poly::TrigFn;
    use crate::tests::symbolic::{close, point, poly, scale, Point};
    use proptest::prelude::*;

    fn leaf(at: &Point, node: &Node) -> f64 {
        match node {
            Node::Param(i) => at.params[*i as usize],
            Node::Joint(_) => at.slide,
            Node::Trig(b, TrigFn::Sin) => at.angles[*b as usize].sin(),
            Node::Trig(b, TrigFn::Cos) => at.angles[*b as usize].cos(),
            _ => f64::NAN,
        }
    }

    proptest! {
    #[test]
    fn emitted_arithmetic_equals_the_polynomial(p in poly(true), at in point()) {
        let mut arena = Dag::default();
        let root = arena.poly(&p);
        let id = arena.resolve(root);
        let emitted = arena.eval(id, &|n| leaf(&at, n));
        prop_assert!(close(emitted, p.eval(&|a| at.atom(a)), scale(&p, &at), 1e-12), "emitted {} for {:?}", emitted, p);
    }

    }
}
