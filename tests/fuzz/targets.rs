//! The two fuzz targets' bodies, shared by the cargo-fuzz crate (`tests/fuzz`, libFuzzer)
//! and the in-process mutation fuzzer that runs in CI (`tests/fmu/fuzz_inprocess.rs`).
//! A target "fails" only by crashing, panicking, hanging or leaking; every input must be
//! answered with a status or an error.
#![allow(dead_code)]

use fmi_export::fmi2::types::*;
use fmi_export::snapshot::{FORMAT_VERSION, MAGIC, fnv1a_64};
use helical_gear_rotor::rotor_fmu::fmi2_exports::*;
use helical_gear_rotor::rotor_fmu::variables::GUID;
use helical_gear_rotor::simulation::{Simulation, SimulationOptions};
use std::ffi::{CString, c_char};

/// Callbacks that discard every message.
fn callbacks() -> fmi2CallbackFunctions {
    fmi_testkit::fmi2::callbacks(None)
}

/// A fresh instance, initialized with 2 elements per shaft if `init`.
pub fn instance(init: bool) -> fmi2Component {
    let cbs = callbacks();
    let guid = CString::new(GUID).unwrap();
    unsafe {
        let c = fmi2Instantiate(
            c"fuzz".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cbs,
            0,
            0,
        );
        assert!(!c.is_null());
        if init {
            let vr = helical_gear_rotor::rotor_fmu::variables::VR_SHAFT_ELEMENTS;
            assert_eq!(fmi2SetInteger(c, &vr, 1, &2), fmi2Status::fmi2OK);
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Status::fmi2OK);
            // fmi2Warning: the paper's slender shafts give validity warnings.
            let exit = fmi2ExitInitializationMode(c);
            assert!(matches!(exit, fmi2Status::fmi2OK | fmi2Status::fmi2Warning));
        }
        c
    }
}

/// Serialized states of an instance in several states (seeds of both fuzzers).
pub fn seed_states() -> Vec<Vec<u8>> {
    let mut out = Vec::new();
    unsafe {
        for init in [false, true] {
            let c = instance(init);
            for k in 0..2 {
                if init && k == 1 {
                    assert_eq!(fmi2DoStep(c, 0.0, 1e-4, 1), fmi2Status::fmi2OK);
                }
                let mut s: fmi2FMUstate = std::ptr::null_mut();
                assert_eq!(fmi2GetFMUstate(c, &mut s), fmi2Status::fmi2OK);
                let mut n = 0;
                assert_eq!(fmi2SerializedFMUstateSize(c, s, &mut n), fmi2Status::fmi2OK);
                let mut b = vec![0u8; n];
                assert_eq!(
                    fmi2SerializeFMUstate(c, s, b.as_mut_ptr() as *mut c_char, n),
                    fmi2Status::fmi2OK
                );
                fmi2FreeFMUstate(c, &mut s);
                out.push(b);
            }
            fmi2FreeInstance(c);
        }
    }
    out
}

/// The payload of a serialized state (between the header and the checksum).
pub fn payload_of(state: &[u8]) -> Vec<u8> {
    let g = GUID.len();
    state[24 + g..state.len() - 8].to_vec()
}

/// A well-formed envelope (magic, version, GUID, length, checksum) around `payload`, so
/// that the fuzzer reaches the payload's parser and the restore behind it.
pub fn wrap(payload: &[u8]) -> Vec<u8> {
    let mut w = Vec::with_capacity(payload.len() + 64);
    w.extend_from_slice(MAGIC);
    w.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    w.extend_from_slice(&(GUID.len() as u32).to_le_bytes());
    w.extend_from_slice(GUID.as_bytes());
    w.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    w.extend_from_slice(payload);
    let sum = fnv1a_64(&w);
    w.extend_from_slice(&sum.to_le_bytes());
    w
}

thread_local! {
    static INSTANCE: fmi2Component = instance(true);
}

/// fmi2DeSerializeFMUstate on the bytes; the first byte chooses raw bytes (even) or a
/// valid envelope around the rest (odd). An accepted state is restored with
/// fmi2SetFMUstate on a live instance, stepped once and freed; the instance must answer
/// every call afterwards (after a refused restore, nothing changed). Returns how deep the
/// input went: 0 refused, 1 deserialized, 2 restored.
pub fn deserialize_state(data: &[u8]) -> u8 {
    let Some((&mode, rest)) = data.split_first() else {
        return 0;
    };
    let bytes = if mode % 2 == 1 {
        wrap(rest)
    } else {
        rest.to_vec()
    };
    INSTANCE.with(|&c| unsafe {
        let mut depth = 0;
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        let st = fmi2DeSerializeFMUstate(c, bytes.as_ptr() as *const c_char, bytes.len(), &mut s);
        if st == fmi2Status::fmi2OK {
            assert!(!s.is_null());
            depth = 1;
            // a second instance, so that the long-lived one keeps its state
            let d = instance(false);
            let r = fmi2SetFMUstate(d, s);
            // fmi2Warning: the model rebuilt for the state reports its validity warnings.
            assert!(
                matches!(
                    r,
                    fmi2Status::fmi2OK | fmi2Status::fmi2Warning | fmi2Status::fmi2Error
                ),
                "{r:?}"
            );
            if r != fmi2Status::fmi2Error {
                depth = 2;
                let mut t = 0.0;
                let _ = fmi2GetRealStatus(d, fmi2LastSuccessfulTime, &mut t);
                let vr = helical_gear_rotor::rotor_fmu::variables::VR_GEAR1_Y;
                let mut y = 0.0;
                if fmi2GetReal(d, &vr, 1, &mut y) == fmi2Status::fmi2OK {
                    assert!(y.is_finite());
                }
                let h = 1e-4;
                let _ = fmi2DoStep(d, t, h, 1);
            }
            fmi2FreeFMUstate(d, &mut s);
            fmi2FreeInstance(d);
        } else {
            assert_eq!(st, fmi2Status::fmi2Error);
            assert!(s.is_null());
        }
        // the long-lived instance still steps (time is whatever it is: ask it)
        let mut t = 0.0;
        assert_eq!(
            fmi2GetRealStatus(c, fmi2LastSuccessfulTime, &mut t),
            fmi2Status::fmi2OK
        );
        depth
    })
}

/// `RotorSpec::from_json` on the bytes (lossy UTF-8); an accepted specification of at most
/// 40 nodes is also set up as a `Simulation` and stepped once. Returns how deep the input went: 0 refused, 1 parsed and valid, 2 simulated.
pub fn spec_json(data: &[u8]) -> u8 {
    let text = String::from_utf8_lossy(data);
    let Ok(spec) = helical_gear_rotor::RotorSpec::from_json(&text) else {
        return 0;
    };
    if spec.node_count() > 40 {
        return 1;
    }
    match Simulation::new(&spec, SimulationOptions::default(), 126.0, 1047.0) {
        Ok(mut sim) => {
            let _ = sim.advance_to(1e-4);
            let _ = sim.outputs();
            2
        }
        Err(_) => 1,
    }
}
