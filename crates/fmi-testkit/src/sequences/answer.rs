//! How both call-sequence oracles check the answer of one call: its status, mapped onto the
//! statuses the two standards share ([`Status`]; FMI 2.0.4 §2.1.3, FMI 3.0.2 §2.2.4),
//! against the statuses the oracle admits ([`Expect`]), and the messages the call must have
//! logged under the logging settings in force ([`Logging`]). Each ABI maps its own status
//! type onto [`Status`]; a failed check names the call in the ABI's own words.

use super::logging::Logging;
use proptest::test_runner::TestCaseError;

/// The statuses of FMI 2.0 (`fmi2Status`) and FMI 3.0 (`fmi3Status`) that the oracles
/// admit, and the others.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Status {
    Ok,
    Warning,
    Discard,
    Error,
    /// Fatal, or FMI 2.0's Pending (asynchronous steps): no call of a sequence may return
    /// them (each ABI checks that on its own status).
    Unadmitted,
}

/// An ABI's status type (`fmi2Status`, `fmi3Status`), as the shared checks take it.
pub trait AbiStatus: Copy + Into<Status> {}
impl<T: Copy + Into<Status>> AbiStatus for T {}

/// The result of a shared check: `Err` is the failure of the sequence.
pub type Checked<T = ()> = Result<T, TestCaseError>;

/// The statuses the oracle admits for one call.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Expect {
    /// OK only.
    Ok,
    /// Error only: an illegal call or illegal arguments.
    Error,
    /// OK, or Error where building the model from the values set may fail.
    OkOrError,
    /// A successful initialization or state restore: OK, or Warning when the model
    /// reports its validity warnings.
    Initialized,
    /// [`Expect::Initialized`], or Error where building the model may fail.
    InitializedOrError,
}

impl Expect {
    /// OK when the call is legal (`legal`), else Error.
    pub fn ok_if(legal: bool) -> Expect {
        if legal { Expect::Ok } else { Expect::Error }
    }

    /// The same, and Error too when `may_fail` (a model built from the values set may
    /// refuse them).
    pub fn or_error_if(self, may_fail: bool) -> Expect {
        match (self, may_fail) {
            (Expect::Ok, true) => Expect::OkOrError,
            (Expect::Initialized, true) => Expect::InitializedOrError,
            (e, _) => e,
        }
    }

    /// Whether `s` is one of the statuses admitted.
    pub fn admits(self, s: Status) -> bool {
        use Status::*;
        match self {
            Expect::Ok => s == Ok,
            Expect::Error => s == Error,
            Expect::OkOrError => matches!(s, Ok | Error),
            Expect::Initialized => matches!(s, Ok | Warning),
            Expect::InitializedOrError => matches!(s, Ok | Warning | Error),
        }
    }
}

/// The answer of one call, `S` its ABI's status type: the status, the logging settings in
/// force when it was made, the messages it logged, and the context a failure reports (the
/// call, the oracle's state, the log).
pub struct Answer<'a, S> {
    raw: S,
    logging: Logging,
    logged: &'a dyn Fn(&str) -> bool,
    ctx: &'a dyn Fn(S) -> String,
}

impl<'a, S: AbiStatus> Answer<'a, S> {
    /// The answer `raw` of a call made under `logging`; `logged(text)`: whether the call
    /// logged a message containing `text`; `ctx(raw)`: the context of a failure.
    pub fn new(
        raw: S,
        logging: Logging,
        logged: &'a dyn Fn(&str) -> bool,
        ctx: &'a dyn Fn(S) -> String,
    ) -> Self {
        Answer {
            raw,
            logging,
            logged,
            ctx,
        }
    }

    /// The status, as both standards name it.
    pub fn status(&self) -> Status {
        self.raw.into()
    }

    /// A failure of this call: `what` went wrong.
    pub fn fail(&self, what: &str) -> TestCaseError {
        TestCaseError::fail(format!("{what}: {}", (self.ctx)(self.raw)))
    }

    /// Fails unless `want` admits the status.
    pub fn expect(&self, want: Expect) -> Checked {
        self.expect_because(want, "")
    }

    /// Fails unless `want` admits the status, saying `why` the call must return it.
    pub fn expect_because(&self, want: Expect, why: &str) -> Checked {
        if want.admits(self.status()) {
            Ok(())
        } else if why.is_empty() {
            Err(self.fail(&format!("expected {want:?}")))
        } else {
            Err(self.fail(&format!("{why}, expected {want:?}")))
        }
    }

    /// Fails unless the call logged a message containing `text`, if the error messages
    /// (category logStatusError) are on.
    pub fn error_logged(&self, text: &str) -> Checked {
        self.said(self.logging.error, text)
    }

    /// Fails unless the call logged a message containing `text`, if the discard messages
    /// (category logStatusDiscard) are on.
    pub fn discard_logged(&self, text: &str) -> Checked {
        self.said(self.logging.discard, text)
    }

    fn said(&self, on: bool, text: &str) -> Checked {
        if !on || (self.logged)(text) {
            Ok(())
        } else {
            Err(self.fail(&format!("no message {text:?} logged")))
        }
    }
}
