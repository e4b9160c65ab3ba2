jacobian::robot! {
    pub struct Cable;
    params: l;
    joints: [x: prismatic, th];
    forward: [r = sqrt(x^2 + l^2), phi = sin(l*th), u = x / (l + x)];
}

fn main() {}
