#![doc = include_str!("../README.md")]
#![no_std]
#![warn(missing_docs)]

#[cfg(feature = "std")]
extern crate std;

// The generated code names `::jacobian::...`; this lets the crate's own tests use `robot!`.
extern crate self as jacobian;

pub use jacobian_macros::robot;
pub use nalgebra;

pub mod chain;
pub mod ik;
pub mod kinematics;
mod real;
pub mod redundancy;
mod second_order;
pub mod symbolic;
pub mod transform;
pub mod trig;

pub use real::Real;
pub use symbolic::{Cost, Singularity, Symbolic, SymbolicFrame, SymbolicOutputs, SymbolicSingularity, SymbolicTask, SymbolicTree};

#[doc(hidden)]
#[path = "private.rs"]
pub mod __private;

pub use chain::{Convention, DhChain, DhLink, Joint, StaticForces, Twist, Velocities, Wrench};
pub use kinematics::{Kinematics, RobotInfo};
