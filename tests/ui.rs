//! The macro's error messages, one file per mistake under `tests/ui/`: each `.stderr` is read
//! by a person before it is committed (does it say what is wrong, where, and how to fix it?).
//! Regenerate with `TRYBUILD=overwrite cargo test --test ui`.

#[test]
fn ui() {
    trybuild::TestCases::new().compile_fail("tests/ui/*.rs");
}
