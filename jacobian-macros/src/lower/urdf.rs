//! A checked URDF chain -> link transforms as products of elementary steps (see `urdf.rs`
//! for the frames): T_{i-1,i} = C_{i-1}^-1 (fixed origins) Trans(xyz) Rz(yaw) Ry(pitch)
//! Rx(roll) C_i Rz(q_i), with C_i the turn of z onto joint i's axis.

use crate::check::model::{ConstAngle, Joint, JointAxis, JointKind, Offset, Origin, UrdfPath};
use crate::lower::model::{AngleSource, BaseAngle, Step, TrigCell, UrdfChain};
use crate::symbolic::number::Number;
use crate::symbolic::poly::{Atom, Poly};

/// The chain's steps; each revolute joint gets a named angle in `angles`.
pub fn steps(path: UrdfPath, joints: &[Joint], angles: &mut Vec<BaseAngle>) -> UrdfChain {
    let mut links = Vec::new();
    let mut pending: Vec<Step> = Vec::new();
    for (index, (segment, joint)) in path.segments.iter().zip(joints).enumerate() {
        let (c, c_inv) = align(segment.axis);
        let mut steps = std::mem::take(&mut pending);
        for origin in segment.fixed.iter().chain([&segment.origin]) {
            steps.extend(origin_steps(origin));
        }
        steps.extend(c);
        match joint.kind {
            JointKind::Revolute => {
                angles.push(BaseAngle { label: (index + 1).to_string(), source: AngleSource::Joint { joint: index, sign: 1, offset: Offset::default() } });
                steps.push(Step::Rot(2, TrigCell::of_base(angles.len() - 1, 0)));
            }
            JointKind::Prismatic => steps.push(Step::Trans([Poly::zero(), Poly::zero(), Poly::atom(Atom::Slide(index as u16))])),
        }
        pending = c_inv;
        links.push(steps);
    }
    for origin in &path.tail {
        pending.extend(origin_steps(origin));
    }
    UrdfChain { file: path.file, links, tool: pending, limits: path.limits }
}

/// sin/cos cell of a checked constant angle: exact quarter turns, or the file's number as
/// it is (its sine and cosine are numbers of the algebra).
fn angle_cell(angle: ConstAngle) -> TrigCell {
    match angle {
        ConstAngle::Quarter(k) => TrigCell::quarter(k),
        ConstAngle::Radians(x) => TrigCell::constant(x, Number::ZERO),
    }
}

fn quarter(axis: usize, turns: u8) -> Step {
    Step::Rot(axis, TrigCell::quarter(turns))
}

/// C, which turns z onto the joint axis `unit` (checked to be a unit vector), and C^-1:
/// exact quarter turns for the coordinate axes, else the rotation about z x u by the angle
/// between them (Rodrigues), as numbers.
pub(super) fn align(axis: JointAxis) -> (Vec<Step>, Vec<Step>) {
    let (c, inv) = match axis {
        JointAxis::Coordinate { axis: 2, negative: false } => (vec![], vec![]),
        JointAxis::Coordinate { axis: 2, negative: true } => (vec![quarter(0, 2)], vec![quarter(0, 2)]),
        JointAxis::Coordinate { axis: 0, negative: false } => (vec![quarter(1, 1)], vec![quarter(1, 3)]),
        JointAxis::Coordinate { axis: 0, negative: true } => (vec![quarter(1, 3)], vec![quarter(1, 1)]),
        JointAxis::Coordinate { negative: false, .. } => (vec![quarter(0, 3)], vec![quarter(0, 1)]),
        JointAxis::Coordinate { negative: true, .. } => (vec![quarter(0, 1)], vec![quarter(0, 3)]),
        JointAxis::Oblique(unit) => {
        let m = turn_z_onto(unit);
        let t: [[f64; 3]; 3] = std::array::from_fn(|i| std::array::from_fn(|j| m[j][i]));
        let number = |m: [[f64; 3]; 3]| m.map(|row| row.map(|x| Number::approx(x, 4.0 * f64::EPSILON)));
        (vec![Step::Matrix(Box::new(number(m)))], vec![Step::Matrix(Box::new(number(t)))])
        }
    };
    (c, inv)
}

/// The rotation taking z onto the unit vector `u` (not +-z) about their common normal.
fn turn_z_onto(u: [f64; 3]) -> [[f64; 3]; 3] {
    // k = z x u / |z x u|, cos = u_z, sin = |z x u|; R = I cos + sin [k]x + (1 - cos) k k^T.
    let s = (u[0] * u[0] + u[1] * u[1]).sqrt();
    let (kx, ky, c) = (-u[1] / s, u[0] / s, u[2]);
    [
        [c + (1.0 - c) * kx * kx, (1.0 - c) * kx * ky, s * ky],
        [(1.0 - c) * kx * ky, c + (1.0 - c) * ky * ky, -s * kx],
        [-s * ky, s * kx, c],
    ]
}

/// Trans(xyz) Rz(yaw) Ry(pitch) Rx(roll), skipping identities.
pub(super) fn origin_steps(j: &Origin) -> Vec<Step> {
    let mut steps = Vec::new();
    if j.xyz.iter().any(|c| !c.is_zero()) {
        steps.push(Step::Trans(j.xyz.map(Poly::constant)));
    }
    for (axis, index) in [(2, 2), (1, 1), (0, 0)] {
        let angle = j.rpy[index];
        if angle != ConstAngle::Quarter(0) && angle != ConstAngle::Radians(Number::ZERO) {
            steps.push(Step::Rot(axis, angle_cell(angle)));
        }
    }
    steps
}
