//! The layer through the generic FMI 2.0 functions with the test model: step failure and
//! rollback, panics, the error state, build errors. The exported symbols of real FMUs are
//! tested through their cdylibs (the rotor's and the motor's C-ABI tests).

use crate::model::*;
use fmi_export::fmi2::api;
use fmi_export::fmi2::types::*;
use fmi_export::model::ParameterValues;
use fmi_testkit::fmi2::LogSink as Sink;
use std::ffi::CString;

fn callbacks(sink: &Sink) -> fmi2CallbackFunctions {
    fmi_testkit::fmi2::callbacks(Some(sink))
}

fn new_instance(sink: &Sink) -> fmi2Component {
    let cbs = callbacks(sink);
    let guid = CString::new(TEST_INFO.guid).unwrap();
    let c = unsafe {
        api::instantiate::<Ramp>(
            c"t".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            &cbs,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    c
}

fn init(c: fmi2Component) {
    unsafe {
        assert_eq!(
            api::setup_experiment::<Ramp>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            api::enter_initialization_mode::<Ramp>(c),
            fmi2Status::fmi2OK
        );
        assert_eq!(api::exit_initialization_mode::<Ramp>(c), fmi2Status::fmi2OK);
    }
}

fn x(c: fmi2Component) -> f64 {
    let mut v = [f64::NAN];
    assert_eq!(
        unsafe { api::get_real::<Ramp>(c, &VR_X, 1, v.as_mut_ptr()) },
        fmi2Status::fmi2OK
    );
    v[0]
}

fn set_torque(c: fmi2Component, t: f64) -> fmi2Status {
    unsafe { api::set_real::<Ramp>(c, &VR_U, 1, &t) }
}

#[test]
fn failed_step_is_discarded_and_rolled_back() {
    let sink = Sink::default();
    let c = new_instance(&sink);
    init(c);
    assert_eq!(set_torque(c, 10.0), fmi2Status::fmi2OK);
    unsafe {
        assert_eq!(api::do_step::<Ramp>(c, 0.0, 1.0, 1), fmi2Status::fmi2OK);
        assert_eq!(x(c), 10.0);
        let mut saved: fmi2FMUstate = std::ptr::null_mut();
        assert_eq!(
            api::get_fmu_state::<Ramp>(c, &mut saved),
            fmi2Status::fmi2OK
        );
        // ramp 10 -> 2010 over the step: fails at the end, after changing the state
        let (vr, order, slope) = (VR_U, 1, 2000.0);
        assert_eq!(
            api::set_real_input_derivatives::<Ramp>(c, &vr, 1, &order, &slope),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            api::do_step::<Ramp>(c, 1.0, 1.0, 1),
            fmi2Status::fmi2Discard
        );
        assert_eq!(x(c), 10.0, "rolled back to the start of the step");
        let mut t = f64::NAN;
        assert_eq!(
            api::get_real_status::<Ramp>(c, fmi2LastSuccessfulTime, &mut t),
            fmi2Status::fmi2OK
        );
        assert_eq!(t, 1.0);
        let mut term = 7;
        assert_eq!(
            api::get_boolean_status::<Ramp>(c, fmi2Terminated, &mut term),
            fmi2Status::fmi2OK
        );
        assert_eq!(term, fmi2False);
        // stepFailed: DoStep is not allowed, SetFMUstate brings the instance back
        assert_eq!(api::do_step::<Ramp>(c, 1.0, 0.5, 1), fmi2Status::fmi2Error);
        assert_eq!(api::set_fmu_state::<Ramp>(c, saved), fmi2Status::fmi2OK);
        assert_eq!(api::do_step::<Ramp>(c, 1.0, 0.5, 1), fmi2Status::fmi2OK);
        assert_eq!(x(c), 15.0, "the restored state has the slope cleared");
        api::free_fmu_state::<Ramp>(c, &mut saved);
        assert!(saved.is_null());
        api::free_instance::<Ramp>(c);
    }
    let log = sink.0.lock().unwrap();
    assert!(log.iter().any(|(s, cat, m)| *s == fmi2Status::fmi2Discard
        && cat == "logStatusDiscard"
        && m.contains("torque 2010 too large")
        && m.contains("rolled back")));
    assert!(
        log.iter()
            .any(|(_, _, m)| m.contains("illegal call sequence"))
    );
}

#[test]
fn panic_becomes_error_state_and_reset_recovers() {
    let sink = Sink::default();
    let c = new_instance(&sink);
    init(c);
    assert_eq!(set_torque(c, 666.0), fmi2Status::fmi2OK);
    unsafe {
        assert_eq!(api::do_step::<Ramp>(c, 0.0, 1.0, 1), fmi2Status::fmi2Error);
        // error state: values for debugging, no stepping, reset allowed
        x(c);
        assert_eq!(api::do_step::<Ramp>(c, 0.0, 1.0, 1), fmi2Status::fmi2Error);
        assert_eq!(api::reset::<Ramp>(c), fmi2Status::fmi2OK);
        init(c);
        assert_eq!(x(c), 0.0);
        assert_eq!(api::do_step::<Ramp>(c, 0.0, 1.0, 1), fmi2Status::fmi2OK);
        assert_eq!(x(c), 126.0, "reset restored the start value of u");
        api::free_instance::<Ramp>(c);
    }
    let log = sink.0.lock().unwrap();
    assert!(
        log.iter()
            .any(|(_, _, m)| m.contains("panic: deliberate test panic")
                && m.contains("in the state Error")),
        "{log:?}"
    );
}

#[test]
fn build_error_names_the_parameter_and_keeps_initialization_mode() {
    let sink = Sink::default();
    let c = new_instance(&sink);
    unsafe {
        let m = -1.0;
        assert_eq!(
            api::set_real::<Ramp>(c, &VR_K, 1, &m),
            fmi2Status::fmi2Error,
            "below min=\"0\""
        );
        let m = 0.0;
        assert_eq!(api::set_real::<Ramp>(c, &VR_K, 1, &m), fmi2Status::fmi2OK);
        assert_eq!(
            api::enter_initialization_mode::<Ramp>(c),
            fmi2Status::fmi2OK
        );
        assert_eq!(
            api::exit_initialization_mode::<Ramp>(c),
            fmi2Status::fmi2Error
        );
        let m = 2.0;
        assert_eq!(api::set_real::<Ramp>(c, &VR_K, 1, &m), fmi2Status::fmi2OK);
        assert_eq!(api::exit_initialization_mode::<Ramp>(c), fmi2Status::fmi2OK);
        api::free_instance::<Ramp>(c);
    }
    let log = sink.0.lock().unwrap();
    assert!(log.iter().any(|(_, _, m)| m.contains("k = 0 must be > 0")));
    assert!(
        log.iter()
            .any(|(_, _, m)| m.contains("k (vr") && m.contains("outside [0, inf]"))
    );
}

#[test]
fn parameter_values_start_from_the_model_description() {
    let p = ParameterValues::from_start_values(&TEST_INFO);
    assert_eq!(p.real(VR_U), 126.0);
    assert_eq!(p.real(VR_K), 1.0);
    assert_eq!(p.integer(VR_N), 8);
    assert_eq!(p.string(VR_FILE), "");
    assert!(p.get(VR_X).is_none(), "outputs are not knowns");
}
