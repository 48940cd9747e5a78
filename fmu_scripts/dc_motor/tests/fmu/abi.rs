//! The motor cdylib through its C ABI only (dlopen/dlsym), as an FMI master drives it:
//! the motor's own behaviour (a closed-loop run and the speed-input mode against the
//! physics module, its Integer code, its internal step limit, the refusal of the rotor's
//! GUID). The generic checks of both ABIs are the test kit's (`conformance`, `sequences`).
use dc_motor_pi::dc_motor::{DcMotor, Drive, MotorParams, MotorState, RPM, Shaft};
use dc_motor_pi::variables::*;
use fmi_export::fmi2::types::fmi2Status::*;
use fmi_export::fmi2::types::*;
use fmi_testkit::fmi2::{Api, C, LogSink as Sink, callbacks};
use std::ffi::CString;
use std::sync::Arc;

fn api() -> &'static Api {
    fmi_testkit::fmi2::api(&fmi_testkit::cdylib_file_name("dc_motor_pi"))
}

fn instantiate(guid: &str) -> C {
    instantiate_logged(guid).0
}

/// An instance and its log (both live to the end of the test process).
fn instantiate_logged(guid: &str) -> (C, &'static Arc<Sink>) {
    let sink: &'static Arc<Sink> = Box::leak(Box::new(Arc::new(Sink::default())));
    let cb = Box::leak(Box::new(callbacks(Some(sink.as_ref()))));
    let name = CString::new("motor").unwrap();
    let guid = CString::new(guid).unwrap();
    let c = unsafe {
        (api().fmi2Instantiate)(
            name.as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            cb,
            fmi2False,
            fmi2False,
        )
    };
    (c, sink)
}

fn set(c: C, vr: u32, x: f64) {
    assert_eq!(unsafe { (api().fmi2SetReal)(c, &vr, 1, &x) }, fmi2OK);
}

fn outputs(c: C) -> [f64; 4] {
    let vrs = [VR_TORQUE, VR_SPEED, VR_CURRENT, VR_VOLTAGE];
    let mut v = [0.0; 4];
    assert_eq!(
        unsafe { (api().fmi2GetReal)(c, vrs.as_ptr(), 4, v.as_mut_ptr()) },
        fmi2OK
    );
    v
}

fn steps(c: C, t0: f64, h: f64, n: usize) -> Vec<[f64; 4]> {
    (0..n)
        .map(|k| {
            let t = t0 + k as f64 * h;
            assert_eq!(unsafe { (api().fmi2DoStep)(c, t, h, fmi2True) }, fmi2OK);
            outputs(c)
        })
        .collect()
}

const H: f64 = 1e-4;

fn initialized(setpoint_rpm: f64, load: f64) -> C {
    let c = instantiate(GUID);
    assert!(!c.is_null());
    let a = api();
    unsafe {
        assert_eq!(
            (a.fmi2SetupExperiment)(c, fmi2False, 0.0, 0.0, fmi2False, 0.0),
            fmi2OK
        );
        assert_eq!((a.fmi2EnterInitializationMode)(c), fmi2OK);
    }
    set(c, VR_SPEED_SETPOINT, setpoint_rpm);
    set(c, VR_LOAD_TORQUE, load);
    assert_eq!(unsafe { (a.fmi2ExitInitializationMode)(c) }, fmi2OK);
    c
}

#[test]
fn lifecycle_and_closed_loop_run_equal_the_physics_module() {
    let version = unsafe { std::ffi::CStr::from_ptr((api().fmi2GetVersion)()) };
    assert_eq!(version.to_str().unwrap(), "2.0");
    let c = initialized(0.0, 0.0);
    set(c, VR_SPEED_SETPOINT, 3000.0);
    set(c, VR_LOAD_TORQUE, 20.0);
    let out = steps(c, 0.0, H, 5000);
    let last = out.last().unwrap();

    let mut m = DcMotor::new(MotorParams::default(), MotorState::default()).unwrap();
    for _ in 0..5000 {
        m.step(H, |_| Drive::Speed(3000.0 * RPM), |_| 20.0);
    }
    assert_eq!(last[1], m.state.omega / RPM, "speed");
    assert_eq!(last[0], m.torque(), "torque");
    assert!((last[1] - 3000.0).abs() < 3.0, "speed {}", last[1]);
    assert!(last[3].abs() <= 600.0);
    unsafe {
        assert_eq!((api().fmi2Terminate)(c), fmi2OK);
        (api().fmi2FreeInstance)(c);
    }
}

#[test]
fn the_rotor_guid_is_refused() {
    // The rotor FMU's GUID, as its modelDescription in this repository writes it.
    let xml = include_str!("../../../../modelDescription/modelDescription.xml");
    let rotor = fmi_build::guid::written_guid(xml).expect("a guid");
    assert_ne!(rotor, GUID);
    assert!(instantiate(rotor).is_null());
}

#[test]
fn huge_steps_and_tiny_solver_steps_are_refused_not_hung() {
    // 1e300 s, or 1 ms with solver.dt = 5e-324 s, would need more RK4 substeps than there
    // are: refused before anything changes (fmi2Error), naming the limit.
    let a = api();
    let c = initialized(3000.0, 0.0);
    let before = outputs(c);
    assert_eq!(
        unsafe { (a.fmi2DoStep)(c, 0.0, 1e300, fmi2True) },
        fmi2Error
    );
    assert_eq!(outputs(c), before);
    assert_eq!(unsafe { (a.fmi2DoStep)(c, 0.0, H, fmi2True) }, fmi2OK);
    let (d, sink) = instantiate_logged(GUID);
    unsafe {
        assert_eq!((a.fmi2EnterInitializationMode)(d), fmi2OK);
        assert_eq!((a.fmi2SetReal)(d, &VR_SOLVER_DT, 1, &5e-324), fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(d), fmi2OK);
        assert_eq!((a.fmi2DoStep)(d, 0.0, 1e-3, fmi2True), fmi2Error);
        assert!(sink.contains("RK4 substeps"), "{}", sink.dump());
        (a.fmi2FreeInstance)(c);
        (a.fmi2FreeInstance)(d);
    }
}

#[test]
fn speed_input_follows_the_shaft_and_delivers_the_shaft_torque() {
    // motor.speed_input = 1: the speed is the input (a ramp, through its derivative), the
    // torque output is k_t i − b ω, equal to the physics module driven the same way.
    let a = api();
    let c = instantiate(GUID);
    unsafe {
        assert_eq!((a.fmi2EnterInitializationMode)(c), fmi2OK);
        let (vr, one) = (VR_MOTOR_SPEED_INPUT, 1);
        assert_eq!((a.fmi2SetInteger)(c, &vr, 1, &one), fmi2OK);
    }
    set(c, VR_SPEED_SETPOINT, 2000.0);
    set(c, VR_SHAFT_SPEED, 0.0);
    assert_eq!(unsafe { (a.fmi2ExitInitializationMode)(c) }, fmi2OK);
    let rate = 5000.0; // rpm/s
    let mut m = DcMotor::new(MotorParams::default(), MotorState::default()).unwrap();
    for k in 0..1000 {
        let t = k as f64 * H;
        set(c, VR_SHAFT_SPEED, rate * t);
        let (vr, order) = (VR_SHAFT_SPEED, 1);
        assert_eq!(
            unsafe { (a.fmi2SetRealInputDerivatives)(c, &vr, 1, &order, &rate) },
            fmi2OK
        );
        assert_eq!(unsafe { (a.fmi2DoStep)(c, t, H, fmi2True) }, fmi2OK);
        m.step_with(
            H,
            |_| Drive::Speed(2000.0 * RPM),
            Shaft::Speed(|tau: f64| rate * (t + tau) * RPM),
        );
    }
    let out = outputs(c);
    assert!(
        (out[1] - rate * 0.1).abs() < 1e-9 * rate,
        "speed {}",
        out[1]
    );
    assert_eq!(out[0], m.shaft_torque(), "torque");
    assert!(
        out[0] > 0.0,
        "the controller drives the shaft up to its set-point"
    );
    unsafe { (a.fmi2FreeInstance)(c) };
}

#[test]
fn bad_speed_input_code_is_refused_naming_it() {
    let a = api();
    let (c, sink) = instantiate_logged(GUID);
    unsafe {
        assert_eq!((a.fmi2EnterInitializationMode)(c), fmi2OK);
        let (vr, two) = (VR_MOTOR_SPEED_INPUT, 2);
        assert_eq!((a.fmi2SetInteger)(c, &vr, 1, &two), fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(c), fmi2Error);
        assert!(sink.contains("motor.speed_input = 2"), "{}", sink.dump());
        let (vr, one) = (VR_MOTOR_SPEED_INPUT, 1);
        assert_eq!((a.fmi2SetInteger)(c, &vr, 1, &one), fmi2OK);
        assert_eq!((a.fmi2ExitInitializationMode)(c), fmi2OK);
        (a.fmi2FreeInstance)(c);
    }
}
