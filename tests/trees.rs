//! Trees (`tips:`): quadrupeds, humanoids, a dual arm, a legged and a wheeled mobile
//! manipulator, as their projects publish them (`tests/trees/`, with `SOURCES.md`), fixed and
//! floating, against a numeric evaluator written here from the URDF specification.
//!
//! The evaluator reads the file at run time with roxmltree and shares no code with the macro.
//! It walks the tree from the base down and composes for each joint Trans(xyz) RPY(rpy)
//! motion(q) (RPY = Rz(yaw) Ry(pitch) Rx(roll); the motion a rotation about the normalised
//! axis, a translation along it, or nothing), every joint off the tips' paths at zero. A
//! point's Jacobian has the column [z x (p - o); z] of each revolute joint above it (axis z
//! through o, in the world) and [z; 0] of each prismatic one; a mimic joint's column adds to
//! its leader's, times its multiplier. With a floating base the six first columns are the
//! base's linear and angular velocity in its own frame: [R e_j; 0] and [R e_j x (p - p_b);
//! R e_j]. The centre of mass is sum m_i p_i / M over the links' `<inertial>` origins, its
//! Jacobian sum m_i J(p_i) / M, and the generalized gravity -sum J(p_i)^T m_i g; with a
//! fixed base the links without a variable between them and the base are not counted (they
//! load no joint), as in Pinocchio. The evaluator checks its own Jacobians and CoM Jacobian
//! against central differences of its poses and CoM.

// The IK closures return what the generated methods do: a Result whose error holds the best
// answer found, as large as a solution.
#![allow(clippy::result_large_err)]

mod support;

use jacobian::nalgebra::{IsometryMatrix3, Matrix3, Point3, Rotation3, SMatrix, Translation3, Unit, UnitQuaternion, Vector3};
use jacobian::ik::{IkError, IkOptions, IkSolution};
use jacobian::robot;
use std::collections::HashMap;
use std::f64::consts::PI;
use support::Rng;

const TOLERANCE: f64 = 1e-12;
const SAMPLES: usize = 20;

#[derive(Clone, Copy, Debug, PartialEq)]
enum Kind {
    Fixed,
    Revolute,
    Prismatic,
}

struct EvalJoint {
    name: String,
    kind: Kind,
    parent: usize,
    child: usize,
    origin: IsometryMatrix3<f64>,
    axis: Unit<Vector3<f64>>,
    limits: Option<(f64, f64)>,
    /// (leader joint name, multiplier, offset).
    mimic: Option<(String, f64, f64)>,
}

/// A URDF tree from `base` down, the variables of `tips`' paths.
struct EvalTree {
    file: String,
    links: Vec<String>,
    /// (mass, centre in the link's frame).
    inertial: Vec<(f64, Vector3<f64>)>,
    /// The joints below the base, parents before children.
    joints: Vec<EvalJoint>,
    /// Per link: the joint above it (index into `joints`), `None` for the base.
    above: Vec<Option<usize>>,
    /// The variables' joint names and limits.
    variables: Vec<(String, Option<(f64, f64)>)>,
    /// Each joint's on-path flag.
    on_path: Vec<bool>,
    tips: Vec<usize>,
    floating: bool,
}

/// A joint's axis and origin in the world.
type Axis = (Vector3<f64>, Vector3<f64>);

fn numbers(text: &str) -> Vec<f64> {
    text.split_whitespace().map(|t| t.parse::<f64>().expect("a number")).collect()
}

fn triple(node: Option<roxmltree::Node>, attribute: &str, default: [f64; 3]) -> Vector3<f64> {
    match node.and_then(|n| n.attribute(attribute)) {
        None => Vector3::from(default),
        Some(t) => {
            let v = numbers(t);
            Vector3::new(v[0], v[1], v[2])
        }
    }
}

fn child<'a, 'b>(node: roxmltree::Node<'a, 'b>, tag: &str) -> Option<roxmltree::Node<'a, 'b>> {
    node.children().find(|c| c.has_tag_name(tag))
}

fn rpy([roll, pitch, yaw]: [f64; 3]) -> Rotation3<f64> {
    Rotation3::from_axis_angle(&Vector3::z_axis(), yaw) * Rotation3::from_axis_angle(&Vector3::y_axis(), pitch) * Rotation3::from_axis_angle(&Vector3::x_axis(), roll)
}

impl EvalTree {
    fn load(path: &str, base: &str, tips: &[&str], floating: bool) -> EvalTree {
        let text = std::fs::read_to_string(path).unwrap();
        let doc = roxmltree::Document::parse(&text).unwrap();
        let robot = doc.root_element();
        let link_nodes: HashMap<&str, roxmltree::Node> = robot.children().filter(|n| n.has_tag_name("link")).map(|n| (n.attribute("name").unwrap(), n)).collect();
        let joint_nodes: Vec<roxmltree::Node> = robot.children().filter(|n| n.has_tag_name("joint")).collect();
        let mut links = vec![base.to_string()];
        let mut above = vec![None];
        let mut joints: Vec<EvalJoint> = Vec::new();
        // Depth first, children in the file's order.
        let mut stack = vec![0usize];
        let mut preorder: Vec<usize> = Vec::new();
        while let Some(l) = stack.pop() {
            preorder.push(l);
            let mut children = Vec::new();
            let parent_name = links[l].clone();
            for j in joint_nodes.iter().filter(|j| child(**j, "parent").and_then(|p| p.attribute("link")) == Some(parent_name.as_str())) {
                let name = j.attribute("name").unwrap().to_string();
                let kind = match j.attribute("type").unwrap() {
                    "revolute" | "continuous" => Kind::Revolute,
                    "prismatic" => Kind::Prismatic,
                    _ => Kind::Fixed,
                };
                let o = child(*j, "origin");
                let xyz = triple(o, "xyz", [0.0; 3]);
                let r = triple(o, "rpy", [0.0; 3]);
                let origin = IsometryMatrix3::from_parts(Translation3::from(xyz), rpy([r.x, r.y, r.z]));
                let axis = Unit::new_normalize(triple(child(*j, "axis"), "xyz", [1.0, 0.0, 0.0]));
                let limit = child(*j, "limit");
                let bound = |a: &str| limit.and_then(|l| l.attribute(a)).map(|t| numbers(t)[0]);
                let limits = match (j.attribute("type"), bound("lower"), bound("upper")) {
                    (Some("revolute" | "prismatic"), Some(lo), Some(hi)) => Some((lo, hi)),
                    _ => None,
                };
                let mimic = child(*j, "mimic").map(|m| {
                    let number = |a: &str, d: f64| m.attribute(a).map_or(d, |t| numbers(t)[0]);
                    (m.attribute("joint").unwrap().to_string(), number("multiplier", 1.0), number("offset", 0.0))
                });
                let child_link = child(*j, "child").unwrap().attribute("link").unwrap().to_string();
                links.push(child_link);
                above.push(Some(joints.len()));
                let c = links.len() - 1;
                joints.push(EvalJoint { name, kind, parent: l, child: c, origin, axis, limits, mimic });
                children.push(c);
            }
            stack.extend(children.into_iter().rev());
        }
        let inertial = links
            .iter()
            .map(|l| {
                let node = link_nodes[l.as_str()];
                match child(node, "inertial") {
                    None => (0.0, Vector3::zeros()),
                    Some(i) => (child(i, "mass").and_then(|m| m.attribute("value")).map_or(0.0, |t| numbers(t)[0]), triple(child(i, "origin"), "xyz", [0.0; 3])),
                }
            })
            .collect();
        let tips: Vec<usize> = tips.iter().map(|t| links.iter().position(|l| l == t).unwrap_or_else(|| panic!("{path}: no tip {t}"))).collect();
        let mut on_path = vec![false; joints.len()];
        for &t in &tips {
            let mut at = t;
            while let Some(j) = above[at] {
                on_path[j] = joints[j].kind != Kind::Fixed;
                at = joints[j].parent;
            }
        }
        // The variables in depth-first order of their joints.
        let mut order: Vec<usize> = (0..joints.len()).collect();
        order.sort_by_key(|&j| preorder.iter().position(|&l| l == joints[j].child));
        let mut variables: Vec<(String, Option<(f64, f64)>)> = Vec::new();
        for &j in &order {
            if !on_path[j] {
                continue;
            }
            let (name, limits) = match &joints[j].mimic {
                None => (joints[j].name.clone(), joints[j].limits),
                Some((leader, ..)) if order.iter().any(|&k| on_path[k] && joints[k].name == *leader) => continue,
                Some((leader, ..)) => {
                    let l = joint_nodes.iter().find(|n| n.attribute("name") == Some(leader.as_str())).unwrap();
                    let limit = child(*l, "limit");
                    let bound = |a: &str| limit.and_then(|x| x.attribute(a)).map(|t| numbers(t)[0]);
                    (leader.clone(), bound("lower").zip(bound("upper")))
                }
            };
            if !variables.iter().any(|(n, _)| *n == name) {
                variables.push((name, limits));
            }
        }
        EvalTree { file: path.into(), links, inertial, joints, above, variables, on_path, tips, floating }
    }

    fn columns(&self) -> usize {
        self.variables.len() + if self.floating { 6 } else { 0 }
    }

    fn sample(&self, rng: &mut Rng) -> Vec<f64> {
        self.variables
            .iter()
            .map(|(_, l)| match l {
                Some((lo, hi)) => rng.uniform(*lo, *hi),
                None => rng.uniform(-PI, PI),
            })
            .collect()
    }

    /// (variable, multiplier, offset) of an on-path joint.
    fn drive(&self, j: &EvalJoint) -> (usize, f64, f64) {
        let (name, m, o) = match &j.mimic {
            Some((leader, m, o)) => (leader.as_str(), *m, *o),
            None => (j.name.as_str(), 1.0, 0.0),
        };
        (self.variables.iter().position(|(n, _)| n == name).unwrap(), m, o)
    }

    /// Every link's pose in the world (the base at `base`), and each joint's world axis and origin.
    fn poses(&self, base: &IsometryMatrix3<f64>, q: &[f64]) -> (Vec<IsometryMatrix3<f64>>, Vec<Axis>) {
        let mut poses = vec![*base; self.links.len()];
        let mut axes = vec![(Vector3::zeros(), Vector3::zeros()); self.joints.len()];
        for (k, j) in self.joints.iter().enumerate() {
            let placed = poses[j.parent] * j.origin;
            axes[k] = (placed.rotation * j.axis.into_inner(), placed.translation.vector);
            let position = if self.on_path[k] {
                let (v, m, o) = self.drive(j);
                m * q[v] + o
            } else {
                0.0
            };
            poses[j.child] = match j.kind {
                Kind::Fixed => placed,
                Kind::Revolute => placed * IsometryMatrix3::from_parts(Translation3::identity(), Rotation3::from_axis_angle(&j.axis, position)),
                Kind::Prismatic => placed * IsometryMatrix3::from_parts(Translation3::from(j.axis.into_inner() * position), Rotation3::identity()),
            };
        }
        (poses, axes)
    }

    /// The 6 x V Jacobian (columns [v; w]) of the point `p` on link `link`.
    fn point_jacobian(&self, base: &IsometryMatrix3<f64>, axes: &[Axis], link: usize, p: &Vector3<f64>) -> Vec<[f64; 6]> {
        let mut cols = vec![[0.0; 6]; self.columns()];
        let shift = if self.floating { 6 } else { 0 };
        if self.floating {
            for j in 0..3 {
                let e = base.rotation * Vector3::ith(j, 1.0);
                let lin = e.cross(&(p - base.translation.vector));
                cols[j] = [e.x, e.y, e.z, 0.0, 0.0, 0.0];
                cols[3 + j] = [lin.x, lin.y, lin.z, e.x, e.y, e.z];
            }
        }
        let mut at = link;
        while let Some(k) = self.above[at] {
            let j = &self.joints[k];
            if self.on_path[k] {
                let (v, m, _) = self.drive(j);
                let (z, o) = axes[k];
                let (lin, ang) = if j.kind == Kind::Revolute { (z.cross(&(p - o)), z) } else { (z, Vector3::zeros()) };
                for (slot, x) in cols[shift + v].iter_mut().zip([lin.x, lin.y, lin.z, ang.x, ang.y, ang.z]) {
                    *slot += m * x;
                }
            }
            at = j.parent;
        }
        cols
    }

    /// Whether link `l` counts for the mass: every link with a floating base, else those
    /// with a variable above them.
    fn counted(&self, l: usize) -> bool {
        let mut at = l;
        while let Some(k) = self.above[at] {
            if self.on_path[k] {
                return true;
            }
            at = self.joints[k].parent;
        }
        self.floating
    }

    fn total_mass(&self) -> f64 {
        (0..self.links.len()).filter(|&l| self.counted(l)).map(|l| self.inertial[l].0).sum()
    }

    /// (CoM, CoM Jacobian's 3 x V columns, gravity torques).
    fn mass_properties(&self, base: &IsometryMatrix3<f64>, q: &[f64], g: &Vector3<f64>) -> (Vector3<f64>, Vec<Vector3<f64>>, Vec<f64>) {
        let (poses, axes) = self.poses(base, q);
        let total = self.total_mass();
        let mut c = Vector3::zeros();
        let mut jc = vec![Vector3::zeros(); self.columns()];
        let mut tau = vec![0.0; self.columns()];
        for l in (0..self.links.len()).filter(|&l| self.counted(l)) {
            let (m, local) = self.inertial[l];
            let p = (poses[l] * Point3::from(local)).coords;
            c += m * p;
            for (i, col) in self.point_jacobian(base, &axes, l, &p).iter().enumerate() {
                let v = Vector3::new(col[0], col[1], col[2]);
                jc[i] += m * v;
                tau[i] -= m * v.dot(g);
            }
        }
        (c / total, jc.into_iter().map(|v| v / total).collect(), tau)
    }
}


/// max |a - b| against the larger of 1 and |b|.
fn close(what: &str, a: &[f64], b: &[f64]) {
    assert_eq!(a.len(), b.len(), "{what}: sizes");
    let scale = b.iter().fold(1.0_f64, |m, x| m.max(x.abs()));
    let error = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
    assert!(error <= TOLERANCE * scale, "{what}: off the evaluator's by {error:e} (scale {scale})");
}

fn pose_entries(p: &IsometryMatrix3<f64>) -> Vec<f64> {
    let mut out: Vec<f64> = p.translation.vector.iter().copied().collect();
    out.extend(p.rotation.matrix().iter().copied());
    out
}

fn matrix_columns<const R: usize, const C: usize>(m: &SMatrix<f64, R, C>) -> Vec<f64> {
    m.iter().copied().collect()
}

fn random_base(rng: &mut Rng) -> IsometryMatrix3<f64> {
    let axis = Unit::new_normalize(Vector3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0)));
    let rotation = UnitQuaternion::from_axis_angle(&axis, rng.uniform(-PI, PI)).to_rotation_matrix();
    IsometryMatrix3::from_parts(Translation3::new(rng.uniform(-2.0, 2.0), rng.uniform(-2.0, 2.0), rng.uniform(0.0, 1.0)), rotation)
}

/// The evaluator's own Jacobians are the derivatives of its poses and CoM.
fn check_evaluator(tree: &EvalTree, base: &IsometryMatrix3<f64>, q: &[f64]) {
    let h = 1e-6;
    let (poses, axes) = tree.poses(base, q);
    let g = Vector3::new(0.0, 0.0, -9.81);
    let with_mass = tree.total_mass() > 0.0;
    let (_, jc, _) = if with_mass { tree.mass_properties(base, q, &g) } else { (Vector3::zeros(), vec![], vec![]) };
    let shift = if tree.floating { 6 } else { 0 };
    for v in 0..tree.variables.len() {
        let (mut plus, mut minus) = (q.to_vec(), q.to_vec());
        plus[v] += h;
        minus[v] -= h;
        let (a, b) = (tree.poses(base, &plus).0, tree.poses(base, &minus).0);
        for &t in &tree.tips {
            let col = tree.point_jacobian(base, &axes, t, &poses[t].translation.vector)[shift + v];
            let dv = (a[t].translation.vector - b[t].translation.vector) / (2.0 * h);
            let skew: Matrix3<f64> = (a[t].rotation.matrix() - b[t].rotation.matrix()) / (2.0 * h) * poses[t].rotation.matrix().transpose();
            let w = Vector3::new(skew[(2, 1)] - skew[(1, 2)], skew[(0, 2)] - skew[(2, 0)], skew[(1, 0)] - skew[(0, 1)]) / 2.0;
            let numeric = [dv.x, dv.y, dv.z, w.x, w.y, w.z];
            let error = numeric.iter().zip(col).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
            assert!(error < 1e-6, "{}: the evaluator's column {v} is off its derivative by {error:e}", tree.file);
        }
        if with_mass {
            let (cp, _, _) = tree.mass_properties(base, &plus, &g);
            let (cm, _, _) = tree.mass_properties(base, &minus, &g);
            let error = ((cp - cm) / (2.0 * h) - jc[shift + v]).amax();
            assert!(error < 1e-6, "{}: the evaluator's CoM column {v} is off its derivative by {error:e}", tree.file);
        }
    }
}

/// Every method of one tree robot against the evaluator, over random configurations (and
/// base poses).
macro_rules! check_tree {
    ($robot:ty, $file:expr, $base:expr, [$($tip:ident = $link:expr),*], floating = $floating:tt, mass = $mass:tt) => {{
        let robot = <$robot>::new();
        let tree = EvalTree::load(concat!(env!("CARGO_MANIFEST_DIR"), "/", $file), $base, &[$($link),*], $floating);
        const N: usize = <$robot>::DOF;
        assert_eq!(N, tree.variables.len(), "{}: DOF", $file);
        let names: Vec<&str> = tree.variables.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(<$robot>::JOINTS.to_vec(), names, "{}: JOINTS", $file);
        assert_eq!(<$robot>::FRAMES.to_vec(), vec![$(stringify!($tip)),*], "{}: FRAMES", $file);
        for (i, (_, limits)) in tree.variables.iter().enumerate() {
            assert_eq!(<$robot>::JOINT_LIMITS[i], *limits, "{}: JOINT_LIMITS[{i}]", $file);
        }
        let mut rng = Rng::new(0x7ee5 ^ $file.len() as u64);
        for sample in 0..SAMPLES {
            let values = tree.sample(&mut rng);
            let q: [f64; N] = std::array::from_fn(|i| values[i]);
            let base = if $floating { random_base(&mut rng) } else { IsometryMatrix3::identity() };
            if sample < 3 {
                check_evaluator(&tree, &base, &values);
            }
            let (poses, axes) = tree.poses(&base, &values);
            check_tree!(@call robot, base, q, $floating, frame_poses, got_poses);
            check_tree!(@call robot, base, q, $floating, frame_jacobians, got_jacobians);
            for (k, &t) in tree.tips.iter().enumerate() {
                let what = format!("{} frame {} sample {sample}", $file, <$robot>::FRAMES[k]);
                close(&format!("{what}: frame_poses"), &pose_entries(&got_poses[k]), &pose_entries(&poses[t]));
                let columns: Vec<f64> = tree.point_jacobian(&base, &axes, t, &poses[t].translation.vector).into_iter().flatten().collect();
                close(&format!("{what}: frame_jacobians"), &matrix_columns(&got_jacobians[k]), &columns);
            }
            check_tree!(@mass $mass, robot, tree, base, values, q, rng, sample, $floating, $file, $robot);
        }
    }};
    (@mass false, $($rest:tt)*) => {};
    (@mass true, $robot_v:ident, $tree:ident, $base:ident, $values:ident, $q:ident, $rng:ident, $sample:ident, $floating:tt, $file:expr, $robot:ty) => {{
        let (robot, tree, base, values, q, sample) = (&$robot_v, &$tree, &$base, &$values, &$q, $sample);
        let rng = &mut $rng;
        let g = Vector3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), -9.81);
        let (c, jc, tau) = tree.mass_properties(&base, &values, &g);
        let what = format!("{} sample {sample}", $file);
        assert!((<$robot>::TOTAL_MASS - tree.total_mass()).abs() <= 1e-12 * tree.total_mass(), "{what}: TOTAL_MASS");
        check_tree!(@call robot, base, q, $floating, center_of_mass, got_c);
        close(&format!("{what}: center_of_mass"), got_c.as_slice(), c.as_slice());
        check_tree!(@call robot, base, q, $floating, com_jacobian, got_jc);
        let expected: Vec<f64> = jc.iter().flat_map(|v| v.iter().copied()).collect();
        close(&format!("{what}: com_jacobian"), &matrix_columns(&got_jc), &expected);
        check_tree!(@call robot, base, q, $floating, gravity_torques, got_tau, &g);
        close(&format!("{what}: gravity_torques"), got_tau.as_slice(), &tau);
    }};
    (@call $robot:ident, $base:ident, $q:ident, true, $method:ident, $out:ident $(, $extra:expr)*) => { let $out = $robot.$method(&$base, &$q $(, $extra)*); };
    (@call $robot:ident, $base:ident, $q:ident, false, $method:ident, $out:ident $(, $extra:expr)*) => { let $out = $robot.$method(&$q $(, $extra)*); };
}

robot! {
    /// Solo-12 standing on its four feet, its body free.
    pub struct Solo;
    urdf: "tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"];
    floating_base;
}

robot! {
    /// The same with the body fixed.
    pub struct SoloFixed;
    urdf: "tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"];
}

#[test]
fn solo12_floating() {
    check_tree!(Solo, "tests/trees/solo12.urdf", "base_link", [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"], floating = true, mass = true);
}

#[test]
fn solo12_fixed() {
    check_tree!(SoloFixed, "tests/trees/solo12.urdf", "base_link", [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"], floating = false, mass = true);
}

robot! {
    pub struct Anymal;
    urdf: "tests/trees/anymal_b.urdf", base: "base";
    tips: [lf = "LF_FOOT", rf = "RF_FOOT", lh = "LH_FOOT", rh = "RH_FOOT"];
    floating_base;
}

robot! {
    pub struct Go1;
    urdf: "tests/trees/go1.urdf", base: "base";
    tips: [fr = "FR_foot", fl = "FL_foot", rr = "RR_foot", rl = "RL_foot"];
    floating_base;
}

robot! {
    /// Unitree G1: 29 joints, two feet and two hands.
    pub struct G1;
    urdf: "tests/trees/g1_29dof.urdf", base: "pelvis";
    tips: [left_foot = "left_ankle_roll_link", right_foot = "right_ankle_roll_link", left_hand = "left_rubber_hand", right_hand = "right_rubber_hand"];
    floating_base;
}

robot! {
    /// TALOS: two soles and two grippers.
    pub struct Talos;
    urdf: "tests/trees/talos_reduced.urdf", base: "base_link";
    tips: [left_sole = "left_sole_link", right_sole = "right_sole_link", left_gripper = "gripper_left_base_link", right_gripper = "gripper_right_base_link"];
    floating_base;
}

robot! {
    /// TALOS's arms on a fixed torso, to three of the grippers' fingertips.
    pub struct TalosFingers;
    urdf: "tests/trees/talos_reduced.urdf", base: "torso_2_link";
    tips: [left_tip = "gripper_left_fingertip_1_link", left_tip2 = "gripper_left_fingertip_2_link", right_tip = "gripper_right_fingertip_3_link"];
}

robot! {
    /// Baxter's two arms on its fixed torso.
    pub struct Baxter;
    urdf: "tests/trees/baxter.urdf", base: "base";
    tips: [left = "left_gripper", right = "right_gripper"];
}

robot! {
    /// TIAGo with two arms: a wheeled base (floating), its lift (prismatic) and both hands.
    pub struct TiagoDual;
    urdf: "tests/trees/tiago_dual.urdf", base: "base_footprint";
    tips: [left_wheel = "wheel_left_link", right_wheel = "wheel_right_link", left_hand = "hand_left_grasping_frame", right_hand = "hand_right_grasping_frame"];
    floating_base;
}

robot! {
    /// ANYmal with a Kinova arm: four feet and the arm's end effector.
    pub struct AnymalKinova;
    urdf: "tests/trees/anymal_kinova.urdf", base: "base";
    tips: [lf = "LF_FOOT", rf = "RF_FOOT", lh = "LH_FOOT", rh = "RH_FOOT", hand = "j2s6s200_end_effector"];
    floating_base;
}

#[test]
fn anymal_floating() {
    check_tree!(Anymal, "tests/trees/anymal_b.urdf", "base", [lf = "LF_FOOT", rf = "RF_FOOT", lh = "LH_FOOT", rh = "RH_FOOT"], floating = true, mass = true);
}

#[test]
fn go1_floating() {
    check_tree!(Go1, "tests/trees/go1.urdf", "base", [fr = "FR_foot", fl = "FL_foot", rr = "RR_foot", rl = "RL_foot"], floating = true, mass = true);
}

#[test]
fn g1_humanoid_floating() {
    check_tree!(G1, "tests/trees/g1_29dof.urdf", "pelvis", [left_foot = "left_ankle_roll_link", right_foot = "right_ankle_roll_link", left_hand = "left_rubber_hand", right_hand = "right_rubber_hand"], floating = true, mass = true);
}

#[test]
fn talos_humanoid_floating() {
    check_tree!(Talos, "tests/trees/talos_reduced.urdf", "base_link", [left_sole = "left_sole_link", right_sole = "right_sole_link", left_gripper = "gripper_left_base_link", right_gripper = "gripper_right_base_link"], floating = true, mass = true);
}

#[test]
fn talos_arms_to_the_fingertips() {
    check_tree!(TalosFingers, "tests/trees/talos_reduced.urdf", "torso_2_link", [left_tip = "gripper_left_fingertip_1_link", left_tip2 = "gripper_left_fingertip_2_link", right_tip = "gripper_right_fingertip_3_link"], floating = false, mass = true);
}

#[test]
fn baxter_dual_arm() {
    check_tree!(Baxter, "tests/trees/baxter.urdf", "base", [left = "left_gripper", right = "right_gripper"], floating = false, mass = true);
}

#[test]
fn tiago_dual_mobile_manipulator() {
    check_tree!(TiagoDual, "tests/trees/tiago_dual.urdf", "base_footprint", [left_wheel = "wheel_left_link", right_wheel = "wheel_right_link", left_hand = "hand_left_grasping_frame", right_hand = "hand_right_grasping_frame"], floating = true, mass = true);
}

#[test]
fn anymal_with_an_arm() {
    check_tree!(AnymalKinova, "tests/trees/anymal_kinova.urdf", "base", [lf = "LF_FOOT", rf = "RF_FOOT", lh = "LH_FOOT", rh = "RH_FOOT", hand = "j2s6s200_end_effector"], floating = true, mass = true);
}

/// Each frame's own methods are the matching entries of the all-frames ones.
#[test]
fn per_frame_methods_match_the_all_frames_ones() {
    let robot = Solo::new();
    let mut rng = Rng::new(7);
    for _ in 0..10 {
        let q: [f64; 12] = std::array::from_fn(|_| rng.uniform(-PI, PI));
        let base = random_base(&mut rng);
        let (poses, jacobians) = (robot.frame_poses(&base, &q), robot.frame_jacobians(&base, &q));
        let own = [robot.forward_fl(&base, &q), robot.forward_fr(&base, &q), robot.forward_hl(&base, &q), robot.forward_hr(&base, &q)];
        let own_j = [robot.jacobian_fl(&base, &q), robot.jacobian_fr(&base, &q), robot.jacobian_hl(&base, &q), robot.jacobian_hr(&base, &q)];
        for k in 0..4 {
            close("forward_<frame>", &pose_entries(&own[k]), &pose_entries(&poses[k]));
            close("jacobian_<frame>", &matrix_columns(&own_j[k]), &matrix_columns(&jacobians[k]));
        }
    }
}

robot! {
    /// Mimic joints of every kind on the tips' paths: a revolute joint following another at
    /// a ratio and an offset, a prismatic one following a prismatic one, and one following
    /// the finger of the second tip.
    pub struct MimicTree;
    urdf: "tests/urdf/mimic.urdf", base: "base";
    tips: [tip = "tip", finger = "finger"];
}

#[test]
fn mimic_joints_on_the_paths() {
    check_tree!(MimicTree, "tests/urdf/mimic.urdf", "base", [tip = "tip", finger = "finger"], floating = false, mass = false);
}

/// The pose error of `got` against `want`: the distance between the origins and the angle
/// of the rotation between them.
fn pose_distance(got: &IsometryMatrix3<f64>, want: &IsometryMatrix3<f64>) -> (f64, f64) {
    let dp = (got.translation.vector - want.translation.vector).norm();
    (dp, UnitQuaternion::from_rotation_matrix(&(want.rotation.inverse() * got.rotation)).angle())
}

type Solver<'a, const N: usize> = &'a dyn Fn(&IsometryMatrix3<f64>, &IsometryMatrix3<f64>, &[f64; N]) -> Result<IkSolution<f64, N>, IkError<f64, N>>;

/// `inverse_kinematics_<frame>` of every frame (`solvers[k]` is tip k's, called with the base,
/// the target and the seed): a pose the frame reaches (the spec evaluator's, at a
/// configuration within the limits) is solved from a seed 0.1 rad away in every joint, to the
/// default 1e-5 m and 1e-5 rad by the evaluator's own forward kinematics; the joints off the
/// frame's path keep the seed's values, and every joint is within its limits. With a floating
/// base, the base is given and only the joints move.
fn check_frame_ik<const N: usize>(file: &str, base: &str, tips: &[&str], floating: bool, limits: &[Option<(f64, f64)>; N], solvers: &[Solver<'_, N>]) {
    let tree = EvalTree::load(&format!("{}/{file}", env!("CARGO_MANIFEST_DIR")), base, tips, floating);
    assert_eq!(tree.variables.len(), N, "{file}: DOF");
    let mut rng = Rng::new(0x1c ^ file.len() as u64);
    for (k, solve) in solvers.iter().enumerate() {
        let tip = tree.tips[k];
        for sample in 0..10 {
            let goal = tree.sample(&mut rng);
            let base = if floating { random_base(&mut rng) } else { IsometryMatrix3::identity() };
            let (poses, axes) = tree.poses(&base, &goal);
            let target = poses[tip];
            // The frame's own joints: those whose column of its Jacobian is not zero.
            let columns = tree.point_jacobian(&base, &axes, tip, &target.translation.vector);
            let own: Vec<bool> = (0..N).map(|i| columns[if floating { 6 } else { 0 } + i].iter().any(|x| *x != 0.0)).collect();
            let seed: [f64; N] = std::array::from_fn(|i| {
                let x = goal[i] + if rng.uniform(0.0, 1.0) < 0.5 { -0.1 } else { 0.1 };
                // Within the limits, and a continuous joint within (-pi, pi), where the solver
                // keeps it.
                limits[i].map_or(x.clamp(0.01 - PI, PI - 0.01), |(lo, hi)| x.clamp(lo, hi))
            });
            let what = format!("{file} frame {} sample {sample}", tips[k]);
            let q = match solve(&base, &target, &seed) {
                Ok(s) => s.q,
                Err(e) => panic!("{what}: {e:?}"),
            };
            let (dp, angle) = pose_distance(&tree.poses(&base, &q).0[tip], &target);
            assert!(dp <= 1.01e-5 && angle <= 1.01e-5, "{what}: the answer is {dp:e} m and {angle:e} rad off");
            for (i, (&x, l)) in q.iter().zip(limits).enumerate() {
                assert!(l.is_none_or(|(lo, hi)| lo <= x && x <= hi), "{what}: joint {i} at {x} outside {l:?}");
                assert!(own[i] || x == seed[i], "{what}: joint {i} is off the frame's path and moved from {} to {x}", seed[i]);
            }
        }
    }
}

#[test]
fn each_arm_of_baxter_solves_its_poses_and_leaves_the_other_alone() {
    let (robot, options) = (Baxter::new(), IkOptions::default());
    let left = |_: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; 14]| robot.inverse_kinematics_left(t, s, &options);
    let right = |_: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; 14]| robot.inverse_kinematics_right(t, s, &options);
    check_frame_ik("tests/trees/baxter.urdf", "base", &["left_gripper", "right_gripper"], false, &Baxter::JOINT_LIMITS, &[&left, &right]);
}

#[test]
fn every_foot_of_a_floating_quadruped_solves_its_poses_with_the_body_given() {
    let (robot, options) = (Solo::new(), IkOptions::default());
    let fl = |b: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; 12]| robot.inverse_kinematics_fl(b, t, s, &options);
    let fr = |b: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; 12]| robot.inverse_kinematics_fr(b, t, s, &options);
    let hl = |b: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; 12]| robot.inverse_kinematics_hl(b, t, s, &options);
    let hr = |b: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; 12]| robot.inverse_kinematics_hr(b, t, s, &options);
    let tips = ["FL_FOOT", "FR_FOOT", "HL_FOOT", "HR_FOOT"];
    check_frame_ik("tests/trees/solo12.urdf", "base_link", &tips, true, &Solo::JOINT_LIMITS, &[&fl, &fr, &hl, &hr]);
}

#[test]
fn each_fingertip_of_a_two_armed_torso_solves_its_poses() {
    // TALOS's arms on a fixed torso: two frames on the left gripper, one on the right.
    const N: usize = TalosFingers::DOF;
    let (robot, options) = (TalosFingers::new(), IkOptions::default());
    let a = |_: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; N]| robot.inverse_kinematics_left_tip(t, s, &options);
    let b = |_: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; N]| robot.inverse_kinematics_left_tip2(t, s, &options);
    let c = |_: &IsometryMatrix3<f64>, t: &IsometryMatrix3<f64>, s: &[f64; N]| robot.inverse_kinematics_right_tip(t, s, &options);
    let tips = ["gripper_left_fingertip_1_link", "gripper_left_fingertip_2_link", "gripper_right_fingertip_3_link"];
    check_frame_ik("tests/trees/talos_reduced.urdf", "torso_2_link", &tips, false, &TalosFingers::JOINT_LIMITS, &[&a, &b, &c]);
}

#[test]
fn a_frame_ik_refuses_bad_input_and_reports_an_unreachable_pose() {
    let (robot, options) = (Baxter::new(), IkOptions::default());
    let seed = [0.0; 14];
    let far = IsometryMatrix3::translation(5.0, 0.0, 0.0);
    match robot.inverse_kinematics_left(&far, &seed, &options) {
        Err(IkError::NotConverged(best)) => assert!(best.q.iter().all(|x: &f64| x.is_finite()) && best.position_error > 1.0),
        other => panic!("a pose 5 m away: {other:?}"),
    }
    let nan = IsometryMatrix3::translation(f64::NAN, 0.0, 0.0);
    assert!(matches!(robot.inverse_kinematics_left(&nan, &seed, &options), Err(IkError::InvalidInput)));
}

#[test]
fn a_frame_ik_steps_over_its_path_as_the_solver_over_every_column_would() {
    // `inverse_kinematics_left` solves over the left arm's 7 joints; the runtime's solver on
    // `forward_left` and `jacobian_left` (14 columns, the right arm's zero) must agree, and the
    // right arm keeps its seed, moved within its limits where it was outside them.
    let (robot, options) = (Baxter::new(), IkOptions::default());
    let limits = Baxter::JOINT_LIMITS;
    let every_column = jacobian::ik::Frame::new(|q: &[f64; 14]| (robot.forward_left(q), robot.jacobian_left(q)), [jacobian::Joint::Revolute; 14], &limits);
    let right: Vec<usize> = (0..14).filter(|&i| Baxter::JOINTS[i].starts_with("right")).collect();
    assert_eq!(right.len(), 7);
    let mut rng = Rng::new(0x1d);
    for sample in 0..20 {
        let goal: [f64; 14] = std::array::from_fn(|i| limits[i].map_or(0.0, |(lo, hi)| rng.uniform(lo, hi)));
        let target = robot.forward_left(&goal);
        let seed: [f64; 14] = std::array::from_fn(|i| if right.contains(&i) { rng.uniform(-4.0, 4.0) } else { goal[i] + 0.1 });
        let (path, all) = (robot.inverse_kinematics_left(&target, &seed, &options), jacobian::ik::solve(&every_column, &target, &seed, &options));
        let (path, all) = (path.unwrap_or_else(|e| panic!("sample {sample}: {e:?}")), all.unwrap_or_else(|e| panic!("sample {sample}: {e:?}")));
        for i in 0..14 {
            assert!((path.q[i] - all.q[i]).abs() < 1e-9, "sample {sample}, joint {i}: {} against {}", path.q[i], all.q[i]);
            if let (true, Some((lo, hi))) = (right.contains(&i), limits[i]) {
                // The seed, by whole turns if that brings it within the limits, else clamped.
                let (x, turns) = (path.q[i], (path.q[i] - seed[i]) / (2.0 * PI));
                let kept = (turns - turns.round()).abs() < 1e-12 || x == seed[i].clamp(lo, hi);
                assert!(kept && lo <= x && x <= hi, "sample {sample}: joint {i}, off the path, went from {} to {x}", seed[i]);
            }
        }
        assert_eq!((path.iterations, path.restarts), (all.iterations, all.restarts));
    }
    let mut nan = [0.0; 14];
    nan[right[0]] = f64::NAN;
    assert!(matches!(robot.inverse_kinematics_left(&robot.forward_left(&[0.0; 14]), &nan, &options), Err(IkError::InvalidInput)));
}
