//! Energy balance of a two-way motor run-up in the torque-driven mode
//! (docs/model.md#drive-modes): the work the motor puts in at node 1 minus the work the
//! driven machine takes out at the load node equals the change of the train's kinetic and
//! strain energy plus what damping dissipates,
//!
//!   ∫ (T_m ω_drive − T_L ω_load) dt = Δ(T + U) + ∫ q̇ᵀ C q̇ dt,
//!
//! a conservation law the equations of motion must obey, checked on the simulation's
//! states with the energies formed here from the specification's numbers: the kinetic
//! energy of the absolute motion u Ω + q̇ with the mass matrix plus the point masses of the
//! eccentric elements (exact, not linearized), the strain energy of K and the mesh spring
//! at its phase, the dissipation of Rayleigh, bearing and mesh damping at the step's mean
//! velocity. Parts of the model the balance does not close exactly, and why they are small:
//! the parametric work ½ k̇ δ² of the time-varying mesh stiffness (no torque on the rotation
//! carries it) and the linearization of the eccentric elements.

use std::f64::consts::PI;

use faer::Mat;
use helical_gear_rotor::RotorSpec;
use helical_gear_rotor::dof::{self, NODE_DOF, global_dof};
use helical_gear_rotor::simulation::{Inputs, Simulation, SimulationOptions};
use helical_gear_rotor::spec::DriveMode;

/// A DC motor at a fixed armature voltage with its inductance neglected:
/// T = k (U − k ω)/R − b ω [N·m], k = 0.5 V·s/rad, R = 0.5 Ω, U = 300 V, b = 1e-3 N·m·s/rad.
fn motor_torque(omega: f64) -> f64 {
    let (k, r, u, b) = (0.5, 0.5, 300.0, 1e-3);
    k * (u - k * omega) / r - b * omega
}

/// A fan on the load shaft: T_L = c ω_L², 444.7 N·m (126 N·m z2/z1) at 10,000 z1/z2 rpm.
fn load_torque(omega_load: f64) -> f64 {
    let nominal = 10_000.0 * 17.0 / 60.0 * PI / 30.0;
    126.0 * 60.0 / 17.0 * (omega_load / nominal).powi(2)
}

struct Energies {
    kinetic: f64,
    strain: f64,
    /// Absolute angles of the drive and the load node in the sense of their rotation [rad].
    drive_angle: f64,
    load_angle: f64,
}

fn quad(a: &Mat<f64>, x: &[f64]) -> f64 {
    let n = x.len();
    (0..n)
        .map(|i| x[i] * (0..n).map(|j| a[(i, j)] * x[j]).sum::<f64>())
        .sum()
}

fn energies(sim: &Simulation, spec: &RotorSpec, m0: &Mat<f64>) -> Energies {
    let st = sim.state();
    let (q, qd) = (&st.q, &st.qd);
    let (phi, omega) = (st.driver_angle, st.inputs.speed);
    let n = q.len();
    let ratio = |node: usize| spec.speed_ratio(spec.shaft_of_node(node).unwrap());
    // Absolute velocities: the nominal rotation r_s Ω on every θx, plus the vibration.
    let mut v = qd.clone();
    for node in 1..=spec.node_count() {
        v[global_dof(node, dof::THETA_X)] += ratio(node) * omega;
    }
    let mut kinetic = 0.5 * quad(m0, &v);
    // The eccentric point masses' cross terms: −m e ψ̇ (ẏ sin ψ − ż cos ψ), ψ the mass's
    // angle r φ + γ + θx (m(ẋ² + ẏ² + ż²)/2 and m e² ψ̇²/2 are in m0).
    for u in &spec.unbalances {
        let at = |a| global_dof(u.node, a);
        let psi = ratio(u.node) * phi + u.phase + q[at(dof::THETA_X)];
        let psi_dot = v[at(dof::THETA_X)];
        kinetic -= u.mass
            * u.eccentricity
            * psi_dot
            * (qd[at(dof::Y)] * psi.sin() - qd[at(dof::Z)] * psi.cos());
    }
    let mesh = sim.mesh().unwrap();
    let delta = mesh.deflection(q);
    let strain = 0.5 * quad(&sim.model().stiffness, q)
        + 0.5 * mesh.normal_stiffness(mesh.mesh_phase(phi)) * delta * delta;
    let absolute = |node: usize| {
        let r = ratio(node);
        r.signum() * (r * phi + q[global_dof(node, dof::THETA_X)])
    };
    let load = spec.load_coupling.as_ref().unwrap().node;
    assert_eq!(n, NODE_DOF * spec.node_count());
    Energies {
        kinetic,
        strain,
        drive_angle: absolute(spec.drive_node),
        load_angle: absolute(load),
    }
}

#[test]
fn a_motor_run_up_conserves_energy() {
    let mut spec = RotorSpec::paper();
    spec.drive.mode = DriveMode::Torque;
    spec.drive.drive_inertia = 0.02;
    spec.drive.load_inertia = 0.3;
    let w0 = 1000.0 * PI / 30.0;
    let inputs = Inputs {
        torque: motor_torque(w0),
        speed: w0,
        load_torque: load_torque(w0 * 17.0 / 60.0),
        ..Inputs::default()
    };
    let mut sim = Simulation::with_inputs(&spec, SimulationOptions::default(), inputs).unwrap();
    // The mass matrix with the eccentric point masses (diag m, m, m, m e² at their node).
    let mut m0 = sim.model().mass.clone();
    for u in &spec.unbalances {
        for (a, w) in [
            (dof::X, u.mass),
            (dof::Y, u.mass),
            (dof::Z, u.mass),
            (dof::THETA_X, u.mass * u.eccentricity.powi(2)),
        ] {
            let d = global_dof(u.node, a);
            m0[(d, d)] += w;
        }
    }
    let model = sim.model();
    let mut c = sim
        .rayleigh()
        .matrix(model.mass.as_ref(), model.stiffness.as_ref())
        + &model.damping;
    let mesh = sim.mesh().unwrap();
    for (i, &di) in mesh.dofs.iter().enumerate() {
        for (j, &dj) in mesh.dofs.iter().enumerate() {
            c[(di, dj)] += mesh.damping * mesh.v[i] * mesh.v[j];
        }
    }
    let start = energies(&sim, &spec, &m0);
    let (mut work_in, mut work_out, mut dissipated) = (0.0, 0.0, 0.0);
    let mut prev = energies(&sim, &spec, &m0);
    // Δt0/8 = 2.2e-5 s keeps ≥ 20 steps per mesh period up to 8,000 rpm.
    let h = sim.dt() / 8.0;
    // HGR_ENERGY_CSV=path writes the balance every 1 ms (docs/energy_balance.png).
    let mut csv = std::env::var_os("HGR_ENERGY_CSV").map(|_| {
        String::from("time_s,speed_rpm,net_work_J,kinetic_J,strain_J,dissipated_J,residual_J\n")
    });
    let mut next_row = 0.0;
    while sim.state().time < 0.5 - 1e-12 {
        let st = sim.state();
        let qd0 = st.qd.clone();
        let drive_speed = sim.outputs().drive_speed;
        let load_speed = sim.outputs().load_speed;
        let (t_m, t_l) = (motor_torque(drive_speed), load_torque(load_speed));
        sim.set_inputs(Inputs {
            torque: t_m,
            load_torque: t_l,
            ..st.inputs
        })
        .unwrap();
        sim.step(h).unwrap();
        let now = energies(&sim, &spec, &m0);
        // Torques held over the step: the work is exact with the angles turned.
        work_in += t_m * (now.drive_angle - prev.drive_angle);
        work_out += t_l * (now.load_angle - prev.load_angle);
        let mean: Vec<f64> = qd0
            .iter()
            .zip(&sim.state().qd)
            .map(|(a, b)| 0.5 * (a + b))
            .collect();
        dissipated += h * quad(&c, &mean);
        if let Some(out) = csv
            .as_mut()
            .filter(|_| sim.state().time >= next_row - 1e-12)
        {
            let (dk, du) = (now.kinetic - start.kinetic, now.strain - start.strain);
            let net = work_in - work_out;
            out.push_str(&format!(
                "{:.6},{:.3},{net:.6},{dk:.6},{du:.6},{dissipated:.6},{:.6}\n",
                sim.state().time,
                sim.outputs().drive_speed * 30.0 / PI,
                net - dk - du - dissipated
            ));
            next_row += 1e-3;
        }
        prev = now;
    }
    if let (Some(out), Some(path)) = (csv, std::env::var_os("HGR_ENERGY_CSV")) {
        std::fs::write(path, out).unwrap();
    }
    let end = prev;
    let stored = (end.kinetic + end.strain) - (start.kinetic + start.strain);
    let net = work_in - work_out;
    let residual = net - stored - dissipated;
    eprintln!(
        "motor run-up 0.5 s: {:.1} → {:.1} rpm; work in {work_in:.2} J, out {work_out:.2} J; \
         Δ kinetic {:.2} J, Δ strain {:.3} J, dissipated {dissipated:.3} J; residual \
         {residual:+.4} J = {:+.2e} of the work in",
        w0 * 30.0 / PI,
        sim.outputs().drive_speed * 30.0 / PI,
        end.kinetic - start.kinetic,
        end.strain - start.strain,
        residual / work_in
    );
    // Measured 3.1e-5 (the mesh's parametric work and the eccentric linearization).
    assert!(residual.abs() < 2e-4 * work_in, "residual {residual} J");
}
