//! Helpers of the rotor FMU's C-ABI tests, shared by the test binaries that drive the FMU
//! (`tests/physics`, `tests/fmu`, `tests/sequences`, each including this module): the test
//! kit's FMI 2.0 loader (`fmi_testkit::fmi2`) plus instances of this package's FMU, and in
//! [`fmi3`] the same for FMI 3.0.

#![allow(dead_code, unused_imports)]

pub mod fmi3;

pub use fmi_export::fmi2::types::*;
pub use fmi_testkit::fmi2::{Api, C, LogSink as Sink, Vr};
pub use helical_gear_rotor::rotor_fmu::variables::*;
pub use std::ffi::{CStr, CString, c_char, c_void};
pub use std::sync::{Arc, Mutex, OnceLock};

/// What fmi2ExitInitializationMode returns for the paper's case: fmi2Warning, after the
/// two validity warnings (the static load moves the gear centres apart beyond the working
/// depth; the static rotation leaves the small-angle range; docs/model.md#validity-warnings).
pub const PAPER_INIT: fmi2Status = fmi2Warning;

/// Whether `s` is the status of a successful initialization (with or without validity
/// warnings).
pub fn initialized(s: fmi2Status) -> bool {
    s == fmi2OK || s == fmi2Warning
}

/// This package's FMU library, loaded once.
pub fn api() -> &'static Api {
    fmi_testkit::fmi2::api(&fmi_testkit::cdylib_file_name("helical_gear_rotor"))
}

/// The gear displacements, the outputs whose first derivative (their velocity) the rotor
/// provides, in value-reference order.
pub static GEAR_DISPLACEMENTS: [u32; 12] = {
    let mut vrs = [0; 12];
    let mut i = 0;
    while i < 12 {
        vrs[i] = VR_GEAR1_X + i as u32;
        i += 1;
    }
    vrs
};

/// The rotor FMU as the test kit's generic suites see it: steps of 0.1 ms, the inputs at
/// their start values, 2 elements per shaft for a cheap model (call sequences, leak
/// cycles), the gear displacements' first derivatives.
pub fn target() -> fmi_testkit::Target {
    fmi_testkit::Target {
        library: fmi_testkit::cdylib_file_name("helical_gear_rotor"),
        info: &MODEL_INFO,
        step: 1e-4,
        inputs: &[],
        cheap: &[(VR_SHAFT_ELEMENTS, Start::Integer(2))],
        derivative_outputs: &GEAR_DISPLACEMENTS,
    }
}

/// Callbacks that log into `sink`.
pub fn callbacks(sink: &Arc<Sink>) -> fmi2CallbackFunctions {
    fmi_testkit::fmi2::callbacks(Some(sink))
}

pub use fmi2Status::*;

/// An instance with its log sink; freed on drop.
pub struct Fmu {
    pub c: C,
    pub sink: Arc<Sink>,
}
unsafe impl Send for Fmu {}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { (api().fmi2FreeInstance)(self.c) }
    }
}

pub fn instantiate_with(
    ty: fmi2Type,
    guid: &str,
    resources: Option<&str>,
    logging_on: bool,
) -> (C, Arc<Sink>) {
    let sink = Arc::new(Sink::default());
    let cbs = callbacks(&sink);
    let guid = CString::new(guid).unwrap();
    let res = resources.map(|r| CString::new(r).unwrap());
    let c = unsafe {
        (api().fmi2Instantiate)(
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

pub fn new_fmu() -> Fmu {
    let (c, sink) = instantiate_with(fmi2CoSimulation, GUID, None, false);
    assert!(!c.is_null(), "{}", sink.dump());
    Fmu { c, sink }
}

impl Fmu {
    pub fn init(&self) {
        let a = api();
        unsafe {
            assert_eq!((a.fmi2SetupExperiment)(self.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!((a.fmi2EnterInitializationMode)(self.c), fmi2OK);
            let status = (a.fmi2ExitInitializationMode)(self.c);
            assert!(initialized(status), "{status:?}: {}", self.sink.dump());
        }
    }
    pub fn get(&self, vrs: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut v = vec![f64::NAN; vrs.len()];
        match unsafe { (api().fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) } {
            fmi2OK => Ok(v),
            s => Err(s),
        }
    }
    pub fn set(&self, vr: u32, x: f64) -> fmi2Status {
        unsafe { (api().fmi2SetReal)(self.c, &vr, 1, &x) }
    }
    pub fn step(&self, t: f64, h: f64) -> fmi2Status {
        unsafe { (api().fmi2DoStep)(self.c, t, h, fmi2True) }
    }
    pub fn get_state(&self) -> fmi2FMUstate {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(unsafe { (api().fmi2GetFMUstate)(self.c, &mut s) }, fmi2OK);
        s
    }
    pub fn serialize(&self, s: fmi2FMUstate) -> Vec<u8> {
        let a = api();
        let mut n = 0usize;
        unsafe {
            assert_eq!((a.fmi2SerializedFMUstateSize)(self.c, s, &mut n), fmi2OK);
            let mut buf = vec![0u8; n];
            assert_eq!(
                (a.fmi2SerializeFMUstate)(self.c, s, buf.as_mut_ptr() as *mut c_char, n),
                fmi2OK
            );
            buf
        }
    }
    pub fn deserialize(&self, b: &[u8]) -> Result<fmi2FMUstate, fmi2Status> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        match unsafe {
            (api().fmi2DeSerializeFMUstate)(self.c, b.as_ptr() as *const c_char, b.len(), &mut s)
        } {
            fmi2OK => Ok(s),
            e => Err(e),
        }
    }
    pub fn free_state(&self, mut s: fmi2FMUstate) {
        assert_eq!(unsafe { (api().fmi2FreeFMUstate)(self.c, &mut s) }, fmi2OK);
        assert!(s.is_null());
    }
}

/// Every output's value reference, in modelDescription order.
pub fn outputs() -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.vr)
        .collect()
}

/// Runs `n` steps of `h` from `t0` with a deterministic torque signal; returns the
/// outputs after each step as bit patterns.
pub fn run(f: &Fmu, t0: f64, h: f64, n: usize) -> Vec<Vec<u64>> {
    let outs = outputs();
    let mut rows = Vec::new();
    for i in 0..n {
        let t = t0 + h * i as f64;
        assert_eq!(
            f.set(VR_INPUT_TORQUE, 126.0 + 20.0 * (200.0 * t).sin()),
            fmi2OK
        );
        assert_eq!(f.step(t, h), fmi2OK, "{}", f.sink.dump());
        rows.push(f.get(&outs).unwrap().iter().map(|x| x.to_bits()).collect());
    }
    rows
}

pub fn set_int(f: &Fmu, vr: u32, x: i32) -> fmi2Status {
    unsafe { (api().fmi2SetInteger)(f.c, &vr, 1, &x) }
}

pub fn set_str(f: &Fmu, vr: u32, s: &str) -> fmi2Status {
    let s = CString::new(s).unwrap();
    let p = [s.as_ptr()];
    unsafe { (api().fmi2SetString)(f.c, &vr, 1, p.as_ptr()) }
}
