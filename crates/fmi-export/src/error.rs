//! A failed FMI call, and the one place that says what it becomes: a status to return, a
//! message for the master's logger and, for failures that leave the instance unusable, the
//! state it enters (`boundary.rs` applies it).

use crate::mode::Mode;
use crate::status::Status;

/// A failed call: the status to return, the message to log and, for failures that leave
/// the instance unusable, the state it enters. Calls rejected before they changed
/// anything (bad arguments, illegal sequence) leave the state as it was.
#[derive(Debug)]
pub struct FmiError {
    pub status: Status,
    pub message: String,
    pub enter: Option<Mode>,
}

impl FmiError {
    pub fn error(message: impl Into<String>) -> Self {
        Self {
            status: Status::Error,
            message: message.into(),
            enter: None,
        }
    }
    pub fn discard(message: impl Into<String>) -> Self {
        Self {
            status: Status::Discard,
            message: message.into(),
            enter: None,
        }
    }
    /// The instance cannot continue: enter the FMI error state.
    pub fn into_error_state(mut self) -> Self {
        self.enter = Some(Mode::Error);
        self
    }
}

/// A call's outcome: the status of a success (OK, or Warning after logged warnings) or
/// the failure.
pub type FmiResult = Result<Status, FmiError>;
