//! Every generated method of both arms, behind calls the optimiser can neither inline nor
//! fold, and the configurations the firmware calls them at.

use crate::robots::{Puma560, TwoLink};
use core::hint::black_box;
use jacobian::nalgebra::{IsometryMatrix3, SMatrix, SVector};
use jacobian::{Kinematics, Singularity};

/// What the methods gave at one configuration (both tasks are square: M = N).
#[cfg_attr(not(feature = "report"), allow(dead_code))] // the size probe only black-boxes it
pub struct Results<const N: usize, const K: usize> {
    pub pose: IsometryMatrix3<f32>,
    pub jacobian: SMatrix<f32, 6, N>,
    pub jacobian_tool: SMatrix<f32, 6, N>,
    pub task_jacobian: SMatrix<f32, N, N>,
    pub det: f32,
    pub inverse: Option<SMatrix<f32, N, N>>,
    pub joint_rates: Option<SVector<f32, N>>,
    pub singularity: Option<Singularity<f32>>,
    pub singular_factors: [f32; K],
    /// The same three through the `Kinematics` trait (a `dyn` call).
    pub via_trait: (IsometryMatrix3<f32>, SMatrix<f32, 6, N>, SMatrix<f32, 6, N>),
}

/// One module per arm with its generated methods behind calls that are never inlined, so
/// that the symbol table gives each method's code size (`llvm-nm --size-sort`).
macro_rules! methods {
    ($module:ident, $robot:ident, $n:literal, $k:literal) => {
        pub mod $module {
            use super::*;
            type Robot = $robot<f32>;
            type Q = [f32; $n];

            #[inline(never)]
            pub fn forward(r: &Robot, q: &Q) -> IsometryMatrix3<f32> {
                r.forward(q)
            }
            #[inline(never)]
            pub fn jacobian(r: &Robot, q: &Q) -> SMatrix<f32, 6, $n> {
                r.jacobian(q)
            }
            #[inline(never)]
            pub fn jacobian_tool(r: &Robot, q: &Q) -> SMatrix<f32, 6, $n> {
                r.jacobian_tool(q)
            }
            #[inline(never)]
            pub fn task_jacobian(r: &Robot, q: &Q) -> SMatrix<f32, $n, $n> {
                r.task_jacobian(q)
            }
            #[inline(never)]
            pub fn det(r: &Robot, q: &Q) -> f32 {
                r.det(q)
            }
            #[inline(never)]
            pub fn inverse(r: &Robot, q: &Q) -> Option<SMatrix<f32, $n, $n>> {
                r.inverse(q)
            }
            #[inline(never)]
            pub fn joint_rates(r: &Robot, q: &Q, v: &SVector<f32, $n>) -> Option<SVector<f32, $n>> {
                r.joint_rates(q, v)
            }
            #[inline(never)]
            pub fn singularity(r: &Robot, q: &Q, tol: f32) -> Option<Singularity<f32>> {
                r.singularity(q, tol)
            }
            #[inline(never)]
            pub fn singular_factors(r: &Robot, q: &Q) -> [f32; $k] {
                r.singular_factors(q)
            }
            #[inline(never)]
            pub fn joint_torques(r: &Robot, q: &Q, w: &SVector<f32, 6>) -> (SVector<f32, $n>, SVector<f32, $n>) {
                (r.joint_torques(q, w), r.joint_torques_tool(q, w))
            }
            #[inline(never)]
            pub fn shared_trig(r: &Robot, q: &Q) -> ((IsometryMatrix3<f32>, SMatrix<f32, 6, $n>, f32), SMatrix<f32, 6, $n>) {
                // The caller's own sines and cosines, as a firmware would take them: the f32
                // ones that never touch f64 (nalgebra's, without std, are libm's sincosf).
                let sc = q.map(jacobian::trig::sin_cos_f32);
                (r.forward_jacobian_det(q), r.jacobian_sin_cos(q, &sc))
            }

            #[inline(never)]
            pub fn second_order(r: &Robot, q: &Q, qd: &Q) -> (SMatrix<f32, 6, $n>, SVector<f32, 6>, [SMatrix<f32, 6, $n>; $n]) {
                (r.jacobian_dot(q, qd), r.jacobian_dot_qd(q, qd), r.hessian(q))
            }
            /// Inverse kinematics of `target` from `seed`, to 1e-4 m and 1e-4 rad (what f32
            /// resolves comfortably at a reach of 1 m). Checked and timed in the report build
            /// (opt-level 3); not in the size probe, whose builds at "s" and "z" it would fail:
            /// the solver still keeps panicking paths there.
            #[allow(dead_code)] // the 2R arm's is not called
            #[inline(never)]
            pub fn inverse_kinematics(r: &Robot, target: &IsometryMatrix3<f32>, seed: &Q) -> Result<jacobian::ik::IkSolution<f32, $n>, jacobian::ik::IkError<f32, $n>> {
                let options = jacobian::ik::IkOptions { position_tolerance: 1e-4, orientation_tolerance: 1e-4, ..jacobian::ik::IkOptions::default() };
                r.inverse_kinematics(target, seed, &options)
            }
            #[inline(never)]
            pub fn links(r: &Robot, q: &Q) -> ([IsometryMatrix3<f32>; $n], [SMatrix<f32, 6, $n>; $n]) {
                (r.link_poses(q), r.link_jacobians(q))
            }

            /// Calls every method once, on inputs the optimiser cannot see through.
            pub fn call(r: &Robot, q: &Q, v: &SVector<f32, $n>, tol: f32) -> Results<$n, $k> {
                let (r, q, v, tol) = (black_box(r), black_box(q), black_box(v), black_box(tol));
                let pose = forward(r, q);
                let jacobian = jacobian(r, q);
                let jacobian_tool = jacobian_tool(r, q);
                // Hiding the vtable keeps these real dynamic calls (not inlined copies).
                let k = black_box(r as &dyn Kinematics<f32, $n>);
                let via_trait = (k.forward(q), k.jacobian(q), k.jacobian_tool(q));
                // Called for the link-time panic check and the code size; their values are
                // checked on the host (tests/statics.rs), not reported from here.
                black_box(joint_torques(r, q, black_box(&SVector::<f32, 6>::repeat(1.0))));
                black_box(shared_trig(r, q));
                black_box(second_order(r, q, black_box(q)));
                black_box(links(r, q));
                Results {
                    pose,
                    jacobian,
                    jacobian_tool,
                    task_jacobian: task_jacobian(r, q),
                    det: det(r, q),
                    inverse: inverse(r, q),
                    joint_rates: joint_rates(r, q, v),
                    singularity: singularity(r, q, tol),
                    singular_factors: singular_factors(r, q),
                    via_trait,
                }
            }
        }
    };
}

methods!(two_link, TwoLink, 2, 1);
methods!(puma, Puma560, 6, 3);

/// The singularity tolerance passed to `singularity` (relative, as the factors are).
pub const SINGULAR_TOL: f32 = 1e-4;

/// The 2R arm's configurations [rad] and the singular factor expected to vanish at each:
/// the last has the arm stretched out (s2 = 0).
pub const TWO_LINK_CASES: [([f32; 2], Option<usize>); 3] = [([0.3, 1.1], None), ([-1.2, 2.5], None), ([0.7, 0.0], Some(0))];

/// The task velocity [m/s] whose joint rates are asked for.
pub const TWO_LINK_V: [f32; 2] = [0.2, -0.1];

/// The PUMA's configurations [rad] and the singular factor expected to vanish: the last has
/// q5 = 0, joints 4 and 6 aligned (factor 0 is s5).
pub const PUMA_CASES: [([f32; 6], Option<usize>); 4] = [
    ([0.0, -0.5, 0.4, 0.3, 0.8, 0.2], None),
    ([1.0, 0.2, -1.2, -0.7, 1.4, 2.0], None),
    ([-2.1, 0.7, 0.9, 1.9, -1.1, -2.8], None),
    ([0.3, -0.6, 0.5, 0.4, 0.0, -0.1], Some(0)),
];

/// The task twist [m/s, rad/s] whose joint rates are asked for.
pub const PUMA_V: [f32; 6] = [0.1, -0.05, 0.2, 0.3, -0.1, 0.05];

/// Craig's PUMA 560 [m]: a2, a3, d3, d4.
pub const PUMA_PARAMS: [f32; 4] = [0.4318, 0.0203, 0.15005, 0.4318];

/// The 2R arm's l1, l2 [m].
pub const TWO_LINK_PARAMS: [f32; 2] = [1.0, 0.5];

/// The six-joint solves' methods, on inputs the optimiser cannot see through (feature
/// `lu-path`): the UR5's triangular solve and the run-time LU of an arm without a
/// closed-form determinant.
#[cfg(feature = "lu-path")]
#[inline(never)]
pub fn lu_path() {
    let q = black_box([0.3f32, -1.2, 1.1, -0.5, 0.8, 0.2]);
    let v = black_box(SVector::<f32, 6>::repeat(0.1));
    let arm = black_box(crate::robots::Ur5::<f32>::new());
    black_box(arm.inverse(&q));
    black_box(arm.joint_rates(&q, &v));
    black_box(arm.det(&q));
    let arm = black_box(crate::robots::Calibrated6::<f32>::new());
    black_box(arm.inverse(&q));
    black_box(arm.joint_rates(&q, &v));
    black_box(arm.det(&q));
    // The IK solver, so that its link is checked at every opt-level too (ci.sh builds this
    // feature at 3, "s" and "z").
    let [a2, a3, d3, d4] = PUMA_PARAMS;
    let arm = black_box(Puma560::<f32>::new(a2, a3, d3, d4));
    let target = black_box(puma::forward(&arm, &q));
    let _ = black_box(puma::inverse_kinematics(&arm, &target, &black_box(q.map(|x| x + 0.2))));
}

/// The size probe: every method of both arms called once, on inputs the optimiser cannot
/// see, the results discarded through `black_box` (nothing printed, nothing checked).
#[cfg(not(feature = "report"))]
pub fn call_all() {
    let [l1, l2] = TWO_LINK_PARAMS;
    let arm = TwoLink::new(l1, l2);
    black_box(two_link::call(&arm, &TWO_LINK_CASES[0].0, &SVector::from(TWO_LINK_V), SINGULAR_TOL));
    let [a2, a3, d3, d4] = PUMA_PARAMS;
    let arm = Puma560::new(a2, a3, d3, d4);
    black_box(puma::call(&arm, &PUMA_CASES[0].0, &SVector::from(PUMA_V), SINGULAR_TOL));
}

/// Solo-12's tree methods behind calls that are never inlined, in f32 and (for the check on
/// the chip) f64, at two configurations of the legs and the body.
#[cfg(feature = "report")]
pub mod solo {
    use crate::robots::Solo;
    use jacobian::nalgebra::{IsometryMatrix3, RealField, SMatrix, SVector, Translation3, UnitQuaternion};

    /// Legs bent (hip, knee) and the body's (x, y, z, roll, pitch, yaw).
    pub const CASES: [([f32; 12], [f32; 6]); 2] = [
        ([0.0, 0.8, -1.6, 0.0, 0.8, -1.6, 0.0, -0.8, 1.6, 0.0, -0.8, 1.6], [0.1, -0.05, 0.24, 0.0, 0.0, 0.2]),
        ([0.3, 0.5, -1.2, -0.2, 1.1, -2.0, 0.1, -0.4, 1.0, -0.3, -1.2, 2.1], [-0.4, 0.7, 0.31, 0.15, -0.1, 2.5]),
    ];

    pub fn base<T: RealField + Copy + From<f32>>(b: [f32; 6]) -> IsometryMatrix3<T> {
        let t = b.map(T::from);
        IsometryMatrix3::from_parts(Translation3::new(t[0], t[1], t[2]), UnitQuaternion::from_euler_angles(t[3], t[4], t[5]).to_rotation_matrix())
    }

    #[inline(never)]
    pub fn frame_jacobians(r: &Solo<f32>, base: &IsometryMatrix3<f32>, q: &[f32; 12]) -> [SMatrix<f32, 6, 18>; 4] {
        r.frame_jacobians(base, q)
    }
    #[inline(never)]
    pub fn gravity_torques(r: &Solo<f32>, base: &IsometryMatrix3<f32>, q: &[f32; 12], g: &SVector<f32, 3>) -> SVector<f32, 18> {
        r.gravity_torques(base, q, g)
    }
    #[inline(never)]
    pub fn frame_jacobians_f64(r: &Solo<f64>, base: &IsometryMatrix3<f64>, q: &[f64; 12]) -> [SMatrix<f64, 6, 18>; 4] {
        r.frame_jacobians(base, q)
    }
    #[inline(never)]
    pub fn gravity_torques_f64(r: &Solo<f64>, base: &IsometryMatrix3<f64>, q: &[f64; 12], g: &SVector<f64, 3>) -> SVector<f64, 18> {
        r.gravity_torques(base, q, g)
    }
}
