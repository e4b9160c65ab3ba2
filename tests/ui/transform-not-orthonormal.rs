jacobian::robot! {
    pub struct Wrong;
    params: l3;
    joints: [th1, d2: prismatic, th3];
    transform: [[cos(th1)*cos(th3), -cos(th1)*sin(th3), sin(th1), (d2 + l3)*sin(th1)],
                [sin(th1)*cos(th3), -sin(th1)*sin(th3), cos(th1), -(d2 + l3)*cos(th1)],
                [sin(th3), cos(th3), 0, 0],
                [0, 0, 0, 1]];
}

fn main() {
    let _ = Wrong::new(0.3).jacobian(&[0.1, 0.2, 0.3]);
}
