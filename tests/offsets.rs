//! Everything a table can say beyond plain joint variables: constant offsets that are and are
//! not multiples of 90 degrees, a reversed joint (-q), a prismatic joint with an offset, a
//! constant twist that is not a quarter turn, a twist given as a parameter, and base and tool
//! frames; checked against the numeric chain built by hand with the same numbers.

mod support;

use jacobian::kinematics::finite_difference_jacobian;
use jacobian::nalgebra::IsometryMatrix3;
use jacobian::{Convention, DhChain, DhLink, Joint};
use std::f64::consts::FRAC_PI_2;
use support::*;

jacobian::robot! {
    /// A made-up arm that uses every kind of cell.
    pub struct Everything;
    convention: modified;
    params: l1, tw;
    links: [
        (alpha,  a,   d,        theta),
        (0,      0,   0.2,      q1),
        (-90deg, 0.1, 0,        q2 - 90deg),
        (30deg,  l1,  0,        -q3 + 0.25),
        (tw,     0,   q4 + 0.1, 45deg),
        (90deg,  0,   0.05,     q5 + 180deg),
    ];
    tool: (0, 0.02, 0.1, 90deg);
    base: (0, 0.3, 0.4, -90deg);
    task: [vx, vy, vz, wx, wy] in tool;
}

jacobian::robot! {
    /// The same arm in the standard convention with a reversed prismatic joint.
    pub struct EverythingStandard;
    convention: standard;
    params: l1;
    links: [
        (theta,       d,         a,   alpha),
        (q1 + 0.3,    0.2,       0.1, -90deg),
        (q2,          0,         l1,  0),
        (-90deg,      -q3 + 0.5, 0,   90deg),
        (q4 - 180deg, 0.1,       0,   20deg),
    ];
    tool: (0, 0.1, 0, 0);
}

/// The chain for `Everything`, written from the table by hand. The reversed joint 3 is a
/// revolute joint whose variable enters with a minus sign: the chain adds q, so it is fed -q3.
fn everything_chain(l1: f64, tw: f64) -> DhChain<f64, 5> {
    let r = |alpha, a, d, theta| DhLink { alpha, a, d, theta, joint: Joint::Revolute };
    let p = |alpha, a, d, theta| DhLink { alpha, a, d, theta, joint: Joint::Prismatic };
    let base = DhLink { alpha: 0.0, a: 0.3, d: 0.4, theta: -FRAC_PI_2, joint: Joint::Revolute }.transform(Convention::Modified, 0.0);
    let tool = DhLink { alpha: 0.0, a: 0.02, d: 0.1, theta: FRAC_PI_2, joint: Joint::Revolute }.transform(Convention::Modified, 0.0);
    DhChain::new(
        Convention::Modified,
        [
            r(0.0, 0.0, 0.2, 0.0),
            r(-FRAC_PI_2, 0.1, 0.0, -FRAC_PI_2),
            r(30f64.to_radians(), l1, 0.0, 0.25),
            p(tw, 0.0, 0.1, 45f64.to_radians()),
            r(FRAC_PI_2, 0.0, 0.05, std::f64::consts::PI),
        ],
    )
    .with_base(base)
    .with_tool(tool)
}

#[test]
fn every_kind_of_cell_matches_the_hand_built_chain() {
    let (l1, tw) = (0.35, 0.4);
    let robot = Everything::new(l1, tw);
    let chain = everything_chain(l1, tw);
    let mut rng = Rng::new(61);
    for _ in 0..100 {
        let q: [f64; 5] = rng.config(&[3]);
        let mut qc = q;
        qc[2] = -q[2];
        assert!(pose_diff(&robot.forward(&q), &chain.forward(&qc)) < 1e-12);
        // The chain's column 3 is d/d(-q3): flip it.
        let mut jc = chain.jacobian(&qc);
        let flipped = -jc.column(2);
        jc.set_column(2, &flipped);
        assert!((robot.jacobian(&q) - jc).amax() < 1e-12);
        let fd = finite_difference_jacobian(&robot, &q, 1e-6);
        assert!((robot.jacobian(&q) - fd).amax() < 1e-8);
        let task = robot.task_jacobian(&q);
        let jt = robot.jacobian_tool(&q);
        for (k, row) in [0usize, 1, 2, 3, 4].iter().enumerate() {
            assert!((task.row(k) - jt.row(*row)).amax() < 1e-15);
        }
        let sc = q.map(f64::sin_cos);
        assert!((robot.jacobian_sin_cos(&q, &sc) - robot.jacobian(&q)).amax() < 1e-12, "offsets folded into the caller's sin/cos");
    }
}

#[test]
fn quarter_turn_offsets_fold_exactly_into_the_trig() {
    // sin(q2 - 90deg) = -c2: no constant angle symbol, and no 6e-17 anywhere.
    let angles = Everything::SYMBOLIC.angles;
    assert!(angles.iter().any(|a| a.contains("th2 = q2") && !a.contains("q2 +")), "{angles:?}");
    assert!(angles.iter().any(|a| a.contains("th3 = -q3 + 0.25")), "{angles:?}");
    let robot = Everything::new(0.35, 0.4);
    let pose = robot.forward(&[0.0; 5]);
    assert!(pose.translation.vector.iter().all(|x: &f64| x.is_finite()));
}

#[test]
fn standard_convention_offsets_and_reversed_prismatic_joint_match_the_chain() {
    let l1 = 0.45;
    let robot = EverythingStandard::new(l1);
    let r = |alpha: f64, a, d, theta| DhLink { alpha, a, d, theta, joint: Joint::Revolute };
    let chain = DhChain::new(
        Convention::Standard,
        [
            r(-FRAC_PI_2, 0.1, 0.2, 0.3),
            r(0.0, l1, 0.0, 0.0),
            DhLink { alpha: FRAC_PI_2, a: 0.0, d: 0.5, theta: -FRAC_PI_2, joint: Joint::Prismatic },
            r(20f64.to_radians(), 0.0, 0.1, -std::f64::consts::PI),
        ],
    )
    .with_tool(IsometryMatrix3::translation(0.0, 0.0, 0.1));
    let mut rng = Rng::new(62);
    for _ in 0..100 {
        let q: [f64; 4] = rng.config(&[2]);
        let mut qc = q;
        qc[2] = -q[2];
        assert!(pose_diff(&robot.forward(&q), &chain.forward(&qc)) < 1e-12);
        let mut jc = chain.jacobian(&qc);
        let flipped = -jc.column(2);
        jc.set_column(2, &flipped);
        assert!((robot.jacobian(&q) - jc).amax() < 1e-12);
    }

}
