//! One body for what several methods compute alike. [`Formulas`] -> the same formulas, where
//! every method's subexpressions that are, node for node, also in the shared body (the pose,
//! the base Jacobian of `forward_and_jacobian`, and the tool Jacobian) become [`Node::Host`]
//! leaves: values of that one body, which codegen emits as a private `#[inline(always)]` helper that each such method
//! calls after its own prologue.
//!
//! Why: checking the emitted statements is most of what a robot costs `cargo check`, and the
//! forward kinematics and the Jacobian's columns recur in nearly every method (the pose,
//! both Jacobians, the second-order methods built from the columns). Shared, rustc checks
//! them once. Nothing changes at run time: a shared subexpression is the very same
//! arithmetic, and once the helper is inlined the optimiser drops what a method's outputs do
//! not need. The host's sines and cosines that a method does not read it passes as (0, 1).
//!
//! Not run by [`super::formulas`], whose formulas the property tests evaluate on their own.

use super::dag::{Dag, Id, Node, Ops};
use super::{Formula, Formulas};
use std::collections::HashMap;

/// The shared body: `combined`'s formula and `jacobian_tool`'s, returning their outputs and
/// then every node that another method takes from it, in [`Node::Host`] order.
pub struct Sharing {
    pub body: Formula,
}

/// What a formula takes from the shared body.
#[derive(Clone, Debug, PartialEq)]
pub struct HostPart {
    /// The base angles whose sines and cosines the shared values read: the method computes
    /// them (its prologue) and passes them on.
    pub bases: Vec<u16>,
    /// The shared body's base angles, in the order its helper takes them.
    pub body_bases: Vec<u16>,
    /// How many values the shared body returns.
    pub values: usize,
    /// What the method's arithmetic costs, the shared values included: the emitted code is
    /// the same as without sharing, so the count is the formula's own before the rewrite.
    pub ops: Ops,
}

/// `f` with every method's subexpressions that are also in the shared body taken from it.
pub fn share(mut f: Formulas) -> Formulas {
    if !f.combined.guards.is_empty() || !f.jacobian_tool.guards.is_empty() {
        return f;
    }
    let host = host(&f);
    let mut s = Sharer::new(&host);
    // Every method's formula, `combined`'s own too (it becomes a call of the shared body).
    f = f.map_mut(&mut |g| s.rewrite(g));
    let values = s.values.clone();
    let body_bases = host.dag.trig_bases(&host.dag.reachable(&values));
    let count = values.len();
    f = f.map_mut(&mut |mut g| {
        if let Some(h) = &mut g.host {
            h.body_bases = body_bases.clone();
            h.values = count;
        }
        g
    });
    if count > 0 {
        f.sharing = Some(Sharing { body: Formula { outputs: values, ..host } });
    }
    f
}

/// The shared body: the pose, the base Jacobian (and det) of `combined`, then the tool
/// Jacobian, in one arena. The tool Jacobian's columns are what `joint_torques_tool`'s closed
/// forms and a tool-frame task are made of. The link frames' poses and Jacobians would share
/// little more, for a helper that every method then inlines (and an unoptimised build runs
/// whole) twice as large.
fn host(f: &Formulas) -> Formula {
    let mut dag = f.combined.dag.clone();
    let mut outputs = f.combined.outputs.clone();
    let map = embed(&mut dag, &f.jacobian_tool.dag);
    outputs.extend(f.jacobian_tool.outputs.iter().map(|o| map[o.index()]));
    Formula { dag, guards: Vec::new(), outputs, host: None }
}

struct Sharer {
    /// The host's nodes and every method's, hash-consed together: two nodes are the same
    /// arithmetic exactly when they map to one node here.
    union: Dag,
    /// The host's live operation nodes, by their node in `union`.
    owner: HashMap<Id, Id>,
    /// The host's nodes that the helper returns, its outputs first.
    values: Vec<Id>,
}

impl Sharer {
    fn new(host: &Formula) -> Sharer {
        let mut union = Dag::default();
        let map = embed(&mut union, &host.dag);
        let live = host.dag.reachable(&host.outputs);
        let owner = (0..host.dag.nodes.len())
            .filter(|&i| live[i] && host.dag.nodes[i].children().next().is_some())
            .map(|i| (map[i], Id::from_index(i)))
            .collect();
        Sharer { union, owner, values: host.outputs.clone() }
    }

    /// `g` with its topmost subexpressions that the host computes as [`Node::Host`] leaves.
    fn rewrite(&mut self, g: Formula) -> Formula {
        if g.host.is_some() {
            return g;
        }
        let map = embed(&mut self.union, &g.dag);
        let roots = g.roots();
        let mut shared: HashMap<Id, u32> = HashMap::new();
        let mut seen = vec![false; g.dag.nodes.len()];
        let mut stack = roots.clone();
        while let Some(id) = stack.pop() {
            if std::mem::replace(&mut seen[id.index()], true) {
                continue;
            }
            match self.owner.get(&map[id.index()]) {
                Some(&h) => {
                    let k = self.values.iter().position(|&v| v == h).unwrap_or_else(|| {
                        self.values.push(h);
                        self.values.len() - 1
                    });
                    shared.insert(id, k as u32);
                }
                None => stack.extend(g.dag.nodes[id].children()),
            }
        }
        if shared.is_empty() {
            return g;
        }
        let shared_ids: Vec<Id> = shared.keys().copied().collect();
        let bases = g.dag.trig_bases(&g.dag.reachable(&shared_ids));
        let ops = g.dag.count_ops(&g.dag.reachable(&roots));
        // The rest of the formula, cut at the shared nodes.
        let mut dag = Dag::default();
        let mut new_id: Vec<Option<Id>> = vec![None; g.dag.nodes.len()];
        for (i, node) in g.dag.nodes.iter().enumerate() {
            if !seen[i] {
                continue;
            }
            let node = match shared.get(&Id::from_index(i)) {
                Some(&k) => Node::Host(k),
                None => match node.with_children(|c| new_id[c.index()]) {
                    Some(n) => n,
                    None => continue,
                },
            };
            new_id[i] = Some(dag.add_node(node));
        }
        let remap = |id: Id| new_id[id.index()].unwrap_or(id);
        Formula {
            dag,
            guards: g.guards.iter().map(|&(v, s)| (remap(v), remap(s))).collect(),
            outputs: g.outputs.iter().map(|&o| remap(o)).collect(),
            host: Some(HostPart { bases, body_bases: Vec::new(), values: 0, ops }),
        }
    }
}

/// `dag`'s nodes added to `union`: each node's id there.
fn embed(union: &mut Dag, dag: &Dag) -> Vec<Id> {
    let mut map: Vec<Id> = Vec::with_capacity(dag.nodes.len());
    for node in &dag.nodes {
        let node = node.with_children(|c| map.get(c.index()).copied()).unwrap_or_else(|| node.clone());
        map.push(union.add_node(node));
    }
    map
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::symbolic::poly::TrigFn;

    fn leaf(n: &Node) -> f64 {
        match n {
            Node::Trig(b, TrigFn::Sin) => (0.3 + *b as f64).sin(),
            Node::Trig(b, TrigFn::Cos) => (0.3 + *b as f64).cos(),
            Node::Joint(j) => 0.1 * *j as f64,
            _ => f64::NAN,
        }
    }

    fn formula(dag: Dag, outputs: Vec<Id>) -> Formula {
        Formula { dag, guards: Vec::new(), outputs, host: None }
    }

    #[test]
    fn a_shared_subexpression_is_read_from_the_host_and_the_values_agree() {
        let (s0, c0, s1) = (Node::Trig(0, TrigFn::Sin), Node::Trig(0, TrigFn::Cos), Node::Trig(1, TrigFn::Sin));
        let mut h = Dag::default();
        let (a, b, c) = (h.add_node(s0.clone()), h.add_node(c0.clone()), h.add_node(s1.clone()));
        let ab = h.add_node(Node::Mul(a, b));
        let out = h.add_node(Node::Add(ab, c));
        let host = formula(h, vec![out]);
        // The guest builds b * a (commuted) and more on top of it, in another order.
        let mut g = Dag::default();
        let (gc, gb, ga) = (g.add_node(s1), g.add_node(c0), g.add_node(s0));
        let ba = g.add_node(Node::Mul(gb, ga));
        let sq = g.add_node(Node::Mul(ba, ba));
        let mine = g.add_node(Node::Sub(sq, gc));
        let guest = formula(g, vec![mine, ba]);
        let mut s = Sharer::new(&host);
        let rewritten = s.rewrite(guest.clone());
        let part = rewritten.host.clone().expect("the guest shares b * a");
        assert_eq!(part.bases, vec![0], "the shared value reads base 0 only");
        assert!(rewritten.dag.nodes.iter().any(|n| matches!(n, Node::Host(1))), "b * a is the host's second value");
        assert_eq!(s.values.len(), 2, "the host's output, then the shared product");
        let values: Vec<f64> = s.values.iter().map(|&v| host.dag.eval(v, &leaf)).collect();
        let with_host = |n: &Node| match n {
            Node::Host(k) => values[*k as usize],
            other => leaf(other),
        };
        for (o, r) in guest.outputs.iter().zip(&rewritten.outputs) {
            assert_eq!(guest.dag.eval(*o, &leaf), rewritten.dag.eval(*r, &with_host));
        }
        assert_eq!(part.ops, guest.dag.count_ops(&guest.dag.reachable(&guest.outputs)), "the count is the formula's own");
    }

    #[test]
    fn a_formula_with_nothing_in_common_is_left_alone() {
        let mut h = Dag::default();
        let a = h.add_node(Node::Trig(0, TrigFn::Sin));
        let aa = h.add_node(Node::Mul(a, a));
        let host = formula(h, vec![aa]);
        let mut g = Dag::default();
        let b = g.add_node(Node::Trig(1, TrigFn::Sin));
        let bb = g.add_node(Node::Mul(b, b));
        let guest = formula(g, vec![bb]);
        let rewritten = Sharer::new(&host).rewrite(guest);
        assert!(rewritten.host.is_none());
    }
}
