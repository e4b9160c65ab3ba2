//! A tree's methods as arenas: every link frame composed once from its parent's (so that
//! the frames share their prefixes and each joint's sine and cosine), each frame's Jacobian
//! by Whitney's columns [z_k x (p - o_k); z_k] over the joints of its path, and the mass
//! properties from the subtree sums S_k = sum over the links i below joint k of m_i p_i:
//! the CoM Jacobian's column k is z_k x (S_k - M_k o_k) / M and the gravity torque
//! tau_k = -g . (z_k x (S_k - M_k o_k)), which is -sum_i J_i^T m_i g, in one pass each.
//!
//! A floating base is six more variables before the joints: the base's linear and angular
//! velocity in its own frame. Their columns are Whitney's too, for "joints" along and about
//! the base's axes R e_j through its origin: [R e_j; 0] and [R e_j x (p - p_base); R e_j].
//! The base's pose is input 0 ([r00, r01, .., r22, px, py, pz]), gravity input 1.
//!
//! With a floating base each method is built two ways, and the cheaper is kept: composing the
//! frames from the base's pose (everything in the world at once), or in the base's frame,
//! where the constant transforms fold into sparse products, rotating only the results into
//! the world (the gravity torques need no rotation of their columns at all: g . (R w) is
//! (R^T g) . w).

use super::dag::{Dag, Id, Node, Signed};
use super::staged::{add, compose, constant, from_frame, mul, neg, resolve, rotate, StagedFrame, S};
use super::Formula;
use crate::check::model::JointKind;
use crate::derive::tree::TreeModel;
use crate::symbolic::frame::Frame;
use crate::symbolic::number::Number;
use crate::symbolic::poly::TrigFn;

/// Every method of a tree.
pub struct TreeFormulas {
    /// [px, py, pz, r00 .. r22] of every frame, in `tips:` order.
    pub frame_poses: Option<Formula>,
    /// Every frame's Jacobian, row-major 6 x V each.
    pub frame_jacobians: Option<Formula>,
    /// Each frame's pose and Jacobian on its own.
    pub forward: Vec<Formula>,
    pub jacobian: Vec<Formula>,
    /// Each frame's pose and its Jacobian's joint columns (row-major 6 x DOF) in one arena:
    /// what `inverse_kinematics_<frame>` evaluates on every iteration, each sine, cosine and
    /// link frame once for both.
    pub pose_and_joint_columns: Vec<Formula>,
    pub center_of_mass: Option<Formula>,
    /// Row-major 3 x V.
    pub com_jacobian: Option<Formula>,
    pub gravity_torques: Option<Formula>,
}

const BASE_POSE: u16 = 0;
const GRAVITY: u16 = 1;

/// One arena and the link frames A_i composed into it.
struct Builder<'m> {
    model: &'m TreeModel<'m>,
    dag: Dag,
    /// The floating base's pose (the input).
    base: Option<StagedFrame>,
    /// Whether the frames are composed from the base's pose (in the world) rather than from
    /// the identity (in the base's frame).
    in_world: bool,
    /// A_i of every link.
    frames: Vec<StagedFrame>,
}

fn signed(id: Id) -> S {
    Some(Signed { id, negated: false })
}

fn sub(dag: &mut Dag, a: S, b: S) -> S {
    add(dag, a, neg(b))
}

fn cross(dag: &mut Dag, a: &[S; 3], b: &[S; 3]) -> [S; 3] {
    std::array::from_fn(|r| {
        let (j, k) = ((r + 1) % 3, (r + 2) % 3);
        let x = mul(dag, a[j], b[k]);
        let y = mul(dag, a[k], b[j]);
        sub(dag, x, y)
    })
}

/// x k, folded into one literal when x is one.
fn times(dag: &mut Dag, x: S, k: f64) -> S {
    let k = Number::approx(k, 0.0);
    match x {
        Some(Signed { id, negated }) => match dag.nodes[id] {
            Node::Lit(v) => constant(dag, if negated { -(v * k) } else { v * k }),
            _ => {
                let c = constant(dag, k);
                mul(dag, x, c)
            }
        },
        None => None,
    }
}

/// Row `a` of `f.r v` for a staged vector `v`.
fn rotate_staged(dag: &mut Dag, f: &StagedFrame, a: usize, v: &[S; 3]) -> S {
    (0..3).fold(None, |acc, k| {
        let t = mul(dag, f.r[a][k], v[k]);
        add(dag, acc, t)
    })
}

fn scale(dag: &mut Dag, v: &[S; 3], k: f64) -> [S; 3] {
    let k = constant(dag, Number::approx(k, 0.0));
    v.map(|x| mul(dag, x, k))
}

impl<'m> Builder<'m> {
    /// The link frames, composed in the world (`in_world`, a floating base only) or in the
    /// base's frame.
    fn new(model: &'m TreeModel<'m>, in_world: bool) -> Builder<'m> {
        let mut dag = Dag::default();
        let base = model.tree.floating.then(|| {
            let input = |dag: &mut Dag, i: u16| signed(dag.add_node(Node::Input(BASE_POSE, i)));
            let r = std::array::from_fn(|a| std::array::from_fn(|b| input(&mut dag, (3 * a + b) as u16)));
            let p = std::array::from_fn(|a| input(&mut dag, 9 + a as u16));
            StagedFrame { r, p }
        });
        let in_world = in_world && base.is_some();
        let root = match base {
            Some(b) if in_world => b,
            _ => from_frame(&mut dag, &Frame::identity()),
        };
        let mut frames: Vec<StagedFrame> = Vec::with_capacity(model.tree.links.len());
        for link in &model.tree.links {
            let parent = link.parent.and_then(|p| frames.get(p)).copied().unwrap_or(root);
            let placed = compose(&mut dag, &parent, &link.fixed, None);
            // A DH table's link transform holds its joint's motion already.
            let moved = match link.joint {
                Some(j) if model.tree.composed.is_none() => motion(&mut dag, model, j, placed),
                _ => placed,
            };
            frames.push(moved);
        }
        Builder { model, dag, base, in_world, frames }
    }

    /// The frame whose z axis is link `k`'s joint axis (through its origin): the link's own,
    /// or with a standard DH table its parent's.
    fn axis_frame(&self, k: usize) -> StagedFrame {
        let parent = self.model.tree.links[k].parent.unwrap_or(k);
        match self.model.tree.composed {
            Some(crate::check::model::Convention::Standard) => self.frames[parent],
            _ => self.frames[k],
        }
    }

    /// The rotation that takes the composed frames' vectors into the world: the base's, when
    /// they were composed in its frame.
    fn outer(&self) -> Option<StagedFrame> {
        self.base.filter(|_| !self.in_world)
    }

    /// R v for the outer rotation (or v).
    fn rotated(&mut self, v: &[S; 3]) -> [S; 3] {
        let Some(b) = self.outer() else { return *v };
        std::array::from_fn(|a| (0..3).fold(None, |acc, k| {
            let t = mul(&mut self.dag, b.r[a][k], v[k]);
            add(&mut self.dag, acc, t)
        }))
    }

    /// p_base + R p for the outer pose (or p).
    fn placed(&mut self, p: &[S; 3]) -> [S; 3] {
        let Some(b) = self.outer() else { return *p };
        let r = self.rotated(p);
        std::array::from_fn(|a| add(&mut self.dag, b.p[a], r[a]))
    }

    /// Frame `k`'s URDF link frame F = A U.
    fn link_frame(&mut self, link: usize) -> StagedFrame {
        let unturn = &self.model.tree.links[link].unturn;
        compose(&mut self.dag, &self.frames[link], unturn, None)
    }

    /// [px, py, pz, r00 .. r22] of frame `tip`, in the world.
    fn pose(&mut self, tip: usize) -> Vec<S> {
        let link = self.model.tree.tips[tip].1;
        let f = self.link_frame(link);
        let mut out = self.placed(&f.p).to_vec();
        let columns: [[S; 3]; 3] = std::array::from_fn(|c| {
            let column = std::array::from_fn(|a| f.r[a][c]);
            self.rotated(&column)
        });
        out.extend((0..3).flat_map(|a| (0..3).map(move |c| columns[c][a])));
        out
    }

    /// The 6 x V Jacobian (row-major) of the point `x` (in the frames' coordinates) moved by
    /// the joints of `path`, in the world.
    fn point_jacobian(&mut self, x: &[S; 3], path: &[usize]) -> Vec<S> {
        let v = self.model.columns();
        let mut cols: Vec<[S; 6]> = vec![[None; 6]; v];
        if let Some(base) = self.base {
            // The lever from the base's origin: x - p_base in the world, or x itself (in the
            // base's frame), where e_j x x is x's components moved, and R (e_j x x) its column.
            let lever: [S; 3] = if self.in_world { std::array::from_fn(|a| sub(&mut self.dag, x[a], base.p[a])) } else { *x };
            for j in 0..3 {
                let axis: [S; 3] = std::array::from_fn(|a| base.r[a][j]);
                let lin = if self.in_world {
                    cross(&mut self.dag, &axis, &lever)
                } else {
                    let e: [S; 3] = std::array::from_fn(|a| constant(&mut self.dag, Number::int(i128::from(a == j))));
                    let local = cross(&mut self.dag, &e, &lever);
                    self.rotated(&local)
                };
                cols[j] = [axis[0], axis[1], axis[2], None, None, None];
                cols[3 + j] = [lin[0], lin[1], lin[2], axis[0], axis[1], axis[2]];
            }
        }
        for &k in path {
            let Some(j) = self.model.tree.links[k].joint else { continue };
            let f = self.axis_frame(k);
            let z: [S; 3] = std::array::from_fn(|a| f.r[a][2]);
            let (lin, ang) = match self.model.robot.joints[j].kind {
                JointKind::Revolute => {
                    let lever = std::array::from_fn(|a| sub(&mut self.dag, x[a], f.p[a]));
                    (cross(&mut self.dag, &z, &lever), z)
                }
                JointKind::Prismatic => (z, [None; 3]),
            };
            let (lin, ang) = (self.rotated(&lin), self.rotated(&ang));
            let col = [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]];
            self.add_column(&mut cols, j, &col);
        }
        (0..6).flat_map(|r| cols.iter().map(move |c| c[r])).collect()
    }

    /// Adds joint `j`'s column to its variable's, times a mimic joint's multiplier (and a DH
    /// joint's sign, -1 for a `-q` cell).
    fn add_column<const R: usize>(&mut self, cols: &mut [[S; R]], j: usize, col: &[S; R]) {
        let drive = self.model.robot.joints[j].drive;
        let k = constant(&mut self.dag, drive.multiplier * self.model.robot.joint_scale(j));
        let at = self.model.column(drive.variable);
        let Some(slot) = cols.get_mut(at) else { return };
        for r in 0..R {
            let term = mul(&mut self.dag, col[r], k);
            slot[r] = add(&mut self.dag, slot[r], term);
        }
    }

    /// Frame `tip`'s Jacobian, row-major 6 x V.
    fn jacobian(&mut self, tip: usize) -> Vec<S> {
        let link = self.model.tree.tips[tip].1;
        let f = self.link_frame(link);
        let path = self.model.paths[tip].clone();
        self.point_jacobian(&f.p, &path)
    }

    /// S_i = sum of m_j p_j over link i and every link below it (`None` where massless).
    fn moments(&mut self) -> Vec<[S; 3]> {
        let links = &self.model.tree.links;
        let mut out: Vec<[S; 3]> = vec![[None; 3]; links.len()];
        for i in (0..links.len()).rev() {
            if links[i].mass > 0.0 {
                // m (p + R c) as m p + R (m c): the product m c is a constant.
                let f = self.frames[i];
                let m = Number::approx(links[i].mass, 0.0);
                let mc = links[i].com.map(|c| crate::symbolic::poly::Poly::constant(m * c));
                let mp = scale(&mut self.dag, &f.p, links[i].mass);
                for a in 0..3 {
                    let offset = rotate(&mut self.dag, &f, a, &mc);
                    let point = add(&mut self.dag, mp[a], offset);
                    out[i][a] = add(&mut self.dag, out[i][a], point);
                }
            }
            if let Some(p) = links[i].parent {
                let below = out[i];
                for a in 0..3 {
                    out[p][a] = add(&mut self.dag, out[p][a], below[a]);
                }
            }
        }
        out
    }

    /// M J_com, column by column (3 rows each): z_k x (S_k - M_k o_k) for a revolute joint,
    /// M_k z_k for a prismatic one, and the base's columns. In the frames' coordinates
    /// (`rotate` false, composed in the base's frame: then the base's columns are M e_j and
    /// e_j x S_base) or in the world.
    fn weighted_columns(&mut self, rotate: bool) -> Vec<[S; 3]> {
        let moments = self.moments();
        let mut cols: Vec<[S; 3]> = vec![[None; 3]; self.model.columns()];
        let total = self.model.total_mass;
        if let Some(base) = self.base {
            for j in 0..3 {
                let e: [S; 3] = std::array::from_fn(|a| constant(&mut self.dag, Number::int(i128::from(a == j))));
                if self.in_world {
                    let m_p = scale(&mut self.dag, &base.p, total);
                    let w: [S; 3] = std::array::from_fn(|a| sub(&mut self.dag, moments[0][a], m_p[a]));
                    let axis: [S; 3] = std::array::from_fn(|a| base.r[a][j]);
                    cols[j] = scale(&mut self.dag, &axis, total);
                    cols[3 + j] = cross(&mut self.dag, &axis, &w);
                } else {
                    cols[j] = scale(&mut self.dag, &e, total);
                    cols[3 + j] = cross(&mut self.dag, &e, &moments[0]);
                }
            }
        }
        for (k, link) in self.model.tree.links.iter().enumerate() {
            let (Some(j), mass) = (link.joint, self.model.subtree_mass[k]) else { continue };
            if mass == 0.0 {
                continue;
            }
            let f = self.axis_frame(k);
            let z: [S; 3] = std::array::from_fn(|a| f.r[a][2]);
            let col = match self.model.robot.joints[j].kind {
                JointKind::Revolute => {
                    let m_o = scale(&mut self.dag, &f.p, mass);
                    let w: [S; 3] = std::array::from_fn(|a| sub(&mut self.dag, moments[k][a], m_o[a]));
                    cross(&mut self.dag, &z, &w)
                }
                JointKind::Prismatic => scale(&mut self.dag, &z, mass),
            };
            self.add_column(&mut cols, j, &col);
        }
        if rotate && !self.in_world && self.base.is_some() {
            cols = cols.iter().map(|c| self.rotated(c)).collect();
        }
        cols
    }

    /// The gravity torques by a recursion in each link's own frame, where a joint's axis is
    /// the constant z: gravity carried down, g_i = R_i^T g_parent (R_i the link's rotation in
    /// its parent: a constant turn and Rz(q), 4 multiplications for the latter), and the
    /// subtree moments carried up, S_i = m_i c_i + sum over the children of R_c S_c + M_c p_c
    /// (about the link's origin, in its frame; M_c p_c is a constant). A revolute joint's
    /// torque is then -g . (z x S) = g_x S_y - g_y S_x, a prismatic one's -M g_z; with a
    /// floating base the base's wrench is -M g_b and -(S_b x g_b), g_b = R^T g.
    fn gravity_local(&mut self) -> Vec<S> {
        let links = &self.model.tree.links;
        let n = links.len();
        let relative = self.relative_frames();
        let world: [S; 3] = std::array::from_fn(|a| signed(self.dag.add_node(Node::Input(GRAVITY, a as u16))));
        let mut g: Vec<[S; 3]> = vec![[None; 3]; n];
        for i in 0..n {
            let above = match links[i].parent {
                Some(p) => g[p],
                None => match self.base {
                    // R^T g: the world's gravity in the base's frame.
                    Some(b) => std::array::from_fn(|a| (0..3).fold(None, |acc, k| {
                        let t = mul(&mut self.dag, b.r[k][a], world[k]);
                        add(&mut self.dag, acc, t)
                    })),
                    None => world,
                },
            };
            let r = relative[i];
            g[i] = std::array::from_fn(|a| (0..3).fold(None, |acc, k| {
                let t = mul(&mut self.dag, r.r[k][a], above[k]);
                add(&mut self.dag, acc, t)
            }));
        }
        let (moments, shares) = self.local_moments(&relative, 1.0);
        let mut cols: Vec<[S; 1]> = vec![[None]; self.model.columns()];
        if self.base.is_some() {
            let (gb, sb, total) = (g[0], moments[0], self.model.total_mass);
            for j in 0..3 {
                cols[j] = [neg(times(&mut self.dag, gb[j], total))];
                let (u, v) = ((j + 1) % 3, (j + 2) % 3);
                // -(S x g)_j = -(S_u g_v - S_v g_u)
                let x = mul(&mut self.dag, sb[u], gb[v]);
                let y = mul(&mut self.dag, sb[v], gb[u]);
                cols[3 + j] = [sub(&mut self.dag, y, x)];
            }
        }
        for (k, link) in links.iter().enumerate() {
            let (Some(j), mass) = (link.joint, self.model.subtree_mass[k]) else { continue };
            if mass == 0.0 {
                continue;
            }
            let standard = self.model.tree.composed == Some(crate::check::model::Convention::Standard);
            let (w, gk) = match link.parent {
                Some(p) if standard => (shares[k], g[p]),
                _ => (moments[k], g[k]),
            };
            let tau = match self.model.robot.joints[j].kind {
                JointKind::Revolute => {
                    let x = mul(&mut self.dag, gk[0], w[1]);
                    let y = mul(&mut self.dag, gk[1], w[0]);
                    sub(&mut self.dag, x, y)
                }
                JointKind::Prismatic => neg(times(&mut self.dag, gk[2], mass)),
            };
            self.add_column(&mut cols, j, &[tau]);
        }
        cols.into_iter().map(|c| c[0]).collect()
    }

    /// Each link's transform in its parent's frame (its joint's motion included).
    fn relative_frames(&mut self) -> Vec<StagedFrame> {
        let identity = from_frame(&mut self.dag, &Frame::identity());
        let mut out = Vec::with_capacity(self.model.tree.links.len());
        for l in &self.model.tree.links {
            let placed = compose(&mut self.dag, &identity, &l.fixed, None);
            out.push(match l.joint {
                Some(j) if self.model.tree.composed.is_none() => motion(&mut self.dag, self.model, j, placed),
                _ => placed,
            });
        }
        out
    }

    /// The subtree moments about each link's origin, in its frame, with every mass times
    /// `weight`, and each link's share of its parent's (what a standard DH joint, whose axis
    /// is its parent's z, needs): S_i = m_i c_i + sum over the children of R_c S_c + M_c p_c.
    fn local_moments(&mut self, relative: &[StagedFrame], weight: f64) -> (Vec<[S; 3]>, Vec<[S; 3]>) {
        let links = &self.model.tree.links;
        let n = links.len();
        let mut moments: Vec<[S; 3]> = vec![[None; 3]; n];
        let mut shares: Vec<[S; 3]> = vec![[None; 3]; n];
        for i in (0..n).rev() {
            if links[i].mass > 0.0 {
                let m = Number::approx(links[i].mass * weight, 0.0);
                for a in 0..3 {
                    let mc = constant(&mut self.dag, m * links[i].com[a]);
                    moments[i][a] = add(&mut self.dag, moments[i][a], mc);
                }
            }
            let mass = self.model.subtree_mass[i] * weight;
            if let (Some(p), true) = (links[i].parent, mass > 0.0) {
                let r = relative[i];
                let share: [S; 3] = std::array::from_fn(|a| {
                    let rotated = rotate_staged(&mut self.dag, &r, a, &moments[i]);
                    let mp = times(&mut self.dag, r.p[a], mass);
                    add(&mut self.dag, rotated, mp)
                });
                shares[i] = share;
                for a in 0..3 {
                    moments[p][a] = add(&mut self.dag, moments[p][a], share[a]);
                }
            }
        }
        (moments, shares)
    }

    /// The centre of mass and its Jacobian from the moments in the links' own frames: c is
    /// p_base + R S_base / M, and joint k's column R_k (z x S_k) / M, with R_k the joint
    /// frame's rotation (composed without the positions, which this needs nowhere).
    fn com_local(&mut self, jacobian: bool) -> Vec<S> {
        let links = &self.model.tree.links;
        let relative = self.relative_frames();
        let (moments, shares) = self.local_moments(&relative, 1.0 / self.model.total_mass);
        let root = match self.base {
            Some(b) => b,
            None => from_frame(&mut self.dag, &Frame::identity()),
        };
        let s_root = moments[0];
        if !jacobian {
            return std::array::from_fn::<S, 3, _>(|a| {
                let r = rotate_staged(&mut self.dag, &root, a, &s_root);
                add(&mut self.dag, root.p[a], r)
            })
            .to_vec();
        }
        let rotations = self.rotations(&relative, &root.r);
        let mut cols: Vec<[S; 3]> = vec![[None; 3]; self.model.columns()];
        if self.base.is_some() {
            for j in 0..3 {
                let axis: [S; 3] = std::array::from_fn(|a| root.r[a][j]);
                let e: [S; 3] = std::array::from_fn(|a| constant(&mut self.dag, Number::int(i128::from(a == j))));
                let local = cross(&mut self.dag, &e, &s_root);
                cols[j] = axis;
                cols[3 + j] = std::array::from_fn(|a| rotate_staged(&mut self.dag, &root, a, &local));
            }
        }
        let standard = self.model.tree.composed == Some(crate::check::model::Convention::Standard);
        for (k, link) in links.iter().enumerate() {
            let (Some(j), mass) = (link.joint, self.model.subtree_mass[k]) else { continue };
            if mass == 0.0 {
                continue;
            }
            let (w, r) = match link.parent {
                Some(p) if standard => (shares[k], rotations[p]),
                _ => (moments[k], rotations[k]),
            };
            let col: [S; 3] = match self.model.robot.joints[j].kind {
                // R (z x w) = w_x R e_y - w_y R e_x
                JointKind::Revolute => std::array::from_fn(|a| {
                    let x = mul(&mut self.dag, r[a][1], w[0]);
                    let y = mul(&mut self.dag, r[a][0], w[1]);
                    sub(&mut self.dag, x, y)
                }),
                JointKind::Prismatic => std::array::from_fn(|a| times(&mut self.dag, r[a][2], mass / self.model.total_mass)),
            };
            self.add_column(&mut cols, j, &col);
        }
        (0..3).flat_map(|r| cols.iter().map(move |c| c[r])).collect()
    }

    /// Every link frame's rotation in the world (from `root`), composed without positions.
    fn rotations(&mut self, relative: &[StagedFrame], root: &[[S; 3]; 3]) -> Vec<[[S; 3]; 3]> {
        let mut out: Vec<[[S; 3]; 3]> = Vec::with_capacity(relative.len());
        for (i, l) in self.model.tree.links.iter().enumerate() {
            let above = l.parent.map_or(*root, |p| out[p]);
            let r = relative[i].r;
            out.push(std::array::from_fn(|a| std::array::from_fn(|b| (0..3).fold(None, |acc, k| {
                let t = mul(&mut self.dag, above[a][k], r[k][b]);
                add(&mut self.dag, acc, t)
            }))));
        }
        out
    }

    /// Frame `tip`'s Jacobian (row-major 6 x V) from levers carried up its path in the links'
    /// own frames, r_parent = p_i + R_i r_i from the frame's origin, so that joint k's column is
    /// [R_k (z x r_k); R_k z] and no link's position in the world is needed.
    fn jacobian_local(&mut self, tip: usize, relative: &[StagedFrame], rotations: &[[[S; 3]; 3]]) -> Vec<S> {
        let links = &self.model.tree.links;
        let link = self.model.tree.tips[tip].1;
        let standard = self.model.tree.composed == Some(crate::check::model::Convention::Standard);
        let mut cols: Vec<[S; 6]> = vec![[None; 6]; self.model.columns()];
        // The frame's origin in link `at`'s frame.
        let mut lever: [S; 3] = std::array::from_fn(|a| super::staged::small(&mut self.dag, &links[link].unturn.p[a]));
        let mut at = link;
        loop {
            let above = links[at].parent;
            let lever_above: Option<[S; 3]> = above.map(|_| {
                let r = relative[at];
                std::array::from_fn(|a| {
                    let rotated = rotate_staged(&mut self.dag, &r, a, &lever);
                    add(&mut self.dag, r.p[a], rotated)
                })
            });
            if let Some(j) = links[at].joint {
                let (r, w) = match (above, lever_above) {
                    (Some(p), Some(l)) if standard => (rotations[p], l),
                    _ => (rotations[at], lever),
                };
                let col: [S; 6] = match self.model.robot.joints[j].kind {
                    JointKind::Revolute => {
                        let lin: [S; 3] = std::array::from_fn(|a| {
                            let x = mul(&mut self.dag, r[a][1], w[0]);
                            let y = mul(&mut self.dag, r[a][0], w[1]);
                            sub(&mut self.dag, x, y)
                        });
                        [lin[0], lin[1], lin[2], r[0][2], r[1][2], r[2][2]]
                    }
                    JointKind::Prismatic => [r[0][2], r[1][2], r[2][2], None, None, None],
                };
                self.add_column(&mut cols, j, &col);
            }
            match (above, lever_above) {
                (Some(p), Some(l)) => {
                    at = p;
                    lever = l;
                }
                _ => break,
            }
        }
        if let Some(base) = self.base {
            for j in 0..3 {
                let axis: [S; 3] = std::array::from_fn(|a| base.r[a][j]);
                let e: [S; 3] = std::array::from_fn(|a| constant(&mut self.dag, Number::int(i128::from(a == j))));
                let local = cross(&mut self.dag, &e, &lever);
                let lin: [S; 3] = std::array::from_fn(|a| rotate_staged(&mut self.dag, &base, a, &local));
                cols[j] = [axis[0], axis[1], axis[2], None, None, None];
                cols[3 + j] = [lin[0], lin[1], lin[2], axis[0], axis[1], axis[2]];
            }
        }
        (0..6).flat_map(|r| cols.iter().map(move |c| c[r])).collect()
    }

    /// `jacobian_local` of each of `tips`, sharing the rotations.
    fn jacobians_local(&mut self, tips: &[usize]) -> Vec<S> {
        let relative = self.relative_frames();
        let root = match self.base {
            Some(b) => b.r,
            None => from_frame(&mut self.dag, &Frame::identity()).r,
        };
        let rotations = self.rotations(&relative, &root);
        tips.iter().flat_map(|&t| self.jacobian_local(t, &relative, &rotations)).collect()
    }

    fn formula(mut self, outputs: Vec<S>) -> Formula {
        let roots = outputs.into_iter().map(|s| resolve(&mut self.dag, s)).collect();
        Formula::new(self.dag, roots)
    }
}

/// A joint's motion after its placed frame: Rz(q) (the sine and cosine of its angle) or Tz(q).
fn motion(dag: &mut Dag, model: &TreeModel, joint: usize, f: StagedFrame) -> StagedFrame {
    let robot = model.robot;
    match robot.joints[joint].kind {
        JointKind::Revolute => {
            let Some(b) = robot.joint_angle(joint) else { return f };
            let s = signed(dag.add_node(Node::Trig(b as u16, TrigFn::Sin)));
            let c = signed(dag.add_node(Node::Trig(b as u16, TrigFn::Cos)));
            let mut r = f.r;
            for a in 0..3 {
                let (x, y) = (f.r[a][0], f.r[a][1]);
                let (xc, ys) = (mul(dag, x, c), mul(dag, y, s));
                let (xs, yc) = (mul(dag, x, s), mul(dag, y, c));
                r[a][0] = add(dag, xc, ys);
                r[a][1] = sub(dag, yc, xs);
            }
            StagedFrame { r, p: f.p }
        }
        JointKind::Prismatic => {
            let q = signed(dag.add_node(Node::Joint(joint as u16)));
            let p = std::array::from_fn(|a| {
                let t = mul(dag, f.r[a][2], q);
                add(dag, f.p[a], t)
            });
            StagedFrame { r: f.r, p }
        }
    }
}

/// The cheaper of a method built in the world and in the base's frame (the same without a
/// floating base), with its negations folded where that is cheaper.
fn cheaper(model: &TreeModel, build: &dyn Fn(&mut Builder) -> Vec<S>) -> Formula {
    let variant = |in_world: bool| {
        let mut b = Builder::new(model, in_world);
        let outputs = build(&mut b);
        b.formula(outputs).with_free_negations()
    };
    let cost = |f: &Formula| f.dag.count_ops(&f.dag.reachable(&f.roots())).total();
    let local = variant(false);
    if !model.tree.floating {
        return local;
    }
    let world = variant(true);
    if cost(&world) < cost(&local) { world } else { local }
}

/// A method by the recursions in the links' own frames.
fn local(model: &TreeModel, build: &dyn Fn(&mut Builder) -> Vec<S>) -> Formula {
    let mut b = Builder::new(model, false);
    let outputs = build(&mut b);
    b.formula(outputs).with_free_negations()
}

/// The one with fewer operations.
fn cheapest(a: Formula, b: Formula) -> Formula {
    let cost = |f: &Formula| f.dag.count_ops(&f.dag.reachable(&f.roots())).total();
    if cost(&b) < cost(&a) { b } else { a }
}

/// The tree's formulas.
pub fn formulas(model: &TreeModel) -> TreeFormulas {
    let wanted = model.tree.outputs;
    let frames = model.tree.tips.len();
    let mass = model.total_mass > 0.0;
    TreeFormulas {
        frame_poses: wanted.frame_poses.then(|| cheaper(model, &|b| (0..frames).flat_map(|t| b.pose(t)).collect())),
        frame_jacobians: wanted.frame_jacobians.then(|| {
            let all: Vec<usize> = (0..frames).collect();
            cheapest(cheaper(model, &|b| (0..frames).flat_map(|t| b.jacobian(t)).collect()), local(model, &|b| b.jacobians_local(&all)))
        }),
        forward: (0..frames).map(|t| cheaper(model, &|b| b.pose(t))).collect(),
        jacobian: (0..frames).map(|t| cheapest(cheaper(model, &|b| b.jacobian(t)), local(model, &|b| b.jacobians_local(&[t])))).collect(),
        pose_and_joint_columns: (0..frames).map(|t| cheaper(model, &|b| pose_and_joint_columns(b, t))).collect(),
        center_of_mass: (wanted.center_of_mass && mass).then(|| cheapest(cheaper(model, &center_of_mass), local(model, &|b| b.com_local(false)))),
        com_jacobian: (wanted.com_jacobian && mass).then(|| cheapest(cheaper(model, &com_jacobian), local(model, &|b| b.com_local(true)))),
        gravity_torques: (wanted.gravity_torques && mass).then(|| cheapest(cheaper(model, &gravity_torques), local(model, &|b| b.gravity_local()))),
    }
}

/// Frame `t`'s pose, then its Jacobian without the floating base's six columns.
fn pose_and_joint_columns(b: &mut Builder, t: usize) -> Vec<S> {
    let mut out = b.pose(t);
    let jacobian = b.jacobian(t);
    let (columns, first) = (jacobian.len() / 6, if b.model.tree.floating { 6 } else { 0 });
    out.extend(jacobian.chunks(columns).flat_map(|row| row[first..].iter().copied()));
    out
}

fn center_of_mass(b: &mut Builder) -> Vec<S> {
    let moments = b.moments();
    let c = scale(&mut b.dag, &moments[0], 1.0 / b.model.total_mass);
    b.placed(&c).to_vec()
}

fn com_jacobian(b: &mut Builder) -> Vec<S> {
    let cols = b.weighted_columns(true);
    let cols: Vec<[S; 3]> = cols.iter().map(|c| scale(&mut b.dag, c, 1.0 / b.model.total_mass)).collect();
    (0..3).flat_map(|r| cols.iter().map(move |c| c[r])).collect()
}

/// -g . w for each weighted column w, with g in the columns' frame (R^T g when they are in
/// the base's frame).
fn gravity_torques(b: &mut Builder) -> Vec<S> {
    let cols = b.weighted_columns(false);
    let world: [S; 3] = std::array::from_fn(|a| signed(b.dag.add_node(Node::Input(GRAVITY, a as u16))));
    let g: [S; 3] = match b.outer() {
        None => world,
        Some(base) => std::array::from_fn(|a| (0..3).fold(None, |acc, k| {
            let t = mul(&mut b.dag, base.r[k][a], world[k]);
            add(&mut b.dag, acc, t)
        })),
    };
    cols.iter()
        .map(|c| {
            let dot = (0..3).fold(None, |acc, a| {
                let t = mul(&mut b.dag, g[a], c[a]);
                add(&mut b.dag, acc, t)
            });
            neg(dot)
        })
        .collect()
}
