//! The status of a call in the layer both ABIs share: the five outcomes FMI 2.0 and 3.0
//! have in common, in severity order. Each ABI converts it to its own C enum at its
//! boundary (`fmi2::types::fmi2Status`, `fmi3::types::fmi3Status`); FMI 2.0's
//! `fmi2Pending` (asynchronous steps) is never an outcome here.

/// Outcome of a call, ordered by severity (so `max` keeps the worst).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    Fatal,
}
