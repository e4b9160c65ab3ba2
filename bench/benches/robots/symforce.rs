//! SymForce 0.12's generated Jacobians of the two benchmarked arms, as a peer: its Rust
//! backend's output, unedited, in `bench/symforce/` (made there by `generate.py`, which also
//! says how each formulation it tried counted). They are checked equal to ours before anything
//! is measured.

use jacobian::nalgebra::SMatrix;

// SymForce's template leaves blank lines after attributes, `-> ()`, an unused last angle and
// more arguments than clippy likes: its code, not ours, so its lints are not ours either.
#[allow(clippy::all, unused)]
mod generated {
    pub mod puma560 {
        include!("../../symforce/puma560_jacobian.rs");
    }
    pub mod puma560_sum_angles {
        include!("../../symforce/puma560_jacobian_sum_angles.rs");
    }
    pub mod panda {
        include!("../../symforce/panda_jacobian.rs");
    }
}

/// SymForce's PUMA 560 Jacobian (92 ops by its count).
#[inline]
pub fn puma560(q: &[f64; 6]) -> SMatrix<f64, 6, 6> {
    let mut j = SMatrix::zeros();
    generated::puma560::sym::puma560_jacobian(q[0], q[1], q[2], q[3], q[4], q[5], Some(&mut j));
    j
}

/// The same after sympy's sum-of-angles rewrite of every entry (76 ops): SymForce helped by
/// sympy, the best we got out of it for the PUMA.
#[inline]
pub fn puma560_sum_angles(q: &[f64; 6]) -> SMatrix<f64, 6, 6> {
    let mut j = SMatrix::zeros();
    generated::puma560_sum_angles::sym::puma560_jacobian_sum_angles(q[0], q[1], q[2], q[3], q[4], q[5], Some(&mut j));
    j
}

/// SymForce's Panda Jacobian to the flange (169 ops).
#[inline]
pub fn panda(q: &[f64; 7]) -> SMatrix<f64, 6, 7> {
    let mut j = SMatrix::zeros();
    generated::panda::sym::panda_jacobian(q[0], q[1], q[2], q[3], q[4], q[5], q[6], Some(&mut j));
    j
}
