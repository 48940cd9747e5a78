//! The tests of the FMI export runtime, one binary: the generic FMI 2.0 functions with a
//! test model (`fmi2_api`), the state tables against the standards, the FMU-state format
//! and its codec, the logger, resource URIs. Each file one concept.

mod bytes;
mod fmi2_api;
mod fmi2_state_table;
mod fmi3_state_table;
mod logging;
mod mode;
mod model;
mod snapshot;
mod uri;
