jacobian::robot! {
    pub struct TwoLink;
    convention: modified;
    params: l1;
    links: [
        (alpha, a,    d, theta),
        (0,     0,    0, q1),
        (0,     l1 +, 0, q2),
    ];
}

fn main() {}
