jacobian::robot! {
    pub struct Snake;
    convention: modified;
    params: l;
    links: [
        (alpha, a, d, theta),
        (0,     0, 0, q1),
        (90deg, l, 0, q2),
        (0,     l, 0, q3),
        (90deg, l, 0, q4),
        (0,     l, 0, q5),
        (90deg, l, 0, q6),
        (0,     l, 0, q7),
        (90deg, l, 0, q8),
        (0,     l, 0, q9),
        (90deg, l, 0, q10),
        (0,     l, 0, q11),
        (90deg, l, 0, q12),
        (0,     l, 0, q13),
        (90deg, l, 0, q14),
        (0,     l, 0, q15),
        (90deg, l, 0, q16),
        (0,     l, 0, q17),
        (90deg, l, 0, q18),
        (0,     l, 0, q19),
        (90deg, l, 0, q20),
        (0,     l, 0, q21),
        (90deg, l, 0, q22),
    ];
}

fn main() {}
