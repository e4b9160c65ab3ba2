jacobian::robot! {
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
    task: [vx, vy] in base;
    generate: det, inverse;
}

fn main() {}
