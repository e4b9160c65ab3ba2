//! A tree's expansion (`tips:`): the struct, each method from its formula (`formulas/tree.rs`)
//! with the signature the method table gives it (`table::TreeShape`), the constants and the
//! `SYMBOLIC` description. Nothing here derives anything.

use super::emit::body;
use super::methods::{pose_tokens, vector_tokens, within_limits_method, zeroed_matrices_tokens};
use super::table::TreeShape;
use super::{hygiene, joint_limits_const, method_items, split_attributes, Method, Ops};
use crate::derive::tree::TreeModel;
use crate::formulas::dag::Node;
use crate::formulas::tree::TreeFormulas;
use crate::formulas::Formula;
use proc_macro2::{Literal, TokenStream};
use quote::{format_ident, quote};

/// The shape of a tree's API: the mass properties only where the file gives masses.
pub fn shape(model: &TreeModel) -> TreeShape {
    let mut outputs = model.tree.outputs;
    if model.total_mass <= 0.0 {
        outputs.center_of_mass = false;
        outputs.com_jacobian = false;
        outputs.gravity_torques = false;
    }
    TreeShape { dof: model.robot.dof(), frames: model.tree.tips.iter().map(|(n, _)| n.to_string()).collect(), floating: model.tree.floating, outputs }
}

/// A formula as statements and output expressions, with the base's pose and gravity bound
/// to arrays first where the body reads them.
fn emit(model: &TreeModel, f: &Formula) -> (TokenStream, Vec<TokenStream>, Ops) {
    let inputs = [format_ident!("base_pose"), format_ident!("g")];
    let roots = f.roots();
    let live = f.dag.reachable(&roots);
    let reads = |k: u16| f.dag.nodes.iter().enumerate().any(|(id, n)| live[id] && matches!(n, Node::Input(i, _) if *i == k));
    let mut statements = TokenStream::new();
    if reads(0) {
        // The arrays' own fields: indexing them by constants cannot panic.
        statements.extend(quote! {
            let base_pose: [T; 12] = {
                let r = base.rotation.matrix().data.0;
                let t = base.translation.vector.data.0[0];
                [r[0][0], r[1][0], r[2][0], r[0][1], r[1][1], r[2][1], r[0][2], r[1][2], r[2][2], t[0], t[1], t[2]]
            };
        });
    }
    if reads(1) {
        statements.extend(quote!(let g: [T; 3] = gravity.data.0[0];));
    }
    let b = body(model.robot, &f.dag, &roots, &inputs, false, None);
    statements.extend(b.statements);
    (statements, b.outputs, b.ops)
}

/// A method from its formula; `result` makes the returned value from the outputs and which of
/// them are the constant zero.
fn method(shape: &TreeShape, name: &str, doc: String, model: &TreeModel, f: &Formula, result: impl Fn(&[TokenStream], &[bool]) -> TokenStream) -> Method {
    let (statements, outputs, ops) = emit(model, f);
    let sig = shape.signature(name).unwrap_or_default();
    let value = result(&outputs, &zero_outputs(f));
    let tokens = quote!(#sig { #statements #value });
    Method { name: name.to_string(), doc: format!("{doc}\n\nCost per call: {}.", cost_text(ops)), tokens, ops: Some(ops) }
}

/// Which of `f`'s outputs are the constant zero.
fn zero_outputs(f: &Formula) -> Vec<bool> {
    f.outputs.iter().map(|&id| matches!(f.dag.nodes[id], Node::Lit(r) if r.is_zero())).collect()
}

fn cost_text(o: Ops) -> String {
    format!("{} additions, {} multiplications, {} negations, {} sin_cos", o.add, o.mul, o.neg, o.sin_cos)
}

/// What the frames' Jacobians and poses are, for the docs.
fn frame_convention(model: &TreeModel) -> &'static str {
    if model.tree.composed.is_some() {
        "in the base frame {B}. The Jacobian's columns are the joints, its rows vx, vy, vz, wx, wy, wz the velocity of the frame's origin and the angular velocity, in {B}; a joint after the frame's link has a zero column"
    } else if model.tree.floating {
        "in the world, given the base's pose `base` (the base link's frame in the world). The Jacobian's columns are first the base's linear and angular velocity, both in the base's own frame (Pinocchio's free-flyer convention), then the joints (`JOINTS`); its rows vx, vy, vz, wx, wy, wz are the velocity of the frame's origin and the angular velocity, in the world's axes"
    } else {
        "in the base link's frame. The Jacobian's columns are the joints (`JOINTS`), its rows vx, vy, vz, wx, wy, wz the velocity of the frame's origin and the angular velocity, in the base's axes; a joint off the frame's path has a zero column"
    }
}

fn frame_methods(model: &TreeModel, shape: &TreeShape, f: &TreeFormulas) -> Vec<Method> {
    let v = shape.columns();
    let mut out = Vec::new();
    for (t, (name, link)) in model.tree.tips.iter().enumerate() {
        let link = &model.tree.links[*link].name;
        let path = path_names(model, t).join(", ");
        if let Some(fw) = f.forward.get(t) {
            let doc = format!("The pose of frame `{name}` (link `{link}`) {}.", frame_convention(model).split(". ").next().unwrap_or(""));
            out.push(method(shape, &format!("forward_{name}"), doc, model, fw, |o, _| pose_tokens(o)));
        }
        if let Some(j) = f.jacobian.get(t) {
            let doc = format!("The geometric Jacobian of frame `{name}` (link `{link}`), 6 x {v}, {}. Its path from the base: {path}.", frame_convention(model));
            out.push(method(shape, &format!("jacobian_{name}"), doc, model, j, |o, zero| zeroed_matrices_tokens(o, zero, 6, v, None)));
        }
        if let Some(k) = f.pose_and_joint_columns.get(t) {
            out.push(inverse_kinematics_method(model, shape, &name.to_string(), link, k));
        }
    }
    let k = model.tree.tips.len();
    if let Some(p) = &f.frame_poses {
        let doc = format!("Every frame's pose in `FRAMES` order, {}, from one set of sines and cosines and each shared link frame computed once.", frame_convention(model).split(". ").next().unwrap_or(""));
        out.push(method(shape, crate::symbol::FRAME_POSES, doc, model, p, |o, _| {
            let poses = (0..k).map(|i| pose_tokens(&o[12 * i..12 * i + 12]));
            quote!([#(#poses),*])
        }));
    }
    if let Some(j) = &f.frame_jacobians {
        let doc = format!("Every frame's Jacobian in `FRAMES` order (as `jacobian_<frame>`), 6 x {v} each, {}; the sines, cosines and shared link frames computed once for all.", frame_convention(model));
        out.push(method(shape, crate::symbol::FRAME_JACOBIANS, doc, model, j, |o, zero| zeroed_matrices_tokens(o, zero, 6, v, Some(k))));
    }
    out
}

/// `inverse_kinematics_<frame>`: the runtime's solver on the frame's pose and Jacobian over
/// the joints (`jacobian::ik::Frame`), with the robot's joint limits. With a floating base the
/// base's pose is given and only the joints move. `kinematics` is the frame's pose and joint
/// columns from one arena, so that each iteration pays the sines, cosines and link frames
/// once, not once for `forward_<frame>` and again for `jacobian_<frame>`.
fn inverse_kinematics_method(model: &TreeModel, shape: &TreeShape, frame: &str, link: &str, kinematics: &Formula) -> Method {
    let name = format!("inverse_kinematics_{frame}");
    let sig = shape.signature(&name).unwrap_or_default();
    let (n, robot) = (Literal::usize_unsuffixed(shape.dof), &model.robot.name);
    let (statements, outputs, _) = emit(model, kinematics);
    let zero = zero_outputs(kinematics);
    let (dof, joints) = (shape.dof, super::joint_kinds(model.robot));
    let limits = quote!(&#robot::<f64>::JOINT_LIMITS);
    let path = path_columns(&zero[12..], dof);
    let pose = pose_tokens(&outputs[..12]);
    let tokens = if path.is_empty() || path.len() == dof {
        let columns = zeroed_matrices_tokens(&outputs[12..], &zero[12..], 6, dof, None);
        let kinematics = quote!(|q: &[T; #n]| { #statements (#pose, #columns) });
        quote! {
            #sig {
                let frame = ::jacobian::__private::IkFrameOf::new(#kinematics, [#(#joints),*], #limits);
                ::jacobian::__private::solve_ik(&frame, target, seed, options)
            }
        }
    } else {
        // The path's columns only: the solver steps over those joints (`IkPathOf`).
        let (entries, zeros) = (path_entries(&outputs[12..], &path, dof), path_entries(&zero[12..], &path, dof));
        let columns = zeroed_matrices_tokens(&entries, &zeros, 6, path.len(), None);
        let kinematics = quote!(|q: &[T; #n]| { #statements (#pose, #columns) });
        let path = path.iter().map(|&c| Literal::usize_unsuffixed(c));
        quote! {
            #sig {
                let frame = ::jacobian::__private::IkPathOf::new(#kinematics, [#(#path),*], [#(#joints),*], #limits);
                ::jacobian::__private::solve_path_ik(&frame, target, seed, options)
            }
        }
    };
    let base = if shape.floating { ", with the base at `base`" } else { "" };
    let doc = format!(
        "Joint positions that put frame `{frame}` (link `{link}`) at `target`{base}, starting from `seed`, within `JOINT_LIMITS`: the runtime's solver (`jacobian::ik::solve`) on the pose and Jacobian of `forward_{frame}` and `jacobian_{frame}`, computed together on each iteration. The solver steps over the joints on the frame's path: every other joint keeps its seed's value (moved within its limits if it is outside them, by whole turns where that is enough, else to the nearer limit). `Err(IkError::NotConverged)` holds the best answer found, `Err(IkError::InvalidInput)` a target or seed that is not finite or a rotation that is not orthonormal."
    );
    Method { name, doc, tokens, ops: None }
}

/// The joint columns of a 6 x `dof` Jacobian (row-major `zero` flags) that are not all the
/// constant zero: the joints on a frame's path (and the leaders of mimic joints on it).
fn path_columns(zero: &[bool], dof: usize) -> Vec<usize> {
    (0..dof).filter(|&c| (0..6).any(|r| !zero[r * dof + c])).collect()
}

/// The entries of `path`'s columns of a row-major 6 x `dof` matrix, row-major again.
fn path_entries<X: Clone>(v: &[X], path: &[usize], dof: usize) -> Vec<X> {
    (0..6).flat_map(|r| path.iter().map(move |&c| v[r * dof + c].clone())).collect()
}

fn mass_methods(model: &TreeModel, shape: &TreeShape, f: &TreeFormulas) -> Vec<Method> {
    let v = shape.columns();
    let world = if model.tree.floating { "in the world" } else { "in the base link's frame" };
    let counted = if model.tree.floating { "every link of the tree" } else { "every link the joints move (links rigidly attached to the fixed base carry no joint's load and are not counted)" };
    let mut out = Vec::new();
    if let Some(c) = &f.center_of_mass {
        let doc = format!("The centre of mass {world}: sum of m_i p_i over {counted}, over `TOTAL_MASS`; p_i is the `<inertial><origin>` of link i. Joints off every frame's path are at zero.");
        out.push(method(shape, crate::symbol::CENTER_OF_MASS, doc, model, c, |o, _| vector_tokens(o)));
    }
    if let Some(j) = &f.com_jacobian {
        let doc = format!("The Jacobian of the centre of mass, 3 x {v}, {world}, columns as the frames' Jacobians': column k is z_k x (S_k - M_k o_k) / M, with S_k the sum of m_i p_i and M_k the mass of the links below joint k.");
        out.push(method(shape, crate::symbol::COM_JACOBIAN, doc, model, j, |o, zero| zeroed_matrices_tokens(o, zero, 3, v, None)));
    }
    if let Some(g) = &f.gravity_torques {
        let base = if model.tree.floating { " The first six entries are the base's wrench (force, then torque about the base's origin), in the base's frame." } else { "" };
        let doc = format!("The generalized gravity: the torques (forces at prismatic joints) that hold the robot still against `gravity` (in m/s^2, {world}; (0, 0, -9.81) on Earth with z up), sum over the links of -J_i^T m_i g, as Pinocchio's `computeGeneralizedGravity`.{base}");
        out.push(method(shape, crate::symbol::GRAVITY_TORQUES, doc, model, g, |o, _| vector_tokens(o)));
    }
    out
}

/// The joints on frame `tip`'s path, by their URDF names.
fn path_names(model: &TreeModel, tip: usize) -> Vec<String> {
    let mut names: Vec<String> = Vec::new();
    for &k in &model.paths[tip] {
        let Some(j) = model.tree.links[k].joint else { continue };
        let name = model.robot.joints[j].name.to_string();
        if !names.contains(&name) {
            names.push(name);
        }
    }
    names
}

fn strings(items: &[String]) -> TokenStream {
    quote!(&[#(#items),*])
}

/// `SYMBOLIC`: each frame's path and Jacobian as Whitney's columns, and the mass formulas.
fn symbolic(model: &TreeModel, costs: &[(String, Ops)]) -> TokenStream {
    let p = quote!(::jacobian::__private);
    let name = model.robot.name.to_string();
    let joints = strings(&model.tree.joint_names);
    let floating = model.tree.floating;
    let frames = model.tree.tips.iter().enumerate().map(|(t, (frame, link))| {
        let frame = frame.to_string();
        let link = model.tree.links[*link].name.clone();
        let path = path_names(model, t);
        let mut columns: Vec<String> = Vec::new();
        if floating {
            columns.push("base linear v_j: [R e_j; 0]".into());
            columns.push("base angular w_j: [R e_j x (p - p_base); R e_j]".into());
        }
        columns.extend(path.iter().map(|j| format!("{j}: [z_{j} x (p - o_{j}); z_{j}] (revolute) or [z_{j}; 0] (prismatic)")));
        columns.push(format!("p: the origin of link `{link}`; z_k, o_k: joint k's axis and origin"));
        let path = strings(&path);
        let columns = strings(&columns);
        quote!(#p::SymbolicFrame { name: #frame, link: #link, path: #path, jacobian: #columns })
    });
    let mass = model.total_mass > 0.0;
    let counted = model.tree.links.iter().filter(|l| l.mass > 0.0).count();
    let lines: Vec<String> = if mass {
        vec![
            format!("c = (sum of m_i p_i over the {counted} links with mass) / M"),
            "com_jacobian column k = z_k x (S_k - M_k o_k) / M (revolute), M_k z_k / M (prismatic); S_k, M_k: sum of m_i p_i and of m_i below joint k".into(),
            "gravity_torques_k = -g . (z_k x (S_k - M_k o_k)) (revolute), -M_k g . z_k (prismatic)".into(),
        ]
    } else {
        Vec::new()
    };
    let lines = strings(&lines);
    let total = model.total_mass;
    let snapped = strings(&model.robot.snapped);
    let costs = costs.iter().map(|(m, o)| {
        let (add, mul, div, neg, sc) = (o.add, o.mul, o.div, o.neg, o.sin_cos);
        quote!(#p::Cost { method: #m, add: #add, mul: #mul, div: #div, neg: #neg, sin_cos: #sc })
    });
    quote!(#p::SymbolicTree { name: #name, joints: #joints, floating_base: #floating, frames: &[#(#frames),*], total_mass: #total, mass_properties: #lines, snapped: #snapped, costs: &[#(#costs),*] })
}

/// The whole expansion of a tree.
pub fn generate(model: &TreeModel, f: &TreeFormulas) -> TokenStream {
    let robot = model.robot;
    let (name, vis) = (&robot.name, &robot.vis);
    let shape = shape(model);
    let mut methods = frame_methods(model, &shape, f);
    methods.extend(mass_methods(model, &shape, f));
    methods.push(within_limits_method(robot, shape.signature("within_limits").unwrap_or_default()));
    let method_tokens = method_items(&methods);
    let costs: Vec<(String, Ops)> = methods.iter().filter_map(|m| m.ops.map(|o| (m.name.clone(), o))).collect();
    let symbolic = hygiene::absolute_paths(symbolic(model, &costs));
    let (attrs, cfgs, derives) = split_attributes(&robot.attrs);
    let user_default = derives.iter().any(|d| d.segments.last().is_some_and(|s| s.ident == "Default"));
    let default_impl = (!user_default).then(|| {
        quote! {
            #(#cfgs)*
            impl<T: ::jacobian::__private::Real> ::core::default::Default for #name<T> {
                fn default() -> Self { Self::new() }
            }
        }
    });
    let n = Literal::usize_unsuffixed(robot.dof());
    let k = Literal::usize_unsuffixed(model.tree.tips.len());
    let joints = &model.tree.joint_names;
    let frames: Vec<String> = shape.frames.clone();
    let total = model.total_mass;
    let total_lit = lit_f64(total);
    let file = &model.tree.file;
    let joint_limits = joint_limits_const(robot);
    let dof_doc = format!("The number of joint variables: {}{}.", robot.dof(), if model.tree.floating { " (the Jacobians have six more columns first, the floating base's)" } else { "" });
    let mass_doc = format!("The mass the mass properties count, in kg: {total} ({}).", if model.tree.floating { "every link" } else { "the links the joints move" });
    let new_doc = format!("The tree `{name}`: {} frames, {} joints.", model.tree.tips.len(), robot.dof());
    quote! {
        #(#attrs)*
        #[derive(::core::clone::Clone, ::core::marker::Copy, ::core::fmt::Debug, ::core::cmp::PartialEq #(, #derives)*)]
        #vis struct #name<T = f64> { _scalar: ::core::marker::PhantomData<T> }

        #(#cfgs)*
        // The literals are the file's own numbers, not approximations of `core::f64::consts`.
        #[allow(clippy::approx_constant)]
        impl<T: ::jacobian::__private::Real> #name<T> {
            #[doc = #new_doc]
            pub const fn new() -> Self {
                Self { _scalar: ::core::marker::PhantomData }
            }

            #(#method_tokens)*
        }

        #(#cfgs)*
        #[allow(clippy::approx_constant)]
        impl #name<f64> {
            #[doc = #dof_doc]
            pub const DOF: usize = #n;

            /// The joint variables' URDF names, in the order of `q` (and of the Jacobians' joint columns).
            pub const JOINTS: [&'static str; #n] = [#(#joints),*];

            /// The frames `tips:` names, in the order of `frame_poses` and `frame_jacobians`.
            pub const FRAMES: [&'static str; #k] = [#(#frames),*];

            #[doc = #mass_doc]
            pub const TOTAL_MASS: f64 = #total_lit;

            #joint_limits

            /// What the macro derived, as text (`Display` prints it all).
            pub const SYMBOLIC: ::jacobian::__private::SymbolicTree = #symbolic;
        }

        #default_impl

        #(#cfgs)*
        const _: &[u8] = ::core::include_bytes!(#file);
    }
}

fn lit_f64(x: f64) -> TokenStream {
    let l = Literal::f64_suffixed(x);
    quote!(#l)
}

/// A DH table's named frames and mass properties: the tree methods, in an `impl` of their
/// own beside the chain's, with `FRAMES` and `TOTAL_MASS`.
pub fn table_items(model: &TreeModel, f: &TreeFormulas) -> TokenStream {
    let robot = model.robot;
    let name = &robot.name;
    let shape = shape(model);
    let mut methods = frame_methods(model, &shape, f);
    methods.extend(mass_methods(model, &shape, f));
    let method_tokens = method_items(&methods);
    let (_, cfgs, _) = split_attributes(&robot.attrs);
    let k = Literal::usize_unsuffixed(model.tree.tips.len());
    let frames = &shape.frames;
    let total = lit_f64(model.total_mass);
    let mass_doc = format!("The links' masses from `masses:`, in kg: {}.", model.total_mass);
    quote! {
        #(#cfgs)*
        #[allow(clippy::approx_constant)]
        impl<T: ::jacobian::__private::Real> #name<T> {
            #(#method_tokens)*
        }

        #(#cfgs)*
        impl #name<f64> {
            /// The frames `frames:` names, in the order of `frame_poses` and `frame_jacobians`.
            pub const FRAMES: [&'static str; #k] = [#(#frames),*];

            #[doc = #mass_doc]
            pub const TOTAL_MASS: f64 = #total;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 6 x 4 Jacobian (row-major) whose columns 0 and 2 are zero: the path is 1 and 3, and
    /// its entries are those columns', row by row.
    #[test]
    fn a_path_is_the_columns_that_are_not_all_zero() {
        let zero: Vec<bool> = (0..24).map(|i| i % 4 == 0 || i % 4 == 2 || i == 5).collect();
        assert_eq!(path_columns(&zero, 4), [1, 3]);
        let entries: Vec<usize> = (0..24).collect();
        assert_eq!(path_entries(&entries, &[1, 3], 4), [1, 3, 5, 7, 9, 11, 13, 15, 17, 19, 21, 23]);
        assert!(path_columns(&[true; 12], 2).is_empty());
    }
}
