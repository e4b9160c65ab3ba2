//! Runtime of the `jacobian` project (see the README for the overview).
#![no_std]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

pub use jacobian_macros::robot;
pub use nalgebra;

pub mod chain;
mod real;
pub mod redundancy;
pub mod transform;

pub use real::Real;
