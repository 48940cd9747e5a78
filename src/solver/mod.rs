//! Numerical building blocks of the time simulation, knowing nothing of rotors: Newmark-β
//! constants, banded matrices and their factorizations, the dense solve, dense vector
//! kernels and the modal reduction basis.

pub(crate) mod banded;
pub(crate) mod dense_lu;
pub(crate) mod kernels;
pub mod modal_reduction;
pub mod newmark;
pub(crate) mod woodbury;
