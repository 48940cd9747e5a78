//! Numerical building blocks of the time simulation, knowing nothing of rotors: Newmark-β
//! constants, banded matrices and their factorizations, dense vector kernels and the modal
//! reduction basis.

pub mod banded;
pub mod kernels;
pub mod modal_reduction;
pub mod newmark;
pub mod woodbury;
