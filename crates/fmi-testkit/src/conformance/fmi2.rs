//! The FMI 2.0 Co-Simulation conformance checks, each a function of the [`Target`] that
//! panics on a violation. The sections are those of FMI 2.0.4; the messages checked are
//! the `fmi-export` layer's. [`crate::conformance_tests!`] makes one `#[test]` of each.

use crate::fmi2::{Api, LogSink, callbacks};
use crate::instance::fmi2::{Fmu2, initialized, instantiate};
use crate::target::{Target, bits, start_real};
use fmi_export::fmi2::types::fmi2Status::*;
use fmi_export::fmi2::types::*;
use fmi_export::variables::{Causality, Start, VarType, Variability};
use std::ffi::{CStr, CString, c_char};
use std::sync::Arc;

fn api(t: &Target) -> &'static Api {
    crate::fmi2::api(&t.library)
}

/// §2.1.4: fmi2GetVersion is "2.0", fmi2GetTypesPlatform "default".
pub fn version_and_types_platform(t: &Target) {
    let a = api(t);
    // SAFETY: static NUL-terminated strings of the FMU.
    unsafe {
        assert_eq!(CStr::from_ptr((a.fmi2GetVersion)()).to_str(), Ok("2.0"));
        assert_eq!(
            CStr::from_ptr((a.fmi2GetTypesPlatform)()).to_str(),
            Ok("default")
        );
    }
    assert_eq!(Api::COUNT, 34, "fmi2Functions.h declares 34 functions");
}

/// §4.2.4 (the state machine) and §2.1.6: Instantiated → Initialization Mode → Step
/// Complete → Terminated → (fmi2Reset) Instantiated and again; calculated values are
/// readable in Initialization Mode, every Real after initialization is finite, outputs
/// are readable after fmi2Terminate, fmi2GetReal is not allowed in Instantiated.
pub fn lifecycle(t: &Target) {
    let a = api(t);
    let f = Fmu2::new(t);
    let (h, u) = (t.step, t.input());
    let computed = t.vrs(|v| v.ty == VarType::Real && v.is_computed());
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(f.set(u, t.input_value(u)), fmi2OK, "inputs in Instantiated");
        assert_eq!((a.fmi2SetupExperiment)(f.c, 1, 1e-6, 0.0, 1, 1.0), fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
        let v = f
            .get(&computed)
            .unwrap_or_else(|s| panic!("{s:?}: {}", f.sink.dump()));
        assert!(v.iter().all(|x| x.is_finite()), "in initialization: {v:?}");
        assert_eq!(
            f.set(u, t.input_value(u)),
            fmi2OK,
            "inputs in initialization"
        );
        assert!(f.get(&computed).is_ok(), "after a set: {}", f.sink.dump());
        let s = (a.fmi2ExitInitializationMode)(f.c);
        assert!(initialized(s), "{s:?}: {}", f.sink.dump());
    }
    let reals = t.vrs(|v| v.ty == VarType::Real);
    let vals = f.get(&reals).unwrap();
    assert!(vals.iter().all(|x| x.is_finite()), "{vals:?}");
    f.run(0.0, 10);
    let last = f.last_successful_time().unwrap();
    assert!((last - 10.0 * h).abs() < 1e-12 * h.max(1.0), "{last}");
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((a.fmi2Terminate)(f.c), fmi2OK);
        assert!(
            f.get(&t.outputs()).is_ok(),
            "outputs readable after terminate"
        );
        assert_eq!(f.step(last, h), fmi2Error);
        assert_eq!((a.fmi2Reset)(f.c), fmi2OK);
    }
    assert_eq!(f.get(&[u]), Err(fmi2Error), "fmi2GetReal in Instantiated");
    f.init();
    assert_eq!(f.step(0.0, h), fmi2OK);
}

/// §2.1.6 fmi2Reset: the instance returns to Instantiated with every variable at its start
/// value.
pub fn reset_restores_the_start_values(t: &Target) {
    let a = api(t);
    let f = Fmu2::new(t);
    let u = t.input();
    let x0 = t.input_value(u);
    f.init();
    assert_eq!(f.set(u, x0 + 1.0), fmi2OK);
    f.run(0.0, 2);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!((a.fmi2Reset)(f.c), fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
    }
    let known = t.vrs(|v| v.ty == VarType::Real && v.is_known());
    let starts: Vec<f64> = known
        .iter()
        .map(|&vr| start_real(t.variable(vr).unwrap()))
        .collect();
    assert_eq!(f.get(&known).unwrap(), starts);
}

/// §2.1.5 fmi2SetDebugLogging: the declared categories switch on and off, an unknown one
/// is refused naming it (silently once the error category is off), nCategories = 0 sets
/// all; every category the layer writes is declared in `<LogCategories>`, and with
/// loggingOn = true calls and events are reported, each line in a declared category.
pub fn debug_logging_categories(t: &Target) {
    for c in fmi_export::logging::LAYER_CATEGORIES {
        assert!(t.info.log_categories.contains(&c), "{c} is not declared");
    }
    let a = api(t);
    let f = Fmu2::new(t);
    // SAFETY: arrays of the counts given.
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
        assert!(f.sink.contains("noSuchCategory"), "{}", f.sink.dump());
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, fmi2False, 0, std::ptr::null()),
            fmi2OK
        );
        let n = f.sink.lines().len();
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, fmi2True, 1, bad.as_ptr()),
            fmi2Error
        );
        assert_eq!(
            f.sink.lines().len(),
            n,
            "errors are silent when switched off"
        );
        let status = [c"logStatusError".as_ptr(), c"logStatusDiscard".as_ptr()];
        assert_eq!(
            (a.fmi2SetDebugLogging)(f.c, fmi2True, 2, status.as_ptr()),
            fmi2OK
        );
    }
    let g = Fmu2::with(t, None, true);
    g.init();
    g.run(0.0, 1);
    let lines = g.sink.lines();
    assert!(
        lines
            .iter()
            .any(|(_, c, m)| c == "logCalls" && m == "fmi2DoStep"),
        "{lines:?}"
    );
    assert!(
        lines
            .iter()
            .any(|(_, c, m)| c == "logEvents" && m.contains("initialized")),
        "{lines:?}"
    );
    for (_, c, m) in &lines {
        assert!(t.info.log_categories.contains(&c.as_str()), "{c}: {m}");
    }
}

/// §2.1.7: the Integer, Boolean and String getters and setters: start values set and read
/// back, empty requests with NULL arrays, a value of another type refused, a fixed String
/// parameter refused after initialization.
pub fn values_of_each_type(t: &Target) {
    let a = api(t);
    let f = Fmu2::new(t);
    let ints = t.vrs(|v| v.ty == VarType::Integer);
    let int_starts: Vec<i32> = ints
        .iter()
        .map(|&vr| match t.variable(vr).unwrap().start {
            Start::Integer(i) => i,
            _ => 0,
        })
        .collect();
    let strings = t.vrs(|v| v.ty == VarType::String && v.is_known());
    let string_start = |vr: u32| match t.variable(vr).unwrap().start {
        Start::String(s) => s,
        _ => "",
    };
    // SAFETY: arrays of the counts given (NULL for none).
    unsafe {
        for (&vr, &x) in ints.iter().zip(&int_starts) {
            if t.variable(vr).unwrap().is_known() {
                assert_eq!(f.set_int(vr, x), fmi2OK, "{}", f.sink.dump());
            }
        }
        let null = std::ptr::null();
        let none = std::ptr::null();
        assert_eq!((a.fmi2SetBoolean)(f.c, null, 0, none), fmi2OK);
        assert_eq!((a.fmi2SetInteger)(f.c, null, 0, none), fmi2OK);
        assert_eq!((a.fmi2SetString)(f.c, null, 0, std::ptr::null()), fmi2OK);
        for &vr in &strings {
            assert_eq!(f.set_str(vr, string_start(vr)), fmi2OK, "{}", f.sink.dump());
        }
        f.init();
        let mut i = vec![0i32; ints.len()];
        assert_eq!(
            (a.fmi2GetInteger)(f.c, ints.as_ptr(), ints.len(), i.as_mut_ptr()),
            fmi2OK
        );
        assert_eq!(i, int_starts);
        assert_eq!(
            (a.fmi2GetBoolean)(f.c, null, 0, std::ptr::null_mut()),
            fmi2OK
        );
        let real = t.output();
        let mut b = [7i32];
        assert_eq!((a.fmi2GetBoolean)(f.c, &real, 1, b.as_mut_ptr()), fmi2Error);
        assert_eq!((a.fmi2GetInteger)(f.c, &real, 1, b.as_mut_ptr()), fmi2Error);
        let mut sp: [fmi2String; 1] = [std::ptr::null()];
        assert_eq!((a.fmi2GetString)(f.c, &real, 1, sp.as_mut_ptr()), fmi2Error);
        assert_eq!(b, [7], "nothing written on failure");
        for &vr in &strings {
            assert_eq!((a.fmi2GetString)(f.c, &vr, 1, sp.as_mut_ptr()), fmi2OK);
            assert_eq!(CStr::from_ptr(sp[0]).to_str(), Ok(string_start(vr)));
            let v = t.variable(vr).unwrap();
            if v.causality == Causality::Parameter && v.variability == Variability::Fixed {
                assert_eq!(f.set_str(vr, "x"), fmi2Error, "{} after init", v.name);
            }
        }
    }
}

/// §2.2.7 (min, max): a value outside a variable's declared range is refused with
/// fmi2Error naming the range, and the variable keeps its value; the start values are in
/// range.
pub fn values_outside_min_max_are_refused(t: &Target) {
    let bounded = t.vrs(|v| {
        v.is_known()
            && matches!(v.ty, VarType::Real | VarType::Integer)
            && (v.min.is_some() || v.max.is_some())
    });
    let f = Fmu2::new(t);
    // SAFETY: a live instance.
    unsafe { assert_eq!((api(t).fmi2EnterInitializationMode)(f.c), fmi2OK) };
    for vr in bounded {
        let v = t.variable(vr).unwrap();
        let outside = [v.min.map(|m| m - 1.0), v.max.map(|m| m + 1.0)];
        for x in outside.into_iter().flatten() {
            let s = match v.ty {
                VarType::Real => f.set(vr, x),
                _ if x.abs() < 2.0e9 => f.set_int(vr, x as i32),
                _ => continue,
            };
            assert_eq!(s, fmi2Error, "{} = {x}", v.name);
            assert!(
                f.sink
                    .contains(&format!("{} (vr {vr}) = {x} is outside [", v.name)),
                "{}",
                f.sink.dump()
            );
        }
        if v.ty == VarType::Real {
            assert_eq!(f.get(&[vr]).unwrap(), vec![start_real(v)], "{}", v.name);
            assert_eq!(f.set(vr, start_real(v)), fmi2OK, "{}", v.name);
        }
    }
}

/// §2.1.9 (providesDirectionalDerivative = false), §4.2.2 fmi2CancelStep (no asynchronous
/// steps) and §4.2.3 (the status queries): what the FMU does not provide is refused.
pub fn unsupported_functions_and_status_queries(t: &Target) {
    let a = api(t);
    let f = Fmu2::new(t);
    f.init();
    let (y, u) = (t.output(), t.input());
    // SAFETY: one value reference and one value each, output pointers valid.
    unsafe {
        let (mut d, dv) = (0.0, 1.0);
        assert_eq!(
            (a.fmi2GetDirectionalDerivative)(f.c, &y, 1, &u, 1, &dv, &mut d),
            fmi2Error
        );
        assert!(
            f.sink.contains("providesDirectionalDerivative"),
            "{}",
            f.sink.dump()
        );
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
            fmi2Discard,
            "no failed step"
        );
        assert_eq!((a.fmi2GetBooleanStatus)(f.c, 99, &mut bv), fmi2Error);
        let mut x = f64::NAN;
        assert_eq!(
            (a.fmi2GetRealStatus)(f.c, fmi2LastSuccessfulTime, &mut x),
            fmi2OK
        );
        assert_eq!(x, 0.0);
    }
}

/// §4.2.1: fmi2SetRealInputDerivatives (inputs only, order 1, finite) and
/// fmi2GetRealOutputDerivatives (outputs, 1 ≤ order ≤ maxOutputDerivativeOrder, the
/// derivatives the model provides; nothing written on failure).
pub fn input_and_output_derivatives(t: &Target) {
    let a = api(t);
    let f = Fmu2::new(t);
    f.init();
    let (u, y) = (t.input(), t.output());
    let (o1, o2, slope, nan) = (1, 2, 1.0, f64::NAN);
    // SAFETY: one value reference, order and value each.
    unsafe {
        let d =
            |vr: u32, order: i32, x: f64| (a.fmi2SetRealInputDerivatives)(f.c, &vr, 1, &order, &x);
        assert_eq!(d(u, o1, slope), fmi2OK, "{}", f.sink.dump());
        assert_eq!(d(u, o2, slope), fmi2Error);
        assert_eq!(d(y, o1, slope), fmi2Error, "an output");
        assert_eq!(d(u, o1, nan), fmi2Error);
        assert_eq!(d(u, o1, 0.0), fmi2OK);
    }
    assert_eq!(f.step(0.0, t.step), fmi2OK, "{}", f.sink.dump());
    let get = |vrs: &[u32], order: i32, out: &mut [f64]| {
        let orders = vec![order; vrs.len()];
        // SAFETY: arrays of vrs.len() elements.
        unsafe {
            (a.fmi2GetRealOutputDerivatives)(
                f.c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                out.as_mut_ptr(),
            )
        }
    };
    let with = t.derivative_outputs;
    let mut der = vec![f64::NAN; with.len()];
    assert_eq!(get(with, 1, &mut der), fmi2OK, "{}", f.sink.dump());
    assert!(der.iter().all(|x| x.is_finite()), "{der:?}");
    let max = t.info.max_output_derivative_order;
    assert_eq!(
        with.is_empty(),
        max == 0,
        "derivative_outputs and maxOutputDerivativeOrder"
    );
    let mut d = [f64::NAN];
    assert_eq!(
        get(&[y], max + 1, &mut d),
        fmi2Error,
        "order above the maximum"
    );
    assert_eq!(get(&[y], 0, &mut d), fmi2Error, "order 0");
    assert_eq!(get(&[u], 1, &mut d), fmi2Error, "an input");
    for vr in t.outputs().into_iter().filter(|vr| !with.contains(vr)) {
        assert_eq!(get(&[vr], 1, &mut d), fmi2Error, "no derivative of {vr}");
    }
    assert!(d[0].is_nan(), "no partial success");
}

/// §4.2.4: a call the state machine does not allow returns fmi2Error, logs "illegal call
/// sequence" and changes nothing (the normal sequence still works); the logger is always
/// called with the format "%s".
pub fn illegal_call_sequences(t: &Target) {
    let a = api(t);
    let f = Fmu2::new(t);
    let h = t.step;
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(f.step(0.0, h), fmi2Error);
        assert!(
            f.sink.contains("fmi2DoStep: illegal call sequence"),
            "{}",
            f.sink.dump()
        );
        assert_eq!((a.fmi2ExitInitializationMode)(f.c), fmi2Error);
        assert_eq!((a.fmi2Terminate)(f.c), fmi2Error);
        assert_eq!(f.last_successful_time(), Err(fmi2Error));
        f.init();
        assert_eq!((a.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 0, 0.0), fmi2Error);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2Error);
        assert_eq!(f.step(0.0, h), fmi2OK);
        assert_eq!((a.fmi2Terminate)(f.c), fmi2OK);
        assert_eq!((a.fmi2Terminate)(f.c), fmi2Error);
        assert_eq!(f.set(t.input(), 1.0), fmi2Error);
    }
    assert!(
        !f.sink
            .lines()
            .iter()
            .any(|(_, _, m)| m.starts_with("BAD FORMAT")),
        "the logger is always called with \"%s\""
    );
}

/// §2.1.3 (fmi2Error: the function was called with invalid arguments): NULL instances,
/// arrays and output pointers are refused without a crash; fmi2FreeInstance(NULL) and
/// fmi2FreeFMUstate of NULL are no-ops; the instance stays usable.
pub fn null_arguments(t: &Target) {
    let a = api(t);
    let f = Fmu2::new(t);
    let (u, y) = (t.input(), t.output());
    let null_c = std::ptr::null_mut();
    // SAFETY: NULLs the FMU must refuse; otherwise valid arguments.
    unsafe {
        assert_eq!((a.fmi2DoStep)(null_c, 0.0, t.step, 0), fmi2Error);
        assert_eq!((a.fmi2Reset)(null_c), fmi2Error);
        assert_eq!((a.fmi2Terminate)(null_c), fmi2Error);
        assert_eq!((a.fmi2EnterInitializationMode)(null_c), fmi2Error);
        (a.fmi2FreeInstance)(null_c);
        f.init();
        let mut v = [0.0];
        assert_eq!(
            (a.fmi2GetReal)(f.c, std::ptr::null(), 1, v.as_mut_ptr()),
            fmi2Error
        );
        assert_eq!((a.fmi2GetReal)(f.c, &y, 1, std::ptr::null_mut()), fmi2Error);
        assert_eq!((a.fmi2SetReal)(f.c, &u, 1, std::ptr::null()), fmi2Error);
        let s = [std::ptr::null::<c_char>()];
        let string = t
            .vrs(|v| v.ty == VarType::String)
            .first()
            .copied()
            .unwrap_or(u);
        assert_eq!((a.fmi2SetString)(f.c, &string, 1, s.as_ptr()), fmi2Error);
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
        assert!(f.sink.contains("must not be NULL"), "{}", f.sink.dump());
    }
    assert_eq!(f.step(0.0, t.step), fmi2OK, "still usable");
}

/// §2.1.7: an unknown value reference, or one of another type, is refused with fmi2Error
/// naming it, and a getter writes nothing on failure ("no partial success").
pub fn unknown_value_references_and_wrong_types(t: &Target) {
    let f = Fmu2::new(t);
    f.init();
    let a = api(t);
    let bad = t.unknown_vr();
    let vrs = [t.output(), bad];
    let mut v = [-7.0, -7.0];
    // SAFETY: arrays of two elements.
    let s = unsafe { (a.fmi2GetReal)(f.c, vrs.as_ptr(), 2, v.as_mut_ptr()) };
    assert_eq!(s, fmi2Error);
    assert_eq!(v, [-7.0, -7.0], "nothing written on failure");
    assert!(
        f.sink.contains(&format!("value reference {bad}")),
        "{}",
        f.sink.dump()
    );
    assert_eq!(f.set(bad + 1, 1.0), fmi2Error);
    assert!(f.sink.contains(&format!("value reference {}", bad + 1)));
    for vr in t.vrs(|v| v.ty != VarType::Real) {
        assert_eq!(f.get(&[vr]), Err(fmi2Error), "{vr} as Real");
        assert_eq!(f.set(vr, 1.0), fmi2Error, "{vr} as Real");
    }
    let mut i = [0i32];
    // SAFETY: one value reference, one value.
    let s = unsafe { (a.fmi2GetInteger)(f.c, &vrs[0], 1, i.as_mut_ptr()) };
    assert_eq!(s, fmi2Error, "a Real as Integer");
}

/// §2.1.7 and §4.2.4: non-finite values are refused, a call with one good and one bad
/// value applies neither, outputs and calculated parameters cannot be set, fixed
/// parameters not after initialization; inputs can.
pub fn non_finite_and_forbidden_sets_leave_the_instance_unchanged(t: &Target) {
    let f = Fmu2::new(t);
    f.init();
    let a = api(t);
    let u = t.input();
    let x0 = f.get(&[u]).unwrap()[0];
    for bad in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
        assert_eq!(f.set(u, bad), fmi2Error);
    }
    let vrs = [u, u];
    let vals = [x0 + 1.0, f64::NAN];
    // SAFETY: arrays of two elements.
    let s = unsafe { (a.fmi2SetReal)(f.c, vrs.as_ptr(), 2, vals.as_ptr()) };
    assert_eq!(s, fmi2Error);
    assert_eq!(f.get(&[u]).unwrap(), vec![x0], "neither applied");
    assert!(f.sink.contains("is not finite"), "{}", f.sink.dump());
    for vr in t.vrs(|v| v.ty == VarType::Real && v.is_computed()) {
        assert_eq!(f.set(vr, 1.0), fmi2Error, "computed {vr} cannot be set");
    }
    let fixed = t.vrs(|v| {
        v.ty == VarType::Real
            && v.causality == Causality::Parameter
            && v.variability == Variability::Fixed
    });
    for &vr in &fixed {
        let v = t.variable(vr).unwrap();
        assert_eq!(f.set(vr, start_real(v)), fmi2Error, "{} after init", v.name);
        assert_eq!(f.get(&[vr]).unwrap(), vec![start_real(v)]);
    }
    if !fixed.is_empty() {
        assert!(f.sink.contains("fixed parameter"), "{}", f.sink.dump());
    }
    assert_eq!(f.set(u, x0 + 1.0), fmi2OK, "inputs can be set");
}

/// §4.2.2 fmi2DoStep: currentCommunicationPoint must be the FMU's time (to 1e-9·max(1,|t|))
/// and communicationStepSize finite and > 0; a refused step changes nothing; variable step
/// sizes (canHandleVariableCommunicationStepSize).
pub fn communication_point_and_step_size_checks(t: &Target) {
    let f = Fmu2::new(t);
    f.init();
    let h = t.step;
    assert_eq!(f.step(0.0, h), fmi2OK);
    let before = f.get(&t.outputs()).unwrap();
    assert_eq!(f.step(0.5, h), fmi2Error, "wrong communication point");
    assert!(
        f.sink.contains("currentCommunicationPoint"),
        "{}",
        f.sink.dump()
    );
    for bad in [0.0, -h, f64::NAN, f64::INFINITY] {
        assert_eq!(f.step(h, bad), fmi2Error, "h = {bad}");
    }
    assert_eq!(f.step(f64::NAN, h), fmi2Error);
    assert_eq!(
        bits(&f.get(&t.outputs()).unwrap()),
        bits(&before),
        "unchanged"
    );
    assert_eq!(f.step(h * (1.0 + 1e-12), h), fmi2OK, "within the tolerance");
    assert_eq!(f.step(2.0 * h, 0.5 * h), fmi2OK);
    assert_eq!(f.step(2.5 * h, 3.0 * h), fmi2OK);
}

/// §2.1.6 fmi2SetupExperiment (stopTimeDefined): a step past the stop time is refused, one
/// to it accepted.
pub fn stop_time_is_enforced(t: &Target) {
    let a = api(t);
    let f = Fmu2::new(t);
    let h = t.step;
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(
            (a.fmi2SetupExperiment)(f.c, 0, 0.0, 0.0, 1, 2.0 * h),
            fmi2OK
        );
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
        assert!(initialized((a.fmi2ExitInitializationMode)(f.c)));
    }
    assert_eq!(f.step(0.0, 3.0 * h), fmi2Error);
    assert_eq!(f.step(0.0, 2.0 * h), fmi2OK);
}

/// §2.1.8: fmi2GetFMUstate/fmi2SetFMUstate on the same instance and
/// fmi2SerializeFMUstate/fmi2DeSerializeFMUstate into a fresh, uninitialized instance both
/// continue bit for bit; fmi2GetFMUstate into an existing state overwrites it; the
/// serialization is deterministic.
pub fn state_round_trips_continue_bit_identically(t: &Target) {
    let f = Fmu2::new(t);
    f.init();
    let h = t.step;
    f.run(0.0, 5);
    let s = f.get_state();
    let bytes = f.serialize(s);
    let reference = f.run(5.0 * h, 8);
    assert_eq!(f.set_state(s), fmi2OK);
    assert_eq!(f.run(5.0 * h, 8), reference);
    let mut s2 = s;
    // SAFETY: an existing state of this instance.
    assert_eq!(unsafe { (f.api.fmi2GetFMUstate)(f.c, &mut s2) }, fmi2OK);
    assert_eq!(s2, s, "overwritten in place");
    f.free_state(s);
    let g = Fmu2::new(t);
    let d = g.deserialize(&bytes).unwrap();
    let st = g.set_state(d);
    assert!(initialized(st), "{st:?}: {}", g.sink.dump());
    assert_eq!(g.run(5.0 * h, 8), reference);
    assert_eq!(g.serialize(d), bytes, "serialization is deterministic");
    g.free_state(d);
}

/// §2.1.8: a state taken in Instantiated restores the values set before it.
pub fn state_of_an_instantiated_fmu_round_trips(t: &Target) {
    let f = Fmu2::new(t);
    let u = t.input();
    let x0 = t.input_value(u);
    assert_eq!(f.set(u, x0 + 1.0), fmi2OK);
    let s = f.get_state();
    assert_eq!(f.set(u, x0 + 2.0), fmi2OK);
    assert_eq!(f.set_state(s), fmi2OK);
    f.init();
    assert_eq!(f.get(&[u]).unwrap(), vec![x0 + 1.0]);
    f.free_state(s);
}

/// §2.1.8 fmi2DeSerializeFMUstate: empty, garbage, truncated and corrupted bytes and a
/// state of another FMU (GUID) are refused saying why; a wrong buffer size for
/// fmi2SerializeFMUstate and a pointer that is no FMU state are refused; the instance
/// stays usable.
pub fn corrupted_truncated_and_foreign_states_are_refused(t: &Target) {
    let f = Fmu2::new(t);
    f.init();
    f.run(0.0, 2);
    let s = f.get_state();
    let bytes = f.serialize(s);
    f.free_state(s);
    assert_eq!(f.deserialize(&[]), Err(fmi2Error));
    assert_eq!(
        f.deserialize(b"garbage garbage garbage garbage"),
        Err(fmi2Error)
    );
    assert!(f.sink.contains("bad magic"), "{}", f.sink.dump());
    for n in [1, 8, 12, 20, bytes.len() / 2, bytes.len() - 1] {
        assert_eq!(
            f.deserialize(&bytes[..n]),
            Err(fmi2Error),
            "truncated to {n}"
        );
    }
    assert!(f.sink.contains("truncated"), "{}", f.sink.dump());
    let mut corrupt = bytes.clone();
    let mid = corrupt.len() - 20;
    corrupt[mid] ^= 1;
    assert_eq!(f.deserialize(&corrupt), Err(fmi2Error));
    assert!(f.sink.contains("checksum"), "{}", f.sink.dump());
    // the same layout with another GUID, the checksum recomputed: only the GUID differs
    let mut foreign = bytes.clone();
    foreign[17] = if foreign[17] == b'0' { b'1' } else { b'0' };
    let n = foreign.len() - 8;
    let sum = fmi_export::snapshot::fnv1a_64(&foreign[..n]);
    foreign[n..].copy_from_slice(&sum.to_le_bytes());
    assert_eq!(f.deserialize(&foreign), Err(fmi2Error));
    assert!(f.sink.contains("GUID"), "{}", f.sink.dump());
    let s = f.get_state();
    let mut small = vec![0u8; 4];
    // SAFETY: a 4-byte buffer, announced as such.
    let st = unsafe { (f.api.fmi2SerializeFMUstate)(f.c, s, small.as_mut_ptr() as *mut c_char, 4) };
    assert_eq!(st, fmi2Error);
    let mut not_a_state = [0u64; 8];
    assert_eq!(
        f.set_state(not_a_state.as_mut_ptr() as fmi2FMUstate),
        fmi2Error
    );
    f.free_state(s);
    assert_eq!(f.step(2.0 * t.step, t.step), fmi2OK, "still usable");
}

/// The input value of instance `i` of the multi-instance checks: the run's value, shifted
/// by 5 % of its magnitude (at least 0.05) per instance.
fn input_of(t: &Target, vr: u32, i: usize) -> f64 {
    let x0 = t.input_value(vr);
    x0 + 0.05 * x0.abs().max(1.0) * i as f64
}

/// §4.3.1 (canBeInstantiatedOnlyOncePerProcess = false): sixteen instances with different
/// inputs are independent: each equals a lone instance with its inputs.
pub fn many_instances_are_independent(t: &Target) {
    let u = t.input();
    let run = |f: &Fmu2, i: usize| {
        f.run_with(0.0, 5, |vr| {
            if vr == u {
                input_of(t, u, i)
            } else {
                t.input_value(vr)
            }
        })
    };
    let fmus: Vec<Fmu2> = (0..16).map(|_| Fmu2::new(t)).collect();
    fmus.iter().for_each(Fmu2::init);
    let rows: Vec<_> = fmus.iter().enumerate().map(|(i, f)| run(f, i)).collect();
    let solo = Fmu2::new(t);
    solo.init();
    assert_eq!(run(&solo, 3), rows[3]);
    assert_ne!(rows[0], rows[15], "the input reaches the outputs");
}

/// §2.1.5 (the instance, not the thread, holds the state) and §4.3.1: an instance created
/// on one thread is stepped and freed on another, with the same results; eight instances
/// stepped on eight threads at once equal the same instances stepped one after another.
pub fn threads_are_bit_identical_to_sequential_runs(t: &Target) {
    let reference = {
        let g = Fmu2::new(t);
        g.init();
        g.run(0.0, 4)
    };
    let f = Fmu2::new(t);
    f.init();
    let rows = std::thread::spawn(move || {
        let rows = f.run(0.0, 4);
        drop(f);
        rows
    })
    .join()
    .unwrap();
    assert_eq!(rows, reference, "moved to another thread");

    const N: usize = 8;
    const STEPS: usize = 200;
    let u = t.input();
    let make = |i: usize| {
        let f = Fmu2::new(t);
        f.init();
        (f, i)
    };
    let drive = move |(f, i): (Fmu2, usize), t: &Target| {
        f.run_with(0.0, STEPS, |vr| {
            if vr == u {
                input_of(t, u, i)
            } else {
                t.input_value(vr)
            }
        })
    };
    let sequential: Vec<_> = (0..N).map(|i| drive(make(i), t)).collect();
    let barrier = Arc::new(std::sync::Barrier::new(N));
    let threads: Vec<_> = (0..N)
        .map(make)
        .map(|fi| {
            let (barrier, t) = (barrier.clone(), t.clone());
            std::thread::spawn(move || {
                barrier.wait();
                drive(fi, &t)
            })
        })
        .collect();
    let parallel: Vec<_> = threads.into_iter().map(|h| h.join().unwrap()).collect();
    for i in 0..N {
        assert_eq!(parallel[i], sequential[i], "instance {i}");
    }
    assert_ne!(sequential[0], sequential[1]);
}

/// §2.1.5 fmi2Instantiate: NULL for Model Exchange (no ModelExchange element), a foreign
/// GUID, an fmuType that is none, an empty instance name, NULL callbacks or logger; each
/// logged when a logger is there.
pub fn instantiate_refusals(t: &Target) {
    let guid = t.info.guid;
    let (c, sink) = instantiate(t, fmi2ModelExchange, guid, None, false);
    assert!(c.is_null());
    assert!(
        sink.contains("fmi2ModelExchange is refused"),
        "{}",
        sink.dump()
    );
    let other = "{00000000-0000-0000-0000-000000000000}";
    let (c, sink) = instantiate(t, fmi2CoSimulation, other, None, false);
    assert!(c.is_null());
    assert!(
        sink.contains("does not match this FMU's GUID"),
        "{}",
        sink.dump()
    );
    let (c, _) = instantiate(t, 7, guid, None, false);
    assert!(c.is_null());
    let a = api(t);
    let guid = CString::new(guid).unwrap();
    let sink = LogSink::default();
    let with_logger = callbacks(Some(&sink));
    let no_logger = fmi2CallbackFunctions {
        logger: None,
        ..callbacks(None)
    };
    // SAFETY: NUL-terminated strings; callbacks valid during the call, or NULL.
    unsafe {
        let inst = |name: &CStr, cbs: *const fmi2CallbackFunctions| {
            (a.fmi2Instantiate)(
                name.as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                cbs,
                0,
                0,
            )
        };
        assert!(inst(c"", &with_logger).is_null());
        assert!(
            sink.contains("instanceName must not be empty"),
            "{}",
            sink.dump()
        );
        let c = (a.fmi2Instantiate)(
            std::ptr::null(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &with_logger,
            0,
            0,
        );
        assert!(c.is_null(), "NULL instanceName");
        assert!(inst(c"x", &no_logger).is_null());
        assert!(inst(c"x", std::ptr::null()).is_null());
    }
}

/// §2.1.5 fmuResourceLocation: file URIs (with %-escapes, authority, `file:/`) and "" are
/// accepted; an unusable location gives a warning and an instance without resources.
pub fn resource_locations(t: &Target) {
    for loc in [
        "file:///tmp/some%20dir/resources",
        "file:/tmp/resources",
        "file:////tmp/resources",
        "file://localhost/tmp/resources/",
        "",
    ] {
        let f = Fmu2::with(t, Some(loc), false);
        assert!(!f.sink.contains("not usable"), "{loc}: {}", f.sink.dump());
    }
    let f = Fmu2::with(t, Some("http://example.com/r"), false);
    assert!(f.sink.contains("not usable"), "{}", f.sink.dump());
    f.init();
}

/// §2.1.5 (fmi2FreeInstance "unloads the loaded model and frees all the allocated memory"):
/// a copy of the library is loaded, instantiated, initialized, stepped, freed and unloaded
/// (dlclose, FreeLibrary) twenty times.
pub fn loading_and_unloading_the_library_repeatedly(t: &Target) {
    let copy = crate::conformance::library_copy(t, "fmi2");
    for cycle in 0..20 {
        let lib = crate::library::Library::open(&copy);
        // SAFETY: an FMU library exports the fmi2 functions with these signatures.
        let a = unsafe { Api::load(lib) };
        let sink = LogSink::default();
        let cbs = callbacks(Some(&sink));
        let guid = CString::new(t.info.guid).unwrap();
        // SAFETY: valid arguments; the instance is freed before the library is unloaded.
        unsafe {
            let c = (a.fmi2Instantiate)(
                c"u".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &cbs,
                0,
                0,
            );
            assert!(!c.is_null(), "cycle {cycle}: {}", sink.dump());
            assert_eq!((a.fmi2EnterInitializationMode)(c), fmi2OK);
            assert!(
                initialized((a.fmi2ExitInitializationMode)(c)),
                "{}",
                sink.dump()
            );
            assert_eq!((a.fmi2DoStep)(c, 0.0, t.step, 1), fmi2OK);
            (a.fmi2FreeInstance)(c);
            lib.close();
        }
    }
    std::fs::remove_file(&copy).ok();
}

/// The cycle valgrind checks for leaks (§2.1.5, §2.1.8: everything allocated is freed):
/// instantiate → initialize → step → get/serialize/deserialize/set/free the state, a
/// refused state, every output read → free, `HGR_LEAK_CYCLES` times (default 20).
pub fn leak_cycles(t: &Target) {
    let cycles: usize = std::env::var("HGR_LEAK_CYCLES")
        .ok()
        .and_then(|s| s.parse().ok())
        .unwrap_or(20);
    let outs = t.outputs();
    for _ in 0..cycles {
        let f = Fmu2::new(t);
        f.set_cheap();
        f.init();
        assert_eq!(f.step(0.0, t.step), fmi2OK);
        let s = f.get_state();
        let b = f.serialize(s);
        let d = f.deserialize(&b).unwrap();
        assert_eq!(f.set_state(d), fmi2OK);
        assert_eq!(f.deserialize(&b[..b.len() - 1]), Err(fmi2Error));
        assert_eq!(f.get(&outs).map(|v| v.len()), Ok(outs.len()));
        f.free_state(s);
        f.free_state(d);
    }
}
