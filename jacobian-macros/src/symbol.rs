//! The keywords of the `robot!` input, in one place.

pub const CONVENTION: &str = "convention";
pub const PARAMS: &str = "params";
pub const LINKS: &str = "links";
pub const TOOL: &str = "tool";
pub const BASE: &str = "base";
pub const TASK: &str = "task";
pub const URDF: &str = "urdf";
pub const TIP: &str = "tip";
pub const KEYS: [&str; 7] = [CONVENTION, PARAMS, LINKS, TOOL, BASE, TASK, URDF];

pub const MODIFIED: &str = "modified";
pub const STANDARD: &str = "standard";

pub const ALPHA: &str = "alpha";
pub const A: &str = "a";
pub const D: &str = "d";
pub const THETA: &str = "theta";
pub const COLUMNS: [&str; 4] = [ALPHA, A, D, THETA];

pub const PI: &str = "pi";
pub const DEG: &str = "deg";
pub const RAD: &str = "rad";

/// Task rows: the geometric Jacobian's six, then the rates of two Euler-angle sets of the
/// tool's orientation in the base frame (analytic Jacobians): roll-pitch-yaw
/// (R = Rz(yaw) Ry(pitch) Rx(roll)) and ZYZ (R = Rz(phi) Ry(theta) Rz(psi)).
pub const TASK_ROWS: [&str; 12] = ["vx", "vy", "vz", "wx", "wy", "wz", "roll", "pitch", "yaw", "phi", "theta", "psi"];
pub const FRAME_BASE: &str = "base";
pub const FRAME_TOOL: &str = "tool";

/// The largest robot the macro accepts (the engine's angle table has room for this many
/// joints plus constant angles; nalgebra's fixed-size matrices and the cost of the algebra
/// grow beyond it).
pub const MAX_JOINTS: usize = 12;
