//! Helpers of the rotor FMU's FMI 3.0 C-ABI tests (`tests/fmi3_abi.rs`,
//! `tests/fmi3_call_sequences.rs`): the cdylib's 75 `fmi3*` symbols (every function of
//! `fmi3Functions.h`, FMI 3.0.2) resolved with dlopen/dlsym as an importer does, a
//! per-instance log sink for the (non-variadic) `fmi3LogMessageCallback`, and instances
//! of this package's FMU. The symbol table and the dlopen are `tests/abi_support`'s, the
//! FMI 2.0 loader's. Not a test target itself (a subdirectory).

#![allow(dead_code, non_snake_case, unused_imports, clippy::type_complexity)]

/// The FMI 2.0 helpers (`tests/support`, with the shared loader `tests/abi_support`), for
/// the tests that compare the two interfaces of the library.
#[path = "../support/mod.rs"]
#[macro_use]
pub mod support;
use support::open_library;
pub use support::{seeded_runner, sequence_count};

pub use helical_gear_rotor::fmi3::types::*;
pub use helical_gear_rotor::rotor_fmu::variables::*;
pub use std::ffi::{CStr, CString, c_char, c_void};
pub use std::sync::{Arc, Mutex, OnceLock};

pub use fmi3Status::*;

pub type I = fmi3Instance;
pub type Vr = *const fmi3ValueReference;
type Env = fmi3InstanceEnvironment;

// The signatures of fmi3FunctionTypes.h (v3.0.2); fmi3Boolean and fmi3Clock are C `bool`
// (one byte), `size_t` is usize.
fmu_api!(Api3 {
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

/// This package's FMU library with its FMI 3.0 table, loaded once.
pub fn api3() -> &'static Api3 {
    static API: OnceLock<Api3> = OnceLock::new();
    API.get_or_init(|| unsafe { Api3::load(open_library("libhelical_gear_rotor.so")) })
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
    pub fn len(&self) -> usize {
        self.0.lock().unwrap_or_else(|e| e.into_inner()).len()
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
        (!p.is_null()).then(|| unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    let sink = unsafe { &*(env as *const Sink3) };
    sink.0.lock().unwrap_or_else(|e| e.into_inner()).push((
        status,
        text(category),
        text(message).unwrap_or_else(|| "<NULL message>".into()),
    ));
}

/// The arguments of fmi3InstantiateCoSimulation, with the defaults of a plain importer.
pub struct Args3<'a> {
    pub name: Option<&'a CStr>,
    pub token: Option<&'a CStr>,
    pub resource_path: Option<&'a CStr>,
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub required_intermediate: &'a [fmi3ValueReference],
    /// Whether to pass [`log3`] (else logMessage = NULL).
    pub log: bool,
}

/// The instantiation token of this build (the GUID of the 2.0 modelDescription).
pub fn token() -> CString {
    CString::new(GUID).unwrap()
}

impl Default for Args3<'_> {
    fn default() -> Self {
        Args3 {
            name: Some(c"inst3"),
            token: None,
            resource_path: None,
            logging_on: false,
            event_mode_used: false,
            early_return_allowed: false,
            required_intermediate: &[],
            log: true,
        }
    }
}

/// fmi3InstantiateCoSimulation with `args` (token `None`: this build's); the instance
/// (maybe NULL) and its sink.
pub fn instantiate3(args: &Args3) -> (I, Arc<Sink3>) {
    let sink = Arc::new(Sink3::default());
    let own = token();
    let tok = args.token.unwrap_or(&own);
    let p = |s: Option<&CStr>| s.map_or(std::ptr::null(), |s| s.as_ptr());
    let req = args.required_intermediate;
    let c = unsafe {
        (api3().fmi3InstantiateCoSimulation)(
            p(args.name),
            tok.as_ptr(),
            p(args.resource_path),
            fmi3False,
            args.logging_on.into(),
            args.event_mode_used.into(),
            args.early_return_allowed.into(),
            if req.is_empty() {
                std::ptr::null()
            } else {
                req.as_ptr()
            },
            req.len(),
            Arc::as_ptr(&sink) as *mut c_void,
            if args.log { Some(log3) } else { None },
            None,
        )
    };
    (c, sink)
}

/// An FMI 3.0 instance with its log sink; freed on drop (before the sink).
pub struct Fmu3 {
    pub c: I,
    pub sink: Arc<Sink3>,
}
unsafe impl Send for Fmu3 {}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        unsafe { (api3().fmi3FreeInstance)(self.c) }
    }
}

/// What fmi3DoStep wrote to its output arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOut {
    pub event_handling_needed: fmi3Boolean,
    pub terminate_simulation: fmi3Boolean,
    pub early_return: fmi3Boolean,
    pub last_successful_time: f64,
}

/// A new instance (default arguments, loggingOn = false).
pub fn new_fmu3() -> Fmu3 {
    new_fmu3_with(&Args3::default())
}

pub fn new_fmu3_with(args: &Args3) -> Fmu3 {
    let (c, sink) = instantiate3(args);
    assert!(!c.is_null(), "{}", sink.dump());
    Fmu3 { c, sink }
}

/// Whether `s` is the status of a successful initialization (the paper's case has
/// validity warnings: fmi3Warning).
pub fn initialized3(s: fmi3Status) -> bool {
    s == fmi3OK || s == fmi3Warning
}

impl Fmu3 {
    /// fmi3EnterInitializationMode at t = 0 without tolerance or stop time, then
    /// fmi3ExitInitializationMode.
    pub fn init(&self) {
        let a = api3();
        unsafe {
            let s = (a.fmi3EnterInitializationMode)(self.c, fmi3False, 0.0, 0.0, fmi3False, 0.0);
            assert_eq!(s, fmi3OK, "{}", self.sink.dump());
            let s = (a.fmi3ExitInitializationMode)(self.c);
            assert!(initialized3(s), "{s:?}: {}", self.sink.dump());
        }
    }
    pub fn get(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi3Status> {
        let mut v = vec![f64::NAN; vrs.len()];
        let s = unsafe {
            (api3().fmi3GetFloat64)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        match s {
            fmi3OK => Ok(v),
            s => Err(s),
        }
    }
    pub fn set(&self, vr: u32, x: f64) -> fmi3Status {
        unsafe { (api3().fmi3SetFloat64)(self.c, &vr, 1, &x, 1) }
    }
    /// fmi3DoStep with every output argument.
    pub fn step(&self, t: f64, h: f64) -> (fmi3Status, StepOut) {
        let mut o = StepOut {
            event_handling_needed: 7,
            terminate_simulation: 7,
            early_return: 7,
            last_successful_time: f64::NAN,
        };
        let s = unsafe {
            (api3().fmi3DoStep)(
                self.c,
                t,
                h,
                fmi3True,
                &mut o.event_handling_needed,
                &mut o.terminate_simulation,
                &mut o.early_return,
                &mut o.last_successful_time,
            )
        };
        (s, o)
    }
    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        let st = unsafe { (api3().fmi3GetFMUState)(self.c, &mut s) };
        assert_eq!(st, fmi3OK, "{}", self.sink.dump());
        s
    }
    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let a = api3();
        let mut n = 0usize;
        unsafe {
            assert_eq!((a.fmi3SerializedFMUStateSize)(self.c, s, &mut n), fmi3OK);
            let mut buf = vec![0u8; n];
            assert_eq!(
                (a.fmi3SerializeFMUState)(self.c, s, buf.as_mut_ptr(), n),
                fmi3OK,
                "{}",
                self.sink.dump()
            );
            buf
        }
    }
    pub fn deserialize(&self, b: &[u8]) -> Result<fmi3FMUState, fmi3Status> {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        match unsafe { (api3().fmi3DeserializeFMUState)(self.c, b.as_ptr(), b.len(), &mut s) } {
            fmi3OK => Ok(s),
            e => Err(e),
        }
    }
    pub fn free_state(&self, mut s: fmi3FMUState) {
        assert_eq!(unsafe { (api3().fmi3FreeFMUState)(self.c, &mut s) }, fmi3OK);
        assert!(s.is_null());
    }
}

/// Every output's value reference (causality="output" of `MODEL_INFO`), in table order.
pub fn outputs3() -> Vec<u32> {
    MODEL_INFO
        .variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}
