//! On bad input: the struct the user asked for, with every method the method table gives a
//! robot of its shape, so that the user sees the macro's errors and not one "cannot find
//! type" or "no method" error per use (thiserror's `fallback.rs`). The shape (joints, task
//! rows, `generate:`) is read from what parsed, a URDF's joints from its file, so that a
//! mistake in one entry leaves the others' API in place. A test below holds the stub's
//! signatures equal to the real methods' on robots of every kind.

use super::table::{Shape, TaskShape, TreeShape};
use crate::check::model::Outputs;
use crate::parse::ast::{RobotInput, Value};
use crate::symbol;
use proc_macro2::{Ident, Literal, TokenStream, TokenTree};
use quote::quote;

/// The struct's name, visibility and fields, and the shape when the input tells it.
struct Stub {
    vis: TokenStream,
    name: Ident,
    params: Vec<Ident>,
    shape: Option<Shape>,
    /// A tree's shape (`tips:`), when the input tells it.
    tree: Option<TreeShape>,
    /// A DH table's named frames and masses, beside its chain's methods.
    table_frames: Option<TreeShape>,
}

/// The stub's outline from the parsed input.
fn outline(input: &RobotInput) -> Stub {
    let vis = quote::ToTokens::to_token_stream(&input.vis);
    let mut params: Vec<Ident> = Vec::new();
    let (mut size, mut task, mut outputs) = (None, None, Outputs::ALL);
    // Kinematics given as expressions: the joints, and the number of outputs of `forward:`.
    let (mut joints, mut forward_outputs, mut transform) = (None, None, false);
    for entry in &input.entries {
        match &entry.value {
            Value::Params(list) => {
                for p in list {
                    let usable = *p != symbol::PI && syn::parse_str::<Ident>(&p.to_string()).is_ok();
                    if usable && !params.contains(p) {
                        params.push(p.clone());
                    }
                }
            }
            Value::Links(table) => size = Some((table.rows.len(), table.rows.len())),
            Value::Urdf(urdf) => {
                size = crate::check::urdf::size(urdf);
            }
            Value::Task(t) => {
                let euler = t.rows.iter().any(|r| symbol::TASK_ROWS[6..].iter().any(|e| r == e));
                task = Some(TaskShape { rows: t.rows.len(), euler }).filter(|t| (1..=6).contains(&t.rows));
            }
            Value::Generate(items) => outputs = generated(items),
            Value::Joints(list, _) => joints = Some(list.len()),
            Value::Forward(list, _) => forward_outputs = Some(list.len()),
            Value::Transform(..) => transform = true,
            _ => {}
        }
    }
    if let Some(n) = joints.filter(|_| forward_outputs.is_some() || transform) {
        size = Some((n, n));
        // Expressions give only the tool: no link frames (the check's rule).
        outputs.second_order.link_poses = false;
        outputs.second_order.link_jacobians = false;
    }
    let forward_outputs = forward_outputs.filter(|&m| m > 0 && !transform);
    let shape = size
        .filter(|&(dof, _)| dof > 0 && dof <= symbol::MAX_JOINTS)
        .map(|(dof, links)| Shape { dof, links, task: task.filter(|_| forward_outputs.is_none()).or(forward_outputs.map(|rows| TaskShape { rows, euler: false })), outputs, forward_outputs });
    let tree = tree_outline(input);
    let table_frames = table_frames_outline(input, shape.as_ref());
    Stub { vis, name: input.name.clone(), params, shape: shape.filter(|_| tree.is_none()), tree, table_frames }
}

/// A DH table's named frames and masses (`frames:`, `masses:`): the tree methods beside the
/// chain's.
fn table_frames_outline(input: &RobotInput, chain: Option<&Shape>) -> Option<TreeShape> {
    let chain = chain?;
    let (mut frames, mut masses) = (None, false);
    for entry in &input.entries {
        match &entry.value {
            Value::Frames(f, _) => frames = Some(f),
            Value::Masses(..) => masses = true,
            Value::Urdf(_) => return None,
            _ => {}
        }
    }
    if frames.is_none() && !masses {
        return None;
    }
    let mut names: Vec<String> = Vec::new();
    // Each name once, and none the chain's methods have: those are the errors reported.
    for f in frames.into_iter().flatten() {
        if !names.contains(&f.name.to_string()) && !symbol::RESERVED_FRAME_NAMES.contains(&f.name.to_string().as_str()) {
            names.push(f.name.to_string());
        }
    }
    let outputs = crate::check::model::TreeOutputs { frame_poses: true, frame_jacobians: true, center_of_mass: masses, com_jacobian: masses, gravity_torques: masses };
    Some(TreeShape { dof: chain.dof, frames: names, floating: false, outputs })
}

/// A tree's shape from what parsed: its variables counted from the file, its frames as
/// named, the mass properties where `generate:` names them (or, without the entry, where the
/// file has a mass).
fn tree_outline(input: &RobotInput) -> Option<TreeShape> {
    let (mut urdf, mut tips, mut floating, mut generate) = (None, None, false, None);
    for entry in &input.entries {
        match &entry.value {
            Value::Urdf(u) => urdf = Some(u),
            Value::Tips(t) => tips = Some(t),
            Value::FloatingBase(_) => floating = true,
            Value::Generate(items) => generate = Some(items),
            _ => {}
        }
    }
    let (urdf, tips) = (urdf?, tips?);
    let dof = crate::check::tree::size(urdf, tips).filter(|&n| n > 0 && n <= symbol::MAX_TREE_JOINTS)?;
    let has_mass = urdf.document.as_ref().is_ok_and(|d| d.inertials.iter().flatten().any(|i| i.as_ref().is_ok_and(|i| i.mass > 0.0)));
    let mut outputs = crate::check::model::TreeOutputs::ALL;
    if let Some(items) = generate {
        let named = |k: &str| items.iter().any(|i| i == k);
        outputs = crate::check::model::TreeOutputs {
            frame_poses: named(symbol::FRAME_POSES),
            frame_jacobians: named(symbol::FRAME_JACOBIANS),
            center_of_mass: named(symbol::CENTER_OF_MASS),
            com_jacobian: named(symbol::COM_JACOBIAN),
            gravity_torques: named(symbol::GRAVITY_TORQUES),
        };
    } else if !has_mass {
        outputs.center_of_mass = false;
        outputs.com_jacobian = false;
        outputs.gravity_torques = false;
    }
    // Each name once: two tips with one name are the error being reported.
    let mut frames: Vec<String> = Vec::new();
    for (n, _) in &tips.tips {
        if !frames.contains(&n.to_string()) {
            frames.push(n.to_string());
        }
    }
    Some(TreeShape { dof, frames, floating, outputs })
}

/// The methods a `generate:` entry names (the unknown names are the error being reported).
fn generated(items: &[Ident]) -> Outputs {
    let mut o = Outputs::NONE;
    for item in items {
        let s = &mut o.second_order;
        match item.to_string().as_str() {
            symbol::DET => o.det = true,
            symbol::INVERSE => o.inverse = true,
            symbol::JOINT_RATES => o.joint_rates = true,
            symbol::SINGULARITY => o.singularity = true,
            symbol::JACOBIAN_DOT => s.jacobian_dot = true,
            symbol::JACOBIAN_DOT_QD => s.jacobian_dot_qd = true,
            symbol::HESSIAN => s.hessian = true,
            symbol::LINK_POSES => s.link_poses = true,
            symbol::LINK_JACOBIANS => s.link_jacobians = true,
            symbol::MANIPULABILITY_GRADIENT => s.manipulability_gradient = true,
            _ => {}
        }
    }
    o
}

/// What is left of an input that does not even parse: `struct Name;` and its visibility.
fn raw_outline(input: &TokenStream) -> Option<Stub> {
    let tokens: Vec<TokenTree> = input.clone().into_iter().collect();
    let at = tokens.iter().position(|t| matches!(t, TokenTree::Ident(i) if i == "struct"))?;
    let Some(TokenTree::Ident(name)) = tokens.get(at + 1) else { return None };
    let vis = match tokens.get(at.checked_sub(1)?) {
        Some(TokenTree::Ident(p)) if p == "pub" => quote!(pub),
        _ => TokenStream::new(),
    };
    Some(Stub { vis, name: name.clone(), params: Vec::new(), shape: None, tree: None, table_frames: None })
}

/// On bad input, a struct of the same name, fields and (where the input tells the shape)
/// methods and constants. The bodies are never run: the crate does not compile.
pub fn stub(input: &TokenStream) -> TokenStream {
    let outline = match syn::parse2::<RobotInput>(input.clone()) {
        Ok(parsed) => outline(&parsed),
        Err(_) => match raw_outline(input) {
            Some(o) => o,
            None => return TokenStream::new(),
        },
    };
    let Stub { vis, name, params, shape, tree, table_frames } = &outline;
    let fields = if params.is_empty() {
        quote!({ _scalar: ::core::marker::PhantomData<T> })
    } else {
        quote!({ #(pub #params: T,)* })
    };
    let init = if params.is_empty() { quote!(Self { _scalar: ::core::marker::PhantomData }) } else { quote!(Self { #(#params),* }) };
    let p = quote!(::jacobian::__private);
    let unreachable = quote!(::core::unreachable!("robot! reported an error above"));
    let (symbolic_type, symbolic_value) = match shape.as_ref().is_some_and(|s| s.forward_outputs.is_some()) {
        true => (quote!(#p::SymbolicOutputs), quote!(#p::SymbolicOutputs { name: "", joints: &[], outputs: &[], forward: &[], jacobian: &[], task: None, notes: &[], costs: &[] })),
        false => (quote!(#p::Symbolic), quote!(#p::Symbolic::UNAVAILABLE)),
    };
    let items = shape.map(|shape| {
        let signatures = shape.methods().into_iter().filter_map(|m| shape.signature(m));
        let n = Literal::usize_unsuffixed(shape.dof);
        if shape.forward_outputs.is_some() {
            return quote! {
                #[allow(dead_code)]
                impl #name<f64> {
                    pub const DOF: usize = #n;
                    pub const JOINT_LIMITS: [Option<(f64, f64)>; #n] = [None; #n];
                }
                #[allow(dead_code, unused_variables)]
                impl<T: #p::Real> #name<T> {
                    #( #signatures { #unreachable } )*
                }
            };
        }
        quote! {
            #[allow(dead_code)]
            impl #name<f64> {
                pub const DOF: usize = #n;
                pub const JOINT_LIMITS: [Option<(f64, f64)>; #n] = [None; #n];
            }
            impl<T: #p::Real> #p::RobotInfo for #name<T> {
                const DOF: usize = #n;
                const JOINT_LIMITS: &'static [Option<(f64, f64)>] = &[None; #n];
                const SYMBOLIC: #p::Symbolic = #p::Symbolic::UNAVAILABLE;
            }
            #[allow(dead_code, unused_variables)]
            impl<T: #p::Real> #name<T> {
                #( #signatures { #unreachable } )*
            }
            impl<T: #p::Real> #p::Kinematics<T, #n> for #name<T> {
                fn forward(&self, _q: &[T; #n]) -> #p::IsometryMatrix3<T> { #unreachable }
                fn jacobian(&self, _q: &[T; #n]) -> #p::SMatrix<T, 6, #n> { #unreachable }
            }
        }
    });
    let tree_items = tree.as_ref().map(|shape| {
        let signatures = shape.methods().into_iter().filter_map(|m| shape.signature(&m));
        let n = Literal::usize_unsuffixed(shape.dof);
        let k = Literal::usize_unsuffixed(shape.frames.len());
        let frames = &shape.frames;
        quote! {
            #[allow(dead_code)]
            impl #name<f64> {
                pub const DOF: usize = #n;
                pub const JOINTS: [&'static str; #n] = [""; #n];
                pub const FRAMES: [&'static str; #k] = [#(#frames),*];
                pub const TOTAL_MASS: f64 = 0.0;
                pub const JOINT_LIMITS: [Option<(f64, f64)>; #n] = [None; #n];
            }
            #[allow(dead_code, unused_variables)]
            impl<T: #p::Real> #name<T> {
                #( #signatures { #unreachable } )*
            }
        }
    });
    let table_items = table_frames.as_ref().map(|shape| {
        let signatures = shape.methods().into_iter().filter(|m| m != "within_limits").filter_map(|m| shape.signature(&m));
        let k = Literal::usize_unsuffixed(shape.frames.len());
        let frames = &shape.frames;
        quote! {
            #[allow(dead_code)]
            impl #name<f64> {
                pub const FRAMES: [&'static str; #k] = [#(#frames),*];
                pub const TOTAL_MASS: f64 = 0.0;
            }
            #[allow(dead_code, unused_variables)]
            impl<T: #p::Real> #name<T> {
                #( #signatures { #unreachable } )*
            }
        }
    });
    quote! {
        #tree_items
        #table_items

        #[allow(dead_code)]
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq)]
        #vis struct #name<T = f64> #fields

        #[allow(dead_code, unused_variables)]
        impl<T: #p::Real> #name<T> {
            pub const fn new(#(#params: T),*) -> Self { #init }
        }

        #[allow(dead_code)]
        impl #name<f64> {
            pub const SYMBOLIC: #symbolic_type = #symbolic_value;
        }

        #items
    }
}

#[cfg(test)]
mod tests {
    use proc_macro2::TokenStream;
    use quote::ToTokens;
    use std::collections::BTreeMap;

    /// Every inherent `pub fn` of the tokens: name -> signature as text.
    fn signatures(tokens: TokenStream) -> BTreeMap<String, String> {
        let file: syn::File = syn::parse2(crate::codegen::absolute_paths(tokens)).expect("the output parses as Rust");
        let mut out = BTreeMap::new();
        for item in file.items {
            let syn::Item::Impl(imp) = item else { continue };
            if imp.trait_.is_some() {
                continue;
            }
            for it in imp.items {
                // Private helpers (a body two methods share) are no part of the API.
                if let syn::ImplItem::Fn(f) = it {
                    if matches!(f.vis, syn::Visibility::Public(_)) {
                        out.insert(f.sig.ident.to_string(), f.sig.to_token_stream().to_string());
                    }
                }
            }
        }
        out
    }

    fn urdf(name: &str, tip: &str, rest: &str) -> String {
        let file = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/corpus/panda.urdf");
        format!("pub struct {name}; urdf: \"{file}\", base: \"panda_link0\", tip: \"{tip}\"; {rest}")
    }

    /// Robots of every kind the code generator distinguishes: no task, a 2 x 2 closed-form
    /// task, a redundant one, a spherical wrist (triangular inverse), Euler-rate rows, a
    /// determinant left to LU, a chain without closed forms, `generate:` entries, and URDF
    /// robots (with mimic joints, with a task, with `generate:`).
    fn robots() -> Vec<String> {
        let mut out: Vec<String> = [
            "pub struct L; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, 0.3, q2, 0)]; limits: [(-1, 1), (0, 0.2)];",
            "pub struct A; convention: modified; params: l1; links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, l1, 0, q2)];",
            "pub struct B; convention: modified; params: l1, l2; links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, l1, 0, q2)]; tool: (0, l2, 0, 0); task: [vx, vy] in base;",
            "pub struct C; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, 0.5, 0, q2), (0, 0.4, 0, q3)]; task: [vx, vy] in tool;",
            "pub struct D; convention: modified; params: a2, a3, d3, d4; links: [(alpha, a, d, theta), (0, 0, 0, q1), (-90deg, 0, 0, q2), (0, a2, d3, q3), (-90deg, a3, d4, q4), (90deg, 0, 0, q5), (-90deg, 0, 0, q6)]; task: [vx, vy, vz, wx, wy, wz] in base;",
            "pub struct E; convention: standard; params: l3; links: [(theta, d, a, alpha), (q1, 0, 0, 90deg), (0, q2, 0, 0), (q3, l3, 0, 0)]; task: [vx, phi, psi] in base;",
            "pub struct F; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0.16, q1), (13deg, 0.03, 0, q2), (30deg, -0.42, 0, q3), (47deg, -0.39, 0.13, q4), (63deg, 0, 0.1, q5), (-29deg, 0, 0.1, q6)]; task: [vx, vy, vz, wx, wy, wz] in base;",
            "pub struct G; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0.1, q1), (90deg, 0.1, 0, q2), (0, 0.2, 0.1, q3), (-90deg, 0.3, 0, q4), (90deg, 0.1, 0.1, q5), (0, 0.2, 0, q6), (-90deg, 0.3, 0.1, q7), (90deg, 0.1, 0, q8), (0, 0.2, 0.1, q9), (-90deg, 0.1, 0, q10), (90deg, 0.2, 0.1, q11), (0, 0.3, 0, q12)]; task: [vx, vy, vz, wx, wy, wz] in base;",
            "pub struct H; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0, q1), (0, 0.5, 0, q2), (0, 0.4, 0, q3)]; task: [vx, vy, yaw] in base; generate: joint_rates, hessian;",
            "pub struct I; convention: modified; links: [(alpha, a, d, theta), (0, 0, 0, q1), (90deg, 0.5, 0, q2), (0, 0.4, 0, q3), (90deg, 0, 0.3, q4)]; task: [vx, vy, vz] in base; generate: manipulability_gradient;",
        ]
        .iter()
        .map(|s| s.to_string())
        .collect();
        out.push(urdf("P", "panda_hand", "task: [vx, vy, vz] in base;"));
        out.push(urdf("Q", "panda_rightfinger", "generate: link_poses, jacobian_dot;"));
        // A DH table with named frames and masses.
        out.push("pub struct V; convention: standard; links: [(theta, d, a, alpha), (q1, 0.3, 0, 90deg), (q2, 0, 0.4, 0)]; frames: [cam = 1 xyz(0, 0.1, 0)]; masses: [(1, 0, 0, 0), (2, 0.2, 0, 0)];".to_string());
        // Trees: floating with masses, fixed, and with `generate:`.
        let solo = concat!(env!("CARGO_MANIFEST_DIR"), "/../tests/trees/solo12.urdf");
        let tips = "tips: [fl = \"FL_FOOT\", hr = \"HR_FOOT\"];";
        out.push(format!("pub struct S; urdf: \"{solo}\", base: \"base_link\"; {tips} floating_base;"));
        out.push(format!("pub struct T; urdf: \"{solo}\", base: \"base_link\"; {tips}"));
        out.push(format!("pub struct U; urdf: \"{solo}\", base: \"base_link\"; {tips} generate: com_jacobian; floating_base;"));
        // Expressions: square outputs, fewer outputs, `generate:`, a transform with a task.
        out.push("pub struct X; params: l1, l2; joints: [th1, th2]; forward: [px = l1*cos(th1) + l2*cos(th1 + th2), py = l1*sin(th1) + l2*sin(th1 + th2)];".to_string());
        out.push("pub struct Y; joints: [a, b: prismatic, c]; forward: [x = b*cos(a + c)]; generate: hessian;".to_string());
        out.push("pub struct Z; params: l3; joints: [th1, d2: prismatic, th3]; transform: [[cos(th1)*cos(th3), -cos(th1)*sin(th3), sin(th1), (d2 + l3)*sin(th1)], [sin(th1)*cos(th3), -sin(th1)*sin(th3), -cos(th1), -(d2 + l3)*cos(th1)], [sin(th3), cos(th3), 0, 0], [0, 0, 0, 1]]; task: [vx, phi, psi] in base;".to_string());
        out.push("pub struct K; params: l; joints: [th, x: prismatic]; forward: [r = sqrt((l*cos(th) + x)^2 + 1), psi = atan2(l*sin(th), x) / (2 + x^2)];".to_string());
        out.push("pub struct W; joints: [th1]; transform: [[cos(th1), -sin(th1), 0, 0], [sin(th1), cos(th1), 0, 0], [0, 0, 1, 0.5], [0, 0, 0, 1]]; generate: jacobian_dot;".to_string());
        out
    }

    #[test]
    fn the_stub_has_the_real_methods_signatures() {
        for source in robots() {
            let input: TokenStream = source.parse().unwrap();
            let real = signatures(crate::expand(input.clone()).unwrap_or_else(|e| panic!("{source}: {e}")));
            let stub = signatures(super::stub(&input));
            for (name, signature) in &real {
                // The number of singular factors is known only after derivation.
                if name == "singular_factors" || name == "new" {
                    continue;
                }
                assert_eq!(stub.get(name), Some(signature), "{name} of {source}");
            }
            assert_eq!(stub.keys().filter(|k| !real.contains_key(*k)).count(), 0, "the stub has methods the robot lacks: {source}");
        }
    }
}
