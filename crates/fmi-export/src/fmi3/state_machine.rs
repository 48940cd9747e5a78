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

use crate::mode::{COMPLETE, FmiFunction, INIT, INST, Mode, TERMINATED};
use crate::status::Status;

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

    fn state_after_failure(self, status: Status, _requested: Option<Mode>) -> Option<Mode> {
        match status {
            Status::Fatal => Some(Mode::Fatal),
            Status::Error => Some(Mode::Terminated),
            Status::Ok | Status::Warning | Status::Discard => None,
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
