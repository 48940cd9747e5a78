//! Newmark step cost (not a test), all in one run: the full fast path (banded LU of the
//! constant part + Woodbury update of mesh and eccentric terms) and the modal reduction
//! (`solver.reduction` = 40 modes + static attachment vectors) against the dense reference
//! (re-formed and LU-factored every step, the paper's algorithm) where it is affordable,
//! for 8 … 128 elements per shaft; then the reduced model's accuracy against the full one
//! on the paper case as a function of m. Targets (issues 4 and 10): full path ≤ 2 µs per
//! step at 108 DOF and linear in the DOF count (≤ 8 µs at 864 DOF); reduced ≤ 2 µs per
//! step at every size, within 1 % of the full model.
//! Run: `cargo bench --bench integrator`.

use std::time::Instant;

use helical_gear_rotor::simulation::{Simulation, SimulationOptions, SolverKind};
use helical_gear_rotor::spec::{RotorSpec, StageParams};
use helical_gear_rotor::strength::shaft::{StressOptions, stress_maxima};

const RPM: f64 = std::f64::consts::PI / 30.0;
/// The issue's reference step for the real-time factor [s].
const DT_REF: f64 = 1e-5;

fn simulation(spec: &RotorSpec, solver: SolverKind, reduction: usize) -> (Simulation, f64) {
    let options = SimulationOptions {
        solver,
        reduction,
        ..SimulationOptions::default()
    };
    let start = Instant::now();
    let sim = Simulation::new(spec, options, 126.0, 10_000.0 * RPM).unwrap();
    (sim, start.elapsed().as_secs_f64())
}

/// Best of three mean wall times per internal step [µs] over `steps` steps (after a
/// warm-up), and the set-up time [s].
fn per_step(spec: &RotorSpec, solver: SolverKind, reduction: usize, steps: usize) -> (f64, f64) {
    let (mut sim, setup) = simulation(spec, solver, reduction);
    let dt = sim.dt();
    sim.advance_to(20.0 * dt).unwrap();
    let mut best = f64::INFINITY;
    for _ in 0..3 {
        let t0 = sim.state().time;
        let start = Instant::now();
        sim.advance_to(t0 + steps as f64 * dt).unwrap();
        best = best.min(start.elapsed().as_secs_f64() * 1e6 / steps as f64);
    }
    (best, setup)
}

/// Largest deviation of the reduced model from the full one over 0.2 s of the paper case
/// (sampled every 1e-3 s after 0.05 s), relative to the full model's peak: gear-1 lateral
/// displacement, mesh force, von Mises maximum.
fn deviation(full: &[(f64, f64, f64)], spec: &RotorSpec, m: usize) -> [f64; 3] {
    let (mut red, _) = simulation(spec, SolverKind::Fast, m);
    let mut dev = [0.0f64; 3];
    let mut peak = [0.0f64; 3];
    for (k, f) in full.iter().enumerate() {
        red.advance_to((k + 50) as f64 * 1e-3).unwrap();
        let o = red.outputs();
        let s = stress_maxima(red.model(), &red.state().q, &StressOptions::default()).unwrap();
        let r = (
            o.gear1[1].hypot(o.gear1[2]),
            o.mesh_force,
            s.von_mises.value,
        );
        for (i, (a, b)) in [(f.0, r.0), (f.1, r.1), (f.2, r.2)].into_iter().enumerate() {
            dev[i] = dev[i].max((a - b).abs());
            peak[i] = peak[i].max(a.abs());
        }
    }
    [0, 1, 2].map(|i| dev[i] / peak[i])
}

fn main() {
    println!(
        "µs per internal Newmark step, one thread, 10,000 rpm, TVMS + dynamic eccentric masses; \
         real-time factor at dt = {DT_REF:e} s"
    );
    println!(
        "{:>8} {:>5} {:>9} {:>11} {:>8} {:>9} {:>9} {:>10} {:>9} {:>9} {:>9}",
        "el/shaft",
        "DOF",
        "full [µs]",
        "dense [µs]",
        "dense/f",
        "RT× full",
        "red [µs]",
        "full/red",
        "RT× red",
        "setup f",
        "setup r"
    );
    for n in [8usize, 16, 32, 64, 72, 128] {
        let spec = RotorSpec::from_stage(&StageParams {
            shaft_elements: n,
            ..StageParams::paper()
        });
        let dof = 12 * (n + 1);
        let (full, setup_f) = per_step(&spec, SolverKind::Fast, 0, 100_000 / (n / 8));
        let (red, setup_r) = per_step(&spec, SolverKind::Fast, 40, 100_000);
        let dense =
            (n <= 16).then(|| per_step(&spec, SolverKind::DenseReference, 0, 400 / (n / 8)).0);
        println!(
            "{:>8} {:>5} {:>9.3} {:>11} {:>8} {:>9.2} {:>9.3} {:>10.2} {:>9.2} {:>8.2}s {:>8.2}s",
            n,
            dof,
            full,
            dense.map_or("-".into(), |d| format!("{d:.1}")),
            dense.map_or("-".into(), |d| format!("{:.0}", d / full)),
            DT_REF * 1e6 / full,
            red,
            full / red,
            DT_REF * 1e6 / red,
            setup_f,
            setup_r,
        );
    }
    println!();
    println!(
        "modal reduction vs the full model, paper case, 0.05–0.2 s (relative to the full model's peak):"
    );
    println!(
        "{:>4} {:>4} {:>10} {:>12} {:>12} {:>12}",
        "m", "r", "µs/step", "gear-1 disp", "mesh force", "von Mises"
    );
    let spec = RotorSpec::paper();
    let (mut full, _) = simulation(&spec, SolverKind::Fast, 0);
    let samples: Vec<(f64, f64, f64)> = (50..=200)
        .map(|k| {
            full.advance_to(k as f64 * 1e-3).unwrap();
            let o = full.outputs();
            let s =
                stress_maxima(full.model(), &full.state().q, &StressOptions::default()).unwrap();
            (
                o.gear1[1].hypot(o.gear1[2]),
                o.mesh_force,
                s.von_mises.value,
            )
        })
        .collect();
    for m in [5usize, 10, 20, 40, 80] {
        let (sim, _) = simulation(&spec, SolverKind::Fast, m);
        let r = sim.reduction().map_or(0, |b| b.r);
        let (us, _) = per_step(&spec, SolverKind::Fast, m, 50_000);
        let d = deviation(&samples, &spec, m);
        println!(
            "{:>4} {:>4} {:>10.3} {:>12.2e} {:>12.2e} {:>12.2e}",
            m, r, us, d[0], d[1], d[2]
        );
    }
}
