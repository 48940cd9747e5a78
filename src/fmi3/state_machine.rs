//! The FMI 3.0 Co-Simulation state machine (standard 3.0.2, §2.3 common states and §4.2
//! Co-Simulation), on the layer's [`Mode`]s: Instantiated, InitializationMode,
//! StepComplete (3.0's Step Mode) and Terminated. This FMU has no Event Mode
//! (`hasEventMode="false"`, `eventModeUsed` is refused), no Configuration Mode (no
//! structural parameters), no clocks and no intermediate update, so those states are
//! never entered; the functions that would need them are allowed wherever the instance
//! exists and refuse in their body, with a message saying why.
//!
//! Unlike FMI 2.0, every call that returns fmi3Error leaves the instance in Terminated
//! (§2.3.1, super state FMU State Settable), where fmi3Get*, the FMU-state functions,
//! fmi3Reset and fmi3FreeInstance remain allowed; a discarded step leaves it where it
//! was (§2.2.4: "the FMU is in the same state as before the call").

use crate::fmi::state_machine::{COMPLETE, FmiFunction, INIT, INST, Mode, TERMINATED};
use crate::fmi::types::fmi2Status;

/// Every state an instance can be in (super state FMU State Settable).
const SETTABLE: u16 = INST | INIT | COMPLETE | TERMINATED;

/// Every FMI 3.0 function that takes an instance (fmi3FreeInstance is logged only).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi3Fn {
    SetDebugLogging,
    FreeInstance,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    /// Every fmi3Get{VariableType} but Clock.
    Get(&'static str),
    /// Every fmi3Set{VariableType} but Clock.
    Set(&'static str),
    GetFMUState,
    SetFMUState,
    FreeFMUState,
    SerializedFMUStateSize,
    SerializeFMUState,
    DeserializeFMUState,
    GetOutputDerivatives,
    DoStep,
    /// A function this FMU does not provide (Event Mode, Configuration Mode, clocks,
    /// derivatives, dependencies, Model Exchange, Scheduled Execution): its C name.
    Unsupported(&'static str),
}

impl FmiFunction for Fmi3Fn {
    fn allowed(self) -> u16 {
        use Fmi3Fn::*;
        match self {
            SetDebugLogging | Reset | FreeInstance => SETTABLE,
            EnterInitializationMode => INST,
            ExitInitializationMode => INIT,
            Terminate | DoStep => COMPLETE,
            // §2.3.2: start values in Instantiated; §4.2.1: any variable in Step Mode.
            Get(_) => INST | INIT | COMPLETE | TERMINATED,
            // Instantiated and Initialization Mode: start values and parameters; Step
            // Mode: inputs (and tunable parameters, which this FMU does not have).
            Set(_) => INST | INIT | COMPLETE,
            GetFMUState
            | SetFMUState
            | FreeFMUState
            | SerializedFMUStateSize
            | SerializeFMUState
            | DeserializeFMUState => SETTABLE,
            GetOutputDerivatives => COMPLETE | TERMINATED,
            Unsupported(_) => SETTABLE,
        }
    }

    fn state_after_failure(self, status: fmi2Status, _requested: Option<Mode>) -> Option<Mode> {
        match status {
            fmi2Status::fmi2Fatal => Some(Mode::Fatal),
            fmi2Status::fmi2Error | fmi2Status::fmi2Pending => Some(Mode::Terminated),
            _ => None,
        }
    }

    /// Step Mode is the layer's StepComplete.
    fn state_name(self, mode: Mode) -> String {
        match mode {
            Mode::StepComplete => "StepMode".to_owned(),
            m => format!("{m:?}"),
        }
    }

    fn name(self) -> &'static str {
        use Fmi3Fn::*;
        match self {
            SetDebugLogging => "fmi3SetDebugLogging",
            FreeInstance => "fmi3FreeInstance",
            EnterInitializationMode => "fmi3EnterInitializationMode",
            ExitInitializationMode => "fmi3ExitInitializationMode",
            Terminate => "fmi3Terminate",
            Reset => "fmi3Reset",
            Get(name) | Set(name) | Unsupported(name) => name,
            GetFMUState => "fmi3GetFMUState",
            SetFMUState => "fmi3SetFMUState",
            FreeFMUState => "fmi3FreeFMUState",
            SerializedFMUStateSize => "fmi3SerializedFMUStateSize",
            SerializeFMUState => "fmi3SerializeFMUState",
            DeserializeFMUState => "fmi3DeserializeFMUState",
            GetOutputDerivatives => "fmi3GetOutputDerivatives",
            DoStep => "fmi3DoStep",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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
            f.state_after_failure(fmi2Status::fmi2Error, None),
            Some(Mode::Terminated)
        );
        assert_eq!(
            f.state_after_failure(fmi2Status::fmi2Error, Some(Mode::Error)),
            Some(Mode::Terminated)
        );
        assert_eq!(
            f.state_after_failure(fmi2Status::fmi2Discard, Some(Mode::StepFailed)),
            None
        );
    }
}
