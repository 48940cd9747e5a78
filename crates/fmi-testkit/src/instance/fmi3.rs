//! An FMI 3.0 Co-Simulation instance of a [`Target`], as the generic suites drive it: the
//! arguments of fmi3InstantiateCoSimulation, the instance with its log sink (freed on
//! drop), fmi3DoStep's output arguments, and the calls the checks repeat.

use crate::fmi3::{Api3, I, Sink3, log3};
use crate::target::{Target, bits};
use fmi_export::fmi3::types::fmi3Status::*;
use fmi_export::fmi3::types::*;
use fmi_export::variables::Start;
use std::ffi::{CStr, CString, c_char, c_void};
use std::sync::Arc;

/// Whether `s` is the status of a successful initialization or state restore (fmi3OK, or
/// fmi3Warning when the model reports validity warnings).
pub fn initialized(s: fmi3Status) -> bool {
    s == fmi3OK || s == fmi3Warning
}

/// The arguments of fmi3InstantiateCoSimulation, with the defaults of a plain importer.
#[derive(Clone, Copy)]
pub struct Args3<'a> {
    pub name: Option<&'a CStr>,
    /// `None`: the FMU's own token (its GUID).
    pub token: Option<&'a CStr>,
    pub resource_path: Option<&'a CStr>,
    pub logging_on: bool,
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub required_intermediate: &'a [fmi3ValueReference],
    /// Whether to pass [`log3`] (else logMessage = NULL).
    pub log: bool,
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

/// fmi3InstantiateCoSimulation of `target`'s library with `args`; the instance (maybe
/// NULL) and its sink.
pub fn instantiate(target: &Target, args: &Args3) -> (I, Arc<Sink3>) {
    let sink = Arc::new(Sink3::default());
    let own = CString::new(target.info.guid).unwrap();
    let tok = args.token.unwrap_or(&own);
    let p = |s: Option<&CStr>| s.map_or(std::ptr::null(), |s| s.as_ptr());
    let req = args.required_intermediate;
    // SAFETY: NUL-terminated strings or NULL, an array of req.len() value references, an
    // environment (the sink) that outlives the instance.
    let c = unsafe {
        (crate::fmi3::api3(&target.library).fmi3InstantiateCoSimulation)(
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

/// What fmi3DoStep wrote to its output arguments.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepOut {
    pub event_handling_needed: fmi3Boolean,
    pub terminate_simulation: fmi3Boolean,
    pub early_return: fmi3Boolean,
    pub last_successful_time: f64,
}

/// An FMI 3.0 instance with its log sink; freed on drop (before the sink).
pub struct Fmu3 {
    pub api: &'static Api3,
    pub c: I,
    pub sink: Arc<Sink3>,
    pub target: Target,
}

// SAFETY: an instance may be used from any thread, one thread at a time (FMI 3.0 §2.2.3).
unsafe impl Send for Fmu3 {}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: a live instance of this library, freed once.
        unsafe { (self.api.fmi3FreeInstance)(self.c) }
    }
}

impl Fmu3 {
    /// A new instance (default arguments, loggingOn = false).
    pub fn new(target: &Target) -> Fmu3 {
        Fmu3::with(target, &Args3::default())
    }

    /// A new instance with `args`; panics if it is NULL.
    pub fn with(target: &Target, args: &Args3) -> Fmu3 {
        let (c, sink) = instantiate(target, args);
        assert!(!c.is_null(), "fmi3InstantiateCoSimulation: {}", sink.dump());
        Fmu3 {
            api: crate::fmi3::api3(&target.library),
            c,
            sink,
            target: target.clone(),
        }
    }

    /// fmi3EnterInitializationMode at t = 0 without tolerance or stop time, then
    /// fmi3ExitInitializationMode.
    pub fn init(&self) {
        // SAFETY: a live instance.
        unsafe {
            let s =
                (self.api.fmi3EnterInitializationMode)(self.c, fmi3False, 0.0, 0.0, fmi3False, 0.0);
            assert_eq!(s, fmi3OK, "{}", self.sink.dump());
            let s = (self.api.fmi3ExitInitializationMode)(self.c);
            assert!(initialized(s), "{s:?}: {}", self.sink.dump());
        }
    }

    /// Sets the [`Target::cheap`] parameters (before initialization).
    pub fn set_cheap(&self) {
        for &(vr, x) in self.target.cheap {
            // SAFETY: one value reference, one value each.
            let s = unsafe {
                match x {
                    Start::Real(x) => (self.api.fmi3SetFloat64)(self.c, &vr, 1, &x, 1),
                    Start::Integer(i) => (self.api.fmi3SetInt32)(self.c, &vr, 1, &i, 1),
                    Start::Boolean(b) => (self.api.fmi3SetBoolean)(self.c, &vr, 1, &b.into(), 1),
                    Start::String(text) => {
                        let text = CString::new(text).unwrap();
                        (self.api.fmi3SetString)(self.c, &vr, 1, &text.as_ptr(), 1)
                    }
                    Start::None => panic!("cheap parameter {vr} has no value"),
                }
            };
            assert_eq!(s, fmi3OK, "cheap parameter {vr}: {}", self.sink.dump());
        }
    }

    /// fmi3GetFloat64.
    pub fn get(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi3Status> {
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        let s = unsafe {
            (self.api.fmi3GetFloat64)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr(), v.len())
        };
        match s {
            fmi3OK => Ok(v),
            s => Err(s),
        }
    }

    /// fmi3SetFloat64 of one value.
    pub fn set(&self, vr: u32, x: f64) -> fmi3Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.api.fmi3SetFloat64)(self.c, &vr, 1, &x, 1) }
    }

    /// fmi3DoStep (noSetFMUStatePriorToCurrentPoint = true) with every output argument.
    pub fn step(&self, t: f64, h: f64) -> (fmi3Status, StepOut) {
        let mut o = StepOut {
            event_handling_needed: 7,
            terminate_simulation: 7,
            early_return: 7,
            last_successful_time: f64::NAN,
        };
        // SAFETY: four valid output pointers.
        let s = unsafe {
            (self.api.fmi3DoStep)(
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

    /// `n` steps of [`Target::step`] from `t0`, the inputs set before each
    /// ([`Target::input_value`]), checking fmi3DoStep's output arguments; the outputs after
    /// each step as bit patterns, and the time reached.
    pub fn run(&self, t0: f64, n: usize) -> (Vec<Vec<u64>>, f64) {
        self.run_signal(t0, self.target.step, n, |vr, _| self.target.input_value(vr))
    }

    /// `n` steps of `h` from `t0` (the time accumulated as the FMU does), each Real input
    /// set to `value(vr, t)` at the step's start t, checking fmi3DoStep's output arguments;
    /// the outputs after each step as bit patterns, and the time reached.
    pub fn run_signal(
        &self,
        t0: f64,
        h: f64,
        n: usize,
        value: impl Fn(u32, f64) -> f64,
    ) -> (Vec<Vec<u64>>, f64) {
        let (outs, inputs) = (self.target.outputs(), self.target.real_inputs());
        let mut t = t0;
        let mut rows = Vec::with_capacity(n);
        for _ in 0..n {
            for &vr in &inputs {
                assert_eq!(self.set(vr, value(vr, t)), fmi3OK);
            }
            let (s, o) = self.step(t, h);
            assert_eq!(s, fmi3OK, "t = {t}: {}", self.sink.dump());
            assert_eq!(
                o,
                StepOut {
                    event_handling_needed: fmi3False,
                    terminate_simulation: fmi3False,
                    early_return: fmi3False,
                    last_successful_time: t + h,
                },
                "t = {t}"
            );
            t += h;
            rows.push(bits(&self.get(&outs).unwrap()));
        }
        (rows, t)
    }

    /// fmi3GetFMUState into a new state.
    pub fn get_state(&self) -> fmi3FMUState {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: a live instance, one output pointer.
        let st = unsafe { (self.api.fmi3GetFMUState)(self.c, &mut s) };
        assert_eq!(st, fmi3OK, "{}", self.sink.dump());
        s
    }

    /// fmi3SetFMUState.
    // The pointer is handed to the FMU, which must refuse one that is no state of it
    // (what the checks test): not dereferenced here.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, s: fmi3FMUState) -> fmi3Status {
        // SAFETY: a state of this library.
        unsafe { (self.api.fmi3SetFMUState)(self.c, s) }
    }

    /// fmi3SerializedFMUStateSize and fmi3SerializeFMUState.
    // The pointer is handed to the FMU, which must refuse one that is no state of it
    // (what the checks test): not dereferenced here.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi3FMUState) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: a state of this instance; a buffer of the size the FMU gives.
        unsafe {
            assert_eq!(
                (self.api.fmi3SerializedFMUStateSize)(self.c, s, &mut n),
                fmi3OK
            );
            let mut buf = vec![0u8; n];
            assert_eq!(
                (self.api.fmi3SerializeFMUState)(self.c, s, buf.as_mut_ptr(), n),
                fmi3OK,
                "{}",
                self.sink.dump()
            );
            buf
        }
    }

    /// fmi3DeserializeFMUState into a new state.
    pub fn deserialize(&self, b: &[u8]) -> Result<fmi3FMUState, fmi3Status> {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: `b.len()` bytes.
        match unsafe { (self.api.fmi3DeserializeFMUState)(self.c, b.as_ptr(), b.len(), &mut s) } {
            fmi3OK => Ok(s),
            e => Err(e),
        }
    }

    /// fmi3FreeFMUState; checks that the pointer is NULL afterwards.
    pub fn free_state(&self, mut s: fmi3FMUState) {
        // SAFETY: a state of this instance, freed once.
        assert_eq!(
            unsafe { (self.api.fmi3FreeFMUState)(self.c, &mut s) },
            fmi3OK
        );
        assert!(s.is_null());
    }

    /// fmi3GetString of one value, as text.
    pub fn get_str(&self, vr: u32) -> Result<String, fmi3Status> {
        let mut p: [*const c_char; 1] = [std::ptr::null()];
        // SAFETY: one value reference, one output pointer; the FMU's string is valid until
        // the next call, copied at once.
        match unsafe { (self.api.fmi3GetString)(self.c, &vr, 1, p.as_mut_ptr(), 1) } {
            fmi3OK => Ok(unsafe { CStr::from_ptr(p[0]) }
                .to_string_lossy()
                .into_owned()),
            s => Err(s),
        }
    }
}
