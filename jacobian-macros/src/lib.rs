//! The `robot!` macro of the `jacobian` crate. Use it through `jacobian::robot!`; the
//! runtime crate's documentation and the README describe the input.
//!
//! The stages, each a module taking the previous one's value (see [`expand`]):
//! `parse` (tokens -> `ast`), `check` (rules -> the checked `model::Robot`), `lower` (the
//! algebra's angles: running sums over parallel axes), `derive` (`kinematics` and `task`:
//! exact algebra with the engine in `symbolic`, within a `budget`), `codegen` (tokens out).
//! Everything below `lib.rs` works on `proc_macro2`, so it can be tested and fuzzed.

mod ast;
mod budget;
mod cell;
mod check;
mod codegen;
mod derive;
mod euler;
mod kinematics;
mod lower;
mod model;
mod parse;
mod symbol;
mod symbolic;
mod task;
mod urdf;

#[cfg(test)]
mod dh_proptests;
#[cfg(test)]
mod fuzz;
#[cfg(test)]
mod scaling;

use proc_macro2::{Delimiter, Literal, TokenStream, TokenTree};
use quote::quote;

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
///     tool: (cell, cell, cell, cell);       // optional: constant {T} in {N}, same columns
///     base: (cell, cell, cell, cell);       // optional: constant {0} in {B}, same columns
///     task: [vx, vy, ..., wz] in base|tool; // optional: the task rows and their frame
///     generate: det, inverse, joint_rates, singularity; // optional: which square-task methods
/// }
/// ```
///
/// - A cell is linear: numbers (`0.4318`), angles (`-90deg`, `pi/2`), parameters (`2*l1`)
///   and sums (`q2 - 90deg`). Each row has one joint variable, in `theta` (revolute) or `d`
///   (prismatic), written `q` or `-q` plus constants.
/// - `task` selects rows of the geometric Jacobian (`vx vy vz` linear, `wx wy wz` angular
///   velocity) in the base or tool frame. A square task (as many rows as joints) gets
///   `det`, `inverse`, `joint_rates` and `singularity`.
/// - `generate` names the square-task methods wanted, so that a firmware build pays only for
///   what it calls: `generate: joint_rates;` emits `joint_rates` and not the others, and
///   `generate: ;` none of them. Without the entry every method that applies is generated.
///   Each named method needs a square task; for a redundant arm (fewer rows than joints) use
///   `jacobian::redundancy::{pseudo_inverse, min_norm_rates, damped_least_squares}` on
///   `task_jacobian` instead.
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
            out.extend(codegen::absolute_paths(stub(&input)));
            out.into()
        }
    }
}

/// The whole macro as a function on `proc_macro2` tokens: `Ok` or a `syn::Error`, never a
/// panic. The stages in order: parse -> check -> lower -> derive -> emit.
pub(crate) fn expand(input: TokenStream) -> syn::Result<TokenStream> {
    expand_within(input, &budget::Budget::new(derive::ALGEBRA_WORK, derive::ALGEBRA_TIME))
}

/// [`expand`] with the algebra's budget given (the tests give small ones).
pub(crate) fn expand_within(input: TokenStream, budget: &budget::Budget) -> syn::Result<TokenStream> {
    let parsed: ast::RobotInput = syn::parse2(input)?;
    let robot = check::check(&parsed)?;
    let robot = lower::lower(robot);
    let model = derive::derive(&robot, budget)?;
    Ok(codegen::generate(&model))
}

/// What the stub needs, read from the raw tokens so that it works whatever failed to parse.
#[derive(Default)]
struct Shape {
    vis: TokenStream,
    name: Option<proc_macro2::Ident>,
    params: Vec<proc_macro2::Ident>,
    joints: Option<usize>,
    task_rows: Option<usize>,
}

fn shape(input: &TokenStream) -> Shape {
    let tokens: Vec<TokenTree> = input.clone().into_iter().collect();
    let mut out = Shape::default();
    let mut i = 0;
    while i < tokens.len() {
        match &tokens[i] {
            TokenTree::Ident(id) if id == "struct" && out.name.is_none() => {
                if let Some(TokenTree::Ident(name)) = tokens.get(i + 1) {
                    out.name = Some(name.clone());
                }
            }
            TokenTree::Ident(id) if id == "pub" && out.name.is_none() => {
                out.vis.extend([tokens[i].clone()]);
                out.vis.extend(tokens.get(i + 1).filter(|t| is_group(t, Delimiter::Parenthesis)).cloned());
            }
            TokenTree::Ident(id) if matches!(tokens.get(i + 1), Some(TokenTree::Punct(p)) if p.as_char() == ':') => {
                let value = tokens.get(i + 2);
                match (id.to_string().as_str(), value) {
                    (symbol::PARAMS, _) => {
                        for t in &tokens[i + 2..] {
                            match t {
                                TokenTree::Ident(p) if syn::parse2::<syn::Ident>(quote!(#p)).is_ok() && !out.params.contains(p) => {
                                    out.params.push(p.clone());
                                }
                                TokenTree::Punct(p) if p.as_char() == ';' => break,
                                _ => {}
                            }
                        }
                    }
                    (symbol::LINKS, Some(TokenTree::Group(g))) => {
                        let rows: Vec<TokenTree> = g.stream().into_iter().filter(|t| is_group(t, Delimiter::Parenthesis)).collect();
                        let header = rows.first().map(|r| match r {
                            TokenTree::Group(g) => g.stream().into_iter().all(|t| matches!(t, TokenTree::Ident(_) | TokenTree::Punct(_))),
                            _ => false,
                        });
                        out.joints = Some(rows.len() - usize::from(header == Some(true)));
                    }
                    (symbol::TASK, Some(TokenTree::Group(g))) => {
                        out.task_rows = Some(g.stream().into_iter().filter(|t| matches!(t, TokenTree::Ident(_))).count());
                    }
                    _ => {}
                }
            }
            _ => {}
        }
        i += 1;
    }
    out
}

fn is_group(t: &TokenTree, d: Delimiter) -> bool {
    matches!(t, TokenTree::Group(g) if g.delimiter() == d)
}

/// On bad input, a struct of the same name, fields and (where the table tells) method
/// signatures, so that the user sees the macro's errors and not one "cannot find type" or
/// "no method" error per use. The bodies are never run: the crate does not compile.
fn stub(input: &TokenStream) -> TokenStream {
    let shape = shape(input);
    let Some(name) = &shape.name else { return TokenStream::new() };
    let (vis, params) = (&shape.vis, &shape.params);
    let fields = if params.is_empty() {
        quote!({ _scalar: ::core::marker::PhantomData<T> })
    } else {
        quote!({ #(pub #params: T,)* })
    };
    let init = if params.is_empty() { quote!(Self { _scalar: ::core::marker::PhantomData }) } else { quote!(Self { #(#params),* }) };
    let p = quote!(::jacobian::__private);
    let methods = shape.joints.filter(|&n| n > 0 && n <= symbol::MAX_JOINTS).map(|n| {
        let n = Literal::usize_unsuffixed(n);
        let task = shape.task_rows.filter(|&m| m > 0 && m <= 6).map(|m| {
            let square = (Some(m) == shape.joints).then(|| {
                quote! {
                    pub fn det(&self, _q: &[T; #n]) -> T { ::core::unreachable!("robot! reported an error above") }
                    pub fn inverse(&self, _q: &[T; #n]) -> Option<#p::SMatrix<T, #n, #n>> { ::core::unreachable!("robot! reported an error above") }
                    pub fn joint_rates(&self, _q: &[T; #n], _v: &#p::SVector<T, #n>) -> Option<#p::SVector<T, #n>> { ::core::unreachable!("robot! reported an error above") }
                    pub fn singularity(&self, _q: &[T; #n], _tol: T) -> Option<#p::Singularity<T>> { ::core::unreachable!("robot! reported an error above") }
                }
            });
            let redundant = (Some(m) < shape.joints).then(|| {
                quote! {
                    pub fn manipulability(&self, _q: &[T; #n]) -> T { ::core::unreachable!("robot! reported an error above") }
                }
            });
            let m = Literal::usize_unsuffixed(m);
            quote! {
                pub fn task_jacobian(&self, _q: &[T; #n]) -> #p::SMatrix<T, #m, #n> { ::core::unreachable!("robot! reported an error above") }
                #square
                #redundant
            }
        });
        quote! {
            impl #name<f64> {
                pub const DOF: usize = #n;
            }
            impl<T: ::jacobian::__private::Real> #name<T> {
                pub fn forward(&self, _q: &[T; #n]) -> #p::IsometryMatrix3<T> { ::core::unreachable!("robot! reported an error above") }
                pub fn jacobian_sin_cos(&self, _q: &[T; #n], _sin_cos: &[(T, T); #n]) -> #p::SMatrix<T, 6, #n> { ::core::unreachable!("robot! reported an error above") }
                pub fn joint_torques(&self, _q: &[T; #n], _wrench: &#p::SVector<T, 6>) -> #p::SVector<T, #n> { ::core::unreachable!("robot! reported an error above") }
                pub fn joint_torques_tool(&self, _q: &[T; #n], _wrench: &#p::SVector<T, 6>) -> #p::SVector<T, #n> { ::core::unreachable!("robot! reported an error above") }
                pub fn jacobian(&self, _q: &[T; #n]) -> #p::SMatrix<T, 6, #n> { ::core::unreachable!("robot! reported an error above") }
                pub fn jacobian_tool(&self, _q: &[T; #n]) -> #p::SMatrix<T, 6, #n> { ::core::unreachable!("robot! reported an error above") }
                #task
            }
            impl<T: ::jacobian::__private::Real> #p::Kinematics<T, #n> for #name<T> {
                fn forward(&self, _q: &[T; #n]) -> #p::IsometryMatrix3<T> { ::core::unreachable!("robot! reported an error above") }
                fn jacobian(&self, _q: &[T; #n]) -> #p::SMatrix<T, 6, #n> { ::core::unreachable!("robot! reported an error above") }
            }
        }
    });
    quote! {
        #[allow(dead_code)]
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq)]
        #vis struct #name<T = f64> #fields

        #[allow(dead_code)]
        impl<T: ::jacobian::__private::Real> #name<T> {
            pub const fn new(#(#params: T),*) -> Self { #init }
        }

        #methods
    }
}
