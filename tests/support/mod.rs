//! Helpers of the rotor FMU's C-ABI tests, shared by the test binaries that drive the FMU
//! (`tests/physics`, `tests/fmu`, `tests/sequences`, each including this module): the test
//! kit's FMI 2.0 loader (`fmi_testkit::fmi2`) plus instances of this package's FMU, and in
//! [`fmi3`] the same for FMI 3.0.

#![allow(dead_code, unused_imports)]

pub mod fmi3;

pub use fmi_export::fmi2::types::*;
pub use fmi_testkit::fmi2::{Api, C, LogSink as Sink, Vr};
pub use helical_gear_rotor::rotor_fmu::variables::*;
pub use std::ffi::{CStr, CString, c_char, c_void};
pub use std::sync::{Arc, Mutex, OnceLock};

/// What fmi2ExitInitializationMode returns for the paper's case: fmi2Warning, after the
/// two validity warnings (the static load moves the gear centres apart beyond the working
/// depth; the static rotation leaves the small-angle range; docs/model.md#validity-warnings).
pub const PAPER_INIT: fmi2Status = fmi2Warning;

/// Whether `s` is the status of a successful initialization (with or without validity
/// warnings).
pub use fmi_testkit::instance::fmi2::initialized;

/// This package's FMU library, loaded once.
pub fn api() -> &'static Api {
    fmi_testkit::fmi2::api(&fmi_testkit::cdylib_file_name("helical_gear_rotor"))
}

/// The gear displacements, the outputs whose first derivative (their velocity) the rotor
/// provides, in value-reference order.
pub static GEAR_DISPLACEMENTS: [u32; 12] = {
    let mut vrs = [0; 12];
    let mut i = 0;
    while i < 12 {
        vrs[i] = VR_GEAR1_X + i as u32;
        i += 1;
    }
    vrs
};

/// The rotor FMU as the test kit's generic suites see it: steps of 0.1 ms, the inputs at
/// their start values, 2 elements per shaft for a cheap model (call sequences, leak
/// cycles), the gear displacements' first derivatives.
pub fn target() -> fmi_testkit::Target {
    fmi_testkit::Target {
        library: fmi_testkit::cdylib_file_name("helical_gear_rotor"),
        info: &MODEL_INFO,
        step: 1e-4,
        inputs: &[],
        cheap: &[(VR_SHAFT_ELEMENTS, Start::Integer(2))],
        derivative_outputs: &GEAR_DISPLACEMENTS,
    }
}

/// Callbacks that log into `sink`.
pub fn callbacks(sink: &Arc<Sink>) -> fmi2CallbackFunctions {
    fmi_testkit::fmi2::callbacks(Some(sink))
}

pub use fmi2Status::*;

/// An instance of this package's FMU with its log sink, freed on drop: the test kit's.
pub type Fmu = fmi_testkit::instance::fmi2::Fmu2;

/// fmi2Instantiate of this package's FMU; the instance (maybe NULL) and its sink.
pub fn instantiate_with(
    ty: fmi2Type,
    guid: &str,
    resources: Option<&str>,
    logging_on: bool,
) -> (C, Arc<Sink>) {
    fmi_testkit::instance::fmi2::instantiate(&target(), ty, guid, resources, logging_on)
}

/// A Co-Simulation instance with this build's GUID, no resources, loggingOn = false.
pub fn new_fmu() -> Fmu {
    Fmu::new(&target())
}

/// Every output's value reference, in modelDescription order.
pub fn outputs() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}

/// Runs `n` steps of `h` from `t0` with a deterministic torque signal; returns the
/// outputs after each step as bit patterns.
pub fn run(f: &Fmu, t0: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
    let outs = outputs();
    let mut rows = Vec::new();
    for i in 0..n {
        let t = t0 + h * i as f64;
        assert_eq!(
            f.set(VR_INPUT_TORQUE, 126.0 + 20.0 * (200.0 * t).sin()),
            fmi2OK
        );
        assert_eq!(f.step(t, h), fmi2OK, "{}", f.sink.dump());
        rows.push(f.get(&outs).unwrap().iter().map(|x| x.to_bits()).collect());
    }
    rows
}
