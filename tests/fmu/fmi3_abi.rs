//! The FMI 3.0 Co-Simulation interface of the cdylib, through its C ABI only
//! (dlopen/dlsym of `libhelical_gear_rotor.so`, as an importer does; `tests/support/fmi3.rs`).
//!
//! * The 3.0 FMU and the 2.0 FMU of the same library agree bit for bit on the paper's case
//!   (same `Instance`, same model: only the C signatures differ), and their FMU states
//!   (one codec) continue bit for bit in a fresh instance of either ABI.
//! * Bad calls get statuses and log lines, never crashes, and follow the FMI 3.0.2 rules:
//!   §2.3.1 (instantiation arguments; every fmi3Error leaves the instance in Terminated,
//!   where Get, the FMU-state functions and Reset remain), §2.2.4 (fmi3Discard leaves the
//!   state as it was), §2.2.7.2 (nValues), §4.2.1 (fmi3DoStep and its output arguments).
//!
//! The random call sequences against a state-machine oracle are `tests/sequences/fmi3.rs`.

#![allow(non_snake_case, non_upper_case_globals, clippy::type_complexity)]

use crate::support::fmi3::*;

/// The communication step of the comparisons \[s\].
const H: f64 = 1e-3;

/// The input torque of the comparisons at `t` \[N·m\]: the paper's 126 N·m with a 10 %
/// ripple at 32 Hz.
fn torque(t: f64) -> f64 {
    126.0 + 12.6 * (2.0 * std::f64::consts::PI * 32.0 * t).sin()
}

fn bits(v: &[f64]) -> Vec<u64> {
    v.iter().map(|x| x.to_bits()).collect()
}

/// `n` steps of [`H`] on the 3.0 instance from `t0` (torque at each step's start); the
/// outputs after each step as bit patterns. Checks fmi3DoStep's output arguments.
fn run3(f: &Fmu3, t0: f64, n: usize) -> (Vec<Vec<u64>>, f64) {
    let outs = outputs3();
    let mut t = t0;
    let mut rows = Vec::with_capacity(n);
    for _ in 0..n {
        assert_eq!(f.set(VR_INPUT_TORQUE, torque(t)), fmi3OK);
        let (s, o) = f.step(t, H);
        assert_eq!(s, fmi3OK, "t = {t}: {}", f.sink.dump());
        assert_eq!(
            o,
            StepOut {
                event_handling_needed: fmi3False,
                terminate_simulation: fmi3False,
                early_return: fmi3False,
                last_successful_time: t + H,
            },
            "t = {t}"
        );
        t += H;
        rows.push(bits(&f.get(&outs).unwrap()));
    }
    (rows, t)
}

/// The same on a 2.0 instance (fmi2SetReal before each fmi2DoStep, no input derivatives:
/// the input is held over the step, as in FMI 3.0 without intermediate update).
fn run2(f: &crate::support::Fmu, t0: f64, n: usize) -> (Vec<Vec<u64>>, f64) {
    let outs = outputs3();
    let mut t = t0;
    let mut rows = Vec::with_capacity(n);
    for _ in 0..n {
        assert_eq!(f.set(VR_INPUT_TORQUE, torque(t)), crate::support::fmi2OK);
        assert_eq!(f.step(t, H), crate::support::fmi2OK, "{}", f.sink.dump());
        t += H;
        rows.push(bits(&f.get(&outs).unwrap()));
    }
    (rows, t)
}

/// Expects `s` to be fmi3Error with a log line (since line `seen`) containing `needle`,
/// then checks FMI 3.0.2 §2.3.1: the instance is in Terminated (fmi3DoStep is an illegal
/// call there); fmi3Reset brings it back to Instantiated.
fn assert_error_terminates(f: &Fmu3, s: fmi3Status, seen: usize, needle: &str) {
    assert_eq!(s, fmi3Error, "{needle}: {}", f.sink.dump());
    assert!(
        f.sink.contains_since(seen, needle),
        "no log line with {needle:?}: {}",
        f.sink.dump()
    );
    let n = f.sink.len();
    let (s, _) = f.step(0.0, H);
    assert_eq!(s, fmi3Error, "after {needle:?}");
    assert!(
        f.sink.contains_since(
            n,
            "fmi3DoStep: illegal call sequence: not allowed in state Terminated"
        ),
        "after {needle:?}: {}",
        f.sink.dump()
    );
    assert_eq!(unsafe { (api3().fmi3Reset)(f.c) }, fmi3OK);
}

#[test]
fn version_and_every_symbol_of_the_header() {
    let a = api3();
    let v = unsafe { CStr::from_ptr((a.fmi3GetVersion)()) };
    assert_eq!(v.to_str().unwrap(), "3.0");
    assert_eq!(
        Api3::COUNT,
        75,
        "fmi3Functions.h of FMI 3.0.2 declares 75 functions"
    );
}

/// FMI 3.0 and FMI 2.0 of one library, paper's case, 0.05 s in steps of 1 ms with a
/// rippled torque: every output equal bit for bit at every communication point.
#[test]
fn fmi3_and_fmi2_runs_of_the_paper_case_are_bit_identical() {
    let f3 = new_fmu3();
    let f2 = crate::support::new_fmu();
    f3.init();
    f2.init();
    let outs = outputs3();
    assert_eq!(outs.len(), 42, "the outputs of MODEL_INFO");
    assert_eq!(
        bits(&f3.get(&outs).unwrap()),
        bits(&f2.get(&outs).unwrap()),
        "at t = 0"
    );
    let (rows3, t3) = run3(&f3, 0.0, 50);
    let (rows2, t2) = run2(&f2, 0.0, 50);
    assert_eq!(t3, t2);
    assert!((t3 - 0.05).abs() < 1e-12);
    for (i, (r3, r2)) in rows3.iter().zip(&rows2).enumerate() {
        for ((vr, a), b) in outs.iter().zip(r3).zip(r2) {
            assert_eq!(
                a,
                b,
                "step {i}: {} (vr {vr}) 3.0 {} ≠ 2.0 {}",
                variable(*vr).unwrap().name,
                f64::from_bits(*a),
                f64::from_bits(*b)
            );
        }
    }
    // the independent variable answers the communication point in both
    assert_eq!(f3.get(&[VR_TIME]).unwrap(), f2.get(&[VR_TIME]).unwrap());
    assert_eq!(f3.get(&[VR_TIME]).unwrap()[0], t3);
    assert_eq!(unsafe { (api3().fmi3Terminate)(f3.c) }, fmi3OK);
    assert_eq!(
        bits(&f3.get(&outs).unwrap()),
        rows3[49],
        "readable in Terminated"
    );
}

/// fmi3GetFMUState → fmi3SerializedFMUStateSize → fmi3SerializeFMUState at 0.02 s,
/// deserialized into a fresh instance (instantiated only): both continue 0.02 s bit for bit.
#[test]
fn a_serialized_state_continues_bit_identically_in_a_fresh_instance() {
    let a = api3();
    let f = new_fmu3();
    f.init();
    let (_, t) = run3(&f, 0.0, 20);
    let s = f.get_state();
    let bytes = f.serialize(s);
    f.free_state(s);

    let g = new_fmu3();
    let gs = g.deserialize(&bytes).unwrap();
    // fmi3Warning: the model is rebuilt for the state and reports its validity warnings
    let s = unsafe { (a.fmi3SetFMUState)(g.c, gs) };
    assert!(initialized3(s), "{s:?}: {}", g.sink.dump());
    g.free_state(gs);
    assert_eq!(g.get(&[VR_TIME]).unwrap(), vec![t]);
    assert_eq!(g.get(&outputs3()).unwrap(), f.get(&outputs3()).unwrap());
    let (rows_f, tf) = run3(&f, t, 20);
    let (rows_g, tg) = run3(&g, t, 20);
    assert_eq!(tf, tg);
    assert_eq!(rows_f, rows_g);
}

/// One codec for both ABIs: a state serialized by fmi2SerializeFMUstate, restored in a
/// fresh 3.0 instance, continues bit for bit beside the 2.0 original, and back.
#[test]
fn states_cross_between_the_fmi2_and_the_fmi3_interface() {
    let a = api3();
    let f2 = crate::support::new_fmu();
    f2.init();
    let (_, t) = run2(&f2, 0.0, 20);
    let s2 = f2.get_state();
    let bytes = f2.serialize(s2);
    f2.free_state(s2);

    let g = new_fmu3();
    let gs = g.deserialize(&bytes).unwrap();
    // fmi3Warning: the model is rebuilt for the state and reports its validity warnings
    let s = unsafe { (a.fmi3SetFMUState)(g.c, gs) };
    assert!(initialized3(s), "{s:?}: {}", g.sink.dump());
    g.free_state(gs);
    let (rows2, _) = run2(&f2, t, 20);
    let (rows3, t3) = run3(&g, t, 20);
    assert_eq!(rows3, rows2);

    // and a 3.0 state into a fresh 2.0 instance
    let s3 = g.get_state();
    let bytes = g.serialize(s3);
    g.free_state(s3);
    let h = crate::support::new_fmu();
    let hs = h.deserialize(&bytes).unwrap();
    let s = unsafe { (crate::support::api().fmi2SetFMUstate)(h.c, hs) };
    assert!(crate::support::initialized(s), "{s:?}");
    h.free_state(hs);
    let (rows3, _) = run3(&g, t3, 5);
    let (rows2, _) = run2(&h, t3, 5);
    assert_eq!(rows2, rows3);
}

/// §2.3.1: a NULL instance and a log line that says why, for every argument the standard
/// forbids or this FMU cannot serve.
#[test]
fn refused_instantiations_return_null_with_a_log_line() {
    let cases: [(Args3, &str); 6] = [
        (
            Args3 {
                name: None,
                ..Args3::default()
            },
            "instanceName must not be NULL",
        ),
        (
            Args3 {
                name: Some(c""),
                ..Args3::default()
            },
            "instanceName must have a character that is not white space",
        ),
        (
            Args3 {
                name: Some(c" \t\n"),
                ..Args3::default()
            },
            "instanceName must have a character that is not white space",
        ),
        (
            Args3 {
                token: Some(c"{00000000-0000-0000-0000-000000000000}"),
                ..Args3::default()
            },
            "does not match this FMU's",
        ),
        (
            Args3 {
                event_mode_used: true,
                ..Args3::default()
            },
            "eventModeUsed = true is refused",
        ),
        (
            Args3 {
                required_intermediate: &[VR_INPUT_TORQUE],
                ..Args3::default()
            },
            "nRequiredIntermediateVariables = 1",
        ),
    ];
    for (args, needle) in &cases {
        let (c, sink) = instantiate3(args);
        assert!(c.is_null(), "{needle}");
        let lines = sink.lines();
        assert!(
            lines.iter().any(|(s, cat, m)| *s == fmi3Error
                && cat.as_deref() == Some("logStatusError")
                && m.starts_with("fmi3InstantiateCoSimulation: ")
                && m.contains(needle)),
            "{needle}: {lines:?}"
        );
        // the same with logMessage = NULL: NULL, no crash
        let (c, _) = instantiate3(&Args3 {
            log: false,
            ..*args
        });
        assert!(c.is_null(), "{needle} without logMessage");
    }
    let a = api3();
    let sink = Sink3::default();
    let env = &sink as *const Sink3 as *mut c_void;
    unsafe {
        // NULL instantiationToken
        let c = (a.fmi3InstantiateCoSimulation)(
            c"inst".as_ptr(),
            std::ptr::null(),
            std::ptr::null(),
            fmi3False,
            fmi3False,
            fmi3False,
            fmi3False,
            std::ptr::null(),
            0,
            env,
            Some(log3),
            None,
        );
        assert!(c.is_null());
        assert!(
            sink.contains("instantiationToken must not be NULL"),
            "{}",
            sink.dump()
        );
        let tok = token();
        let c = (a.fmi3InstantiateModelExchange)(
            c"inst".as_ptr(),
            tok.as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3True,
            env,
            Some(log3),
        );
        assert!(c.is_null());
        assert!(
            sink.contains("fmi3InstantiateModelExchange: this FMU implements Co-Simulation only"),
            "{}",
            sink.dump()
        );
        let c = (a.fmi3InstantiateScheduledExecution)(
            c"inst".as_ptr(),
            tok.as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3True,
            env,
            Some(log3),
            None,
            None,
            None,
        );
        assert!(c.is_null());
        assert!(
            sink.contains(
                "fmi3InstantiateScheduledExecution: this FMU implements Co-Simulation only"
            ),
            "{}",
            sink.dump()
        );
        // and without a logger
        let c = (a.fmi3InstantiateModelExchange)(
            c"inst".as_ptr(),
            tok.as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3True,
            std::ptr::null_mut(),
            None,
        );
        assert!(c.is_null());
    }
    // what the standard allows is accepted: earlyReturnAllowed (never used: the FMU does
    // not return early), requiredIntermediateVariables undefined when n = 0
    let f = new_fmu3_with(&Args3 {
        early_return_allowed: true,
        ..Args3::default()
    });
    f.init();
    let (s, o) = f.step(0.0, H);
    assert_eq!((s, o.early_return), (fmi3OK, fmi3False));
}

/// §2.3.1: logMessage may be NULL; the FMU then logs nothing and still answers statuses.
#[test]
fn a_null_log_message_is_accepted() {
    let f = new_fmu3_with(&Args3 {
        log: false,
        logging_on: true,
        ..Args3::default()
    });
    f.init();
    let (s, _) = f.step(0.0, H);
    assert_eq!(s, fmi3OK);
    assert_eq!(f.set(VR_INPUT_TORQUE, f64::NAN), fmi3Error);
    let (s, _) = f.step(H, H);
    assert_eq!(s, fmi3Error, "Terminated after the error");
    assert_eq!(unsafe { (api3().fmi3Reset)(f.c) }, fmi3OK);
    f.init();
}

/// §2.3.1 (super state FMU State Settable): every fmi3Error leaves the instance in
/// Terminated, where fmi3DoStep is illegal but fmi3Get*, the FMU-state functions and
/// fmi3Reset remain; after fmi3Reset a full run works again.
#[test]
fn an_error_leaves_the_instance_terminated_until_reset() {
    let a = api3();
    let f = new_fmu3();
    f.init();
    let (before, t) = run3(&f, 0.0, 3);
    let seen = f.sink.len();
    assert_eq!(f.set(VR_INPUT_TORQUE, f64::NAN), fmi3Error);
    assert!(f.sink.contains_since(seen, "is not finite"));
    let (s, _) = f.step(t, H);
    assert_eq!(s, fmi3Error);
    assert!(f.sink.contains("fmi3DoStep: illegal call sequence"));
    // Get still works: the values at the last communication point
    assert_eq!(bits(&f.get(&outputs3()).unwrap()), before[2]);
    assert_eq!(f.get(&[VR_INPUT_TORQUE]).unwrap(), vec![torque(H + H)]);
    // illegal in Terminated: Set, Terminate, Enter/ExitInitializationMode
    assert_eq!(f.set(VR_INPUT_TORQUE, 1.0), fmi3Error);
    unsafe {
        assert_eq!((a.fmi3Terminate)(f.c), fmi3Error);
        assert_eq!((a.fmi3ExitInitializationMode)(f.c), fmi3Error);
        assert_eq!(
            (a.fmi3EnterInitializationMode)(f.c, 0, 0.0, 0.0, 0, 0.0),
            fmi3Error
        );
    }
    // the FMU state of Terminated is taken, and a state of Step Mode restores Step Mode
    let st = f.get_state();
    assert!(!f.serialize(st).is_empty());
    f.free_state(st);
    assert_eq!(unsafe { (a.fmi3Reset)(f.c) }, fmi3OK);
    assert_eq!(
        f.get(&[VR_INPUT_TORQUE]).unwrap(),
        vec![126.0],
        "start values again"
    );
    assert_eq!(
        f.get(&[VR_GEAR1_Y]),
        Err(fmi3Error),
        "no outputs in Instantiated"
    );
    assert_eq!(unsafe { (a.fmi3Reset)(f.c) }, fmi3OK);
    f.init();
    let (again, _) = run3(&f, 0.0, 3);
    assert_eq!(
        again, before,
        "a full run after fmi3Reset is the first one again"
    );
    assert_eq!(unsafe { (a.fmi3Terminate)(f.c) }, fmi3OK);
}

/// fmi3SetFMUState restores a state taken before an error: Step Mode again, at its time.
#[test]
fn a_saved_state_recovers_from_an_error() {
    let a = api3();
    let f = new_fmu3();
    f.init();
    let (_, t) = run3(&f, 0.0, 2);
    let st = f.get_state();
    let (s, _) = f.step(t + 1.0, H);
    assert_eq!(s, fmi3Error);
    assert_eq!(unsafe { (a.fmi3SetFMUState)(f.c, st) }, fmi3OK);
    f.free_state(st);
    let (s, o) = f.step(t, H);
    assert_eq!((s, o.last_successful_time), (fmi3OK, t + H));
}

/// §2.2.4: fmi3Discard leaves the instance as before the call (Step Mode, the last
/// successful time, the same outputs); lastSuccessfulTime is the step's start.
#[test]
fn a_diverging_step_is_discarded_and_the_instance_stays_in_step_mode() {
    let f = new_fmu3();
    f.init();
    let (rows, t) = run3(&f, 0.0, 2);
    assert_eq!(f.set(VR_INPUT_TORQUE, 1e15), fmi3OK);
    let (s, o) = f.step(t, H);
    assert_eq!(s, fmi3Discard, "{}", f.sink.dump());
    assert_eq!(o.last_successful_time, t);
    assert_eq!(
        (
            o.event_handling_needed,
            o.terminate_simulation,
            o.early_return
        ),
        (fmi3False, fmi3False, fmi3False)
    );
    assert!(
        f.sink.contains("fmi3DoStep: step from t ="),
        "{}",
        f.sink.dump()
    );
    assert_eq!(bits(&f.get(&outputs3()).unwrap()), rows[1], "rolled back");
    assert_eq!(f.set(VR_INPUT_TORQUE, 126.0), fmi3OK, "still Step Mode");
    let (s, o) = f.step(t, H);
    assert_eq!((s, o.last_successful_time), (fmi3OK, t + H));
}

/// §2.2.7.2 and §2.3.1: bad value requests are refused with fmi3Error and a log line; each
/// leaves the instance in Terminated.
#[test]
fn bad_value_requests_are_refused() {
    let a = api3();
    let f = new_fmu3();
    let vrs = [VR_GEAR1_Y, VR_GEAR1_Z];
    let mut v = [-7.0f64; 2];
    let mut i = [0i32; 2];
    let mut x32 = [0f32; 2];
    type Case<'a> = (&'a str, Box<dyn Fn() -> fmi3Status + 'a>, &'a str);
    let c = f.c;
    let p = v.as_mut_ptr();
    let cases: Vec<Case> = vec![
        (
            "nValues > nValueReferences",
            Box::new(|| unsafe { (a.fmi3GetFloat64)(c, vrs.as_ptr(), 1, p, 2) }),
            "nValues = 2 but nValueReferences = 1",
        ),
        (
            "nValues < nValueReferences",
            Box::new(|| unsafe { (a.fmi3SetFloat64)(c, &VR_INPUT_TORQUE, 1, &1.0, 0) }),
            "nValues = 0 but nValueReferences = 1",
        ),
        (
            "unknown value reference",
            Box::new(|| unsafe { (a.fmi3GetFloat64)(c, &9999, 1, p, 1) }),
            "value reference 9999 does not exist",
        ),
        (
            "fmi3GetInt32 of a Float64",
            Box::new(|| unsafe {
                let mut i = [0i32];
                (a.fmi3GetInt32)(c, &VR_INPUT_TORQUE, 1, i.as_mut_ptr(), 1)
            }),
            "is Real (Float64), not Integer (Int32)",
        ),
        (
            "fmi3GetFloat32 of a Float64",
            Box::new(|| unsafe {
                let mut x = [0f32];
                (a.fmi3GetFloat32)(c, &VR_INPUT_TORQUE, 1, x.as_mut_ptr(), 1)
            }),
            "input_torque (vr 1) is Float64, not Float32",
        ),
        (
            "fmi3GetFloat32 of an Int32",
            Box::new(|| unsafe {
                let mut x = [0f32];
                (a.fmi3GetFloat32)(c, &VR_SHAFT_ELEMENTS, 1, x.as_mut_ptr(), 1)
            }),
            "is Int32, not Float32",
        ),
        (
            "fmi3SetFloat32 of an unknown vr",
            Box::new(|| unsafe { (a.fmi3SetFloat32)(c, &9999, 1, &1.0f32, 1) }),
            "value reference 9999 does not exist",
        ),
        (
            "fmi3GetBoolean of a Float64",
            Box::new(|| unsafe {
                let mut b = [0u8];
                (a.fmi3GetBoolean)(c, &VR_INPUT_SPEED, 1, b.as_mut_ptr(), 1)
            }),
            "is Real (Float64), not Boolean",
        ),
        (
            "NULL values",
            Box::new(|| unsafe {
                (a.fmi3GetFloat64)(c, &VR_INPUT_TORQUE, 1, std::ptr::null_mut(), 1)
            }),
            "argument values must not be NULL",
        ),
        (
            "NULL valueReferences",
            Box::new(|| unsafe { (a.fmi3SetFloat64)(c, std::ptr::null(), 1, &1.0, 1) }),
            "argument valueReferences must not be NULL",
        ),
        (
            "NULL string",
            Box::new(|| unsafe {
                let s = [std::ptr::null::<c_char>()];
                (a.fmi3SetString)(c, &VR_MODEL_CONFIG, 1, s.as_ptr(), 1)
            }),
            "argument values[0] must not be NULL",
        ),
        (
            "NaN input",
            Box::new(|| unsafe { (a.fmi3SetFloat64)(c, &VR_INPUT_TORQUE, 1, &f64::NAN, 1) }),
            "input_torque (vr 1) = NaN is not finite",
        ),
        (
            "an output set",
            Box::new(|| unsafe { (a.fmi3SetFloat64)(c, &VR_GEAR1_Y, 1, &1.0, 1) }),
            "only parameters and inputs can be set",
        ),
    ];
    for (what, call, needle) in &cases {
        let seen = f.sink.len();
        let s = call();
        assert_error_terminates(&f, s, seen, needle);
        let _ = what;
    }
    // nothing written on failure, values unchanged by a refused set
    assert_eq!(v, [-7.0, -7.0]);
    assert_eq!(f.get(&[VR_INPUT_TORQUE]).unwrap(), vec![126.0]);
    // empty requests of any type succeed, with NULL arrays too
    unsafe {
        let n = std::ptr::null_mut();
        let k = std::ptr::null();
        assert_eq!((a.fmi3GetFloat32)(c, k, 0, x32.as_mut_ptr(), 0), fmi3OK);
        assert_eq!((a.fmi3GetFloat32)(c, k, 0, n, 0), fmi3OK);
        assert_eq!((a.fmi3SetFloat32)(c, k, 0, std::ptr::null(), 0), fmi3OK);
        assert_eq!((a.fmi3GetInt8)(c, k, 0, std::ptr::null_mut(), 0), fmi3OK);
        assert_eq!((a.fmi3GetUInt64)(c, k, 0, std::ptr::null_mut(), 0), fmi3OK);
        assert_eq!((a.fmi3SetInt64)(c, k, 0, std::ptr::null(), 0), fmi3OK);
        assert_eq!(
            (a.fmi3GetBinary)(c, k, 0, std::ptr::null_mut(), std::ptr::null_mut(), 0),
            fmi3OK
        );
        assert_eq!((a.fmi3GetBoolean)(c, k, 0, std::ptr::null_mut(), 0), fmi3OK);
        assert_eq!((a.fmi3GetFloat64)(c, k, 0, std::ptr::null_mut(), 0), fmi3OK);
        // the types the FMU has, in Instantiated: start values
        let vrs_i = [VR_SHAFT_ELEMENTS, VR_MESH_MODEL];
        assert_eq!(
            (a.fmi3GetInt32)(c, vrs_i.as_ptr(), 2, i.as_mut_ptr(), 2),
            fmi3OK
        );
        assert_eq!(
            i,
            [8, 1],
            "the start values of shaft.elements and mesh.model"
        );
        let mut sp = [std::ptr::null::<c_char>()];
        assert_eq!(
            (a.fmi3GetString)(c, &VR_MODEL_CONFIG, 1, sp.as_mut_ptr(), 1),
            fmi3OK
        );
        assert_eq!(CStr::from_ptr(sp[0]).to_str().unwrap(), "");
    }
    f.init();
    // a good and a bad value in one call apply neither
    let two = [VR_INPUT_TORQUE, VR_INPUT_SPEED];
    let vals = [500.0, f64::NAN];
    let seen = f.sink.len();
    let s = unsafe { (a.fmi3SetFloat64)(c, two.as_ptr(), 2, vals.as_ptr(), 2) };
    assert_eq!(s, fmi3Error);
    assert_eq!(f.get(&two).unwrap(), vec![126.0, 10000.0]);
    assert_error_terminates(
        &f,
        fmi3Error,
        seen,
        "input_speed (vr 2) = NaN is not finite",
    );
    // a fixed parameter in Step Mode
    f.init();
    let seen = f.sink.len();
    let s = f.set(VR_SHAFT_LENGTH, 2.0);
    assert_error_terminates(&f, s, seen, "is a fixed parameter");
}

/// §4.2.1: fmi3DoStep's arguments: the current communication point, a step > 0, finite
/// numbers, and four output pointers that must not be NULL.
#[test]
fn bad_do_step_arguments_are_refused() {
    let a = api3();
    let f = new_fmu3();
    let cases: [(f64, f64, &str); 7] = [
        (
            1e-3,
            H,
            "currentCommunicationPoint = 1e-3 but the FMU is at t = 0e0",
        ),
        (-1e-3, H, "currentCommunicationPoint = -1e-3"),
        (f64::NAN, H, "currentCommunicationPoint = NaN"),
        (
            0.0,
            0.0,
            "communicationStepSize = 0e0 must be finite and > 0",
        ),
        (
            0.0,
            -H,
            "communicationStepSize = -1e-3 must be finite and > 0",
        ),
        (
            0.0,
            f64::NAN,
            "communicationStepSize = NaN must be finite and > 0",
        ),
        (
            0.0,
            f64::INFINITY,
            "communicationStepSize = inf must be finite and > 0",
        ),
    ];
    for (t, h, needle) in cases {
        f.init();
        let seen = f.sink.len();
        let (s, _) = f.step(t, h);
        assert_error_terminates(&f, s, seen, needle);
    }
    for which in 0..4 {
        f.init();
        let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0f64);
        let nul = |k: usize, p: *mut u8| if k == which { std::ptr::null_mut() } else { p };
        let seen = f.sink.len();
        let s = unsafe {
            (a.fmi3DoStep)(
                f.c,
                0.0,
                H,
                fmi3False,
                nul(0, &mut e),
                nul(1, &mut term),
                nul(2, &mut early),
                if which == 3 {
                    std::ptr::null_mut()
                } else {
                    &mut last
                },
            )
        };
        let name = [
            "eventHandlingNeeded",
            "terminateSimulation",
            "earlyReturn",
            "lastSuccessfulTime",
        ][which];
        assert_error_terminates(&f, s, seen, &format!("argument {name} must not be NULL"));
    }
    // stop time: a step past it is an error (§2.3.2 stopTime)
    unsafe {
        assert_eq!(
            (a.fmi3EnterInitializationMode)(f.c, 0, 0.0, 0.0, 1, 1.5 * H),
            fmi3OK
        );
        assert!(initialized3((a.fmi3ExitInitializationMode)(f.c)));
    }
    let (s, _) = f.step(0.0, H);
    assert_eq!(s, fmi3OK);
    let seen = f.sink.len();
    let (s, _) = f.step(H, H);
    assert_error_terminates(&f, s, seen, "ends after stopTime");
    // bad experiment arguments of fmi3EnterInitializationMode
    for (tol_def, tol, start, stop_def, stop, needle) in [
        (1, -1.0, 0.0, 0, 0.0, "tolerance -1 must be finite and > 0"),
        (0, 0.0, f64::NAN, 0, 0.0, "startTime NaN is not finite"),
        (0, 0.0, 1.0, 1, 0.5, "stopTime 0.5 must be >= startTime 1"),
    ] {
        let seen = f.sink.len();
        let s =
            unsafe { (a.fmi3EnterInitializationMode)(f.c, tol_def, tol, start, stop_def, stop) };
        assert_error_terminates(&f, s, seen, needle);
    }
}

/// Functions of modes and capabilities this FMU does not have: fmi3Error and a log line
/// naming the function, in Instantiated and in Step Mode; the instance is then Terminated.
#[test]
fn unsupported_functions_refuse_naming_themselves() {
    let a = api3();
    let f = new_fmu3();
    let c = f.c;
    let vr = VR_INPUT_TORQUE;
    // each call with its own output buffers (undefined after fmi3Error)
    type Call<'a> = (&'a str, Box<dyn Fn() -> fmi3Status + 'a>);
    let calls: Vec<Call> = vec![
        (
            "fmi3EnterEventMode",
            Box::new(|| unsafe { (a.fmi3EnterEventMode)(c) }),
        ),
        (
            "fmi3EnterStepMode",
            Box::new(|| unsafe { (a.fmi3EnterStepMode)(c) }),
        ),
        (
            "fmi3EvaluateDiscreteStates",
            Box::new(|| unsafe { (a.fmi3EvaluateDiscreteStates)(c) }),
        ),
        (
            "fmi3UpdateDiscreteStates",
            Box::new(|| unsafe {
                let (mut b, mut x) = ([0u8; 5], 0.0);
                let p = b.as_mut_ptr();
                (a.fmi3UpdateDiscreteStates)(c, p, p.add(1), p.add(2), p.add(3), p.add(4), &mut x)
            }),
        ),
        (
            "fmi3EnterConfigurationMode",
            Box::new(|| unsafe { (a.fmi3EnterConfigurationMode)(c) }),
        ),
        (
            "fmi3ExitConfigurationMode",
            Box::new(|| unsafe { (a.fmi3ExitConfigurationMode)(c) }),
        ),
        (
            "fmi3GetClock",
            Box::new(|| unsafe {
                let mut b = 0u8;
                (a.fmi3GetClock)(c, &vr, 1, &mut b)
            }),
        ),
        (
            "fmi3SetClock",
            Box::new(|| unsafe { (a.fmi3SetClock)(c, &vr, 1, &fmi3True) }),
        ),
        (
            "fmi3GetIntervalDecimal",
            Box::new(|| unsafe {
                let (mut x, mut q) = (0.0, 0);
                (a.fmi3GetIntervalDecimal)(c, &vr, 1, &mut x, &mut q)
            }),
        ),
        (
            "fmi3GetIntervalFraction",
            Box::new(|| unsafe {
                let (mut u, mut r, mut q) = (0, 0, 0);
                (a.fmi3GetIntervalFraction)(c, &vr, 1, &mut u, &mut r, &mut q)
            }),
        ),
        (
            "fmi3GetShiftDecimal",
            Box::new(|| unsafe {
                let mut x = 0.0;
                (a.fmi3GetShiftDecimal)(c, &vr, 1, &mut x)
            }),
        ),
        (
            "fmi3GetShiftFraction",
            Box::new(|| unsafe {
                let (mut u, mut r) = (0, 0);
                (a.fmi3GetShiftFraction)(c, &vr, 1, &mut u, &mut r)
            }),
        ),
        (
            "fmi3SetIntervalDecimal",
            Box::new(|| unsafe { (a.fmi3SetIntervalDecimal)(c, &vr, 1, &1.0) }),
        ),
        (
            "fmi3SetIntervalFraction",
            Box::new(|| unsafe { (a.fmi3SetIntervalFraction)(c, &vr, 1, &1, &1) }),
        ),
        (
            "fmi3SetShiftDecimal",
            Box::new(|| unsafe { (a.fmi3SetShiftDecimal)(c, &vr, 1, &1.0) }),
        ),
        (
            "fmi3SetShiftFraction",
            Box::new(|| unsafe { (a.fmi3SetShiftFraction)(c, &vr, 1, &1, &1) }),
        ),
        (
            "fmi3ActivateModelPartition",
            Box::new(|| unsafe { (a.fmi3ActivateModelPartition)(c, vr, 0.0) }),
        ),
        (
            "fmi3GetNumberOfVariableDependencies",
            Box::new(|| unsafe {
                let mut n = 0;
                (a.fmi3GetNumberOfVariableDependencies)(c, VR_GEAR1_Y, &mut n)
            }),
        ),
        (
            "fmi3GetVariableDependencies",
            Box::new(|| unsafe {
                let (mut e1, mut iv, mut e2, mut k) = (0, 0, 0, 0);
                (a.fmi3GetVariableDependencies)(c, VR_GEAR1_Y, &mut e1, &mut iv, &mut e2, &mut k, 1)
            }),
        ),
        (
            "fmi3GetDirectionalDerivative",
            Box::new(|| unsafe {
                let mut x = 0.0;
                (a.fmi3GetDirectionalDerivative)(c, &VR_GEAR1_Y, 1, &vr, 1, &1.0, 1, &mut x, 1)
            }),
        ),
        (
            "fmi3GetAdjointDerivative",
            Box::new(|| unsafe {
                let mut x = 0.0;
                (a.fmi3GetAdjointDerivative)(c, &VR_GEAR1_Y, 1, &vr, 1, &1.0, 1, &mut x, 1)
            }),
        ),
        (
            "fmi3EnterContinuousTimeMode",
            Box::new(|| unsafe { (a.fmi3EnterContinuousTimeMode)(c) }),
        ),
        (
            "fmi3CompletedIntegratorStep",
            Box::new(|| unsafe {
                let (mut e, mut t) = (0, 0);
                (a.fmi3CompletedIntegratorStep)(c, fmi3True, &mut e, &mut t)
            }),
        ),
        (
            "fmi3SetTime",
            Box::new(|| unsafe { (a.fmi3SetTime)(c, 0.0) }),
        ),
        (
            "fmi3SetContinuousStates",
            Box::new(|| unsafe { (a.fmi3SetContinuousStates)(c, &1.0, 1) }),
        ),
        (
            "fmi3GetContinuousStateDerivatives",
            Box::new(|| unsafe {
                let mut x = 0.0;
                (a.fmi3GetContinuousStateDerivatives)(c, &mut x, 1)
            }),
        ),
        (
            "fmi3GetEventIndicators",
            Box::new(|| unsafe {
                let mut x = 0.0;
                (a.fmi3GetEventIndicators)(c, &mut x, 1)
            }),
        ),
        (
            "fmi3GetContinuousStates",
            Box::new(|| unsafe {
                let mut x = 0.0;
                (a.fmi3GetContinuousStates)(c, &mut x, 1)
            }),
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            Box::new(|| unsafe {
                let mut x = 0.0;
                (a.fmi3GetNominalsOfContinuousStates)(c, &mut x, 1)
            }),
        ),
        (
            "fmi3GetNumberOfEventIndicators",
            Box::new(|| unsafe {
                let mut n = 0;
                (a.fmi3GetNumberOfEventIndicators)(c, &mut n)
            }),
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            Box::new(|| unsafe {
                let mut n = 0;
                (a.fmi3GetNumberOfContinuousStates)(c, &mut n)
            }),
        ),
    ];
    assert_eq!(calls.len(), 31);
    for (name, call) in &calls {
        // in Instantiated, then in the Terminated its error entered: fmi3Error both times
        let seen = f.sink.len();
        assert_eq!(call(), fmi3Error, "{name}");
        assert!(
            f.sink.contains_since(seen, &format!("{name}: ")),
            "{}",
            f.sink.dump()
        );
        let seen = f.sink.len();
        let s = call();
        assert_error_terminates(&f, s, seen, &format!("{name}: "));
    }
    // in Step Mode (one model build for each would be slow: a sample)
    for k in [0, 1, 4, 6, 19, 23] {
        f.init();
        let seen = f.sink.len();
        let s = calls[k].1();
        assert_error_terminates(&f, s, seen, &format!("{}: ", calls[k].0));
    }
}

#[test]
fn free_instance_of_null_is_a_no_op() {
    unsafe { (api3().fmi3FreeInstance)(std::ptr::null_mut()) };
    // and the functions taking an instance refuse NULL without a crash
    let a = api3();
    unsafe {
        assert_eq!((a.fmi3Reset)(std::ptr::null_mut()), fmi3Error);
        assert_eq!((a.fmi3Terminate)(std::ptr::null_mut()), fmi3Error);
        assert_eq!((a.fmi3EnterEventMode)(std::ptr::null_mut()), fmi3Error);
        let mut x = 0.0;
        assert_eq!(
            (a.fmi3GetFloat64)(std::ptr::null_mut(), &VR_TIME, 1, &mut x, 1),
            fmi3Error
        );
    }
}

/// The layer's documented policy (crates/fmi-export/src/logging.rs, as the Reference FMUs do): status
/// messages (warning, discard, error, fatal) are on from the start, so a failed call
/// always explains itself, even with loggingOn = false; logEvents and logCalls follow
/// loggingOn. (FMI 3.0.2 §2.3.1 reads "if loggingOn = fmi3False, then any logging is
/// disabled": the status categories are the FMU's deliberate exception.)
#[test]
fn logging_off_logs_only_status_messages() {
    let a = api3();
    let f = new_fmu3();
    f.init();
    run3(&f, 0.0, 5);
    let st = f.get_state();
    let bytes = f.serialize(st);
    let st2 = f.deserialize(&bytes).unwrap();
    unsafe {
        assert_eq!((a.fmi3SetFMUState)(f.c, st2), fmi3OK);
        assert_eq!((a.fmi3Terminate)(f.c), fmi3OK);
    }
    f.free_state(st);
    f.free_state(st2);
    let lines = f.sink.lines();
    assert!(
        lines
            .iter()
            .all(|(s, cat, _)| *s == fmi3Warning && cat.as_deref() == Some("logStatusWarning")),
        "only the validity warnings of the paper's case: {lines:?}"
    );
    let n = lines.len();
    let (s, _) = f.step(0.0, H);
    assert_eq!(s, fmi3Error);
    let lines = f.sink.lines();
    assert_eq!(lines.len(), n + 1);
    assert_eq!(lines[n].0, fmi3Error);
    assert_eq!(lines[n].1.as_deref(), Some("logStatusError"));

    // loggingOn = true: calls and events as well, every category declared
    let g = new_fmu3_with(&Args3 {
        logging_on: true,
        ..Args3::default()
    });
    g.init();
    run3(&g, 0.0, 1);
    let lines = g.sink.lines();
    assert!(
        lines
            .iter()
            .any(|(_, c, m)| c.as_deref() == Some("logCalls") && m == "fmi3DoStep")
    );
    assert!(
        lines
            .iter()
            .any(|(_, c, m)| c.as_deref() == Some("logCalls") && m == "fmi3SetFloat64")
    );
    assert!(
        lines
            .iter()
            .any(|(_, c, _)| c.as_deref() == Some("logEvents"))
    );
    for (_, c, m) in &lines {
        let c = c.as_deref().unwrap_or("<NULL>");
        assert!(MODEL_INFO.log_categories.contains(&c), "{c}: {m}");
    }
    // fmi3SetDebugLogging switches categories off (and refuses unknown ones)
    unsafe {
        let off = [c"logCalls".as_ptr(), c"logEvents".as_ptr()];
        assert_eq!(
            (a.fmi3SetDebugLogging)(g.c, fmi3False, 2, off.as_ptr()),
            fmi3OK
        );
        let n = g.sink.len();
        run3(&g, H, 1);
        assert_eq!(g.sink.len(), n, "{}", g.sink.dump());
        let bad = [c"noSuchCategory".as_ptr()];
        let s = (a.fmi3SetDebugLogging)(g.c, fmi3True, 1, bad.as_ptr());
        assert_error_terminates(&g, s, n, "unknown log category \"noSuchCategory\"");
    }
}

/// fmi3GetOutputDerivatives: Step Mode and Terminated only; first derivatives of the gear
/// displacements (maxOutputDerivativeOrder = 1).
#[test]
fn output_derivatives() {
    let a = api3();
    let f = new_fmu3();
    let order = 1;
    let mut d = [f64::NAN];
    let get = |vr: u32, order: i32, d: &mut [f64; 1]| unsafe {
        (a.fmi3GetOutputDerivatives)(f.c, &vr, 1, &order, d.as_mut_ptr(), 1)
    };
    let seen = f.sink.len();
    let s = get(VR_GEAR1_Y, order, &mut d);
    assert_error_terminates(
        &f,
        s,
        seen,
        "fmi3GetOutputDerivatives: illegal call sequence",
    );
    f.init();
    run3(&f, 0.0, 1);
    assert_eq!(get(VR_GEAR1_Y, 1, &mut d), fmi3OK);
    assert!(d[0].is_finite());
    unsafe { assert_eq!((a.fmi3Terminate)(f.c), fmi3OK) };
    let mut d2 = [f64::NAN];
    assert_eq!(get(VR_GEAR1_Y, 1, &mut d2), fmi3OK, "allowed in Terminated");
    assert_eq!(d, d2);
    let seen = f.sink.len();
    let s = get(VR_GEAR1_Y, 2, &mut d2);
    assert_error_terminates(&f, s, seen, "outside 1..=1");
}

/// FMI 3.0.2 §2.2.7.4 (fmi3GetFMUState: "FMUState must contain all information required
/// to allow continuing the simulation from the current FMU state") with §2.3.1 (an
/// fmi3Error in Instantiated or Initialization Mode enters Terminated, where
/// fmi3GetFMUState and fmi3SetFMUState are allowed): a state taken in a Terminated that
/// has no model yet must be settable again.
/// (FMI 2.0 cannot produce that combination: its Terminated always follows Step Mode.)
#[test]
fn a_state_taken_in_terminated_before_initialization_is_settable() {
    let a = api3();
    let f = new_fmu3();
    let (s, _) = f.step(0.0, H); // illegal in Instantiated: fmi3Error, Terminated
    assert_eq!(s, fmi3Error);
    let st = f.get_state();
    let s = unsafe { (a.fmi3SetFMUState)(f.c, st) };
    assert_eq!(s, fmi3OK, "{}", f.sink.dump());
    f.free_state(st);
}
