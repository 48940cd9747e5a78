//! An FMI 2.0 Co-Simulation instance of a [`Target`], as the generic suites drive it: the
//! instance with its log sink, freed on drop, and the calls the checks repeat.

use crate::fmi2::{Api, C, LogSink, callbacks};
use crate::target::{Target, bits};
use fmi_export::fmi2::types::fmi2Status::*;
use fmi_export::fmi2::types::*;
use std::ffi::{CString, c_char};
use std::sync::Arc;

/// Whether `s` is the status of a successful initialization or state restore (fmi2OK, or
/// fmi2Warning when the model reports validity warnings).
pub fn initialized(s: fmi2Status) -> bool {
    s == fmi2OK || s == fmi2Warning
}

/// fmi2Instantiate of `target`'s library (instance name "inst", visible = false); the
/// instance (maybe NULL) and its sink.
pub fn instantiate(
    target: &Target,
    ty: fmi2Type,
    guid: &str,
    resources: Option<&str>,
    logging_on: bool,
) -> (C, Arc<LogSink>) {
    let sink = Arc::new(LogSink::default());
    let cbs = callbacks(Some(&sink));
    let guid = CString::new(guid).unwrap();
    let res = resources.map(|r| CString::new(r).unwrap());
    // SAFETY: NUL-terminated strings and callbacks valid during the call (copied by the FMU).
    let c = unsafe {
        (crate::fmi2::api(&target.library).fmi2Instantiate)(
            c"inst".as_ptr(),
            ty,
            guid.as_ptr(),
            res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
            &cbs,
            fmi2False,
            logging_on.into(),
        )
    };
    (c, sink)
}

/// An instance with its log sink; freed on drop (before the sink).
pub struct Fmu2 {
    pub api: &'static Api,
    pub c: C,
    pub sink: Arc<LogSink>,
    pub target: Target,
}

// SAFETY: an instance may be used from any thread, one thread at a time (FMI 2.0 §2.1.5).
unsafe impl Send for Fmu2 {}

impl Drop for Fmu2 {
    fn drop(&mut self) {
        // SAFETY: a live instance of this library, freed once.
        unsafe { (self.api.fmi2FreeInstance)(self.c) }
    }
}

impl Fmu2 {
    /// A Co-Simulation instance with the FMU's GUID, no resources, loggingOn = false.
    pub fn new(target: &Target) -> Fmu2 {
        Fmu2::with(target, None, false)
    }

    /// The same with `resources` and `logging_on`.
    pub fn with(target: &Target, resources: Option<&str>, logging_on: bool) -> Fmu2 {
        let (c, sink) = instantiate(
            target,
            fmi2CoSimulation,
            target.info.guid,
            resources,
            logging_on,
        );
        assert!(!c.is_null(), "fmi2Instantiate: {}", sink.dump());
        Fmu2 {
            api: crate::fmi2::api(&target.library),
            c,
            sink,
            target: target.clone(),
        }
    }

    /// fmi2SetupExperiment at t = 0, fmi2EnterInitializationMode, fmi2ExitInitializationMode.
    pub fn init(&self) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                (self.api.fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, 0, 0.0),
                fmi2OK
            );
            assert_eq!((self.api.fmi2EnterInitializationMode)(self.c), fmi2OK);
            let s = (self.api.fmi2ExitInitializationMode)(self.c);
            assert!(initialized(s), "{s:?}: {}", self.sink.dump());
        }
    }

    /// Sets the [`Target::cheap`] parameters (before initialization).
    pub fn set_cheap(&self) {
        for &(vr, x) in self.target.cheap {
            let s = match x {
                fmi_export::variables::Start::Real(x) => self.set(vr, x),
                fmi_export::variables::Start::Integer(i) => self.set_int(vr, i),
                fmi_export::variables::Start::Boolean(b) => {
                    // SAFETY: a live instance, one value.
                    unsafe { (self.api.fmi2SetBoolean)(self.c, &vr, 1, &i32::from(b)) }
                }
                fmi_export::variables::Start::String(text) => self.set_str(vr, text),
                fmi_export::variables::Start::None => panic!("cheap parameter {vr} has no value"),
            };
            assert_eq!(s, fmi2OK, "cheap parameter {vr}: {}", self.sink.dump());
        }
    }

    /// fmi2GetReal.
    pub fn get(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut v = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        match unsafe { (self.api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) } {
            fmi2OK => Ok(v),
            s => Err(s),
        }
    }

    /// fmi2SetReal of one value.
    pub fn set(&self, vr: u32, x: f64) -> fmi2Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.api.fmi2SetReal)(self.c, &vr, 1, &x) }
    }

    /// fmi2SetInteger of one value.
    pub fn set_int(&self, vr: u32, x: i32) -> fmi2Status {
        // SAFETY: one value reference, one value.
        unsafe { (self.api.fmi2SetInteger)(self.c, &vr, 1, &x) }
    }

    /// fmi2SetString of one value.
    pub fn set_str(&self, vr: u32, s: &str) -> fmi2Status {
        let s = CString::new(s).unwrap();
        let p = [s.as_ptr()];
        // SAFETY: one value reference, one NUL-terminated string.
        unsafe { (self.api.fmi2SetString)(self.c, &vr, 1, p.as_ptr()) }
    }

    /// fmi2DoStep with noSetFMUStatePriorToCurrentPoint = true.
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: a live instance.
        unsafe { (self.api.fmi2DoStep)(self.c, t, h, fmi2True) }
    }

    /// fmi2GetRealStatus(fmi2LastSuccessfulTime).
    pub fn last_successful_time(&self) -> Result<f64, fmi2Status> {
        let mut t = f64::NAN;
        // SAFETY: one output value.
        match unsafe { (self.api.fmi2GetRealStatus)(self.c, fmi2LastSuccessfulTime, &mut t) } {
            fmi2OK => Ok(t),
            s => Err(s),
        }
    }

    /// `n` steps of [`Target::step`] from `t0` (the time accumulated as the FMU does), the
    /// inputs set before each ([`Target::input_value`]); the outputs after each step as
    /// bit patterns.
    pub fn run(&self, t0: f64, n: usize) -> Vec<Vec<u64>> {
        self.run_with(t0, n, |vr| self.target.input_value(vr))
    }

    /// The same with the Real inputs at `value(vr)`.
    pub fn run_with(&self, t0: f64, n: usize, value: impl Fn(u32) -> f64) -> Vec<Vec<u64>> {
        self.run_signal(t0, self.target.step, n, |vr, _| value(vr))
            .0
    }

    /// `n` steps of `h` from `t0` (the time accumulated as the FMU does), each Real input
    /// set to `value(vr, t)` at the step's start t; the outputs after each step as bit
    /// patterns, and the time reached.
    pub fn run_signal(
        &self,
        t0: f64,
        h: f64,
        n: usize,
        value: impl Fn(u32, f64) -> f64,
    ) -> (Vec<Vec<u64>>, f64) {
        let (outs, inputs) = (self.target.outputs(), self.target.real_inputs());
        let mut t = t0;
        let rows = (0..n)
            .map(|_| {
                for &vr in &inputs {
                    assert_eq!(self.set(vr, value(vr, t)), fmi2OK, "{}", self.sink.dump());
                }
                let s = self.step(t, h);
                assert_eq!(s, fmi2OK, "t = {t}: {}", self.sink.dump());
                t += h;
                bits(&self.get(&outs).unwrap())
            })
            .collect();
        (rows, t)
    }

    /// fmi2GetFMUstate into a new state.
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: a live instance, one output pointer.
        let st = unsafe { (self.api.fmi2GetFMUstate)(self.c, &mut s) };
        assert_eq!(st, fmi2OK, "{}", self.sink.dump());
        s
    }

    /// fmi2SetFMUstate.
    // The pointer is handed to the FMU, which must refuse one that is no state of it
    // (what the checks test): not dereferenced here.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn set_state(&self, s: fmi2FMUstate) -> fmi2Status {
        // SAFETY: a state of this library (or a pointer the FMU must refuse).
        unsafe { (self.api.fmi2SetFMUstate)(self.c, s) }
    }

    /// fmi2SerializedFMUstateSize and fmi2SerializeFMUstate.
    // The pointer is handed to the FMU, which must refuse one that is no state of it
    // (what the checks test): not dereferenced here.
    #[allow(clippy::not_unsafe_ptr_arg_deref)]
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: a state of this instance; a buffer of the size the FMU gives.
        unsafe {
            assert_eq!(
                (self.api.fmi2SerializedFMUstateSize)(self.c, s, &mut n),
                fmi2OK
            );
            let mut buf = vec![0u8; n];
            assert_eq!(
                (self.api.fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr() as *mut c_char, n),
                fmi2OK
            );
            buf
        }
    }

    /// fmi2DeSerializeFMUstate into a new state.
    pub fn deserialize(&self, b: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: `b.len()` bytes.
        match unsafe {
            (self.api.fmi2DeSerializeFMUstate)(self.c, b.as_ptr() as *const c_char, b.len(), &mut s)
        } {
            fmi2OK => Ok(s),
            e => Err(e),
        }
    }

    /// fmi2FreeFMUstate; checks that the pointer is NULL afterwards.
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        // SAFETY: a state of this instance, freed once.
        assert_eq!(
            unsafe { (self.api.fmi2FreeFMUstate)(self.c, &mut s) },
            fmi2OK
        );
        assert!(s.is_null());
    }
}
