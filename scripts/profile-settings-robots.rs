jacobian::robot! {
    pub struct Puma560;
    convention: modified;
    params: a2, a3, d3, d4;
    links: [
        (alpha,  a,  d,  theta),
        (0,      0,  0,  q1),
        (-90deg, 0,  0,  q2),
        (0,      a2, d3, q3),
        (-90deg, a3, d4, q4),
        (90deg,  0,  0,  q5),
        (-90deg, 0,  0,  q6),
    ];
    task: [vx, vy, vz, wx, wy, wz] in base;
}

jacobian::robot! {
    pub struct Panda;
    convention: modified;
    links: [
        (a,       d,     alpha,  theta),
        (0,       0.333, 0,      q1),
        (0,       0,     -90deg, q2),
        (0,       0.316, 90deg,  q3),
        (0.0825,  0,     90deg,  q4),
        (-0.0825, 0.384, -90deg, q5),
        (0,       0,     90deg,  q6),
        (0.088,   0,     90deg,  q7),
    ];
    tool: (0, 0.107, 0, 0);
}

fn main() {
    let arm: Puma560 = Puma560::new(0.4318, 0.0203, 0.15, 0.4318);
    let panda: Panda = Panda::new();
    println!("{} {}", arm.det(&[0.1; 6]), panda.jacobian(&[0.2; 7])[(0, 0)]);
}
