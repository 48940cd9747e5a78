//! The FMI 2.0 Co-Simulation ABI: its C types (`types.rs`), the 34 exported symbols
//! ([`export_fmi2!`](crate::export_fmi2), `exports.rs`), the functions behind them
//! (`api.rs`), its state table (`state_machine.rs`) and its variadic logger (`logging.rs`).

pub mod api;
pub mod exports;
pub mod logging;
pub mod state_machine;
pub mod types;
