//! Newmark integration of the geared rotor. References: the dense re-formed-every-step
//! solver (the paper's algorithm) for the fast path; the exact discrete solution of the
//! trapezoidal rule, ω̄ = (2/Δt)·atan(ωΔt/2) (Bathe 1996 §9.4, period elongation
//! ≈ (ωΔt)²/12); energy conservation of the average-acceleration rule for undamped
//! gyroscopic systems; statics (torque balance) for the settled standstill response.

use std::f64::consts::PI;

use helical_gear_rotor::RotorSpec;
use helical_gear_rotor::analysis::modal::undamped_modes;
use helical_gear_rotor::gear::eccentric_mass::UnbalanceModel;
use helical_gear_rotor::simulation::{
    InitialCondition, Inputs, SimState, Simulation, SimulationOptions, SolverKind, StepError,
};
use helical_gear_rotor::solver::newmark::{NewmarkConstants, NewmarkParams};

const RPM: f64 = PI / 30.0;

fn sim(spec: &RotorSpec, options: SimulationOptions, torque: f64, rpm: f64) -> Simulation {
    Simulation::new(spec, options, torque, rpm * RPM).unwrap()
}

fn max_abs(v: &[f64]) -> f64 {
    v.iter().fold(0.0, |a, b| a.max(b.abs()))
}

#[test]
fn fast_path_equals_dense_reference() {
    let spec = RotorSpec::paper();
    let run = |solver| {
        let options = SimulationOptions {
            solver,
            ..SimulationOptions::default()
        };
        let mut s = sim(&spec, options, 126.0, 10_000.0);
        let dt = s.dt();
        let mut checkpoints = Vec::new();
        for k in 0..200 {
            // Communication step of 10 internal steps: 32 Hz torque ripple with its
            // derivative; the speed drops to 9,000 rpm half way.
            let t = s.state().time;
            let w = 2.0 * PI * 32.0;
            let speed = if k < 100 { 10_000.0 } else { 9_000.0 } * RPM;
            s.set_inputs(Inputs {
                torque: 126.0 + 12.6 * (w * t).sin(),
                speed,
                torque_rate: 12.6 * w * (w * t).cos(),
                speed_rate: 0.0,
                ..Inputs::default()
            })
            .unwrap();
            s.advance_to(t + 10.0 * dt).unwrap();
            if k % 50 == 49 {
                checkpoints.push(s.state().clone());
            }
        }
        (checkpoints, s.factorizations())
    };
    let (fast, refactors) = run(SolverKind::Fast);
    let (dense, _) = run(SolverKind::DenseReference);
    assert_eq!(fast[3].steps, 2000);
    // Displacements and velocities to 1e-10 of their largest entry. Accelerations come out
    // of q̈ = a0·Δq − …, a0 = 4/Δt² ≈ 1.3e10 s⁻², which multiplies the solvers' rounding
    // in Δq: they are held to 1e-8.
    for (f, d) in fast.iter().zip(&dense) {
        for (name, a, b, tol) in [
            ("q", &f.q, &d.q, 1e-10),
            ("q̇", &f.qd, &d.qd, 1e-10),
            ("q̈", &f.qdd, &d.qdd, 1e-8),
        ] {
            let scale = max_abs(b);
            let err = a
                .iter()
                .zip(b.iter())
                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
            println!(
                "t = {:.5}: {name} max diff / scale = {:e}",
                f.time,
                err / scale
            );
            assert!(
                err <= tol * scale,
                "t = {}: {name} diff {err:e} vs scale {scale:e}",
                f.time
            );
        }
        assert_eq!(f.driver_angle, d.driver_angle);
    }
    // One factorization per speed: the ripple and the mesh never refactor.
    assert_eq!(refactors, 2);
}

#[test]
fn single_dof_oscillator_matches_the_exact_discrete_solution() {
    // m q̈ + k q = 0, q(0) = 1, q̇(0) = 0, through NewmarkConstants' load/update formulas.
    let (m, k) = (2.0f64, 800.0f64);
    let w = (k / m).sqrt();
    for wdt in [0.1, 1.0, 100.0] {
        let dt = wdt / w;
        let nc = NewmarkConstants::new(dt, NewmarkParams::default());
        let (mut q, mut qd, mut qdd) = ([1.0], [0.0], [-k / m]);
        let (mut wm, mut wc) = ([0.0], [0.0]);
        let k_bar = k + nc.a[0] * m;
        let wbar = 2.0 / dt * (wdt / 2.0).atan();
        let mut max_energy_err = 0.0f64;
        for n in 1..=1000 {
            nc.load_vectors(&qd, &qdd, &mut wm, &mut wc);
            let dq = [(m * wm[0] - k * q[0]) / k_bar];
            nc.update(&mut q, &mut qd, &mut qdd, &dq);
            let exact = (wbar * n as f64 * dt).cos();
            assert!(
                (q[0] - exact).abs() < 1e-10,
                "ωΔt = {wdt}, n = {n}: {} vs {exact}",
                q[0]
            );
            let e = 0.5 * m * qd[0] * qd[0] + 0.5 * k * q[0] * q[0];
            max_energy_err = max_energy_err.max((e / (0.5 * k) - 1.0).abs());
        }
        assert!(max_energy_err < 1e-12, "energy drift {max_energy_err:e}");
        // Textbook period elongation of the average-acceleration rule.
        let elongation = w / wbar - 1.0;
        if wdt == 0.1 {
            assert!((elongation - wdt * wdt / 12.0).abs() < 1e-2 * wdt * wdt / 12.0);
        }
    }
}

fn conservative_spec() -> RotorSpec {
    let mut spec = RotorSpec::paper();
    let g = spec.gear_pair.as_mut().unwrap();
    g.mesh_model = 0;
    g.mesh_damping_ratio = 0.0;
    spec
}

#[test]
fn undamped_gyroscopic_system_conserves_energy() {
    // No damping, constant mesh, no unbalance, no torque: E = ½q̇ᵀMq̇ + ½qᵀ(K + k̄vvᵀ)q is
    // conserved exactly by the trapezoidal rule (ΩG is skew and does no work).
    let options = SimulationOptions {
        damping_ratio: 0.0,
        unbalance_model: UnbalanceModel::None,
        initial: InitialCondition::Rest,
        ..SimulationOptions::default()
    };
    let spec = conservative_spec();
    let mut s = sim(&spec, options, 0.0, 10_000.0);
    let mut st = s.state().clone();
    for (i, v) in st.qd.iter_mut().enumerate() {
        *v = 1e-3 * ((i * 13 % 7) as f64 - 3.0);
    }
    s.restore(st).unwrap();
    // The state's q̈ is not consistent with the new q̇; take one step to make it so
    // (the rule conserves energy from any consistent state).
    let dt = s.dt();
    s.step(dt).unwrap();
    let e0 = s.structural_energy();
    for _ in 0..2000 {
        s.step(dt).unwrap();
    }
    let e1 = s.structural_energy();
    assert!(((e1 - e0) / e0).abs() < 1e-10, "{e0} → {e1}");
    // And far beyond the stability limit of explicit schemes (Δt ≫ 2/ω_max).
    let w_max = 2.0 * PI * 2e5;
    for _ in 0..200 {
        s.step(1000.0 * 2.0 / w_max).unwrap();
    }
    let e2 = s.structural_energy();
    assert!(((e2 - e0) / e0).abs() < 1e-9, "{e0} → {e2}");
}

#[test]
fn consistent_initial_acceleration() {
    // From rest with the torque applied, q̈(0) = M⁻¹ F: only the drive node accelerates at
    // first, with θ̈x = T/(local inertia) > 0.
    let options = SimulationOptions {
        initial: InitialCondition::Rest,
        unbalance_model: UnbalanceModel::None,
        ..SimulationOptions::default()
    };
    let s = sim(&RotorSpec::paper(), options, 126.0, 0.0);
    assert!(s.state().qdd[3] > 0.0);
    // Static start: equilibrium, so q̈(0) is small compared with that of a rest start.
    let st = sim(
        &RotorSpec::paper(),
        SimulationOptions {
            unbalance_model: UnbalanceModel::None,
            ..SimulationOptions::default()
        },
        126.0,
        0.0,
    );
    assert!(max_abs(&st.state().qdd) < 1e-2 * max_abs(&s.state().qdd));
}

#[test]
fn slowly_applied_torque_settles_to_the_static_solution() {
    let options = SimulationOptions {
        initial: InitialCondition::Rest,
        unbalance_model: UnbalanceModel::None,
        damping_ratio: 0.3,
        ..SimulationOptions::default()
    };
    let spec = RotorSpec::paper();
    let mut s = sim(&spec, options, 0.0, 0.0);
    let t_ramp = 1.0;
    s.set_inputs(Inputs {
        torque: 0.0,
        speed: 0.0,
        torque_rate: 126.0 / t_ramp,
        speed_rate: 0.0,
        ..Inputs::default()
    })
    .unwrap();
    s.advance_to(t_ramp).unwrap();
    s.set_inputs(Inputs {
        torque: 126.0,
        speed: 0.0,
        torque_rate: 0.0,
        speed_rate: 0.0,
        ..Inputs::default()
    })
    .unwrap();
    s.advance_to(4.0).unwrap();
    let out = s.outputs();
    let g = &s.mesh().unwrap().geometry;
    let (rb1, rb2) = (g.base_radius[0], g.base_radius[1]);
    let fn_expect = 126.0 / (rb1 * g.base_helix_angle.cos());
    assert!(
        (out.mesh_force - fn_expect).abs() < 1e-6 * fn_expect,
        "F_n {} vs {fn_expect}",
        out.mesh_force
    );
    let t_out = 126.0 * rb2 / rb1;
    assert!(
        (out.output_torque - t_out).abs() < 1e-6 * t_out,
        "{} vs {t_out}",
        out.output_torque
    );
    // The displacement equals the static solution with the mesh stiffness at this phase:
    // at standstill the phase is frozen, so compare with K q = F solved for that k.
    let q_static = s.static_solution(126.0).unwrap();
    let scale = max_abs(&q_static);
    let k_ratio = out.mesh_stiffness / s.mesh().unwrap().stiffness.mean();
    assert!(
        (k_ratio - 1.0).abs() < 0.06,
        "phase-0 stiffness within the ripple"
    );
    let diff = s
        .state()
        .q
        .iter()
        .zip(&q_static)
        .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
    // Only the mesh compliance differs (δ_n = F_n/k_n ≈ 1e-5 m against q ~ 1e-2).
    assert!(diff < 1e-3 * scale, "{diff:e} vs {scale:e}");
}

/// Amplitude of the line at `f` [Hz] in a uniformly sampled signal (Hann window, DFT sum).
fn line_amplitude(x: &[f64], fs: f64, f: f64) -> f64 {
    let n = x.len();
    let mean = x.iter().sum::<f64>() / n as f64;
    let (mut re, mut im, mut wsum) = (0.0, 0.0, 0.0);
    for (i, v) in x.iter().enumerate() {
        let w = 0.5 - 0.5 * (2.0 * PI * i as f64 / (n - 1) as f64).cos();
        let ph = 2.0 * PI * f * i as f64 / fs;
        re += w * (v - mean) * ph.cos();
        im -= w * (v - mean) * ph.sin();
        wsum += w;
    }
    2.0 * (re * re + im * im).sqrt() / wsum
}

/// Gear 1's y displacement sampled every `every` steps over [t0, t1] with a torque ripple.
fn gear_y(model: UnbalanceModel, ripple: f64, t0: f64, t1: f64, every: usize) -> (Vec<f64>, f64) {
    let options = SimulationOptions {
        unbalance_model: model,
        ..SimulationOptions::default()
    };
    let mut s = sim(&RotorSpec::paper(), options, 126.0, 10_000.0);
    let h = s.dt() * every as f64;
    let w = 2.0 * PI * 32.0;
    let mut out = Vec::new();
    let mut t = 0.0;
    while t < t1 {
        s.set_inputs(Inputs {
            torque: 126.0 + ripple * (w * t).sin(),
            speed: 10_000.0 * RPM,
            torque_rate: ripple * w * (w * t).cos(),
            speed_rate: 0.0,
            ..Inputs::default()
        })
        .unwrap();
        t += h;
        s.advance_to(t).unwrap();
        if t >= t0 {
            out.push(s.outputs().gear1[1]);
        }
    }
    (out, 1.0 / h)
}

#[test]
fn torque_ripple_gives_the_papers_sidebands() {
    // Paper Fig. 6: a 32 Hz torsional excitation puts lines at 1X ± 32 Hz in the lateral
    // response through the dynamic eccentric element (166.67 − 32 = 134.67 Hz).
    let (t0, t1, every) = (1.0, 3.0, 10);
    let f1x = 10_000.0 / 60.0;
    let (with, fs) = gear_y(UnbalanceModel::Dynamic, 12.6, t0, t1, every);
    let (without, _) = gear_y(UnbalanceModel::Dynamic, 0.0, t0, t1, every);
    let (classic, _) = gear_y(UnbalanceModel::ConstantForce, 12.6, t0, t1, every);
    let (none, _) = gear_y(UnbalanceModel::None, 12.6, t0, t1, every);
    let base = line_amplitude(&with, fs, f1x);
    assert!(base > 0.0);
    for f in [f1x - 32.0, f1x + 32.0] {
        let a = line_amplitude(&with, fs, f);
        let b = line_amplitude(&without, fs, f);
        let c = line_amplitude(&classic, fs, f);
        let d = line_amplitude(&none, fs, f);
        println!(
            "{f:.2} Hz: ripple {a:e}, no ripple {b:e}, constant force {c:e}, none {d:e}, 1X {base:e}"
        );
        assert!(
            a > 10.0 * b,
            "{f} Hz line missing with ripple: {a:e} vs {b:e}"
        );
        assert!(
            a > 10.0 * c,
            "{f} Hz line should need the dynamic element: {a:e} vs {c:e}"
        );
        assert!(
            a > 10.0 * d,
            "{f} Hz line without unbalance: {a:e} vs {d:e}"
        );
    }
}

#[test]
fn time_varying_mesh_puts_the_mesh_line_in_the_tooth_force() {
    let mesh_force = |mesh_model: i64| {
        let mut spec = RotorSpec::paper();
        spec.gear_pair.as_mut().unwrap().mesh_model = mesh_model;
        let mut s = sim(&spec, SimulationOptions::default(), 126.0, 10_000.0);
        let h = s.dt() * 2.0;
        let mut out = Vec::new();
        for k in 1..=8000 {
            s.advance_to(k as f64 * h).unwrap();
            if k > 2000 {
                out.push(s.outputs().mesh_force);
            }
        }
        (out, 1.0 / h)
    };
    let fm = 17.0 * 10_000.0 / 60.0;
    let (tv, fs) = mesh_force(1);
    let (cm, _) = mesh_force(0);
    let a = line_amplitude(&tv, fs, fm);
    let b = line_amplitude(&cm, fs, fm);
    println!("mesh line {fm:.2} Hz: TVMS {a:e} N, constant {b:e} N");
    assert!(a > 1.0, "TVMS mesh line only {a} N");
    assert!(a > 100.0 * b, "{a:e} vs {b:e}");
}

#[test]
fn twenty_seconds_of_the_paper_case_stay_bounded() {
    let mut s = sim(
        &RotorSpec::paper(),
        SimulationOptions::default(),
        126.0,
        10_000.0,
    );
    let mut envelope = [0.0f64; 4];
    let h = 0.01;
    for k in 1..=2000 {
        s.advance_to(k as f64 * h).unwrap();
        let o = s.outputs();
        let r = (o.gear1[1].powi(2) + o.gear1[2].powi(2)).sqrt();
        let window = (k - 1) / 500;
        envelope[window] = envelope[window].max(r);
    }
    println!("orbit envelope per 5 s: {envelope:?}");
    assert!(
        envelope[3] <= 1.02 * envelope[2],
        "envelope grows: {envelope:?}"
    );
    assert!(envelope.iter().all(|e| e.is_finite() && *e < 0.05));
}

#[test]
fn divergence_is_reported_and_the_state_kept() {
    let options = SimulationOptions {
        divergence_limit: 1e-9,
        initial: InitialCondition::Rest,
        ..SimulationOptions::default()
    };
    let mut s = sim(&RotorSpec::paper(), options, 126.0, 10_000.0);
    let before: SimState = s.state().clone();
    let dt = s.dt();
    let mut failed = None;
    for _ in 0..100 {
        let snapshot = s.state().clone();
        match s.step(dt) {
            Ok(()) => {}
            Err(e) => {
                failed = Some((e, snapshot));
                break;
            }
        }
    }
    let (err, snapshot) = failed.expect("a 1 nm limit must trip");
    assert!(matches!(err, StepError::Diverged { .. }), "{err}");
    assert!(err.to_string().contains("t = "), "{err}");
    assert_eq!(
        s.state(),
        &snapshot,
        "the state before the failing step is kept"
    );
    assert!(s.state().time >= before.time);
    assert!(matches!(s.step(-1.0), Err(StepError::InvalidStep(_))));
    assert!(matches!(s.step(f64::NAN), Err(StepError::InvalidStep(_))));
    assert!(
        s.set_inputs(Inputs {
            torque: f64::INFINITY,
            speed: 0.0,
            torque_rate: 0.0,
            speed_rate: 0.0,
            ..Inputs::default()
        })
        .is_err()
    );
}

#[test]
fn state_round_trip_continues_bit_identically() {
    let mut a = sim(
        &RotorSpec::paper(),
        SimulationOptions::default(),
        126.0,
        10_000.0,
    );
    a.advance_to(0.01).unwrap();
    let saved = serde_json::to_string(a.state()).unwrap();
    a.advance_to(0.02).unwrap();
    let mut b = sim(
        &RotorSpec::paper(),
        SimulationOptions::default(),
        126.0,
        10_000.0,
    );
    b.restore(serde_json::from_str(&saved).unwrap()).unwrap();
    b.advance_to(0.02).unwrap();
    assert_eq!(a.state(), b.state());
    let mut bad: SimState = serde_json::from_str(&saved).unwrap();
    bad.q.pop();
    assert!(b.restore(bad).is_err());
}

#[test]
fn a_speed_ramp_reuses_the_factorization_and_equals_the_dense_reference() {
    // 20,000 rpm/s down from 10,000 rpm with the input derivative: the speed changes
    // every internal step, by 7 % over the run. The fast path keeps a factorization while
    // the speed stays within 2 % of it and iterates the gyroscopic difference out.
    let run = |solver| {
        let options = SimulationOptions {
            solver,
            ..SimulationOptions::default()
        };
        let mut s = sim(&RotorSpec::paper(), options, 126.0, 10_000.0);
        let dt = s.dt();
        s.set_inputs(Inputs {
            torque: 126.0,
            speed: 10_000.0 * RPM,
            torque_rate: 0.0,
            speed_rate: -20_000.0 * RPM,
            ..Inputs::default()
        })
        .unwrap();
        s.advance_to(2000.0 * dt).unwrap();
        (s.state().clone(), s.factorizations())
    };
    let (fast, refactors) = run(SolverKind::Fast);
    let (dense, _) = run(SolverKind::DenseReference);
    assert!((2..=6).contains(&refactors), "{refactors} factorizations");
    // The factorization speed is part of the state: a fresh simulation restored half way
    // continues bit-identically.
    let mut a = sim(
        &RotorSpec::paper(),
        SimulationOptions::default(),
        126.0,
        10_000.0,
    );
    let dt = a.dt();
    let mut ramp = a.state().inputs;
    ramp.speed_rate = -20_000.0 * RPM;
    a.set_inputs(ramp).unwrap();
    a.advance_to(1000.0 * dt).unwrap();
    let half = a.state().clone();
    assert_ne!(
        half.gyro_speed, half.inputs.speed,
        "a factorization is being reused"
    );
    a.advance_to(2000.0 * dt).unwrap();
    let mut b = sim(
        &RotorSpec::paper(),
        SimulationOptions::default(),
        126.0,
        10_000.0,
    );
    b.restore(half).unwrap();
    b.advance_to(2000.0 * dt).unwrap();
    assert_eq!(a.state(), b.state());
    for (name, a, b) in [("q", &fast.q, &dense.q), ("q̇", &fast.qd, &dense.qd)] {
        let err = a
            .iter()
            .zip(b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        assert!(err < 1e-10 * max_abs(b), "{name}: {err:e}");
    }
}

#[test]
fn refactorization_only_when_step_or_speed_changes() {
    let mut s = sim(
        &RotorSpec::paper(),
        SimulationOptions::default(),
        126.0,
        10_000.0,
    );
    let dt = s.dt();
    s.advance_to(100.0 * dt).unwrap();
    assert_eq!(s.factorizations(), 1);
    // A different communication step size → a different internal step → one more.
    let t = s.state().time;
    s.advance_to(t + 2.5 * dt).unwrap();
    assert_eq!(s.factorizations(), 2);
    let mut inputs = s.state().inputs;
    inputs.speed *= 0.9;
    s.set_inputs(inputs).unwrap();
    let t = s.state().time;
    s.advance_to(t + 10.0 * dt).unwrap();
    assert_eq!(s.factorizations(), 3);
}

#[test]
fn setup_refuses_bad_options() {
    let spec = RotorSpec::paper();
    let bad = [
        SimulationOptions {
            dt: -1.0,
            ..SimulationOptions::default()
        },
        SimulationOptions {
            dt: f64::NAN,
            ..SimulationOptions::default()
        },
        SimulationOptions {
            damping_ratio: -0.1,
            ..SimulationOptions::default()
        },
        SimulationOptions {
            newmark: NewmarkParams {
                gamma: 0.4,
                beta: 0.25,
            },
            ..SimulationOptions::default()
        },
        SimulationOptions {
            newmark: NewmarkParams {
                gamma: 0.5,
                beta: 0.1,
            },
            ..SimulationOptions::default()
        },
        SimulationOptions {
            divergence_limit: 0.0,
            ..SimulationOptions::default()
        },
    ];
    for o in bad {
        let err = Simulation::new(&spec, o.clone(), 126.0, 1000.0).unwrap_err();
        assert!(!err.to_string().is_empty(), "{o:?}");
    }
    assert!(Simulation::new(&spec, SimulationOptions::default(), f64::NAN, 1000.0).is_err());
}

#[test]
fn a_static_twist_does_not_change_the_unbalance_force() {
    // The paper case twists gear 1 by ≈ 1.1 rad statically. A twist only turns the
    // eccentric mass, so the dynamic element's steady 1X response must match the classic
    // rotating force m e Ω² (same magnitude) up to the small extra inertia (0.2 kg on
    // 9.2 kg) and the bending–torsion coupling — not the √(1 + θx²) ≈ 1.5 of a
    // linearization about θx = 0.
    let (t0, t1, every) = (1.0, 3.0, 10);
    let f1x = 10_000.0 / 60.0;
    let (dynamic, fs) = gear_y(UnbalanceModel::Dynamic, 0.0, t0, t1, every);
    let (classic, _) = gear_y(UnbalanceModel::ConstantForce, 0.0, t0, t1, every);
    let (a, b) = (
        line_amplitude(&dynamic, fs, f1x),
        line_amplitude(&classic, fs, f1x),
    );
    println!(
        "1X: dynamic {a:e} m, constant force {b:e} m, ratio {}",
        a / b
    );
    assert!((a / b - 1.0).abs() < 0.1, "ratio {}", a / b);
}

#[test]
fn natural_frequencies_are_those_of_the_coupled_system_at_the_start_speed() {
    // Second method: the modal module on the same matrices (no unbalance masses, so the
    // simulation's mass matrix is the model's): at rest the symmetric problem, at speed the
    // gyroscopic one.
    use helical_gear_rotor::analysis::modal::{rotor_modes_at_speed, undamped_modes};
    let options = SimulationOptions {
        unbalance_model: UnbalanceModel::None,
        ..SimulationOptions::default()
    };
    let at_rest = sim(&RotorSpec::paper(), options.clone(), 126.0, 0.0);
    let model = at_rest.model();
    let k = &model.stiffness + model.mean_mesh_stiffness();
    let reference = undamped_modes(model.mass.as_ref(), k.as_ref())
        .unwrap()
        .frequencies_hz();
    for (a, b) in at_rest
        .natural_frequencies()
        .iter()
        .zip(&reference)
        .take(20)
    {
        assert!((a - b).abs() < 1e-8 * b, "{a} vs {b}");
    }
    let fast = sim(&RotorSpec::paper(), options, 126.0, 10_000.0);
    let km = fast.model().mean_mesh_stiffness();
    let modes =
        rotor_modes_at_speed(fast.model(), 10_000.0 * RPM, Some(km.as_ref()), None).unwrap();
    for (a, m) in fast.natural_frequencies().iter().zip(&modes).take(20) {
        assert!(
            (a - m.frequency_hz).abs() < 1e-9 * m.frequency_hz,
            "{a} vs {}",
            m.frequency_hz
        );
    }
    // Gyroscopic splitting is visible: a backward branch near 38 Hz exists only at speed.
    assert!(
        fast.natural_frequencies()
            .iter()
            .any(|f| (f - 38.1).abs() < 0.5)
    );
    assert!(
        !at_rest
            .natural_frequencies()
            .iter()
            .any(|f| (f - 38.1).abs() < 0.5)
    );
}

/// `unbalance.paper_faithful` applies the paper's K_u(θx, θx) = m_u e² Θ̇² on θx as printed:
/// a torsional spring to the rotating frame at each gear, 88 N·m/rad on gear 1 and
/// 7.0 N·m/rad on gear 2 at 10,000 rpm. Reference: the static solution of
/// (K + k̄_n v vᵀ + κ) q = F by a dense solve; the simulated shift of the mean twist must
/// match it at two step sizes (before, κ acted on θx − θx_n and its effect vanished with Δt).
#[test]
fn paper_term_acts_on_the_twist_as_printed() {
    use faer::linalg::solvers::Solve;
    let spec = RotorSpec::paper();
    let omega = 10_000.0 * RPM;
    let run = |faithful: bool, dt_scale: f64| {
        let base = sim(&spec, SimulationOptions::default(), 126.0, 10_000.0).dt();
        let options = SimulationOptions {
            paper_faithful: faithful,
            damping_ratio: 0.3, // settles the torsional transient within the run
            dt: base * dt_scale,
            ..SimulationOptions::default()
        };
        let mut s = sim(&spec, options, 126.0, 10_000.0);
        let mut sum = [0.0; 2];
        let mut n = 0.0;
        let h = 1e-3;
        for k in 0..600 {
            s.advance_to(h * (k + 1) as f64).unwrap();
            if k >= 400 {
                let o = s.outputs();
                sum[0] += o.gear1[3];
                sum[1] += o.gear2[3];
                n += 1.0;
            }
        }
        (sum[0] / n, sum[1] / n, s)
    };
    let (off1, off2, s) = run(false, 1.0);
    // κ_u = m e² (r Ω)² at each gear node, on θx.
    let model = s.model();
    let mut k = &model.stiffness + model.mean_mesh_stiffness();
    let kappa: Vec<(usize, f64)> = spec
        .unbalances
        .iter()
        .map(|u| {
            let r = spec.speed_ratio(spec.shaft_of_node(u.node).unwrap());
            let d = (u.node - 1) * 6 + 3;
            (d, u.mass * u.eccentricity.powi(2) * (r * omega).powi(2))
        })
        .collect();
    for &(d, kk) in &kappa {
        k[(d, d)] += kk;
    }
    let q0 = s.static_solution(126.0).unwrap();
    let mut f = faer::Mat::<f64>::zeros(k.nrows(), 1);
    f[(3, 0)] = 126.0; // node 1, θx
    let qk = k.partial_piv_lu().solve(&f);
    let g = spec.gear_pair.as_ref().unwrap();
    let (d1, d2) = ((g.gear1_node - 1) * 6 + 3, (g.gear2_node - 1) * 6 + 3);
    let expected = (qk[(d1, 0)] - q0[d1], qk[(d2, 0)] - q0[d2]);
    for dt_scale in [1.0, 0.25] {
        let (on1, on2, _) = run(true, dt_scale);
        let got = (on1 - off1, on2 - off2);
        eprintln!(
            "paper term, Δt × {dt_scale}: κ = {:.1}, {:.2} N·m/rad; mean twist shift gear 1 \
             {:.5} rad (static {:.5}), gear 2 {:.6} rad (static {:.6}); θx1 {off1:.4} → {on1:.4}",
            kappa[0].1, kappa[1].1, got.0, expected.0, got.1, expected.1
        );
        // measured 6e-4 (the unbalance response about the mean)
        assert!(
            (got.0 / expected.0 - 1.0).abs() < 3e-3,
            "{got:?} vs {expected:?}"
        );
        assert!(
            (got.1 / expected.1 - 1.0).abs() < 3e-3,
            "{got:?} vs {expected:?}"
        );
    }
    // What the term does to the modes (report): the lowest coupled frequencies at rest
    // with and without κ (structural mass).
    let k0 = &model.stiffness + model.mean_mesh_stiffness();
    let f0 = undamped_modes(model.mass.as_ref(), k0.as_ref())
        .unwrap()
        .frequencies_hz();
    let fk = undamped_modes(model.mass.as_ref(), k.as_ref())
        .unwrap()
        .frequencies_hz();
    eprintln!(
        "lowest modes without κ {:.3?} Hz, with κ {:.3?} Hz",
        &f0[..4],
        &fk[..4]
    );
}

/// `checkpoint` then `rollback` returns to the state bit for bit, for the full model and the
/// reduced one, and the steps taken again repeat the first ones exactly; a checkpoint of a
/// simulation of another size is refused and changes nothing. Reference: the state and the
/// outputs of the first pass (exact equality).
#[test]
fn rollback_to_a_checkpoint_repeats_the_steps_bit_for_bit() {
    use helical_gear_rotor::simulation::Checkpoint;
    for reduction in [0, 40] {
        let options = SimulationOptions {
            reduction,
            ..SimulationOptions::default()
        };
        let mut s = sim(&RotorSpec::paper(), options.clone(), 126.0, 10_000.0);
        s.advance_to(2e-3).unwrap();
        let mut cp = Checkpoint::default();
        s.checkpoint(&mut cp);
        let before = s.state().clone();
        s.advance_to(3e-3).unwrap();
        let first = (s.state().clone(), s.outputs());
        s.rollback(&cp).unwrap();
        assert_eq!(s.state(), &before, "m = {reduction}: the rollback state");
        s.advance_to(3e-3).unwrap();
        assert_eq!(
            (s.state().clone(), s.outputs()),
            first,
            "m = {reduction}: the repeated steps"
        );
        // A checkpoint of a coarser model does not fit.
        let coarse = RotorSpec::from_stage(&helical_gear_rotor::spec::StageParams {
            shaft_elements: 4,
            ..helical_gear_rotor::spec::StageParams::paper()
        });
        let other = sim(&coarse, options, 126.0, 10_000.0);
        let mut foreign = Checkpoint::default();
        other.checkpoint(&mut foreign);
        let now = s.state().clone();
        assert!(s.rollback(&foreign).is_err());
        assert_eq!(s.state(), &now);
    }
}

/// `displacements` gives `state().q` bit for bit (formed alone, or borrowed once the state
/// is formed), for the full and the reduced model. Reference: `state().q` (the same
/// expansion: this checks the bookkeeping, not the physics).
#[test]
fn displacements_alone_equal_the_states() {
    for reduction in [0, 40] {
        let options = SimulationOptions {
            reduction,
            ..SimulationOptions::default()
        };
        let mut s = sim(&RotorSpec::paper(), options, 126.0, 10_000.0);
        s.advance_to(1e-3).unwrap();
        let alone = s.displacements().into_owned();
        assert_eq!(alone, s.state().q, "m = {reduction}");
        assert_eq!(
            &*s.displacements(),
            &s.state().q[..],
            "m = {reduction}, borrowed"
        );
    }
}
