//! The FMI 2.0 Co-Simulation state machine (standard §4.2.4): the states an instance can
//! be in and, in one table, the states in which each function may be called. A call in
//! any other state returns fmi2Error and logs "illegal call sequence". The FMI 3.0 table
//! (`crate::fmi3::state_machine`) uses the same [`Mode`]s through [`FmiFunction`].

use super::types::fmi2Status;

/// Instance states (bit flags, so a function's allowed states are one mask).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[repr(u16)]
pub enum Mode {
    Instantiated = 1 << 0,
    InitializationMode = 1 << 1,
    StepComplete = 1 << 2,
    /// Only reachable by asynchronous steps, which this FMU does not do.
    StepInProgress = 1 << 3,
    StepFailed = 1 << 4,
    /// Only reachable by fmi2CancelStep of an asynchronous step: never entered.
    StepCanceled = 1 << 5,
    Terminated = 1 << 6,
    Error = 1 << 7,
    Fatal = 1 << 8,
}

impl Mode {
    pub const fn bit(self) -> u16 {
        self as u16
    }
    pub(crate) fn to_u8(self) -> u8 {
        (self as u16).trailing_zeros() as u8
    }
    pub(crate) fn from_u8(b: u8) -> Option<Mode> {
        ALL_MODES.iter().copied().find(|m| m.to_u8() == b)
    }
}

/// One function of an ABI's state table: what the boundary needs to check a call, log it,
/// and put the instance in the state the standard prescribes after a failure.
pub trait FmiFunction: Copy {
    /// The C name, for log lines.
    fn name(self) -> &'static str;
    /// The mask of [`Mode`] bits in which the call is allowed.
    fn allowed(self) -> u16;
    /// The state the instance enters when the call fails with `status` (error or worse;
    /// discard for a failed step), given the state the failure itself asks for
    /// (`FmiError::enter`, or [`Mode::Error`] after a panic); `None`: stay.
    fn state_after_failure(self, status: fmi2Status, requested: Option<Mode>) -> Option<Mode>;

    fn is_allowed_in(self, mode: Mode) -> bool {
        self.allowed() & mode.bit() != 0
    }
    /// The standard's name of a state, for messages.
    fn state_name(self, mode: Mode) -> String {
        format!("{mode:?}")
    }
    /// Names of the states the call is allowed in, for the "illegal call sequence" message.
    fn allowed_names(self) -> String {
        let mask = self.allowed();
        let names: Vec<String> = ALL_MODES
            .iter()
            .filter(|m| mask & m.bit() != 0)
            .map(|&m| self.state_name(m))
            .collect();
        names.join(", ")
    }
}

pub(crate) const ALL_MODES: [Mode; 9] = [
    Mode::Instantiated,
    Mode::InitializationMode,
    Mode::StepComplete,
    Mode::StepInProgress,
    Mode::StepFailed,
    Mode::StepCanceled,
    Mode::Terminated,
    Mode::Error,
    Mode::Fatal,
];

use Mode::*;

pub const INST: u16 = Instantiated.bit();
pub const INIT: u16 = InitializationMode.bit();
pub const COMPLETE: u16 = StepComplete.bit();
pub const IN_PROGRESS: u16 = StepInProgress.bit();
pub const FAILED: u16 = StepFailed.bit();
pub const CANCELED: u16 = StepCanceled.bit();
pub const TERMINATED: u16 = Terminated.bit();
pub const ERROR: u16 = Error.bit();
pub const FATAL: u16 = Fatal.bit();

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
    fn state_after_failure(self, _status: fmi2Status, requested: Option<Mode>) -> Option<Mode> {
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mode_byte_round_trip() {
        for m in ALL_MODES {
            assert_eq!(Mode::from_u8(m.to_u8()), Some(m));
        }
        assert_eq!(Mode::from_u8(200), None);
    }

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
}
