//! Chains beyond the textbook: long planar and spatial chains, calibrated twists
//! that are not quarter turns, numbers as programs print them. The longer ones have no closed
//! forms the macro keeps (it composes their link transforms in the emitted code, and a
//! 6-row task's determinant comes from LU at run time); every one is checked against the
//! numeric chain built by hand from the same table, finite differences and velocity
//! propagation (`support::agree`), and the numeric task methods against identities.

mod support;

use jacobian::nalgebra::{IsometryMatrix3, SMatrix, SVector};
use jacobian::{Convention, DhChain};
use support::*;

jacobian::robot! {
    /// Ten parallel axes: one running sum of angles, c12..10 as a single atom.
    pub struct Planar10;
    convention: modified;
    links: [
        (alpha, a,   d, theta),
        (0,     0,   0, q1),
        (0,     0.1, 0, q2),
        (0,     0.2, 0, q3),
        (0,     0.3, 0, q4),
        (0,     0.4, 0, q5),
        (0,     0.5, 0, q6),
        (0,     0.6, 0, q7),
        (0,     0.7, 0, q8),
        (0,     0.8, 0, q9),
        (0,     0.9, 0, q10),
    ];
    tool: (0, 1.0, 0, 0);
    task: [vx, vy, wz] in base;
}

jacobian::robot! {
    /// Sixteen parallel axes and the planar task: 560 minors of 3 x 3, whose manipulability is
    /// too large a formula to emit, so it is computed at run time.
    pub struct Planar16;
    convention: modified;
    links: [
        (alpha, a,    d, theta),
        (0,     0,    0, q1),
        (0,     0.1,  0, q2),
        (0,     0.15, 0, q3),
        (0,     0.2,  0, q4),
        (0,     0.25, 0, q5),
        (0,     0.3,  0, q6),
        (0,     0.35, 0, q7),
        (0,     0.4,  0, q8),
        (0,     0.45, 0, q9),
        (0,     0.5,  0, q10),
        (0,     0.55, 0, q11),
        (0,     0.6,  0, q12),
        (0,     0.65, 0, q13),
        (0,     0.7,  0, q14),
        (0,     0.75, 0, q15),
        (0,     0.8,  0, q16),
    ];
    task: [vx, vy, wz] in base;
}

fn planar16_chain() -> DhChain<f64, 16> {
    DhChain::new(Convention::Modified, std::array::from_fn(|i| revolute(0.0, if i == 0 { 0.0 } else { 0.05 + 0.05 * i as f64 }, 0.0, 0.0)))
}

fn planar10_chain() -> DhChain<f64, 10> {
    DhChain::new(Convention::Modified, std::array::from_fn(|i| revolute(0.0, 0.1 * i as f64, 0.0, 0.0)))
        .with_tool(IsometryMatrix3::translation(1.0, 0.0, 0.0))
}

jacobian::robot! {
    /// Sixteen joints with twists of 0 and +-90 degrees: a snake arm, composed link by link.
    pub struct Snake16;
    convention: modified;
    links: [
        (alpha,  a,    d,    theta),
        (0,      0,    0.05, q1),
        (90deg,  0.11, 0.06, q2),
        (0,      0.12, 0.07, q3),
        (-90deg, 0.13, 0.05, q4),
        (90deg,  0.14, 0.06, q5),
        (0,      0.15, 0.07, q6),
        (-90deg, 0.16, 0.05, q7),
        (90deg,  0.17, 0.06, q8),
        (0,      0.18, 0.07, q9),
        (-90deg, 0.19, 0.05, q10),
        (90deg,  0.20, 0.06, q11),
        (0,      0.21, 0.07, q12),
        (-90deg, 0.22, 0.05, q13),
        (90deg,  0.23, 0.06, q14),
        (0,      0.24, 0.07, q15),
        (-90deg, 0.25, 0.05, q16),
    ];
    tool: (0, 0, 0.1, 0);
    task: [vx, vy, vz, wx, wy, wz] in tool;
}

fn snake16_chain() -> DhChain<f64, 16> {
    let alphas: [f64; 3] = [90.0, 0.0, -90.0];
    DhChain::new(
        Convention::Modified,
        std::array::from_fn(|i| {
            let alpha = if i == 0 { 0.0 } else { alphas[(i - 1) % 3].to_radians() };
            let a = if i == 0 { 0.0 } else { 0.1 + 0.01 * i as f64 };
            revolute(alpha, a, [0.05, 0.06, 0.07][i % 3], 0.0)
        }),
    )
    .with_tool(IsometryMatrix3::translation(0.0, 0.0, 0.1))
}

jacobian::robot! {
    /// A calibrated six-joint arm: twists of 13 to 63 degrees, lengths with 17 digits, a
    /// full task whose determinant has no closed form (LU at run time).
    pub struct Calibrated6;
    convention: modified;
    links: [
        (alpha,  a,                    d,        theta),
        (0,      0,                    0.1625,   q1),
        (13deg,  0.030309000000000003, 0,        q2 - 90deg),
        (30deg,  -0.425,               1e-300,   q3),
        (47deg,  -0.3922,              0.1333,   q4 + 0.1),
        (63deg,  0,                    0.0997,   q5),
        (-29deg, 0,                    0.0996,   q6),
    ];
    task: [vx, vy, vz, wx, wy, wz] in base;
}

fn calibrated6_chain() -> DhChain<f64, 6> {
    let d = |deg: f64| deg.to_radians();
    DhChain::new(
        Convention::Modified,
        [
            revolute(0.0, 0.0, 0.1625, 0.0),
            revolute(d(13.0), 0.030309000000000003, 0.0, -std::f64::consts::FRAC_PI_2),
            revolute(d(30.0), -0.425, 1e-300, 0.0),
            revolute(d(47.0), -0.3922, 0.1333, 0.1),
            revolute(d(63.0), 0.0, 0.0997, 0.0),
            revolute(d(-29.0), 0.0, 0.0996, 0.0),
        ],
    )
}

jacobian::robot! {
    /// Standard convention, a prismatic joint between odd twists, `1.5708` as a twist (pi/2
    /// as an exporter writes it) and an exponent.
    pub struct Mixed7;
    convention: standard;
    links: [
        (theta,      d,          a,       alpha),
        (q1,         0.34,       0,       1.5708),
        (q2,         0,          0.4,     -0.2),
        (0.3,        q3 + 0.5,   0,       -1.5708),
        (q4,         2.5e-1,     0.05,    0.7),
        (q5 - 10deg, 0,          0,       -1.2),
        (q6,         0,          0.088,   1.5708),
        (q7,         0.107,      0,       0),
    ];
    task: [vx, vy, vz, wx, wy, wz] in base;
}

// 1.5708 is the table's number on purpose (pi/2 as an exporter writes it), not FRAC_PI_2.
#[allow(clippy::approx_constant)]
fn mixed7_chain() -> DhChain<f64, 7> {
    DhChain::new(
        Convention::Standard,
        [
            revolute(1.5708, 0.0, 0.34, 0.0),
            revolute(-0.2, 0.4, 0.0, 0.0),
            prismatic(-1.5708, 0.0, 0.5, 0.3),
            revolute(0.7, 0.05, 0.25, 0.0),
            revolute(-1.2, 0.0, 0.0, -(10f64).to_radians()),
            revolute(1.5708, 0.088, 0.0, 0.0),
            revolute(0.0, 0.0, 0.107, 0.0),
        ],
    )
}

#[test]
fn ten_planar_joints_match_the_chain() {
    agree(&Planar10::new(), &planar10_chain(), &[], 21);
    // The running sum makes the orientation one atom, as the book writes c123: no products.
    let r00 = Planar10::SYMBOLIC.rotation[0][0];
    assert!(r00.starts_with("cos(th1 + th2") && !r00.contains('*'), "{r00}");
}

#[test]
fn sixteen_joints_match_the_chain() {
    agree(&Snake16::new(), &snake16_chain(), &[], 22);
    let (robot, chain) = (Snake16::new(), snake16_chain());
    let mut rng = Rng::new(23);
    for _ in 0..25 {
        let q: [f64; 16] = rng.config(&[]);
        assert!((robot.task_jacobian(&q) - chain.jacobian_tool(&q)).amax() < 1e-9);
    }
}

#[test]
fn calibrated_twists_and_seventeen_digit_numbers_match_the_chain() {
    agree(&Calibrated6::new(), &calibrated6_chain(), &[], 24);
}

#[test]
fn a_slide_between_odd_twists_matches_the_chain() {
    agree(&Mixed7::new(), &mixed7_chain(), &[2], 25);
}

/// The numeric square-task methods against identities: det = det J, J^-1 J = I,
/// J * joint_rates(v) = v, and `None` where the rates cannot be finite.
#[test]
fn a_task_without_a_closed_form_determinant_is_solved_by_lu() {
    let (robot, chain) = (Calibrated6::new(), calibrated6_chain());
    let mut rng = Rng::new(26);
    for _ in 0..50 {
        let q: [f64; 6] = rng.config(&[]);
        let j = chain.jacobian(&q);
        assert!((robot.det(&q) - j.determinant()).abs() < 1e-12 * j.amax().powi(6).max(1.0));
        let inverse = robot.inverse(&q).expect("a random configuration is regular");
        assert!((inverse * j - SMatrix::<f64, 6, 6>::identity()).amax() < 1e-8);
        let v = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let rates = robot.joint_rates(&q, &v).expect("regular");
        assert!((j * rates - v).amax() < 1e-9);
        // A tolerance of 1 covers every configuration (|det| <= the column norms' product).
        assert!(robot.singularity(&q, 1.0).is_some());
        assert!(robot.singularity(&q, 0.0).is_none());
        let nan = SVector::<f64, 6>::from_element(f64::NAN);
        assert_eq!(robot.joint_rates(&q, &nan), None);
    }
    let mut q = [0.0; 6];
    q[0] = f64::NAN;
    assert_eq!(robot.inverse(&q), None);
}

jacobian::robot! {
    /// Craig's PUMA 560 with its task rows listed angular first (an odd permutation).
    pub struct PumaAngularFirst;
    convention: modified;
    links: [
        (alpha,  a,      d,       theta),
        (0,      0,      0,       q1),
        (-90deg, 0,      0,       q2),
        (0,      0.4318, 0.15005, q3),
        (-90deg, 0.0203, 0.4318,  q4),
        (90deg,  0,      0,       q5),
        (-90deg, 0,      0,       q6),
    ];
    task: [wx, wy, wz, vx, vy, vz] in base;
}

/// Found by review: the factored det of a 6-row task was computed for the rows in the order
/// vx..wz, whatever order the task listed them in, so a permuted task's det had the wrong
/// sign. det must be the determinant of `task_jacobian`, and the inverse its inverse.
#[test]
fn a_task_with_permuted_rows_has_the_determinant_of_its_own_jacobian() {
    let robot = PumaAngularFirst::new();
    let mut rng = Rng::new(27);
    for _ in 0..50 {
        let q: [f64; 6] = rng.config(&[]);
        let j = robot.task_jacobian(&q);
        assert!((robot.det(&q) - j.determinant()).abs() < 1e-12, "det {} vs {}", robot.det(&q), j.determinant());
        if let Some(inverse) = robot.inverse(&q) {
            assert!((inverse * j - SMatrix::<f64, 6, 6>::identity()).amax() < 1e-6);
        }
    }
}

#[test]
fn manipulability_is_closed_form_where_it_fits_and_computed_at_run_time_beyond() {
    // Ten joints: a closed form (120 minors). Sixteen: none, and the run-time value. Both
    // against sqrt(det(J J^T)) of the task Jacobian, which `agree` checks against the chain.
    agree(&Planar16::new(), &planar16_chain(), &[], 23);
    let closed = |s: &jacobian::Symbolic| s.task.as_ref().and_then(|t| t.manipulability).is_some();
    assert!(closed(&Planar10::SYMBOLIC) && !closed(&Planar16::SYMBOLIC));
    let mut rng = Rng::new(24);
    for _ in 0..20 {
        let q10: [f64; 10] = std::array::from_fn(|_| rng.uniform(-std::f64::consts::PI, std::f64::consts::PI));
        let q16: [f64; 16] = std::array::from_fn(|_| rng.uniform(-std::f64::consts::PI, std::f64::consts::PI));
        let (a, b) = (Planar10::new(), Planar16::new());
        let w10 = jacobian::redundancy::manipulability(&a.task_jacobian(&q10));
        let w16 = jacobian::redundancy::manipulability(&b.task_jacobian(&q16));
        assert!((a.manipulability(&q10) - w10).abs() <= 1e-12 * (1.0 + w10), "{} against {w10}", a.manipulability(&q10));
        assert!((b.manipulability(&q16) - w16).abs() <= 1e-12 * (1.0 + w16), "{} against {w16}", b.manipulability(&q16));
    }
}
