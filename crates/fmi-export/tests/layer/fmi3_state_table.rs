//! The FMI 3.0 state table against the standard.

use fmi_export::fmi3::state_machine::Fmi3Fn;
use fmi_export::mode::{FmiFunction, Mode};
use fmi_export::status::Status;

/// Spot checks against the standard's state descriptions (§2.3, §4.2.1).
#[test]
fn state_table_follows_the_standard() {
    use Mode::*;
    assert!(Fmi3Fn::DoStep.is_allowed_in(StepComplete));
    assert!(!Fmi3Fn::DoStep.is_allowed_in(InitializationMode));
    assert!(!Fmi3Fn::DoStep.is_allowed_in(Terminated));
    assert!(Fmi3Fn::Get("fmi3GetFloat64").is_allowed_in(Instantiated));
    assert!(!Fmi3Fn::Set("fmi3SetFloat64").is_allowed_in(Terminated));
    assert!(!Fmi3Fn::Terminate.is_allowed_in(InitializationMode));
    assert!(!Fmi3Fn::Terminate.is_allowed_in(Terminated));
    assert!(Fmi3Fn::SetFMUState.is_allowed_in(Terminated));
    assert!(Fmi3Fn::Reset.is_allowed_in(Terminated));
    assert!(!Fmi3Fn::GetOutputDerivatives.is_allowed_in(InitializationMode));
}

#[test]
fn an_error_terminates_a_discard_does_not() {
    let f = Fmi3Fn::DoStep;
    assert_eq!(
        f.state_after_failure(Status::Error, None),
        Some(Mode::Terminated)
    );
    assert_eq!(
        f.state_after_failure(Status::Error, Some(Mode::Error)),
        Some(Mode::Terminated)
    );
    assert_eq!(
        f.state_after_failure(Status::Discard, Some(Mode::StepFailed)),
        None
    );
}
