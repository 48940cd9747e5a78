//! What both call-sequence oracles know about logging: what fmi2SetDebugLogging (FMI 2.0.4
//! §2.1.5) and fmi3SetDebugLogging (FMI 3.0.2 §2.3.1) answer and which messages they
//! switch, and the messages the layer logs when it refuses a call, which a refused call
//! must have logged while their category is on.

use super::answer::Expect;

/// A category the FMU does not declare (the generators draw it with declared ones).
pub const UNKNOWN_CATEGORY: &str = "noSuchCategory";

/// What a call not allowed in the current state logs (FMI 2.0.4 §4.2.4; FMI 3.0.2 §2.3.1).
pub const ILLEGAL_CALL: &str = "illegal call sequence";
/// What ExitInitializationMode logs when the model cannot be built from the values set.
pub const NOT_BUILT: &str = "cannot be built";
/// What DoStep logs when the model refuses a step (its internal step limit).
pub const STEP_REFUSED: &str = "is refused";
/// What DoStep logs when a step fails and is rolled back (Discard).
pub const STEP_FAILED: &str = "failed at t =";
/// What no message may contain: a panic caught at the C boundary.
pub const PANIC: &str = "panic";

/// Whether the error messages (category logStatusError) and the discard messages
/// (logStatusDiscard) are on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Logging {
    pub error: bool,
    pub discard: bool,
}

impl Default for Logging {
    /// Both on, as an instance starts, also with loggingOn = false (the layer's policy:
    /// status messages are logged until SetDebugLogging switches them off).
    fn default() -> Self {
        Logging {
            error: true,
            discard: true,
        }
    }
}

impl Logging {
    /// SetDebugLogging(loggingOn = `on`, the categories `category`, none or one): Error for a
    /// category the FMU does not declare, else OK (FMI 2.0.4 §2.1.5; FMI 3.0.2 §2.3.1:
    /// the categories are those of the modelDescription). No category switches every
    /// category, logStatusError the error messages; the others leave both as they are.
    pub fn set_debug_logging(&mut self, on: bool, category: Option<&str>) -> Expect {
        match category {
            None => (self.error, self.discard) = (on, on),
            Some("logStatusError") => self.error = on,
            _ => {}
        }
        Expect::ok_if(category != Some(UNKNOWN_CATEGORY))
    }
}
