//! The symbolic engine: exact polynomials over link parameters and sin/cos of joint angles.
//!
//! - `number`, `rational`: coefficients, exact (0.4318 is 4318/10000) or the f64 the user
//!   wrote when exactness does not fit (17 digits, 1e-300, sin 13deg);
//! - `poly`: polynomials in normal form (s^2 -> 1 - c^2), derivatives, evaluation;
//! - `trig`: recombination into angle sums (c12, c123) for presentation;
//! - `func`: functions of polynomials as atoms (sqrt, 1/u, tan, atan2, sin of a non-angle);
//! - `frame`: rigid transforms with polynomial entries;
//! - `matrix`: determinants (factored along the zero pattern) and adjugates;
//! - `display`: printing in the textbook's notation;
//! - `budget`: what one expansion may spend, passed to every costly operation as a value.
//!
//! The engine knows no robot and imports nothing from the stages above it.

pub mod budget;
pub mod display;
pub mod frame;
pub mod func;
pub mod matrix;
pub mod poly;
pub mod number;
pub mod rational;
pub mod trig;
