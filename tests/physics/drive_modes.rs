//! The drive modes (docs/model.md#drive-modes) against rigid-body dynamics worked by hand:
//! the train's inertia referred to the driver, J_eq = Σ_s r_s² (Σ ρ I_p L + Σ I_disk +
//! Σ m_u e²) + r_L² J_L, from the specification's numbers and not from the assembled
//! matrices, and the torque balance J_eq Ω̇ = T_in − T_load |r_L| of a rigid train.

use std::f64::consts::PI;

use nalgebra::{Matrix3, Vector3};

use helical_gear_rotor::RotorSpec;
use helical_gear_rotor::gear::eccentric_mass::UnbalanceModel;
use helical_gear_rotor::simulation::{Inputs, Outputs, Simulation, SimulationOptions};
use helical_gear_rotor::spec::DriveMode;

const RPM: f64 = PI / 30.0;

/// J_eq of `spec` by hand [kg·m²]: shafts' polar inertia ρ (π/2)(R⁴ − r⁴) L, the disks' I_p,
/// the eccentric masses' m e², each shaft weighted by r_s², and the load inertia.
fn j_eq(spec: &RotorSpec) -> f64 {
    let mut j = 0.0;
    for (s, shaft) in spec.shafts.iter().enumerate() {
        let r2 = spec.speed_ratio(s).powi(2);
        let rho = shaft.material.rho;
        let nodes = spec.shaft_nodes(s);
        let own = |node: &usize| nodes.contains(node);
        let beams: f64 = shaft
            .elements
            .iter()
            .map(|e| rho * PI / 2.0 * (e.outer_radius.powi(4) - e.inner_radius.powi(4)) * e.length)
            .sum();
        let disks: f64 = spec
            .disks
            .iter()
            .filter(|d| own(&d.node))
            .map(|d| d.ip)
            .sum();
        let unbalances: f64 = spec
            .unbalances
            .iter()
            .filter(|u| own(&u.node))
            .map(|u| u.mass * u.eccentricity.powi(2))
            .sum();
        j += r2 * (beams + disks + unbalances);
    }
    let load = spec.load_coupling.as_ref().unwrap().node;
    let r_load = spec.speed_ratio(spec.shaft_of_node(load).unwrap());
    let r_drive = spec.speed_ratio(spec.shaft_of_node(spec.drive_node).unwrap());
    j + r_load.powi(2) * spec.drive.load_inertia + r_drive.powi(2) * spec.drive.drive_inertia
}

/// |r_L|: the load shaft's speed per unit driver speed.
fn load_ratio(spec: &RotorSpec) -> f64 {
    spec.speed_ratio(1).abs()
}

fn spec_in(mode: DriveMode, load_inertia: f64) -> RotorSpec {
    let mut spec = RotorSpec::paper();
    spec.drive.mode = mode;
    spec.drive.load_inertia = load_inertia;
    spec
}

/// The paper's case in `mode` with a motor rotor of `drive_inertia` at node 1.
fn with_motor(mode: DriveMode, drive_inertia: f64, load_inertia: f64) -> RotorSpec {
    let mut spec = spec_in(mode, load_inertia);
    spec.drive.drive_inertia = drive_inertia;
    spec
}

/// Steps of `h` to `t_end` with fixed inputs, the outputs after each.
fn run(sim: &mut Simulation, inputs: Inputs, h: f64, t_end: f64) -> Vec<Outputs> {
    let mut out = Vec::new();
    while sim.state().time < t_end - 1e-12 {
        sim.set_inputs(inputs).unwrap();
        let t = sim.state().time + h;
        sim.advance_to(t).unwrap();
        out.push(sim.outputs());
    }
    out
}

#[test]
fn hand_inertia_of_the_paper_case() {
    // The figure: ≈ 0.139 kg·m² referred to the driver.
    let j = j_eq(&RotorSpec::paper());
    assert!((j - 0.139).abs() < 0.0005, "J_eq = {j}");
}

/// A torque-driven run of the paper's case from 1,000 rpm under 126 N·m against a load of
/// 150 N·m: (outputs every 1 ms over 0.5 s, the hand acceleration a = (T_in − T_L|r_L|)/J_eq).
fn torque_driven(spec: &RotorSpec, options: SimulationOptions) -> (Vec<Outputs>, f64, f64) {
    let (t_in, t_load, w0) = (126.0, 150.0, 1000.0 * RPM);
    let inputs = Inputs {
        torque: t_in,
        speed: w0,
        load_torque: t_load,
        ..Inputs::default()
    };
    let mut sim = Simulation::with_inputs(spec, options, inputs).unwrap();
    // Later speed inputs are ignored: the speed is a state.
    let ignored = Inputs {
        speed: 5.0 * w0,
        speed_rate: 1e4,
        ..inputs
    };
    let out = run(&mut sim, ignored, 1e-3, 0.5);
    (out, w0, (t_in - t_load * load_ratio(spec)) / j_eq(spec))
}

#[test]
fn torque_driven_rigid_train_follows_the_hand_torque_balance() {
    // Constant mesh stiffness, no eccentric mass: nothing excites the elastic modes, and the
    // quasi-static start leaves none moving: every node follows ω0 + a t.
    let mut spec = with_motor(DriveMode::Torque, 0.02, 0.5);
    spec.gear_pair.as_mut().unwrap().mesh_model = 0;
    spec.unbalances.clear();
    let options = SimulationOptions {
        unbalance_model: UnbalanceModel::None,
        ..SimulationOptions::default()
    };
    let (out, w0, a) = torque_driven(&spec, options);
    for o in &out {
        let exact = w0 + a * o.time;
        for (what, w) in [
            ("frame", o.speed),
            ("drive", o.drive_speed),
            ("load", o.load_speed / load_ratio(&spec)),
        ] {
            assert!(
                (w - exact).abs() <= 1e-9 * exact,
                "{what} at t = {}: {w} vs {exact}",
                o.time
            );
        }
    }
}

#[test]
fn torque_driven_paper_case_follows_the_hand_torque_balance() {
    // The whole physics (time-varying mesh, dynamic eccentric masses, 0.5 kg·m² on the
    // load), full and reduced: the speed gained in 0.5 s within 1e-3 of a t, the drive node
    // averaged over its last 20 ms (its torsional vibration is ±0.3 rad/s).
    for reduction in [0, 40] {
        let spec = spec_in(DriveMode::Torque, 0.5);
        let options = SimulationOptions {
            reduction,
            ..SimulationOptions::default()
        };
        let (out, w0, a) = torque_driven(&spec, options);
        let last = out.last().unwrap();
        let gain = a * last.time;
        let tail = &out[out.len() - 20..];
        let mean = |f: fn(&Outputs) -> f64| tail.iter().map(f).sum::<f64>() / tail.len() as f64;
        let t_mid = mean(|o| o.time);
        let drive = mean(|o| o.drive_speed) - (w0 + a * t_mid);
        let frame = last.speed - (w0 + gain);
        eprintln!(
            "mode 1, m = {reduction}: hand a = {a:.3} rad/s², gain {gain:.3} rad/s in 0.5 s; \
             frame {frame:+.4} rad/s ({:.2e}), drive node (20 ms mean) {drive:+.4} rad/s ({:.2e})",
            frame / gain,
            drive / gain
        );
        assert!(frame.abs() < 1e-3 * gain, "frame {frame}");
        assert!(drive.abs() < 1e-3 * gain, "drive {drive}");
    }
}

/// The paper's case in `mode`, and its rigid variant: constant mesh stiffness and no
/// eccentric mass, which nothing excites but the ramp itself (its steady state is then the
/// rigid train's to round-off; the whole physics adds vibration about it).
fn cases(
    mode: DriveMode,
    load_inertia: f64,
) -> [(&'static str, RotorSpec, SimulationOptions, f64); 2] {
    // Heavier damping settles the start transient of the torsional modes within the test;
    // damping does not enter the quasi-static torque balance of a steady ramp.
    let options = SimulationOptions {
        damping_ratio: 0.3,
        ..SimulationOptions::default()
    };
    let full = spec_in(mode, load_inertia);
    let mut rigid = full.clone();
    rigid.gear_pair.as_mut().unwrap().mesh_model = 0;
    rigid.unbalances.clear();
    let rigid_options = SimulationOptions {
        unbalance_model: UnbalanceModel::None,
        ..options.clone()
    };
    [
        ("rigid variant", rigid, rigid_options, 1e-9),
        ("whole physics", full, options, 3e-3),
    ]
}

/// A speed ramp of `rate` [rad/s²] from 1,000 rpm over 1 s with `load_torque`; the mean
/// outputs over the last 0.7 s (the ramp's steady part).
fn ramp(spec: &RotorSpec, options: SimulationOptions, rate: f64, load_torque: f64) -> Outputs {
    // The start holds the ramp's inertial load: no start transient.
    let inputs = Inputs {
        speed: 1000.0 * RPM,
        speed_rate: rate,
        load_torque,
        ..Inputs::default()
    };
    let mut sim = Simulation::with_inputs(spec, options, inputs).unwrap();
    let mut tail = Vec::new();
    while sim.state().time < 1.0 - 1e-12 {
        let t = sim.state().time;
        sim.set_inputs(Inputs {
            speed: inputs.speed + rate * t,
            speed_rate: rate,
            ..inputs
        })
        .unwrap();
        sim.advance_to(t + 1e-3).unwrap();
        if t >= 0.3 - 1e-9 {
            tail.push(sim.outputs());
        }
    }
    let mean = |f: fn(&Outputs) -> f64| tail.iter().map(f).sum::<f64>() / tail.len() as f64;
    Outputs {
        output_torque: mean(|o| o.output_torque),
        drive_torque: mean(|o| o.drive_torque),
        ..tail[0].clone()
    }
}

#[test]
fn dynamometer_ramp_needs_the_inertial_torque() {
    // The load coupling pulls the train: it delivers J_eq Ω̇ / |r_L| to shaft 2, which the
    // output reads as negative (the load drives the shaft).
    let rate = 5000.0 * RPM;
    for (case, spec, options, tol) in cases(DriveMode::Dynamometer, 0.0) {
        let got = ramp(&spec, options, rate, 0.0).output_torque;
        let expected = -j_eq(&spec) * rate / load_ratio(&spec);
        eprintln!(
            "mode 0 ramp, {case}: output_torque {got:.4} N·m, J_eq Ω̇ z2/z1 = {expected:.4} N·m \
             ({:+.2e})",
            got / expected - 1.0
        );
        assert!(
            (got - expected).abs() < tol * expected.abs(),
            "{got} vs {expected}"
        );
    }
}

#[test]
fn speed_source_delivers_inertia_and_load_torque() {
    // The source drives J_eq Ω̇ + T_L |r_L| at node 1; the load node hands T_L + J_L α_L on.
    let (rate, t_load, j_load) = (2000.0 * RPM, 80.0, 0.5);
    for (case, spec, options, tol) in cases(DriveMode::Speed, j_load) {
        let o = ramp(&spec, options, rate, t_load);
        let source = j_eq(&spec) * rate + t_load * load_ratio(&spec);
        let load = t_load + j_load * rate * load_ratio(&spec);
        eprintln!(
            "mode 2 ramp, {case}: drive.torque {:.4} N·m vs {source:.4} ({:+.2e}); \
             output_torque {:.4} vs {load:.4} ({:+.2e})",
            o.drive_torque,
            o.drive_torque / source - 1.0,
            o.output_torque,
            o.output_torque / load - 1.0
        );
        assert!(
            (o.drive_torque - source).abs() < tol * source,
            "{}",
            o.drive_torque
        );
        assert!(
            (o.output_torque - load).abs() < tol * load,
            "{}",
            o.output_torque
        );
    }
}

/// Amplitude of the line at `f` [Hz] in (t, x) samples: least-squares fit of
/// a + b cos 2πft + c sin 2πft (3 × 3 normal equations), √(b² + c²).
fn line_amplitude(samples: &[(f64, f64)], f: f64) -> f64 {
    let mut n = Matrix3::zeros();
    let mut r = Vector3::zeros();
    for &(t, x) in samples {
        let w = 2.0 * PI * f * t;
        let basis = Vector3::new(1.0, w.cos(), w.sin());
        n += basis * basis.transpose();
        r += basis * x;
    }
    let c = n.lu().solve(&r).unwrap();
    c[1].hypot(c[2])
}

#[test]
fn automatic_step_follows_a_run_up() {
    // From standstill to 10,000 rpm in 1 s (dynamometer, 126 N·m), then 0.3 s at 10,000 rpm:
    // the mesh line in the tooth force over the last 0.2 s against a run started there.
    let spec = RotorSpec::paper();
    let top = 10_000.0 * RPM;
    let mesh_hz = 17.0 * top / (2.0 * PI);
    let run = |start: f64, ramp: f64| {
        let mut sim = Simulation::new(&spec, SimulationOptions::default(), 126.0, start).unwrap();
        let dt0 = sim.dt();
        let h = 5e-5;
        let mut samples = Vec::new();
        let mut finest = dt0;
        while sim.state().time < ramp + 0.3 - 1e-9 {
            let t = sim.state().time;
            let (speed, rate) = if t < ramp - 1e-12 {
                (start + (top - start) * t / ramp, (top - start) / ramp)
            } else {
                (top, 0.0)
            };
            sim.set_inputs(Inputs {
                torque: 126.0,
                speed,
                speed_rate: rate,
                ..Inputs::default()
            })
            .unwrap();
            finest = finest.min(sim.step_limit(h));
            sim.advance_to(t + h).unwrap();
            if t >= ramp + 0.1 - 1e-9 {
                samples.push((sim.state().time, sim.outputs().mesh_force));
            }
        }
        (line_amplitude(&samples, mesh_hz), dt0, finest)
    };
    let (ramped, dt0, finest) = run(0.0, 1.0);
    let (steady, dt_steady, _) = run(top, 0.0);
    let per_period = 1.0 / (mesh_hz * finest);
    eprintln!(
        "auto dt: run-up from 0 rpm, Δt0 = {dt0:.4e} s, finest level {finest:.4e} s \
         ({per_period:.1} steps per mesh period at 10,000 rpm); started at 10,000 rpm: \
         Δt = {dt_steady:.4e} s. Mesh line {mesh_hz:.1} Hz: {ramped:.2} N vs {steady:.2} N \
         ({:+.2} %)",
        100.0 * (ramped / steady - 1.0)
    );
    assert!(per_period >= 20.0);
    assert!((ramped / steady - 1.0).abs() < 0.03);
}
