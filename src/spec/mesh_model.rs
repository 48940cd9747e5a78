//! The mesh stiffness model as data: which model a gear pair uses (its integer code, as
//! the FMU's `mesh.model` and `model.config` write it) and, for a user table, the table
//! itself (its rules and parsers: `mesh_table.rs`). The stiffness it selects is computed by
//! `gear::mesh_stiffness`.

use serde::{Deserialize, Serialize};

use thiserror::Error;

/// Errors of the mesh stiffness model: its code, the ISO 6336-1 options, a user table.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum MeshError {
    /// Unknown integer code for [`MeshModel`].
    #[error("unknown mesh model code {code} ({codes})", codes = MeshModel::CODES)]
    UnknownModelCode {
        /// Offending code.
        code: i64,
    },
    /// An ISO option is invalid.
    #[error("invalid ISO stiffness option {field} = {value}")]
    InvalidOption {
        /// Name of the option.
        field: &'static str,
        /// Offending value.
        value: f64,
    },
    /// With the low-load correction on, the line load must be positive.
    #[error("line load Ft·KA/b = {line_load} N/mm must be > 0 when the low-load correction is on")]
    NonPositiveLineLoad {
        /// Line load [N/mm].
        line_load: f64,
    },
    /// Table has fewer than two points.
    #[error("stiffness table needs at least 2 points, got {count}")]
    TooFewPoints {
        /// Number of points given.
        count: usize,
    },
    /// Table angle outside [0, 2π) or not finite.
    #[error("table point {index}: angle {angle} rad is not in [0, 2π)")]
    AngleOutOfRange {
        /// Zero-based point index.
        index: usize,
        /// Offending angle.
        angle: f64,
    },
    /// Table angles not strictly increasing.
    #[error(
        "table point {index}: angle {angle} rad is not greater than the previous angle {previous} rad"
    )]
    NotIncreasing {
        /// Zero-based point index.
        index: usize,
        /// Offending angle.
        angle: f64,
        /// Previous angle.
        previous: f64,
    },
    /// Table stiffness not finite or not positive.
    #[error("table point {index}: stiffness {stiffness} N/m must be finite and > 0")]
    InvalidStiffness {
        /// Zero-based point index.
        index: usize,
        /// Offending stiffness.
        stiffness: f64,
    },
    /// CSV parse error.
    #[error("CSV line {line}: {message}")]
    Csv {
        /// One-based line number.
        line: usize,
        /// Description.
        message: String,
    },
    /// JSON parse or shape error.
    #[error("JSON: {message}")]
    Json {
        /// Description (names the field or element).
        message: String,
    },
}

/// Stiffness model selector. Integer codes: 0 = ConstantMean, 1 = TimeVarying
/// (default), 2 = Table.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum MeshModel {
    /// Constant ISO mean stiffness k_mean.
    ConstantMean,
    /// Contact-line-length TVMS normalised to the ISO mean.
    #[default]
    TimeVarying,
    /// User table of (mesh phase in [0, 2π) \[rad\], stiffness [N/m]),
    /// periodic, linearly interpolated.
    Table(Vec<(f64, f64)>),
}

impl MeshModel {
    /// The integer codes in words (the FMU's `mesh.model` description quotes them).
    pub const CODES: &'static str = "0 constant mean, 1 time-varying, 2 table";

    /// Integer code of the model (0, 1, 2).
    pub fn code(&self) -> i64 {
        match self {
            MeshModel::ConstantMean => 0,
            MeshModel::TimeVarying => 1,
            MeshModel::Table(_) => 2,
        }
    }

    /// Model from its integer code; `table` is used for code 2 (`None` gives an
    /// empty table, which `MeshStiffness::new` rejects).
    pub fn from_code(code: i64, table: Option<Vec<(f64, f64)>>) -> Result<MeshModel, MeshError> {
        match code {
            0 => Ok(MeshModel::ConstantMean),
            1 => Ok(MeshModel::TimeVarying),
            2 => Ok(MeshModel::Table(table.unwrap_or_default())),
            _ => Err(MeshError::UnknownModelCode { code }),
        }
    }
}
