//! The two arms, with the same tables as the host's gallery (`src/lib.rs` at the repository
//! root): the host comparison computes the f64 values with the gallery's definitions, so a
//! table that drifted from the gallery shows up there as a mismatch.

jacobian::robot! {
    /// Craig's planar two-link arm (chapter 3): frame {3} at the tip, task [vx, vy].
    pub struct TwoLink;
    convention: modified;
    params: l1, l2;
    links: [
        (alpha, a,  d, theta),
        (0,     0,  0, q1),
        (0,     l1, 0, q2),
    ];
    tool: (0, l2, 0, 0);
    task: [vx, vy] in base;
}

jacobian::robot! {
    /// The UR5 (standard DH, the manufacturer's parameters): no spherical wrist, so its
    /// `inverse` and `joint_rates` are the triangular solve in the frame where its Jacobian
    /// splits finest (feature `lu-path`, with `Calibrated6`).
    #[cfg(feature = "lu-path")]
    pub struct Ur5;
    convention: standard;
    links: [
        (theta, d,        a,        alpha),
        (q1,    0.089159, 0,        90deg),
        (q2,    0,        -0.425,   0),
        (q3,    0,        -0.39225, 0),
        (q4,    0.10915,  0,        90deg),
        (q5,    0.09465,  0,        -90deg),
        (q6,    0.0823,   0,        0),
    ];
    task: [vx, vy, vz, wx, wy, wz] in base;
}

jacobian::robot! {
    /// A calibrated six-joint arm (twists of 13 to 63 degrees): its determinant has no closed
    /// form, so `det`, `inverse` and `joint_rates` run the runtime's LU (feature `lu-path`).
    #[cfg(feature = "lu-path")]
    pub struct Calibrated6;
    convention: modified;
    links: [
        (alpha,  a,       d,      theta),
        (0,      0,       0.1625, q1),
        (13deg,  0.0303,  0,      q2 - 90deg),
        (30deg,  -0.425,  0,      q3),
        (47deg,  -0.3922, 0.1333, q4 + 0.1),
        (63deg,  0,       0.0997, q5),
        (-29deg, 0,       0.0996, q6),
    ];
    task: [vx, vy, vz, wx, wy, wz] in base;
}

jacobian::robot! {
    /// The PUMA 560 with Craig's (modified) DH table and symbolic link parameters.
    pub struct Puma560;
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
    task: [vx, vy, vz, wx, wy, wz] in base;
}

jacobian::robot! {
    /// Solo-12, a quadruped, its body free: the four feet's Jacobians in one call, as a legged
    /// controller needs them, and the gravity torques (the test firmware only).
    #[cfg(feature = "report")]
    pub struct Solo;
    urdf: "../../tests/trees/solo12.urdf", base: "base_link";
    tips: [fl = "FL_FOOT", fr = "FR_FOOT", hl = "HL_FOOT", hr = "HR_FOOT"];
    floating_base;
    generate: frame_jacobians, gravity_torques;
}

jacobian::robot! {
    /// Kinematics given as expressions with function atoms (a square root, atan2, a tangent
    /// and a division): polar coordinates of a point moved by a revolute and a prismatic
    /// joint (the test firmware only).
    #[cfg(feature = "report")]
    pub struct Polar;
    params: l;
    joints: [th, x: prismatic];
    forward: [r = sqrt((l*cos(th) + x)^2 + (l*sin(th))^2), psi = atan2(l*sin(th), l*cos(th) + x) + tan(0.5*th) / (2 + x^2)];
}
