//! Singularities, as numbers and as pictures.
//!
//! 1. Craig's example: the 2R arm's tip moving along X at 1 m/s; the joint rates
//!    thetadot1 = c12/(l1 s2), thetadot2 = -c1/(l2 s2) - c12/(l1 s2) grow without bound as
//!    theta2 -> 0, and `joint_rates` returns `None` at theta2 = 0.
//! 2. `target/plots/puma_det.png`: log10 |det J| of the PUMA 560 over its (theta2, theta3)
//!    plane (theta2 across, theta3 up, both -pi..pi; dark = singular), with the zero sets
//!    of the derived elbow factor (a3*s3 + d4*c3, white) and shoulder factor
//!    (a2*c2 + a3*c23 - d4*s23, cyan) drawn on top.
//! 3. `target/plots/two_link_workspace.png`: the 2R arm's reachable annulus coloured by
//!    |det J| = |l1 l2 s2|, with its boundary singularities (theta2 = 0: the outer circle
//!    r = l1 + l2; theta2 = pi: the inner circle r = |l1 - l2|) drawn in white.

use jacobian::nalgebra::Vector2;
use jacobian_suite::{Puma560, TwoLink};
use plotters::prelude::*;
use std::f64::consts::PI;

fn joint_rates_table() {
    let (l1, l2) = (1.0, 0.8);
    let arm = TwoLink::new(l1, l2);
    let theta1 = 0.3f64;
    println!("2R arm (l1 = {l1}, l2 = {l2}, theta1 = {theta1}), tip along X at 1 m/s:");
    println!("{:>10} {:>14} {:>14} {:>14} {:>14}", "theta2", "thetadot1", "c12/(l1 s2)", "thetadot2", "book");
    for theta2 in [1.0f64, 0.5, 0.1, 0.01, 1e-3, 1e-4, 1e-6, 0.0] {
        let q = [theta1, theta2];
        let (c1, c12, s2) = (theta1.cos(), (theta1 + theta2).cos(), theta2.sin());
        match arm.joint_rates(&q, &Vector2::new(1.0, 0.0)) {
            Some(r) => println!(
                "{theta2:>10.0e} {:>14.6e} {:>14.6e} {:>14.6e} {:>14.6e}",
                r[0],
                c12 / (l1 * s2),
                r[1],
                -c1 / (l2 * s2) - c12 / (l1 * s2)
            ),
            None => println!("{theta2:>10.0e} {:>14} (singular: {})", "None", arm.singularity(&q, 1e-9).map(|s| s.condition).unwrap_or("?")),
        }
    }
}

const SIZE: u32 = 480;

/// Colour for a value in [0, 1]: dark blue (0) through yellow (1).
fn heat(t: f64) -> RGBColor {
    let t = t.clamp(0.0, 1.0);
    let r = (255.0 * t.powf(0.8)) as u8;
    let g = (220.0 * t) as u8;
    let b = (120.0 * (1.0 - t) + 30.0) as u8;
    RGBColor(r, g, b)
}

fn puma_picture(path: &str) -> Result<(), Box<dyn std::error::Error>> {
    let puma = Puma560::new(0.4318, 0.0203, 0.15005, 0.4318);
    let root = BitMapBackend::new(path, (SIZE, SIZE)).into_drawing_area();
    let at = |i: u32| -PI + 2.0 * PI * (f64::from(i) + 0.5) / f64::from(SIZE);
    let q = |i: u32, j: u32| [0.2, at(i), at(SIZE - 1 - j), 0.4, 1.0, 0.0];
    let logdet = |i, j| puma.det(&q(i, j)).abs().max(1e-12).log10();
    let (lo, hi) = (-4.0, logdet(SIZE / 4, SIZE / 2).max(-1.0));
    for i in 0..SIZE {
        for j in 0..SIZE {
            root.draw_pixel((i as i32, j as i32), &heat((logdet(i, j) - lo) / (hi - lo)))?;
        }
    }
    // The derived factors' zero sets: where a factor changes sign between neighbours.
    for i in 0..SIZE - 1 {
        for j in 0..SIZE - 1 {
            let f = puma.singular_factors(&q(i, j));
            let right = puma.singular_factors(&q(i + 1, j));
            let down = puma.singular_factors(&q(i, j + 1));
            let task = Puma560::SYMBOLIC.task.map(|t| t.singularities).unwrap_or(&[]);
            for (k, s) in task.iter().enumerate() {
                let crosses = f[k].signum() != right[k].signum() || f[k].signum() != down[k].signum();
                let colour = if s.factor.contains("c23") { CYAN } else if s.factor.contains("s3") { WHITE } else { continue };
                if crosses {
                    root.draw_pixel((i as i32, j as i32), &colour)?;
                }
            }
        }
    }
    root.present()?;
    Ok(())
}

fn two_link_picture(path: &str) -> Result<(), Box<dyn std::error::Error>> {
    let (l1, l2) = (1.0, 0.6);
    let arm = TwoLink::new(l1, l2);
    let root = BitMapBackend::new(path, (SIZE, SIZE)).into_drawing_area();
    root.fill(&BLACK)?;
    let reach = l1 + l2;
    let to_px = |x: f64, y: f64| {
        let s = f64::from(SIZE) / (2.2 * reach);
        ((f64::from(SIZE) / 2.0 + x * s) as i32, (f64::from(SIZE) / 2.0 - y * s) as i32)
    };
    // Every pixel of the plane: reachable iff |l1 - l2| <= r <= l1 + l2, with theta2 from the
    // law of cosines; |det J| = |l1 l2 s2| is then evaluated by the generated code.
    let scale = 2.2 * reach / f64::from(SIZE);
    for i in 0..SIZE {
        for j in 0..SIZE {
            let (x, y) = ((f64::from(i) - f64::from(SIZE) / 2.0) * scale, (f64::from(SIZE) / 2.0 - f64::from(j)) * scale);
            let c2 = ((x * x + y * y) - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
            if c2.abs() > 1.0 {
                continue;
            }
            let theta2 = c2.acos();
            let theta1 = y.atan2(x) - (l2 * theta2.sin()).atan2(l1 + l2 * c2);
            let q = [theta1, theta2];
            let p = arm.forward(&q).translation.vector;
            debug_assert!((p.x - x).abs() < 1e-9 && (p.y - y).abs() < 1e-9);
            let t = arm.det(&q).abs() / (l1 * l2);
            root.draw_pixel((i as i32, j as i32), &heat(t))?;
        }
    }
    for r in [l1 + l2, (l1 - l2).abs()] {
        let circle: Vec<(i32, i32)> = (0..=720).map(|k| {
            let t = 2.0 * PI * f64::from(k) / 720.0;
            to_px(r * t.cos(), r * t.sin())
        }).collect();
        root.draw(&PathElement::new(circle, WHITE.stroke_width(2)))?;
    }
    root.present()?;
    Ok(())
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    joint_rates_table();
    std::fs::create_dir_all("target/plots")?;
    puma_picture("target/plots/puma_det.png")?;
    two_link_picture("target/plots/two_link_workspace.png")?;
    println!("\nwrote target/plots/puma_det.png and target/plots/two_link_workspace.png");
    Ok(())
}
