jacobian::robot! {
    pub struct Cable;
    params: l;
    joints: [x: prismatic, th];
    forward: [r = sqrt(1 - 2)*x + l*th, phi = sin(th) / (3 - 3)];
}

fn main() {
    let _ = Cable::new(0.5).jacobian(&[0.1, 0.2]);
}
