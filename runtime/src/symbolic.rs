//! The closed forms a `robot!` derived, as text: what `cargo doc` shows and what users
//! snapshot-test with insta. Every entry is an expression in the textbook's notation:
//! `s1`, `c12` are sin(theta1), cos(theta1 + theta2); parameters and joint variables go by
//! the names written in the table.

use core::fmt;

/// A matrix of expressions, row by row.
pub type Rows = &'static [&'static [&'static str]];

/// Everything the macro derived for one robot.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Symbolic {
    /// The struct's name.
    pub name: &'static str,
    /// `modified` (Craig) or `standard`.
    pub convention: &'static str,
    /// The joint variables, in order.
    pub joints: &'static [&'static str],
    /// What each angle symbol stands for, e.g. `th2 = q2 - pi/2`.
    pub angles: &'static [&'static str],
    /// The constant angles and joint axes taken as exact quarter turns although not written
    /// exactly: within the rounding of their digits (`1.5707963267949` as pi/2), or within the
    /// input's `snap:` tolerance. Every other number is taken as written.
    pub snapped: &'static [&'static str],
    /// The tool origin in the base frame: px, py, pz.
    pub position: [&'static str; 3],
    /// The tool orientation in the base frame, row by row.
    pub rotation: [[&'static str; 3]; 3],
    /// The geometric Jacobian in the base frame (Craig's 0J), rows vx, vy, vz, wx, wy, wz.
    pub jacobian: Rows,
    /// The same expressed in the tool frame (Craig's NJ).
    pub jacobian_tool: Rows,
    /// Static joint torques tau = J^T F for a wrench [fx, fy, fz, nx, ny, nz] at the tool
    /// origin in the base frame, one entry per joint.
    pub joint_torques: &'static [&'static str],
    /// The same for a wrench expressed in the tool frame (Craig's ^N F).
    pub joint_torques_tool: &'static [&'static str],
    /// dJ/dt of the base Jacobian, entries in the joint rates (`qd1`, ...), for arms of up to
    /// three joints with closed forms (empty otherwise: `jacobian_dot`'s rustdoc gives the
    /// formula it computes).
    pub jacobian_dot: Rows,
    /// The declared task, if any.
    pub task: Option<SymbolicTask>,
    /// What the derivation noticed about the input, e.g. a joint that appears in none of the
    /// expressions of a `transform:` (its Jacobian column is zero).
    pub notes: &'static [&'static str],
    /// What each generated closed-form method costs per call.
    pub costs: &'static [Cost],
}

impl Symbolic {
    /// What `SYMBOLIC` is for a `robot!` that reported an error: the crate does not compile
    /// then, and this only keeps uses of `SYMBOLIC` from adding errors of their own.
    #[doc(hidden)]
    pub const UNAVAILABLE: Symbolic = Symbolic {
        name: "",
        convention: "",
        joints: &[],
        angles: &[],
        snapped: &[],
        position: ["", "", ""],
        rotation: [["", "", ""], ["", "", ""], ["", "", ""]],
        jacobian: &[],
        jacobian_tool: &[],
        joint_torques: &[],
        joint_torques_tool: &[],
        jacobian_dot: &[],
        task: None,
        notes: &[],
        costs: &[],
    };

    /// The cost of the generated method `method`, if it is closed-form.
    pub fn cost(&self, method: &str) -> Option<Cost> {
        self.costs.iter().copied().find(|c| c.method == method)
    }
}

/// Operation counts of one generated method, counted as SymForce counts them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Cost {
    /// The method's name.
    pub method: &'static str,
    /// Additions and subtractions.
    pub add: usize,
    /// Multiplications.
    pub mul: usize,
    /// Divisions.
    pub div: usize,
    /// Negations and absolute values.
    pub neg: usize,
    /// `sin_cos` calls (one sine and one cosine each).
    pub sin_cos: usize,
}

impl Cost {
    /// All operations, with a sine and a cosine counted as one op each (SymForce's count).
    pub fn total(&self) -> usize {
        self.add + self.mul + self.div + self.neg + 2 * self.sin_cos
    }
}

/// The task Jacobian and, when it is square, its determinant, inverse and singularities.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SymbolicTask {
    /// The task rows, e.g. `["vx", "vy"]`.
    pub rows: &'static [&'static str],
    /// `base` or `tool`.
    pub frame: &'static str,
    /// The M x N task Jacobian.
    pub jacobian: Rows,
    /// The determinant as a product of factors (square tasks).
    pub det: Option<&'static str>,
    /// The adjugate: inverse = adjugate / det (square tasks up to 3 x 3).
    pub adjugate: Option<Rows>,
    /// How `inverse` and `joint_rates` are computed.
    pub inverse_method: &'static str,
    /// One entry per factor of det that can vanish.
    pub singularities: &'static [SymbolicSingularity],
    /// Yoshikawa's manipulability sqrt(det(J J^T)) in closed form (redundant tasks of up to
    /// three rows).
    pub manipulability: Option<&'static str>,
}

/// One singular condition: a factor of det J and when it vanishes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SymbolicSingularity {
    /// The factor, e.g. `s2` or `a2*c2 + a3*c23 - d4*s23`.
    pub factor: &'static str,
    /// The condition in words, e.g. `s2 = 0: th2 = 0 or pi`.
    pub condition: &'static str,
}

/// `a, b, c` without allocating (the crate is no_std).
fn write_joined(f: &mut fmt::Formatter<'_>, items: &[&str], separator: &str) -> fmt::Result {
    for (i, item) in items.iter().enumerate() {
        if i > 0 {
            f.write_str(separator)?;
        }
        f.write_str(item)?;
    }
    Ok(())
}

/// `{indent}{label}[a, b, c]` and a newline.
fn write_row(f: &mut fmt::Formatter<'_>, indent: &str, label: &str, row: &[&str]) -> fmt::Result {
    write!(f, "{indent}{label}[")?;
    write_joined(f, row, ", ")?;
    writeln!(f, "]")
}

fn write_rows(f: &mut fmt::Formatter<'_>, names: &[&str], rows: Rows) -> fmt::Result {
    for (name, row) in names.iter().zip(rows.iter()) {
        write!(f, "  {name}: ")?;
        write_row(f, "", "", row)?;
    }
    Ok(())
}

const SIX: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];

impl fmt::Display for Symbolic {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.convention {
            "transform" => write!(f, "{} (given as a transform, joints ", self.name)?,
            convention => write!(f, "{} ({convention} DH, joints ", self.name)?,
        }
        write_joined(f, self.joints, ", ")?;
        writeln!(f, ")")?;
        write!(f, "angles: ")?;
        write_joined(f, self.angles, "; ")?;
        writeln!(f)?;
        if !self.snapped.is_empty() {
            writeln!(f, "taken as exact quarter turns:")?;
            for s in self.snapped {
                writeln!(f, "  {s}")?;
            }
        }
        writeln!(f, "position (base frame):")?;
        for (axis, e) in ["px", "py", "pz"].iter().zip(self.position) {
            writeln!(f, "  {axis} = {e}")?;
        }
        writeln!(f, "rotation (base frame):")?;
        for row in self.rotation {
            write_row(f, "  ", "", &row)?;
        }
        writeln!(f, "jacobian (base frame):")?;
        write_rows(f, &SIX, self.jacobian)?;
        writeln!(f, "jacobian_tool (tool frame):")?;
        write_rows(f, &SIX, self.jacobian_tool)?;
        for (title, torques) in [("base", self.joint_torques), ("tool", self.joint_torques_tool)] {
            writeln!(f, "joint_torques (wrench [fx, fy, fz, nx, ny, nz] in the {title} frame):")?;
            for (i, t) in torques.iter().enumerate() {
                writeln!(f, "  tau{} = {t}", i + 1)?;
            }
        }
        if !self.jacobian_dot.is_empty() {
            writeln!(f, "jacobian_dot (base frame, in the joint rates):")?;
            write_rows(f, &SIX, self.jacobian_dot)?;
        }
        if let Some(task) = &self.task {
            write!(f, "{task}")?;
        }
        for note in self.notes {
            writeln!(f, "note: {note}")?;
        }
        Ok(())
    }
}

/// What the macro derived for kinematics given as output expressions (`forward:`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SymbolicOutputs {
    /// The robot's struct name.
    pub name: &'static str,
    /// The joint variables, in the order of `q`.
    pub joints: &'static [&'static str],
    /// The outputs' names, e.g. `["px", "py", "phi"]`.
    pub outputs: &'static [&'static str],
    /// Each output as the engine normalised it (`c12` for cos(th1 + th2)).
    pub forward: &'static [&'static str],
    /// The M x N Jacobian of the outputs, dy_i/dq_j.
    pub jacobian: Rows,
    /// With as many outputs as joints: the determinant, the adjugate and the singular
    /// conditions (`rows` are the outputs); with fewer, up to three: the manipulability.
    pub task: Option<SymbolicTask>,
    /// What the derivation noticed, e.g. a joint that appears in no output (its column is
    /// zero).
    pub notes: &'static [&'static str],
    /// The closed-form methods' operation counts.
    pub costs: &'static [Cost],
}

impl SymbolicOutputs {
    /// The cost of the generated method `method`, if it is closed-form.
    pub fn cost(&self, method: &str) -> Option<Cost> {
        self.costs.iter().copied().find(|c| c.method == method)
    }
}

impl fmt::Display for SymbolicOutputs {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{} (given as outputs, joints ", self.name)?;
        write_joined(f, self.joints, ", ")?;
        writeln!(f, ")")?;
        writeln!(f, "forward:")?;
        for (name, e) in self.outputs.iter().zip(self.forward) {
            writeln!(f, "  {name} = {e}")?;
        }
        writeln!(f, "jacobian:")?;
        write_rows(f, self.outputs, self.jacobian)?;
        if let Some(task) = &self.task {
            write!(f, "{task}")?;
        }
        for note in self.notes {
            writeln!(f, "note: {note}")?;
        }
        Ok(())
    }
}

impl fmt::Display for SymbolicTask {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "task [")?;
        write_joined(f, self.rows, ", ")?;
        writeln!(f, "] in {}:", self.frame)?;
        write_rows(f, self.rows, self.jacobian)?;
        if let Some(det) = self.det {
            writeln!(f, "  det = {det}")?;
        }
        if let Some(adj) = self.adjugate {
            writeln!(f, "  inverse = adjugate / det, adjugate:")?;
            for row in adj {
                write_row(f, "    ", "", row)?;
            }
        }
        writeln!(f, "  inverse: {}", self.inverse_method)?;
        if let Some(m) = self.manipulability {
            writeln!(f, "  manipulability = {m}")?;
        }
        if !self.singularities.is_empty() {
            writeln!(f, "  singular when:")?;
            for s in self.singularities {
                writeln!(f, "    {}", s.condition)?;
            }
        }
        Ok(())
    }
}

/// The singular factor found by a generated `singularity` method.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Singularity<T> {
    /// Index into the task's `singularities`.
    pub index: usize,
    /// The factor that vanishes, as text.
    pub factor: &'static str,
    /// The condition, as text.
    pub condition: &'static str,
    /// The factor's value divided by its scale (the sum of its terms' magnitudes), so 0 at
    /// the singularity and at most 1 in magnitude.
    pub relative_value: T,
}

/// What the macro derived for a tree (`tips:`): each frame's path and Jacobian, and the mass
/// properties, as the generated code computes them. A tree is composed link by link, so its
/// entries are Whitney's quantities rather than expanded closed forms.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SymbolicTree {
    /// The struct's name.
    pub name: &'static str,
    /// The methods' variables in column order (after the base's six with a floating base).
    pub joints: &'static [&'static str],
    /// Whether the base is a free body whose pose the methods take first.
    pub floating_base: bool,
    /// Every frame `tips:` names, in order.
    pub frames: &'static [SymbolicFrame],
    /// The mass the mass properties count, in kg (0 without `<inertial>`s).
    pub total_mass: f64,
    /// The centre of mass, its Jacobian and the gravity torques, as formulas over the links
    /// (empty where not generated).
    pub mass_properties: &'static [&'static str],
    /// The constant angles and joint axes taken as exact quarter turns although not written
    /// exactly.
    pub snapped: &'static [&'static str],
    /// What each generated method costs per call.
    pub costs: &'static [Cost],
}

/// One frame of a tree.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SymbolicFrame {
    /// The name `tips:` gives it.
    pub name: &'static str,
    /// The URDF link it is.
    pub link: &'static str,
    /// The joints that move it, from the base out; every other column of its Jacobian is 0.
    pub path: &'static [&'static str],
    /// Its Jacobian's columns, as formulas.
    pub jacobian: &'static [&'static str],
}

impl fmt::Display for SymbolicTree {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let base = if self.floating_base { "floating base, then joints " } else { "fixed base, joints " };
        write!(f, "{} (URDF tree, {base}", self.name)?;
        write_joined(f, self.joints, ", ")?;
        writeln!(f, ")")?;
        if !self.snapped.is_empty() {
            writeln!(f, "taken as exact quarter turns:")?;
            for s in self.snapped {
                writeln!(f, "  {s}")?;
            }
        }
        for frame in self.frames {
            write!(f, "frame {} (link `{}`), moved by ", frame.name, frame.link)?;
            write_joined(f, frame.path, ", ")?;
            writeln!(f)?;
            for line in frame.jacobian {
                writeln!(f, "  {line}")?;
            }
        }
        if !self.mass_properties.is_empty() {
            writeln!(f, "mass properties (total mass {} kg):", self.total_mass)?;
            for line in self.mass_properties {
                writeln!(f, "  {line}")?;
            }
        }
        for c in self.costs {
            writeln!(f, "{}: {} add, {} mul, {} div, {} neg, {} sin_cos", c.method, c.add, c.mul, c.div, c.neg, c.sin_cos)?;
        }
        Ok(())
    }
}
