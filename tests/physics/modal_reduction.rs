//! Modal reduction (`solver.reduction`): the basis against the full eigen-solution, the
//! reduced step against the full model (exact when the basis spans everything), against
//! its own dense reference (the Woodbury update is exact in reduced coordinates), the
//! accuracy as a function of the number of modes m on the paper case, state round trips
//! and divergence.

use helical_gear_rotor::simulation::{
    InitialCondition, Inputs, SimState, Simulation, SimulationOptions, SolverKind, StepError,
};
use helical_gear_rotor::spec::{RotorSpec, StageParams};
use helical_gear_rotor::strength::shaft::{StressOptions, stress_maxima};
use helical_gear_rotor::structure::RotorModel;

const RPM: f64 = std::f64::consts::PI / 30.0;

fn sim(spec: &RotorSpec, reduction: usize, solver: SolverKind) -> Simulation {
    let options = SimulationOptions {
        reduction,
        solver,
        ..SimulationOptions::default()
    };
    Simulation::new(spec, options, 126.0, 10_000.0 * RPM).unwrap()
}

fn max_abs(v: impl IntoIterator<Item = f64>) -> f64 {
    v.into_iter().fold(0.0, |a, b| a.max(b.abs()))
}

#[test]
fn a_basis_spanning_everything_reproduces_the_full_model() {
    let spec = RotorSpec::paper();
    let n = RotorModel::new(&spec).unwrap().dof_count();
    let mut full = sim(&spec, 0, SolverKind::Fast);
    let mut red = sim(&spec, n, SolverKind::Fast);
    assert_eq!(red.reduction().unwrap().r, n);
    let dt = full.dt();
    let scale = max_abs(full.state().q.iter().copied());
    for k in 1..=300 {
        full.advance_to(k as f64 * dt).unwrap();
        red.advance_to(k as f64 * dt).unwrap();
    }
    let (a, b) = (full.state(), red.state());
    let dq = max_abs(a.q.iter().zip(&b.q).map(|(x, y)| x - y));
    assert!(dq < 1e-9 * scale, "|Δq| = {dq:e} (scale {scale:e})");
    let (fa, fb) = (full.outputs(), red.outputs());
    assert!((fa.mesh_force - fb.mesh_force).abs() < 1e-6 * fa.mesh_force.abs());
    for (x, y) in full.natural_frequencies()[..10]
        .iter()
        .zip(red.natural_frequencies())
    {
        assert!((x - y).abs() < 1e-8 * x, "{x} vs {y} Hz");
    }
}

#[test]
fn reduced_fast_step_equals_its_dense_reference() {
    // Torque ripple and a speed ramp: every time-varying term, and the speed differing
    // from the factorization's; the Woodbury update must equal the re-formed reduced system.
    let spec = RotorSpec::paper();
    let mut fast = sim(&spec, 20, SolverKind::Fast);
    let mut dense = sim(&spec, 20, SolverKind::DenseReference);
    let dt = fast.dt();
    for k in 0..400 {
        let t = k as f64 * dt;
        let w = 2.0 * std::f64::consts::PI * 32.0;
        let inputs = Inputs {
            torque: 126.0 * (1.0 + 0.1 * (w * t).sin()),
            speed: (10_000.0 - 2.0e4 * t) * RPM,
            torque_rate: 12.6 * w * (w * t).cos(),
            speed_rate: -2.0e4 * RPM,
            ..Inputs::default()
        };
        fast.set_inputs(inputs).unwrap();
        dense.set_inputs(inputs).unwrap();
        fast.advance_to(t + dt).unwrap();
        dense.advance_to(t + dt).unwrap();
    }
    let (a, b) = (&fast.state().modal, &dense.state().modal);
    let r = a.len() / 3;
    for (part, name) in [(0..r, "η"), (r..2 * r, "η̇")] {
        let scale = max_abs(b[part.clone()].iter().copied());
        let err = max_abs(part.map(|i| a[i] - b[i]));
        assert!(err < 1e-9 * scale, "{name}: {err:e} of {scale:e}");
    }
    // A ramp within 2 % of the factorization's speed reuses it (the gyroscopic difference
    // is iterated out), yet the result equals the re-formed system.
    assert!(fast.factorizations() <= 2, "{}", fast.factorizations());
}

#[test]
fn static_start_is_the_full_static_solution() {
    let spec = RotorSpec::paper();
    let full = sim(&spec, 0, SolverKind::Fast);
    let red = sim(&spec, 10, SolverKind::Fast);
    let (a, b) = (&full.state().q, &red.state().q);
    let scale = max_abs(a.iter().copied());
    let err = max_abs(a.iter().zip(b).map(|(x, y)| x - y));
    assert!(err < 1e-9 * scale, "{err:e} of {scale:e}");
}

/// Largest deviation from the full model over 0.2 s of the paper case (sampled every
/// 1e-3 s after 0.05 s), relative to the full model's range: gear-1 (y, z), mesh force,
/// von Mises and unified-strength maxima.
fn deviation(spec: &RotorSpec, m: usize) -> [f64; 4] {
    let mut full = sim(spec, 0, SolverKind::Fast);
    let mut red = sim(spec, m, SolverKind::Fast);
    let opts = StressOptions::default();
    let mut dev = [0.0f64; 4];
    let mut scale = [0.0f64; 4];
    for k in 1..=200 {
        let t = k as f64 * 1e-3;
        full.advance_to(t).unwrap();
        red.advance_to(t).unwrap();
        if t < 0.05 {
            continue;
        }
        let (a, b) = (full.outputs(), red.outputs());
        let sa = stress_maxima(full.model(), &full.state().q, &opts).unwrap();
        let sb = stress_maxima(red.model(), &red.state().q, &opts).unwrap();
        let pairs = [
            (
                a.gear1[1].hypot(a.gear1[2]),
                (a.gear1[1] - b.gear1[1]).hypot(a.gear1[2] - b.gear1[2]),
            ),
            (a.mesh_force, a.mesh_force - b.mesh_force),
            (sa.von_mises.value, sa.von_mises.value - sb.von_mises.value),
            (sa.unified.value, sa.unified.value - sb.unified.value),
        ];
        for (i, (v, d)) in pairs.into_iter().enumerate() {
            scale[i] = scale[i].max(v.abs());
            dev[i] = dev[i].max(d.abs());
        }
    }
    [0, 1, 2, 3].map(|i| dev[i] / scale[i])
}

#[test]
fn forty_modes_are_within_one_percent_of_the_full_model() {
    let spec = RotorSpec::paper();
    let coarse = deviation(&spec, 5);
    let fine = deviation(&spec, 40);
    println!(
        "relative deviation (gear 1 y–z, mesh force, von Mises, UST): m = 5 {coarse:?}, m = 40 {fine:?}"
    );
    for (i, name) in ["gear-1 displacement", "mesh force", "von Mises", "UST"]
        .iter()
        .enumerate()
    {
        assert!(fine[i] < 1e-2, "{name}: {:.3e} at m = 40", fine[i]);
    }
    // More modes, closer (the mesh force carries the 2.8 kHz mesh line: it converges last).
    assert!(
        fine[1] < coarse[1],
        "mesh force: {:e} (m = 40) vs {:e} (m = 5)",
        fine[1],
        coarse[1]
    );
}

#[test]
fn refined_shafts_reduce_as_well() {
    let spec = RotorSpec::from_stage(&StageParams {
        shaft_elements: 32,
        ..StageParams::paper()
    });
    let dev = deviation(&spec, 40);
    for (i, name) in ["gear-1 displacement", "mesh force", "von Mises", "UST"]
        .iter()
        .enumerate()
    {
        assert!(
            dev[i] < 1e-2,
            "{name}: {:.3e} at m = 40, 32 elements per shaft",
            dev[i]
        );
    }
}

#[test]
fn reduced_state_round_trips_exactly_and_projects_physical_states() {
    let spec = RotorSpec::paper();
    let mut a = sim(&spec, 30, SolverKind::Fast);
    let dt = a.dt();
    a.advance_to(50.0 * dt).unwrap();
    let saved: SimState = a.state().clone();
    assert_eq!(saved.modal.len(), 3 * a.reduction().unwrap().r);
    a.advance_to(150.0 * dt).unwrap();
    let reference = a.state().clone();
    a.restore(saved.clone()).unwrap();
    a.advance_to(150.0 * dt).unwrap();
    assert_eq!(
        a.state(),
        &reference,
        "restored reduced state continues bit-identically"
    );
    // A physical state alone (no reduced coordinates) is projected: η = TᵀM0 q.
    let mut b = sim(&spec, 30, SolverKind::Fast);
    let physical = SimState {
        modal: vec![],
        ..saved.clone()
    };
    b.restore(physical).unwrap();
    let err = max_abs(b.state().modal.iter().zip(&saved.modal).map(|(x, y)| x - y));
    assert!(err < 1e-9 * max_abs(saved.modal.iter().copied()), "{err:e}");
    // A state of another size is refused and the state kept.
    let wrong = SimState {
        modal: vec![0.0; 3],
        ..saved
    };
    let before = b.state().clone();
    assert!(matches!(b.restore(wrong), Err(StepError::InvalidStep(_))));
    assert_eq!(b.state(), &before);
}

#[test]
fn reduced_divergence_is_reported_and_the_state_kept() {
    let options = SimulationOptions {
        reduction: 20,
        divergence_limit: 1e-9,
        initial: InitialCondition::Rest,
        ..SimulationOptions::default()
    };
    let mut s = Simulation::new(&RotorSpec::paper(), options, 126.0, 10_000.0 * RPM).unwrap();
    let dt = s.dt();
    let mut failed = None;
    for _ in 0..100 {
        let snapshot = s.state().clone();
        if let Err(e) = s.step(dt) {
            failed = Some((e, snapshot));
            break;
        }
    }
    let (err, snapshot) = failed.expect("a 1 nm limit must trip");
    assert!(matches!(err, StepError::Diverged { .. }), "{err}");
    assert!(err.to_string().contains("beyond the limit"), "{err}");
    assert_eq!(s.state(), &snapshot);
}

#[test]
fn large_full_models_take_their_frequencies_from_a_ritz_basis() {
    // 66 elements per shaft (804 DOF): above the dense-analysis limit of 780 DOF. Second
    // method: the dense gyroscopic analysis of the same matrices (no unbalance masses).
    use helical_gear_rotor::analysis::modal::rotor_modes_at_speed;
    use helical_gear_rotor::gear::eccentric_mass::UnbalanceModel;
    let spec = RotorSpec::from_stage(&StageParams {
        shaft_elements: 66,
        ..StageParams::paper()
    });
    let options = SimulationOptions {
        unbalance_model: UnbalanceModel::None,
        ..SimulationOptions::default()
    };
    let start = std::time::Instant::now();
    let s = Simulation::new(&spec, options, 126.0, 10_000.0 * RPM).unwrap();
    println!("set-up of 804 DOF: {:?}", start.elapsed());
    let km = s.model().mean_mesh_stiffness();
    let modes = rotor_modes_at_speed(s.model(), 10_000.0 * RPM, Some(km.as_ref()), None).unwrap();
    // The dense solvers' absolute error ≈ ε·ω²_max (ω_max ≈ 2π·1e5 rad/s) is ≈ 2.5e-8
    // relative at the 6.4 Hz mode (it jitters by 6e-8 between 64 and 66 elements, while
    // the Ritz values agree to 2e-10 there): 2e-7 bounds both methods' round-off.
    for (a, m) in s.natural_frequencies().iter().zip(&modes).take(10) {
        let b = m.frequency_hz;
        assert!((a - b).abs() < 2e-7 * b, "{a} vs {b} Hz");
    }
}

#[test]
fn reduced_outputs_are_those_of_the_physical_state() {
    // outputs() reads rows of T only; the reference is the formed q = T η.
    let spec = RotorSpec::paper();
    let mut s = sim(&spec, 20, SolverKind::Fast);
    let dt = s.dt();
    s.advance_to(300.0 * dt).unwrap();
    let o = s.outputs();
    let st = s.state();
    let mesh = s.mesh().unwrap();
    let g = spec.gear_pair.as_ref().unwrap();
    let close = |a: f64, b: f64| (a - b).abs() <= 1e-12 * b.abs().max(1e-30);
    for a in 0..6 {
        assert!(close(o.gear1[a], st.q[6 * (g.gear1_node - 1) + a]));
        assert!(close(
            o.gear2_velocity[a],
            st.qd[6 * (g.gear2_node - 1) + a]
        ));
    }
    let p = mesh.mesh_phase(st.driver_angle);
    assert!(close(
        o.mesh_force,
        mesh.tooth_force(&st.q, &st.qd, p, st.contact)
    ));
    assert!(close(o.dte, mesh.transmission_error(&st.q)));
    for (f, b) in o.bearing_forces.iter().zip(&spec.bearings) {
        let d = 6 * (b.node - 1) + 1;
        let fy = b.kyy * st.q[d] + b.kyz * st.q[d + 1] + b.cyy * st.qd[d] + b.cyz * st.qd[d + 1];
        assert!(close(f[0], fy), "{} vs {fy}", f[0]);
    }
}
