//! `generate:` selects the square-task methods: the named ones are emitted and work.
//! (That the others are absent is `tests/ui/method-not-named-in-generate.rs`.)

use jacobian::nalgebra::Vector2;

jacobian::robot! {
    /// Craig's two-link arm, with only the joint rates of its square task.
    pub struct RatesOnly;
    convention: modified;
    params: l1, l2;
    links: [
        (alpha, a,  d, theta),
        (0,     0,  0, q1),
        (0,     l1, 0, q2),
    ];
    tool: (0, l2, 0, 0);
    task: [vx, vy] in base;
    generate: joint_rates;
}

jacobian::robot! {
    /// The same arm with `det` and `singularity` named, in another order.
    pub struct DetOnly;
    convention: modified;
    params: l1, l2;
    links: [
        (alpha, a,  d, theta),
        (0,     0,  0, q1),
        (0,     l1, 0, q2),
    ];
    tool: (0, l2, 0, 0);
    task: [vx, vy] in base;
    generate: singularity, det;
}

#[test]
fn named_methods_are_generated() {
    let q: [f64; 2] = [0.3, 1.1];
    let rates = RatesOnly::new(1.0, 0.5).joint_rates(&q, &Vector2::new(1.0, 0.0)).expect("not singular");
    let j = RatesOnly::new(1.0, 0.5).task_jacobian(&q);
    assert!((j * rates - Vector2::new(1.0, 0.0)).norm() < 1e-12);
    let arm = DetOnly::new(1.0, 0.5);
    assert!((arm.det(&q) - 0.5 * q[1].sin()).abs() < 1e-15);
    assert!(arm.singularity(&[0.3, 0.0], 1e-9).is_some());
}
