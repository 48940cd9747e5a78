//! The typed errors of an invalid specification. Each names the offending field, typed
//! ([`Field`], displayed as its JSON path) and its value, so the FMI adapter can map it to
//! the FMU parameters behind it without parsing text.

use std::fmt;

use thiserror::Error;

use super::gear_geometry::GearError;
use super::mesh_model::MeshError;

/// Where a value sits in a [`RotorSpec`](super::RotorSpec); displayed as its JSON
/// path, e.g. `shafts[0].elements[3].outer_radius`. Indices are 0-based.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Field {
    /// `shafts[shaft].material.<name>`.
    Material { shaft: usize, name: &'static str },
    /// `shafts[shaft].elements` (the list itself).
    Elements { shaft: usize },
    /// `shafts[shaft].elements[element].<name>`.
    Element {
        shaft: usize,
        element: usize,
        name: &'static str,
    },
    /// `shafts[shaft].speed_ratio`.
    SpeedRatio { shaft: usize },
    /// `disks[index].<name>`.
    Disk { index: usize, name: &'static str },
    /// `bearings[index].<name>`.
    Bearing { index: usize, name: &'static str },
    /// `axial_stops[index].<name>`.
    AxialStop { index: usize, name: &'static str },
    /// `load_coupling.<name>`.
    LoadCoupling { name: &'static str },
    /// `unbalances[index].<name>`.
    Unbalance { index: usize, name: &'static str },
    /// `drive_node`.
    DriveNode,
    /// `drive.<name>`.
    Drive { name: &'static str },
    /// `gear_pair.<name>` (`gears` for the tooth geometry).
    GearPair { name: &'static str },
}

impl fmt::Display for Field {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Field::Material { shaft, name } => write!(f, "shafts[{shaft}].material.{name}"),
            Field::Elements { shaft } => write!(f, "shafts[{shaft}].elements"),
            Field::Element {
                shaft,
                element,
                name,
            } => write!(f, "shafts[{shaft}].elements[{element}].{name}"),
            Field::SpeedRatio { shaft } => write!(f, "shafts[{shaft}].speed_ratio"),
            Field::Disk { index, name } => write!(f, "disks[{index}].{name}"),
            Field::Bearing { index, name } => write!(f, "bearings[{index}].{name}"),
            Field::AxialStop { index, name } => write!(f, "axial_stops[{index}].{name}"),
            Field::LoadCoupling { name } => write!(f, "load_coupling.{name}"),
            Field::Unbalance { index, name } => write!(f, "unbalances[{index}].{name}"),
            Field::DriveNode => f.write_str("drive_node"),
            Field::Drive { name } => write!(f, "drive.{name}"),
            Field::GearPair { name } => write!(f, "gear_pair.{name}"),
        }
    }
}

/// An invalid rotor specification.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum SpecError {
    #[error("invalid JSON rotor specification: {0}")]
    Json(String),
    #[error("the rotor needs one or two shafts (two with a gear pair), got {0}")]
    ShaftCount(usize),
    #[error("{field} = {value}: {reason}")]
    Invalid {
        field: Field,
        value: f64,
        reason: &'static str,
    },
    #[error("{field} = {node}: node out of range 1..={nodes}")]
    NodeOutOfRange {
        field: Field,
        node: usize,
        nodes: usize,
    },
    #[error("gear_pair.gears: {0}")]
    Gear(#[from] GearError),
    #[error("gear_pair.mesh_model: {0}")]
    Mesh(#[from] MeshError),
}

impl SpecError {
    pub(crate) fn invalid(field: Field, value: f64, reason: &'static str) -> Self {
        SpecError::Invalid {
            field,
            value,
            reason,
        }
    }

    /// The offending field, if the error has one.
    pub fn field(&self) -> Option<Field> {
        match self {
            SpecError::Invalid { field, .. } | SpecError::NodeOutOfRange { field, .. } => {
                Some(*field)
            }
            SpecError::Gear(_) => Some(Field::GearPair { name: "gears" }),
            SpecError::Mesh(_) => Some(Field::GearPair { name: "mesh_model" }),
            SpecError::Json(_) | SpecError::ShaftCount(_) => None,
        }
    }
}
