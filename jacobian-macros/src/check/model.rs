//! What `check` produces: [`Checked`], every declaration validated and the geometry as plain
//! numbers (DH cells as [`Offset`]s, a URDF chain as origins and axes). Nothing here can be
//! malformed: every joint has a variable, every cell a value. `lower` turns it into the
//! algebra's types (`lower/model.rs`).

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


/// A constant angle after the snapping rule (`snap.rs`): exact quarter turns, or the radians
/// as written.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum ConstAngle {
    Quarter(u8),
    Radians(Number),
}

/// A URDF joint's `<origin>`, checked: Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll), `rpy` as
/// [roll, pitch, yaw].
#[derive(Clone)]
pub struct Origin {
    pub xyz: [Number; 3],
    pub rpy: [ConstAngle; 3],
}

/// A URDF joint's axis, checked: a coordinate axis (exactly, after the snapping rule) or an
/// oblique unit vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum JointAxis {
    Coordinate { axis: usize, negative: bool },
    Oblique([f64; 3]),
}

/// A movable joint of a URDF chain: the origins of the fixed joints just before it, its own
/// origin, and its axis (a unit vector).
pub struct UrdfSegment {
    pub fixed: Vec<Origin>,
    pub origin: Origin,
    pub axis: JointAxis,
}

/// A URDF chain from `base` to `tip`, checked.
pub struct UrdfPath {
    /// The file's absolute path.
    pub file: String,
    pub segments: Vec<UrdfSegment>,
    /// The fixed joints after the last movable one (to the tip).
    pub tail: Vec<Origin>,
    pub limits: Vec<Option<(f64, f64)>>,
    /// What the snapping rule changed, as text for `SYMBOLIC.snapped`.
    pub snapped: Vec<String>,
}

/// A URDF read as a tree (`tips:`), checked: the base and every link below it.
pub struct TreePath {
    /// The file's absolute path.
    pub file: String,
    /// The base first, then every link below it depth first (children in the file's order):
    /// a link's parent comes before it.
    pub links: Vec<TreeLink>,
    /// The frames `tips:` names: the name as written and the link (index into `links`).
    pub tips: Vec<(Ident, usize)>,
    /// The base is a free body (`floating_base;`).
    pub floating: bool,
    /// Each variable's (lower, upper) limits from the file.
    pub limits: Vec<Option<(f64, f64)>>,
    /// Each variable's URDF joint name, as the file writes it.
    pub joint_names: Vec<String>,
    /// What the snapping rule changed, as text for `SYMBOLIC.snapped`.
    pub snapped: Vec<String>,
    pub outputs: TreeOutputs,
}

/// A link of a tree.
pub struct TreeLink {
    /// The URDF link's name.
    pub name: String,
    /// The parent link (index into `TreePath::links`), the joint's `<origin>` and how it moves;
    /// `None` for the base.
    pub parent: Option<(usize, Origin, Motion)>,
    /// The mass the tree's mass properties count (0 for a link without `<inertial>`, and for a
    /// link rigidly attached to a fixed base) and its centre in the link's frame.
    pub mass: f64,
    pub com: [Number; 3],
}

/// How a tree's joint moves.
#[derive(Clone, Copy)]
pub enum Motion {
    /// Off every tip's path (or fixed): locked at zero.
    Locked,
    /// On a tip's path: joint `joint` of `Checked::joints`, about (or along) `axis`.
    Moves { joint: usize, axis: JointAxis },
}

/// Which of a tree's optional methods to generate (`forward_<frame>` and `jacobian_<frame>`
/// always are).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct TreeOutputs {
    pub frame_poses: bool,
    pub frame_jacobians: bool,
    pub center_of_mass: bool,
    pub com_jacobian: bool,
    pub gravity_torques: bool,
}

impl TreeOutputs {
    pub const ALL: TreeOutputs = TreeOutputs { frame_poses: true, frame_jacobians: true, center_of_mass: true, com_jacobian: true, gravity_torques: true };

    /// Whether any method needs the masses.
    pub fn mass(&self) -> bool {
        self.center_of_mass || self.com_jacobian || self.gravity_torques
    }
}

/// A checked robot's geometry: a DH table's rows, or a URDF chain.
// One value per expansion, moved once into `lower`: its size does not matter.
#[allow(clippy::large_enum_variant)]
pub enum Geometry {
    /// The rows, and the constant transforms `tool` ({T} in {N}) and `base` ({0} in {B}),
    /// each a product of its parts in order (empty: the identity).
    Table { links: Vec<Cells>, tool: Vec<FrameCells>, base: Vec<FrameCells> },
    Urdf(UrdfPath),
    Tree(TreePath),
    /// `joints:` with `forward:` or `transform:`.
    Expressions(crate::check::expr::Expressions),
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
    /// What the snapping rule (`snap.rs`) changed, as text for `SYMBOLIC.snapped`.
    pub snapped: Vec<String>,
    /// A DH table's named frames (`frames:`): name, link frame {i}, origin in {i}.
    pub frames: Vec<(Ident, usize, FrameCells)>,
    /// A DH table's `masses:`: each link's (mass, centre in its frame).
    pub masses: Option<Vec<(f64, [Number; 3])>>,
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
    /// The task entry's brackets, for errors about the task as a whole.
    pub span: proc_macro2::Span,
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
