jacobian::robot! {
    pub struct Arm;
    convention: modified;
    links: [
        (alpha, a,   d, theta),
        (0,     0,   0, q1),
        (0,     0.4, 0, q2),
    ];
    tool: xyz(0.3, 0.1) rpy(0, 0, q1);
    base: xyz(0, 0, 90deg);
}

fn main() {}
