//! Helical-gear rotor–bearing dynamics: two parallel shafts of 6-DOF Timoshenko elements,
//! gear disks, anisotropic bearings, axial stops and a torsional load coupling, with modal
//! analysis. The physics knows nothing of FMI: the generic FMI 2.0 Co-Simulation layer
//! lives in [`fmi`] and the adapter between the two, the only module that knows both the
//! FMU's parameter names and the physics, in [`rotor_fmu`] (both behind the default
//! feature `fmi`; `--no-default-features` builds the physics alone).
//!
//! Conventions (see README "Model"): shafts along +x, node DOF (x, y, z, θx, θy, θz),
//! SI units, 1-based node numbers in the specification as in the paper.

pub mod checks;
pub mod dof;
pub mod error;
#[cfg(feature = "fmi")]
pub mod fmi;
pub mod gear;
#[cfg(feature = "fmi")]
pub mod rotor_fmu;
pub mod simulation;
pub mod solver;
pub mod spec;
pub mod strength;
pub mod structure;

pub use error::{AnalysisError, SpecError};
pub use spec::RotorSpec;
pub use structure::RotorModel;
