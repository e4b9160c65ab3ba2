jacobian::robot! {
    pub struct Wrong;
    joints: [th1];
    transform: [[cos(th1), -sin(th1), 0, 0],
                [sin(th1), cos(th1), 0, 0],
                [0, 0, 1, 0.5],
                [0, 0, 1, 1]];
}

fn main() {}
