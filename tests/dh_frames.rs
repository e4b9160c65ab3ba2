//! A DH table's named frames (`frames:`) and link masses (`masses:`): each frame's pose
//! against the numeric chain's link frame times the frame's origin, its Jacobian against
//! central differences of that pose, and the centre of mass, its Jacobian and the gravity
//! torques against sums over the chain's link frames (their Jacobians again by central
//! differences), for the PUMA 560 (modified, parameters) and the Stanford arm (standard, a
//! prismatic joint).

mod support;

use jacobian::nalgebra::{IsometryMatrix3, Matrix3, Point3, SMatrix, Translation3, UnitQuaternion, Vector3};
use jacobian::DhChain;
use support::{puma_chain, stanford_chain, Rng};

jacobian::robot! {
    /// The PUMA with a camera on link 4, a second tool on link 6, a marker on the base, and
    /// its links' masses.
    pub struct PumaFrames;
    convention: modified;
    params: a2, a3, d3, d4;
    links: [
        (alpha,  a,  d,  theta),
        (0,      0,  0,  q1),
        (-90deg, 0,  0,  q2),
        (0,      a2, d3, q3),
        (-90deg, a3, d4, q4),
        (90deg,  0,  0,  q5),
        (-90deg, 0,  0,  q6),
    ];
    frames: [camera = 4 xyz(0.05, 0, 0.1) rpy(0, 0, 90deg), second_tool = 6 xyz(0, 0.02, 0.2) rpy(0.3, -0.2, 0.1), marker = 0 xyz(0.3, 0, 0)];
    masses: [(22.0, 0, 0, 0.1), (17.4, 0.068, 0.006, -0.016), (4.8, 0, -0.07, 0.014), (0.82, 0, 0, -0.019), (0.34, 0, 0, 0), (0.09, 0, 0, 0.032)];
}

jacobian::robot! {
    /// The Stanford arm (standard DH, joint 3 prismatic) with a frame on its slide and masses.
    pub struct StanfordFrames;
    convention: standard;
    params: d1, d2, d6;
    links: [
        (theta, d,  a, alpha),
        (q1,    d1, 0, -90deg),
        (q2,    d2, 0, 90deg),
        (0,     q3, 0, 0),
        (q4,    0,  0, -90deg),
        (q5,    0,  0, 90deg),
        (q6,    d6, 0, 0),
    ];
    frames: [slide = 3 xyz(0, 0.05, -0.1), hand = 6 xyz(0, 0, 0.05) rpy(0, 90deg, 0)];
    masses: [(9.3, 0, 0.1, 0), (5.0, 0, 0, 0.05), (4.3, 0, 0, -0.3), (1.2, 0, 0.01, 0), (1.2, 0, 0, 0.02), (0.5, 0, 0, 0.04)];
}

/// Link frame {k} of the chain ({0}: the identity).
fn frame<const N: usize>(chain: &DhChain<f64, N>, q: &[f64; N], k: usize) -> IsometryMatrix3<f64> {
    if k == 0 { IsometryMatrix3::identity() } else { chain.link_frames(q)[k - 1] }
}

/// The 6 x N Jacobian of the frame `pose(q)` by central differences: [dp/dq; w].
fn numeric_jacobian<const N: usize>(q: &[f64; N], pose: impl Fn(&[f64; N]) -> IsometryMatrix3<f64>) -> SMatrix<f64, 6, N> {
    let h = 1e-6;
    let r = pose(q).rotation;
    SMatrix::from_fn(|row, c| {
        let (mut plus, mut minus) = (*q, *q);
        plus[c] += h;
        minus[c] -= h;
        let (a, b) = (pose(&plus), pose(&minus));
        if row < 3 {
            return (a.translation.vector[row] - b.translation.vector[row]) / (2.0 * h);
        }
        let skew: Matrix3<f64> = (a.rotation.matrix() - b.rotation.matrix()) / (2.0 * h) * r.matrix().transpose();
        let w = Vector3::new(skew[(2, 1)] - skew[(1, 2)], skew[(0, 2)] - skew[(2, 0)], skew[(1, 0)] - skew[(0, 1)]) / 2.0;
        w[row - 3]
    })
}

fn origin(xyz: [f64; 3], rpy: [f64; 3]) -> IsometryMatrix3<f64> {
    IsometryMatrix3::from_parts(Translation3::new(xyz[0], xyz[1], xyz[2]), UnitQuaternion::from_euler_angles(rpy[0], rpy[1], rpy[2]).to_rotation_matrix())
}

/// (CoM, its 3 x N Jacobian, gravity torques) from the chain: sums over the link frames.
fn mass_properties<const N: usize>(chain: &DhChain<f64, N>, masses: &[(f64, [f64; 3]); N], q: &[f64; N], g: &Vector3<f64>) -> (Vector3<f64>, SMatrix<f64, 3, N>, SMatrix<f64, N, 1>) {
    let total: f64 = masses.iter().map(|m| m.0).sum();
    let point = |q: &[f64; N], i: usize| (frame(chain, q, i + 1) * Point3::from(masses[i].1)).coords;
    let com = |q: &[f64; N]| (0..N).map(|i| masses[i].0 * point(q, i)).sum::<Vector3<f64>>() / total;
    let mut tau = SMatrix::<f64, N, 1>::zeros();
    for (i, &(m, _)) in masses.iter().enumerate() {
        let j = numeric_jacobian(q, |q| IsometryMatrix3::from_parts(Translation3::from(point(q, i)), Default::default()));
        tau -= m * j.fixed_rows::<3>(0).transpose() * g;
    }
    let jc = numeric_jacobian(q, |q| IsometryMatrix3::from_parts(Translation3::from(com(q)), Default::default())).fixed_rows::<3>(0).into_owned();
    (com(q), jc, tau)
}

fn close<const R: usize, const C: usize>(what: &str, a: &SMatrix<f64, R, C>, b: &SMatrix<f64, R, C>, tol: f64) {
    let scale = b.amax().max(1.0);
    let error = (a - b).amax();
    assert!(error <= tol * scale, "{what}: off by {error:e} (scale {scale})\n{a}\n{b}");
}

const PUMA_MASSES: [(f64, [f64; 3]); 6] = [(22.0, [0.0, 0.0, 0.1]), (17.4, [0.068, 0.006, -0.016]), (4.8, [0.0, -0.07, 0.014]), (0.82, [0.0, 0.0, -0.019]), (0.34, [0.0; 3]), (0.09, [0.0, 0.0, 0.032])];
const STANFORD_MASSES: [(f64, [f64; 3]); 6] = [(9.3, [0.0, 0.1, 0.0]), (5.0, [0.0, 0.0, 0.05]), (4.3, [0.0, 0.0, -0.3]), (1.2, [0.0, 0.01, 0.0]), (1.2, [0.0, 0.0, 0.02]), (0.5, [0.0, 0.0, 0.04])];

#[test]
fn puma_frames_and_masses_match_the_numeric_chain() {
    let (a2, a3, d3, d4) = (0.4318, 0.0203, 0.15005, 0.4318);
    let robot = PumaFrames::new(a2, a3, d3, d4);
    let chain = puma_chain(a2, a3, d3, d4);
    assert_eq!(PumaFrames::FRAMES, ["camera", "second_tool", "marker"]);
    assert!((PumaFrames::TOTAL_MASS - PUMA_MASSES.iter().map(|m| m.0).sum::<f64>()).abs() < 1e-12);
    let places = [(4, origin([0.05, 0.0, 0.1], [0.0, 0.0, std::f64::consts::FRAC_PI_2])), (6, origin([0.0, 0.02, 0.2], [0.3, -0.2, 0.1])), (0, origin([0.3, 0.0, 0.0], [0.0; 3]))];
    let mut rng = Rng::new(41);
    for _ in 0..20 {
        let q: [f64; 6] = rng.config(&[]);
        let g = Vector3::new(rng.uniform(-1.0, 1.0), 0.3, -9.81);
        let (poses, jacobians) = (robot.frame_poses(&q), robot.frame_jacobians(&q));
        for (k, (link, place)) in places.iter().enumerate() {
            let pose = |q: &[f64; 6]| frame(&chain, q, *link) * place;
            close("frame pose", &poses[k].to_homogeneous(), &pose(&q).to_homogeneous(), 1e-12);
            close("frame Jacobian", &jacobians[k], &numeric_jacobian(&q, pose), 1e-8);
        }
        close("forward_camera", &robot.forward_camera(&q).to_homogeneous(), &poses[0].to_homogeneous(), 0.0);
        close("jacobian_second_tool", &robot.jacobian_second_tool(&q), &jacobians[1], 0.0);
        let (c, jc, tau) = mass_properties(&chain, &PUMA_MASSES, &q, &g);
        close("center_of_mass", &robot.center_of_mass(&q), &c, 1e-12);
        close("com_jacobian", &robot.com_jacobian(&q), &jc, 1e-8);
        close("gravity_torques", &robot.gravity_torques(&q, &g), &tau, 1e-8);
    }
}

#[test]
fn stanford_frames_and_masses_match_the_numeric_chain() {
    let (d1, d2, d6) = (0.412, 0.154, 0.263);
    let robot = StanfordFrames::new(d1, d2, d6);
    let chain = stanford_chain(d1, d2, d6);
    let places = [(3, origin([0.0, 0.05, -0.1], [0.0; 3])), (6, origin([0.0, 0.0, 0.05], [0.0, std::f64::consts::FRAC_PI_2, 0.0]))];
    let mut rng = Rng::new(43);
    for _ in 0..20 {
        let q: [f64; 6] = rng.config(&[2]);
        let g = Vector3::new(0.2, rng.uniform(-1.0, 1.0), -9.81);
        let (poses, jacobians) = (robot.frame_poses(&q), robot.frame_jacobians(&q));
        for (k, (link, place)) in places.iter().enumerate() {
            let pose = |q: &[f64; 6]| frame(&chain, q, *link) * place;
            close("frame pose", &poses[k].to_homogeneous(), &pose(&q).to_homogeneous(), 1e-12);
            close("frame Jacobian", &jacobians[k], &numeric_jacobian(&q, pose), 1e-8);
        }
        let (c, jc, tau) = mass_properties(&chain, &STANFORD_MASSES, &q, &g);
        close("center_of_mass", &robot.center_of_mass(&q), &c, 1e-12);
        close("com_jacobian", &robot.com_jacobian(&q), &jc, 1e-8);
        close("gravity_torques", &robot.gravity_torques(&q, &g), &tau, 1e-8);
    }
}

/// The distance between two poses' origins and the angle between their rotations.
fn pose_distance(got: &IsometryMatrix3<f64>, want: &IsometryMatrix3<f64>) -> (f64, f64) {
    ((got.translation.vector - want.translation.vector).norm(), UnitQuaternion::from_rotation_matrix(&(want.rotation.inverse() * got.rotation)).angle())
}

#[test]
fn a_table_frame_solves_its_poses_by_the_numeric_chain() {
    // The camera on link 4 moves with q1..q4 only: a 6-D pose with four joints, reachable
    // because it is the pose of a configuration; q5 and q6 keep the seed's values.
    let (a2, a3, d3, d4) = (0.4318, 0.0203, 0.15005, 0.4318);
    let (robot, chain) = (PumaFrames::new(a2, a3, d3, d4), puma_chain(a2, a3, d3, d4));
    let camera = origin([0.05, 0.0, 0.1], [0.0, 0.0, std::f64::consts::FRAC_PI_2]);
    let second_tool = origin([0.0, 0.02, 0.2], [0.3, -0.2, 0.1]);
    let options = jacobian::ik::IkOptions::default();
    let mut rng = Rng::new(43);
    for sample in 0..20 {
        let goal: [f64; 6] = rng.config(&[]);
        let seed = goal.map(|x| (x + 0.1).clamp(0.01 - std::f64::consts::PI, std::f64::consts::PI - 0.01));
        let target = frame(&chain, &goal, 4) * camera;
        let q = robot.inverse_kinematics_camera(&target, &seed, &options).unwrap_or_else(|e| panic!("camera, sample {sample}: {e:?}")).q;
        let (dp, angle) = pose_distance(&(frame(&chain, &q, 4) * camera), &target);
        assert!(dp <= 1.01e-5 && angle <= 1.01e-5, "camera, sample {sample}: {dp:e} m, {angle:e} rad");
        assert_eq!((q[4], q[5]), (seed[4], seed[5]), "camera, sample {sample}: joints after link 4 moved");
        let target = frame(&chain, &goal, 6) * second_tool;
        let q = robot.inverse_kinematics_second_tool(&target, &seed, &options).unwrap_or_else(|e| panic!("second tool, sample {sample}: {e:?}")).q;
        let (dp, angle) = pose_distance(&(frame(&chain, &q, 6) * second_tool), &target);
        assert!(dp <= 1.01e-5 && angle <= 1.01e-5, "second tool, sample {sample}: {dp:e} m, {angle:e} rad");
    }
}
