jacobian::robot! {
    pub struct Arm;
    convention: modified;
    params: l1;
    links: [
        (alpha, a,  d, theta),
        (0,     0,  0, q1),
        (0,     l1, 0, q2),
        (0,     l1, 0, q3),
    ];
    limits: [(90deg, -90deg), (l1, 1)];
}

fn main() {}
