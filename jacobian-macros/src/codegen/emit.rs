//! An arena of expressions -> straight-line Rust: one `sin_cos` per base angle used, then one
//! `let` per live node, in dependency order.

use crate::formulas::dag::{Dag, Id, Node, Ops};
use crate::check::model::{Offset};
use crate::lower::model::{AngleSource, Robot};
use crate::symbolic::poly::TrigFn;
use crate::symbolic::number::Number;
use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::{format_ident, quote, ToTokens};
use crate::formulas::share::HostPart;

pub struct Body {
    /// The `let` statements (after the sines and cosines, unless the caller has them).
    pub statements: TokenStream,
    /// One expression per root.
    pub outputs: Vec<TokenStream>,
    pub ops: Ops,
    /// The base angles the statements read the sine and cosine of, in prologue order.
    pub bases: Vec<u16>,
}

pub fn lit_tokens(r: Number) -> TokenStream {
    let x = r.to_f64();
    if !x.is_finite() {
        // `derive` refuses models with such coefficients; never panic in emission anyway.
        return quote!(::jacobian::__private::lit::<T>(::core::f64::NAN));
    }
    let value = Literal::f64_unsuffixed(x);
    quote!(::jacobian::__private::lit::<T>(#value))
}

/// The named angles (and coefficients) a base angle of the algebra sums.
fn base_terms(robot: &Robot, base: usize) -> &[(usize, i8)] {
    robot.bases.get(base).map(|b| b.terms.as_slice()).unwrap_or(&[])
}

/// `s23` for sin(th2 + th3): the named angles' labels, joined by `_` when a label has more
/// than one character (th10 + th11 is `s10_11`), `m` before a negative one.
fn base_label(robot: &Robot, base: usize) -> String {
    let terms = base_terms(robot, base);
    let labels: Vec<String> = terms
        .iter()
        .map(|&(a, k)| {
            let label = robot.angles.get(a).map(|a| a.label.clone()).unwrap_or_default();
            if k < 0 { format!("m{label}") } else { label }
        })
        .collect();
    let sep = if labels.iter().all(|l| l.len() == 1) { "" } else { "_" };
    labels.join(sep)
}

fn trig_ident(robot: &Robot, base: u16, f: TrigFn) -> Ident {
    let label = base_label(robot, base as usize);
    match f {
        TrigFn::Sin => format_ident!("s{}", label),
        TrigFn::Cos => format_ident!("c{}", label),
    }
}

fn param_ident(robot: &Robot, i: u16) -> Ident {
    robot.params.get(i as usize).cloned().unwrap_or_else(|| Ident::new("_", Span::call_site()))
}

fn offset_tokens(robot: &Robot, offset: &Offset) -> TokenStream {
    let constant = offset.radians.to_f64() + offset.pi.to_f64() * std::f64::consts::PI;
    let mut out = if constant != 0.0 && constant.is_finite() {
        let c = Literal::f64_unsuffixed(constant);
        quote!(+ ::jacobian::__private::lit::<T>(#c))
    } else {
        TokenStream::new()
    };
    for &(p, coef) in &offset.params {
        let name = param_ident(robot, p as u16);
        let k = lit_tokens(coef);
        out.extend(quote!(+ #k * self.#name));
    }
    out
}

/// The run-time value of a base angle of the algebra: the sum of its named angles.
fn angle_tokens(robot: &Robot, base: usize) -> TokenStream {
    let mut out = TokenStream::new();
    for (n, &(a, k)) in base_terms(robot, base).iter().enumerate() {
        let value = named_angle_tokens(robot, a);
        out.extend(match (n, k < 0) {
            (0, false) => quote!(#value),
            (0, true) => quote!(-(#value)),
            (_, false) => quote!(+ (#value)),
            (_, true) => quote!(- (#value)),
        });
    }
    if out.is_empty() {
        return quote!(::jacobian::__private::lit::<T>(0.0));
    }
    out
}

/// The run-time position of joint `joint` (of the chain) from the methods' variables: `q[v]`,
/// or `m * q[v] + o` for a mimic joint.
fn joint_value_tokens(robot: &Robot, joint: usize) -> TokenStream {
    let Some(drive) = robot.joints.get(joint).map(|j| j.drive) else { return quote!(::jacobian::__private::lit::<T>(0.0)) };
    let v = Literal::usize_unsuffixed(drive.variable);
    let scaled = match drive.multiplier {
        m if m == Number::ONE => quote!(q[#v]),
        m if m == -Number::ONE => quote!(-q[#v]),
        m => {
            let m = lit_tokens(m);
            quote!(#m * q[#v])
        }
    };
    if drive.offset.is_zero() {
        return scaled;
    }
    let o = lit_tokens(drive.offset);
    quote!((#scaled + #o))
}

/// The run-time value of a named angle.
fn named_angle_tokens(robot: &Robot, angle: usize) -> TokenStream {
    match robot.angles.get(angle).map(|a| &a.source) {
        Some(AngleSource::Joint { joint, sign, offset }) => {
            let value = joint_value_tokens(robot, *joint);
            let q = if *sign < 0 { quote!(-(#value)) } else { value };
            let off = offset_tokens(robot, offset);
            quote!(#q #off)
        }
        Some(AngleSource::Constant(offset)) => {
            let off = offset_tokens(robot, offset);
            quote!(::jacobian::__private::lit::<T>(0.0) #off)
        }
        None => quote!(::jacobian::__private::lit::<T>(0.0)),
    }
}

/// The prologue line computing (s, c) of one base angle.
pub fn sin_cos_statement(robot: &Robot, base: u16) -> TokenStream {
    let s = trig_ident(robot, base, TrigFn::Sin);
    let c = trig_ident(robot, base, TrigFn::Cos);
    let angle = angle_tokens(robot, base as usize);
    let mut out = quote!(let (#s, #c) = ::jacobian::__private::sin_cos::<T>(#angle););
    out.extend(sum_correction(robot, base));
    out
}

/// For a base that is a sum of named angles (a running sum q2 + q3), corrects its (s, c) by
/// the rounding error of that sum: in f32 it is up to half an ulp of the sum, 2.4e-7 rad at
/// 2 pi, as large as the sine's own error. The runtime does nothing for f64.
fn sum_correction(robot: &Robot, base: u16) -> TokenStream {
    let terms = base_terms(robot, base as usize);
    if terms.len() < 2 {
        return TokenStream::new();
    }
    let s = trig_ident(robot, base, TrigFn::Sin);
    let c = trig_ident(robot, base, TrigFn::Cos);
    let values = terms.iter().map(|&(a, k)| {
        let value = named_angle_tokens(robot, a);
        if k < 0 { quote!(-(#value)) } else { value }
    });
    let n = Literal::usize_unsuffixed(terms.len());
    quote!(let (#s, #c) = ::jacobian::__private::sum_corrected::<T, #n>((#s, #c), [#(#values),*]);)
}

/// The prologue computing (s, c) of every base angle a body uses: one call for all of them,
/// so that the runtime can evaluate them side by side (SIMD lanes for f64 on x86-64)
/// instead of one library call per joint.
pub fn sin_cos_prologue(robot: &Robot, bases: &[u16]) -> TokenStream {
    if bases.len() < 2 {
        return bases.iter().map(|&b| sin_cos_statement(robot, b)).collect();
    }
    let pairs = trig_pairs(robot, bases);
    let angles = bases.iter().map(|&b| angle_tokens(robot, b as usize));
    let n = Literal::usize_unsuffixed(bases.len());
    let mut out = quote!(let [#(#pairs),*] = ::jacobian::__private::sin_cos_all::<T, #n>([#(#angles),*]););
    out.extend(bases.iter().map(|&b| sum_correction(robot, b)));
    out
}

fn operand(robot: &Robot, dag: &Dag, id: Id, inputs: &[Ident]) -> TokenStream {
    match &dag.nodes[id] {
        Node::Param(i) => {
            let p = param_ident(robot, *i);
            quote!(self.#p)
        }
        Node::Joint(j) => joint_value_tokens(robot, *j as usize),
        Node::Trig(b, f) => {
            let name = trig_ident(robot, *b, *f);
            quote!(#name)
        }
        Node::Host(k) => host_ident(*k).into_token_stream(),
        Node::Input(k, i) => {
            let name = inputs.get(*k as usize).cloned().unwrap_or_else(|| format_ident!("input"));
            let i = Literal::usize_unsuffixed(*i as usize);
            quote!(#name[#i])
        }
        _ => {
            let x = format_ident!("x{}", id.index());
            quote!(#x)
        }
    }
}

/// The most `let` statements emitted in one scope. Each `let` opens a debug-info scope nested
/// in the previous one, and LLVM walks them recursively: about 5,000 in one function overflow
/// its stack in a plain debug build. Beyond this, the statements go in blocks of this many,
/// each returning the values later ones use, so that the nesting stays shallow.
const CHUNK: usize = 400;

/// `let x<id>: T = <value>;` for each statement, in blocks of [`CHUNK`] when there are more.
fn chunked(dag: &Dag, roots: &[Id], lets: Vec<(usize, TokenStream)>) -> TokenStream {
    let name = |id: usize| format_ident!("x{}", id);
    if lets.len() <= 2 * CHUNK {
        return lets.into_iter().map(|(id, value)| {
            let x = name(id);
            quote!(let #x: T = #value;)
        }).collect();
    }
    // The chunk each node is defined in, and the last chunk (or the roots) that reads it.
    let mut chunk_of = vec![usize::MAX; dag.nodes.len()];
    for (k, (id, _)) in lets.iter().enumerate() {
        chunk_of[*id] = k / CHUNK;
    }
    let mut needed_after = vec![false; dag.nodes.len()];
    for (id, _) in &lets {
        for c in dag.nodes[*id].children() {
            if chunk_of[c.index()] != usize::MAX && chunk_of[c.index()] < chunk_of[*id] {
                needed_after[c.index()] = true;
            }
        }
    }
    for r in roots {
        if chunk_of[r.index()] != usize::MAX {
            needed_after[r.index()] = true;
        }
    }
    let mut out = TokenStream::new();
    for block in lets.chunks(CHUNK) {
        let exports: Vec<Ident> = block.iter().filter(|(id, _)| needed_after[*id]).map(|(id, _)| name(*id)).collect();
        let body = block.iter().map(|(id, value)| {
            let x = name(*id);
            quote!(let #x: T = #value;)
        });
        let types = exports.iter().map(|_| quote!(T));
        out.extend(quote!(let (#(#exports,)*): (#(#types,)*) = { #(#body)* (#(#exports,)*) };));
    }
    out
}

/// Emits the nodes reachable from `roots` (trig bases whose sin_cos the caller already has
/// are listed in `given_trig` and skipped in the prologue).
/// `host`: what the formula takes from the body that methods share, which it calls after
/// its prologue.
pub fn body(robot: &Robot, dag: &Dag, roots: &[Id], inputs: &[Ident], given_trig: bool, host: Option<&HostPart>) -> Body {
    let live = dag.reachable(roots);
    let mut statements = TokenStream::new();
    let mut bases = dag.trig_bases(&live);
    if let Some(h) = host {
        bases.extend(&h.bases);
        bases.sort_unstable();
        bases.dedup();
    }
    if !given_trig {
        statements.extend(sin_cos_prologue(robot, &bases));
    }
    if let Some(h) = host {
        statements.extend(host_call(robot, dag, &live, h, &bases));
    }
    let mut lets: Vec<(usize, TokenStream)> = Vec::new();
    for (id, node) in dag.nodes.iter().enumerate() {
        if !live[id] {
            continue;
        }
        let op = |x: Id| operand(robot, dag, x, inputs);
        let value = match node {
            // A number is converted to T once per body, like any other node: a call of
            // `lit` per use was the most frequent expression rustc had to check (a matrix's
            // zeros).
            Node::Lit(r) => lit_tokens(*r),
            Node::Add(a, b) => {
                let (a, b) = (op(*a), op(*b));
                quote!(#a + #b)
            }
            Node::Sub(a, b) => {
                let (a, b) = (op(*a), op(*b));
                quote!(#a - #b)
            }
            Node::Mul(a, b) => {
                let (a, b) = (op(*a), op(*b));
                quote!(#a * #b)
            }
            Node::Div(a, b) => {
                let (a, b) = (op(*a), op(*b));
                quote!(#a / #b)
            }
            Node::Neg(a) => {
                let a = op(*a);
                quote!(-#a)
            }
            Node::Abs(a) => {
                let a = op(*a);
                quote!(::jacobian::__private::abs::<T>(#a))
            }
            Node::Sqrt(a) => {
                let a = op(*a);
                quote!(::jacobian::__private::sqrt::<T>(#a))
            }
            Node::Call(kind, a) => {
                let (a, f) = (op(*a), format_ident!("{}", kind.name()));
                quote!(::jacobian::__private::#f::<T>(#a))
            }
            Node::Atan2(y, x) => {
                let (y, x) = (op(*y), op(*x));
                quote!(::jacobian::__private::atan2::<T>(#y, #x))
            }
            _ => continue,
        };
        lets.push((id, value));
    }
    statements.extend(chunked(dag, roots, lets));
    let outputs = roots.iter().map(|&r| operand(robot, dag, r, inputs)).collect();
    // With shared values the code is the formula's own, and so is its count.
    let mut ops = host.map_or_else(|| dag.count_ops(&live), |h| h.ops);
    if given_trig {
        ops.sin_cos = 0;
    }
    Body { statements, outputs, ops, bases }
}

/// The name of the helper holding the body that methods share (`formulas::share`).
pub const SHARED_BODY: &str = "__shared_body";

/// `h<k>`: value `k` of the shared body.
fn host_ident(k: u32) -> Ident {
    format_ident!("h{}", k)
}

/// `let [h0, _, h2, ..]: [T; K] = self.__shared_body(q, [(s1, c1), ..]);`: the values of the
/// shared body that the live nodes read, from the sines and cosines in `available`; the
/// body's others are passed as (0, 1), since no value this method reads depends on them.
pub fn host_call(robot: &Robot, dag: &Dag, live: &[bool], host: &HostPart, available: &[u16]) -> TokenStream {
    let mut read = vec![false; host.values];
    for (node, _) in dag.nodes.iter().zip(live).filter(|(_, &l)| l) {
        if let Node::Host(k) = node {
            if let Some(r) = read.get_mut(*k as usize) {
                *r = true;
            }
        }
    }
    let names = read.iter().enumerate().map(|(k, &r)| match r {
        true => host_ident(k as u32).into_token_stream(),
        false => quote!(_),
    });
    let trig = host.body_bases.iter().zip(trig_pairs(robot, &host.body_bases)).map(|(b, pair)| match available.contains(b) {
        true => pair,
        false => quote!((::jacobian::__private::lit::<T>(0.0), ::jacobian::__private::lit::<T>(1.0))),
    });
    let (k, f) = (Literal::usize_unsuffixed(host.values), format_ident!("{}", SHARED_BODY));
    quote!(let [#(#names),*]: [T; #k] = self.#f(q, [#(#trig),*]);)
}

/// `(s1, c1)` for each base angle: how a shared helper takes them (`methods::Shared`).
pub fn trig_pairs(robot: &Robot, bases: &[u16]) -> Vec<TokenStream> {
    bases
        .iter()
        .map(|&b| {
            let (s, c) = (trig_ident(robot, b, TrigFn::Sin), trig_ident(robot, b, TrigFn::Cos));
            quote!((#s, #c))
        })
        .collect()
}

/// (sin, cos) of a joint's named angle from the caller's `sin_cos[joint]`, with a constant
/// offset folded in by the addition formulas.
fn given_named_sin_cos(robot: &Robot, angle: usize) -> TokenStream {
    let Some(AngleSource::Joint { joint, sign, offset }) = robot.angles.get(angle).map(|a| &a.source) else {
        return quote!((::jacobian::__private::lit::<T>(0.0), ::jacobian::__private::lit::<T>(1.0)));
    };
    // The caller's sin_cos is of the variables: a joint moved otherwise (a mimic joint) has
    // its own computed.
    let revolute = |v: usize| robot.variables.get(v).is_some_and(|v| v.kind == crate::check::model::JointKind::Revolute);
    let Some(drive) = robot.joints.get(*joint).map(|j| j.drive).filter(|d| d.is_own() && revolute(d.variable)) else {
        let angle = named_angle_tokens(robot, angle);
        return quote!(::jacobian::__private::sin_cos::<T>(#angle));
    };
    let j = Literal::usize_unsuffixed(drive.variable);
    let sq = if *sign < 0 { quote!(-sin_cos[#j].0) } else { quote!(sin_cos[#j].0) };
    if offset.is_zero() {
        return quote!((#sq, sin_cos[#j].1));
    }
    let off = offset_tokens(robot, offset);
    quote!({
        let (so, co) = ::jacobian::__private::sin_cos::<T>(::jacobian::__private::lit::<T>(0.0) #off);
        (#sq * co + sin_cos[#j].1 * so, sin_cos[#j].1 * co - #sq * so)
    })
}

/// The prologue of a `*_sin_cos` method: each joint angle's (s, c) from the caller's
/// `sin_cos[joint]`, with a constant offset folded in by the addition formulas; constant
/// angles are computed as usual.
pub fn given_sin_cos_statements(robot: &Robot, bases: &[u16]) -> TokenStream {
    let mut out = TokenStream::new();
    for &b in bases {
        let s = trig_ident(robot, b, TrigFn::Sin);
        let c = trig_ident(robot, b, TrigFn::Cos);
        let terms = base_terms(robot, b as usize);
        let from_joints = terms.iter().all(|&(a, _)| matches!(robot.angles.get(a).map(|x| &x.source), Some(AngleSource::Joint { .. })));
        if !from_joints || terms.is_empty() {
            out.extend(sin_cos_statement(robot, b));
            continue;
        }
        // sin, cos of a sum by the addition formulas, term by term.
        let mut acc: Option<TokenStream> = None;
        for &(a, k) in terms {
            let term = given_named_sin_cos(robot, a);
            let term = if k < 0 { quote!({ let (s, c) = #term; (-s, c) }) } else { term };
            acc = Some(match acc {
                None => term,
                Some(prev) => quote!({ let ((s1, c1), (s2, c2)) = (#prev, #term); (s1 * c2 + c1 * s2, c1 * c2 - s1 * s2) }),
            });
        }
        out.extend(quote!(let (#s, #c): (T, T) = #acc;));
    }
    out
}
