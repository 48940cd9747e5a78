//! The states an instance can be in ([`Mode`], the union of FMI 2.0's Co-Simulation states
//! and FMI 3.0's) and what a state table says of one function ([`FmiFunction`]): each ABI
//! has its table (`fmi2::state_machine`, `fmi3::state_machine`) over these modes, and the
//! boundary (`boundary.rs`) checks every call against it.

use crate::status::Status;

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
    /// The mode as one byte (its bit's position), for the FMU-state format.
    pub fn to_u8(self) -> u8 {
        (self as u16).trailing_zeros() as u8
    }
    /// The mode of a byte of [`Mode::to_u8`], if it is one.
    pub fn from_u8(b: u8) -> Option<Mode> {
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
    fn state_after_failure(self, status: Status, requested: Option<Mode>) -> Option<Mode>;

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

/// Every mode, in bit order.
pub const ALL_MODES: [Mode; 9] = [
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
