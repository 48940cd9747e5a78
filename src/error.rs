//! Typed errors of the rotor library. Each names the offending field (a JSON-like path)
//! and value, so the FMI layer can pass the message to the master unchanged.

use thiserror::Error;

use crate::gear::geometry::GearError;
use crate::gear::mesh_stiffness::MeshError;

/// An invalid rotor specification.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpecError {
    #[error("invalid JSON rotor specification: {0}")]
    Json(String),
    #[error("the rotor needs one or two shafts (two with a gear pair), got {0}")]
    ShaftCount(usize),
    #[error("{field} = {value}: {reason}")]
    Invalid {
        field: String,
        value: f64,
        reason: &'static str,
    },
    #[error("{field} = {node}: node out of range 1..={nodes}")]
    NodeOutOfRange {
        field: String,
        node: usize,
        nodes: usize,
    },
    #[error("gear_pair.gears: {0}")]
    Gear(#[from] GearError),
    #[error("gear_pair.mesh_model: {0}")]
    Mesh(#[from] MeshError),
}

impl SpecError {
    pub(crate) fn invalid(field: String, value: f64, reason: &'static str) -> Self {
        SpecError::Invalid {
            field,
            value,
            reason,
        }
    }

    /// The offending field's path, e.g. `shafts[0].elements[3].outer_radius`.
    pub fn field(&self) -> Option<&str> {
        match self {
            SpecError::Invalid { field, .. } | SpecError::NodeOutOfRange { field, .. } => {
                Some(field)
            }
            SpecError::Gear(_) => Some("gear_pair.gears"),
            SpecError::Mesh(_) => Some("gear_pair.mesh_model"),
            _ => None,
        }
    }
}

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
