//! Expressions (`forward:`, `transform:`) in the algebra's types: each checked expression
//! as a polynomial in normal form over the parameters, the joints' own values (`Slide`, for
//! a prismatic joint and for a revolute joint's angle outside a sine), the sines and
//! cosines of the revolute joints' angles (one base angle each), and function atoms
//! (`symbolic::func`: sqrt, 1/u, tan, atan2, sin of another argument). A sine of a sum is
//! expanded by the addition formulas (`trig_of_sum`), and the presentation pass recombines
//! it (c12), as for a table.

use crate::check::expr::{Angle as CheckedAngle, Checked, Form};
use crate::lower::model::{AngleSource, BaseAngle, TrigCell};
use crate::symbolic::frame::Frame;
use crate::symbolic::func::{self, Kind};
use crate::symbolic::poly::{trig_of_sum, Angle, Atom, Poly, TrigFn};
use syn::Ident;

/// The lowered expressions.
pub struct Expressions {
    /// `forward:`'s outputs, or `None` for a transform (whose pose is `pose`).
    pub outputs: Option<Vec<(Ident, Poly)>>,
    pub pose: Option<Frame>,
    /// Joints that appear in no output (zero Jacobian columns).
    pub unused: Vec<usize>,
    /// Revolute joints whose value appears outside a sine (see `check::expr`).
    pub angle_values: Vec<usize>,
}

/// One angle per revolute joint, in joint order: joint j's base angle.
pub fn angles(joints: &[crate::check::model::Joint]) -> Vec<BaseAngle> {
    joints
        .iter()
        .enumerate()
        .filter(|(_, j)| j.kind == crate::check::model::JointKind::Revolute)
        .map(|(joint, _)| BaseAngle { label: String::new(), source: AngleSource::Joint { joint, sign: 1, offset: Default::default() } })
        .collect()
}

pub fn lower(e: crate::check::expr::Expressions, angles: &[BaseAngle]) -> Expressions {
    let base_of = |joint: usize| angles.iter().position(|a| matches!(a.source, AngleSource::Joint { joint: j, .. } if j == joint)).unwrap_or(0);
    let poly = |c: &Checked| to_poly(c, &base_of);
    match e.form {
        Form::Outputs(outputs) => Expressions { outputs: Some(outputs.iter().map(|(n, c)| (n.clone(), poly(c))).collect()), pose: None, unused: e.unused, angle_values: e.angle_values },
        Form::Transform(rows) => {
            let r = std::array::from_fn(|i| std::array::from_fn(|j| poly(&rows[i][j])));
            let p = std::array::from_fn(|i| poly(&rows[i][3]));
            Expressions { outputs: None, pose: Some(Frame { r, p }), unused: e.unused, angle_values: e.angle_values }
        }
    }
}

fn to_poly(c: &Checked, base_of: &dyn Fn(usize) -> usize) -> Poly {
    let f = |x: &Checked| to_poly(x, base_of);
    match c {
        Checked::Const { radians, pi } => Poly::constant(crate::check::expr::constant_number(*radians, *pi)),
        Checked::Param(i) => Poly::atom(Atom::Param(*i as u16)),
        Checked::Joint(j) => Poly::atom(Atom::Slide(*j as u16)),
        Checked::Neg(x) => -&f(x),
        Checked::Add(a, b) => &f(a) + &f(b),
        Checked::Sub(a, b) => &f(a) - &f(b),
        Checked::Mul(a, b) => &f(a) * &f(b),
        Checked::Scale(a, k) => f(a).scale(*k),
        Checked::Pow(a, k) => f(a).pow(*k),
        Checked::Sin(a) => trig(a, TrigFn::Sin, base_of),
        Checked::Cos(a) => trig(a, TrigFn::Cos, base_of),
        Checked::Div(a, b) => &f(a) * &func::recip(&f(b)),
        Checked::Func(kind, args) => {
            let args: Vec<Poly> = args.iter().map(f).collect();
            let x = args.first().cloned().unwrap_or_default();
            match kind {
                Kind::Sqrt => func::sqrt(&x),
                Kind::Atan2 => func::atan2(&x, args.get(1).unwrap_or(&x)),
                kind => func::unary(*kind, &x),
            }
        }
    }
}

/// sin or cos of `sum k_j th_j + constant`: the joints' part by the addition formulas (in
/// normal form), the constant's exact for quarter turns and numeric otherwise.
fn trig(a: &CheckedAngle, f: TrigFn, base_of: &dyn Fn(usize) -> usize) -> Poly {
    let terms: Vec<(usize, i8)> = a.joints.iter().map(|(&j, &k)| (base_of(j), k)).collect();
    let joints = Angle::from_terms(&terms);
    let (s, c) = match joints.is_zero() {
        true => (Poly::zero(), Poly::int(1)),
        false => (trig_of_sum(&joints, TrigFn::Sin), trig_of_sum(&joints, TrigFn::Cos)),
    };
    let (sk, ck) = TrigCell::constant(a.radians, a.pi).sin_cos();
    // sin(x + k) = sx ck + cx sk, cos(x + k) = cx ck - sx sk
    match f {
        TrigFn::Sin => &(&s * &ck) + &(&c * &sk),
        TrigFn::Cos => &(&c * &ck) - &(&s * &sk),
    }
}
