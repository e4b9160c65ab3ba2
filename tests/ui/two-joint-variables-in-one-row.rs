jacobian::robot! {
    pub struct Arm;
    convention: modified;
    params: a2;
    links: [
        (alpha,  a,  d,  theta),
        (0,      0,  0,  q1),
        (-90deg, a2, d2, q2),
    ];
}

fn main() {}
