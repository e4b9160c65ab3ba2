//! The second way to emit the pose and the Jacobian: structurally, following the chain.
//!
//! The expanded closed forms are compact for arms whose axes are parallel (c12, c23), but
//! for an arm like the Panda each entry expands into dozens of products that Horner
//! factoring cannot fully share. Here instead the rotation R_{B,i} of every link frame is a
//! set of nodes built from R_{B,i-1} and link i's transform, and the Jacobian's columns are
//! Whitney's z_i x r_i with the lever r_i = p_T - o_i accumulated backwards from the tip
//! (r_i = r_{i+1} + (o_{i+1} - o_i)), so that no difference of absolute positions that is
//! identically zero (the PUMA's p6 - p4) is ever formed. Every quantity's exact normal form
//! is known, so whatever is exactly 0, 1 or another constant is emitted as that constant.
//!
//! `formulas` builds both versions of a method and keeps the one with fewer operations.

use super::dag::{Dag, Signed};
use crate::derive::kinematics::{Chain, Derived};
use crate::symbolic::frame::Frame;
use crate::check::model::{JointKind};
use crate::lower::model::{Robot};
use crate::symbolic::poly::Poly;
use crate::symbolic::number::Number;
use crate::symbolic::trig::recombine;

/// A staged scalar: `None` is exactly zero.
pub(super) type S = Option<Signed>;

pub(super) fn constant(dag: &mut Dag, c: Number) -> S {
    if c.is_zero() {
        return None;
    }
    Some(Signed { id: dag.lit(c.abs()), negated: c.is_negative() })
}

/// The node of a small polynomial (a link transform's entry), or its constant.
pub(super) fn small(dag: &mut Dag, p: &Poly) -> S {
    if let Some(c) = p.as_constant() {
        return constant(dag, c);
    }
    Some(dag.poly(&recombine(p)))
}

pub(super) fn mul(dag: &mut Dag, a: S, b: S) -> S {
    let (a, b) = (a?, b?);
    Some(Signed { id: dag.mul(a.id, b.id), negated: a.negated ^ b.negated })
}

pub(super) fn add(dag: &mut Dag, a: S, b: S) -> S {
    match (a, b) {
        (None, x) | (x, None) => x,
        (Some(a), Some(b)) => Some(dag.add_signed(a, b)),
    }
}

pub(super) fn neg(a: S) -> S {
    a.map(|s| Signed { negated: !s.negated, ..s })
}

/// The quantity's constant value if its normal form is known and constant, else `build()`
/// (without closed forms every quantity is built, which is correct if not always minimal).
pub(super) fn exact_or(dag: &mut Dag, normal: Option<&Poly>, build: impl FnOnce(&mut Dag) -> S) -> S {
    match normal.and_then(Poly::as_constant) {
        Some(c) => constant(dag, c),
        None => build(dag),
    }
}

#[derive(Clone, Copy)]
pub struct StagedFrame {
    pub r: [[S; 3]; 3],
    pub p: [S; 3],
}

/// `prev * link`, entry by entry, with `normal` the product's exact normal form if known.
pub(super) fn compose(dag: &mut Dag, prev: &StagedFrame, link: &Frame, normal: Option<&Frame>) -> StagedFrame {
    let mut r: [[S; 3]; 3] = Default::default();
    for a in 0..3 {
        for b in 0..3 {
            r[a][b] = exact_or(dag, normal.map(|f| &f.r[a][b]), |dag| {
                (0..3).fold(None, |acc, k| {
                    let l = small(dag, &link.r[k][b]);
                    let t = mul(dag, prev.r[a][k], l);
                    add(dag, acc, t)
                })
            });
        }
    }
    let mut p: [S; 3] = Default::default();
    for a in 0..3 {
        p[a] = exact_or(dag, normal.map(|f| &f.p[a]), |dag| {
            let offset = rotate(dag, prev, a, &link.p);
            add(dag, prev.p[a], offset)
        });
    }
    StagedFrame { r, p }
}

/// Row `a` of `frame.r * v` for a small constant-structure vector `v`.
pub(super) fn rotate(dag: &mut Dag, frame: &StagedFrame, a: usize, v: &[Poly; 3]) -> S {
    (0..3).fold(None, |acc, k| {
        let x = small(dag, &v[k]);
        let t = mul(dag, frame.r[a][k], x);
        add(dag, acc, t)
    })
}

pub(super) fn from_frame(dag: &mut Dag, f: &Frame) -> StagedFrame {
    let mut r: [[S; 3]; 3] = Default::default();
    let mut p: [S; 3] = Default::default();
    for a in 0..3 {
        for b in 0..3 {
            r[a][b] = small(dag, &f.r[a][b]);
        }
        p[a] = small(dag, &f.p[a]);
    }
    StagedFrame { r, p }
}

/// Every link frame in {B} (index 0 = the base), then the tool.
pub fn frames(dag: &mut Dag, chain: &Chain, exact: Option<&Derived>) -> (Vec<StagedFrame>, StagedFrame) {
    let mut out = vec![from_frame(dag, &chain.base)];
    for (i, link) in chain.links.iter().enumerate() {
        let next = compose(dag, &out[i], link, exact.map(|d| &d.frames_in_base[i + 1]));
        out.push(next);
    }
    let n = chain.links.len();
    let tool = compose(dag, &out[n], &chain.tool_offset, exact.map(|d| &d.pose));
    (out, tool)
}

pub(super) fn resolve(dag: &mut Dag, s: S) -> super::dag::Id {
    match s {
        Some(s) => dag.resolve(s),
        None => dag.lit(Number::ZERO),
    }
}

/// [px, py, pz, r00 .. r22] of the tool in {B}.
pub fn pose(dag: &mut Dag, chain: &Chain, exact: Option<&Derived>) -> Vec<super::dag::Id> {
    let (_, tool) = frames(dag, chain, exact);
    let mut out: Vec<S> = tool.p.to_vec();
    out.extend(tool.r.iter().flatten().copied());
    out.into_iter().map(|s| resolve(dag, s)).collect()
}

/// The base Jacobian, row-major 6 x N.
pub fn jacobian(dag: &mut Dag, robot: &Robot, chain: &Chain, exact: Option<&Derived>) -> Vec<super::dag::Id> {
    base_jacobian(dag, robot, chain, exact).0.into_iter().map(|s| resolve(dag, s)).collect()
}

/// The tool-frame Jacobian, row-major 6 x N: blockdiag(R^T, R^T) of the base one, with R
/// the tool's rotation in {B}.
pub fn jacobian_tool(dag: &mut Dag, robot: &Robot, chain: &Chain, exact: Option<&Derived>) -> Vec<super::dag::Id> {
    let n = robot.dof();
    let (base, tool) = base_jacobian(dag, robot, chain, exact);
    let mut out = vec![None; 6 * n];
    for block in [0, 3] {
        for c in 0..3 {
            for i in 0..n {
                let normal = exact.map(|d| &d.jacobian_tool[block + c][i]);
                out[(block + c) * n + i] = exact_or(dag, normal, |dag| {
                    (0..3).fold(None, |acc, r| {
                        let t = mul(dag, tool.r[r][c], base[(block + r) * n + i]);
                        add(dag, acc, t)
                    })
                });
            }
        }
    }
    out.into_iter().map(|s| resolve(dag, s)).collect()
}

/// The base Jacobian as staged scalars (row-major 6 x N, N the methods' variables), and the
/// tool frame.
fn base_jacobian(dag: &mut Dag, robot: &Robot, chain: &Chain, exact: Option<&Derived>) -> (Vec<S>, StagedFrame) {
    let (columns, tool) = joint_columns(dag, robot, chain, exact);
    (to_variables(dag, robot, columns).into_iter().flatten().collect(), tool)
}

/// Each joint's column of the base Jacobian (6 rows x one column per joint of the chain, which
/// are the variables' columns but for mimic joints), and the tool frame.
pub(super) fn joint_columns(dag: &mut Dag, robot: &Robot, chain: &Chain, exact: Option<&Derived>) -> (Vec<Vec<S>>, StagedFrame) {
    let n = robot.joints.len();
    // The closed forms' columns are the variables'; a joint's own column has one only when
    // they are the same (no mimic joints).
    let column_normal = exact.filter(|_| robot.direct());
    let (frames, tool) = frames(dag, chain, exact);
    // Levers r_k = p_T - o_k for k = N down to 0, accumulated from the tip.
    let lever_normal = |k: usize, a: usize| exact.map(|d| &d.pose.p[a] - &d.frames_in_base[k].p[a]);
    let mut levers: Vec<[S; 3]> = vec![[None, None, None]; n + 1];
    let tip: [S; 3] = std::array::from_fn(|a| {
        let normal = lever_normal(n, a);
        exact_or(dag, normal.as_ref(), |dag| rotate(dag, &frames[n], a, &chain.tool_offset.p))
    });
    levers[n] = tip;
    for k in (0..n).rev() {
        for a in 0..3 {
            let normal = lever_normal(k, a);
            let (next, link_p) = (levers[k + 1][a], &chain.links[k].p);
            levers[k][a] = exact_or(dag, normal.as_ref(), |dag| {
                let segment = rotate(dag, &frames[k], a, link_p);
                add(dag, next, segment)
            });
        }
    }
    let mut m: Vec<Vec<S>> = vec![vec![None; n]; 6];
    for i in 0..n {
        let a = Derived::axis_frame(robot, i);
        let z: [S; 3] = std::array::from_fn(|r| frames[a].r[r][2]);
        let (lin, ang) = whitney(dag, robot, i, &z, &levers[a], |row| column_normal.map(|d| &d.jacobian[row][i]));
        for r in 0..3 {
            m[r][i] = lin[r];
            m[r + 3][i] = ang[r];
        }
    }
    (m, tool)
}

/// Joint i's column [z x r; z] (revolute) or [z; 0] (prismatic) for the axis z and the lever r
/// from the axis to the point, with the joint's sign; `normal(row)` the linear entries' exact
/// normal forms where known.
pub(super) fn whitney<'a>(dag: &mut Dag, robot: &Robot, i: usize, z: &[S; 3], r: &[S; 3], normal: impl Fn(usize) -> Option<&'a Poly>) -> ([S; 3], [S; 3]) {
    let sign = robot.joint_sign(i) < 0;
    match robot.joints[i].kind {
        JointKind::Revolute => {
            let lin = std::array::from_fn(|row| {
                let (j, k) = ((row + 1) % 3, (row + 2) % 3);
                exact_or(dag, normal(row), |dag| {
                    let x = mul(dag, z[j], r[k]);
                    let y = mul(dag, z[k], r[j]);
                    let t = add(dag, x, neg(y));
                    if sign { neg(t) } else { t }
                })
            });
            let ang = z.map(|s| if sign { neg(s) } else { s });
            (lin, ang)
        }
        JointKind::Prismatic => {
            // The variable's coefficient in the d cell (-1 for `-q3 + 0.5`).
            let k = robot.joint_scale(i);
            let lin = std::array::from_fn(|row| {
                exact_or(dag, normal(row), |dag| {
                    let k = constant(dag, k);
                    mul(dag, z[row], k)
                })
            });
            (lin, [None, None, None])
        }
    }
}

/// `kinematics::to_variables` for staged columns.
pub(super) fn to_variables(dag: &mut Dag, robot: &Robot, joints: Vec<Vec<S>>) -> Vec<Vec<S>> {
    if robot.direct() {
        return joints;
    }
    joints
        .into_iter()
        .map(|row| {
            let mut out: Vec<S> = vec![None; robot.dof()];
            for (e, joint) in row.into_iter().zip(&robot.joints) {
                let k = constant(dag, joint.drive.multiplier);
                let term = mul(dag, e, k);
                if let Some(slot) = out.get_mut(joint.drive.variable) {
                    *slot = add(dag, *slot, term);
                }
            }
            out
        })
        .collect()
}
