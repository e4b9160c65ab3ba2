//! The gallery: the robots the examples, tests and benchmarks share, each defined once with
//! `jacobian::robot!` from its published DH table. Lengths are in metres.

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
    /// The planar 3R arm of the chapter's first problem: position and orientation (x, y, phi).
    pub struct ThreeLink;
    convention: modified;
    params: l1, l2, l3;
    links: [
        (alpha, a,  d, theta),
        (0,     0,  0, q1),
        (0,     l1, 0, q2),
        (0,     l2, 0, q3),
    ];
    tool: (0, l3, 0, 0);
    task: [vx, vy, wz] in base;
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
    /// The PUMA 560 with Craig's numbers (a2 = 0.4318, a3 = 0.0203, d3 = 0.15005, d4 = 0.4318):
    /// every constant exact in the algebra.
    pub struct Puma560Numeric;
    convention: modified;
    links: [
        (alpha,  a,      d,       theta),
        (0,      0,      0,       q1),
        (-90deg, 0,      0,       q2),
        (0,      0.4318, 0.15005, q3),
        (-90deg, 0.0203, 0.4318,  q4),
        (90deg,  0,      0,       q5),
        (-90deg, 0,      0,       q6),
    ];
    task: [vx, vy, vz, wx, wy, wz] in base;
}

jacobian::robot! {
    /// The Stanford arm (standard DH, Spong's table): joint 3 is prismatic.
    pub struct Stanford;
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
    task: [vx, vy, vz, wx, wy, wz] in base;
}

jacobian::robot! {
    /// A SCARA (RRPR, standard DH): two parallel revolute joints, a vertical slide, a wrist roll.
    pub struct Scara;
    convention: standard;
    params: a1, a2, d1, d4;
    links: [
        (theta, d,  a,  alpha),
        (q1,    d1, a1, 0),
        (q2,    0,  a2, 180deg),
        (0,     q3, 0,  0),
        (q4,    d4, 0,  0),
    ];
    task: [vx, vy, vz, wz] in base;
}

jacobian::robot! {
    /// The Franka Emika Panda to its flange, with Franka's published (Craig) parameters, in
    /// the column order of Franka's documentation (a, d, alpha, theta).
    pub struct Panda;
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
}

jacobian::robot! {
    /// The Universal Robots UR5 (standard DH, the manufacturer's published parameters).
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
    /// The PUMA 560 with an analytic task: position and roll-pitch-yaw rates,
    /// R = Rz(yaw) Ry(pitch) Rx(roll).
    pub struct Puma560Rpy;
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
    task: [vx, vy, vz, roll, pitch, yaw] in base;
}

jacobian::robot! {
    /// The PUMA 560 with position and ZYZ Euler-angle rates, R = Rz(phi) Ry(theta) Rz(psi).
    pub struct Puma560Zyz;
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
    task: [vx, vy, vz, phi, theta, psi] in base;
}

jacobian::robot! {
    /// The planar 3R arm of the chapter's third problem, where only the tip position (px, py)
    /// matters: a 2 x 3 task, so the arm is redundant for it.
    pub struct ThreeLinkPosition;
    convention: modified;
    params: l1, l2, l3;
    links: [
        (alpha, a,  d, theta),
        (0,     0,  0, q1),
        (0,     l1, 0, q2),
        (0,     l2, 0, q3),
    ];
    tool: (0, l3, 0, 0);
    task: [vx, vy] in base;
}

jacobian::robot! {
    /// The chapter's second problem (an RPR arm), all six task rows with ZYZ Euler-angle rates.
    pub struct RprFull;
    convention: standard;
    params: l3;
    links: [
        (theta, d,  a, alpha),
        (q1,    0,  0, 90deg),
        (0,     q2, 0, 0),
        (q3,    l3, 0, 0),
    ];
    task: [vx, vy, vz, phi, theta, psi] in base;
}

jacobian::robot! {
    /// Problem 2 b: only px and the ZYZ angles phi and psi.
    pub struct RprPartial;
    convention: standard;
    params: l3;
    links: [
        (theta, d,  a, alpha),
        (q1,    0,  0, 90deg),
        (0,     q2, 0, 0),
        (q3,    l3, 0, 0),
    ];
    task: [vx, phi, psi] in base;
}
