//! Helpers of the rotor FMU's FMI 3.0 C-ABI tests (`tests/fmu/fmi3_abi.rs`,
//! the test kit's generic suites): the test kit's FMI 3.0 table and log sink
//! (`fmi_testkit::fmi3`) and instances of this package's FMU.

#![allow(dead_code, non_snake_case, unused_imports, clippy::type_complexity)]

pub use fmi_export::fmi3::types::*;
pub use helical_gear_rotor::rotor_fmu::variables::*;
pub use std::ffi::{CStr, CString, c_char, c_void};
pub use std::sync::{Arc, Mutex, OnceLock};

pub use fmi3Status::*;

pub use fmi_testkit::fmi3::{Api3, I, Line3, Sink3, Vr, log3};

/// This package's FMU library with its FMI 3.0 table, loaded once.
pub fn api3() -> &'static Api3 {
    fmi_testkit::fmi3::api3(&fmi_testkit::cdylib_file_name("helical_gear_rotor"))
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
