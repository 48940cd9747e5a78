//! The FMI 3.0 Co-Simulation conformance checks, each a function of the [`Target`] that
//! panics on a violation. The sections are those of FMI 3.0.2 (§2.3.1: every fmi3Error
//! leaves the instance in Terminated, where fmi3Get*, the FMU-state functions and
//! fmi3Reset remain; §2.2.4: fmi3Discard leaves the state as it was); the messages checked
//! are the `fmi-export` layer's. [`crate::conformance_tests!`] makes one `#[test]` of each.

use crate::fmi3::{Api3, Sink3, log3};
use crate::instance::fmi2::Fmu2;
use crate::instance::fmi3::{Args3, Fmu3, initialized, instantiate};
use crate::target::{Target, bits, start_real};
use fmi_export::fmi3::types::fmi3Status::*;
use fmi_export::fmi3::types::*;
use fmi_export::variables::{Causality, Start, VarType, Variability};
use std::ffi::{CStr, CString, c_char, c_void};

fn api3(t: &Target) -> &'static Api3 {
    crate::fmi3::api3(&t.library)
}

/// Expects `s` to be fmi3Error with a log line (since line `seen`) containing `needle`,
/// then checks §2.3.1: the instance is in Terminated (fmi3DoStep is an illegal call there);
/// fmi3Reset brings it back to Instantiated.
pub fn assert_error_terminates(f: &Fmu3, s: fmi3Status, seen: usize, needle: &str) {
    assert_eq!(s, fmi3Error, "{needle}: {}", f.sink.dump());
    assert!(
        f.sink.contains_since(seen, needle),
        "no log line with {needle:?}: {}",
        f.sink.dump()
    );
    let n = f.sink.len();
    let (s, _) = f.step(0.0, f.target.step);
    assert_eq!(s, fmi3Error, "after {needle:?}");
    assert!(
        f.sink.contains_since(
            n,
            "fmi3DoStep: illegal call sequence: not allowed in state Terminated"
        ),
        "after {needle:?}: {}",
        f.sink.dump()
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { (f.api.fmi3Reset)(f.c) }, fmi3OK);
}

/// §2.2.1 (fmi3GetVersion is "3.0") and §2.2 (fmi3Functions.h): the library exports all 75
/// functions of the header.
pub fn version_and_every_symbol_of_the_header(t: &Target) {
    // SAFETY: a static NUL-terminated string of the FMU.
    let v = unsafe { CStr::from_ptr((api3(t).fmi3GetVersion)()) };
    assert_eq!(v.to_str(), Ok("3.0"));
    assert_eq!(
        Api3::COUNT,
        75,
        "fmi3Functions.h of FMI 3.0.2 declares 75 functions"
    );
}

/// One model behind both interfaces: the FMI 3.0 and FMI 2.0 instances of the library,
/// initialized alike and stepped alike, agree on every output bit for bit at every
/// communication point, and on the independent variable.
pub fn fmi3_and_fmi2_runs_are_bit_identical(t: &Target) {
    let f3 = Fmu3::new(t);
    let f2 = Fmu2::new(t);
    f3.init();
    f2.init();
    let outs = t.outputs();
    assert_eq!(
        bits(&f3.get(&outs).unwrap()),
        bits(&f2.get(&outs).unwrap()),
        "t = 0"
    );
    let (rows3, t3) = f3.run(0.0, 20);
    let rows2 = f2.run(0.0, 20);
    assert_eq!(rows3, rows2);
    if let Some(time) = t.independent() {
        assert_eq!(f3.get(&[time]).unwrap(), f2.get(&[time]).unwrap());
        assert_eq!(f3.get(&[time]).unwrap()[0], t3);
    }
    // SAFETY: a live instance.
    assert_eq!(unsafe { (f3.api.fmi3Terminate)(f3.c) }, fmi3OK);
    assert_eq!(
        bits(&f3.get(&outs).unwrap()),
        rows3[19],
        "readable in Terminated"
    );
}

/// §2.2.7.4 (fmi3GetFMUState, fmi3SerializeFMUState, fmi3DeserializeFMUState): a state
/// serialized after 20 steps, deserialized into a fresh instance (instantiated only),
/// restores the time and the outputs, and both instances continue bit for bit.
pub fn a_serialized_state_continues_bit_identically_in_a_fresh_instance(t: &Target) {
    let f = Fmu3::new(t);
    f.init();
    let (_, time) = f.run(0.0, 20);
    let s = f.get_state();
    let bytes = f.serialize(s);
    f.free_state(s);
    let g = Fmu3::new(t);
    let gs = g.deserialize(&bytes).unwrap();
    let s = g.set_state(gs);
    assert!(initialized(s), "{s:?}: {}", g.sink.dump());
    g.free_state(gs);
    if let Some(vr) = t.independent() {
        assert_eq!(g.get(&[vr]).unwrap(), vec![time]);
    }
    assert_eq!(
        bits(&g.get(&t.outputs()).unwrap()),
        bits(&f.get(&t.outputs()).unwrap())
    );
    assert_eq!(f.run(time, 20), g.run(time, 20));
}

/// One state codec for both ABIs: a state serialized by fmi2SerializeFMUstate restores in a
/// fresh FMI 3.0 instance of the same library and continues bit for bit beside the 2.0
/// original, and a 3.0 state restores in a fresh 2.0 instance likewise.
pub fn states_cross_between_the_fmi2_and_the_fmi3_interface(t: &Target) {
    let f2 = Fmu2::new(t);
    f2.init();
    f2.run(0.0, 20);
    let time = f2.last_successful_time().unwrap();
    let s2 = f2.get_state();
    let bytes = f2.serialize(s2);
    f2.free_state(s2);
    let g = Fmu3::new(t);
    let gs = g.deserialize(&bytes).unwrap();
    let s = g.set_state(gs);
    assert!(initialized(s), "{s:?}: {}", g.sink.dump());
    g.free_state(gs);
    let rows2 = f2.run(time, 20);
    let (rows3, t3) = g.run(time, 20);
    assert_eq!(rows3, rows2, "2.0 state in a 3.0 instance");
    let s3 = g.get_state();
    let bytes = g.serialize(s3);
    g.free_state(s3);
    let k = Fmu2::new(t);
    let ks = k.deserialize(&bytes).unwrap();
    let s = k.set_state(ks);
    assert!(
        crate::instance::fmi2::initialized(s),
        "{s:?}: {}",
        k.sink.dump()
    );
    k.free_state(ks);
    let (rows3, _) = g.run(t3, 5);
    assert_eq!(k.run(t3, 5), rows3, "3.0 state in a 2.0 instance");
}

/// §2.3.1 fmi3InstantiateCoSimulation, fmi3InstantiateModelExchange,
/// fmi3InstantiateScheduledExecution: NULL and a log line that says why for a NULL, empty
/// or blank instance name, a NULL or foreign instantiation token, eventModeUsed = true
/// (hasEventMode = false), required intermediate variables (no intermediate update),
/// Model Exchange and Scheduled Execution; the same without a logger; what the standard
/// allows (earlyReturnAllowed) is accepted.
pub fn refused_instantiations_return_null_with_a_log_line(t: &Target) {
    let u = [t.input()];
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
                required_intermediate: &u,
                ..Args3::default()
            },
            "nRequiredIntermediateVariables = 1",
        ),
    ];
    for (args, needle) in &cases {
        let (c, sink) = instantiate(t, args);
        assert!(c.is_null(), "{needle}");
        let lines = sink.lines();
        assert!(
            lines.iter().any(|(s, cat, m)| *s == fmi3Error
                && cat.as_deref() == Some("logStatusError")
                && m.starts_with("fmi3InstantiateCoSimulation: ")
                && m.contains(needle)),
            "{needle}: {lines:?}"
        );
        let (c, _) = instantiate(
            t,
            &Args3 {
                log: false,
                ..*args
            },
        );
        assert!(c.is_null(), "{needle} without logMessage");
    }
    let a = api3(t);
    let sink = Sink3::default();
    let env = &sink as *const Sink3 as *mut c_void;
    let tok = CString::new(t.info.guid).unwrap();
    // SAFETY: NUL-terminated strings or NULL; the environment outlives the calls.
    unsafe {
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
        let c = (a.fmi3InstantiateModelExchange)(
            c"inst".as_ptr(),
            tok.as_ptr(),
            std::ptr::null(),
            fmi3False,
            fmi3True,
            std::ptr::null_mut(),
            None,
        );
        assert!(c.is_null(), "without a logger");
    }
    let f = Fmu3::with(
        t,
        &Args3 {
            early_return_allowed: true,
            ..Args3::default()
        },
    );
    f.init();
    let (s, o) = f.step(0.0, t.step);
    assert_eq!((s, o.early_return), (fmi3OK, fmi3False));
}

/// §2.3.1: logMessage may be NULL; the FMU then logs nothing and still answers statuses.
pub fn a_null_log_message_is_accepted(t: &Target) {
    let f = Fmu3::with(
        t,
        &Args3 {
            log: false,
            logging_on: true,
            ..Args3::default()
        },
    );
    f.init();
    let h = t.step;
    assert_eq!(f.step(0.0, h).0, fmi3OK);
    assert_eq!(f.set(t.input(), f64::NAN), fmi3Error);
    assert_eq!(f.step(h, h).0, fmi3Error, "Terminated after the error");
    // SAFETY: a live instance.
    assert_eq!(unsafe { (f.api.fmi3Reset)(f.c) }, fmi3OK);
    f.init();
}

/// §2.3.1 (super state FMU State Settable) and §2.3.8 (Terminated): an fmi3Error leaves
/// the instance in Terminated, where fmi3DoStep, fmi3Set*, fmi3Terminate and the
/// initialization functions are illegal but fmi3Get* (the values at the last
/// communication point) and the FMU-state functions remain; fmi3Reset (§2.3.1) returns to
/// Instantiated with the start values, and a full run is then the first one again.
pub fn an_error_leaves_the_instance_terminated_until_reset(t: &Target) {
    let a = api3(t);
    let f = Fmu3::new(t);
    f.init();
    let u = t.input();
    let (before, time) = f.run(0.0, 3);
    let seen = f.sink.len();
    assert_eq!(f.set(u, f64::NAN), fmi3Error);
    assert!(
        f.sink.contains_since(seen, "is not finite"),
        "{}",
        f.sink.dump()
    );
    assert_eq!(f.step(time, t.step).0, fmi3Error);
    assert!(
        f.sink.contains("fmi3DoStep: illegal call sequence"),
        "{}",
        f.sink.dump()
    );
    assert_eq!(bits(&f.get(&t.outputs()).unwrap()), before[2]);
    assert_eq!(f.get(&[u]).unwrap(), vec![t.input_value(u)]);
    assert_eq!(f.set(u, 1.0), fmi3Error);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((a.fmi3Terminate)(f.c), fmi3Error);
        assert_eq!((a.fmi3ExitInitializationMode)(f.c), fmi3Error);
        assert_eq!(
            (a.fmi3EnterInitializationMode)(f.c, 0, 0.0, 0.0, 0, 0.0),
            fmi3Error
        );
    }
    let st = f.get_state();
    assert!(!f.serialize(st).is_empty());
    f.free_state(st);
    // SAFETY: a live instance.
    assert_eq!(unsafe { (a.fmi3Reset)(f.c) }, fmi3OK);
    let u0 = start_real(t.variable(u).unwrap());
    assert_eq!(f.get(&[u]).unwrap(), vec![u0], "start values again");
    assert_eq!(
        f.get(&[t.output()]),
        Err(fmi3Error),
        "no outputs in Instantiated"
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { (a.fmi3Reset)(f.c) }, fmi3OK);
    f.init();
    assert_eq!(
        f.run(0.0, 3).0,
        before,
        "a full run after fmi3Reset is the first one"
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { (a.fmi3Terminate)(f.c) }, fmi3OK);
}

/// §2.3.1: fmi3SetFMUState in Terminated restores a state taken in Step Mode before an
/// error: Step Mode again, at its time.
pub fn a_saved_state_recovers_from_an_error(t: &Target) {
    let f = Fmu3::new(t);
    f.init();
    let (_, time) = f.run(0.0, 2);
    let st = f.get_state();
    assert_eq!(f.step(time + 1.0, t.step).0, fmi3Error);
    assert_eq!(f.set_state(st), fmi3OK);
    f.free_state(st);
    let (s, o) = f.step(time, t.step);
    assert_eq!((s, o.last_successful_time), (fmi3OK, time + t.step));
}

/// §2.2.7.2 (nValues, no partial success), §2.3.2 (fmi3Get of start values only in
/// Instantiated) and §2.3.1: bad value requests (nValues mismatch, unknown value
/// references, wrong types, NULL arrays and strings, non-finite values, outputs and fixed
/// parameters set) are refused with fmi3Error naming the cause, and each leaves the
/// instance in Terminated; empty requests of any type succeed, with NULL arrays too.
pub fn bad_value_requests_are_refused(t: &Target) {
    let a = api3(t);
    let f = Fmu3::new(t);
    let c = f.c;
    let (u, y, bad) = (t.input(), t.output(), t.unknown_vr());
    let uname = t.variable(u).unwrap().name;
    let ints = t.vrs(|v| v.ty == VarType::Integer);
    let strings = t.vrs(|v| v.ty == VarType::String && v.is_known());
    let vrs = [y, y];
    let mut v = [-7.0f64; 2];
    let p = v.as_mut_ptr();
    type Case<'a> = (Box<dyn Fn() -> fmi3Status + 'a>, String);
    // SAFETY (every case): arrays of at least the counts given, or NULL where refused.
    let mut cases: Vec<Case> = vec![
        (
            Box::new(|| unsafe { (a.fmi3GetFloat64)(c, vrs.as_ptr(), 1, p, 2) }),
            "nValues = 2 but nValueReferences = 1".into(),
        ),
        (
            Box::new(|| unsafe { (a.fmi3SetFloat64)(c, &u, 1, &1.0, 0) }),
            "nValues = 0 but nValueReferences = 1".into(),
        ),
        (
            Box::new(|| unsafe { (a.fmi3GetFloat64)(c, &bad, 1, p, 1) }),
            format!("value reference {bad} does not exist"),
        ),
        (
            Box::new(|| unsafe {
                let mut i = [0i32];
                (a.fmi3GetInt32)(c, &u, 1, i.as_mut_ptr(), 1)
            }),
            "is Real (Float64), not Integer (Int32)".into(),
        ),
        (
            Box::new(|| unsafe {
                let mut x = [0f32];
                (a.fmi3GetFloat32)(c, &u, 1, x.as_mut_ptr(), 1)
            }),
            format!("{uname} (vr {u}) is Float64, not Float32"),
        ),
        (
            Box::new(|| unsafe { (a.fmi3SetFloat32)(c, &bad, 1, &1.0f32, 1) }),
            format!("value reference {bad} does not exist"),
        ),
        (
            Box::new(|| unsafe {
                let mut b = [0u8];
                (a.fmi3GetBoolean)(c, &u, 1, b.as_mut_ptr(), 1)
            }),
            "is Real (Float64), not Boolean".into(),
        ),
        (
            Box::new(|| unsafe { (a.fmi3GetFloat64)(c, &u, 1, std::ptr::null_mut(), 1) }),
            "argument values must not be NULL".into(),
        ),
        (
            Box::new(|| unsafe { (a.fmi3SetFloat64)(c, std::ptr::null(), 1, &1.0, 1) }),
            "argument valueReferences must not be NULL".into(),
        ),
        (
            Box::new(|| unsafe { (a.fmi3SetFloat64)(c, &u, 1, &f64::NAN, 1) }),
            format!("{uname} (vr {u}) = NaN is not finite"),
        ),
        (
            Box::new(|| unsafe { (a.fmi3SetFloat64)(c, &y, 1, &1.0, 1) }),
            "only parameters and inputs can be set".into(),
        ),
    ];
    if let Some(&i) = ints.first() {
        cases.push((
            Box::new(move || unsafe {
                let mut x = [0f32];
                (a.fmi3GetFloat32)(c, &i, 1, x.as_mut_ptr(), 1)
            }),
            "is Int32, not Float32".into(),
        ));
    }
    if let Some(&s) = strings.first() {
        cases.push((
            Box::new(move || unsafe {
                let s0 = [std::ptr::null::<c_char>()];
                (a.fmi3SetString)(c, &s, 1, s0.as_ptr(), 1)
            }),
            "argument values[0] must not be NULL".into(),
        ));
    }
    for (call, needle) in &cases {
        let seen = f.sink.len();
        let s = call();
        assert_error_terminates(&f, s, seen, needle);
    }
    drop(cases);
    assert_eq!(v, [-7.0, -7.0], "nothing written on failure");
    let u0 = start_real(t.variable(u).unwrap());
    assert_eq!(
        f.get(&[u]).unwrap(),
        vec![u0],
        "unchanged by the refused sets"
    );
    // SAFETY: empty requests with NULL or valid arrays; then arrays of the counts given.
    unsafe {
        let (k, n) = (std::ptr::null(), std::ptr::null_mut());
        let mut x32 = [0f32; 2];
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
        let starts: Vec<i32> = ints
            .iter()
            .map(|&vr| match t.variable(vr).unwrap().start {
                Start::Integer(i) => i,
                _ => 0,
            })
            .collect();
        let mut i = vec![0i32; ints.len()];
        let s = (a.fmi3GetInt32)(c, ints.as_ptr(), ints.len(), i.as_mut_ptr(), i.len());
        assert_eq!(s, fmi3OK, "{}", f.sink.dump());
        assert_eq!(i, starts, "the Int32 start values in Instantiated");
    }
    for &vr in &strings {
        let start = match t.variable(vr).unwrap().start {
            Start::String(s) => s,
            _ => "",
        };
        assert_eq!(f.get_str(vr).as_deref(), Ok(start));
    }
    f.init();
    let two = [u, u];
    let vals = [u0 + 1.0, f64::NAN];
    let seen = f.sink.len();
    // SAFETY: arrays of two elements.
    let s = unsafe { (a.fmi3SetFloat64)(c, two.as_ptr(), 2, vals.as_ptr(), 2) };
    assert_eq!(s, fmi3Error);
    assert_eq!(
        f.get(&[u]).unwrap(),
        vec![u0],
        "a good and a bad value: neither"
    );
    assert_error_terminates(
        &f,
        fmi3Error,
        seen,
        &format!("{uname} (vr {u}) = NaN is not finite"),
    );
    let fixed = t.vrs(|v| {
        v.ty == VarType::Real
            && v.causality == Causality::Parameter
            && v.variability == Variability::Fixed
    });
    if let Some(&p) = fixed.first() {
        f.init();
        let seen = f.sink.len();
        let s = f.set(p, start_real(t.variable(p).unwrap()));
        assert_error_terminates(&f, s, seen, "is a fixed parameter");
    }
}

/// §4.2.1 fmi3DoStep: the current communication point, a finite step > 0, four output
/// pointers that must not be NULL; §2.3.2 (stopTime): a step past it is an error;
/// fmi3EnterInitializationMode's arguments (tolerance > 0, finite startTime, stopTime ≥
/// startTime). Each refusal names the argument and leaves the instance in Terminated.
pub fn bad_do_step_arguments_are_refused(t: &Target) {
    let a = api3(t);
    let f = Fmu3::new(t);
    let h = t.step;
    let cases: [(f64, f64, String); 7] = [
        (
            h,
            h,
            format!("currentCommunicationPoint = {h:e} but the FMU is at t = 0e0"),
        ),
        (-h, h, format!("currentCommunicationPoint = {:e}", -h)),
        (f64::NAN, h, "currentCommunicationPoint = NaN".into()),
        (
            0.0,
            0.0,
            "communicationStepSize = 0e0 must be finite and > 0".into(),
        ),
        (
            0.0,
            -h,
            format!("communicationStepSize = {:e} must be finite and > 0", -h),
        ),
        (
            0.0,
            f64::NAN,
            "communicationStepSize = NaN must be finite and > 0".into(),
        ),
        (
            0.0,
            f64::INFINITY,
            "communicationStepSize = inf must be finite and > 0".into(),
        ),
    ];
    for (time, step, needle) in &cases {
        f.init();
        let seen = f.sink.len();
        let (s, _) = f.step(*time, *step);
        assert_error_terminates(&f, s, seen, needle);
    }
    for which in 0..4 {
        f.init();
        let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0f64);
        let nul = |k: usize, p: *mut u8| if k == which { std::ptr::null_mut() } else { p };
        let seen = f.sink.len();
        // SAFETY: valid output pointers except the one NULL the FMU must refuse.
        let s = unsafe {
            (a.fmi3DoStep)(
                f.c,
                0.0,
                h,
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
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            (a.fmi3EnterInitializationMode)(f.c, 0, 0.0, 0.0, 1, 1.5 * h),
            fmi3OK
        );
        assert!(initialized((a.fmi3ExitInitializationMode)(f.c)));
    }
    assert_eq!(f.step(0.0, h).0, fmi3OK);
    let seen = f.sink.len();
    let (s, _) = f.step(h, h);
    assert_error_terminates(&f, s, seen, "ends after stopTime");
    for (tol_def, tol, start, stop_def, stop, needle) in [
        (1, -1.0, 0.0, 0, 0.0, "tolerance -1 must be finite and > 0"),
        (0, 0.0, f64::NAN, 0, 0.0, "startTime NaN is not finite"),
        (0, 0.0, 1.0, 1, 0.5, "stopTime 0.5 must be >= startTime 1"),
    ] {
        let seen = f.sink.len();
        // SAFETY: a live instance.
        let s =
            unsafe { (a.fmi3EnterInitializationMode)(f.c, tol_def, tol, start, stop_def, stop) };
        assert_error_terminates(&f, s, seen, needle);
    }
}

/// One call of each function of the modes and capabilities an FMU on this layer lacks
/// (Event Mode, Configuration Mode, clocks, directional and adjoint derivatives,
/// per-element dependencies, Model Exchange, Scheduled Execution), with scratch outputs.
fn unsupported_calls<'a>(
    t: &Target,
    a: &'a Api3,
    c: fmi_export::fmi3::types::fmi3Instance,
) -> Vec<(&'static str, Box<dyn Fn() -> fmi3Status + 'a>)> {
    let (u, y) = (t.input(), t.output());
    type Call<'a> = (&'static str, Box<dyn Fn() -> fmi3Status + 'a>);
    // SAFETY (every call): scratch output buffers of the sizes given.
    let calls: Vec<Call> = vec![
        (
            "fmi3EnterEventMode",
            Box::new(move || unsafe { (a.fmi3EnterEventMode)(c) }),
        ),
        (
            "fmi3EnterStepMode",
            Box::new(move || unsafe { (a.fmi3EnterStepMode)(c) }),
        ),
        (
            "fmi3EvaluateDiscreteStates",
            Box::new(move || unsafe { (a.fmi3EvaluateDiscreteStates)(c) }),
        ),
        (
            "fmi3UpdateDiscreteStates",
            Box::new(move || unsafe {
                let (mut b, mut x) = ([0u8; 5], 0.0);
                let p = b.as_mut_ptr();
                (a.fmi3UpdateDiscreteStates)(c, p, p.add(1), p.add(2), p.add(3), p.add(4), &mut x)
            }),
        ),
        (
            "fmi3EnterConfigurationMode",
            Box::new(move || unsafe { (a.fmi3EnterConfigurationMode)(c) }),
        ),
        (
            "fmi3ExitConfigurationMode",
            Box::new(move || unsafe { (a.fmi3ExitConfigurationMode)(c) }),
        ),
        (
            "fmi3GetClock",
            Box::new(move || unsafe {
                let mut b = 0u8;
                (a.fmi3GetClock)(c, &u, 1, &mut b)
            }),
        ),
        (
            "fmi3SetClock",
            Box::new(move || unsafe { (a.fmi3SetClock)(c, &u, 1, &fmi3True) }),
        ),
        (
            "fmi3GetIntervalDecimal",
            Box::new(move || unsafe {
                let (mut x, mut q) = (0.0, 0);
                (a.fmi3GetIntervalDecimal)(c, &u, 1, &mut x, &mut q)
            }),
        ),
        (
            "fmi3GetIntervalFraction",
            Box::new(move || unsafe {
                let (mut v, mut r, mut q) = (0, 0, 0);
                (a.fmi3GetIntervalFraction)(c, &u, 1, &mut v, &mut r, &mut q)
            }),
        ),
        (
            "fmi3GetShiftDecimal",
            Box::new(move || unsafe {
                let mut x = 0.0;
                (a.fmi3GetShiftDecimal)(c, &u, 1, &mut x)
            }),
        ),
        (
            "fmi3GetShiftFraction",
            Box::new(move || unsafe {
                let (mut v, mut r) = (0, 0);
                (a.fmi3GetShiftFraction)(c, &u, 1, &mut v, &mut r)
            }),
        ),
        (
            "fmi3SetIntervalDecimal",
            Box::new(move || unsafe { (a.fmi3SetIntervalDecimal)(c, &u, 1, &1.0) }),
        ),
        (
            "fmi3SetIntervalFraction",
            Box::new(move || unsafe { (a.fmi3SetIntervalFraction)(c, &u, 1, &1, &1) }),
        ),
        (
            "fmi3SetShiftDecimal",
            Box::new(move || unsafe { (a.fmi3SetShiftDecimal)(c, &u, 1, &1.0) }),
        ),
        (
            "fmi3SetShiftFraction",
            Box::new(move || unsafe { (a.fmi3SetShiftFraction)(c, &u, 1, &1, &1) }),
        ),
        (
            "fmi3ActivateModelPartition",
            Box::new(move || unsafe { (a.fmi3ActivateModelPartition)(c, u, 0.0) }),
        ),
        (
            "fmi3GetNumberOfVariableDependencies",
            Box::new(move || unsafe {
                let mut n = 0;
                (a.fmi3GetNumberOfVariableDependencies)(c, y, &mut n)
            }),
        ),
        (
            "fmi3GetVariableDependencies",
            Box::new(move || unsafe {
                let (mut e1, mut iv, mut e2, mut k) = (0, 0, 0, 0);
                (a.fmi3GetVariableDependencies)(c, y, &mut e1, &mut iv, &mut e2, &mut k, 1)
            }),
        ),
        (
            "fmi3GetDirectionalDerivative",
            Box::new(move || unsafe {
                let mut x = 0.0;
                (a.fmi3GetDirectionalDerivative)(c, &y, 1, &u, 1, &1.0, 1, &mut x, 1)
            }),
        ),
        (
            "fmi3GetAdjointDerivative",
            Box::new(move || unsafe {
                let mut x = 0.0;
                (a.fmi3GetAdjointDerivative)(c, &y, 1, &u, 1, &1.0, 1, &mut x, 1)
            }),
        ),
        (
            "fmi3EnterContinuousTimeMode",
            Box::new(move || unsafe { (a.fmi3EnterContinuousTimeMode)(c) }),
        ),
        (
            "fmi3CompletedIntegratorStep",
            Box::new(move || unsafe {
                let (mut e, mut s) = (0, 0);
                (a.fmi3CompletedIntegratorStep)(c, fmi3True, &mut e, &mut s)
            }),
        ),
        (
            "fmi3SetTime",
            Box::new(move || unsafe { (a.fmi3SetTime)(c, 0.0) }),
        ),
        (
            "fmi3SetContinuousStates",
            Box::new(move || unsafe { (a.fmi3SetContinuousStates)(c, &1.0, 1) }),
        ),
        (
            "fmi3GetContinuousStateDerivatives",
            Box::new(move || unsafe {
                let mut x = 0.0;
                (a.fmi3GetContinuousStateDerivatives)(c, &mut x, 1)
            }),
        ),
        (
            "fmi3GetEventIndicators",
            Box::new(move || unsafe {
                let mut x = 0.0;
                (a.fmi3GetEventIndicators)(c, &mut x, 1)
            }),
        ),
        (
            "fmi3GetContinuousStates",
            Box::new(move || unsafe {
                let mut x = 0.0;
                (a.fmi3GetContinuousStates)(c, &mut x, 1)
            }),
        ),
        (
            "fmi3GetNominalsOfContinuousStates",
            Box::new(move || unsafe {
                let mut x = 0.0;
                (a.fmi3GetNominalsOfContinuousStates)(c, &mut x, 1)
            }),
        ),
        (
            "fmi3GetNumberOfEventIndicators",
            Box::new(move || unsafe {
                let mut n = 0;
                (a.fmi3GetNumberOfEventIndicators)(c, &mut n)
            }),
        ),
        (
            "fmi3GetNumberOfContinuousStates",
            Box::new(move || unsafe {
                let mut n = 0;
                (a.fmi3GetNumberOfContinuousStates)(c, &mut n)
            }),
        ),
    ];
    calls
}

/// §2.3.1 (a function not allowed in the current state returns fmi3Error) for the 31
/// functions of modes and capabilities the FMU lacks (hasEventMode = false, no clocks, no
/// Configuration Mode, providesDirectionalDerivative = providesAdjointDerivative = false,
/// providesPerElementDependencies = false, Model Exchange functions): fmi3Error and a log
/// line naming the function, in Instantiated, in the Terminated the error entered, and
/// (a sample) in Step Mode.
pub fn unsupported_functions_refuse_naming_themselves(t: &Target) {
    let a = api3(t);
    let f = Fmu3::new(t);
    let calls = unsupported_calls(t, a, f.c);
    assert_eq!(calls.len(), 31);
    for (name, call) in &calls {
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
    for k in [0, 1, 4, 6, 19, 23] {
        f.init();
        let seen = f.sink.len();
        let s = calls[k].1();
        assert_error_terminates(&f, s, seen, &format!("{}: ", calls[k].0));
    }
}

/// §2.3.1 fmi3FreeInstance: NULL is a no-op; the functions that take an instance refuse
/// NULL without a crash.
pub fn a_null_instance_is_refused(t: &Target) {
    let a = api3(t);
    let null = std::ptr::null_mut();
    let y = t.output();
    // SAFETY: NULL instances the FMU must refuse.
    unsafe {
        (a.fmi3FreeInstance)(null);
        assert_eq!((a.fmi3Reset)(null), fmi3Error);
        assert_eq!((a.fmi3Terminate)(null), fmi3Error);
        assert_eq!((a.fmi3EnterEventMode)(null), fmi3Error);
        assert_eq!((a.fmi3ExitInitializationMode)(null), fmi3Error);
        let mut x = 0.0;
        assert_eq!((a.fmi3GetFloat64)(null, &y, 1, &mut x, 1), fmi3Error);
        let mut s = std::ptr::null_mut();
        assert_eq!((a.fmi3GetFMUState)(null, &mut s), fmi3Error);
    }
}

/// §2.3.1 fmi3InstantiateCoSimulation (loggingOn) and fmi3SetDebugLogging, with the
/// layer's documented policy: status messages (warning, discard, error, fatal) are on from
/// the start, so a failed call always explains itself even with loggingOn = false (the
/// Reference FMUs do the same; §2.3.1 reads "any logging is disabled"); logEvents and
/// logCalls follow loggingOn; every line is in a declared category; fmi3SetDebugLogging
/// switches categories off and refuses unknown ones.
pub fn logging_off_logs_only_status_messages(t: &Target) {
    let a = api3(t);
    let f = Fmu3::new(t);
    f.init();
    f.run(0.0, 5);
    let st = f.get_state();
    let bytes = f.serialize(st);
    let st2 = f.deserialize(&bytes).unwrap();
    assert_eq!(f.set_state(st2), fmi3OK);
    // SAFETY: a live instance.
    assert_eq!(unsafe { (a.fmi3Terminate)(f.c) }, fmi3OK);
    f.free_state(st);
    f.free_state(st2);
    let status = [
        "logStatusWarning",
        "logStatusDiscard",
        "logStatusError",
        "logStatusFatal",
    ];
    let lines = f.sink.lines();
    assert!(
        lines
            .iter()
            .all(|(s, cat, _)| *s != fmi3OK && status.contains(&cat.as_deref().unwrap_or(""))),
        "status messages only: {lines:?}"
    );
    let n = lines.len();
    assert_eq!(f.step(0.0, t.step).0, fmi3Error);
    let lines = f.sink.lines();
    assert_eq!(lines.len(), n + 1);
    assert_eq!(lines[n].0, fmi3Error);
    assert_eq!(lines[n].1.as_deref(), Some("logStatusError"));

    let g = Fmu3::with(
        t,
        &Args3 {
            logging_on: true,
            ..Args3::default()
        },
    );
    g.init();
    g.run(0.0, 1);
    let lines = g.sink.lines();
    let has = |cat: &str, m: Option<&str>| {
        lines
            .iter()
            .any(|(_, c, text)| c.as_deref() == Some(cat) && m.is_none_or(|m| m == text))
    };
    assert!(has("logCalls", Some("fmi3DoStep")), "{lines:?}");
    assert!(has("logCalls", Some("fmi3SetFloat64")), "{lines:?}");
    assert!(has("logEvents", None), "{lines:?}");
    for (_, c, m) in &lines {
        let c = c.as_deref().unwrap_or("<NULL>");
        assert!(t.info.log_categories.contains(&c), "{c}: {m}");
    }
    // SAFETY: arrays of the counts given.
    unsafe {
        let off = [c"logCalls".as_ptr(), c"logEvents".as_ptr()];
        assert_eq!(
            (a.fmi3SetDebugLogging)(g.c, fmi3False, 2, off.as_ptr()),
            fmi3OK
        );
        let n = g.sink.len();
        g.run(t.step, 1);
        assert_eq!(g.sink.len(), n, "{}", g.sink.dump());
        let bad = [c"noSuchCategory".as_ptr()];
        let s = (a.fmi3SetDebugLogging)(g.c, fmi3True, 1, bad.as_ptr());
        assert_error_terminates(&g, s, n, "unknown log category \"noSuchCategory\"");
    }
}

/// §4.2.1 fmi3GetOutputDerivatives: allowed in Step Mode and Terminated only; the
/// derivatives the model provides, 1 ≤ order ≤ maxOutputDerivativeOrder, every other
/// request refused.
pub fn output_derivatives(t: &Target) {
    let f = Fmu3::new(t);
    let get = |vr: u32, order: i32, d: &mut [f64; 1]| {
        // SAFETY: one value reference, order and value.
        unsafe { (f.api.fmi3GetOutputDerivatives)(f.c, &vr, 1, &order, d.as_mut_ptr(), 1) }
    };
    let y = t.derivative_outputs.first().copied().unwrap_or(t.output());
    let mut d = [f64::NAN];
    let seen = f.sink.len();
    let s = get(y, 1, &mut d);
    assert_error_terminates(
        &f,
        s,
        seen,
        "fmi3GetOutputDerivatives: illegal call sequence",
    );
    f.init();
    f.run(0.0, 1);
    let max = t.info.max_output_derivative_order;
    for &vr in t.derivative_outputs {
        assert_eq!(get(vr, 1, &mut d), fmi3OK, "{vr}: {}", f.sink.dump());
        assert!(d[0].is_finite());
    }
    let (seen, s) = (f.sink.len(), get(y, 1, &mut d));
    if t.derivative_outputs.is_empty() {
        assert_error_terminates(&f, s, seen, "outside 1..=0");
        return;
    }
    assert_eq!(s, fmi3OK);
    // SAFETY: a live instance.
    assert_eq!(unsafe { (f.api.fmi3Terminate)(f.c) }, fmi3OK);
    let mut d2 = [f64::NAN];
    assert_eq!(get(y, 1, &mut d2), fmi3OK, "allowed in Terminated");
    assert_eq!(d, d2);
    let seen = f.sink.len();
    let s = get(y, max + 1, &mut d2);
    assert_error_terminates(&f, s, seen, &format!("outside 1..={max}"));
    let without = t
        .outputs()
        .into_iter()
        .filter(|vr| !t.derivative_outputs.contains(vr));
    for vr in without.take(3) {
        f.init();
        let seen = f.sink.len();
        let s = get(vr, 1, &mut d2);
        assert_error_terminates(&f, s, seen, "provides no derivative");
    }
}

/// §2.2.7.4 fmi3GetFMUState ("all information required to continue from the current
/// state") with §2.3.1 (an fmi3Error in Instantiated enters Terminated, where the FMU-state
/// functions are allowed): a state taken in a Terminated that has no model yet is settable.
pub fn a_state_taken_in_terminated_before_initialization_is_settable(t: &Target) {
    let f = Fmu3::new(t);
    assert_eq!(f.step(0.0, t.step).0, fmi3Error, "illegal in Instantiated");
    let st = f.get_state();
    assert_eq!(f.set_state(st), fmi3OK, "{}", f.sink.dump());
    f.free_state(st);
}

/// §2.3.1 (fmi3FreeInstance frees everything; the library may be unloaded): a copy of the
/// library is loaded, instantiated through FMI 3.0, initialized, stepped, freed and
/// unloaded (dlclose, FreeLibrary) twenty times.
pub fn loading_and_unloading_the_library_repeatedly(t: &Target) {
    let copy = crate::conformance::library_copy(t, "fmi3");
    let tok = CString::new(t.info.guid).unwrap();
    for cycle in 0..20 {
        let lib = crate::library::Library::open(&copy);
        // SAFETY: an FMU library exports the fmi3 functions with these signatures.
        let a = unsafe { Api3::load(lib) };
        let sink = Sink3::default();
        let env = &sink as *const Sink3 as *mut c_void;
        // SAFETY: valid arguments; the instance is freed before the library is unloaded.
        unsafe {
            let c = (a.fmi3InstantiateCoSimulation)(
                c"u".as_ptr(),
                tok.as_ptr(),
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
            assert!(!c.is_null(), "cycle {cycle}: {}", sink.dump());
            assert_eq!(
                (a.fmi3EnterInitializationMode)(c, 0, 0.0, 0.0, 0, 0.0),
                fmi3OK
            );
            assert!(
                initialized((a.fmi3ExitInitializationMode)(c)),
                "{}",
                sink.dump()
            );
            let (mut e, mut term, mut early, mut last) = (0u8, 0u8, 0u8, 0.0);
            let s = (a.fmi3DoStep)(c, 0.0, t.step, 1, &mut e, &mut term, &mut early, &mut last);
            assert_eq!(s, fmi3OK);
            (a.fmi3FreeInstance)(c);
            lib.close();
        }
    }
    std::fs::remove_file(&copy).ok();
}
