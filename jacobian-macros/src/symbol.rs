//! The keywords of the `robot!` input, in one place, and how their misspellings are
//! recognised for "did you mean" hints.

use syn::Ident;

pub const CONVENTION: &str = "convention";
pub const PARAMS: &str = "params";
pub const LINKS: &str = "links";
pub const TOOL: &str = "tool";
pub const BASE: &str = "base";
pub const TASK: &str = "task";
pub const GENERATE: &str = "generate";
pub const URDF: &str = "urdf";
pub const TIP: &str = "tip";
/// The parts of an origin in `tool:` and `base:`, as a URDF `<origin>` writes them.
pub const XYZ: &str = "xyz";
pub const RPY: &str = "rpy";
pub const LIMITS: &str = "limits";
pub const SNAP: &str = "snap";
/// A URDF read as a tree: `tips: [fl = "FL_FOOT", ...];` names the frames wanted.
pub const TIPS: &str = "tips";
/// `floating_base;`: the tree's base is a free body, whose pose the methods take first.
pub const FLOATING_BASE: &str = "floating_base";
/// A DH table's named frames, each rigidly attached to a link: `frames: [camera = 4 xyz(..) rpy(..)];`.
pub const FRAMES: &str = "frames";
/// Names a DH table's frame may not have: `forward_<name>` or `jacobian_<name>` would be a
/// method the chain already has (`jacobian_tool`, `jacobian_sin_cos`, `jacobian_dot`, ..).
pub const RESERVED_FRAME_NAMES: [&str; 5] = ["tool", "sin_cos", "dot", "dot_qd", "dot_qd_sin_cos"];
/// A DH table's link masses and centres: `masses: [(2.0, 0, 0, 0.1), ...];`, one per link.
pub const MASSES: &str = "masses";
/// Forward kinematics given as expressions instead of a table: the variables, then either the
/// outputs (`forward: [px = .., phi = ..];`) or the tool's 4 x 4 pose (`transform: [[..], ..];`).
pub const JOINTS: &str = "joints";
pub const FORWARD: &str = "forward";
pub const TRANSFORM: &str = "transform";
pub const REVOLUTE: &str = "revolute";
pub const PRISMATIC: &str = "prismatic";
/// The functions an expression may call, each with its number of arguments (`log` is the
/// natural logarithm, as `ln`).
pub const FUNCTIONS: [(&str, usize); 11] = [("sin", 1), ("cos", 1), ("tan", 1), ("sqrt", 1), ("atan2", 2), ("exp", 1), ("ln", 1), ("log", 1), ("atan", 1), ("asin", 1), ("acos", 1)];
pub const KEYS: [&str; 17] = [CONVENTION, PARAMS, LINKS, TOOL, BASE, TASK, GENERATE, URDF, LIMITS, SNAP, TIPS, FLOATING_BASE, FRAMES, MASSES, JOINTS, FORWARD, TRANSFORM];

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

/// The optional methods a `generate:` entry may name: the first four need a square task, the
/// second-order ones any robot, the gradient a redundant task.
pub const DET: &str = "det";
pub const INVERSE: &str = "inverse";
pub const JOINT_RATES: &str = "joint_rates";
pub const SINGULARITY: &str = "singularity";
pub const JACOBIAN_DOT: &str = "jacobian_dot";
pub const JACOBIAN_DOT_QD: &str = "jacobian_dot_qd";
pub const HESSIAN: &str = "hessian";
pub const LINK_POSES: &str = "link_poses";
pub const LINK_JACOBIANS: &str = "link_jacobians";
pub const MANIPULABILITY_GRADIENT: &str = "manipulability_gradient";
pub const OUTPUTS: [&str; 10] = [DET, INVERSE, JOINT_RATES, SINGULARITY, JACOBIAN_DOT, JACOBIAN_DOT_QD, HESSIAN, LINK_POSES, LINK_JACOBIANS, MANIPULABILITY_GRADIENT];

/// The methods of a tree (`tips:`) that `generate:` may name: every frame at once, and the
/// mass properties, which need the file's `<inertial>`s. (`forward_<frame>` and
/// `jacobian_<frame>` are always generated.)
pub const FRAME_POSES: &str = "frame_poses";
pub const FRAME_JACOBIANS: &str = "frame_jacobians";
pub const CENTER_OF_MASS: &str = "center_of_mass";
pub const COM_JACOBIAN: &str = "com_jacobian";
pub const GRAVITY_TORQUES: &str = "gravity_torques";
pub const TREE_OUTPUTS: [&str; 5] = [FRAME_POSES, FRAME_JACOBIANS, CENTER_OF_MASS, COM_JACOBIAN, GRAVITY_TORQUES];

/// The most joints a tree (`tips:`) may move: a humanoid with two five-fingered hands has
/// about 60. A tree is always composed link by link (its cost is linear in the joints), and
/// what limits it is the generated fixed-size matrices on the stack: with a floating base the
/// CoM Jacobian of 60 joints is 3 x 66, each frame's Jacobian 6 x 66 (3.1 KB of f64).
pub const MAX_TREE_JOINTS: usize = 60;

/// The most frames `tips:` may name.
pub const MAX_TIPS: usize = 16;

/// The largest robot the macro accepts: a humanoid's foot-to-hand chain has 14 to 16 joints,
/// a snake arm a few more. The limit is the engine's angle table (`symbolic::poly::MAX_ANGLES`:
/// one angle per revolute joint plus constant angles with parameters) and the generated
/// fixed-size matrices, which live on the stack (a 6 x 20 Jacobian is 960 bytes of f64, the
/// inverse of a 20-row task 3.2 KB); the derivation's cost is not the limit (it falls back to
/// composing the chain link by link, linear in the joints).
pub const MAX_JOINTS: usize = 20;

/// The nearest candidate within edit distance 2 (a transposition counts 1), for "did you
/// mean" hints.
pub fn nearest<'a>(word: &str, candidates: impl IntoIterator<Item = &'a str>) -> Option<&'a str> {
    candidates
        .into_iter()
        .map(|c| (edit_distance(word, c), c))
        .filter(|&(d, c)| d <= 2 && d < c.chars().count().max(word.chars().count()))
        .min_by_key(|&(d, _)| d)
        .map(|(_, c)| c)
}

/// Optimal string alignment distance: Levenshtein plus adjacent transpositions.
fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut d = vec![vec![0usize; b.len() + 1]; a.len() + 1];
    for (i, row) in d.iter_mut().enumerate() {
        row[0] = i;
    }
    for (j, cell) in d[0].iter_mut().enumerate() {
        *cell = j;
    }
    for i in 1..=a.len() {
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            let mut best = (d[i - 1][j] + 1).min(d[i][j - 1] + 1).min(d[i - 1][j - 1] + cost);
            if i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1] {
                best = best.min(d[i - 2][j - 2] + 1);
            }
            d[i][j] = best;
        }
    }
    d[a.len()][b.len()]
}

/// What a header cell that is not a column name probably means: `th` -> `theta`,
/// `alpha_i` -> `alpha`, and the Greek letters.
pub fn column_alias(name: &str) -> Option<&'static str> {
    match name {
        "α" | "alp" => return Some(ALPHA),
        "θ" | "th" | "q" => return Some(THETA),
        _ => {}
    }
    let stem = name.split('_').next().unwrap_or(name);
    COLUMNS.iter().copied().find(|c| *c == stem && stem != name).or_else(|| nearest(name, COLUMNS))
}

/// The leading letters of a name: `d` for `d33`, `q` for `q3`.
pub fn letters(name: &str) -> &str {
    name.trim_end_matches(|c: char| c.is_ascii_digit() || c == '_')
}

/// The declared parameter a name is a misspelling of: close in spelling and with the same
/// leading letters (`d33` for `d3`, `lenght1` for `length1`, but not `q3` for `d3`).
pub fn typo_of<'a>(name: &str, params: &'a [Ident]) -> Option<&'a Ident> {
    params.iter().find(|p| {
        let p = p.to_string();
        let d = edit_distance(name, &p);
        d > 0 && d <= 2 && (letters(name) == letters(&p) || (d == 1 && name.chars().count() >= 4))
    })
}

/// The optional method a misspelt `generate` item means: `jointrates`, `determinant`, `inv`.
pub fn output_alias(name: &str) -> Option<&'static str> {
    let lower = name.to_lowercase();
    match lower.as_str() {
        "rates" | "joint_velocities" | "inverse_kinematics" | "ik" => return Some(JOINT_RATES),
        "singular" | "singularities" | "singularity_check" => return Some(SINGULARITY),
        "determinant" | "jacobian_det" => return Some(DET),
        _ => {}
    }
    nearest(&lower, OUTPUTS).or_else(|| {
        OUTPUTS.iter().copied().find(|k| lower.len() >= 3 && (k.starts_with(lower.as_str()) || lower.starts_with(k)))
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use proc_macro2::Span;

    #[test]
    fn nearest_suggests_close_names_only() {
        assert_eq!(nearest("l11", ["l1", "l2"]), Some("l1"));
        assert_eq!(nearest("modifed", [MODIFIED, STANDARD]), Some("modified"));
        assert_eq!(nearest("zzz", ["l1", "l2"]), None);
        assert_eq!(nearest("thtea", COLUMNS), Some("theta"));
    }

    #[test]
    fn typos_keep_their_leading_letters() {
        let params: Vec<Ident> = ["d3", "length1"].iter().map(|p| Ident::new(p, Span::call_site())).collect();
        assert_eq!(typo_of("d33", &params).map(|p| p.to_string()).as_deref(), Some("d3"));
        assert_eq!(typo_of("lenght1", &params).map(|p| p.to_string()).as_deref(), Some("length1"));
        assert!(typo_of("q3", &params).is_none());
    }

    #[test]
    fn column_aliases() {
        assert_eq!(column_alias("th"), Some("theta"));
        assert_eq!(column_alias("alpha_i"), Some("alpha"));
        assert_eq!(column_alias("θ"), Some("theta"));
        assert_eq!(column_alias("zzz"), None);
    }
}
