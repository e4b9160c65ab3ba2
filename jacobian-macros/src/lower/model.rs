//! What `lower` produces: [`Robot`], the checked robot in the algebra's types (link cells as
//! [`TrigCell`]s and `Poly`s over the algebra's angles), which the derivation and the code
//! generation consume.

use crate::check::model::{Convention, Drive, Joint, Outputs, Task, Variable, Offset};
use crate::symbolic::number::Number;
use crate::symbolic::poly::{trig_of_sum, Angle, Atom, Poly, TrigFn};
use syn::{Attribute, Ident, Visibility};

/// One elementary motion of a link transform read from a URDF.
pub enum Step {
    /// Rotation about axis 0 (x), 1 (y) or 2 (z).
    Rot(usize, TrigCell),
    /// A constant rotation given by its matrix (the turn onto an oblique joint axis).
    Matrix(Box<[[Number; 3]; 3]>),
    Trans([Poly; 3]),
}

/// A chain read from a URDF: each link's transform as a product of steps.
pub struct UrdfChain {
    /// The file's absolute path (the generated code `include_bytes!`s it so that editing the
    /// URDF rebuilds the crate).
    pub file: String,
    pub links: Vec<Vec<Step>>,
    pub tool: Vec<Step>,
    /// (lower, upper) position limits of each joint, when the URDF gives them.
    pub limits: Vec<Option<(f64, f64)>>,
}

/// What a base angle of the algebra stands for at run time.
pub enum AngleSource {
    /// `sign * q_joint + offset`.
    Joint { joint: usize, sign: i8, offset: Offset },
    /// A constant that is not a multiple of 90 degrees (or involves a parameter).
    Constant(Offset),
}

/// An angle the robot names: a revolute joint's `theta` cell, or a constant angle that
/// involves a parameter.
pub struct BaseAngle {
    /// The short label the display uses ("2" prints as s2).
    pub label: String,
    pub source: AngleSource,
}

/// An angle of the algebra: a sum of named angles. Where consecutive joint axes are
/// parallel, the algebra's angle of the later joint is the sum theta_2 + theta_3 (the PUMA's
/// shoulder and elbow), so that such chains stay as short as the textbook writes them
/// (c23, c123) instead of expanding into products of single-joint sines and cosines (see
/// `lower.rs`); elsewhere it is one named angle.
#[derive(Clone, Debug, PartialEq)]
pub struct AlgebraAngle {
    /// (index into `Robot::angles`, coefficient).
    pub terms: Vec<(usize, i8)>,
}

/// sin/cos of `angle + quarter_turns * 90deg + fixed`: the quarter turns exact, `fixed` a
/// constant angle that is neither a quarter turn nor part of a base angle (a twist of 13
/// degrees, a URDF's `1.5708`), whose sine and cosine are numbers of the algebra rather than
/// symbols, so that such angles do not multiply the terms of every expression.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct TrigCell {
    /// A combination of the algebra's angles (`Robot::bases`); zero for a constant cell.
    pub angle: Angle,
    pub quarter_turns: u8,
    /// (sin, cos) of the constant part.
    pub fixed: Option<(Number, Number)>,
}

impl TrigCell {
    /// An exact multiple of 90 degrees.
    pub fn quarter(turns: u8) -> TrigCell {
        TrigCell { angle: Angle::zero(), quarter_turns: turns % 4, fixed: None }
    }

    /// A base angle plus exact quarter turns.
    pub fn of_base(base: usize, quarter_turns: u8) -> TrigCell {
        TrigCell { angle: Angle::base(base), quarter_turns: quarter_turns % 4, fixed: None }
    }

    /// A constant angle: exact quarter turns when `pi_multiple` is a multiple of 1/2 and
    /// `radians` is zero, else numeric (the quarter turns of `pi_multiple` kept exact).
    pub fn constant(radians: Number, pi_multiple: Number) -> TrigCell {
        let quarter = (pi_multiple * Number::int(2)).rem_euclid_int(4);
        match quarter {
            Some(k) if radians.is_zero() => TrigCell::quarter(k as u8),
            Some(k) => TrigCell { fixed: Some(Number::sin_cos(radians.to_f64(), f64::EPSILON * radians.to_f64().abs())), ..TrigCell::quarter(k as u8) },
            None => {
                // The multiple of pi reduced to [0, 2) exactly first, so that 370deg is 10deg.
                let turns = pi_multiple.to_f64().rem_euclid(2.0);
                let value = turns * std::f64::consts::PI + radians.to_f64();
                TrigCell { fixed: Some(Number::sin_cos(value, f64::EPSILON * value.abs())), ..TrigCell::quarter(0) }
            }
        }
    }

    /// (sin, cos) as polynomials: sin(x + 90deg) = cos x, and so on.
    pub fn sin_cos(&self) -> (Poly, Poly) {
        let (s, c) = match self.angle.as_base() {
            _ if self.angle.is_zero() => (Poly::zero(), Poly::int(1)),
            Some(b) => (Poly::atom(Atom::sin(Angle::base(b))), Poly::atom(Atom::cos(Angle::base(b)))),
            None => (trig_of_sum(&self.angle, TrigFn::Sin), trig_of_sum(&self.angle, TrigFn::Cos)),
        };
        let (s, c) = match self.quarter_turns % 4 {
            0 => (s, c),
            1 => (c, -&s),
            2 => (-&s, -&c),
            _ => (-&c, s),
        };
        match self.fixed {
            None => (s, c),
            // sin(x + k) = sin x cos k + cos x sin k, cos(x + k) = cos x cos k - sin x sin k
            Some((sk, ck)) => (&s.scale(ck) + &c.scale(sk), &c.scale(ck) - &s.scale(sk)),
        }
    }
}

/// A part of a constant transform in the algebra's types.
#[allow(clippy::large_enum_variant)] // as FrameCells
pub enum FixedFrame {
    Link(Link),
    Steps(Vec<Step>),
}

/// One row of the table (or the constant tool/base frame) in the algebra's types.
pub struct Link {
    pub alpha: TrigCell,
    pub a: Poly,
    pub d: Poly,
    pub theta: TrigCell,
}

/// A tree read from a URDF, in the algebra's types. Link i's URDF frame in the base is
/// F_i = A_i U_i, where A_i = A_parent `fixed_i` M(q_i) is its joint's frame turned so that the
/// axis is z (M = Rz(q) or Tz(q); the identity for a locked joint) and U_i the constant turn
/// back; `fixed_i` already holds the parent's U.
pub struct Tree {
    /// The file's absolute path.
    pub file: String,
    pub links: Vec<TreeLink>,
    /// Each frame `tips:` names, and its link.
    pub tips: Vec<(Ident, usize)>,
    pub floating: bool,
    /// A DH table's tree: each link's `fixed` holds its joint's motion (in the table's
    /// cells), and with the standard convention the joint's axis is its parent frame's z.
    pub composed: Option<crate::check::model::Convention>,
    pub limits: Vec<Option<(f64, f64)>>,
    /// Each variable's URDF joint name.
    pub joint_names: Vec<String>,
    pub outputs: crate::check::model::TreeOutputs,
}

pub struct TreeLink {
    /// The URDF link's name.
    pub name: String,
    pub parent: Option<usize>,
    /// U_parent Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll) C, constant; for a DH table the whole
    /// link transform T_{i-1,i}, its joint's motion included (`Tree::composed`).
    pub fixed: crate::symbolic::frame::Frame,
    /// The joint that moves it (index into `Robot::joints`), or `None` where locked.
    pub joint: Option<usize>,
    /// U = C^-1: the joint's turned frame back to the link's URDF frame.
    pub unturn: crate::symbolic::frame::Frame,
    /// The mass counted (kg) and its centre in the turned frame A_i (that is, U times the
    /// file's `<inertial><origin xyz>`).
    pub mass: f64,
    pub com: [Number; 3],
}

pub struct Robot {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    pub convention: Convention,
    pub params: Vec<Ident>,
    /// The chain's joints, one per link frame.
    pub joints: Vec<Joint>,
    /// The methods' variables (the joints without a mimic, and mimic joints' leaders).
    pub variables: Vec<Variable>,
    /// The angles the robot names, one per revolute joint plus constant angles with
    /// parameters; the display's labels.
    pub angles: Vec<BaseAngle>,
    /// The algebra's angles, each a sum of named angles; `TrigCell`s and atoms index these.
    pub bases: Vec<AlgebraAngle>,
    pub links: Vec<Link>,
    /// {T} in {N} and {0} in {B}: products of their parts (empty for a URDF robot, whose
    /// tool is in `urdf`).
    pub tool: Vec<FixedFrame>,
    pub base: Vec<FixedFrame>,
    pub task: Option<Task>,
    pub outputs: Outputs,
    /// Each variable's (lower, upper) limit from a DH table's `limits:` entry (a URDF's are
    /// in `urdf`).
    pub limits: Option<Vec<Option<(f64, f64)>>>,
    /// Set when the robot comes from a URDF (then `links`, `tool` and `base` are empty).
    pub urdf: Option<UrdfChain>,
    /// What the snapping rule changed, for `SYMBOLIC.snapped`.
    pub snapped: Vec<String>,
    /// Set when the robot is a tree (`tips:`): then `links`, `tool`, `base` and `urdf` are
    /// empty, `joints` are the tree's moving joints and every angle is a joint's own.
    pub tree: Option<Tree>,
    /// A DH table's named frames (`frames:`): name, link frame {i}, its place in {i}.
    pub named_frames: Vec<(Ident, usize, FixedFrame)>,
    /// A DH table's `masses:`, each link's (mass, centre in its frame).
    pub masses: Option<Vec<(f64, [Number; 3])>>,
    /// A DH table with named frames or masses, as a tree ({B}, {0}, {1}..{N}, then the named
    /// frames): its tree methods beside the chain's.
    pub frames_tree: Option<Tree>,
    /// Set when the kinematics are given as expressions (`forward:` or `transform:`): then
    /// `links`, `tool`, `base` and `urdf` are empty and every angle is a revolute joint's.
    pub expressions: Option<crate::lower::expr::Expressions>,
}

impl Robot {
    /// Each joint's (lower, upper) position limit, from `limits:` or the URDF.
    pub fn joint_limits(&self) -> Option<&[Option<(f64, f64)>]> {
        self.limits.as_deref().or(self.urdf.as_ref().map(|u| u.limits.as_slice())).or(self.tree.as_ref().map(|t| t.limits.as_slice()))
    }

    /// The number of the methods' variables (the joints, but for mimic joints).
    pub fn dof(&self) -> usize {
        self.variables.len()
    }

    /// Whether every joint is moved by its own variable (no mimic joints).
    pub fn direct(&self) -> bool {
        self.joints.len() == self.variables.len() && self.joints.iter().enumerate().all(|(i, j)| j.drive == Drive::own(i))
    }

    /// dtheta/dq of a revolute joint, dd/dq of a prismatic one: +1 (`q`) or -1 (`-q`).
    pub fn joint_sign(&self, joint: usize) -> i8 {
        self.joints.get(joint).map(|j| j.sign).unwrap_or(1)
    }

    /// How the joint's motion scales with its variable (+1 for `q`, -1 for `-q`), as a
    /// rational for the algebra.
    pub fn joint_scale(&self, joint: usize) -> crate::symbolic::number::Number {
        crate::symbolic::number::Number::int(i128::from(self.joint_sign(joint)))
    }

    /// The named angle of a revolute joint.
    pub fn joint_angle(&self, joint: usize) -> Option<usize> {
        self.angles.iter().position(|a| matches!(a.source, AngleSource::Joint { joint: j, .. } if j == joint))
    }

    /// d(base angle)/dq_joint for every base angle of the algebra: the joint's sign where the
    /// base's sum holds the joint's angle, else 0.
    pub fn angle_rates(&self, joint: usize) -> Vec<i8> {
        let named = self.joint_angle(joint);
        let sign = self.joint_sign(joint);
        self.bases
            .iter()
            .map(|b| b.terms.iter().filter(|(a, _)| Some(*a) == named).map(|(_, k)| k * sign).sum())
            .collect()
    }

    /// The algebra's angles as identity sums of the named ones (before `lower` merges
    /// parallel axes).
    pub fn identity_bases(angles: &[BaseAngle]) -> Vec<AlgebraAngle> {
        (0..angles.len()).map(|i| AlgebraAngle { terms: vec![(i, 1)] }).collect()
    }

    pub fn names(&self) -> crate::symbolic::display::Names {
        crate::symbolic::display::Names {
            params: self.params.iter().map(|p| p.to_string()).collect(),
            angles: self.angles.iter().map(|a| a.label.clone()).collect(),
            bases: self.bases.iter().map(|b| b.terms.clone()).collect(),
            joints: self.joints.iter().map(|j| j.name.to_string()).collect(),
        }
    }
}
