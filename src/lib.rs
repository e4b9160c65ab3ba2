//! The gallery: the robots the examples, tests and benchmarks share, each defined once with
//! `jacobian::robot!` from its published DH table.
