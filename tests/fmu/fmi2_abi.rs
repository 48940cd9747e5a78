//! Drives the built cdylib through its C ABI only (dlopen/dlsym), as an FMI master does.
//! `cargo test` builds the cdylib next to the rlib (crate-type = ["cdylib", "rlib"]) in
//! target/<profile>/deps/, the directory of this test binary, where it is loaded from.
//!
//! The layer's generic checks (lifecycle, every function, illegal sequences, NULLs, state
//! round trips, instances, threads, refusals, URIs) are the test kit's, run against the
//! rotor in `tests/fmu/conformance.rs`; here the rotor's own: calculated parameters and
//! codes through the layer, the validity warnings of a restored state, and, from "Physics
//! through the ABI", the rotor model behind it: calculated parameters and
//! outputs equal the library's own values (driving `Simulation` directly), parameter errors
//! name the parameter, `model.config` files, failed steps.

#![allow(non_snake_case, non_upper_case_globals, clippy::type_complexity)]

use crate::support::*;

const H: f64 = 1e-4;

/// The rotor's calculated parameters in Initialization Mode follow the parameters set
/// (17 teeth at 6,000 rpm, then 10,000 rpm: the mesh frequency rebuilt), and the paper
/// case initializes with its validity warnings (the generic lifecycle is the test kit's
/// `conformance_fmi2::lifecycle`).
#[test]
fn calculated_parameters_follow_the_parameters_during_initialization() {
    let a = api();
    let f = new_fmu();
    unsafe {
        assert_eq!(f.set(VR_INPUT_SPEED, 6000.0), fmi2OK);
        let teeth = 17;
        assert_eq!((a.fmi2SetInteger)(f.c, &VR_GEAR1_TEETH, 1, &teeth), fmi2OK);
        assert_eq!((a.fmi2SetupExperiment)(f.c, 1, 1e-6, 0.0, 1, 1.0), fmi2OK);
        assert_eq!((a.fmi2EnterInitializationMode)(f.c), fmi2OK);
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
    }
    run(&f, 0.0, H, 10);
}

/// The rotor's Integer codes and `model.config` are the model's to check: an unknown
/// `mesh.model` code passes the layer (refused at initialization, see
/// `bad_parameters_fail_initialization_naming_the_parameter`), the codes set are read
/// back, `model.config` is a fixed parameter.
#[test]
fn mesh_model_codes_and_model_config_through_the_layer() {
    let a = api();
    let f = new_fmu();
    unsafe {
        let (model, unknown) = (0, 7);
        assert_eq!((a.fmi2SetInteger)(f.c, &VR_MESH_MODEL, 1, &unknown), fmi2OK);
        assert_eq!((a.fmi2SetInteger)(f.c, &VR_MESH_MODEL, 1, &model), fmi2OK);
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
        let s = [c"{}".as_ptr()];
        assert_eq!(
            (a.fmi2SetString)(f.c, &VR_MODEL_CONFIG, 1, s.as_ptr()),
            fmi2Error
        );
    }
}

/// A state serialized under the rippled torque and restored in a fresh, uninitialized
/// instance: the model is rebuilt and reports the paper case's validity warnings
/// (fmi2Warning), and both continue bit for bit under the same signal.
#[test]
fn a_state_restored_in_a_fresh_instance_reports_the_validity_warnings() {
    let f = new_fmu();
    f.init();
    run(&f, 0.0, H, 5);
    let s = f.get_state();
    let bytes = f.serialize(s);
    f.free_state(s);
    let g = new_fmu();
    let d = g.deserialize(&bytes).unwrap();
    assert_eq!(
        unsafe { (api().fmi2SetFMUstate)(g.c, d) },
        PAPER_INIT,
        "{}",
        g.sink.dump()
    );
    g.free_state(d);
    assert_eq!(run(&g, 5.0 * H, H, 8), run(&f, 5.0 * H, H, 8));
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
    let f = Fmu::with(&target(), resources, false);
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
        |f| f.set_int(VR_MESH_MODEL, 7),
        &["mesh.model = 7", "unknown code"],
        |f| f.set_int(VR_MESH_MODEL, 1),
    );
    bad_parameter_case(
        None,
        |f| f.set_int(VR_SHAFT_ELEMENTS, 3),
        &["shaft.elements = 3", "even"],
        |f| f.set_int(VR_SHAFT_ELEMENTS, 8),
    );
    bad_parameter_case(
        None,
        |f| f.set_int(VR_UNBALANCE_MODEL, -1),
        &["unbalance.model = -1"],
        |f| f.set_int(VR_UNBALANCE_MODEL, 2),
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
        |f| f.set_int(VR_GEAR1_TEETH, 5),
        &["gear_pair.gears", "gear1.teeth"],
        |f| f.set_int(VR_GEAR1_TEETH, 17),
    );
    let res = resources_uri();
    bad_parameter_case(
        Some(&res),
        |f| f.set_str(VR_MODEL_CONFIG, "missing.json"),
        &[
            "model.config = \"missing.json\"",
            concat!("resources", "/missing.json"),
        ],
        |f| f.set_str(VR_MODEL_CONFIG, ""),
    );
    // no resources directory: a relative model.config cannot be resolved
    bad_parameter_case(
        None,
        |f| f.set_str(VR_MODEL_CONFIG, "paper_case.json"),
        &["model.config = \"paper_case.json\"", "resources"],
        |f| f.set_str(VR_MODEL_CONFIG, ""),
    );
    // a malformed file: the message names the path and the line
    let dir = std::env::temp_dir().join(format!("hgr_abi_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("bad.json");
    std::fs::write(&bad, "{\n  \"shafts\": [\n    oops\n  ]\n}\n").unwrap();
    let bad = bad.to_str().unwrap().to_owned();
    bad_parameter_case(
        None,
        |f| f.set_str(VR_MODEL_CONFIG, &bad),
        &["model.config", "bad.json", "line 3"],
        |f| f.set_str(VR_MODEL_CONFIG, ""),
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
        let f = Fmu::with(&target(), Some(&res), false);
        assert_eq!(f.set_str(VR_MODEL_CONFIG, "paper_case.json"), fmi2OK);
        f.init();
        run_signal(&f, 6)
    };
    assert_eq!(relative, reference);
    let absolute = {
        let f = new_fmu();
        let path = format!("{}/resources/paper_case.json", env!("CARGO_MANIFEST_DIR"));
        assert_eq!(f.set_str(VR_MODEL_CONFIG, &path), fmi2OK);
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
    assert_eq!(f.set_int(VR_DRIVE_MODE, 1), fmi2OK);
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
