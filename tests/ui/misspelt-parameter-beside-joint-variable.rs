jacobian::robot! {
    pub struct Arm;
    convention: modified;
    params: a2, d3;
    links: [
        (alpha,  a,  d,   theta),
        (0,      0,  0,   q1),
        (-90deg, 0,  0,   q2),
        (0,      a2, d33, q3),
    ];
}

fn main() {}
