//! The FMI 3.0 Co-Simulation ABI, beside FMI 2.0's on the same core: the same
//! [`Instance`](crate::instance::Instance) (parameters, inputs, steps, rollback), the same
//! `FmuModel` adapter, the same FMU-state codec and the same panic boundary; only the C
//! signatures (`types.rs`, `exports.rs`, `api.rs`), the logger callback (`logging.rs`) and
//! the state table (`state_machine.rs`) are 3.0's. One cdylib exports both ABIs:
//! [`export_fmi2!`](crate::export_fmi2) and [`export_fmi3!`](crate::export_fmi3) for the
//! same model type.

pub mod api;
pub mod exports;
pub mod logging;
pub mod state_machine;
pub mod types;
