//! The codegen stage. In: the [`Model`] and its [`Formulas`]. Out: tokens: the generated struct, its impls, its methods
//! (`methods`: signatures around each formula, `emit`: an arena as `let` statements, and
//! `numeric`: the run-time LU of tasks without a closed-form det), the rustdoc and the
//! `SYMBOLIC` description (`describe`). Nothing here derives anything.

mod describe;
mod emit;
pub mod expr;
mod hygiene;
mod methods;
mod numeric;
mod second_order;
mod stub;
pub mod table;
pub mod tree;

pub use crate::derive::Model;
use crate::formulas::Formulas;
pub use crate::formulas::dag::Ops;
pub use hygiene::absolute_paths;
pub use stub::stub;
use proc_macro2::{Literal, TokenStream};
use quote::quote;

pub(crate) struct Method {
    name: String,
    doc: String,
    tokens: TokenStream,
    /// What the body costs, when it is straight-line closed-form code.
    ops: Option<Ops>,
}

/// The whole expansion for a checked robot.
pub fn generate(model: &Model, formulas: &Formulas) -> TokenStream {
    let robot = model.robot;
    let name = &robot.name;
    let vis = &robot.vis;
    let attrs = &robot.attrs;
    let n = Literal::usize_unsuffixed(robot.dof());
    let params = &robot.params;
    let (attrs, cfgs, derives) = split_attributes(attrs);
    let param_doc = |p: &proc_macro2::Ident| match robot.expressions {
        Some(_) => format!("The parameter `{p}` of the expressions."),
        None => format!("The link parameter `{p}` of the DH table (the table's length unit, or radians in an angle column)."),
    };
    let Opening { fields, constructor: constructor_body, default_impl } = opening(robot, &param_doc, &cfgs, &derives);
    let methods = model.all_methods(formulas);
    // The emitters' own tokens get ::core paths; the user's (attributes, names) stay as written.
    let mut method_tokens = method_items(&methods);
    method_tokens.extend(formulas.sharing.as_ref().map(|s| absolute_paths(model.shared_body(s))));
    let costs: Vec<(String, Ops)> = methods.iter().filter_map(|m| m.ops.map(|o| (m.name.clone(), o))).collect();
    let lu = formulas.square.as_ref().is_some_and(|sq| matches!(sq.solve, crate::formulas::Solve::Lu { .. }));
    let symbolic = hygiene::absolute_paths(describe::symbolic(model, &costs, lu));
    let new_doc = describe::new_doc(model);
    let dof_doc = format!("The number of joints: {}.", robot.dof());
    // A URDF robot: the file is a dependency of the build.
    let urdf_dependency = robot.urdf.as_ref().map(|u| {
        let file = &u.file;
        quote! { #(#cfgs)* const _: &[u8] = ::core::include_bytes!(#file); }
    });
    let joint_limits = joint_limits_const(robot);
    let ik_robot = ik_robot_impl(model, &cfgs);
    quote! {
        #(#attrs)*
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq #(, #derives)*)]
        #vis struct #name<T = f64> #fields

        #(#cfgs)*
        // The literals are the table's own numbers (a 45-degree twist's sine is 0.7071...),
        // not approximations of `core::f64::consts` that clippy should point at.
        #[allow(clippy::approx_constant)]
        impl<T: ::jacobian::__private::Real> #name<T> {

            #[doc = #new_doc]
            pub const fn new(#(#params: T),*) -> Self {
                #constructor_body
            }

            #(#method_tokens)*
        }

        #(#cfgs)*
        #[allow(clippy::approx_constant)] // a URDF's joint limits are its own numbers
        impl #name<f64> {
            #[doc = #dof_doc]
            pub const DOF: usize = #n;

            #joint_limits

            /// The closed forms derived from the table, as text (`Display` prints them all).
            pub const SYMBOLIC: ::jacobian::__private::Symbolic = #symbolic;
        }

        #(#cfgs)*
        impl<T: ::jacobian::__private::Real> ::jacobian::__private::RobotInfo for #name<T> {
            const DOF: usize = #n;
            const JOINT_LIMITS: &'static [::core::option::Option<(f64, f64)>] = &#name::<f64>::JOINT_LIMITS;
            const SYMBOLIC: ::jacobian::__private::Symbolic = #name::<f64>::SYMBOLIC;
        }

        #(#cfgs)*
        impl<T: ::jacobian::__private::Real> ::jacobian::__private::Kinematics<T, #n> for #name<T> {
            fn forward(&self, q: &[T; #n]) -> ::jacobian::__private::IsometryMatrix3<T> {
                #name::forward(self, q)
            }
            fn jacobian(&self, q: &[T; #n]) -> ::jacobian::__private::SMatrix<T, 6, #n> {
                #name::jacobian(self, q)
            }
            fn jacobian_tool(&self, q: &[T; #n]) -> ::jacobian::__private::SMatrix<T, 6, #n> {
                #name::jacobian_tool(self, q)
            }
        }

        #default_impl

        #ik_robot

        #urdf_dependency
    }
}

/// What every robot's expansion opens with: the struct's fields (its parameters, each with
/// its doc), `new`'s body, and `Default` for a robot without parameters.
pub(crate) struct Opening {
    pub fields: TokenStream,
    pub constructor: TokenStream,
    pub default_impl: Option<TokenStream>,
}

pub(crate) fn opening(robot: &crate::lower::model::Robot, param_doc: &dyn Fn(&proc_macro2::Ident) -> String, cfgs: &[&syn::Attribute], derives: &[syn::Path]) -> Opening {
    let (name, params) = (&robot.name, &robot.params);
    let (fields, constructor) = match params.is_empty() {
        true => (quote!({ _scalar: ::core::marker::PhantomData<T> }), quote!(Self { _scalar: ::core::marker::PhantomData })),
        false => {
            let docs = params.iter().map(param_doc);
            (quote!({ #( #[doc = #docs] pub #params: T, )* }), quote!(Self { #(#params),* }))
        }
    };
    // A user's own `#[derive(Default)]` gives the same value (a robot without parameters has
    // none to default); two impls would conflict.
    let user_default = derives.iter().any(|d| d.segments.last().is_some_and(|s| s.ident == "Default"));
    let default_impl = (params.is_empty() && !user_default).then(|| {
        quote! {
            #(#cfgs)*
            impl<T: ::jacobian::__private::Real> ::core::default::Default for #name<T> {
                fn default() -> Self { Self::new() }
            }
        }
    });
    Opening { fields, constructor, default_impl }
}

/// Each method with its rustdoc, its inlining attribute, and the emitters' own paths made
/// absolute.
pub(crate) fn method_items(methods: &[Method]) -> Vec<TokenStream> {
    methods
        .iter()
        .map(|m| {
            let doc = &m.doc;
            let t = hygiene::absolute_paths(m.tokens.clone());
            let inline = inline_attribute(m.ops);
            quote!(#[doc = #doc] #inline #t)
        })
        .collect()
}

/// Closed forms up to this many ops are always inlined into their caller.
///
/// Called, a method takes its angles through memory and returns its matrix through a
/// temporary that the caller then copies (a `memcpy` call, unless fat LTO removes it). The
/// copy's wide loads of the method's narrow stores cannot be forwarded, and they stall: in a
/// user's crate without LTO the PUMA's `jacobian` took about 70 ns called and 56 inlined
/// (bench/user-crate). Inlined, the caller's own registers and destination are used. A
/// caller that wants one copy of a method can still wrap it in a function of its own, and
/// no caller could force the inlining. Above the limit (about a microsecond of arithmetic)
/// the call costs little beside the body, and copies of a long body would cost build time.
const ALWAYS_INLINE_OPS: usize = 1_500;

/// `#[inline(always)]` for a closed form within [`ALWAYS_INLINE_OPS`], else `#[inline]`.
///
/// Not with `debug_assertions` (the dev profile): unoptimised code gives every inlined `let`
/// a stack slot of its own, and a test that calls many methods overflowed its stack.
fn inline_attribute(ops: Option<Ops>) -> TokenStream {
    match ops {
        Some(o) if o.total() <= ALWAYS_INLINE_OPS => {
            quote!(#[cfg_attr(debug_assertions, inline)] #[cfg_attr(not(debug_assertions), inline(always))])
        }
        _ => quote!(#[inline]),
    }
}

/// `impl IkRobot`: what the runtime's solver needs, from the methods the robot has: the pose
/// and Jacobian from one set of sines and cosines (`forward_and_jacobian`, or
/// `forward_jacobian_det` without its det where that det is closed-form, else the two
/// separately), the joints, the limits and the task's rows.
fn ik_robot_impl(model: &Model, cfgs: &[&syn::Attribute]) -> TokenStream {
    let robot = model.robot;
    let name = &robot.name;
    let n = Literal::usize_unsuffixed(robot.dof());
    let p = quote!(::jacobian::__private);
    let pose_and_jacobian = match (table::Shape::of(robot).combined(), model.closed_det().is_some()) {
        ("forward_and_jacobian", _) => quote!(#name::forward_and_jacobian(self, q)),
        (_, true) => quote!({ let (pose, j, _) = #name::forward_jacobian_det(self, q); (pose, j) }),
        // A determinant by LU would be paid on every iteration: the two calls are cheaper.
        (_, false) => quote!((#name::forward(self, q), #name::jacobian(self, q))),
    };
    let joints = joint_kinds(robot);
    let rows = model.ik_rows().into_iter().map(Literal::usize_unsuffixed);
    let frame = if model.ik_frame_is_tool() { quote!(#p::IkFrame::Tool) } else { quote!(#p::IkFrame::Base) };
    quote! {
        #(#cfgs)*
        impl<T: #p::Real> #p::IkRobot<T, #n> for #name<T> {
            #[inline]
            fn forward_and_jacobian(&self, q: &[T; #n]) -> (#p::IsometryMatrix3<T>, #p::SMatrix<T, 6, #n>) {
                #pose_and_jacobian
            }
            fn joints(&self) -> [#p::Joint; #n] {
                [#(#joints),*]
            }
            fn joint_limits(&self) -> &[::core::option::Option<(f64, f64)>] {
                &#name::<f64>::JOINT_LIMITS
            }
            fn task_rows(&self) -> &[usize] {
                &[#(#rows),*]
            }
            fn task_frame(&self) -> #p::IkFrame {
                #frame
            }
        }
    }
}

/// `::jacobian::__private::Joint::Revolute` or `::Prismatic` for each variable: what the IK
/// solver wraps and bounds.
pub(crate) fn joint_kinds(robot: &crate::lower::model::Robot) -> Vec<TokenStream> {
    let p = quote!(::jacobian::__private);
    robot
        .variables
        .iter()
        .map(|v| match v.kind {
            crate::check::model::JointKind::Revolute => quote!(#p::Joint::Revolute),
            crate::check::model::JointKind::Prismatic => quote!(#p::Joint::Prismatic),
        })
        .collect()
}

/// `JOINT_LIMITS`: every variable's limits from a URDF or a table's `limits:`, `None` for a
/// joint without (and for every joint of a robot without any).
pub(crate) fn joint_limits_const(robot: &crate::lower::model::Robot) -> TokenStream {
    let n = Literal::usize_unsuffixed(robot.dof());
    let limits = robot.joint_limits();
    let entries = (0..robot.dof()).map(|i| match limits.and_then(|l| l.get(i).copied().flatten()) {
        Some((lo, hi)) => quote!(Some((#lo, #hi))),
        None => quote!(None),
    });
    let source = match (&robot.urdf, limits) {
        (Some(u), _) => format!("from `{}`", u.file),
        (None, _) if robot.tree.is_some() => "from the URDF".to_string(),
        (None, Some(_)) => "from the table's `limits:`".to_string(),
        (None, None) => "(this table gives none: add a `limits:` entry to give them)".to_string(),
    };
    let doc = format!("Each joint's (lower, upper) position limit {source} [rad, or the length unit for prismatic joints]; `None` for a joint without limits (continuous).");
    hygiene::absolute_paths(quote! { #[doc = #doc] pub const JOINT_LIMITS: [Option<(f64, f64)>; #n] = [#(#entries),*]; })
}

/// The user's attributes on the struct: the rest as written, the `#[cfg]`s (which must apply
/// to every item emitted for it, or a configured-out struct leaves its impls behind), and the
/// traits of the user's `#[derive]`s that the macro does not derive itself (Clone, Copy,
/// Debug and PartialEq are always derived: listing them again is no conflict).
pub(crate) fn split_attributes(attrs: &[syn::Attribute]) -> (Vec<&syn::Attribute>, Vec<&syn::Attribute>, Vec<syn::Path>) {
    const DERIVED: [&str; 4] = ["Clone", "Copy", "Debug", "PartialEq"];
    let (mut rest, mut cfgs, mut derives) = (Vec::new(), Vec::new(), Vec::new());
    for attr in attrs {
        if attr.path().is_ident("cfg") {
            cfgs.push(attr);
            rest.push(attr);
        } else if attr.path().is_ident("derive") {
            let parsed = attr.parse_args_with(syn::punctuated::Punctuated::<syn::Path, syn::Token![,]>::parse_terminated);
            match parsed {
                Ok(paths) => derives.extend(paths.into_iter().filter(|p| !p.segments.last().is_some_and(|s| DERIVED.contains(&s.ident.to_string().as_str())))),
                Err(_) => rest.push(attr),
            }
        } else {
            rest.push(attr);
        }
    }
    (rest, cfgs, derives)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ops(add: usize) -> Ops {
        Ops { add, mul: 0, div: 0, neg: 0, sin_cos: 0 }
    }

    #[test]
    fn closed_forms_within_the_limit_are_always_inlined_outside_the_dev_profile() {
        let always = inline_attribute(Some(ops(ALWAYS_INLINE_OPS))).to_string();
        assert!(always.contains("not (debug_assertions)") && always.contains("inline (always)"), "{always}");
        assert!(always.contains("cfg_attr (debug_assertions , inline)"), "{always}");
        for plain in [inline_attribute(Some(ops(ALWAYS_INLINE_OPS + 1))), inline_attribute(None)] {
            assert_eq!(plain.to_string(), quote!(#[inline]).to_string());
        }
    }
}
