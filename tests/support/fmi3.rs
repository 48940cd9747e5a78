//! Helpers of the rotor FMU's FMI 3.0 C-ABI tests (`tests/fmu/fmi3_abi.rs`,
//! the test kit's generic suites): the test kit's FMI 3.0 table and log sink
//! (`fmi_testkit::fmi3`) and instances of this package's FMU.

#![allow(dead_code, non_snake_case, unused_imports, clippy::type_complexity)]

pub use fmi_export::fmi3::types::*;
pub use helical_gear_rotor::rotor_fmu::variables::*;
pub use std::ffi::{CStr, CString, c_char, c_void};
pub use std::sync::{Arc, Mutex, OnceLock};

pub use fmi3Status::*;

pub use fmi_testkit::fmi3::{Api3, I, Line3, Sink3, Vr, log3};

/// This package's FMU library with its FMI 3.0 table, loaded once.
pub fn api3() -> &'static Api3 {
    fmi_testkit::fmi3::api3(&fmi_testkit::cdylib_file_name("helical_gear_rotor"))
}

pub use fmi_testkit::instance::fmi3::{Args3, Fmu3, StepOut};

/// Whether `s` is the status of a successful initialization (the paper's case has
/// validity warnings: fmi3Warning).
pub use fmi_testkit::instance::fmi3::initialized as initialized3;

/// The instantiation token of this build (the GUID of the 2.0 modelDescription).
pub fn token() -> CString {
    CString::new(GUID).unwrap()
}

/// fmi3InstantiateCoSimulation of this package's FMU with `args` (token `None`: this
/// build's); the instance (maybe NULL) and its sink.
pub fn instantiate3(args: &Args3) -> (I, Arc<Sink3>) {
    fmi_testkit::instance::fmi3::instantiate(&super::target(), args)
}

/// A new instance (default arguments, loggingOn = false).
pub fn new_fmu3() -> Fmu3 {
    Fmu3::new(&super::target())
}

/// A new instance with `args`; panics if it is NULL.
pub fn new_fmu3_with(args: &Args3) -> Fmu3 {
    Fmu3::with(&super::target(), args)
}

/// Every output's value reference (causality="output" of `MODEL_INFO`), in table order.
pub fn outputs3() -> Vec<u32> {
    MODEL_INFO
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}
