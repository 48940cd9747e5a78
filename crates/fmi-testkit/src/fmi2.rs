//! The master's side of FMI 2.0, for Rust programs that call an FMU through its C ABI
//! (the C-ABI tests, fuzzers and benchmarks): the table of the 34 `fmi2*` functions
//! ([`Api`], resolved by name as an importer does), a sink that collects the FMU's log
//! messages and the `fmi2CallbackFunctions` that point at it.
//!
//! The FMU's logger is variadic and Rust cannot define a variadic function, so [`logger`]
//! takes the one string the FMU passes after its `"%s"` format as a fixed argument. The
//! x86-64 (System V and Windows) and AArch64 Linux calling conventions pass it the same
//! way. Apple's AArch64 convention puts variadic arguments on the stack: there the logger
//! takes the three unused argument registers x5–x7 as padding, so that the message is its
//! first stack argument, where the caller put it (untested: no Apple machine here).

use fmi_export::fmi2::types::*;
use std::ffi::{CStr, c_char, c_void};
use std::sync::Mutex;

/// An instance handle.
pub type C = fmi2Component;
/// A value-reference array argument.
pub type Vr = *const fmi2ValueReference;

crate::fmu_api!(Api {
    fmi2GetTypesPlatform: unsafe extern "C" fn() -> fmi2String,
    fmi2GetVersion: unsafe extern "C" fn() -> fmi2String,
    fmi2SetDebugLogging: unsafe extern "C" fn(C, fmi2Boolean, usize, *const fmi2String) -> fmi2Status,
    fmi2Instantiate: unsafe extern "C" fn(fmi2String, fmi2Type, fmi2String, fmi2String, *const fmi2CallbackFunctions, fmi2Boolean, fmi2Boolean) -> C,
    fmi2FreeInstance: unsafe extern "C" fn(C),
    fmi2SetupExperiment: unsafe extern "C" fn(C, fmi2Boolean, f64, f64, fmi2Boolean, f64) -> fmi2Status,
    fmi2EnterInitializationMode: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2ExitInitializationMode: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2Terminate: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2Reset: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2GetReal: unsafe extern "C" fn(C, Vr, usize, *mut f64) -> fmi2Status,
    fmi2GetInteger: unsafe extern "C" fn(C, Vr, usize, *mut i32) -> fmi2Status,
    fmi2GetBoolean: unsafe extern "C" fn(C, Vr, usize, *mut i32) -> fmi2Status,
    fmi2GetString: unsafe extern "C" fn(C, Vr, usize, *mut fmi2String) -> fmi2Status,
    fmi2SetReal: unsafe extern "C" fn(C, Vr, usize, *const f64) -> fmi2Status,
    fmi2SetInteger: unsafe extern "C" fn(C, Vr, usize, *const i32) -> fmi2Status,
    fmi2SetBoolean: unsafe extern "C" fn(C, Vr, usize, *const i32) -> fmi2Status,
    fmi2SetString: unsafe extern "C" fn(C, Vr, usize, *const fmi2String) -> fmi2Status,
    fmi2GetFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SetFMUstate: unsafe extern "C" fn(C, fmi2FMUstate) -> fmi2Status,
    fmi2FreeFMUstate: unsafe extern "C" fn(C, *mut fmi2FMUstate) -> fmi2Status,
    fmi2SerializedFMUstateSize: unsafe extern "C" fn(C, fmi2FMUstate, *mut usize) -> fmi2Status,
    fmi2SerializeFMUstate: unsafe extern "C" fn(C, fmi2FMUstate, *mut fmi2Byte, usize) -> fmi2Status,
    fmi2DeSerializeFMUstate: unsafe extern "C" fn(C, *const fmi2Byte, usize, *mut fmi2FMUstate) -> fmi2Status,
    fmi2GetDirectionalDerivative: unsafe extern "C" fn(C, Vr, usize, Vr, usize, *const f64, *mut f64) -> fmi2Status,
    fmi2SetRealInputDerivatives: unsafe extern "C" fn(C, Vr, usize, *const i32, *const f64) -> fmi2Status,
    fmi2GetRealOutputDerivatives: unsafe extern "C" fn(C, Vr, usize, *const i32, *mut f64) -> fmi2Status,
    fmi2DoStep: unsafe extern "C" fn(C, f64, f64, fmi2Boolean) -> fmi2Status,
    fmi2CancelStep: unsafe extern "C" fn(C) -> fmi2Status,
    fmi2GetStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2Status) -> fmi2Status,
    fmi2GetRealStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut f64) -> fmi2Status,
    fmi2GetIntegerStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut i32) -> fmi2Status,
    fmi2GetBooleanStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut i32) -> fmi2Status,
    fmi2GetStringStatus: unsafe extern "C" fn(C, fmi2StatusKind, *mut fmi2String) -> fmi2Status,
});

/// The FMI 2.0 table of the FMU library `file` next to the test binary (the cdylib's file
/// name, [`crate::library::cdylib_file_name`]), loaded once per process.
pub fn api(file: &str) -> &'static Api {
    // SAFETY: an FMU library exports the fmi2 functions with the standard's signatures.
    crate::library::load_once(file, |lib| unsafe { Api::load(lib) })
}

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
