//! Steady-state harmonic response (`structure::harmonic`). Independent references: the
//! Jeffcott rotor's closed forms (Timoshenko mid-span stiffness, single-DOF amplitude and
//! phase) and the time-domain simulation at steady state (Newmark, fitted 1X lines). The
//! FRF reciprocity and static-limit tests are algebra checks of the assembly and the solve.

use std::f64::consts::PI;

use faer::c64;
use helical_gear_rotor::analysis::harmonic::{HarmonicDamping, HarmonicError, HarmonicModel};
use helical_gear_rotor::dof::{self, global_dof};
use helical_gear_rotor::gear::eccentric_mass::UnbalanceModel;
use helical_gear_rotor::simulation::{Simulation, SimulationOptions};
use helical_gear_rotor::spec::{
    BearingSpec, DiskSpec, DriveMode, Material, RotorSpec, ShaftSpec, UnbalanceSpec,
};
use helical_gear_rotor::structure::cross_section::Section;
use helical_gear_rotor::structure::rayleigh::Rayleigh;

const RPM: f64 = PI / 30.0;

const NO_RAYLEIGH: HarmonicDamping = HarmonicDamping::Fixed(Rayleigh {
    alpha_mass: 0.0,
    alpha_stiffness: 0.0,
});

/// The Jeffcott rotor: a slender uniform shaft of nearly massless elements, pinned at both
/// ends by near-rigid bearings, a point-mass disk with a viscous damper at mid-span.
struct Jeffcott {
    spec: RotorSpec,
    /// Mid-span stiffness k [N/m], disk mass M [kg], damper c [N·s/m], m_u e [kg·m].
    k: f64,
    mass: f64,
    c: f64,
    me: f64,
    /// Bearing stiffness [N/m] and the shaft's whole mass [kg] (the residuals).
    k_bearing: f64,
    shaft_mass: f64,
}

fn jeffcott() -> Jeffcott {
    let (length, radius, n): (f64, f64, usize) = (0.8, 0.01, 8);
    let material = Material {
        rho: 1e-3,
        ..Material::paper_steel()
    };
    let mid = n / 2 + 1;
    let (mass, me, k_bearing): (f64, f64, f64) = (10.0, 1e-4, 1e12);
    let section = Section::solid(radius).unwrap();
    let (e, g) = (material.youngs_modulus, material.shear_modulus());
    let kappa = section.timoshenko_shear_coefficient(material.nu);
    // Simply supported beam, central load: bending L³/(48EI) plus shear L/(4κGA).
    let k = 1.0
        / (length.powi(3) / (48.0 * e * section.second_moment())
            + length / (4.0 * kappa * g * section.area()));
    // ζ = 0.05 at the critical speed √(k/M).
    let c = 2.0 * 0.05 * (k * mass).sqrt();
    let shaft_mass = material.rho * section.area() * length;
    let mut shaft = ShaftSpec::uniform(material, length, radius, n);
    shaft.speed_ratio = Some(1.0);
    let pin = |node| BearingSpec {
        node,
        kyy: k_bearing,
        kzz: k_bearing,
        ..BearingSpec::default()
    };
    let spec = RotorSpec {
        shafts: vec![shaft],
        disks: vec![DiskSpec {
            node: mid,
            mass,
            id: 0.0,
            ip: 0.0,
        }],
        bearings: vec![
            // Axial and torsional ground springs keep x and θx out of the way (they do not
            // couple to the lateral motion).
            BearingSpec {
                kxx: 1e8,
                ktt: 1e3,
                ..pin(1)
            },
            pin(n + 1),
            BearingSpec {
                node: mid,
                cyy: c,
                czz: c,
                ..BearingSpec::default()
            },
        ],
        axial_stops: vec![],
        load_coupling: None,
        drive_node: 1,
        gear_pair: None,
        unbalances: vec![UnbalanceSpec {
            node: mid,
            mass: 0.01,
            eccentricity: me / 0.01,
            phase: 0.0,
        }],
        drive: Default::default(),
    };
    Jeffcott {
        spec,
        k,
        mass,
        c,
        me,
        k_bearing,
        shaft_mass,
    }
}

#[test]
fn jeffcott_rotor_matches_the_closed_forms_through_the_critical_speed() {
    let j = jeffcott();
    let h = HarmonicModel::new(&j.spec, NO_RAYLEIGH).unwrap();
    let critical = (j.k / j.mass).sqrt();
    let node = j.spec.disks[0].node;
    let mut worst: f64 = 0.0;
    for i in 0..=80 {
        let speed = critical * (0.1 + 2.9 * i as f64 / 80.0);
        let r = h.unbalance_response(speed).unwrap();
        assert_eq!(r.len(), 1);
        let orbit = r[0].response.orbit(&h, node);
        let d = c64::new(j.k - j.mass * speed * speed, j.c * speed);
        let amplitude = j.me * speed * speed / d.norm();
        let lag = (j.c * speed).atan2(j.k - j.mass * speed * speed);
        // Residuals of the finite-element model against the single-DOF closed form: the
        // bearings in series, δk ≤ k²/(2 k_b) (each carries half the load), and the
        // shaft's mass, |δm| Ω² ≤ m_shaft Ω², relative to |D| = |k − MΩ² + icΩ|; plus
        // round-off of the solve (cond ≈ k_b/k ≈ 1e7, times 1e-16, with margin 1e-8).
        let bound =
            (j.k * j.k / (2.0 * j.k_bearing) + j.shaft_mass * speed * speed) / d.norm() + 1e-8;
        // y lags the force (m e Ω² along +y at t = 0) by the closed-form phase; z a quarter
        // turn more (the force turns +y → +z with the spin).
        let dev = [
            (orbit.amplitude_y() / amplitude - 1.0).abs(),
            (orbit.amplitude_z() / amplitude - 1.0).abs(),
            wrap(orbit.phase_y() + lag).abs(),
            wrap(orbit.phase_z() + lag + PI / 2.0).abs(),
            (orbit.forward() / amplitude - 1.0).abs(),
            orbit.backward() / amplitude,
        ];
        for (what, d) in [
            "amp_y", "amp_z", "phase_y", "phase_z", "forward", "backward",
        ]
        .iter()
        .zip(dev)
        {
            assert!(
                d <= bound,
                "Ω/ω_n = {:.3}: {what} deviates {d:.3e} > bound {bound:.3e}",
                speed / critical
            );
            worst = worst.max(d / bound);
        }
    }
    eprintln!("Jeffcott: worst deviation / bound = {worst:.3}");
}

fn wrap(a: f64) -> f64 {
    (a + PI).rem_euclid(2.0 * PI) - PI
}

/// The paper's case, linear and time-invariant: constant mean mesh stiffness.
fn paper_lti() -> RotorSpec {
    let mut spec = RotorSpec::paper();
    spec.gear_pair.as_mut().unwrap().mesh_model = 0;
    spec
}

/// Least-squares fit of c0 + Σ_k (a_k cos ω_k t + b_k sin ω_k t) to (t, y); returns the
/// phasors X_k = a_k − i b_k (y = Re(X e^{iωt})).
fn fit_lines(t: &[f64], y: &[f64], omegas: &[f64]) -> Vec<c64> {
    let m = 1 + 2 * omegas.len();
    let basis = |ti: f64| -> Vec<f64> {
        let mut b = vec![1.0];
        for &w in omegas {
            b.push((w * ti).cos());
            b.push((w * ti).sin());
        }
        b
    };
    let mut ata = nalgebra::DMatrix::<f64>::zeros(m, m);
    let mut aty = nalgebra::DVector::<f64>::zeros(m);
    for (&ti, &yi) in t.iter().zip(y) {
        let b = basis(ti);
        for r in 0..m {
            aty[r] += b[r] * yi;
            for c in 0..m {
                ata[(r, c)] += b[r] * b[c];
            }
        }
    }
    let x = ata.lu().solve(&aty).unwrap();
    (0..omegas.len())
        .map(|k| c64::new(x[1 + 2 * k], -x[2 + 2 * k]))
        .collect()
}

#[test]
fn the_simulation_settles_on_the_harmonic_solution() {
    let spec = paper_lti();
    let r2 = spec.speed_ratio(1).abs();
    let (g1, g2) = (5, 14);
    let mut report = Vec::new();
    for rpm in [3_000.0, 7_000.0, 10_000.0] {
        let speed = rpm * RPM;
        // Newmark's discrete steady state is the exact one at ω̃ = (2/Δt) tan(ωΔt/2), a
        // relative shift (ωΔt)²/12: 2.5e-5 at the 1X line with 100 steps per revolution.
        let dt = 2.0 * PI / speed / 100.0;
        let options = SimulationOptions {
            unbalance_model: UnbalanceModel::ConstantForce,
            dt,
            ..SimulationOptions::default()
        };
        let mut sim = Simulation::new(&spec, options, 126.0, speed).unwrap();
        let rayleigh = sim.rayleigh();
        // The slowest mode's decay time 1/(ζω) = 2/(α1 + α2 ω²) under Rayleigh alone
        // (bearing, mesh damping only shorten it).
        let tau = sim
            .natural_frequencies()
            .iter()
            .map(|f| {
                2.0 / (rayleigh.alpha_mass + rayleigh.alpha_stiffness * (2.0 * PI * f).powi(2))
            })
            .fold(0.0, f64::max);
        let period = 2.0 * PI / speed;
        // 6 τ to settle, then a window of whole 1X periods (≥ 0.25 s) to fit.
        let window = (0.25 / period).ceil() * period;
        let settle = (6.0 * tau / period).ceil() * period;
        report.push(format!(
            "{rpm} rpm: slowest Rayleigh decay time τ = {tau:.3} s, settled {settle:.2} s, Δt = {dt:.3e} s"
        ));
        sim.advance_to(settle).unwrap();
        let steps = (window / dt).round() as usize;
        let (mut t, mut y, mut z) = (vec![], vec![], vec![]);
        for s in 1..=steps {
            let time = settle + window * s as f64 / steps as f64;
            sim.advance_to(time).unwrap();
            let q = sim.displacements();
            t.push(time);
            y.push(q[global_dof(g1, dof::Y)]);
            z.push(q[global_dof(g1, dof::Z)]);
        }
        let omegas = [speed, r2 * speed];
        let (fy, fz) = (fit_lines(&t, &y, &omegas), fit_lines(&t, &z, &omegas));

        let h = HarmonicModel::new(&spec, HarmonicDamping::Fixed(rayleigh)).unwrap();
        // The harmonic model's own automatic band is the simulation's.
        let auto = HarmonicModel::new(&spec, HarmonicDamping::default()).unwrap();
        let ra = auto.rayleigh(speed).unwrap();
        assert!(
            (ra.alpha_mass / rayleigh.alpha_mass - 1.0).abs() < 1e-9
                && (ra.alpha_stiffness / rayleigh.alpha_stiffness - 1.0).abs() < 1e-9,
            "{ra:?} vs {rayleigh:?}"
        );
        let responses = h.unbalance_response(speed).unwrap();
        for (k, resp) in responses.iter().enumerate() {
            assert_eq!(resp.node, [g1, g2][k]);
            let o = resp.response.orbit(&h, g1);
            for (what, sim_x, harm_x) in [("y", fy[k], o.y), ("z", fz[k], o.z)] {
                // |ΔX|/|X| bounds both the relative amplitude and the phase [rad] error. Its
                // sources: the transient left after 6 τ, e^-6 = 2.5e-3 of its start (measured
                // ≤ 3.3e-3 on the gear-2 line, 1.7e-4 after 12 τ), and Newmark's shift of
                // 3.3e-4 times the response's slope (≤ 8e-4 measured on the 1X line).
                let dev = (sim_x - harm_x).norm() / harm_x.norm();
                report.push(format!(
                    "{rpm} rpm, gear{} line, gear-1 {what}: |X| {:.4e} vs {:.4e} m, phase {:.4} vs {:.4} rad, |ΔX|/|X| = {dev:.2e}",
                    k + 1,
                    sim_x.norm(),
                    harm_x.norm(),
                    sim_x.arg(),
                    harm_x.arg()
                ));
                assert!(dev < 0.01, "{}", report.last().unwrap());
            }
        }
    }
    eprintln!("{}", report.join("\n"));
}

#[test]
fn frf_is_reciprocal_and_tends_to_the_static_flexibility() {
    // Algebra checks, not independent references: M, K, C are symmetric and G is skew, so
    // D(Ω)ᵀ = D(−Ω) and H_ij(Ω) = H_ji(−Ω); at ω → 0, H → K⁻¹.
    let spec = RotorSpec::paper();
    let h = HarmonicModel::new(&spec, HarmonicDamping::default()).unwrap();
    let dofs = [
        global_dof(1, dof::THETA_X),
        global_dof(5, dof::Y),
        global_dof(5, dof::Z),
        global_dof(14, dof::THETA_Y),
        global_dof(3, dof::X),
    ];
    for (speed, omega) in [(0.0, 2.0 * PI * 150.0), (10_000.0 * RPM, 2.0 * PI * 900.0)] {
        let cols: Vec<_> = dofs
            .iter()
            .map(|&j| h.frf(speed, omega, j).unwrap().q)
            .collect();
        let back: Vec<_> = dofs
            .iter()
            .map(|&j| h.frf(-speed, omega, j).unwrap().q)
            .collect();
        let scale = cols
            .iter()
            .flat_map(|c| dofs.iter().map(move |&i| c[i].norm()))
            .fold(0.0, f64::max);
        for (a, &i) in dofs.iter().enumerate() {
            for (b, &j) in dofs.iter().enumerate() {
                let d = (cols[b][i] - back[a][j]).norm();
                assert!(
                    d <= 1e-10 * scale,
                    "Ω = {speed}: H[{i},{j}](Ω) − H[{j},{i}](−Ω) = {d:e} (scale {scale:e})"
                );
            }
        }
    }
    // Static limit against the simulation's own static solve (K + k̄_n v vᵀ) q = T e_drive:
    // at ω = 1e-4 ω1 the damping term is iω C, relative ≤ 2ζ ω/ω_k ≈ 4e-6 at ζ = 0.02
    // (ζ_m = 0.05 of the mesh acts on modes far above ω1), the inertia (ω/ω1)² = 1e-8.
    let sim = Simulation::new(&spec, SimulationOptions::default(), 126.0, 0.0).unwrap();
    let q_static = sim.static_solution(1.0).unwrap();
    let omega = 1e-4 * 2.0 * PI * sim.natural_frequencies()[0];
    let x = h.frf(0.0, omega, global_dof(1, dof::THETA_X)).unwrap().q;
    let norm = q_static.iter().fold(0.0_f64, |a, v| a.max(v.abs()));
    let dev = x
        .iter()
        .zip(&q_static)
        .map(|(a, &b)| (a - c64::new(b, 0.0)).norm())
        .fold(0.0, f64::max);
    assert!(dev <= 1e-5 * norm, "|H − K⁻¹| = {dev:e} of {norm:e}");
}

#[test]
fn the_torque_driven_mode_is_refused() {
    let mut spec = RotorSpec::paper();
    spec.drive.mode = DriveMode::Torque;
    let err = HarmonicModel::new(&spec, HarmonicDamping::default()).unwrap_err();
    assert_eq!(err, HarmonicError::FreeTrain);
    assert!(err.to_string().contains("singular"), "{err}");
}

/// The paper case's unbalance response (gear 1's unbalance, gear-1 orbit) peaks at its 1X
/// critical speeds: a second method, the crossings of the undamped gyroscopic frequency
/// curves with the 1X line (`modal::critical_speeds`, mean mesh). Each response peak
/// between 500 and 9,000 rpm, refined by golden section, lies within 3e-3 of a critical
/// speed: the lateral ones within 4.2e-4, the torsional one at 973 rpm (which the helical
/// mesh couples into the orbit, ζ = 0.008) 2.7e-3 off.
#[test]
fn unbalance_response_peaks_at_the_critical_speeds() {
    use helical_gear_rotor::analysis::modal::{ModeKind, critical_speeds};
    let spec = RotorSpec::paper();
    let h = HarmonicModel::new(&spec, HarmonicDamping::default()).unwrap();
    let node = spec.gear_pair.as_ref().unwrap().gear1_node;
    let major = |rpm: f64| {
        let u = h.unbalance_response(rpm * RPM).unwrap();
        u[0].response.orbit(&h, node).major()
    };
    let grid: Vec<f64> = (0..=340).map(|k| 500.0 + 25.0 * k as f64).collect();
    let amp: Vec<f64> = grid.iter().map(|&r| major(r)).collect();
    let mut peaks = vec![];
    for k in 1..grid.len() - 1 {
        if amp[k] > amp[k - 1] && amp[k] >= amp[k + 1] {
            // Golden section on [grid[k-1], grid[k+1]].
            let (mut a, mut b) = (grid[k - 1], grid[k + 1]);
            let g = (5f64.sqrt() - 1.0) / 2.0;
            while b - a > 0.01 {
                let (c, d) = (b - g * (b - a), a + g * (b - a));
                if major(c) > major(d) {
                    b = d;
                } else {
                    a = c;
                }
            }
            peaks.push(0.5 * (a + b));
        }
    }
    let model = h.model();
    let km = model.mean_mesh_stiffness();
    let crit: Vec<f64> = critical_speeds(model, Some(km.as_ref()), (400.0, 9500.0), 1.0, 16, 49)
        .unwrap()
        .into_iter()
        .filter(|c| c.kind != ModeKind::Axial)
        .map(|c| c.speed_rpm)
        .collect();
    println!("response peaks {peaks:?}\n1X critical speeds {crit:?}");
    assert!(peaks.len() >= 3, "{peaks:?}");
    for p in &peaks {
        let nearest = crit
            .iter()
            .map(|c| (p / c - 1.0).abs())
            .fold(f64::MAX, f64::min);
        assert!(nearest < 3e-3, "peak at {p} rpm, critical speeds {crit:?}");
    }
}
