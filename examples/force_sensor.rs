//! A tool held by a force-sensing wrist (Craig, section 3.5): the wrench the sensor measures
//! in its frame {S} is mapped to the tool frame {T} with T_f = [[R, 0], [P x R, R]], then to
//! the joint torques that hold it with tau = (T J)^T F.

use jacobian::nalgebra::{IsometryMatrix3, Vector3, Vector6};
use jacobian::transform::force_transform;
use jacobian_suite::Puma560;

fn main() {
    let puma = Puma560::new(0.4318, 0.0203, 0.15005, 0.4318);
    // The tool point is 12 cm beyond the sensor, along the sensor's z axis; the sensor is
    // turned by 30 degrees about that axis relative to the tool.
    let pose_t_s = IsometryMatrix3::new(Vector3::new(0.0, 0.0, -0.12), Vector3::new(0.0, 0.0, 30f64.to_radians()));
    let f_s = Vector6::new(0.0, 0.0, -20.0, 0.5, -0.3, 0.0); // [f; n] in {S}: pushing down 20 N
    let f_t = force_transform(&pose_t_s) * f_s;
    let q = [0.1, -0.6, 0.3, 0.2, 0.9, -0.4];
    let tau = puma.joint_torques_tool(&q, &f_t);
    println!("measured in the sensor frame {{S}}: f = {:?} N, n = {:?} N m", &f_s.as_slice()[..3], &f_s.as_slice()[3..]);
    println!("at the tool frame {{T}}:             f = {:.3?} N, n = {:.3?} N m", &f_t.as_slice()[..3], &f_t.as_slice()[3..]);
    println!("joint torques tau = (T J)^T F:       {:.4?} N m", tau.as_slice());
    println!("\nThe closed form the macro derived for tau (wrench in the tool frame):");
    for (i, t) in Puma560::SYMBOLIC.joint_torques_tool.iter().enumerate().take(3) {
        println!("  tau{} = {t}", i + 1);
    }
    println!("  ...");
}
