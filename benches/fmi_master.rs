//! Cost of the FMU through its C ABI (not a test), all in one run (issue 16): a Rust master
//! that dlopens the cdylib and drives the paper case (126 N·m, 10,000 rpm, automatic Δt;
//! the full model, then `solver.reduction` = 40) with fmi2DoStep at communication steps of
//! 1e-4 and 1e-3 s, reading (a) no outputs, (b) every output but `stress.*`, (c) every
//! output with fmi2GetReal after each step; beside it, in alternation (A, B, B, A, … best
//! of [`ROUNDS`]), the same span through the library (`Simulation::advance_to`, then
//! `Simulation::outputs` for (b) and also `ShaftStress::maxima` for (c)): the difference is the
//! FMI layer's own cost per communication step. Then fmi2GetReal on an unchanged state (the
//! getter alone), and µs per internal Newmark step through the FMU (`solver.dt` = 1e-5 s,
//! DoStep 1e-3 s, nothing read) beside the library, for the paper's mesh and 72 elements
//! per shaft, full model and `solver.reduction` = 40. Targets: ≥ 10× real time at a 1e-4 s
//! exchange reading every output; FMI overhead (DoStep + GetReal of all outputs) ≤ 1 µs per
//! communication step. Wall-time differences below ≈ 1 µs are within the machine's noise:
//! the instruction counts of `--profile` under callgrind are the precise measure.
//!
//! The library loaded is the cdylib that `cargo bench` builds next to this binary
//! (target/release/deps/libhelical_gear_rotor.so; else target/release/, which
//! `cargo build --release --lib` writes): the same code as the packaged FMU's
//! `binaries/linux64/`. Value references and the output list come from the crate's
//! variable table (generated from modelDescription/modelDescription.xml).
//!
//! Run: `cargo bench --bench fmi_master`. With `-- --profile fmu|lib a|b|c [m [elements]]` it only
//! runs 2,000 communication steps of 1e-4 s through the FMU or the library, reading (a),
//! (b) or (c), with `solver.reduction` = m (default 0) and `elements` per shaft (default 8), untimed: for callgrind, counting
//! the loop only, `valgrind --tool=callgrind --toggle-collect='fmi_master::*::run'
//! target/release/deps/fmi_master-* --profile fmu b` (docs/performance.md).

#![allow(non_snake_case)]

use fmi_export::fmi2::types::fmi2Status::*;
use fmi_export::fmi2::types::*;
use fmi_testkit::fmi2::{Api, C, LogSink as Sink, callbacks};
use helical_gear_rotor::rotor_fmu::variables::{
    Causality, GUID, VARIABLES, VR_SHAFT_ELEMENTS, VR_SOLVER_DT, VR_SOLVER_REDUCTION,
};
use helical_gear_rotor::simulation::{Simulation, SimulationOptions};
use helical_gear_rotor::spec::{RotorSpec, StageParams};
use helical_gear_rotor::strength::shaft::{ShaftStress, StressOptions};
use std::hint::black_box;
use std::sync::Arc;
use std::time::Instant;

const RPM: f64 = std::f64::consts::PI / 30.0;
/// Input torque \[N·m\] and speed \[rpm\] of the paper case (the FMU's start values).
const TORQUE: f64 = 126.0;
const SPEED_RPM: f64 = 10_000.0;
/// Alternations of the two compared loops; the best segment of each counts.
const ROUNDS: usize = 9;
/// Simulated time of one timed segment \[s\].
const SEGMENT: f64 = 0.05;
/// Communication steps of 1e-4 s of `--profile`.
const PROFILE_STEPS: usize = 2000;
/// Simulated time before the first timed segment \[s\].
const WARM_UP: f64 = 0.01;

/// A model the FMU and the library are both built for.
#[derive(Clone, Copy)]
struct Case {
    elements: usize,
    reduction: usize,
    /// `solver.dt` \[s\]; 0 = automatic.
    dt: f64,
}

const PAPER: Case = Case {
    elements: 8,
    reduction: 0,
    dt: 0.0,
};

/// What the master reads after each step.
#[derive(Clone, Copy, PartialEq)]
enum Read {
    Nothing,
    NonStress,
    All,
}

impl Read {
    fn label(self) -> &'static str {
        match self {
            Read::Nothing => "(a) nothing",
            Read::NonStress => "(b) non-stress",
            Read::All => "(c) all",
        }
    }
}

/// The output value references of `read`, in modelDescription order.
fn output_vrs(read: Read) -> Vec<u32> {
    VARIABLES
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .filter(|v| match read {
            Read::Nothing => false,
            Read::NonStress => !v.name.starts_with("stress."),
            Read::All => true,
        })
        .map(|v| v.vr)
        .collect()
}

/// One initialized FMU instance, freed on drop.
struct Fmu {
    api: &'static Api,
    c: C,
    _sink: Arc<Sink>,
    /// Current communication point [s].
    t: f64,
    values: Vec<f64>,
}

impl Fmu {
    fn new(case: Case) -> Fmu {
        let api = fmi_testkit::fmi2::api(&fmi_testkit::cdylib_file_name("helical_gear_rotor"));
        let sink = Arc::new(Sink::default());
        let cbs = callbacks(Some(&sink));
        let guid = std::ffi::CString::new(GUID).unwrap();
        unsafe {
            let c = (api.fmi2Instantiate)(
                c"bench".as_ptr(),
                fmi2CoSimulation,
                guid.as_ptr(),
                std::ptr::null(),
                &cbs,
                fmi2False,
                fmi2False,
            );
            assert!(!c.is_null(), "fmi2Instantiate failed: {}", sink.dump());
            let ints = [case.elements as i32, case.reduction as i32];
            let vrs = [VR_SHAFT_ELEMENTS, VR_SOLVER_REDUCTION];
            let ok = (api.fmi2SetInteger)(c, vrs.as_ptr(), 2, ints.as_ptr());
            assert_eq!(ok, fmi2OK, "{}", sink.dump());
            assert_eq!((api.fmi2SetReal)(c, &VR_SOLVER_DT, 1, &case.dt), fmi2OK);
            assert_eq!((api.fmi2SetupExperiment)(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
            assert_eq!((api.fmi2EnterInitializationMode)(c), fmi2OK);
            let s = (api.fmi2ExitInitializationMode)(c);
            assert!(matches!(s, fmi2OK | fmi2Warning), "{s:?}: {}", sink.dump());
            Fmu {
                api,
                c,
                _sink: sink,
                t: 0.0,
                values: Vec::new(),
            }
        }
    }

    /// `n` communication steps of `h` \[s\], reading `vrs` after each.
    fn run(&mut self, h: f64, n: usize, vrs: &[u32]) {
        self.values.resize(vrs.len(), 0.0);
        for _ in 0..n {
            let s = unsafe { (self.api.fmi2DoStep)(self.c, self.t, h, fmi2True) };
            assert!(matches!(s, fmi2OK | fmi2Warning), "fmi2DoStep: {s:?}");
            self.t += h;
            if !vrs.is_empty() {
                let s = unsafe {
                    (self.api.fmi2GetReal)(
                        self.c,
                        vrs.as_ptr(),
                        vrs.len(),
                        self.values.as_mut_ptr(),
                    )
                };
                assert_eq!(s, fmi2OK, "fmi2GetReal");
                black_box(&self.values);
            }
        }
    }

    fn read(&mut self, vrs: &[u32]) -> Vec<f64> {
        let mut v = vec![0.0; vrs.len()];
        let s = unsafe { (self.api.fmi2GetReal)(self.c, vrs.as_ptr(), vrs.len(), v.as_mut_ptr()) };
        assert_eq!(s, fmi2OK);
        v
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        unsafe { (self.api.fmi2FreeInstance)(self.c) }
    }
}

/// The same model driven through the library.
struct Direct {
    sim: Simulation,
    stress: ShaftStress,
    /// Current communication point [s].
    t: f64,
}

impl Direct {
    fn new(case: Case) -> Direct {
        let spec = RotorSpec::from_stage(&StageParams {
            shaft_elements: case.elements,
            ..StageParams::paper()
        });
        let options = SimulationOptions {
            dt: case.dt,
            reduction: case.reduction,
            ..SimulationOptions::default()
        };
        let sim = Simulation::new(&spec, options, TORQUE, SPEED_RPM * RPM).unwrap();
        let stress = ShaftStress::new(sim.model(), &StressOptions::default()).unwrap();
        Direct {
            sim,
            stress,
            t: 0.0,
        }
    }

    fn run(&mut self, h: f64, n: usize, read: Read) {
        for _ in 0..n {
            self.t += h;
            self.sim.advance_to(self.t).unwrap();
            if read != Read::Nothing {
                black_box(self.sim.outputs());
            }
            if read == Read::All {
                let s = self.stress.maxima(&self.sim.displacements());
                black_box(s.unwrap());
            }
        }
    }
}

/// Best mean wall time per communication step [µs] of the FMU and of the library, in
/// alternating segments of `n` steps of `h`, after `warm` steps each.
fn compare(
    fmu: &mut Fmu,
    direct: &mut Direct,
    h: f64,
    warm: usize,
    n: usize,
    read: Read,
) -> [f64; 2] {
    let vrs = output_vrs(read);
    fmu.run(h, warm, &vrs);
    direct.run(h, warm, read);
    let mut best = [f64::INFINITY; 2];
    for round in 0..ROUNDS {
        for which in [round % 2, 1 - round % 2] {
            let start = Instant::now();
            if which == 0 {
                fmu.run(h, n, &vrs);
            } else {
                direct.run(h, n, read);
            }
            let us = start.elapsed().as_secs_f64() * 1e6 / n as f64;
            best[which] = best[which].min(us);
        }
    }
    best
}

/// Wall time of one fmi2GetReal of `vrs` on an unchanged state [µs]: the layer's cost
/// alone (the model answers from its output cache), best of [`ROUNDS`] runs of 10,000 calls.
fn cached_get_real(fmu: &mut Fmu, vrs: &[u32]) -> f64 {
    const CALLS: usize = 10_000;
    let mut values = vec![0.0; vrs.len()];
    let mut best = f64::INFINITY;
    for _ in 0..ROUNDS {
        let start = Instant::now();
        for _ in 0..CALLS {
            let s = unsafe {
                (fmu.api.fmi2GetReal)(fmu.c, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
            };
            assert_eq!(s, fmi2OK);
            black_box(&values);
        }
        best = best.min(start.elapsed().as_secs_f64() * 1e6 / CALLS as f64);
    }
    best
}

/// Largest difference of the FMU's non-stress outputs from the library's at the same
/// time, relative to each value (0 when the FMU reports what the library computes).
fn check_same(fmu: &mut Fmu, direct: &Direct) -> f64 {
    assert_eq!(fmu.t, direct.t, "the loops are at different times");
    let vrs = output_vrs(Read::NonStress);
    let v = fmu.read(&vrs);
    let o = direct.sim.outputs();
    let mut lib = o.gear1.to_vec();
    lib.extend(o.gear2);
    lib.extend(o.bearing_forces.iter().flatten());
    lib.extend([o.mesh_stiffness, o.mesh_force, o.dte, o.output_torque]);
    lib.extend([o.drive_speed / RPM, o.load_speed / RPM, o.drive_torque]);
    assert_eq!(
        v.len(),
        lib.len(),
        "the non-stress outputs changed: update this list"
    );
    v.iter()
        .zip(&lib)
        .map(|(a, b)| (a - b).abs() / b.abs().max(1e-300))
        .fold(0.0, f64::max)
}

fn communication_table() {
    println!(
        "Paper case (108 DOF, automatic Δt), {TORQUE} N·m, {SPEED_RPM} rpm, full model (m = 0) and \
         solver.reduction = 40; fmi2DoStep + fmi2GetReal through the C ABI (FMU) beside \
         Simulation::advance_to + outputs (+ ShaftStress::maxima) (library); best of {ROUNDS} \
         alternating segments of {SEGMENT} s simulated"
    );
    println!(
        "{:>3} {:>9} {:>15} {:>4} {:>13} {:>13} {:>13} {:>9} {:>11} {:>9} {:>9}",
        "m",
        "comm [s]",
        "read",
        "#vr",
        "FMU [µs/st]",
        "lib [µs/st]",
        "FMI cost[µs]",
        "FMU/lib",
        "FMU [s/s]",
        "RT× FMU",
        "RT× lib"
    );
    for reduction in [0, 40] {
        let case = Case { reduction, ..PAPER };
        let mut fmu = Fmu::new(case);
        let mut direct = Direct::new(case);
        for h in [1e-4, 1e-3] {
            for read in [Read::Nothing, Read::NonStress, Read::All] {
                let n = (SEGMENT / h).round() as usize;
                let warm = (WARM_UP / h).round() as usize;
                let [f, d] = compare(&mut fmu, &mut direct, h, warm, n, read);
                let per_sim_s = f * 1e-6 / h;
                println!(
                    "{:>3} {:>9.0e} {:>15} {:>4} {:>13.2} {:>13.2} {:>13.2} {:>9.3} {:>11.4} {:>9.2} {:>9.2}",
                    reduction,
                    h,
                    read.label(),
                    output_vrs(read).len(),
                    f,
                    d,
                    f - d,
                    f / d,
                    per_sim_s,
                    1.0 / per_sim_s,
                    h / (d * 1e-6),
                );
            }
        }
        let diff = check_same(&mut fmu, &direct);
        println!(
            "m = {reduction}: FMU outputs vs the library's at t = {:.3} s: largest relative \
             difference {diff:.1e}",
            fmu.t
        );
        if reduction == 0 {
            for read in [Read::NonStress, Read::All] {
                let vrs = output_vrs(read);
                let us = cached_get_real(&mut fmu, &vrs);
                println!(
                    "fmi2GetReal of {} outputs on an unchanged state (the layer alone, outputs \
                     cached): {us:.3} µs per call, {:.1} ns per value",
                    vrs.len(),
                    us * 1e3 / vrs.len() as f64
                );
            }
        }
    }
}

fn internal_step_table() {
    const DT: f64 = 1e-5;
    const H: f64 = 1e-3;
    let steps = (H / DT).round() as usize;
    println!();
    println!(
        "µs per internal Newmark step: solver.dt = {DT:e} s, fmi2DoStep {H:e} s ({steps} internal \
         steps), nothing read; best of {ROUNDS} alternating segments of 10 communication steps"
    );
    println!(
        "{:>8} {:>5} {:>9} {:>13} {:>13} {:>13} {:>9} {:>9}",
        "el/shaft", "DOF", "reduction", "FMU [µs]", "lib [µs]", "FMI/DoStep", "FMU/lib", "RT× FMU"
    );
    for (elements, reduction) in [(8, 0), (8, 40), (72, 0), (72, 40)] {
        let case = Case {
            elements,
            reduction,
            dt: DT,
        };
        let mut fmu = Fmu::new(case);
        let mut direct = Direct::new(case);
        let [f, d] = compare(&mut fmu, &mut direct, H, 5, 10, Read::Nothing);
        println!(
            "{:>8} {:>5} {:>9} {:>13.3} {:>13.3} {:>12.2}µ {:>9.3} {:>9.2}",
            elements,
            12 * (elements + 1),
            reduction,
            f / steps as f64,
            d / steps as f64,
            f - d,
            f / d,
            DT * 1e6 / (f / steps as f64),
        );
    }
}

fn main() {
    let args: Vec<String> = std::env::args().collect();
    if let Some(i) = args.iter().position(|a| a == "--profile") {
        let arg = |k: usize| args.get(i + k).map(String::as_str);
        let read = match arg(2) {
            Some("a") => Read::Nothing,
            Some("c") => Read::All,
            _ => Read::NonStress,
        };
        let case = Case {
            reduction: arg(3).map_or(0, |m| m.parse().expect("--profile: m")),
            elements: arg(4).map_or(PAPER.elements, |e| e.parse().expect("--profile: elements")),
            ..PAPER
        };
        if arg(1) == Some("lib") {
            Direct::new(case).run(1e-4, PROFILE_STEPS, read);
        } else {
            Fmu::new(case).run(1e-4, PROFILE_STEPS, &output_vrs(read));
        }
        return;
    }
    communication_table();
    internal_step_table();
}
