//! The master's side of the callbacks, for Rust programs that call an FMU through its C
//! ABI (this project's C-ABI tests, fuzzers and benchmarks): a sink that collects the FMU's
//! log messages and the `fmi2CallbackFunctions` that point at it.
//!
//! The FMU's logger is variadic and Rust cannot define a variadic function, so [`logger`]
//! takes the one string the FMU passes after its `"%s"` format as a fixed argument. The
//! x86-64 (System V and Windows) and AArch64 Linux calling conventions pass it the same
//! way. Apple's AArch64 convention puts variadic arguments on the stack: there the logger
//! takes the three unused argument registers x5–x7 as padding, so that the message is its
//! first stack argument, where the caller put it (untested: no Apple machine here).

use std::ffi::{CStr, c_char, c_void};
use std::sync::Mutex;

use super::types::{
    fmi2CallbackFunctions, fmi2ComponentEnvironment, fmi2LoggerFn, fmi2Status, fmi2String,
};

/// One log line: status, category, message.
pub type LogLine = (fmi2Status, String, String);

/// The messages of one instance, in order.
#[derive(Debug, Default)]
pub struct LogSink(pub Mutex<Vec<LogLine>>);

impl LogSink {
    /// Whether a message contains `s`.
    pub fn contains(&self, s: &str) -> bool {
        self.lines().iter().any(|(_, _, m)| m.contains(s))
    }

    /// A copy of the lines so far.
    pub fn lines(&self) -> Vec<LogLine> {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }

    /// The lines as text, for assertion messages.
    pub fn dump(&self) -> String {
        format!("{:?}", self.lines())
    }
}

/// The logger: appends to the [`LogSink`] behind `env` (nothing when `env` is NULL). A
/// format other than `"%s"` is recorded as "BAD FORMAT …" so that a test sees it.
///
/// # Safety
/// `env` is NULL or a `LogSink` that outlives the instance; the strings are NUL-terminated.
#[cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]
pub unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    // SAFETY: the caller's contract above.
    unsafe { record(env, status, category, format, message) }
}

/// The logger of Apple AArch64: `_x5`–`_x7` fill the argument registers the variadic call
/// leaves unused, so that `message` is read from the stack (module docs).
///
/// # Safety
/// As for the logger of the other targets.
#[cfg(all(target_arch = "aarch64", target_vendor = "apple"))]
#[allow(clippy::too_many_arguments)]
pub unsafe extern "C" fn logger(
    env: fmi2ComponentEnvironment,
    _instance: fmi2String,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    _x5: usize,
    _x6: usize,
    _x7: usize,
    message: *const c_char,
) {
    // SAFETY: the caller's contract above.
    unsafe { record(env, status, category, format, message) }
}

/// # Safety
/// As for [`logger`].
unsafe fn record(
    env: fmi2ComponentEnvironment,
    status: fmi2Status,
    category: fmi2String,
    format: fmi2String,
    message: *const c_char,
) {
    if env.is_null() {
        return;
    }
    // SAFETY: the caller's contract above.
    unsafe {
        let sink = &*(env as *const LogSink);
        let text = |p: *const c_char| CStr::from_ptr(p).to_string_lossy().into_owned();
        let format = text(format);
        let message = if format == "%s" {
            text(message)
        } else {
            format!("BAD FORMAT {format}")
        };
        sink.0
            .lock()
            .unwrap_or_else(|e| e.into_inner())
            .push((status, text(category), message));
    }
}

/// The logger's fixed-argument type.
#[cfg(not(all(target_arch = "aarch64", target_vendor = "apple")))]
type FixedLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    *const c_char,
);

/// The logger's fixed-argument type on Apple AArch64.
#[cfg(all(target_arch = "aarch64", target_vendor = "apple"))]
type FixedLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    usize,
    usize,
    usize,
    *const c_char,
);

/// Callbacks whose logger writes to `sink` (discards with `None`); no memory functions.
pub fn callbacks(sink: Option<&LogSink>) -> fmi2CallbackFunctions {
    fmi2CallbackFunctions {
        // SAFETY: the FMU calls the logger with exactly one string after the format, where
        // this target's `FixedLogger` reads it (module docs).
        logger: Some(unsafe { std::mem::transmute::<FixedLogger, fmi2LoggerFn>(logger) }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: sink
            .map_or(std::ptr::null_mut(), |s| s as *const LogSink as *mut c_void),
    }
}
