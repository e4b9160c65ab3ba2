//! The `robot!` macro of the `jacobian` crate. Use it through `jacobian::robot!`; the
//! runtime crate's documentation and the README describe the input.
//!
//! Layout: `parse` (tokens -> `ast`), `check` (rules -> `model`), `kinematics` and `task`
//! (exact algebra on the model, with the engine in `symbolic`), `codegen` (tokens out).
//! Everything below `lib.rs` works on `proc_macro2`, so it can be tested and fuzzed.

mod ast;
mod cell;
mod check;
mod codegen;
mod euler;
mod kinematics;
mod model;
mod parse;
mod symbol;
mod symbolic;
mod task;
mod urdf;

use proc_macro2::TokenStream;

/// Derives a robot's kinematics from its DH table at compile time; see the `jacobian` crate.
#[proc_macro]
pub fn robot(input: proc_macro::TokenStream) -> proc_macro::TokenStream {
    expand(input.into()).unwrap_or_else(syn::Error::into_compile_error).into()
}

/// The whole macro as a function on `proc_macro2` tokens: `Ok` or a `syn::Error`, never a
/// panic.
pub(crate) fn expand(input: TokenStream) -> syn::Result<TokenStream> {
    let _ = symbolic::rational::take_overflow();
    let parsed: ast::RobotInput = syn::parse2(input)?;
    let robot = check::check(&parsed)?;
    let tokens = codegen::generate(&robot);
    if symbolic::rational::take_overflow() {
        return Err(syn::Error::new(
            robot.name.span(),
            "exact arithmetic overflowed: the table's constants have too many digits to multiply exactly; round them to fewer digits",
        ));
    }
    Ok(tokens)
}
