//! Zero allocations, checked: a counting global allocator around every generated method of
//! every gallery robot. Only the test's own thread is counted: the test harness's main thread
//! allocates now and then while a test runs (1 run in about 30 counted 4 of its allocations
//! when every thread was counted).

use jacobian::nalgebra::SVector;
use jacobian_suite::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::hint::black_box;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    /// Set on the test's thread while it counts (a `const` thread-local: reading it does not
    /// allocate).
    static COUNTING: std::cell::Cell<bool> = const { std::cell::Cell::new(false) };
}

fn count() {
    if COUNTING.with(|c| c.get()) {
        ALLOCATIONS.fetch_add(1, Ordering::SeqCst);
    }
}

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        count();
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        count();
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

jacobian::robot! {
    /// The Panda with a six-row task: its manipulability gradient comes from the Hessian and
    /// an LU at run time.
    pub struct PandaTask;
    convention: modified;
    links: [
        (a,       d,     alpha,  theta),
        (0,       0.333, 0,      q1),
        (0,       0,     -90deg, q2),
        (0,       0.316, 90deg,  q3),
        (0.0825,  0,     90deg,  q4),
        (-0.0825, 0.384, -90deg, q5),
        (0,       0,     90deg,  q6),
        (0.088,   0,     90deg,  q7),
    ];
    tool: (0, 0.107, 0, 0);
    task: [vx, vy, vz, wx, wy, wz] in tool;
}

/// Calls the second-order methods every robot has.
macro_rules! exercise_second_order {
    ($r:expr, $q:expr) => {{
        let (r, q) = ($r, $q);
        let qd = black_box(q.map(|x: f64| 0.5 - x));
        black_box(r.jacobian_dot(&q, &qd));
        black_box(r.jacobian_dot_qd(&q, &qd));
        black_box(r.jacobian_dot_qd_sin_cos(&q, &q.map(f64::sin_cos), &qd));
        black_box(r.hessian(&q));
        black_box(r.link_poses(&q));
        black_box(r.link_jacobians(&q));
    }};
}

jacobian::robot! {
    /// Forward kinematics as expressions: four outputs of four joints (LU at run time).
    pub struct Outputs4;
    params: l1, l2;
    joints: [a, b: prismatic, c, d];
    forward: [x = l1*cos(a) + b*cos(a + c), y = l1*sin(a) + b*sin(a + c) + l2*d, z = d^2 + c*b, w = a + c - d];
}

jacobian::robot! {
    /// Function atoms: square roots, atan2, tan, a division (with its singularity check).
    pub struct Polar;
    params: l;
    joints: [th, x: prismatic];
    forward: [r = sqrt((l*cos(th) + x)^2 + (l*sin(th))^2), psi = atan2(l*sin(th), l*cos(th) + x) + tan(0.5*th) / (2 + x^2)];
}

jacobian::robot! {
    /// A transform with a task.
    pub struct Transform3;
    params: l3;
    joints: [th1, d2: prismatic, th3];
    transform: [[cos(th1)*cos(th3), -cos(th1)*sin(th3), sin(th1), (d2 + l3)*sin(th1)],
                [sin(th1)*cos(th3), -sin(th1)*sin(th3), -cos(th1), -(d2 + l3)*cos(th1)],
                [sin(th3), cos(th3), 0, 0],
                [0, 0, 0, 1]];
    task: [vx, vy, wz] in base;
}

/// Calls every method the macro generated for a robot with a square task.
macro_rules! exercise_square {
    ($robot:expr, $n:literal) => {{
        let r = black_box($robot);
        let q: [f64; $n] = black_box(std::array::from_fn(|i| 0.3 + 0.2 * i as f64));
        black_box(r.forward(&q));
        black_box(r.jacobian(&q));
        black_box(r.jacobian_tool(&q));
        black_box(r.task_jacobian(&q));
        black_box(r.det(&q));
        black_box(r.inverse(&q));
        black_box(r.joint_rates(&q, &SVector::<f64, $n>::repeat(0.1)));
        black_box(r.singularity(&q, 1e-9));
        black_box(r.singular_factors(&q));
        black_box(r.forward_jacobian_det(&q));
        black_box(r.jacobian_sin_cos(&q, &q.map(f64::sin_cos)));
        black_box(r.joint_torques(&q, &SVector::<f64, 6>::repeat(1.0)));
        black_box(r.joint_torques_tool(&q, &SVector::<f64, 6>::repeat(1.0)));
        exercise_second_order!(r, q);
        black_box(r.within_limits(&q));
        // Inverse kinematics of a reachable pose, from another configuration.
        let options = jacobian::ik::IkOptions::default();
        black_box(r.inverse_kinematics(&r.forward(&q), &q.map(|x| x + 0.2), &options).is_ok());
        // A singular configuration takes the `None` paths.
        let zero = [0.0; $n];
        black_box(r.inverse(&zero));
        black_box(r.joint_rates(&zero, &SVector::<f64, $n>::repeat(0.1)));
        black_box(r.singularity(&zero, 1e-9));
    }};
}

jacobian::robot! {
    /// Solo-12 with its body free: a tree's methods.
    pub struct SoloTree;
    urdf: "tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"];
    floating_base;
}

#[test]
fn generated_methods_never_allocate() {
    COUNTING.with(|c| c.set(true));
    let before = ALLOCATIONS.load(Ordering::SeqCst);
    exercise_square!(TwoLink::new(1.0, 0.5), 2);
    exercise_square!(ThreeLink::new(0.5, 0.4, 0.2), 3);
    exercise_square!(Puma560::new(0.4318, 0.0203, 0.15005, 0.4318), 6);
    exercise_square!(Puma560Numeric::new(), 6);
    exercise_square!(Stanford::new(0.412, 0.154, 0.263), 6);
    exercise_square!(Scara::new(0.35, 0.3, 0.4, 0.1), 4);
    exercise_square!(Ur5::new(), 6);
    let panda = black_box(Panda::new());
    let q = black_box([0.1, -0.3, 0.2, -1.8, 0.1, 1.6, 0.4]);
    black_box(panda.forward(&q));
    black_box(panda.jacobian(&q));
    black_box(panda.jacobian_tool(&q));
    black_box(panda.forward_and_jacobian(&q));
    black_box(panda.jacobian_sin_cos(&q, &q.map(f64::sin_cos)));
    black_box(panda.joint_torques(&q, &SVector::<f64, 6>::repeat(1.0)));
    black_box(panda.joint_torques_tool(&q, &SVector::<f64, 6>::repeat(1.0)));
    exercise_second_order!(panda, q);
    black_box(panda.inverse_kinematics(&panda.forward(&q), &[0.0, 0.0, 0.0, -1.5, 0.0, 1.5, 0.0], &jacobian::ik::IkOptions::default()).is_ok());
    black_box(black_box(PandaTask::new()).manipulability_gradient(&q));
    let three = black_box(ThreeLinkPosition::new(1.0, 0.8, 0.4));
    let q = black_box([0.3, 0.7, -0.5]);
    black_box(three.task_jacobian(&q));
    black_box(three.manipulability(&q));
    black_box(three.manipulability_gradient(&q));
    black_box(three.manipulability_gradient(&[0.3, 0.0, 0.0]));
    black_box(three.forward_and_jacobian(&q));
    {
        let arm = Puma560Rpy::new(0.4318, 0.0203, 0.15005, 0.4318);
        let q = black_box([0.1, -0.3, 0.2, -1.8, 0.1, 1.6]);
        black_box(arm.task_jacobian(&q));
        black_box(arm.det(&q));
        black_box(arm.inverse(&q));
        black_box(arm.joint_rates(&q, &SVector::<f64, 6>::repeat(0.1)));
        black_box(arm.singular_factors(&q));
    }
    let zyz = black_box(Puma560Zyz::new(0.4318, 0.0203, 0.15005, 0.4318));
    black_box(zyz.task_jacobian(&[0.1, -0.3, 0.2, -1.8, 0.1, 1.6]));
    {
        let r = black_box(Outputs4::new(0.5, 0.3));
        let q = black_box([0.3, 0.5, -0.7, 0.2]);
        black_box((r.forward(&q), r.jacobian(&q), r.det(&q), r.inverse(&q), r.joint_rates(&q, &SVector::<f64, 4>::repeat(0.1))));
        black_box((r.singularity(&q, 1e-9), r.hessian(&q), r.jacobian_dot(&q, &q), r.jacobian_dot_qd(&q, &q), r.within_limits(&q)));
    }
    {
        let r = black_box(Polar::new(0.7));
        let q = black_box([0.3, 0.5]);
        black_box((r.forward(&q), r.jacobian(&q), r.det(&q), r.inverse(&q), r.joint_rates(&q, &SVector::<f64, 2>::repeat(0.1))));
        black_box((r.singularity(&q, 1e-9), r.hessian(&q), r.jacobian_dot(&q, &q), r.jacobian_dot_qd(&q, &q)));
        black_box(r.inverse_kinematics(&r.forward(&[0.5, 0.2]), &q, &jacobian::ik::IkOptions::default()).is_ok());
    }
    {
        let r = black_box(Transform3::new(0.3));
        let q = black_box([0.3, 0.5, -0.7]);
        black_box((r.forward(&q), r.jacobian(&q), r.jacobian_tool(&q), r.task_jacobian(&q), r.det(&q), r.inverse(&q)));
        black_box((r.joint_rates(&q, &SVector::<f64, 3>::repeat(0.1)), r.singularity(&q, 1e-9), r.forward_jacobian_det(&q)));
        black_box((r.hessian(&q), r.jacobian_dot(&q, &q), r.jacobian_dot_qd(&q, &q), r.joint_torques(&q, &SVector::<f64, 6>::repeat(1.0))));
        black_box(r.inverse_kinematics(&r.forward(&q), &q.map(|x| x + 0.2), &jacobian::ik::IkOptions::default()).is_ok());
    }
    {
        // A tree, floating: every frame at once, the mass properties, and one foot's IK, also
        // to a pose it cannot reach (the restarts keep the other legs at the seed).
        let r = black_box(SoloTree::new());
        let (base, q) = (black_box(jacobian::nalgebra::IsometryMatrix3::translation(0.1, 0.0, 0.3)), black_box([0.1, 0.8, -1.6, -0.1, 0.8, -1.6, 0.1, -0.8, 1.6, -0.1, -0.8, 1.6]));
        black_box((r.frame_poses(&base, &q), r.frame_jacobians(&base, &q), r.center_of_mass(&base, &q), r.com_jacobian(&base, &q)));
        black_box(r.gravity_torques(&base, &q, &SVector::<f64, 3>::new(0.0, 0.0, -9.81)));
        let options = jacobian::ik::IkOptions::default();
        black_box(r.inverse_kinematics_fl(&base, &r.forward_fl(&base, &q), &q.map(|x| x + 0.1), &options).is_ok());
        let far = jacobian::nalgebra::IsometryMatrix3::translation(3.0, 0.0, 0.0);
        black_box(r.inverse_kinematics_fl(&base, &far, &q, &options).is_ok());
    }
    let after = ALLOCATIONS.load(Ordering::SeqCst);
    assert_eq!(after - before, 0, "the generated code allocated {} times", after - before);

    // The counter works: a Vec allocates.
    black_box(vec![1u8; 16]);
    assert!(ALLOCATIONS.load(Ordering::SeqCst) > after);
}
