//! A tree's structure, derived: each frame's path of joints, each link's subtree and the
//! masses they carry. A tree is always composed link by link (`formulas/tree.rs`): its frames
//! share every prefix, which the expanded closed forms of separate chains would repeat.

use crate::lower::model::{Robot, Tree};

pub struct TreeModel<'a> {
    pub robot: &'a Robot,
    pub tree: &'a Tree,
    /// Each frame's links from the base's first child to the frame's link whose joints move
    /// it (ordered from the base).
    pub paths: Vec<Vec<usize>>,
    /// Each link's mass plus that of every link below it (kg).
    pub subtree_mass: Vec<f64>,
    /// The mass the tree's mass properties count: `subtree_mass` of the base.
    pub total_mass: f64,
}

impl TreeModel<'_> {
    /// The methods' variables: the joints', and first the base's six with a floating base.
    pub fn columns(&self) -> usize {
        self.robot.dof() + if self.tree.floating { 6 } else { 0 }
    }

    /// The column of variable `v` (after the base's six).
    pub fn column(&self, v: usize) -> usize {
        v + if self.tree.floating { 6 } else { 0 }
    }
}

/// `tree`'s structure. Rule (a panic-free guarantee, and checked before): every link's parent
/// comes before it.
pub fn derive<'a>(robot: &'a Robot, tree: &'a Tree) -> syn::Result<TreeModel<'a>> {
    let n = tree.links.len();
    if tree.links.iter().enumerate().any(|(i, l)| l.parent.is_some_and(|p| p >= i)) {
        return Err(syn::Error::new(robot.name.span(), "the tree's links are out of order (an internal error: please report it)"));
    }
    let mut subtree_mass: Vec<f64> = tree.links.iter().map(|l| l.mass).collect();
    for i in (1..n).rev() {
        if let Some(p) = tree.links[i].parent {
            subtree_mass[p] += subtree_mass[i];
        }
    }
    let paths = tree
        .tips
        .iter()
        .map(|&(_, tip)| {
            let mut path = Vec::new();
            let mut at = Some(tip);
            while let Some(i) = at {
                if tree.links[i].joint.is_some() {
                    path.push(i);
                }
                at = tree.links[i].parent;
            }
            path.reverse();
            path
        })
        .collect();
    let total_mass = subtree_mass.first().copied().unwrap_or(0.0);
    if !total_mass.is_finite() {
        return Err(syn::Error::new(robot.name.span(), format!("the links' masses add up to {total_mass} kg: write finite masses in the file")));
    }
    Ok(TreeModel { robot, tree, paths, subtree_mass, total_mass })
}
