//! Operation counts of the generated code, so that a change to the code generator that makes
//! the PUMA 560's or the Panda's Jacobian more expensive fails CI.
//!
//! Counted as SymForce counts them ([`Cost::total`]: additions, multiplications, divisions,
//! negations, and a sine and a cosine as one op each), so the targets compare with SymForce
//! 0.12's generated Jacobians of the same tables (`bench/symforce/`, the fewest of its five
//! formulations): 92 ops for the PUMA 560, 169 for the Panda.
//! Run with `--nocapture` to see every method's count.

use jacobian::{Cost, Symbolic};
use jacobian_suite::*;

/// The PUMA 560 (Craig's numbers): 6x6 base-frame Jacobian of the tool point.
const PUMA_JACOBIAN_TARGET: usize = 72;
/// The Panda to its flange: 6x7 base-frame Jacobian of the flange point. The goal for
/// 160; the generator reaches 168 (SymForce 169), so this holds the line where it is: a change
/// that makes it worse fails, one that reaches 160 should lower this bound.
const PANDA_JACOBIAN_TARGET: usize = 168;
/// The goal for the Panda, printed beside the achieved count.
const PANDA_JACOBIAN_GOAL: usize = 160;

fn print_costs(symbolic: &Symbolic) {
    println!("{}:", symbolic.name);
    println!("  {:<22} {:>5} {:>5} {:>5} {:>5} {:>7} {:>6}", "method", "add", "mul", "div", "neg", "sin_cos", "total");
    for c in symbolic.costs {
        println!(
            "  {:<22} {:>5} {:>5} {:>5} {:>5} {:>7} {:>6}",
            c.method,
            c.add,
            c.mul,
            c.div,
            c.neg,
            c.sin_cos,
            c.total()
        );
    }
}

fn jacobian_cost(symbolic: &Symbolic) -> Cost {
    symbolic.cost("jacobian").expect("the Jacobian is always closed-form")
}

#[test]
fn every_gallery_robot_reports_its_costs() {
    for symbolic in [
        TwoLink::SYMBOLIC,
        ThreeLink::SYMBOLIC,
        Puma560::SYMBOLIC,
        Puma560Numeric::SYMBOLIC,
        Stanford::SYMBOLIC,
        Scara::SYMBOLIC,
        Panda::SYMBOLIC,
        Ur5::SYMBOLIC,
    ] {
        print_costs(&symbolic);
        assert!(symbolic.cost("forward").is_some(), "{} has no cost for forward", symbolic.name);
        assert!(symbolic.cost("jacobian").is_some(), "{} has no cost for jacobian", symbolic.name);
    }
}

#[test]
fn puma_560_jacobian_costs_at_most_72_ops() {
    let cost = jacobian_cost(&Puma560Numeric::SYMBOLIC);
    println!("Puma560Numeric::jacobian: {cost:?}, total {}", cost.total());
    assert!(
        cost.total() <= PUMA_JACOBIAN_TARGET,
        "the PUMA 560's Jacobian costs {} ops ({cost:?}), the target is {PUMA_JACOBIAN_TARGET} (SymForce: 92)",
        cost.total()
    );
}

#[test]
fn panda_jacobian_costs_no_more_than_it_does_now() {
    let cost = jacobian_cost(&Panda::SYMBOLIC);
    println!("Panda::jacobian: {cost:?}, total {} (goal {PANDA_JACOBIAN_GOAL})", cost.total());
    assert!(
        cost.total() <= PANDA_JACOBIAN_TARGET,
        "the Panda's Jacobian costs {} ops ({cost:?}), the target is {PANDA_JACOBIAN_TARGET} (SymForce: 169)",
        cost.total()
    );
}

#[test]
fn jacobians_need_one_sin_cos_per_joint_that_moves_them() {
    // Joint 6 of the PUMA and joint 7 of the Panda only spin the tool about its own point,
    // so neither Jacobian depends on them: the sin/cos floor the benchmarks measure.
    assert_eq!(jacobian_cost(&Puma560Numeric::SYMBOLIC).sin_cos, 5);
    assert_eq!(jacobian_cost(&Panda::SYMBOLIC).sin_cos, 6);
}

/// The second-order methods of the PUMA 560 and the Panda: each within the count
/// it has today (a change that makes one more expensive fails), J_dot qd cheaper than forming
/// J_dot and multiplying by qd (6 rows of N products and N - 1 sums), the Hessian and J_dot
/// on the Jacobian's own sines and cosines, and the link frames on one set for the chain.
#[test]
fn second_order_costs_hold_their_line() {
    let bounds = [(Puma560Numeric::SYMBOLIC, 6, [("jacobian_dot", 159), ("jacobian_dot_qd", 170), ("hessian", 133), ("link_poses", 129), ("link_jacobians", 113)]), (Panda::SYMBOLIC, 7, [("jacobian_dot", 363), ("jacobian_dot_qd", 349), ("hessian", 410), ("link_poses", 149), ("link_jacobians", 211)])];
    for (symbolic, n, methods) in bounds {
        for (method, bound) in methods {
            let cost = symbolic.cost(method).unwrap_or_else(|| panic!("{} has no cost for {method}", symbolic.name));
            println!("{}::{method}: {cost:?}, total {}", symbolic.name, cost.total());
            assert!(cost.total() <= bound, "{}::{method} costs {} ops, at most {bound} before", symbolic.name, cost.total());
        }
        let cost = |m: &str| symbolic.cost(m).map(|c| c.total()).unwrap_or(usize::MAX);
        assert!(cost("jacobian_dot_qd") < cost("jacobian_dot") + 6 * (2 * n - 1), "{}: J_dot qd is not cheaper than J_dot times qd", symbolic.name);
        let sin_cos = |m: &str| symbolic.cost(m).map(|c| c.sin_cos);
        assert_eq!(sin_cos("jacobian_dot"), sin_cos("jacobian"));
        assert_eq!(sin_cos("hessian"), sin_cos("jacobian"));
        assert_eq!(sin_cos("link_poses"), sin_cos("forward"));
        assert_eq!(sin_cos("jacobian_dot_qd_sin_cos"), Some(0));
    }
}
