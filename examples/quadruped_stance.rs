//! A quadruped standing still: Solo-12's four feet, its centre of mass and the torques that
//! hold it against gravity, from one `robot!` with a floating base.
//!
//! The statics are the chapter's tau = J^T F applied to the robot's own weight. With the feet
//! on the ground, the generalized gravity g(q) (six base entries, then twelve joints) must be
//! balanced by the joint torques and the feet's contact forces f: g = S^T tau + J_c^T f, with
//! J_c the four feet's linear Jacobians stacked (12 x 18) and S selecting the joints. The base
//! has no motor, so its six rows give J_b^T f = g_b: six equations in the twelve force
//! components. The least-norm forces solve them, and the joints then need
//! tau = g_j - J_j^T f. The example checks that the forces carry the robot's weight and
//! balance its moment about the centre of mass.
//!
//! Run it with `cargo run --example quadruped_stance`.

use jacobian::nalgebra::{IsometryMatrix3, SMatrix, SVector, Translation3, UnitQuaternion, Vector3};

jacobian::robot! {
    /// Solo-12, its body free: the feet's Jacobians have the body's six columns first.
    pub struct Solo;
    urdf: "tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"];
    floating_base;
}

fn main() {
    let solo = Solo::new();
    // Knees bent, the body level and tilted a little in yaw, 0.24 m up.
    let leg = |front: bool| if front { [0.0, 0.8, -1.6] } else { [0.0, -0.8, 1.6] };
    let q: [f64; 12] = std::array::from_fn(|i| leg(i < 6)[i % 3]);
    let body = IsometryMatrix3::from_parts(Translation3::new(0.1, -0.05, 0.24), UnitQuaternion::from_euler_angles(0.0, 0.0, 0.2).to_rotation_matrix());
    let gravity = Vector3::new(0.0, 0.0, -9.81);

    println!("Solo-12: {} joints, {} kg, frames {:?}", Solo::DOF, Solo::TOTAL_MASS, Solo::FRAMES);
    let feet = solo.frame_poses(&body, &q);
    for (name, foot) in Solo::FRAMES.iter().zip(&feet) {
        let p = foot.translation.vector;
        println!("  foot {name}: ({:+.4}, {:+.4}, {:+.4}) m", p.x, p.y, p.z);
    }
    let com = solo.center_of_mass(&body, &q);
    println!("centre of mass: ({:+.4}, {:+.4}, {:+.4}) m", com.x, com.y, com.z);

    // The contact Jacobian: each foot's linear rows, stacked.
    let jacobians = solo.frame_jacobians(&body, &q);
    let contact = SMatrix::<f64, 12, 18>::from_fn(|r, c| jacobians[r / 3][(r % 3, c)]);
    let g = solo.gravity_torques(&body, &q, &gravity);

    // Least-norm contact forces from the base's six rows: J_b^T f = g_b.
    let jb_t: SMatrix<f64, 6, 12> = contact.transpose().fixed_rows::<6>(0).into_owned();
    let gb: SVector<f64, 6> = g.fixed_rows::<6>(0).into_owned();
    let Ok(pinv) = jb_t.pseudo_inverse(1e-12) else {
        println!("the base rows are singular here");
        return;
    };
    let f: SVector<f64, 12> = pinv * gb;
    let tau: SVector<f64, 12> = g.fixed_rows::<12>(6).into_owned() - (contact.transpose() * f).fixed_rows::<12>(6).into_owned();

    println!("contact forces [N] that hold the body still:");
    let mut total = Vector3::zeros();
    let mut moment = Vector3::zeros();
    for (k, name) in Solo::FRAMES.iter().enumerate() {
        let fk = Vector3::new(f[3 * k], f[3 * k + 1], f[3 * k + 2]);
        total += fk;
        moment += (feet[k].translation.vector - com).cross(&fk);
        println!("  {name}: ({:+8.3}, {:+8.3}, {:+8.3})", fk.x, fk.y, fk.z);
    }
    println!("joint torques [N m]:");
    for (name, t) in Solo::JOINTS.iter().zip(tau.iter()) {
        println!("  {name:>7}: {t:+.4}");
    }
    let weight = Solo::TOTAL_MASS * gravity.norm();
    println!("sum of the forces: ({:+.3e}, {:+.3e}, {:+.6}) N against a weight of {weight:.6} N", total.x, total.y, total.z);
    println!("their moment about the centre of mass: {:.3e} N m", moment.norm());
    assert!((total.z - weight).abs() < 1e-9 * weight && total.xy().norm() < 1e-9 * weight, "the feet carry the weight");
    assert!(moment.norm() < 1e-9 * weight, "and balance its moment");
}
