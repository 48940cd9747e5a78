//! The FMI export runtime: everything a physics model needs to be shipped as an FMI 2.0 and
//! FMI 3.0 Co-Simulation FMU from one cdylib, and nothing numerical.
//!
//! A model implements [`FmuModel`] (build from parameter values, step, answer outputs, save
//! and restore its state) with the [`ModelInfo`](variables::ModelInfo) generated from its
//! modelDescription.xml at build time (the `fmi-build` crate), then invokes
//! [`export_fmi2!`] and [`export_fmi3!`] once each for its type. The layers, from the C ABI
//! down:
//! 1. [`fmi2`] and [`fmi3`], siblings: each ABI's C types, export macro, state table and the
//!    functions that are its alone (FMI 2.0's callback struct and status queries, FMI 3.0's
//!    `nValues`, byte Booleans, absent types and refused modes).
//! 2. [`calls`]: the bodies both ABIs share, generic over the ABI's state table; with
//!    [`boundary`], the one panic boundary, state check and handle type.
//! 3. The neutral core: [`instance`] (the logic of every function in safe Rust),
//!    [`status`], [`mode`], [`error`], [`logging`], [`snapshot`] and [`bytes`] (the FMU-state
//!    format and its codec), [`model`], [`variables`], [`uri`].
//!
//! Only the `fmi2*`/`fmi3*` symbols the macros generate leave the cdylib; the host tools
//! (packager, modelDescription translator, docs) are the `fmi-tools` crate, not linked here.

pub mod boundary;
pub mod bytes;
pub mod calls;
pub mod error;
pub mod fmi2;
pub mod fmi3;
pub mod instance;
pub mod logging;
pub mod mode;
pub mod model;
pub mod snapshot;
pub mod status;
pub mod uri;
pub mod variables;

pub use model::{BuildEnv, FmuModel, Input, Inputs, ParameterValues, StepFailure, Value};
pub use status::Status;
