jacobian::robot! {
    pub struct Nothing;
    convention: modified;
    links: [];
}

fn main() {}
