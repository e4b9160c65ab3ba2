//! Resolved-acceleration control (Luh, Walker and Paul, 1980) with the generated PUMA 560:
//! the tool follows a circle at 0.5 Hz while holding its orientation. Each 1 ms step asks
//! for the tool acceleration
//!
//!     a = a_desired + Kv (v_desired - v) + Kp (x_desired - x)
//!
//! and solves J qdd = a - J_dot qd for the joint accelerations: `jacobian_dot_qd` is the
//! tool's acceleration that the joint rates alone cause, the term a controller must cancel.
//! The same loop without it shows what it is worth.
//!
//! Run: `cargo run --example resolved_acceleration`.

use jacobian::nalgebra::{SVector, Vector3};
use jacobian_suite::Puma560Numeric;
use std::f64::consts::PI;

/// One run of `seconds` at `dt`; returns the worst position error [m] after the first
/// period's transient, and the worst orientation error [rad].
fn track(arm: &Puma560Numeric, compensate: bool) -> (f64, f64) {
    let (dt, seconds) = (1e-3, 4.0);
    let (kp, kv) = (400.0, 40.0); // critically damped at 20 rad/s
    let mut q = [0.0, -0.5, 0.4, 0.3, 0.8, 0.2];
    let mut qd = [0.0; 6];
    let start = arm.forward(&q);
    let (radius, omega) = (0.1, PI);
    let center = start.translation.vector - Vector3::new(radius, 0.0, 0.0);
    let (mut worst_p, mut worst_o) = (0.0f64, 0.0f64);
    for step in 0..(seconds / dt) as usize {
        let t = step as f64 * dt;
        let (c, s) = ((omega * t).cos(), (omega * t).sin());
        let p_des = center + radius * Vector3::new(c, s, 0.0);
        let v_des = radius * omega * Vector3::new(-s, c, 0.0);
        let a_des = -radius * omega * omega * Vector3::new(c, s, 0.0);
        let pose = arm.forward(&q);
        let twist = arm.jacobian(&q) * SVector::<f64, 6>::from_column_slice(&qd);
        let (v, w) = (twist.fixed_rows::<3>(0).into_owned(), twist.fixed_rows::<3>(3).into_owned());
        let e_p = p_des - pose.translation.vector;
        let e_o = (start.rotation * pose.rotation.inverse()).scaled_axis();
        if t > 2.0 {
            worst_p = worst_p.max(e_p.norm());
            worst_o = worst_o.max(e_o.norm());
        }
        let linear = a_des + kv * (v_des - v) + kp * e_p;
        let angular = -kv * w + kp * e_o;
        let mut a = SVector::<f64, 6>::new(linear.x, linear.y, linear.z, angular.x, angular.y, angular.z);
        if compensate {
            a -= arm.jacobian_dot_qd(&q, &qd);
        }
        let Some(qdd) = arm.joint_rates(&q, &a) else {
            println!("  singular at t = {t:.3} s");
            break;
        };
        for i in 0..6 {
            qd[i] += qdd[i] * dt;
            q[i] += qd[i] * dt;
        }
    }
    (worst_p, worst_o)
}

fn main() {
    let arm: Puma560Numeric = Puma560Numeric::new();
    println!("PUMA 560 tool on a 0.1 m circle at 0.5 Hz, orientation held, 1 ms steps, Kp = 400, Kv = 40:");
    let (p, o) = track(&arm, true);
    println!("  with J_dot qd (jacobian_dot_qd): worst error {:.3} mm, {:.2e} rad", p * 1e3, o);
    let (p0, o0) = track(&arm, false);
    println!("  without it:                      worst error {:.3} mm, {:.2e} rad", p0 * 1e3, o0);
    println!("  the velocity-product term is worth a factor {:.0} in position error", p0 / p);
    let cost = Puma560Numeric::SYMBOLIC.cost("jacobian_dot_qd").map(|c| c.total()).unwrap_or(0);
    println!("  (jacobian_dot_qd costs {cost} ops; the Jacobian {})", Puma560Numeric::SYMBOLIC.cost("jacobian").map(|c| c.total()).unwrap_or(0));
}
