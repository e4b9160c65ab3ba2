//! The URDFs given to k describe the same robots as the DH tables: k, the numeric chain and
//! the generated code agree on the pose and the base Jacobian of the tool point, and on the
//! PUMA's det and joint rates. The benchmark checks the same before it measures.
//!
//! Not part of `cargo test --workspace` (`test = false` in Cargo.toml, so that the workspace's
//! tests need not build k and criterion): run it with `cargo test -p jacobian-bench --test agreement`.

#[path = "../benches/robots/mod.rs"]
mod robots;

use jacobian::nalgebra::SVector;
use robots::Rng;

#[test]
fn puma_560_urdf_chain_and_generated_code_agree_to_1e_12() {
    let worst = robots::disagreement(&robots::puma560(), 1000, 11);
    println!("{worst:?}");
    assert!(worst.worst() <= 1e-12, "{worst:?}");
}

#[test]
fn panda_urdf_chain_and_generated_code_agree_to_1e_12() {
    let worst = robots::disagreement(&robots::panda(), 1000, 12);
    println!("{worst:?}");
    assert!(worst.worst() <= 1e-12, "{worst:?}");
}

#[test]
fn puma_560_det_and_joint_rates_agree() {
    let robot = robots::puma560();
    let mut rng = Rng::new(13);
    let mut solved = 0;
    for _ in 0..200 {
        let q: [f64; 6] = rng.joints();
        let v = SVector::<f64, 6>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
        let task = robots::square_task(&robot, &q, &v);
        let [dg, dc, dk] = task.det;
        assert!((dg - dc).abs() <= 1e-12 && (dg - dk).abs() <= 1e-12, "det at {q:?}: {:?}", task.det);
        // Near a singularity the solves may differ by the condition number: compare residuals.
        if let [Some(rg), Some(rc), Some(rk)] = task.rates {
            let j = robot.chain.jacobian(&q);
            for r in [rg, rc, rk] {
                assert!((j * r - v).amax() <= 1e-9 * (1.0 + r.amax()), "joint rates at {q:?}");
            }
            solved += 1;
        }
    }
    assert!(solved > 150, "only {solved} of 200 random configurations were regular");
}

/// SymForce's generated Jacobians (bench/symforce/) compute what ours do.
#[test]
fn symforce_peers_agree_with_the_generated_jacobians_to_1e_12() {
    let (puma, panda) = (robots::puma560().generated, robots::panda().generated);
    for (name, worst) in [
        ("PUMA 560", robots::peer_disagreement(|q| puma.jacobian(q), robots::symforce::puma560, 1000, 14)),
        ("PUMA 560 (sum of angles)", robots::peer_disagreement(|q| puma.jacobian(q), robots::symforce::puma560_sum_angles, 1000, 15)),
        ("Panda", robots::peer_disagreement(|q| panda.jacobian(q), robots::symforce::panda, 1000, 16)),
    ] {
        println!("{name}: SymForce and generated agree to {worst:.1e}");
        assert!(worst <= 1e-12, "{name}: {worst:e}");
    }
}
