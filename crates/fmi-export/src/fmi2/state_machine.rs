//! The FMI 2.0 Co-Simulation state machine (standard §4.2.4): in one table, the states in
//! which each function may be called. A call in any other state returns fmi2Error and logs
//! "illegal call sequence".

use crate::mode::{
    CANCELED, COMPLETE, ERROR, FAILED, FATAL, FmiFunction, IN_PROGRESS, INIT, INST, Mode,
    TERMINATED,
};
use crate::status::Status;

/// States in which a model exists or may be queried: every state after instantiation.
const LIVE: u16 = INST | INIT | COMPLETE | IN_PROGRESS | FAILED | CANCELED | TERMINATED;
/// Where fmi2GetXXX is allowed ("error": values for debugging only, as the standard says).
const GETTABLE: u16 = INIT | COMPLETE | FAILED | CANCELED | TERMINATED | ERROR;
/// Where FMU states may be taken and serialized.
const STATEFUL: u16 = INST | INIT | COMPLETE | FAILED | CANCELED | TERMINATED;

/// Every FMI 2.0 CS function that takes an instance, with its allowed-state mask.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fmi2Fn {
    SetDebugLogging,
    FreeInstance,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    GetReal,
    GetInteger,
    GetBoolean,
    GetString,
    SetReal,
    SetInteger,
    SetBoolean,
    SetString,
    GetFMUstate,
    SetFMUstate,
    FreeFMUstate,
    SerializedFMUstateSize,
    SerializeFMUstate,
    DeSerializeFMUstate,
    GetDirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    GetRealStatus,
    GetIntegerStatus,
    GetBooleanStatus,
    GetStringStatus,
}

impl FmiFunction for Fmi2Fn {
    /// The one FMI 2.0 state table.
    fn allowed(self) -> u16 {
        use Fmi2Fn::*;
        match self {
            SetDebugLogging => LIVE | ERROR,
            FreeInstance => LIVE | ERROR | FATAL,
            SetupExperiment | EnterInitializationMode => INST,
            ExitInitializationMode => INIT,
            Terminate => COMPLETE | FAILED,
            Reset => LIVE | ERROR,
            GetReal | GetInteger | GetBoolean | GetString => GETTABLE,
            SetReal | SetInteger | SetBoolean | SetString => INST | INIT | COMPLETE,
            GetFMUstate | SerializedFMUstateSize | SerializeFMUstate => STATEFUL,
            SetFMUstate | DeSerializeFMUstate => STATEFUL | ERROR,
            FreeFMUstate => LIVE | ERROR | FATAL,
            GetDirectionalDerivative => INIT | COMPLETE | FAILED | CANCELED | TERMINATED,
            SetRealInputDerivatives => INST | INIT | COMPLETE,
            GetRealOutputDerivatives => COMPLETE | FAILED | CANCELED | TERMINATED,
            DoStep => COMPLETE,
            CancelStep => IN_PROGRESS,
            GetStatus | GetRealStatus | GetIntegerStatus | GetBooleanStatus | GetStringStatus => {
                COMPLETE | IN_PROGRESS | FAILED | TERMINATED
            }
        }
    }

    /// FMI 2.0: a failure enters the state it asks for (the error state after a panic or
    /// a lost model state, StepFailed after a discarded step); otherwise nothing changes.
    fn state_after_failure(self, _status: Status, requested: Option<Mode>) -> Option<Mode> {
        requested
    }

    fn name(self) -> &'static str {
        use Fmi2Fn::*;
        match self {
            SetDebugLogging => "fmi2SetDebugLogging",
            FreeInstance => "fmi2FreeInstance",
            SetupExperiment => "fmi2SetupExperiment",
            EnterInitializationMode => "fmi2EnterInitializationMode",
            ExitInitializationMode => "fmi2ExitInitializationMode",
            Terminate => "fmi2Terminate",
            Reset => "fmi2Reset",
            GetReal => "fmi2GetReal",
            GetInteger => "fmi2GetInteger",
            GetBoolean => "fmi2GetBoolean",
            GetString => "fmi2GetString",
            SetReal => "fmi2SetReal",
            SetInteger => "fmi2SetInteger",
            SetBoolean => "fmi2SetBoolean",
            SetString => "fmi2SetString",
            GetFMUstate => "fmi2GetFMUstate",
            SetFMUstate => "fmi2SetFMUstate",
            FreeFMUstate => "fmi2FreeFMUstate",
            SerializedFMUstateSize => "fmi2SerializedFMUstateSize",
            SerializeFMUstate => "fmi2SerializeFMUstate",
            DeSerializeFMUstate => "fmi2DeSerializeFMUstate",
            GetDirectionalDerivative => "fmi2GetDirectionalDerivative",
            SetRealInputDerivatives => "fmi2SetRealInputDerivatives",
            GetRealOutputDerivatives => "fmi2GetRealOutputDerivatives",
            DoStep => "fmi2DoStep",
            CancelStep => "fmi2CancelStep",
            GetStatus => "fmi2GetStatus",
            GetRealStatus => "fmi2GetRealStatus",
            GetIntegerStatus => "fmi2GetIntegerStatus",
            GetBooleanStatus => "fmi2GetBooleanStatus",
            GetStringStatus => "fmi2GetStringStatus",
        }
    }
}
