jacobian::robot! {
    pub struct Arm;
    convention: modified;
    links: [
        (alpha, a,   d, theta),
        (0,     0,   0, q1),
        (0,     0.4, 0, q2),
    ];
    base: xyz(0, 0, 0.1) rot(0, 0, 90deg);
}

fn main() {}
