//! Six-joint arms whose wrist axes do not meet (Universal Robots' arms and their kin): there
//! is no wrist centre to split the Jacobian about, but the inverse and the joint rates still
//! come from the triangular solve in the frame where it splits finest
//! (`task::TriangularInverse`: for these, in {4} about the origin of {4}).
//! Each arm is checked against its table rebuilt by hand as a numeric chain (an independent
//! path to the same Jacobian): inverse times J is the identity, J times the joint rates is
//! the task velocity, the rates equal nalgebra's LU on the chain's Jacobian, and the known
//! singular configurations give `None`.
//!
//! The UR parameters are Universal Robots' published DH tables (standard convention,
//! metres); the UR5 itself is in the gallery (`src/lib.rs`).

mod support;

use jacobian::nalgebra::{SMatrix, SVector};
use jacobian::{Convention, DhChain};
use std::f64::consts::FRAC_PI_2;
use support::{revolute, Rng};

macro_rules! universal_robot {
    ($(#[$doc:meta])* $name:ident, $d1:literal, $a2:literal, $a3:literal, $d4:literal, $d5:literal, $d6:literal) => {
        jacobian::robot! {
            $(#[$doc])*
            pub struct $name;
            convention: standard;
            links: [
                (theta, d,   a,   alpha),
                (q1,    $d1, 0,   90deg),
                (q2,    0,   $a2, 0),
                (q3,    0,   $a3, 0),
                (q4,    $d4, 0,   90deg),
                (q5,    $d5, 0,   -90deg),
                (q6,    $d6, 0,   0),
            ];
            task: [vx, vy, vz, wx, wy, wz] in base;
        }
    };
}

universal_robot!(/// UR3 (CB-series).
    Ur3, 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819);
universal_robot!(/// UR10 (CB-series).
    Ur10, 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922);
universal_robot!(/// UR3e.
    Ur3e, 0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921);
universal_robot!(/// UR5e.
    Ur5e, 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996);
universal_robot!(/// UR10e.
    Ur10e, 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655);
universal_robot!(/// UR16e.
    Ur16e, 0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655);

jacobian::robot! {
    /// A UR-type arm in the modified convention with the task in the tool frame, a tool
    /// offset and a base rotated about z: the same solve, reached through the other
    /// frame change (R of {k} in {T}, d in {T}).
    pub struct Ur5eTool;
    convention: modified;
    links: [
        (alpha,  a,       d,      theta),
        (0,      0,       0.1625, q1),
        (90deg,  0,       0,      q2),
        (0,      -0.425,  0,      q3),
        (0,      -0.3922, 0.1333, q4),
        (90deg,  0,       0.0997, q5),
        (-90deg, 0,       0.0996, q6),
    ];
    tool: (0, 0.02, 0.15, 0);
    base: (0, 0, 0, 30deg);
    task: [vx, vy, vz, wx, wy, wz] in tool;
}

fn ur_chain(d1: f64, a2: f64, a3: f64, d4: f64, d5: f64, d6: f64) -> DhChain<f64, 6> {
    DhChain::new(
        Convention::Standard,
        [
            revolute(FRAC_PI_2, 0.0, d1, 0.0),
            revolute(0.0, a2, 0.0, 0.0),
            revolute(0.0, a3, 0.0, 0.0),
            revolute(FRAC_PI_2, 0.0, d4, 0.0),
            revolute(-FRAC_PI_2, 0.0, d5, 0.0),
            revolute(0.0, 0.0, d6, 0.0),
        ],
    )
}

fn ur5e_tool_chain() -> DhChain<f64, 6> {
    use jacobian::nalgebra::{IsometryMatrix3, Rotation3, Translation3, Vector3};
    // The modified-DH rows (alpha, a, d, theta): Rx(alpha) Tx(a) Rz(theta) Tz(d).
    let row = |alpha: f64, a: f64, d: f64| revolute(alpha, a, d, 0.0);
    DhChain::new(
        Convention::Modified,
        [
            row(0.0, 0.0, 0.1625),
            row(FRAC_PI_2, 0.0, 0.0),
            row(0.0, -0.425, 0.0),
            row(0.0, -0.3922, 0.1333),
            row(FRAC_PI_2, 0.0, 0.0997),
            row(-FRAC_PI_2, 0.0, 0.0996),
        ],
    )
    .with_base(IsometryMatrix3::from_parts(Translation3::identity(), Rotation3::from_axis_angle(&Vector3::z_axis(), 30f64.to_radians())))
    .with_tool(IsometryMatrix3::from_parts(Translation3::new(0.02, 0.0, 0.15), Rotation3::identity()))
}

type Rates<'a> = &'a dyn Fn(&[f64; 6], &SVector<f64, 6>) -> Option<SVector<f64, 6>>;

/// The generated arm's inverse, joint rates and task Jacobian, by name.
struct Arm<'a> {
    name: &'a str,
    inverse_method: &'a str,
    inverse: &'a dyn Fn(&[f64; 6]) -> Option<SMatrix<f64, 6, 6>>,
    joint_rates: Rates<'a>,
    /// The reference: the numeric chain's task Jacobian.
    jacobian: &'a dyn Fn(&[f64; 6]) -> SMatrix<f64, 6, 6>,
}

fn check(arm: &Arm, seed: u64) {
    assert!(arm.inverse_method.starts_with("closed form: a triangular solve"), "{}: {}", arm.name, arm.inverse_method);
    let mut rng = Rng::new(seed);
    let mut solved = 0;
    for _ in 0..400 {
        let q: [f64; 6] = rng.config(&[]);
        let v = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let j = (arm.jacobian)(&q);
        let (Some(inv), Some(qd)) = ((arm.inverse)(&q), (arm.joint_rates)(&q, &v)) else {
            // Only where J is near singular: its smallest singular value is tiny next to
            // its largest.
            let s = j.singular_values();
            assert!(s.min() < 1e-6 * s.max(), "{}: None at q = {q:?}, singular values {s}", arm.name);
            continue;
        };
        solved += 1;
        let size = inv.amax() * j.amax();
        let identity = (inv * j - SMatrix::<f64, 6, 6>::identity()).amax();
        assert!(identity <= 1e-12 * size, "{}: inverse * J - I = {identity:e} at q = {q:?} (|inv| |J| = {size:e})", arm.name);
        let residual = (j * qd - v).amax();
        assert!(residual <= 1e-12 * size, "{}: J qd - v = {residual:e} at q = {q:?}", arm.name);
        let lu = j.lu().solve(&v).expect("a configuration the generated code solves is not singular");
        assert!((qd - lu).amax() <= 1e-12 * size * lu.amax().max(1.0), "{}: joint rates {qd} against LU's {lu}", arm.name);
    }
    assert!(solved > 390, "{}: only {solved} of 400 random configurations solved", arm.name);
}

macro_rules! arm {
    ($robot:expr, $ty:ty, $chain:expr) => {{
        let (for_inverse, for_rates) = ($robot, $robot);
        let chain = $chain;
        let inverse = move |q: &[f64; 6]| for_inverse.inverse(q);
        let joint_rates = move |q: &[f64; 6], v: &SVector<f64, 6>| for_rates.joint_rates(q, v);
        let tool = <$ty>::SYMBOLIC.task.as_ref().is_some_and(|t| t.frame == "tool");
        let jacobian = move |q: &[f64; 6]| if tool { chain.jacobian_tool(q) } else { chain.jacobian(q) };
        let method = <$ty>::SYMBOLIC.task.as_ref().map(|t| t.inverse_method).unwrap_or_default();
        (inverse, joint_rates, jacobian, method)
    }};
}

#[test]
fn universal_robots_arms_invert_their_numeric_chains_jacobian() {
    macro_rules! run {
        ($ty:ident, $seed:literal, $($p:literal),*) => {{
            let (inverse, joint_rates, jacobian, method) = arm!(<$ty>::new(), $ty<f64>, ur_chain($($p),*));
            check(&Arm { name: stringify!($ty), inverse_method: method, inverse: &inverse, joint_rates: &joint_rates, jacobian: &jacobian }, $seed);
        }};
    }
    run!(Ur3, 1, 0.1519, -0.24365, -0.21325, 0.11235, 0.08535, 0.0819);
    run!(Ur10, 2, 0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922);
    run!(Ur3e, 3, 0.15185, -0.24355, -0.2132, 0.13105, 0.08535, 0.0921);
    run!(Ur5e, 4, 0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996);
    run!(Ur10e, 5, 0.1807, -0.6127, -0.57155, 0.17415, 0.11985, 0.11655);
    run!(Ur16e, 6, 0.1807, -0.4784, -0.36, 0.17415, 0.11985, 0.11655);
    let (inverse, joint_rates, jacobian, method) = arm!(jacobian_suite::Ur5::new(), jacobian_suite::Ur5<f64>, support::ur5_chain());
    check(&Arm { name: "Ur5", inverse_method: method, inverse: &inverse, joint_rates: &joint_rates, jacobian: &jacobian }, 7);
}

#[test]
fn a_tool_frame_task_with_tool_and_base_offsets_inverts_too() {
    let (inverse, joint_rates, jacobian, method) = arm!(Ur5eTool::new(), Ur5eTool<f64>, ur5e_tool_chain());
    check(&Arm { name: "Ur5eTool", inverse_method: method, inverse: &inverse, joint_rates: &joint_rates, jacobian: &jacobian }, 8);
}

/// The UR arms' three singularities (det J = a2 a3 s3 s5 (a2 c2 + a3 c23 + d5 s234), up to
/// sign): the wrist (q5 = 0: axes 4 and 6 parallel), the elbow (q3 = 0: arm stretched) and
/// the shoulder (the wrist point over axis 1). At each, inverse and joint rates are `None`;
/// just off it they are finite and still right.
#[test]
fn universal_robots_singularities_give_none() {
    let arm = Ur10::new();
    let chain = ur_chain(0.1273, -0.612, -0.5723, 0.163941, 0.1157, 0.0922);
    let v = SVector::<f64, 6>::from([0.1, -0.2, 0.3, 0.05, -0.1, 0.2]);
    let (a2, a3, d5) = (-0.612f64, -0.5723f64, 0.1157f64);
    let mut rng = Rng::new(11);
    for _ in 0..50 {
        let mut q: [f64; 6] = rng.config(&[]);
        for (joint, value) in [(4, 0.0), (2, 0.0), (4, std::f64::consts::PI)] {
            let mut at = q;
            at[joint] = value;
            assert!(arm.inverse(&at).is_none() && arm.joint_rates(&at, &v).is_none(), "Ur10 at q = {at:?}");
        }
        // The shoulder: pick q2 so that a2 c2 + a3 c23 + d5 s234 = 0 (solve for q4 given q2, q3).
        let c = a2 * q[1].cos() + a3 * (q[1] + q[2]).cos();
        if (c / d5).abs() < 1.0 {
            q[3] = (-c / d5).asin() - q[1] - q[2];
            assert!(arm.inverse(&q).is_none(), "Ur10 at the shoulder singularity q = {q:?}");
            // Off it by 1e-3 rad the solve is defined and correct.
            q[3] += 1e-3;
            let j = chain.jacobian(&q);
            let qd = arm.joint_rates(&q, &v).expect("1e-3 rad off the shoulder singularity");
            assert!((j * qd - v).amax() <= 1e-9 * qd.amax().max(1.0), "Ur10 off the shoulder: J qd - v = {:e}", (j * qd - v).amax());
        }
    }
}

/// In f32 the same solve agrees with the f64 one to f32's precision, relative to the
/// Jacobian's condition.
#[test]
fn f32_joint_rates_agree_with_f64() {
    let (wide, narrow) = (Ur5e::<f64>::new(), Ur5e::<f32>::new());
    let chain = ur_chain(0.1625, -0.425, -0.3922, 0.1333, 0.0997, 0.0996);
    let mut rng = Rng::new(12);
    for _ in 0..200 {
        let q: [f64; 6] = rng.config(&[]);
        let v = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let s = chain.jacobian(&q).singular_values();
        let condition = s.max() / s.min();
        if condition > 1e3 {
            continue;
        }
        let (Some(x), Some(y)) = (wide.joint_rates(&q, &v), narrow.joint_rates(&q.map(|x| x as f32), &v.map(|x| x as f32))) else {
            panic!("well-conditioned (cond {condition:.0}) but None at q = {q:?}");
        };
        let error = (x - y.map(f64::from)).amax() / x.amax();
        assert!(error <= 1e-5 * condition, "f32 off f64 by {error:e} (cond {condition:.0}) at q = {q:?}");
    }
}
