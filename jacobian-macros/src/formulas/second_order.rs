//! Beyond first order: the Jacobian's Hessian and time derivative, and every link frame's
//! pose and Jacobian, as arithmetic on the Jacobian's own columns.
//!
//! With J_k = [v_k; w_k] joint k's column (w_k its axis for a revolute joint, 0 for a
//! prismatic one), the Hessian dJ_k/dq_a is, for the geometric Jacobian in {B}:
//! - a <= k: [w_a x v_k; w_a x w_k] (joint a turns axis k and the lever to the tip alike);
//! - a > k: [w_k x v_a; 0] (joint a moves only the tip), which is entry [k][a]'s linear part:
//!   the linear rows are symmetric in (a, k) and are built once (the arena shares them).
//!
//! So J_dot = sum_a qd_a dJ/dq_a needs no second derivative: with W_k = sum_{a<=k} qd_a w_a
//! (prefix sums) and V_k = sum_{a>k} qd_a v_a (suffix sums), column k of J_dot is
//! [W_k x v_k + w_k x V_k; W_{k-1} x w_k], O(N) cross products on top of the Jacobian.
//! Everything is computed per joint of the chain and then gathered into the methods'
//! variables by the chain rule (mimic joints, `kinematics::to_variables`).

use super::dag::{Dag, Id, Node, Signed};
use super::staged::{self, add, constant, mul, neg, resolve, S};
use super::Formula;
use crate::derive::Model;
use crate::derive::kinematics::Derived;
use crate::symbolic::number::Number;

type V3 = [S; 3];

fn cross(dag: &mut Dag, a: &V3, b: &V3) -> V3 {
    std::array::from_fn(|i| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let x = mul(dag, a[j], b[k]);
        let y = mul(dag, a[k], b[j]);
        add(dag, x, neg(y))
    })
}

fn plus(dag: &mut Dag, a: &V3, b: &V3) -> V3 {
    std::array::from_fn(|i| add(dag, a[i], b[i]))
}

fn times(dag: &mut Dag, a: &V3, k: S) -> V3 {
    std::array::from_fn(|i| mul(dag, a[i], k))
}

/// A joint's column: (linear, angular).
type Column = (V3, V3);

/// A method's input vector entry `input[i]` (`qd`).
fn input(dag: &mut Dag, i: usize) -> S {
    Some(Signed { id: dag.add_node(Node::Input(0, i as u16)), negated: false })
}

/// Each joint's column of the base Jacobian, in an arena that already holds it: a copy of
/// `base`, the formula of `jacobian` (or of `jacobian_sin_cos`), built once for all the
/// methods, for a robot whose joints are its variables; the staged joint columns for a robot
/// with mimic joints.
fn columns(model: &Model, base: &Formula) -> (Dag, Vec<Column>) {
    let robot = model.robot;
    if robot.direct() {
        let f = base.clone();
        let n = robot.dof();
        let entry = |dag: &Dag, id: Id| match dag.nodes[id] {
            Node::Lit(x) if x.is_zero() => None,
            _ => Some(Signed { id, negated: false }),
        };
        let cols = (0..n).map(|k| (std::array::from_fn(|r| entry(&f.dag, f.outputs[r * n + k])), std::array::from_fn(|r| entry(&f.dag, f.outputs[(r + 3) * n + k])))).collect();
        return (f.dag, cols);
    }
    let mut dag = Dag::default();
    let (m, _) = staged::joint_columns(&mut dag, robot, &model.chain, model.derived.as_ref());
    let cols = (0..robot.joints.len()).map(|k| (std::array::from_fn(|r| m[r][k]), std::array::from_fn(|r| m[r + 3][k]))).collect();
    (dag, cols)
}

/// Joint k's rate: its multiplier times its variable's rate (the variable's rate itself but
/// for mimic joints).
fn joint_rate(dag: &mut Dag, model: &Model, k: usize) -> S {
    let drive = model.robot.joints[k].drive;
    let qd = input(dag, drive.variable);
    let m = constant(dag, drive.multiplier);
    mul(dag, qd, m)
}

/// Per-joint 6-vectors -> per-variable ones: the sum of each variable's joints' vectors times
/// their multipliers.
fn gather(dag: &mut Dag, model: &Model, per_joint: &[[S; 6]]) -> Vec<[S; 6]> {
    let mut out = vec![[None; 6]; model.robot.dof()];
    for (k, joint) in model.robot.joints.iter().enumerate() {
        let m = constant(dag, joint.drive.multiplier);
        for r in 0..6 {
            let t = mul(dag, per_joint[k][r], m);
            if let Some(slot) = out.get_mut(joint.drive.variable) {
                slot[r] = add(dag, slot[r], t);
            }
        }
    }
    out
}

fn six(lin: V3, ang: V3) -> [S; 6] {
    [lin[0], lin[1], lin[2], ang[0], ang[1], ang[2]]
}

/// Row-major 6 x N outputs from per-variable columns.
fn matrix_outputs(dag: &mut Dag, cols: &[[S; 6]]) -> Vec<Id> {
    (0..6).flat_map(|r| cols.iter().map(move |c| c[r])).collect::<Vec<S>>().into_iter().map(|s| resolve(dag, s)).collect()
}

/// J_dot's columns per joint (see the module doc).
fn jacobian_dot_joints(dag: &mut Dag, model: &Model, cols: &[Column]) -> Vec<[S; 6]> {
    let n = cols.len();
    let rates: Vec<S> = (0..n).map(|k| joint_rate(dag, model, k)).collect();
    // W_k = sum_{a<=k} qd_a w_a, and W before joint k.
    let mut prefix: Vec<V3> = Vec::with_capacity(n);
    let mut before: Vec<V3> = Vec::with_capacity(n);
    let mut w: V3 = [None; 3];
    for k in 0..n {
        before.push(w);
        let t = times(dag, &cols[k].1, rates[k]);
        w = plus(dag, &w, &t);
        prefix.push(w);
    }
    // V_k = sum_{a>k} qd_a v_a.
    let mut suffix: Vec<V3> = vec![[None; 3]; n];
    let mut v: V3 = [None; 3];
    for k in (0..n).rev() {
        suffix[k] = v;
        let t = times(dag, &cols[k].0, rates[k]);
        v = plus(dag, &v, &t);
    }
    (0..n)
        .map(|k| {
            let a = cross(dag, &prefix[k], &cols[k].0);
            let b = cross(dag, &cols[k].1, &suffix[k]);
            let lin = plus(dag, &a, &b);
            let ang = cross(dag, &before[k], &cols[k].1);
            six(lin, ang)
        })
        .collect()
}

/// `jacobian_dot`: dJ/dt for the rates `qd` (input 0), 6 x N row-major; `base` is
/// `jacobian`'s formula.
pub fn jacobian_dot(model: &Model, base: &Formula) -> Formula {
    let (mut dag, cols) = columns(model, base);
    let per_joint = jacobian_dot_joints(&mut dag, model, &cols);
    let gathered = gather(&mut dag, model, &per_joint);
    let outputs = matrix_outputs(&mut dag, &gathered);
    Formula { dag, guards: Vec::new(), outputs, host: None }
}

/// `jacobian_dot_qd` (or its `_sin_cos` variant): J_dot qd, the tool point's velocity-product
/// acceleration [linear; angular] in {B}, without forming J_dot. With a_k = qd_k v_k and
/// b_k = qd_k w_k (joint k's share of the tool's velocity) and W_k = b_1 + .. + b_k, the
/// double sums of sum_k qd_k J_dot_k fold (b_c x a_k for c < k appears twice, c = k once) to
/// J_dot qd = sum_k [(W_(k-1) + W_k) x a_k; W_(k-1) x b_k].
///
/// `base` is `jacobian`'s formula, or `jacobian_sin_cos`'s for the variant.
pub fn jacobian_dot_qd(model: &Model, base: &Formula) -> Formula {
    let (mut dag, cols) = columns(model, base);
    let dag = &mut dag;
    let mut acc: [S; 6] = [None; 6];
    let mut w: V3 = [None; 3];
    for (k, (v_k, w_k)) in cols.iter().enumerate() {
        let rate = joint_rate(dag, model, k);
        let (a, b) = (times(dag, v_k, rate), times(dag, w_k, rate));
        let next = plus(dag, &w, &b);
        let both = plus(dag, &w, &next);
        let lin = cross(dag, &both, &a);
        let ang = cross(dag, &w, &b);
        for (r, x) in six(lin, ang).into_iter().enumerate() {
            acc[r] = add(dag, acc[r], x);
        }
        w = next;
    }
    let outputs = acc.into_iter().map(|s| resolve(dag, s)).collect();
    Formula { dag: std::mem::take(dag), guards: Vec::new(), outputs, host: None }
}

/// `hessian`: N matrices 6 x N, entry a the derivative by variable a, row-major each;
/// `base` is `jacobian`'s formula.
pub fn hessian(model: &Model, base: &Formula) -> Formula {
    let (mut dag, cols) = columns(model, base);
    let n = cols.len();
    // Per joint pair: h[a][k] = dJ_k / dq_a.
    let mut h: Vec<Vec<[S; 6]>> = vec![vec![[None; 6]; n]; n];
    for a in 0..n {
        for k in 0..n {
            h[a][k] = if a <= k {
                let lin = cross(&mut dag, &cols[a].1, &cols[k].0);
                let ang = if a < k { cross(&mut dag, &cols[a].1, &cols[k].1) } else { [None; 3] };
                six(lin, ang)
            } else {
                six(cross(&mut dag, &cols[k].1, &cols[a].0), [None; 3])
            };
        }
    }
    // To variables on both indices: H[u][v] = sum m_a m_k h[a][k] over a of u, k of v.
    let per_variable_columns: Vec<Vec<[S; 6]>> = (0..n).map(|a| gather(&mut dag, model, &h[a])).collect();
    let dof = model.robot.dof();
    let mut outputs = Vec::new();
    for u in 0..dof {
        let mut slab = vec![[None; 6]; dof];
        for (a, joint) in model.robot.joints.iter().enumerate().filter(|(_, j)| j.drive.variable == u) {
            let m = constant(&mut dag, joint.drive.multiplier);
            for v in 0..dof {
                for r in 0..6 {
                    let t = mul(&mut dag, per_variable_columns[a][v][r], m);
                    slab[v][r] = add(&mut dag, slab[v][r], t);
                }
            }
        }
        outputs.extend(matrix_outputs(&mut dag, &slab));
    }
    Formula { dag, guards: Vec::new(), outputs, host: None }
}

/// `link_poses`: [px, py, pz, r00 .. r22] of each link frame {1}..{L} in {B}.
pub fn link_poses(model: &Model) -> Formula {
    let mut dag = Dag::default();
    let (frames, _) = staged::frames(&mut dag, &model.chain, model.derived.as_ref());
    let mut outputs = Vec::new();
    for f in &frames[1..] {
        let entries: Vec<S> = f.p.iter().copied().chain(f.r.iter().flatten().copied()).collect();
        outputs.extend(entries.into_iter().map(|s| resolve(&mut dag, s)));
    }
    Formula { dag, guards: Vec::new(), outputs, host: None }
}

/// `link_jacobians`: for each link frame {m}, m = 1..L, the Jacobian of its origin (6 x N
/// row-major): joint k's column with the lever from its axis to o_m for joints before m,
/// zero after. The levers are sums of the links' offsets between (never a difference of
/// absolute positions), exact where the closed forms know them.
pub fn link_jacobians(model: &Model) -> Formula {
    let robot = model.robot;
    let exact = model.derived.as_ref();
    let mut dag = Dag::default();
    let (frames, _) = staged::frames(&mut dag, &model.chain, exact);
    let links = robot.joints.len();
    let mut outputs = Vec::new();
    for m in 1..=links {
        // Levers from frame a's origin to o_m, for a = m down to 0.
        let mut levers: Vec<V3> = vec![[None; 3]; m + 1];
        for a in (0..m).rev() {
            levers[a] = std::array::from_fn(|r| {
                let normal = exact.map(|d| &d.frames_in_base[m].p[r] - &d.frames_in_base[a].p[r]);
                let next = levers[a + 1][r];
                staged::exact_or(&mut dag, normal.as_ref(), |dag| {
                    let segment = staged::rotate(dag, &frames[a], r, &model.chain.links[a].p);
                    add(dag, next, segment)
                })
            });
        }
        let mut per_joint = vec![[None; 6]; links];
        for (k, column) in per_joint.iter_mut().enumerate().take(m) {
            let axis = Derived::axis_frame(robot, k);
            let z: V3 = std::array::from_fn(|r| frames[axis].r[r][2]);
            let (lin, ang) = staged::whitney(&mut dag, robot, k, &z, &levers[axis], |_| None);
            *column = six(lin, ang);
        }
        let gathered = gather(&mut dag, model, &per_joint);
        outputs.extend(matrix_outputs(&mut dag, &gathered));
    }
    Formula { dag, guards: Vec::new(), outputs, host: None }
}

/// The closed-form gradient of manipulability w = sqrt(sum_i m_i^2) over the task's minors
/// m_i: dw/dq_v = (sum_i m_i dm_i/dq_v) / w, guarded by w against its scale (w = 0 is a
/// singularity, where w has no derivative). `None` without closed-form minors.
pub fn manipulability_gradient(model: &Model) -> Option<Formula> {
    let task = model.task.as_ref()?;
    let (minors, gradients) = (task.minors.as_ref()?, task.minor_gradients.as_ref()?);
    let mut dag = Dag::default();
    let mut sum: S = None;
    let mut scale: S = None;
    let mut dots: Vec<S> = vec![None; model.robot.dof()];
    let reach = super::task::reach(model, &mut dag);
    for (f, gradient) in minors.iter().zip(gradients).filter(|(f, _)| !f.is_zero()) {
        let value = Some(Signed { id: super::task::factored_node(&mut dag, f), negated: false });
        let sq = mul(&mut dag, value, value);
        sum = add(&mut dag, sum, sq);
        let s = Some(Signed { id: super::task::factored_scale(&mut dag, f, reach), negated: false });
        let s2 = mul(&mut dag, s, s);
        scale = add(&mut dag, scale, s2);
        for (dot, d) in dots.iter_mut().zip(gradient) {
            let d = staged::small(&mut dag, d);
            let t = mul(&mut dag, value, d);
            *dot = add(&mut dag, *dot, t);
        }
    }
    let w = resolve(&mut dag, sum);
    let w = dag.add_node(Node::Sqrt(w));
    let scale = resolve(&mut dag, scale);
    let scale = dag.add_node(Node::Sqrt(scale));
    let one = dag.lit(Number::ONE);
    let inv = dag.add_node(Node::Div(one, w));
    let outputs = dots.into_iter().map(|d| {
        let d = resolve(&mut dag, d);
        dag.mul(d, inv)
    }).collect();
    Some(Formula { dag, guards: vec![(w, scale)], outputs, host: None })
}
