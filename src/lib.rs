//! Helical-gear rotor–bearing dynamics (Huang et al., *Symmetry* 18 (2026) 624): two
//! parallel shafts of 6-DOF Timoshenko elements, gear disks, anisotropic bearings, a
//! helical mesh with time-varying stiffness, eccentric masses, Newmark-β time integration
//! and dynamic stress, as a library and as an FMI 2.0 and FMI 3.0 Co-Simulation FMU (one
//! cdylib behind both).
//!
//! ```no_run
//! use helical_gear_rotor::{RotorSpec, Simulation, SimulationOptions};
//! let rpm = std::f64::consts::PI / 30.0;
//! let mut sim = Simulation::new(&RotorSpec::paper(), SimulationOptions::default(), 126.0, 10_000.0 * rpm)?;
//! sim.advance_to(0.1)?;
//! println!("gear 1 at y = {} m", sim.outputs().gear1[1]);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! The layers, from the data to the FMU (`ARCHITECTURE.md`; the model: `docs/model.md`):
//! - [`spec`], [`dof`], [`checks`], [`error`]: the rotor as data, the DOF order, the rules
//!   its values obey, typed errors;
//! - [`structure`]: the shaft elements, disks, bearings, load coupling, Rayleigh damping,
//!   their assembly and modal analysis;
//! - [`gear`]: tooth geometry, mesh stiffness, the mesh coupling, the eccentric masses;
//! - [`strength`]: strength criteria, section stresses, stresses along the shafts;
//! - [`solver`] and [`simulation`]: the time integration;
//! - [`rotor_fmu`], the adapter that alone knows both the FMU's variable names and the
//!   physics, on the generic FMI runtime `fmi-export` (the workspace's `crates/`; feature
//!   `fmi`, default; `--no-default-features` builds the physics alone).

pub mod analysis;
pub mod checks;
pub mod dof;
pub mod error;
pub mod gear;
pub mod monitor;
#[cfg(feature = "fmi")]
pub mod rotor_fmu;
pub mod simulation;
pub mod solver;
pub mod spec;
pub mod strength;
pub mod structure;

pub use error::AnalysisError;
pub use gear::eccentric_mass::UnbalanceModel;
pub use simulation::{
    InitialCondition, Inputs, Outputs, SetupError, SimState, Simulation, SimulationOptions,
    SolverKind, StepError,
};
pub use spec::error::{Field, SpecError};
pub use spec::mesh_model::MeshModel;
pub use spec::{RotorSpec, StageParams};
pub use strength::shaft::{StressMaxima, StressOptions, stress_maxima};
pub use structure::RotorModel;
