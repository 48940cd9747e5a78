//! The master's side of FMI 3.0: the table of the 75 `fmi3*` functions of
//! `fmi3Functions.h` (FMI 3.0.2) resolved by name as an importer does ([`Api3`]), and a
//! per-instance log sink for the (non-variadic) `fmi3LogMessageCallback` ([`log3`]).

use fmi_export::fmi3::types::*;
use std::ffi::CStr;
use std::sync::Mutex;

pub type I = fmi3Instance;
pub type Vr = *const fmi3ValueReference;
type Env = fmi3InstanceEnvironment;

// The signatures of fmi3FunctionTypes.h (v3.0.2); fmi3Boolean and fmi3Clock are C `bool`
// (one byte), `size_t` is usize.
crate::fmu_api!(Api3 {
    fmi3GetVersion: unsafe extern "C" fn() -> fmi3String,
    fmi3SetDebugLogging: unsafe extern "C" fn(I, fmi3Boolean, usize, *const fmi3String) -> fmi3Status,
    fmi3InstantiateModelExchange: unsafe extern "C" fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, Env, fmi3LogMessageCallback) -> I,
    fmi3InstantiateCoSimulation: unsafe extern "C" fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, Vr, usize, Env, fmi3LogMessageCallback, fmi3IntermediateUpdateCallback) -> I,
    fmi3InstantiateScheduledExecution: unsafe extern "C" fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, Env, fmi3LogMessageCallback, fmi3ClockUpdateCallback, fmi3PreemptionCallback, fmi3PreemptionCallback) -> I,
    fmi3FreeInstance: unsafe extern "C" fn(I),
    fmi3EnterInitializationMode: unsafe extern "C" fn(I, fmi3Boolean, f64, f64, fmi3Boolean, f64) -> fmi3Status,
    fmi3ExitInitializationMode: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3EnterEventMode: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3Terminate: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3Reset: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3GetFloat32: unsafe extern "C" fn(I, Vr, usize, *mut f32, usize) -> fmi3Status,
    fmi3GetFloat64: unsafe extern "C" fn(I, Vr, usize, *mut f64, usize) -> fmi3Status,
    fmi3GetInt8: unsafe extern "C" fn(I, Vr, usize, *mut i8, usize) -> fmi3Status,
    fmi3GetUInt8: unsafe extern "C" fn(I, Vr, usize, *mut u8, usize) -> fmi3Status,
    fmi3GetInt16: unsafe extern "C" fn(I, Vr, usize, *mut i16, usize) -> fmi3Status,
    fmi3GetUInt16: unsafe extern "C" fn(I, Vr, usize, *mut u16, usize) -> fmi3Status,
    fmi3GetInt32: unsafe extern "C" fn(I, Vr, usize, *mut i32, usize) -> fmi3Status,
    fmi3GetUInt32: unsafe extern "C" fn(I, Vr, usize, *mut u32, usize) -> fmi3Status,
    fmi3GetInt64: unsafe extern "C" fn(I, Vr, usize, *mut i64, usize) -> fmi3Status,
    fmi3GetUInt64: unsafe extern "C" fn(I, Vr, usize, *mut u64, usize) -> fmi3Status,
    fmi3GetBoolean: unsafe extern "C" fn(I, Vr, usize, *mut fmi3Boolean, usize) -> fmi3Status,
    fmi3GetString: unsafe extern "C" fn(I, Vr, usize, *mut fmi3String, usize) -> fmi3Status,
    fmi3GetBinary: unsafe extern "C" fn(I, Vr, usize, *mut usize, *mut fmi3Binary, usize) -> fmi3Status,
    fmi3GetClock: unsafe extern "C" fn(I, Vr, usize, *mut fmi3Clock) -> fmi3Status,
    fmi3SetFloat32: unsafe extern "C" fn(I, Vr, usize, *const f32, usize) -> fmi3Status,
    fmi3SetFloat64: unsafe extern "C" fn(I, Vr, usize, *const f64, usize) -> fmi3Status,
    fmi3SetInt8: unsafe extern "C" fn(I, Vr, usize, *const i8, usize) -> fmi3Status,
    fmi3SetUInt8: unsafe extern "C" fn(I, Vr, usize, *const u8, usize) -> fmi3Status,
    fmi3SetInt16: unsafe extern "C" fn(I, Vr, usize, *const i16, usize) -> fmi3Status,
    fmi3SetUInt16: unsafe extern "C" fn(I, Vr, usize, *const u16, usize) -> fmi3Status,
    fmi3SetInt32: unsafe extern "C" fn(I, Vr, usize, *const i32, usize) -> fmi3Status,
    fmi3SetUInt32: unsafe extern "C" fn(I, Vr, usize, *const u32, usize) -> fmi3Status,
    fmi3SetInt64: unsafe extern "C" fn(I, Vr, usize, *const i64, usize) -> fmi3Status,
    fmi3SetUInt64: unsafe extern "C" fn(I, Vr, usize, *const u64, usize) -> fmi3Status,
    fmi3SetBoolean: unsafe extern "C" fn(I, Vr, usize, *const fmi3Boolean, usize) -> fmi3Status,
    fmi3SetString: unsafe extern "C" fn(I, Vr, usize, *const fmi3String, usize) -> fmi3Status,
    fmi3SetBinary: unsafe extern "C" fn(I, Vr, usize, *const usize, *const fmi3Binary, usize) -> fmi3Status,
    fmi3SetClock: unsafe extern "C" fn(I, Vr, usize, *const fmi3Clock) -> fmi3Status,
    fmi3GetNumberOfVariableDependencies: unsafe extern "C" fn(I, fmi3ValueReference, *mut usize) -> fmi3Status,
    fmi3GetVariableDependencies: unsafe extern "C" fn(I, fmi3ValueReference, *mut usize, *mut fmi3ValueReference, *mut usize, *mut fmi3DependencyKind, usize) -> fmi3Status,
    fmi3GetFMUState: unsafe extern "C" fn(I, *mut fmi3FMUState) -> fmi3Status,
    fmi3SetFMUState: unsafe extern "C" fn(I, fmi3FMUState) -> fmi3Status,
    fmi3FreeFMUState: unsafe extern "C" fn(I, *mut fmi3FMUState) -> fmi3Status,
    fmi3SerializedFMUStateSize: unsafe extern "C" fn(I, fmi3FMUState, *mut usize) -> fmi3Status,
    fmi3SerializeFMUState: unsafe extern "C" fn(I, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status,
    fmi3DeserializeFMUState: unsafe extern "C" fn(I, *const fmi3Byte, usize, *mut fmi3FMUState) -> fmi3Status,
    fmi3GetDirectionalDerivative: unsafe extern "C" fn(I, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize) -> fmi3Status,
    fmi3GetAdjointDerivative: unsafe extern "C" fn(I, Vr, usize, Vr, usize, *const f64, usize, *mut f64, usize) -> fmi3Status,
    fmi3EnterConfigurationMode: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3ExitConfigurationMode: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3GetIntervalDecimal: unsafe extern "C" fn(I, Vr, usize, *mut f64, *mut fmi3IntervalQualifier) -> fmi3Status,
    fmi3GetIntervalFraction: unsafe extern "C" fn(I, Vr, usize, *mut u64, *mut u64, *mut fmi3IntervalQualifier) -> fmi3Status,
    fmi3GetShiftDecimal: unsafe extern "C" fn(I, Vr, usize, *mut f64) -> fmi3Status,
    fmi3GetShiftFraction: unsafe extern "C" fn(I, Vr, usize, *mut u64, *mut u64) -> fmi3Status,
    fmi3SetIntervalDecimal: unsafe extern "C" fn(I, Vr, usize, *const f64) -> fmi3Status,
    fmi3SetIntervalFraction: unsafe extern "C" fn(I, Vr, usize, *const u64, *const u64) -> fmi3Status,
    fmi3SetShiftDecimal: unsafe extern "C" fn(I, Vr, usize, *const f64) -> fmi3Status,
    fmi3SetShiftFraction: unsafe extern "C" fn(I, Vr, usize, *const u64, *const u64) -> fmi3Status,
    fmi3EvaluateDiscreteStates: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3UpdateDiscreteStates: unsafe extern "C" fn(I, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut f64) -> fmi3Status,
    fmi3EnterContinuousTimeMode: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3CompletedIntegratorStep: unsafe extern "C" fn(I, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean) -> fmi3Status,
    fmi3SetTime: unsafe extern "C" fn(I, f64) -> fmi3Status,
    fmi3SetContinuousStates: unsafe extern "C" fn(I, *const f64, usize) -> fmi3Status,
    fmi3GetContinuousStateDerivatives: unsafe extern "C" fn(I, *mut f64, usize) -> fmi3Status,
    fmi3GetEventIndicators: unsafe extern "C" fn(I, *mut f64, usize) -> fmi3Status,
    fmi3GetContinuousStates: unsafe extern "C" fn(I, *mut f64, usize) -> fmi3Status,
    fmi3GetNominalsOfContinuousStates: unsafe extern "C" fn(I, *mut f64, usize) -> fmi3Status,
    fmi3GetNumberOfEventIndicators: unsafe extern "C" fn(I, *mut usize) -> fmi3Status,
    fmi3GetNumberOfContinuousStates: unsafe extern "C" fn(I, *mut usize) -> fmi3Status,
    fmi3EnterStepMode: unsafe extern "C" fn(I) -> fmi3Status,
    fmi3GetOutputDerivatives: unsafe extern "C" fn(I, Vr, usize, *const i32, *mut f64, usize) -> fmi3Status,
    fmi3DoStep: unsafe extern "C" fn(I, f64, f64, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut f64) -> fmi3Status,
    fmi3ActivateModelPartition: unsafe extern "C" fn(I, fmi3ValueReference, f64) -> fmi3Status,
});

/// The FMI 3.0 table of the FMU library `file` next to the test binary, loaded once per
/// process.
pub fn api3(file: &str) -> &'static Api3 {
    // SAFETY: an FMU library exports the fmi3 functions with the standard's signatures.
    crate::library::load_once(file, |lib| unsafe { Api3::load(lib) })
}

/// One logged line: status, category (`None` for a NULL category), message.
pub type Line3 = (fmi3Status, Option<String>, String);

/// The lines one instance logged (its `instanceEnvironment`).
#[derive(Default)]
pub struct Sink3(pub Mutex<Vec<Line3>>);

impl Sink3 {
    pub fn lines(&self) -> Vec<Line3> {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).clone()
    }
    /// How many lines were logged.
    pub fn len(&self) -> usize {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).len()
    }
    /// Whether nothing was logged.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
    /// Whether a message contains `s`.
    pub fn contains(&self, s: &str) -> bool {
        self.lines().iter().any(|(_, _, m)| m.contains(s))
    }
    /// Whether a message from line `from` on contains `s`.
    pub fn contains_since(&self, from: usize, s: &str) -> bool {
        self.lines()[from..].iter().any(|(_, _, m)| m.contains(s))
    }
    /// The lines as text, for assertion messages.
    pub fn dump(&self) -> String {
        format!("{:?}", self.lines())
    }
}

/// The `fmi3LogMessageCallback`: appends to the [`Sink3`] behind `env` (nothing for NULL).
///
/// # Safety
/// `env` is NULL or a `Sink3` that outlives the instance; the strings are NULL or
/// NUL-terminated.
pub unsafe extern "C" fn log3(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    if env.is_null() {
        return;
    }
    let text = |p: fmi3String| {
        // SAFETY: non-null and NUL-terminated (the caller's contract).
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    // SAFETY: the caller's contract above.
    let sink = unsafe { &*(env as *const Sink3) };
    sink.0.lock().unwrap_or_else(|e| e.into_inner()).push((
        status,
        text(category),
        text(message).unwrap_or_else(|| "<NULL message>".into()),
    ));
}
