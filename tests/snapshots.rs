//! The symbolic description of every gallery robot, snapshot-tested: any change to the
//! generated expressions shows up in review as a diff of these files. (Their correctness is
//! checked elsewhere: `textbook.rs` against the book, `kinematics.rs` against the chain.)

use jacobian_suite::*;

#[test]
fn two_link() {
    insta::assert_snapshot!(TwoLink::SYMBOLIC.to_string());
}

#[test]
fn three_link() {
    insta::assert_snapshot!(ThreeLink::SYMBOLIC.to_string());
}

#[test]
fn puma_560() {
    insta::assert_snapshot!(Puma560::SYMBOLIC.to_string());
}

#[test]
fn puma_560_numeric() {
    insta::assert_snapshot!(Puma560Numeric::SYMBOLIC.to_string());
}

#[test]
fn stanford() {
    insta::assert_snapshot!(Stanford::SYMBOLIC.to_string());
}

#[test]
fn scara() {
    insta::assert_snapshot!(Scara::SYMBOLIC.to_string());
}

#[test]
fn panda() {
    insta::assert_snapshot!(Panda::SYMBOLIC.to_string());
}

#[test]
fn ur5() {
    insta::assert_snapshot!(Ur5::SYMBOLIC.to_string());
}

#[test]
fn three_link_position() {
    insta::assert_snapshot!(ThreeLinkPosition::SYMBOLIC.to_string());
}

#[test]
fn puma_560_rpy() {
    insta::assert_snapshot!(Puma560Rpy::SYMBOLIC.to_string());
}
