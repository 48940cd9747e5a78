//! Drives the built cdylib through its C ABI only (dlopen/dlsym), as an FMI master does.
//! `cargo test` builds the cdylib next to the rlib (crate-type = ["cdylib", "rlib"]) in
//! target/<profile>/deps/, the directory of this test binary, where it is loaded from.
//!
//! The first part checks the FMI layer (lifecycle, every function, illegal sequences,
//! NULLs, state round trips, instances, threads, refusals, URIs); the second part, from
//! "Physics through the ABI", checks the rotor model behind it: calculated parameters and
//! outputs equal the library's own values (driving `Simulation` directly), parameter errors
//! name the parameter, `model.config` files, failed steps.

#![allow(non_snake_case, non_upper_case_globals, clippy::type_complexity)]

use crate::support::*;

const H: f64 = 1e-4;

#[test]
fn version_and_platform() {
    let a = api();
    unsafe {
        assert_eq!(
            CStr::from_ptr((a.fmi2GetVersion)()).to_str().unwrap(),
            "2.0"
        );
        assert_eq!(
            CStr::from_ptr((a.fmi2GetTypesPlatform)()).to_str().unwrap(),
            "default"
        );
    }
}

#[test]
fn full_lifecycle() {
    let a = api();
    let f = new_fmu();
    unsafe {
        // parameters and inputs in Instantiated
        assert_eq!(f.set(VR_INPUT_SPEED, 6000.0), fmi2OK);
        let teeth = 17;
        assert_eq!((a.fmi2SetInteger)(f.c, &VR_GEAR1_TEETH, 1, &teeth), fmi2OK);
        assert_eq!((a.fmi2SetupExperiment)(f.c, 1, 1e-6, 0.0, 1, 1.0), fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
        // calculated parameters are available during initialization
        let fm = f.get(&[VR_MESH_FREQUENCY]).unwrap()[0];
        assert!(
            (fm - 17.0 * 6000.0 / 60.0).abs() < 1e-9 * fm,
            "mesh.frequency {fm}"
        );
        assert_eq!(f.set(VR_INPUT_SPEED, 10000.0), fmi2OK);
        let fm = f.get(&[VR_MESH_FREQUENCY]).unwrap()[0];
        assert!(
            (fm - 2833.333333333333).abs() < 1e-6,
            "rebuilt after a change: {fm}"
        );
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), PAPER_INIT);
        let all: Vec<u32> = VARIABLES
            .iter()
            .filter(|v| v.ty == VarType::Real)
            .map(|v| v.vr)
            .collect();
        let vals = f.get(&all).unwrap();
        assert!(vals.iter().all(|x| x.is_finite()), "{vals:?}");
        run(&f, 0.0, H, 10);
        let mut t = 0.0;
        assert_eq!(
            (a.fmi2GetRealStatus)(f.c, fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert!((t - 10.0 * H).abs() < 1e-15);
        assert_eq!((a.fmi2Terminate)(f.c), fmi2OK);
        assert!(
            f.get(&outputs()).is_ok(),
            "outputs readable after terminate"
        );
        assert_eq!(f.step(t, H), fmi2Error);
        assert_eq!((a.fmi2Reset)(f.c), fmi2OK);
        assert_eq!(
            f.get(&[VR_INPUT_SPEED]),
            Err(fmi2Error),
            "GetReal not allowed in Instantiated"
        );
        f.init();
        assert_eq!(f.step(0.0, H), fmi2OK);
    }
}

#[test]
fn remaining_functions_each_called() {
    let a = api();
    let f = new_fmu();
    unsafe {
        let cats = [c"logEvents".as_ptr(), c"logCalls".as_ptr()];
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, fmi2True, 2, cats.as_ptr()),
            fmi2OK
        );
        let bad = [c"noSuchCategory".as_ptr()];
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, fmi2True, 1, bad.as_ptr()),
            fmi2Error
        );
        assert!(f.sink.contains("noSuchCategory"));
        // all categories off, then the status ones back on
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, fmi2False, 0, std::ptr::null()),
            fmi2OK
        );
        let n = f.sink.0.lock().unwrap().len();
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, fmi2True, 1, bad.as_ptr()),
            fmi2Error
        );
        assert_eq!(
            f.sink.0.lock().unwrap().len(),
            n,
            "errors are silent when switched off"
        );
        let status = [c"logStatusError".as_ptr(), c"logStatusDiscard".as_ptr()];
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, fmi2True, 2, status.as_ptr()),
            fmi2OK
        );
        // Integer, Boolean, String
        let model = 0;
        assert_eq!((a.fmi2SetInteger)(f.c, &VR_MESH_MODEL, 1, &model), fmi2OK);
        // outside a declared range (ust.b: min 0, max 1): refused by the layer at once
        let b = 2.0;
        assert_eq!((a.fmi2SetReal)(f.c, &VR_UST_B, 1, &b), fmi2Error);
        assert!(f.sink.contains("outside [0, 1]"), "{}", f.sink.dump());
        // an unknown mesh.model code is accepted here and refused by the model at
        // fmi2ExitInitializationMode (see bad_parameters_...); put a valid one back
        let unknown = 7;
        assert_eq!((a.fmi2SetInteger)(f.c, &VR_MESH_MODEL, 1, &unknown), fmi2OK);
        assert_eq!((a.fmi2SetInteger)(f.c, &VR_MESH_MODEL, 1, &model), fmi2OK);
        assert_eq!(
            (a.fmi2SetBoolean)(f.c, std::ptr::null(), 0, std::ptr::null()),
            fmi2OK
        );
        let s = [c"".as_ptr()];
        assert_eq!(
            (a.fmi2SetString)(f.c, &VR_MODEL_CONFIG, 1, s.as_ptr()),
            fmi2OK
        );
        f.init();
        let mut i = [0i32; 2];
        let vrs = [VR_SHAFT_ELEMENTS, VR_MESH_MODEL];
        assert_eq!(
            (a.fmi2GetInteger)(f.c, vrs.as_ptr(), 2, i.as_mut_ptr()),
            fmi2OK
        );
        assert_eq!(i, [8, 0]);
        let mut b = [0i32; 0];
        assert_eq!(
            (a.fmi2GetBoolean)(f.c, std::ptr::null(), 0, b.as_mut_ptr()),
            fmi2OK
        );
        let mut b1 = [0i32];
        assert_eq!(
            (a.fmi2GetBoolean)(f.c, &VR_SHAFT_ELEMENTS, 1, b1.as_mut_ptr()),
            fmi2Error
        );
        let mut sp: [fmi2String; 1] = [std::ptr::null()];
        assert_eq!(
            (a.fmi2GetString)(f.c, &VR_MODEL_CONFIG, 1, sp.as_mut_ptr()),
            fmi2OK
        );
        assert_eq!(CStr::from_ptr(sp[0]).to_str().unwrap(), "");
        // strings set after init: model.config is fixed
        let s = [c"{}".as_ptr()];
        assert_eq!(
            (a.fmi2SetString)(f.c, &VR_MODEL_CONFIG, 1, s.as_ptr()),
            fmi2Error
        );
        // unsupported / not-applicable functions
        let mut d = 0.0;
        let dv = 1.0;
        assert_eq!(
            (a.fmi2GetDirectionalDerivative)(f.c, &VR_GEAR1_Y, 1, &VR_INPUT_TORQUE, 1, &dv, &mut d),
            fmi2Error
        );
        assert!(f.sink.contains("providesDirectionalDerivative"));
        assert_eq!((a.fmi2CancelStep)(f.c), fmi2Error);
        let mut st = fmi2OK;
        assert_eq!(
            (a.fmi2GetStatus)(f.c, fmi2DoStepStatus, &mut st),
            fmi2Discard
        );
        let mut iv = 0;
        assert_eq!(
            (a.fmi2GetIntegerStatus)(f.c, fmi2DoStepStatus, &mut iv),
            fmi2Discard
        );
        let mut sv: fmi2String = std::ptr::null();
        assert_eq!(
            (a.fmi2GetStringStatus)(f.c, fmi2PendingStatus, &mut sv),
            fmi2Discard
        );
        let mut bv = 0;
        assert_eq!(
            (a.fmi2GetBooleanStatus)(f.c, fmi2Terminated, &mut bv),
            fmi2Discard
        );
        assert_eq!((a.fmi2GetBooleanStatus)(f.c, 99, &mut bv), fmi2Error);
        // input and output derivatives
        let (o1, o2, slope) = (1, 2, 100.0);
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(f.c, &VR_INPUT_TORQUE, 1, &o1, &slope),
            fmi2OK
        );
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(f.c, &VR_INPUT_TORQUE, 1, &o2, &slope),
            fmi2Error
        );
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(f.c, &VR_GEAR1_Y, 1, &o1, &slope),
            fmi2Error
        );
        let nan = f64::NAN;
        assert_eq!(
            (a.fmi2SetRealInputDerivatives)(f.c, &VR_INPUT_TORQUE, 1, &o1, &nan),
            fmi2Error
        );
        assert_eq!(f.step(0.0, H), fmi2OK);
        let gears = [
            VR_GEAR1_X,
            VR_GEAR1_Y,
            VR_GEAR1_Z,
            VR_GEAR2_THETA_X,
            VR_GEAR2_THETA_Z,
        ];
        let orders = [1; 5];
        let mut der = [f64::NAN; 5];
        assert_eq!(
            (a.fmi2GetRealOutputDerivatives)(
                f.c,
                gears.as_ptr(),
                5,
                orders.as_ptr(),
                der.as_mut_ptr()
            ),
            fmi2OK
        );
        assert!(der.iter().all(|x| x.is_finite()));
        let mut d2 = [f64::NAN];
        assert_eq!(
            (a.fmi2GetRealOutputDerivatives)(f.c, &VR_GEAR1_Y, 1, &o2, d2.as_mut_ptr()),
            fmi2Error
        );
        assert_eq!(
            (a.fmi2GetRealOutputDerivatives)(f.c, &VR_INPUT_TORQUE, 1, &o1, d2.as_mut_ptr()),
            fmi2Error
        );
        assert!(d2[0].is_nan(), "no partial success");
    }
}

#[test]
fn illegal_call_sequences() {
    let a = api();
    let f = new_fmu();
    unsafe {
        assert_eq!(f.step(0.0, H), fmi2Error);
        assert!(
            f.sink.contains("fmi2DoStep: illegal call sequence"),
            "{}",
            f.sink.dump()
        );
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), fmi2Error);
        assert_eq!((a.fmi2Terminate)(f.c), fmi2Error);
        let mut t = 0.0;
        assert_eq!(
            (a.fmi2GetRealStatus)(f.c, fmi2LastSuccessfulTime, &mut t),
            fmi2Error
        );
        // a rejected call changes nothing: the normal sequence still works
        f.init();
        assert_eq!((a.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2Error);
        assert_eq!(f.step(0.0, H), fmi2OK);
        assert_eq!((a.fmi2Terminate)(f.c), fmi2OK);
        assert_eq!((a.fmi2Terminate)(f.c), fmi2Error);
        assert_eq!(f.set(VR_INPUT_TORQUE, 1.0), fmi2Error);
    }
    assert!(
        !f.sink
            .0
            .lock()
            .unwrap()
            .iter()
            .any(|(_, _, m)| m.starts_with("BAD FORMAT")),
        "the logger is always called with \"%s\""
    );
}

#[test]
fn null_pointers() {
    let a = api();
    let f = new_fmu();
    unsafe {
        assert_eq!((a.fmi2DoStep)(std::ptr::null_mut(), 0.0, H, 0), fmi2Error);
        assert_eq!((a.fmi2Reset)(std::ptr::null_mut()), fmi2Error);
        (a.fmi2FreeInstance)(std::ptr::null_mut());
        f.init();
        let mut v = [0.0];
        assert_eq!(
            (a.fmi2GetReal)(f.c, std::ptr::null(), 1, v.as_mut_ptr()),
            fmi2Error
        );
        assert_eq!(
            (a.fmi2GetReal)(f.c, &VR_GEAR1_Y, 1, std::ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            (a.fmi2SetReal)(f.c, &VR_INPUT_TORQUE, 1, std::ptr::null()),
            fmi2Error
        );
        let s = [std::ptr::null::<c_char>()];
        assert_eq!(
            (a.fmi2SetString)(f.c, &VR_MODEL_CONFIG, 1, s.as_ptr()),
            fmi2Error
        );
        assert_eq!((a.fmi2GetFMUstate)(f.c, std::ptr::null_mut()), fmi2Error);
        assert_eq!((a.fmi2SetFMUstate)(f.c, std::ptr::null_mut()), fmi2Error);
        assert_eq!((a.fmi2FreeFMUstate)(f.c, std::ptr::null_mut()), fmi2OK);
        let mut null_state: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!((a.fmi2FreeFMUstate)(f.c, &mut null_state), fmi2OK);
        assert_eq!(
            (a.fmi2SerializedFMUstateSize)(f.c, std::ptr::null_mut(), std::ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            (a.fmi2GetRealStatus)(f.c, fmi2LastSuccessfulTime, std::ptr::null_mut()),
            fmi2Error
        );
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, 1, 1, std::ptr::null()),
            fmi2Error
        );
        assert!(f.sink.contains("must not be NULL"));
        assert_eq!(f.step(0.0, H), fmi2OK, "still usable");
    }
}

#[test]
fn invalid_value_references_and_no_partial_success() {
    let f = new_fmu();
    f.init();
    let a = api();
    let vrs = [VR_GEAR1_Y, 9999];
    let mut v = [-7.0, -7.0];
    unsafe {
        assert_eq!(
            (a.fmi2GetReal)(f.c, vrs.as_ptr(), 2, v.as_mut_ptr()),
            fmi2Error
        );
    }
    assert_eq!(v, [-7.0, -7.0], "nothing written on failure");
    assert!(f.sink.contains("value reference 9999"), "{}", f.sink.dump());
    assert_eq!(f.set(4242, 1.0), fmi2Error);
    assert!(f.sink.contains("value reference 4242"));
    // an Integer value reference used as Real
    assert_eq!(f.get(&[VR_SHAFT_ELEMENTS]), Err(fmi2Error));
}

#[test]
fn non_finite_inputs_and_forbidden_sets_leave_the_instance_unchanged() {
    let f = new_fmu();
    f.init();
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(f.set(VR_INPUT_TORQUE, bad), fmi2Error);
    }
    // a call with one good and one bad value applies neither
    let a = api();
    let vrs = [VR_INPUT_TORQUE, VR_INPUT_SPEED];
    let vals = [500.0, f64::NAN];
    assert_eq!(
        unsafe { (a.fmi2SetReal)(f.c, vrs.as_ptr(), 2, vals.as_ptr()) },
        fmi2Error
    );
    assert_eq!(
        f.get(&[VR_INPUT_TORQUE, VR_INPUT_SPEED]).unwrap(),
        vec![126.0, 10000.0]
    );
    assert!(f.sink.contains("is not finite"));
    assert_eq!(f.set(VR_GEAR1_Y, 1.0), fmi2Error, "outputs cannot be set");
    assert_eq!(
        f.set(VR_MESH_FREQUENCY, 1.0),
        fmi2Error,
        "calculated parameters cannot be set"
    );
    assert_eq!(
        f.set(VR_SHAFT_LENGTH, 2.0),
        fmi2Error,
        "fixed parameter after init"
    );
    assert!(f.sink.contains("fixed parameter"));
    assert_eq!(f.get(&[VR_SHAFT_LENGTH]).unwrap(), vec![1.0]);
    assert_eq!(f.set(VR_INPUT_TORQUE, 130.0), fmi2OK, "inputs can be set");
}

#[test]
fn communication_point_and_step_size_checks() {
    let f = new_fmu();
    f.init();
    assert_eq!(f.step(0.0, H), fmi2OK);
    let before = f.get(&outputs()).unwrap();
    assert_eq!(f.step(0.5, H), fmi2Error, "wrong communication point");
    assert!(f.sink.contains("currentCommunicationPoint"));
    assert_eq!(f.step(H, 0.0), fmi2Error);
    assert_eq!(f.step(H, -H), fmi2Error);
    assert_eq!(f.step(H, f64::NAN), fmi2Error);
    assert_eq!(f.step(H, f64::INFINITY), fmi2Error);
    assert_eq!(f.step(f64::NAN, H), fmi2Error);
    assert_eq!(f.get(&outputs()).unwrap(), before, "instance unchanged");
    // within the tolerance 1e-9·max(1,|t|)
    assert_eq!(f.step(H * (1.0 + 1e-12), H), fmi2OK);
    // variable step sizes
    assert_eq!(f.step(2.0 * H, 0.5 * H), fmi2OK);
    assert_eq!(f.step(2.5 * H, 3.0 * H), fmi2OK);
}

#[test]
fn stop_time_is_enforced() {
    let a = api();
    let f = new_fmu();
    unsafe {
        assert_eq!(
            (a.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 1, 2.0 * H),
            fmi2OK
        );
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), PAPER_INIT);
    }
    assert_eq!(f.step(0.0, 3.0 * H), fmi2Error);
    assert_eq!(f.step(0.0, 2.0 * H), fmi2OK);
}

#[test]
fn state_get_set_and_serialize_continue_bit_identically() {
    let f = new_fmu();
    f.init();
    run(&f, 0.0, H, 5);
    let s = f.get_state();
    let bytes = f.serialize(s);
    let reference = run(&f, 5.0 * H, H, 8);

    // SetFMUstate on the same instance
    assert_eq!(unsafe { (api().fmi2SetFMUstate)(f.c, s) }, fmi2OK);
    assert_eq!(run(&f, 5.0 * H, H, 8), reference);

    // GetFMUstate into an existing state overwrites it
    let mut s2 = s;
    assert_eq!(unsafe { (api().fmi2GetFMUstate)(f.c, &mut s2) }, fmi2OK);
    assert_eq!(s2, s);
    f.free_state(s);

    // deserialized into a fresh, uninitialized instance: the model is rebuilt, and reports
    // its configuration's validity warnings as the first instance did at initialization
    let g = new_fmu();
    let d = g.deserialize(&bytes).unwrap();
    assert_eq!(
        unsafe { (api().fmi2SetFMUstate)(g.c, d) },
        PAPER_INIT,
        "{}",
        g.sink.dump()
    );
    assert_eq!(run(&g, 5.0 * H, H, 8), reference);
    assert_eq!(g.serialize(d), bytes, "serialization is deterministic");
    g.free_state(d);
}

#[test]
fn state_of_an_instantiated_fmu_round_trips() {
    let f = new_fmu();
    assert_eq!(f.set(VR_INPUT_TORQUE, 50.0), fmi2OK);
    let s = f.get_state();
    assert_eq!(f.set(VR_INPUT_TORQUE, 60.0), fmi2OK);
    assert_eq!(unsafe { (api().fmi2SetFMUstate)(f.c, s) }, fmi2OK);
    f.init();
    assert_eq!(f.get(&[VR_INPUT_TORQUE]).unwrap(), vec![50.0]);
    f.free_state(s);
}

#[test]
fn garbage_truncated_and_foreign_states_are_refused() {
    let f = new_fmu();
    f.init();
    run(&f, 0.0, H, 2);
    let s = f.get_state();
    let bytes = f.serialize(s);
    f.free_state(s);
    assert_eq!(f.deserialize(&[]), Err(fmi2Error));
    assert_eq!(
        f.deserialize(b"garbage garbage garbage garbage"),
        Err(fmi2Error)
    );
    assert!(f.sink.contains("bad magic"));
    for n in [1, 8, 12, 20, bytes.len() / 2, bytes.len() - 1] {
        assert_eq!(
            f.deserialize(&bytes[..n]),
            Err(fmi2Error),
            "truncated to {n}"
        );
    }
    assert!(f.sink.contains("truncated"));
    let mut corrupt = bytes.clone();
    let mid = corrupt.len() - 20;
    corrupt[mid] ^= 1;
    assert_eq!(f.deserialize(&corrupt), Err(fmi2Error));
    assert!(f.sink.contains("checksum"));
    // same layout, another FMU's GUID (checksum recomputed so only the GUID differs)
    let mut foreign = bytes.clone();
    foreign[17] = if foreign[17] == b'0' { b'1' } else { b'0' };
    let n = foreign.len() - 8;
    let sum = fmi_export::snapshot::fnv1a_64(&foreign[..n]);
    foreign[n..].copy_from_slice(&sum.to_le_bytes());
    assert_eq!(f.deserialize(&foreign), Err(fmi2Error));
    assert!(f.sink.contains("GUID"), "{}", f.sink.dump());
    // a wrong buffer size for SerializeFMUstate
    let s = f.get_state();
    let mut small = vec![0u8; 4];
    assert_eq!(
        unsafe { (api().fmi2SerializeFMUstate)(f.c, s, small.as_mut_ptr() as *mut c_char, 4) },
        fmi2Error
    );
    // a pointer that is not an FMU state
    let mut not_a_state = [0u64; 8];
    assert_eq!(
        unsafe { (api().fmi2SetFMUstate)(f.c, not_a_state.as_mut_ptr() as fmi2FMUstate) },
        fmi2Error
    );
    f.free_state(s);
    assert_eq!(f.step(2.0 * H, H), fmi2OK, "still usable");
}

#[test]
fn many_instances_are_independent() {
    let fmus: Vec<Fmu> = (0..16).map(|_| new_fmu()).collect();
    for (i, f) in fmus.iter().enumerate() {
        assert_eq!(f.set(VR_INPUT_TORQUE, 100.0 + 10.0 * i as f64), fmi2OK);
        f.init();
    }
    for k in 0..5 {
        for f in &fmus {
            assert_eq!(f.step(k as f64 * H, H), fmi2OK);
        }
    }
    let solo = new_fmu();
    assert_eq!(solo.set(VR_INPUT_TORQUE, 100.0 + 10.0 * 3.0), fmi2OK);
    solo.init();
    for k in 0..5 {
        assert_eq!(solo.step(k as f64 * H, H), fmi2OK);
    }
    assert_eq!(
        fmus[3].get(&outputs()).unwrap(),
        solo.get(&outputs()).unwrap()
    );
    assert_ne!(
        fmus[0].get(&outputs()).unwrap(),
        fmus[15].get(&outputs()).unwrap()
    );
}

#[test]
fn instance_created_on_one_thread_is_stepped_on_another() {
    let f = new_fmu();
    f.init();
    let reference = {
        let g = new_fmu();
        g.init();
        run(&g, 0.0, H, 4)
    };
    let rows = std::thread::spawn(move || {
        let rows = run(&f, 0.0, H, 4);
        drop(f); // freed on this thread too
        rows
    })
    .join()
    .unwrap();
    assert_eq!(rows, reference);
}

#[test]
fn instantiate_refusals() {
    let (c, sink) = instantiate_with(fmi2ModelExchange, GUID, None, false);
    assert!(c.is_null());
    assert!(
        sink.contains("fmi2ModelExchange is refused"),
        "{}",
        sink.dump()
    );
    let (c, sink) = instantiate_with(
        fmi2CoSimulation,
        "{00000000-0000-0000-0000-000000000000}",
        None,
        false,
    );
    assert!(c.is_null());
    assert!(sink.contains("does not match this FMU's GUID"));
    let (c, _) = instantiate_with(7, GUID, None, false);
    assert!(c.is_null());
    // NULL logger or NULL callbacks: NULL instance, nothing to report to
    let guid = CString::new(GUID).unwrap();
    let cbs = fmi2CallbackFunctions {
        logger: None,
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: std::ptr::null_mut(),
    };
    let a = api();
    unsafe {
        let c = (a.fmi2Instantiate)(
            c"x".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cbs,
            0,
            0,
        );
        assert!(c.is_null());
        let c = (a.fmi2Instantiate)(
            c"x".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            0,
            0,
        );
        assert!(c.is_null());
    }
}

#[test]
fn resource_locations() {
    for loc in [
        "file:///tmp/some%20dir/resources",
        "file:/tmp/resources",
        "file:////tmp/resources",
        "file://localhost/tmp/resources/",
        "",
    ] {
        let (c, sink) = instantiate_with(fmi2CoSimulation, GUID, Some(loc), false);
        assert!(!c.is_null(), "{loc}");
        assert!(!sink.contains("not usable"), "{loc}: {}", sink.dump());
        unsafe { (api().fmi2FreeInstance)(c) };
    }
    // unusable: a warning, and the instance works without resources
    let (c, sink) = instantiate_with(fmi2CoSimulation, GUID, Some("http://example.com/r"), false);
    assert!(!c.is_null());
    assert!(sink.contains("not usable"));
    unsafe { (api().fmi2FreeInstance)(c) };
}

#[test]
fn logging_on_reports_calls_and_events() {
    let (c, sink) = instantiate_with(fmi2CoSimulation, GUID, None, true);
    let f = Fmu { c, sink };
    f.init();
    assert_eq!(f.step(0.0, H), fmi2OK);
    let log = f.sink.0.lock().unwrap();
    assert!(
        log.iter()
            .any(|(_, cat, m)| cat == "logCalls" && m == "fmi2DoStep")
    );
    assert!(
        log.iter()
            .any(|(_, cat, m)| cat == "logEvents" && m.contains("initialized"))
    );
}

// ---- Physics through the ABI ---------------------------------------------------------

use helical_gear_rotor::RotorSpec;
use helical_gear_rotor::simulation::{Inputs, Simulation, SimulationOptions};
use helical_gear_rotor::strength::shaft::{ShaftStress, StressOptions, stress_maxima};

const RPM: f64 = std::f64::consts::PI / 30.0;

/// The paper case driven directly through the library, as the FMU builds it by default.
fn paper_simulation() -> Simulation {
    Simulation::new(
        &RotorSpec::paper(),
        SimulationOptions::default(),
        126.0,
        10_000.0 * RPM,
    )
    .unwrap()
}

fn torque_signal(t: f64) -> f64 {
    126.0 + 12.6 * (2.0 * std::f64::consts::PI * 32.0 * t).sin()
}

fn resources_uri() -> String {
    format!("file://{}/resources", env!("CARGO_MANIFEST_DIR"))
}

#[test]
fn calculated_parameters_equal_the_library() {
    let f = new_fmu();
    f.init();
    let sim = paper_simulation();
    let mesh = sim.mesh().unwrap();
    let v = f
        .get(&[
            VR_MESH_FREQUENCY,
            VR_MESH_CONTACT_RATIO,
            VR_MESH_OVERLAP_RATIO,
            VR_MESH_STIFFNESS_MEAN,
        ])
        .unwrap();
    assert!(
        (v[0] - 2833.333333333333).abs() < 1e-9,
        "mesh.frequency {}",
        v[0]
    );
    assert_eq!(v[1], mesh.geometry.transverse_contact_ratio);
    assert!((v[1] - 1.515).abs() < 5e-3, "contact ratio {}", v[1]);
    assert_eq!(v[2], mesh.geometry.overlap_ratio);
    assert!((v[2] - 1.089).abs() < 5e-3, "overlap ratio {}", v[2]);
    assert_eq!(v[3], mesh.stiffness.mean());
    let modal: Vec<u32> = (VR_MODAL_F1..=VR_MODAL_F10).collect();
    let fm = f.get(&modal).unwrap();
    assert_eq!(fm[0], sim.natural_frequencies()[0]);
    assert_eq!(&fm[..], &sim.natural_frequencies()[..10]);
    assert!(fm.windows(2).all(|w| w[0] <= w[1]) && fm[0] > 0.0, "{fm:?}");
    // The damping ratios of the same modes, damped, at the start speed.
    let zeta: Vec<u32> = (VR_MODAL_ZETA1..=VR_MODAL_ZETA10).collect();
    let fz = f.get(&zeta).unwrap();
    assert_eq!(&fz[..], &sim.damping_ratios(10_000.0 * RPM)[..10]);
    assert!(fz.iter().all(|&z| z > 0.0 && z < 0.1), "{fz:?}");
}

#[test]
fn do_steps_equal_driving_the_simulation_directly() {
    let f = new_fmu();
    f.init();
    let mut sim = paper_simulation();
    let opts = StressOptions::default();
    let (mut t, h) = (0.0, H);
    for k in 0..20 {
        let torque = torque_signal(t);
        assert_eq!(f.set(VR_INPUT_TORQUE, torque), fmi2OK);
        // a slope on the last steps: the FMU ramps it like Simulation's torque_rate
        let rate = if k >= 15 { 2.0e4 } else { 0.0 };
        if rate != 0.0 {
            let order = 1;
            let st = unsafe {
                (api().fmi2SetRealInputDerivatives)(f.c, &VR_INPUT_TORQUE, 1, &order, &rate)
            };
            assert_eq!(st, fmi2OK);
        }
        assert_eq!(f.step(t, h), fmi2OK, "{}", f.sink.dump());
        sim.set_inputs(Inputs {
            torque,
            speed: 10_000.0 * RPM,
            torque_rate: rate,
            speed_rate: 0.0,
            ..Inputs::default()
        })
        .unwrap();
        t += h;
        sim.advance_to(t).unwrap();
        let o = sim.outputs();
        let gears: Vec<u32> = (VR_GEAR1_X..=VR_GEAR2_THETA_Z).collect();
        let expected: Vec<f64> = o.gear1.iter().chain(&o.gear2).copied().collect();
        assert_eq!(f.get(&gears).unwrap(), expected, "step {k}");
        let bearings: Vec<u32> = (VR_BEARING1_FY..=VR_BEARING4_FZ).collect();
        let expected: Vec<f64> = o.bearing_forces.iter().flatten().copied().collect();
        assert_eq!(f.get(&bearings).unwrap(), expected);
        assert_eq!(
            f.get(&[
                VR_MESH_STIFFNESS,
                VR_MESH_FORCE,
                VR_MESH_DTE,
                VR_OUTPUT_TORQUE
            ])
            .unwrap(),
            vec![o.mesh_stiffness, o.mesh_force, o.dte, o.output_torque]
        );
        // first derivatives of the gear displacements are their velocities
        let orders = vec![1; gears.len()];
        let mut der = vec![f64::NAN; gears.len()];
        let st = unsafe {
            (api().fmi2GetRealOutputDerivatives)(
                f.c,
                gears.as_ptr(),
                gears.len(),
                orders.as_ptr(),
                der.as_mut_ptr(),
            )
        };
        assert_eq!(st, fmi2OK);
        let vel: Vec<f64> = o
            .gear1_velocity
            .iter()
            .chain(&o.gear2_velocity)
            .copied()
            .collect();
        assert_eq!(der, vel);
    }
    let m = stress_maxima(sim.model(), &sim.state().q, &opts).unwrap();
    let s = f
        .get(&[
            VR_STRESS_VON_MISES_MAX,
            VR_STRESS_TWIN_SHEAR_MAX,
            VR_STRESS_UNIFIED_MAX,
            VR_STRESS_TRESCA_MAX,
            VR_STRESS_SAFETY_FACTOR,
        ])
        .unwrap();
    assert_eq!(
        s,
        vec![
            m.von_mises.value,
            m.twin_shear.value,
            m.unified.value,
            m.tresca.value,
            835e6 / m.unified.value
        ]
    );
    assert!(s[0] > 1e8 && s[4] > 1.0, "loaded shafts: {s:?}");
    assert_eq!(
        f.get(&[VR_STRESS_VON_MISES_MAX]).unwrap()[0],
        s[0],
        "cached"
    );
    // The fatigue safety is the library's for the same state (tests/physics/shaft_stress.rs checks
    // the library against beam theory); between 0.5 and the yield factor for this state.
    let fatigue = ShaftStress::new(sim.model(), &opts)
        .unwrap()
        .fatigue(&sim.state().q)
        .unwrap();
    let n = f.get(&[VR_STRESS_FATIGUE_SAFETY]).unwrap()[0];
    assert_eq!(n, fatigue.state.safety);
    assert!(n > 0.5 && n < s[4], "fatigue safety {n}, yield {}", s[4]);
}

/// Sets one bad parameter, expects fmi2Error at ExitInitializationMode with `expect` in
/// the log, then applies `fix` and expects the instance to initialize and step.
fn bad_parameter_case(
    resources: Option<&str>,
    set: impl Fn(&Fmu) -> fmi2Status,
    expect: &[&str],
    fix: impl Fn(&Fmu) -> fmi2Status,
) {
    let a = api();
    let (c, sink) = instantiate_with(fmi2CoSimulation, GUID, resources, false);
    assert!(!c.is_null());
    let f = Fmu { c, sink };
    unsafe {
        assert_eq!((a.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
        assert_eq!(set(&f), fmi2OK, "the layer accepts the value");
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), fmi2Error);
        for e in expect {
            assert!(f.sink.contains(e), "{e:?} not in {}", f.sink.dump());
        }
        if std::env::var_os("HGR_SHOW_LOG").is_some() {
            eprintln!("{}", f.sink.dump());
        }
        assert_eq!(fix(&f), fmi2OK);
        assert_eq!(
            (a.fmi2ExitInitializationMode)(f.c),
            PAPER_INIT,
            "{}",
            f.sink.dump()
        );
    }
    assert_eq!(f.step(0.0, H), fmi2OK);
    assert!(f.get(&outputs()).unwrap().iter().all(|x| x.is_finite()));
}

#[test]
fn bad_parameters_fail_initialization_naming_the_parameter() {
    bad_parameter_case(
        None,
        |f| f.set(VR_SHAFT_RADIUS, -1.0),
        &["shaft.radius = -1: must be positive"],
        |f| f.set(VR_SHAFT_RADIUS, 0.015),
    );
    bad_parameter_case(
        None,
        |f| f.set(VR_MATERIAL_NU, 0.6),
        &["material.nu = 0.6", "(-1, 0.5)"],
        |f| f.set(VR_MATERIAL_NU, 0.3),
    );
    bad_parameter_case(
        None,
        |f| set_int(f, VR_MESH_MODEL, 7),
        &["mesh.model = 7", "unknown code"],
        |f| set_int(f, VR_MESH_MODEL, 1),
    );
    bad_parameter_case(
        None,
        |f| set_int(f, VR_SHAFT_ELEMENTS, 3),
        &["shaft.elements = 3", "even"],
        |f| set_int(f, VR_SHAFT_ELEMENTS, 8),
    );
    bad_parameter_case(
        None,
        |f| set_int(f, VR_UNBALANCE_MODEL, -1),
        &["unbalance.model = -1"],
        |f| set_int(f, VR_UNBALANCE_MODEL, 2),
    );
    bad_parameter_case(
        None,
        |f| f.set(VR_NEWMARK_GAMMA, 0.4),
        &["newmark.gamma = 0.4"],
        |f| f.set(VR_NEWMARK_GAMMA, 0.5),
    );
    // a pair that cannot mesh: the library's geometry error with the parameters' context
    bad_parameter_case(
        None,
        |f| set_int(f, VR_GEAR1_TEETH, 5),
        &["gear_pair.gears", "gear1.teeth"],
        |f| set_int(f, VR_GEAR1_TEETH, 17),
    );
    let res = resources_uri();
    bad_parameter_case(
        Some(&res),
        |f| set_str(f, VR_MODEL_CONFIG, "missing.json"),
        &[
            "model.config = \"missing.json\"",
            concat!("resources", "/missing.json"),
        ],
        |f| set_str(f, VR_MODEL_CONFIG, ""),
    );
    // no resources directory: a relative model.config cannot be resolved
    bad_parameter_case(
        None,
        |f| set_str(f, VR_MODEL_CONFIG, "paper_case.json"),
        &["model.config = \"paper_case.json\"", "resources"],
        |f| set_str(f, VR_MODEL_CONFIG, ""),
    );
    // a malformed file: the message names the path and the line
    let dir = std::env::temp_dir().join(format!("hgr_abi_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{\n  \"shafts\": [\n    oops\n  ]\n}\n").unwrap();
    let bad = bad.to_str().unwrap().to_owned();
    bad_parameter_case(
        None,
        |f| set_str(f, VR_MODEL_CONFIG, &bad),
        &["model.config", "bad.json", "line 3"],
        |f| set_str(f, VR_MODEL_CONFIG, ""),
    );
    std::fs::remove_dir_all(&dir).ok();
}

/// Outputs after `n` steps of the torque signal, as bit patterns.
fn run_signal(f: &Fmu, n: usize) -> Vec<Vec<u64>> {
    let outs = outputs();
    let mut t = 0.0;
    (0..n)
        .map(|_| {
            assert_eq!(f.set(VR_INPUT_TORQUE, torque_signal(t)), fmi2OK);
            assert_eq!(f.step(t, H), fmi2OK, "{}", f.sink.dump());
            t += H;
            f.get(&outs).unwrap().iter().map(|x| x.to_bits()).collect()
        })
        .collect()
}

#[test]
fn model_config_paper_case_equals_the_parameters() {
    let reference = {
        let f = new_fmu();
        f.init();
        run_signal(&f, 6)
    };
    let res = resources_uri();
    let relative = {
        let (c, sink) = instantiate_with(fmi2CoSimulation, GUID, Some(&res), false);
        let f = Fmu { c, sink };
        assert_eq!(set_str(&f, VR_MODEL_CONFIG, "paper_case.json"), fmi2OK);
        f.init();
        run_signal(&f, 6)
    };
    assert_eq!(relative, reference);
    let absolute = {
        let f = new_fmu();
        let path = format!("{}/resources/paper_case.json", env!("CARGO_MANIFEST_DIR"));
        assert_eq!(set_str(&f, VR_MODEL_CONFIG, &path), fmi2OK);
        // overridden parameters are not used: a bad shaft.radius does not matter
        assert_eq!(f.set(VR_SHAFT_RADIUS, -1.0), fmi2OK);
        f.init();
        run_signal(&f, 6)
    };
    assert_eq!(absolute, reference);
}

#[test]
fn a_diverging_step_is_discarded_and_rolled_back() {
    let f = new_fmu();
    f.init();
    run_signal(&f, 2);
    let before = f.get(&outputs()).unwrap();
    let s = f.get_state();
    assert_eq!(f.set(VR_INPUT_TORQUE, 1e15), fmi2OK);
    assert_eq!(f.step(2.0 * H, H), fmi2Discard);
    assert!(f.sink.contains("diverged"), "{}", f.sink.dump());
    assert_eq!(f.get(&outputs()).unwrap(), before, "rolled back");
    let mut t = 0.0;
    unsafe {
        assert_eq!(
            (api().fmi2GetRealStatus)(f.c, fmi2LastSuccessfulTime, &mut t),
            fmi2OK
        );
        assert_eq!((api().fmi2SetFMUstate)(f.c, s), fmi2OK);
    }
    assert_eq!(t, 2.0 * H);
    assert_eq!(f.set(VR_INPUT_TORQUE, 126.0), fmi2OK);
    assert_eq!(f.step(2.0 * H, H), fmi2OK, "usable after restoring a state");
    f.free_state(s);
}

#[test]
fn start_time_and_speed_change() {
    let a = api();
    let f = new_fmu();
    unsafe {
        assert_eq!((a.fmi2SetupExperiment)(f.c, 0, 0.0, 2.5, 0, 0.0), fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), PAPER_INIT);
    }
    assert_eq!(f.step(2.5, H), fmi2OK);
    assert_eq!(f.set(VR_INPUT_SPEED, 8000.0), fmi2OK);
    assert_eq!(f.step(2.5 + H, H), fmi2OK);
    assert!(f.get(&outputs()).unwrap().iter().all(|x| x.is_finite()));
}

#[test]
fn validity_warnings_at_initialization() {
    // The paper's case: both checks fail, each logged once with status fmi2Warning.
    let f = new_fmu();
    let a = api();
    unsafe {
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), fmi2Warning);
    }
    let warnings: Vec<String> = f
        .sink
        .lines()
        .into_iter()
        .filter(|(s, _, _)| *s == fmi2Warning)
        .map(|(_, _, m)| m)
        .collect();
    assert_eq!(warnings.len(), 2, "{}", f.sink.dump());
    assert!(warnings[0].contains("9.001 mm") && warnings[0].contains("working depth 6.000 mm"));
    assert!(
        warnings[1].contains("θx = 1.135 rad at node 1"),
        "{warnings:?}"
    );
    assert_eq!(f.step(0.0, H), fmi2OK, "the warnings are given once");

    // Shafts of 30 mm radius pass both checks: fmi2OK, nothing logged.
    let g = new_fmu();
    unsafe {
        assert_eq!((a.fmi2EnterInitializationMode)(g.c), fmi2OK);
        assert_eq!(g.set(VR_SHAFT_RADIUS, 0.03), fmi2OK);
        assert_eq!(
            (a.fmi2ExitInitializationMode)(g.c),
            fmi2OK,
            "{}",
            g.sink.dump()
        );
    }
    assert!(g.sink.lines().is_empty(), "{}", g.sink.dump());
}

#[test]
fn an_aliasing_solver_dt_warns_once_naming_both_numbers() {
    // 1e-4 s at 10,000 rpm: 3.53 steps per 3.53e-4 s mesh period.
    let f = new_fmu();
    let a = api();
    unsafe {
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
        assert_eq!(f.set(VR_SOLVER_DT, 1e-4), fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), PAPER_INIT);
    }
    let before = f.sink.lines().len();
    assert_eq!(f.step(0.0, 1e-3), fmi2Warning);
    let lines = f.sink.lines();
    assert_eq!(lines.len(), before + 1, "{}", f.sink.dump());
    let m = &lines[before].2;
    assert!(
        m.contains("solver.dt = 1e-4 s gives 3.53 internal steps per mesh period at 10000.0 rpm")
            && m.contains("fewer than 10"),
        "{m}"
    );
    assert_eq!(f.step(1e-3, 1e-3), fmi2OK, "once");
    // The automatic step never warns: at 10,000 rpm it keeps 20 steps per period.
    let g = new_fmu();
    g.init();
    let n = g.sink.lines().len();
    assert_eq!(g.step(0.0, 1e-3), fmi2OK);
    assert_eq!(g.sink.lines().len(), n);
}

#[test]
fn torque_driven_fmu_integrates_its_own_speed() {
    // Through the C ABI: drive.mode 1 from 1,000 rpm under 126 N·m against a load torque of
    // 150 N·m with 0.5 kg·m² on the load. The library's rigid-train reference
    // (tests/physics/drive_modes.rs) gives J_eq = 0.13943 + 0.5·(17/60)² kg·m²; here the ports:
    // the speed rises at a = (126 − 150·17/60)/J_eq, input_speed set later is ignored, the
    // state round trip carries the speed.
    let f = new_fmu();
    let a = api();
    unsafe {
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
    }
    assert_eq!(set_int(&f, VR_DRIVE_MODE, 1), fmi2OK);
    assert_eq!(f.set(VR_LOAD_INERTIA, 0.5), fmi2OK);
    assert_eq!(f.set(VR_INPUT_SPEED, 1000.0), fmi2OK);
    assert_eq!(f.set(VR_LOAD_TORQUE, 150.0), fmi2OK);
    unsafe {
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), PAPER_INIT);
    }
    let ratio = 17.0 / 60.0;
    let j = 0.139_432_999_665_597_6 + 0.5 * ratio * ratio;
    let accel = (126.0 - 150.0 * ratio) / j * 30.0 / std::f64::consts::PI; // rpm/s
    let h = 1e-3;
    let mut state = None;
    let mut handed = 0.0;
    for k in 0..200 {
        // A master that keeps writing its own speed: ignored in mode 1.
        assert_eq!(f.set(VR_INPUT_SPEED, 5000.0), fmi2OK);
        assert_eq!(f.step(k as f64 * h, h), fmi2OK, "{}", f.sink.dump());
        if k == 99 {
            state = Some(f.get_state());
        }
        if k >= 100 {
            handed += f.get(&[VR_OUTPUT_TORQUE]).unwrap()[0] / 100.0;
        }
    }
    let v = f
        .get(&[
            VR_DRIVE_SPEED,
            VR_LOAD_SPEED,
            VR_DRIVE_TORQUE,
            VR_OUTPUT_TORQUE,
        ])
        .unwrap();
    let expected = 1000.0 + accel * 0.2;
    eprintln!(
        "mode 1 through the ABI: drive.speed {:.3} rpm (rigid {expected:.3}), load.speed {:.3}, drive.torque {}, output_torque {:.3}",
        v[0], v[1], v[2], v[3]
    );
    // The drive node vibrates torsionally about the rigid speed by ±0.3 rad/s (±3 rpm).
    assert!((v[0] - expected).abs() < 5.0, "{v:?}");
    assert!((v[1] / ratio - expected).abs() < 5.0, "{v:?}");
    assert_eq!(v[2], 126.0, "drive.torque is the input in mode 1");
    // output_torque = T_L + J_L α_L, α_L = a·z1/z2; the node's torsional vibration makes
    // each sample noisy (±20 N·m), the mean over 0.1 s is the rigid value.
    let alpha = accel * std::f64::consts::PI / 30.0 * ratio;
    let rigid = 150.0 + 0.5 * alpha;
    eprintln!("output_torque mean {handed:.3} N·m, rigid {rigid:.3}");
    assert!((handed - rigid).abs() < 0.01 * rigid, "{handed} vs {rigid}");
    // The restored state continues from its own speed, not from any input.
    let s = state.unwrap();
    assert_eq!(unsafe { (a.fmi2SetFMUstate)(f.c, s) }, fmi2OK);
    let back = f.get(&[VR_DRIVE_SPEED]).unwrap()[0];
    assert!((back - (1000.0 + accel * 0.1)).abs() < 5.0, "{back}");
    f.free_state(s);
}
