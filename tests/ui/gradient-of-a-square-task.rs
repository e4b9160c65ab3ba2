jacobian::robot! {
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
    generate: det, manipulability_gradient;
}

fn main() {}
