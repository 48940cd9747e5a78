//! The typed error of a failed numerical analysis (an eigen-solver or a factorization);
//! a specification's errors are `crate::spec::error`'s.

use thiserror::Error;

/// A failed numerical analysis (eigen-solver or factorization).
#[derive(Debug, Clone, PartialEq, Error)]
pub enum AnalysisError {
    #[error("the mass matrix is not positive definite (Cholesky failed)")]
    MassNotPositiveDefinite,
    #[error("the eigen-solver did not converge: {0}")]
    EigenSolver(String),
    #[error("{field} = {value}: {reason}")]
    Invalid {
        field: &'static str,
        value: f64,
        reason: &'static str,
    },
}
