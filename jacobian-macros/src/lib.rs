//! The `robot!` macro of the `jacobian` crate. Use it through `jacobian::robot!`; the
//! runtime crate's documentation and the README describe the input.
//!
//! The stages, a folder each, called in this order by `expand`, each taking the previous
//! one's value (no stage imports a later one):
//! - `parse/`: tokens (and the URDF file the input names) -> `parse::ast::RobotInput`,
//!   keeping every span;
//! - `check/`: the rules -> `check::model::Checked`, every mistake at once, the geometry as
//!   plain numbers;
//! - `lower/`: -> `lower::model::Robot` in the algebra's types, with its angles chosen
//!   (running sums over parallel axes);
//! - `derive/`: the kinematics, the task and the Euler rates in exact algebra, within a
//!   budget -> `derive::Model`, or a clear error: all the mathematics happens here;
//! - `formulas/`: each method's arithmetic as an arena of expressions (closed forms or the
//!   chain link by link; the task's solves and guards);
//! - `codegen/`: the method table, signatures, `let` statements and docs -> tokens (and the
//!   stub on bad input).
//!
//! Under them `symbolic/` is the engine (numbers, polynomials, frames, matrices, the
//! budget), and `symbol.rs` the input's keywords. Everything below `lib.rs` works on
//! `proc_macro2`, so it can be tested and fuzzed (`tests/`).

// Index loops over 3 x 3 rotations and 6 x N Jacobians read as the formulas they implement
// (r[a][b] = sum_k p[a][k] l[k][b]); iterator chains would hide the indices.
#![allow(clippy::needless_range_loop)]

mod check;
mod codegen;
mod derive;
mod formulas;
mod lower;
mod parse;
mod symbol;
mod symbolic;

#[cfg(test)]
mod tests;

use proc_macro2::TokenStream;

/// Derives a robot's kinematics from its Denavit-Hartenberg table at compile time and emits a
/// struct with straight-line, allocation-free methods for them; see the `jacobian` crate.
///
/// ```text
/// robot! {
///     /// doc comments and attributes go on the generated struct
///     pub struct Name;                      // generic over the scalar: Name<T = f64>
///     convention: modified | standard;      // required
///     params: l1, l2, ...;                  // optional: symbolic parameters, public fields
///     links: [                              // required: one row per joint
///         (alpha, a, d, theta),             // header row: names the columns, in any order
///         (cell, cell, cell, cell),
///         ...
///     ];
///     tool: (cell, cell, cell, cell);       // optional: constant {T} in {N}, same columns,
///                                           // or rows `[(..), (..)]` applied in order, or
///                                           // `xyz(x, y, z) rpy(roll, pitch, yaw)` as URDF
///     base: (cell, cell, cell, cell);       // optional: constant {0} in {B}, same forms
///     task: [vx, vy, ..., wz] in base|tool; // optional: the task rows and their frame
///     generate: det, joint_rates, jacobian_dot_qd; // optional: which optional methods
///     limits: [(-170deg, 170deg), ...];    // optional: each joint's (lower, upper), JOINT_LIMITS
/// }
/// ```
///
/// - A cell is linear: numbers (`0.4318`, `1e-300`, `0.030309000000000003`), angles
///   (`-90deg`, `pi/2`, `1.5708`), parameters (`2*l1`) and sums (`q2 - 90deg`). Numbers are
///   exact where their digits fit and otherwise the f64 written. Each row has one joint variable, in `theta` (revolute) or `d`
///   (prismatic), written `q` or `-q` plus constants.
/// - `task` selects rows of the geometric Jacobian (`vx vy vz` linear, `wx wy wz` angular
///   velocity) in the base or tool frame. A square task (as many rows as joints) gets
///   `det`, `inverse`, `joint_rates` and `singularity`.
/// - `generate` names the optional methods wanted (the square-task `det`, `inverse`,
///   `joint_rates`, `singularity`; the second-order `jacobian_dot`, `jacobian_dot_qd`,
///   `hessian`, `link_poses`, `link_jacobians`; `manipulability_gradient`), so that a build
///   pays only for what it calls: `generate: joint_rates;` emits `joint_rates` and none of
///   the others, `generate: ;` none of them. Without the entry every method that applies is
///   generated. The square-task methods need a square task; for a redundant arm (fewer rows
///   than joints) use `jacobian::redundancy::{pseudo_inverse, min_norm_rates,
///   damped_least_squares}` on `task_jacobian` instead.
///
/// Mistakes are reported at the offending cell, all at once; on error the macro still emits
/// a stub of the struct so that its uses do not add errors of their own.
#[proc_macro]
pub fn robot(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    let input: TokenStream = input.into();
    match expand(input.clone()) {
        Ok(tokens) => tokens.into(),
        Err(e) => {
            let mut out = e.into_compile_error();
            out.extend(codegen::absolute_paths(codegen::stub(&input)));
            out.into()
        }
    }
}

/// The whole macro as a function on `proc_macro2` tokens: `Ok` or a `syn::Error`, never a
/// panic. The stages in order: parse -> check -> lower -> derive -> formulas -> emit.
pub(crate) fn expand(input: TokenStream) -> syn::Result<TokenStream> {
    expand_within(input, &symbolic::budget::Budget::new(derive::ALGEBRA_WORK, derive::ALGEBRA_TIME))
}

/// [`expand`] with the algebra's budget given (the tests give small ones).
pub(crate) fn expand_within(input: TokenStream, budget: &symbolic::budget::Budget) -> syn::Result<TokenStream> {
    symbolic::trig::forget();
    symbolic::func::forget();
    let out = expand_stages(input, budget);
    symbolic::trig::forget();
    symbolic::func::forget();
    out
}

/// The stages, in order (see [`expand`]).
fn expand_stages(input: TokenStream, budget: &symbolic::budget::Budget) -> syn::Result<TokenStream> {
    let parsed: parse::ast::RobotInput = syn::parse2(input)?;
    let robot = check::check(&parsed)?;
    let robot = lower::lower(robot);
    if let Some(tree) = &robot.tree {
        let model = derive::tree::derive(&robot, tree)?;
        let formulas = formulas::tree::formulas(&model);
        return Ok(codegen::tree::generate(&model, &formulas));
    }
    let model = derive::derive(&robot, budget)?;
    if let Some(outputs) = robot.expressions.as_ref().and_then(|e| e.outputs.as_ref()) {
        let polys: Vec<_> = outputs.iter().map(|(_, p)| p.clone()).collect();
        let formulas = formulas::expr::outputs(&model, &polys);
        return Ok(codegen::expr::generate(&model, &formulas));
    }
    let formulas = formulas::share::share(formulas::formulas(&model));
    let mut out = codegen::generate(&model, &formulas);
    // A DH table's named frames and masses: the tree methods beside the chain's.
    if let Some(tree) = &robot.frames_tree {
        let model = derive::tree::derive(&robot, tree)?;
        let formulas = formulas::tree::formulas(&model);
        out.extend(codegen::tree::table_items(&model, &formulas));
    }
    Ok(out)
}
