//! The FMI 2.0 state table against the standard.

use fmi_export::fmi2::state_machine::Fmi2Fn;
use fmi_export::mode::{FmiFunction, Mode};

/// FMI 2.0 standard §4.2.4 table: spot checks of the CS state machine.
#[test]
fn state_table_follows_the_standard() {
    assert!(!Fmi2Fn::DoStep.is_allowed_in(Mode::Instantiated));
    assert!(!Fmi2Fn::DoStep.is_allowed_in(Mode::InitializationMode));
    assert!(Fmi2Fn::DoStep.is_allowed_in(Mode::StepComplete));
    assert!(!Fmi2Fn::DoStep.is_allowed_in(Mode::StepFailed));
    assert!(!Fmi2Fn::GetReal.is_allowed_in(Mode::Instantiated));
    assert!(Fmi2Fn::GetReal.is_allowed_in(Mode::Error));
    assert!(Fmi2Fn::SetFMUstate.is_allowed_in(Mode::StepFailed));
    assert!(!Fmi2Fn::Terminate.is_allowed_in(Mode::Terminated));
    assert!(!Fmi2Fn::CancelStep.is_allowed_in(Mode::StepComplete));
    assert!(Fmi2Fn::Reset.is_allowed_in(Mode::Error));
    assert!(!Fmi2Fn::Reset.is_allowed_in(Mode::Fatal));
}
