jacobian::robot! {
    pub struct Puma;
    convention: modified;
    params: a2, a3, d3, d4;
    links: [
        (alpha,  a,   d,  theta),
        (0,      0,   0,  q1),
        (-90dg,  0,   0,  q2),
        (0,      a22, d3, q3),
        (-90deg, a3,  d4, q3),
        (90deg,  0,   0),
        (-90deg, 0,   0,  q6),
    ];
    task: [vx, vy, vz, wx, wy, wz] in bsae;
}

fn main() {}
