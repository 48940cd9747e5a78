//! The DC motor FMU's tests, one binary: its physics against closed forms (`physics`), the
//! adapter in-process (`adapter`), the cdylib through its C ABI as a master drives it
//! (`abi`), and the test kit's generic suites against it (`conformance_fmi2`,
//! `conformance_fmi3`, `sequences_fmi2`, `sequences_fmi3`).

mod abi;
mod adapter;
mod physics;

use dc_motor_pi::variables::*;

/// The motor as the test kit's generic suites see it: steps of 0.1 ms with a 3,000 rpm
/// set-point against 5 N·m, so that the motor moves; no output derivatives.
fn target() -> fmi_testkit::Target {
    fmi_testkit::Target {
        library: fmi_testkit::cdylib_file_name("dc_motor_pi"),
        info: &MODEL_INFO,
        step: 1e-4,
        inputs: &[(VR_SPEED_SETPOINT, 3000.0), (VR_LOAD_TORQUE, 5.0)],
        cheap: &[],
        derivative_outputs: &[],
    }
}

fmi_testkit::conformance_tests!(fmi2, crate::target);
fmi_testkit::conformance_tests!(fmi3, crate::target);
// Small counts: the motor's steps are cheap, its sequences a fraction of the rotor's.
fmi_testkit::sequence_tests!(fmi2, crate::target, 300);
fmi_testkit::sequence_tests!(fmi3, crate::target, 300);
