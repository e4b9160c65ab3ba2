//! The robot between the stages: [`Checked`] is what `check` produces (every declaration
//! validated, the geometry as plain numbers: DH cells as [`Offset`]s, a URDF chain as
//! origins and axes), and [`Robot`] what `lower` makes of it in the algebra's types (link
//! cells as `TrigCell`s and `Poly`s over the algebra's angles), which the kinematics and
//! code generation consume. Nothing here can be malformed: every joint has a variable,
//! every cell a value.

use crate::symbolic::poly::{trig_of_sum, Angle, Atom, Poly, TrigFn};
use crate::symbolic::number::Number;
use syn::{Attribute, Ident, Visibility};

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum Convention {
    /// Craig: Rx(alpha_{i-1}) Tx(a_{i-1}) Rz(theta_i) Tz(d_i).
    Modified,
    /// Rz(theta_i) Tz(d_i) Tx(a_i) Rx(alpha_i).
    Standard,
    /// From a URDF file: each link frame {i} has joint i's axis as its z axis (see `urdf.rs`),
    /// so the Jacobian's columns are taken as in the modified convention.
    Urdf,
}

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

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum JointKind {
    Revolute,
    Prismatic,
}

/// A joint of the chain: one per link frame (row of the table, movable joint of the URDF).
pub struct Joint {
    pub name: Ident,
    pub kind: JointKind,
    /// How the variable enters its cell: `q` (+1) or `-q` (-1).
    pub sign: i8,
    /// Which of the methods' variables moves it, and how.
    pub drive: Drive,
}

/// A joint's position in the methods' variables: `multiplier * q[variable] + offset`. The
/// identity for every joint but a URDF `<mimic>` joint, which moves with its leader's
/// variable, so that the methods take only the independent joints and the leader's Jacobian
/// column includes the mimic's (the chain rule: `kinematics::to_variables`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Drive {
    pub variable: usize,
    pub multiplier: Number,
    pub offset: Number,
}

impl Drive {
    /// Joint `variable` moved by its own variable.
    pub fn own(variable: usize) -> Drive {
        Drive { variable, multiplier: Number::ONE, offset: Number::ZERO }
    }

    pub fn is_own(&self) -> bool {
        self.multiplier == Number::ONE && self.offset.is_zero()
    }
}

/// A variable of the generated methods, `q[i]`: a joint that moves on its own (a mimic
/// joint's leader among them, even when the leader is off the chain).
pub struct Variable {
    pub name: Ident,
    pub kind: JointKind,
}

/// A constant angle offset: `radians + pi_multiple * pi + sum(coef * param)`.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Offset {
    pub radians: Number,
    pub pi: Number,
    pub params: Vec<(usize, Number)>,
}

impl Offset {
    pub fn is_zero(&self) -> bool {
        self.radians.is_zero() && self.pi.is_zero() && self.params.is_empty()
    }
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

/// One checked row of the table (or the tool or base row): each cell a constant offset (a
/// length's `pi` is zero), without the joint's own variable, which `Checked::joints` gives
/// (row i is joint i; a revolute joint moves `theta`, a prismatic one `d`, with its sign).
pub struct Cells {
    pub alpha: Offset,
    pub a: Offset,
    pub d: Offset,
    pub theta: Offset,
}

/// A part of a constant transform, checked: a row in the table's columns, or an origin
/// Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll) (`xyz` lengths, `rpy` [roll, pitch, yaw] angles).
// A few per robot (clippy's size lint is for many): boxing would only add noise.
#[allow(clippy::large_enum_variant)]
pub enum FrameCells {
    Row(Cells),
    Origin { xyz: [Offset; 3], rpy: [Offset; 3] },
}

/// A part of a constant transform in the algebra's types.
#[allow(clippy::large_enum_variant)] // as FrameCells
pub enum FixedFrame {
    Link(Link),
    Steps(Vec<Step>),
}

/// A URDF joint's `<origin>`: xyz, and rpy both as the f64 (for the quarter-turn test) and
/// as the number written.
#[derive(Clone)]
pub struct Origin {
    pub xyz: [Number; 3],
    pub rpy: [(f64, Number); 3],
}

/// A movable joint of a URDF chain: the origins of the fixed joints just before it, its own
/// origin, and its axis (a unit vector).
pub struct UrdfSegment {
    pub fixed: Vec<Origin>,
    pub origin: Origin,
    pub axis: [f64; 3],
}

/// A URDF chain from `base` to `tip`, checked.
pub struct UrdfPath {
    /// The file's absolute path.
    pub file: String,
    pub segments: Vec<UrdfSegment>,
    /// The fixed joints after the last movable one (to the tip).
    pub tail: Vec<Origin>,
    pub limits: Vec<Option<(f64, f64)>>,
}

/// A checked robot's geometry: a DH table's rows, or a URDF chain.
// One value per expansion, moved once into `lower`: its size does not matter.
#[allow(clippy::large_enum_variant)]
pub enum Geometry {
    /// The rows, and the constant transforms `tool` ({T} in {N}) and `base` ({0} in {B}),
    /// each a product of its parts in order (empty: the identity).
    Table { links: Vec<Cells>, tool: Vec<FrameCells>, base: Vec<FrameCells> },
    Urdf(UrdfPath),
}

/// What `check` produces; `lower` turns it into a [`Robot`].
pub struct Checked {
    pub attrs: Vec<Attribute>,
    pub vis: Visibility,
    pub name: Ident,
    pub convention: Convention,
    pub params: Vec<Ident>,
    pub joints: Vec<Joint>,
    pub variables: Vec<Variable>,
    pub task: Option<Task>,
    pub outputs: Outputs,
    /// From a DH table's `limits:` entry (a URDF's are in its path).
    pub limits: Option<Vec<Option<(f64, f64)>>>,
    pub geometry: Geometry,
}

/// One row of the table (or the constant tool/base frame) in the algebra's types.
pub struct Link {
    pub alpha: TrigCell,
    pub a: Poly,
    pub d: Poly,
    pub theta: TrigCell,
}

#[derive(Clone, Copy, PartialEq, Eq, Debug)]
pub enum TaskFrame {
    Base,
    Tool,
}

pub struct Task {
    /// Indices into [vx, vy, vz, wx, wy, wz].
    pub rows: Vec<usize>,
    pub frame: TaskFrame,
}

/// Which optional methods to generate. Without a `generate:` entry, everything that applies
/// (square tasks get det, inverse, joint rates and singularity checks; every robot the
/// second-order methods; redundant tasks the manipulability gradient).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Outputs {
    pub det: bool,
    pub inverse: bool,
    pub joint_rates: bool,
    pub singularity: bool,
    pub second_order: SecondOrder,
}

/// The second-order methods wanted (`jacobian_dot_qd` with its `_sin_cos` variant).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SecondOrder {
    pub jacobian_dot: bool,
    pub jacobian_dot_qd: bool,
    pub hessian: bool,
    pub link_poses: bool,
    pub link_jacobians: bool,
    pub manipulability_gradient: bool,
}

impl SecondOrder {
    pub const ALL: SecondOrder = SecondOrder { jacobian_dot: true, jacobian_dot_qd: true, hessian: true, link_poses: true, link_jacobians: true, manipulability_gradient: true };
    pub const NONE: SecondOrder = SecondOrder { jacobian_dot: false, jacobian_dot_qd: false, hessian: false, link_poses: false, link_jacobians: false, manipulability_gradient: false };
}

impl Outputs {
    pub const ALL: Outputs = Outputs { det: true, inverse: true, joint_rates: true, singularity: true, second_order: SecondOrder::ALL };
    pub const NONE: Outputs = Outputs { det: false, inverse: false, joint_rates: false, singularity: false, second_order: SecondOrder::NONE };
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
}

impl Robot {
    /// Each joint's (lower, upper) position limit, from `limits:` or the URDF.
    pub fn joint_limits(&self) -> Option<&[Option<(f64, f64)>]> {
        self.limits.as_deref().or(self.urdf.as_ref().map(|u| u.limits.as_slice()))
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
