//! The FMI 3.0 Co-Simulation interface of the cdylib, through its C ABI only
//! (dlopen/dlsym of `libhelical_gear_rotor.so`, as an importer does; `tests/support/fmi3.rs`).
//!
//! * The 3.0 FMU and the 2.0 FMU of the same library agree bit for bit on the paper's case
//!   (same `Instance`, same model: only the C signatures differ), and their FMU states
//!   (one codec) continue bit for bit in a fresh instance of either ABI.
//! * A diverging step is discarded (FMI 3.0.2 §2.2.4: fmi3Discard leaves the state as it
//!   was) and the instance stays in Step Mode.
//!
//! The generic FMI 3.0 checks (instantiation, bad calls, Terminated after an error, state
//! round trips, unsupported functions, logging) are the test kit's, run against the rotor
//! in `tests/fmu/conformance.rs`; the random call sequences are `tests/sequences/fmi3.rs`.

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

/// The inputs at step start `t`: the rippled drive torque, the others at their start values.
fn signal(vr: u32, t: f64) -> f64 {
    if vr == VR_INPUT_TORQUE {
        torque(t)
    } else {
        crate::support::target().input_value(vr)
    }
}

/// `n` steps of [`H`] on the 3.0 instance from `t0`; the outputs after each step as bit
/// patterns and the time reached (fmi3DoStep's output arguments checked).
fn run3(f: &Fmu3, t0: f64, n: usize) -> (Vec<Vec<u64>>, f64) {
    f.run_signal(t0, H, n, signal)
}

/// The same on a 2.0 instance (fmi2SetReal before each fmi2DoStep, no input derivatives:
/// the input is held over the step, as in FMI 3.0 without intermediate update).
fn run2(f: &crate::support::Fmu, t0: f64, n: usize) -> (Vec<Vec<u64>>, f64) {
    f.run_signal(t0, H, n, signal)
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
