jacobian::robot! {
    pub struct Puma;
    convention: modified;
    params: a2;
    links: [
        (alpha,  a,  d, theta),
        (0,      0,  0, q1),
        (-90dg,  0,  0, q2),
        (0,      a2, 0, q3),
    ];
}

fn main() {}
