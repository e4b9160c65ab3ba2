//! DH transforms, forward kinematics and Jacobians of a checked robot, all exact.
//!
//! Frames are numbered as in the DH table: {0} is the table's base, {i} is attached to link
//! i, {T} is the tool. The user's `base:` row, if any, places {0} in the base frame {B}.

use crate::symbolic::budget::{Budget, Spent};
use crate::check::model::{Convention, JointKind};
use crate::lower::model::Robot;
use crate::symbolic::matrix::{det_factored, Factored, Matrix};
use crate::symbolic::frame::{cross, sub3, zero3, Frame, Vec3};
use crate::lower::transform::{fixed_transform, link_transform, steps_transform};
use crate::symbolic::poly::Poly;
use crate::symbolic::number::Number;

/// The chain's pieces, each small: the link transforms and the constant base and tool
/// frames. Always derived, whatever the chain's length; the code generator composes them
/// link by link when the closed forms are too large (see [`Derived::new`]).
pub struct Chain {
    /// The link transforms T_{i-1,i}.
    pub links: Vec<Frame>,
    /// {0} in {B}.
    pub base: Frame,
    /// {T} in {N}.
    pub tool_offset: Frame,
}

impl Chain {
    pub fn new(robot: &Robot) -> Chain {
        let links: Vec<Frame> = match &robot.urdf {
            Some(u) => u.links.iter().map(|s| steps_transform(s)).collect(),
            None => robot.links.iter().map(|l| link_transform(robot.convention, l)).collect(),
        };
        let base = fixed_transform(robot.convention, &robot.base);
        let tool_offset = match &robot.urdf {
            Some(u) => steps_transform(&u.tool),
            None => fixed_transform(robot.convention, &robot.tool),
        };
        Chain { links, base, tool_offset }
    }
}

/// An entry of a closed form longer than this makes the closed forms not worth having: the
/// emitted code is then composed link by link, and the description names the chain's
/// quantities instead of printing pages. The gallery's longest entry (the Panda's tool-frame
/// Jacobian) has 34 terms; a 6-joint arm with odd twists has 89 (its tool Jacobian 135), a
/// 10-joint arm with quarter-turn twists several hundred.
pub const CLOSED_FORM_TERMS: usize = 64;

/// `Err` when a frame has an entry longer than [`CLOSED_FORM_TERMS`].
fn within_size(f: &Frame) -> Result<(), Spent> {
    let longest = f.r.iter().flatten().chain(&f.p).map(Poly::len).max().unwrap_or(0);
    if longest > CLOSED_FORM_TERMS {
        return Err(Spent);
    }
    Ok(())
}

/// Everything derived from the table in closed form, exact and in normal form.
pub struct Derived {
    /// The link transforms T_{i-1,i}.
    pub links: Vec<Frame>,
    /// T_{B,i} for i = 0..=N: each link frame in the base frame, {0} at the user's base.
    pub frames_in_base: Vec<Frame>,
    /// {T} in {N}.
    pub tool_offset: Frame,
    /// {T} in {B}: the pose `forward` returns.
    pub pose: Frame,
    /// 6 x N, rows [vx, vy, vz, wx, wy, wz], in {B}, velocity of {T}'s origin.
    pub jacobian: Matrix,
    /// The same in {T}.
    pub jacobian_tool: Matrix,
    /// dJ/dt of a small arm (at most [`JACOBIAN_DOT_VARIABLES`] variables) for the docs, in
    /// presentation form: sum over the variables v of qd_v dJ/dq_v, the rate qd_v being the
    /// parameter after the robot's own (`Atom::Param(params + v)`).
    pub jacobian_dot: Option<Matrix>,
}

/// The largest arm whose J_dot the docs print in closed form.
pub const JACOBIAN_DOT_VARIABLES: usize = 3;

/// J_dot's closed form for an arm of at most [`JACOBIAN_DOT_VARIABLES`] variables.
pub(crate) fn jacobian_dot(robot: &Robot, jacobian: &Matrix, budget: &Budget) -> Result<Option<Matrix>, Spent> {
    if robot.dof() > JACOBIAN_DOT_VARIABLES {
        return Ok(None);
    }
    let rate = |v: usize| Poly::atom(crate::symbolic::poly::Atom::Param((robot.params.len() + v) as u16));
    let mut out = Vec::new();
    for row in jacobian {
        let mut entries = Vec::new();
        for entry in row {
            let mut dot = Poly::zero();
            for v in 0..robot.dof() {
                budget.spend(4 * entry.len() as u64)?;
                dot = &dot + &budget.product(&rate(v), &variable_derivative(robot, entry, v))?;
            }
            entries.push(crate::symbolic::trig::recombine(&dot));
        }
        out.push(entries);
    }
    Ok(Some(out))
}

impl Derived {
    /// The closed forms, or `Err` when they exceed the budget or [`CLOSED_FORM_TERMS`].
    pub fn new(robot: &Robot, chain: &Chain, budget: &Budget) -> Result<Derived, Spent> {
        let links = chain.links.clone();
        let mut frames = vec![Frame::identity()];
        for l in &links {
            let next = frames.last().unwrap_or(&Frame::identity()).compose_within(l, budget)?;
            within_size(&next)?;
            frames.push(next);
        }
        let (base, tool_offset) = (&chain.base, chain.tool_offset.clone());
        let last = frames.last().cloned().unwrap_or_else(Frame::identity);
        let pose = base.compose_within(&last.compose_within(&tool_offset, budget)?, budget)?;
        within_size(&pose)?;
        let jacobian = base_jacobian(robot, &frames, base, &pose, budget)?;
        let jacobian_tool = tool_jacobian(robot, &links, &tool_offset, budget)?;
        let frames_in_base = frames.iter().map(|f| base.compose_within(f, budget)).collect::<Result<_, _>>()?;
        let jacobian_dot = jacobian_dot(robot, &jacobian, budget)?;
        Ok(Derived { links, frames_in_base, tool_offset, pose, jacobian, jacobian_tool, jacobian_dot })
    }

    /// The frame whose z axis is joint i's axis: {i} (modified) or {i-1} (standard), 0-based i.
    pub fn axis_frame(robot: &Robot, joint: usize) -> usize {
        match robot.convention {
            Convention::Modified | Convention::Urdf => joint + 1,
            Convention::Standard => joint,
        }
    }

    /// T_{k,j} for all k, j in 0..=N, from the link transforms directly (small polynomials,
    /// no inverse products of long ones): `out[k][j]`.
    fn relatives(&self, budget: &Budget) -> Result<Vec<Vec<Frame>>, Spent> {
        let n = self.links.len();
        let mut out = vec![vec![Frame::identity(); n + 1]; n + 1];
        for k in 0..=n {
            for j in k + 1..=n {
                out[k][j] = out[k][j - 1].compose_within(&self.links[j - 1], budget)?;
            }
        }
        for k in 0..=n {
            for j in 0..k {
                out[k][j] = out[j][k].inverse();
            }
        }
        Ok(out)
    }

    /// The 6 x N Jacobian about every point (a frame origin 0..=N, or N+1 for the tool
    /// origin), expressed in every frame {k}: (k, point, J). Each has the base Jacobian's
    /// determinant (both changes have determinant 1), and some are much sparser.
    pub fn jacobians_everywhere(&self, robot: &Robot, budget: &Budget) -> Result<Vec<(usize, usize, Matrix)>, Spent> {
        let n = robot.joints.len();
        let rel = self.relatives(budget)?;
        let mut out = Vec::new();
        for (k, rel_k) in rel.iter().enumerate() {
            let tool = rel_k[n].compose_within(&self.tool_offset, budget)?;
            for point in 0..=n + 1 {
                let p = if point <= n { &rel_k[point].p } else { &tool.p };
                let mut m: Matrix = vec![vec![Poly::zero(); n]; 6];
                for i in 0..n {
                    let axis = &rel_k[Derived::axis_frame(robot, i).min(n)];
                    let z = axis.z_axis();
                    let sign = robot.joint_scale(i);
                    let (lin, ang) = match robot.joints[i].kind {
                        JointKind::Revolute => {
                            let lever = sub3(p, &axis.p);
                            budget.spend(z.iter().chain(&lever).map(|e| e.len() as u64).sum::<u64>().pow(2))?;
                            (cross(&z, &lever), z)
                        }
                        JointKind::Prismatic => (z, zero3()),
                    };
                    for r in 0..3 {
                        m[r][i] = lin[r].scale(sign);
                        m[r + 3][i] = ang[r].scale(sign);
                    }
                }
                out.push((k, point, to_variables(robot, m)));
            }
        }
        Ok(out)
    }

    /// The determinant of the full 6 x 6 Jacobian, computed in the frame and about the point
    /// where the matrix is sparsest (for the PUMA 560: about the wrist centre in {3}, where it
    /// is block-triangular), factored; with the frame and the point.
    pub fn full_determinant(&self, everywhere: &[(usize, usize, Matrix)], budget: &Budget) -> Result<(Factored, usize, usize), Spent> {
        let mut candidates: Vec<(usize, usize, usize, &Matrix)> = everywhere
            .iter()
            .enumerate()
            .map(|(id, (_, _, m))| {
                let zeros = m.iter().flatten().filter(|e| e.is_zero()).count();
                let size: usize = m.iter().flatten().map(Poly::len).sum();
                (zeros, size, id, m)
            })
            .collect();
        candidates.sort_by(|a, b| b.0.cmp(&a.0).then(a.1.cmp(&b.1)).then(a.2.cmp(&b.2)));
        let best_zeros = candidates.first().map(|c| c.0).unwrap_or(0);
        let mut best: Option<(usize, Factored, usize, usize)> = None;
        for (zeros, _, id, m) in candidates.into_iter().take(6) {
            if zeros < best_zeros {
                break;
            }
            let f = det_factored(m, budget)?;
            let cost: usize = f.factors.iter().map(|(p, _)| p.len()).sum();
            if best.as_ref().map(|b| cost < b.0).unwrap_or(true) {
                best = Some((cost, f, everywhere[id].0, everywhere[id].1));
            }
        }
        match best {
            Some((_, f, k, point)) => Ok((f, k, point)),
            None => Ok((det_factored(&self.jacobian, budget)?, 0, self.links.len() + 1)),
        }
    }
}

impl Derived {
    /// The origin of frame `point` (or the tool origin for N+1) in {B}.
    pub fn point_in_base(&self, point: usize) -> Vec3 {
        match self.frames_in_base.get(point) {
            Some(f) => f.p.clone(),
            None => self.pose.p.clone(),
        }
    }
}

/// Whitney's geometric Jacobian in {B}: linear rows by differentiating the tool position,
/// angular rows the joint axes (revolute) or zero (prismatic).
fn base_jacobian(robot: &Robot, frames: &[Frame], base: &Frame, pose: &Frame, budget: &Budget) -> Result<Matrix, Spent> {
    let n = robot.joints.len();
    let mut m: Matrix = vec![vec![Poly::zero(); n]; 6];
    for i in 0..n {
        let revolute = robot.joints[i].kind == JointKind::Revolute;
        let sign = robot.joint_sign(i);
        let rates = if revolute { robot.angle_rates(i) } else { Vec::new() };
        let variable = (!revolute).then_some(crate::symbolic::poly::Atom::Slide(i as u16));
        for r in 0..3 {
            budget.spend(4 * pose.p[r].len() as u64)?;
            m[r][i] = pose.p[r].derivative(variable, &rates);
        }
        if revolute {
            let z = base.compose(&frames[Derived::axis_frame(robot, i)]).z_axis();
            for r in 0..3 {
                m[r + 3][i] = z[r].scale(Number::int(i128::from(sign)));
            }
        }
    }
    Ok(to_variables(robot, m))
}

/// The Jacobian in the tool frame, column by column from the tail of the chain: with
/// T_{a,T} = (R, p) the tool in joint i's axis frame {a}, the column is
/// [R^T (z x p); R^T z] for a revolute joint and [R^T z; 0] for a prismatic one. The tails
/// hold only the joints after i, so these products stay small (forming R_BT^T J from the
/// base Jacobian multiplies the two longest expressions of the chain and cancels most of it).
fn tool_jacobian(robot: &Robot, links: &[Frame], tool: &Frame, budget: &Budget) -> Result<Matrix, Spent> {
    let n = robot.joints.len();
    let mut tails = vec![tool.clone(); links.len() + 1];
    for k in (0..links.len()).rev() {
        tails[k] = links[k].compose_within(&tails[k + 1], budget)?;
    }
    let mut m: Matrix = vec![vec![Poly::zero(); n]; 6];
    for i in 0..n {
        let tail = &tails[Derived::axis_frame(robot, i).min(links.len())];
        let (r, p) = (&tail.r, &tail.p);
        let scale = robot.joint_scale(i);
        for c in 0..3 {
            match robot.joints[i].kind {
                JointKind::Revolute => {
                    // z x p = (-p_y, p_x, 0)
                    let lin = &budget.product(&r[1][c], &p[0])? - &budget.product(&r[0][c], &p[1])?;
                    m[c][i] = lin.scale(scale);
                    m[c + 3][i] = r[2][c].scale(scale);
                }
                JointKind::Prismatic => m[c][i] = r[2][c].scale(scale),
            }
        }
    }
    Ok(to_variables(robot, m))
}

/// d p / d q_v for the methods' variable v: the sum over the joints that v moves of their
/// multipliers times the derivative by the joint (its angle's rates, or its slide).
pub fn variable_derivative(robot: &Robot, p: &Poly, v: usize) -> Poly {
    let mut out = Poly::zero();
    for (i, joint) in robot.joints.iter().enumerate().filter(|(_, j)| j.drive.variable == v) {
        let d = match joint.kind {
            // The angle's own value is an atom where expressions use it outside a sine.
            JointKind::Revolute => p.derivative(Some(crate::symbolic::poly::Atom::Slide(i as u16)), &robot.angle_rates(i)),
            JointKind::Prismatic => p.derivative(Some(crate::symbolic::poly::Atom::Slide(i as u16)), &[]),
        };
        out = &out + &d.scale(joint.drive.multiplier);
    }
    out
}

/// The columns of the joints (one per link frame) -> the columns of the methods' variables:
/// by the chain rule, a variable's column is the sum of its joints' columns, each times its
/// drive's multiplier (a mimic joint's column adds to its leader's).
pub fn to_variables(robot: &Robot, joints: Matrix) -> Matrix {
    if robot.direct() {
        return joints;
    }
    joints
        .iter()
        .map(|row| {
            let mut out = vec![Poly::zero(); robot.dof()];
            for (e, joint) in row.iter().zip(&robot.joints) {
                let v = joint.drive.variable;
                if let Some(slot) = out.get_mut(v) {
                    *slot = &*slot + &e.scale(joint.drive.multiplier);
                }
            }
            out
        })
        .collect()
}
