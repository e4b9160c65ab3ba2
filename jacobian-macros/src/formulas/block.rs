//! inverse and joint_rates of a 6 x 6 task with a spherical wrist, in closed form from its
//! block-triangular form (see `task::BlockInverse`): two 3 x 3 adjugates over the factored
//! determinants of the blocks, instead of a 6 x 6 LU.

use super::dag::{Dag, Id, Node, Signed};
use super::staged::{add, mul, neg, resolve, small, S};
use crate::symbolic::number::Number;
use crate::task::BlockInverse;

/// sum_j m[i][j] * x[j] for a matrix of polynomials and staged x.
fn apply(dag: &mut Dag, m: &[Vec<crate::symbolic::poly::Poly>], x: &[S; 3]) -> [S; 3] {
    std::array::from_fn(|i| {
        (0..3).fold(None, |acc, j| {
            let e = small(dag, &m[i][j]);
            let t = mul(dag, e, x[j]);
            add(dag, acc, t)
        })
    })
}

/// R^T x.
fn rotate_back(dag: &mut Dag, blk: &BlockInverse, x: &[S; 3]) -> [S; 3] {
    std::array::from_fn(|i| {
        (0..3).fold(None, |acc, r| {
            let e = small(dag, &blk.rot[r][i]);
            let t = mul(dag, e, x[r]);
            add(dag, acc, t)
        })
    })
}

/// The joint rates for the task velocity `v`: `inv_a`, `inv_c` are 1/det A and 1/det C.
pub fn solve(dag: &mut Dag, blk: &BlockInverse, v: &[S; 6], inv_a: Id, inv_c: Id) -> [Id; 6] {
    let d: [S; 3] = std::array::from_fn(|i| small(dag, &blk.offset[i]));
    let w = [v[3], v[4], v[5]];
    // The velocity of the point: v + d x w.
    let moved: [S; 3] = std::array::from_fn(|i| {
        let (j, k) = ((i + 1) % 3, (i + 2) % 3);
        let x = mul(dag, d[j], w[k]);
        let y = mul(dag, d[k], w[j]);
        let cross = add(dag, x, neg(y));
        add(dag, v[i], cross)
    });
    let u = rotate_back(dag, blk, &moved);
    let wk = rotate_back(dag, blk, &w);
    let inv_a = Some(Signed { id: inv_a, negated: false });
    let inv_c = Some(Signed { id: inv_c, negated: false });
    let xa = apply(dag, &blk.adj_a, &u);
    let x: [S; 3] = std::array::from_fn(|i| mul(dag, xa[i], inv_a));
    let bx = apply(dag, &blk.b, &x);
    let t: [S; 3] = std::array::from_fn(|i| add(dag, wk[i], neg(bx[i])));
    let yc = apply(dag, &blk.adj_c, &t);
    let y: [S; 3] = std::array::from_fn(|i| mul(dag, yc[i], inv_c));
    let all = [x[0], x[1], x[2], y[0], y[1], y[2]];
    all.map(|s| resolve(dag, s))
}

/// 1 / x.
pub fn reciprocal(dag: &mut Dag, x: Id) -> Id {
    let one = dag.lit(Number::ONE);
    dag.add_node(Node::Div(one, x))
}
