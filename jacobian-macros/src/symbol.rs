//! The keywords of the `robot!` input, in one place.

pub const CONVENTION: &str = "convention";
pub const PARAMS: &str = "params";
pub const LINKS: &str = "links";
pub const TOOL: &str = "tool";
pub const BASE: &str = "base";
pub const TASK: &str = "task";
pub const KEYS: [&str; 6] = [CONVENTION, PARAMS, LINKS, TOOL, BASE, TASK];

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

pub const TASK_ROWS: [&str; 6] = ["vx", "vy", "vz", "wx", "wy", "wz"];
pub const FRAME_BASE: &str = "base";
pub const FRAME_TOOL: &str = "tool";

/// The largest robot the macro accepts (the engine's angle table has room for this many
/// joints plus constant angles; nalgebra's fixed-size matrices and the cost of the algebra
/// grow beyond it).
pub const MAX_JOINTS: usize = 12;
