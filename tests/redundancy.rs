//! The redundant planar 3R arm (problem 3) through the generated code and the runtime's
//! redundancy tools: the closed-form manipulability against the SVD, the pseudo-inverse
//! identities, null-space motion and damped least squares at a singularity.

mod support;

use jacobian::nalgebra::{Vector2, Vector3};
use jacobian::redundancy::{damped_least_squares, manipulability, null_space_projector, pseudo_inverse, rank};
use jacobian_suite::ThreeLinkPosition;
use support::Rng;

#[test]
fn closed_form_manipulability_equals_the_svd() {
    let arm = ThreeLinkPosition::new(1.0, 0.8, 0.4);
    let mut rng = Rng::new(51);
    for _ in 0..100 {
        let q: [f64; 3] = rng.config(&[]);
        let j = arm.task_jacobian(&q);
        let svd = manipulability(&j);
        assert!((arm.manipulability(&q) - svd).abs() < 1e-12, "{} vs {svd}", arm.manipulability(&q));
    }
    // Stretched out: every 2 x 2 minor vanishes.
    assert!(arm.manipulability(&[0.3, 0.0, 0.0]) < 1e-15);
}

#[test]
fn the_task_is_2_by_3_with_rank_2_and_a_null_space() {
    let arm = ThreeLinkPosition::new(1.0, 0.8, 0.4);
    let mut rng = Rng::new(52);
    for _ in 0..100 {
        let q: [f64; 3] = rng.config(&[]);
        let j = arm.task_jacobian(&q);
        assert_eq!(rank(&j, 1e-9), 2);
        let jp = pseudo_inverse(&j, 1e-9);
        assert!((j * jp * j - j).amax() < 1e-12);
        assert!((jp * j * jp - jp).amax() < 1e-10 * jp.amax().max(1.0));
        let z = Vector3::new(rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0), rng.uniform(-1.0, 1.0));
        let null = null_space_projector(&j, 1e-9) * z;
        assert!((j * null).norm() < 1e-12, "the tip stays still");
    }
}

#[test]
fn damped_least_squares_stays_finite_at_the_stretched_pose() {
    let arm = ThreeLinkPosition::new(1.0, 0.8, 0.4);
    let j = arm.task_jacobian(&[0.3, 0.0, 0.0]);
    assert_eq!(rank(&j, 1e-9), 1);
    let qd = damped_least_squares(&j, &Vector2::new(1.0, 1.0), 0.01).expect("lambda > 0");
    assert!(qd.iter().all(|x: &f64| x.is_finite()));
    assert!(damped_least_squares(&j, &Vector2::new(1.0, 1.0), 0.0).is_none());
}
