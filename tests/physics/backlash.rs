//! Backlash and contact loss (`gear/backlash.rs`, docs/model.md#backlash-and-contact-loss)
//! against a single-DOF gear pair with clearance and sinusoidal mesh stiffness (Kahraman &
//! Singh, J. Sound Vib. 146 (1991) 135–156; the clearance model of J. Sound Vib. 142
//! (1990) 49–75), solved here independently by event-located piecewise integration:
//!
//!   m δ̈ + a c δ̇ + a k(t) (δ + o) = F,   k(t) = k̄ (1 + α cos z1 Ω t)
//!
//! with (a, o) = (1, 0) on the drive flank (δ > 0), (0, 0) apart (−j ≤ δ ≤ 0) and (1, j)
//! on the back flank (δ < −j). The FMU's model is made that single DOF: two short,
//! 100×-stiff shafts on rigid supports (every node held laterally and axially by 1e12 N/m),
//! free in torsion, driven in the torque-driven mode with a balancing load torque, so that
//! only the relative rotation of the gears moves: m = 1/(cos²β_b Σ r_b²/I) with I each
//! shaft's whole polar inertia, F = T1/(r_b1 cos β_b), k = k_t/cos²β_b.

use std::f64::consts::{PI, TAU};

use helical_gear_rotor::RotorSpec;
use helical_gear_rotor::gear::backlash::{Backlash, ContactState};
use helical_gear_rotor::gear::eccentric_mass::UnbalanceModel;
use helical_gear_rotor::simulation::{Inputs, Simulation, SimulationOptions, SolverKind};
use helical_gear_rotor::spec::gear_geometry::{GearGeometry, GearParams};
use helical_gear_rotor::spec::{
    BearingSpec, DiskSpec, DriveMode, DriveSpec, GearPairSpec, LoadCouplingSpec, Material,
    ShaftSpec,
};

/// Mean transverse mesh stiffness k̄_t [N/m], its relative variation α, the mesh damping
/// ratio ζ and the drive torque [N·m] of the sweep.
const K_MEAN: f64 = 2e8;
const ALPHA: f64 = 0.2;
const ZETA: f64 = 0.05;
const TORQUE: f64 = 20.0;
/// Shaft length and radius [m]; the gear disks' polar inertias [kg·m²].
const SHAFT: (f64, f64) = (0.1, 0.04);
const IP: [f64; 2] = [2e-3, 5e-2];

fn stiff_steel() -> Material {
    Material {
        youngs_modulus: 100.0 * 2.1e11,
        ..Material::paper_steel()
    }
}

/// The single-DOF rig with normal backlash `j` [m], mesh damping ratio `zeta` and the
/// sweep's stiffness variation.
fn rig(j: f64, zeta: f64) -> RotorSpec {
    rig_with(j, zeta, ALPHA)
}

/// The rig with the stiffness variation `alpha`.
fn rig_with(j: f64, zeta: f64, alpha: f64) -> RotorSpec {
    let shaft = ShaftSpec::uniform(stiff_steel(), SHAFT.0, SHAFT.1, 2);
    let held = |node| BearingSpec {
        node,
        kyy: 1e12,
        kzz: 1e12,
        kxx: 1e12,
        ..BearingSpec::default()
    };
    let disk = |node, ip: f64| DiskSpec {
        node,
        mass: 2.0,
        id: ip / 2.0,
        ip,
    };
    let table: Vec<(f64, f64)> = (0..720)
        .map(|i| {
            let p = TAU * i as f64 / 720.0;
            (p, K_MEAN * (1.0 + alpha * p.cos()))
        })
        .collect();
    RotorSpec {
        shafts: vec![shaft.clone(), shaft],
        disks: vec![disk(2, IP[0]), disk(5, IP[1])],
        bearings: (1..=6).map(held).collect(),
        axial_stops: vec![],
        load_coupling: Some(LoadCouplingSpec {
            node: 6,
            stiffness: 1e5,
            damping: 0.0,
        }),
        drive_node: 1,
        gear_pair: Some(GearPairSpec {
            gear1_node: 2,
            gear2_node: 5,
            mesh_damping_ratio: zeta,
            mesh_model: 2,
            mesh_table: Some(table),
            backlash: j,
            ..GearPairSpec::paper()
        }),
        unbalances: vec![],
        drive: DriveSpec {
            mode: DriveMode::Torque,
            ..DriveSpec::default()
        },
    }
}

/// The single DOF of the rig by hand: mass m, mean stiffness k̄, damping c along the
/// contact normal, static force F, and the natural frequency √(k̄/m) [rad/s].
#[derive(Debug, Clone, Copy)]
struct Sdof {
    m: f64,
    k: f64,
    c: f64,
    f: f64,
    z1: f64,
    backlash: f64,
}

impl Sdof {
    fn of(j: f64, zeta: f64) -> Sdof {
        let g = GearGeometry::new(&GearParams::paper()).unwrap();
        let cos2 = g.base_helix_angle.cos().powi(2);
        let rb = g.base_radius;
        // Each shaft turns rigidly: its polar inertia ρ (π/2) R⁴ L plus the disk's.
        let m = &stiff_steel();
        let shaft = m.rho * PI / 2.0 * SHAFT.1.powi(4) * SHAFT.0;
        let me_total = 1.0 / (rb[0].powi(2) / (IP[0] + shaft) + rb[1].powi(2) / (IP[1] + shaft));
        // The mesh damping is defined on the disks' inertias (c = 2ζ√(k̄ m_e)).
        let me_disks = 1.0 / (rb[0].powi(2) / IP[0] + rb[1].powi(2) / IP[1]);
        Sdof {
            m: me_total / cos2,
            k: K_MEAN / cos2,
            c: 2.0 * zeta * (K_MEAN * me_disks).sqrt() / cos2,
            f: TORQUE / (rb[0] * g.base_helix_angle.cos()),
            z1: 17.0,
            backlash: j,
        }
    }

    fn omega_n(&self) -> f64 {
        (self.k / self.m).sqrt()
    }

    /// Driver speed [rad/s] for the mesh-frequency ratio ω_m/ω_n = `ratio`.
    fn speed_for(&self, ratio: f64) -> f64 {
        ratio * self.omega_n() / self.z1
    }
}

/// The reference: the piecewise equation integrated by classical Runge–Kutta, each step
/// that crosses a flank cut at the crossing (bisection on the step length to 1e-15 of it)
/// and continued with the law of the band entered.
struct Reference {
    sdof: Sdof,
    omega: f64,
    /// Time [s], δ [m], δ̇ [m/s], the driver angle at t = 0 [rad], the state.
    t: f64,
    x: f64,
    v: f64,
    phi0: f64,
    state: ContactState,
    /// ∫ s dt, s = +1 on the drive flank, −1 on the back flank, 0 apart [s].
    flank_time: f64,
}

impl Reference {
    fn accel(&self, state: ContactState, t: f64, x: f64, v: f64) -> f64 {
        let s = &self.sdof;
        let k = s.k * (1.0 + ALPHA * (s.z1 * (self.phi0 + self.omega * t)).cos());
        let (a, o) = match state {
            ContactState::Drive => (1.0, 0.0),
            ContactState::Separated => (0.0, 0.0),
            ContactState::Back => (1.0, s.backlash),
        };
        (s.f - a * (k * (x + o) + s.c * v)) / s.m
    }

    fn rk4(&self, state: ContactState, h: f64) -> (f64, f64) {
        let (t, x, v) = (self.t, self.x, self.v);
        let a1 = self.accel(state, t, x, v);
        let (x2, v2) = (x + 0.5 * h * v, v + 0.5 * h * a1);
        let a2 = self.accel(state, t + 0.5 * h, x2, v2);
        let (x3, v3) = (x + 0.5 * h * v2, v + 0.5 * h * a2);
        let a3 = self.accel(state, t + 0.5 * h, x3, v3);
        let (x4, v4) = (x + h * v3, v + h * a3);
        let a4 = self.accel(state, t + h, x4, v4);
        (
            x + h / 6.0 * (v + 2.0 * v2 + 2.0 * v3 + v4),
            v + h / 6.0 * (a1 + 2.0 * a2 + 2.0 * a3 + a4),
        )
    }

    /// The band of δ: the state it lies in.
    fn band(&self, x: f64) -> ContactState {
        if x > 0.0 {
            ContactState::Drive
        } else if x < -self.sdof.backlash {
            ContactState::Back
        } else {
            ContactState::Separated
        }
    }

    /// Advance by h, cutting at every flank crossing.
    fn step(&mut self, h: f64) {
        let end = self.t + h;
        while self.t < end {
            let rest = end - self.t;
            let (x, v) = self.rk4(self.state, rest);
            if self.band(x) == self.state {
                self.flank_time += rest * self.state.flank_sign();
                (self.t, self.x, self.v) = (end, x, v);
                continue;
            }
            // Bisect the step length for the first exit from the band.
            let (mut lo, mut hi) = (0.0, rest);
            while hi - lo > 1e-15 * rest {
                let mid = 0.5 * (lo + hi);
                let (xm, _) = self.rk4(self.state, mid);
                if self.band(xm) == self.state {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            let (x, v) = self.rk4(self.state, hi);
            let next = self.band(x);
            self.flank_time += hi * self.state.flank_sign();
            (self.t, self.x, self.v) = (self.t + hi, x, v);
            self.state = next;
        }
    }
}

/// What a steady response shows over the measured periods: the peak-to-peak δ [m], the
/// smallest δ [m] and `mesh.contact`, the time in drive-flank contact minus the time in
/// back-flank contact over the time.
#[derive(Debug, Clone, Copy)]
struct Response {
    ptp: f64,
    min: f64,
    contact: f64,
}

fn response(samples: &[f64], contact: f64) -> Response {
    let max = samples.iter().copied().fold(f64::MIN, f64::max);
    let min = samples.iter().copied().fold(f64::MAX, f64::min);
    Response {
        ptp: max - min,
        min,
        contact,
    }
}

/// Mesh periods run before measuring, measured, and the steps per mesh period.
const SETTLE: usize = 150;
const MEASURE: usize = 40;
const STEPS: usize = 200;

/// A frequency sweep of the FMU's model through `ratios`, each point starting from the
/// state the previous one ended in (so the branch followed is the sweep's).
fn sweep_model(j: f64, ratios: &[f64]) -> Vec<Response> {
    let sdof = Sdof::of(j, ZETA);
    let spec = rig(j, ZETA);
    let mut carried: Option<helical_gear_rotor::simulation::SimState> = None;
    let mut out = vec![];
    for &ratio in ratios {
        let speed = sdof.speed_for(ratio);
        let period = TAU / (sdof.z1 * speed);
        let options = SimulationOptions {
            dt: period / STEPS as f64,
            damping_ratio: 0.0,
            unbalance_model: UnbalanceModel::None,
            ..SimulationOptions::default()
        };
        let inputs = Inputs {
            torque: TORQUE,
            speed,
            load_torque: TORQUE * 60.0 / 17.0,
            ..Inputs::default()
        };
        let dt = options.dt;
        let mut sim = Simulation::with_inputs(&spec, options, inputs).unwrap();
        if let Some(mut st) = carried.take() {
            st.inputs = Inputs {
                speed_rate: 0.0,
                ..inputs
            };
            st.gyro_speed = speed;
            st.time = 0.0;
            st.last_step = 0.0;
            sim.restore(st).unwrap();
        }
        let mesh = sim.mesh().unwrap().clone();
        let (mut samples, mut contact) = (vec![], 0.0);
        for k in 1..=(SETTLE + MEASURE) * STEPS {
            sim.advance_to(k as f64 * dt).unwrap();
            if k > SETTLE * STEPS {
                samples.push(mesh.deflection(&sim.state().q));
                // Equal steps: the mean of the per-step values is the window's.
                contact += sim.mesh_contact() / (MEASURE * STEPS) as f64;
            }
        }
        carried = Some(sim.state().clone());
        out.push(response(&samples, contact));
    }
    out
}

/// The same sweep of the reference, sampled at the same instants.
fn sweep_reference(j: f64, ratios: &[f64]) -> Vec<Response> {
    let sdof = Sdof::of(j, ZETA);
    let mut r = Reference {
        sdof,
        omega: 0.0,
        t: 0.0,
        x: sdof.f / sdof.k,
        v: 0.0,
        phi0: 0.0,
        state: ContactState::Drive,
        flank_time: 0.0,
    };
    let mut out = vec![];
    for &ratio in ratios {
        let speed = sdof.speed_for(ratio);
        // Continue at the driver angle reached (t restarts at 0).
        r.phi0 += r.omega * r.t;
        (r.omega, r.t) = (speed, 0.0);
        let period = TAU / (sdof.z1 * speed);
        let h = period / STEPS as f64;
        let mut samples = vec![];
        for k in 1..=(SETTLE + MEASURE) * STEPS {
            if k == SETTLE * STEPS + 1 {
                r.flank_time = 0.0;
            }
            // Ten reference steps per model step.
            for _ in 0..10 {
                r.step(h / 10.0);
            }
            if k > SETTLE * STEPS {
                samples.push(r.x);
            }
        }
        let contact = r.flank_time / (MEASURE as f64 * period);
        out.push(response(&samples, contact));
    }
    out
}

/// The index of the first point where the flanks part at some time (`mesh.contact` < 1;
/// summed time fractions round off, 1e-6 of a window is 1.6 ns).
fn first_apart(responses: &[Response]) -> Option<usize> {
    responses.iter().position(|r| r.contact < 1.0 - 1e-6)
}

#[test]
fn frequency_sweep_matches_the_single_dof_reference() {
    let j = 10e-6;
    let sdof = Sdof::of(j, ZETA);
    // The rig is a single DOF: its lowest elastic mode is the mesh mode √(k̄/m), lowered
    // 2.2e-4 by the elasticity of its stiff shafts and supports.
    let sim = Simulation::new(&rig(j, ZETA), SimulationOptions::default(), TORQUE, 1000.0).unwrap();
    let f_mesh_mode = sim.natural_frequencies()[0];
    let f_n = sdof.omega_n() / TAU;
    println!("mesh mode {f_mesh_mode:.3} Hz, single DOF {f_n:.3} Hz");
    assert!(
        (f_mesh_mode / f_n - 1.0).abs() < 3e-4,
        "{f_mesh_mode} vs {f_n}"
    );

    let ratios: Vec<f64> = (0..=24).map(|i| 0.7 + 0.025 * i as f64).collect();
    let down: Vec<f64> = ratios.iter().rev().copied().collect();
    let up = (sweep_model(j, &ratios), sweep_reference(j, &ratios));
    let mut dn = (sweep_model(j, &down), sweep_reference(j, &down));
    dn.0.reverse();
    dn.1.reverse();
    println!("ratio  up: ptp model / reference, mesh.contact   down: the same");
    let mut worst: f64 = 0.0;
    for (i, &ratio) in ratios.iter().enumerate() {
        let (u, d) = ((up.0[i], up.1[i]), (dn.0[i], dn.1[i]));
        println!(
            "{ratio:.3}  {:.4e} / {:.4e} {:+.4}/{:+.4}   {:.4e} / {:.4e} {:+.4}/{:+.4}",
            u.0.ptp, u.1.ptp, u.0.contact, u.1.contact, d.0.ptp, d.1.ptp, d.0.contact, d.1.contact
        );
        for (m, r) in [u, d] {
            let dev = m.ptp / r.ptp - 1.0;
            worst = worst.max(dev.abs());
            assert!(dev.abs() < 4e-3, "{ratio}: ptp {:e} vs {:e}", m.ptp, r.ptp);
            assert!(
                (m.contact - r.contact).abs() < 2e-3,
                "{ratio}: contact {m:?} vs {r:?}"
            );
            assert!(
                (m.min - r.min).abs() < 5e-3 * r.ptp,
                "{ratio}: min {m:?} vs {r:?}"
            );
        }
    }
    println!("worst peak-to-peak deviation {worst:.2e}");
    // Contact loss sets in at the same point of the up-sweep, and the down-sweep stays on
    // the separated branch to the same point: the jump and its hysteresis.
    let onset = (first_apart(&up.0), first_apart(&up.1));
    assert_eq!(onset.0, onset.1);
    let last_down = first_apart;
    assert_eq!(last_down(&dn.0), last_down(&dn.1));
    let (on, off) = (onset.0.unwrap(), last_down(&dn.0).unwrap());
    println!(
        "up-sweep: contact loss from {}, down-sweep: to {}",
        ratios[on], ratios[off]
    );
    assert!(off + 4 <= on, "a hysteresis band of several points");
    // On the band the two branches differ by more than a factor 2.
    for ((ratio, d), u) in ratios.iter().zip(&dn.0).zip(&up.0).take(on).skip(off) {
        assert!(d.ptp > 2.0 * u.ptp, "{ratio}");
    }
}

#[test]
fn free_rattle_does_no_work_apart_and_keeps_its_closed_form_period() {
    // No torque, no damping, constant stiffness: the teeth fly across the backlash at the
    // speed v0 with no force on them, bounce off a flank in half a period of the mesh
    // spring (π/ω_n, whatever the speed: the spring is linear from the contact point),
    // and fly back: drive-flank impacts every 2 j / v0 + 2π/ω_n, and the flight speed
    // stays v0 (no work apart, none lost in the bounces).
    let j = 10e-6;
    let sdof = Sdof::of(j, 0.0);
    let half = PI / sdof.omega_n();
    let h = 2.0 * half / 400.0;
    let options = SimulationOptions {
        dt: h,
        damping_ratio: 0.0,
        unbalance_model: UnbalanceModel::None,
        ..SimulationOptions::default()
    };
    let spec = rig_with(j, 0.0, 0.0);
    let mut sim = Simulation::new(&spec, options, 0.0, 300.0).unwrap();
    assert_eq!(sim.contact_state(), ContactState::Separated);
    // Shaft 1 (nodes 1-3) turns backward at w: the teeth close toward the back flanks.
    let mesh = sim.mesh().unwrap().clone();
    let mut st = sim.state().clone();
    let w = -0.02;
    for node in 1..=3 {
        st.qd[6 * (node - 1) + 3] = w;
    }
    let v0 = mesh.deflection(&st.qd).abs();
    sim.restore(st).unwrap();
    let flight = j / v0;
    let cycle = 2.0 * flight + 2.0 * half;
    println!("v0 {v0:e} m/s, flight {flight:e} s, contact {half:e} s, cycle {cycle:e} s");
    // Per flight: its first and last separated samples (t, δ); per impact its time.
    let (mut impacts, mut flights) = (vec![], vec![]);
    let mut flight: Option<((f64, f64), (f64, f64))> = None;
    let mut last = (0.0, 0.0, 0.0, sim.contact_state());
    for k in 1..=(6.5 * cycle / h) as usize {
        sim.advance_to(k as f64 * h).unwrap();
        let st = sim.state();
        let (d, v, state) = (
            mesh.deflection(&st.q),
            mesh.deflection(&st.qd),
            sim.contact_state(),
        );
        if state == ContactState::Separated && last.3 == ContactState::Separated {
            let start = flight.map_or((last.0, last.1), |f| f.0);
            flight = Some((start, (st.time, d)));
        } else if let Some(f) = flight.take() {
            flights.push(f);
        }
        // Entering the drive flank from a separated step: δ is linear in t before the
        // impact, so the impact time is the last separated sample's extrapolation to 0.
        if state == ContactState::Drive && last.3 == ContactState::Separated {
            impacts.push(last.0 - last.1 / last.2);
        }
        last = (st.time, d, v, state);
    }
    // The mean speed of each flight; the stiff rig's other modes, undamped here, ring
    // after each bounce and add a small oscillation to δ̇ that the mean averages out.
    let speeds: Vec<f64> = flights
        .iter()
        .map(|&((t0, d0), (t1, d1))| ((d1 - d0) / (t1 - t0)).abs())
        .collect();
    let worst_speed = speeds
        .iter()
        .map(|s| (s / v0 - 1.0).abs())
        .fold(0.0, f64::max);
    let periods: Vec<f64> = impacts.windows(2).map(|w| w[1] - w[0]).collect();
    println!("flight speeds / v0 − 1 worst {worst_speed:.2e}, impacts every {periods:?} s");
    assert!(speeds.len() >= 10 && periods.len() >= 5, "{impacts:?}");
    assert!(worst_speed < 1e-5, "{worst_speed:e}");
    for p in &periods {
        assert!((p / cycle - 1.0).abs() < 5e-5, "{p} vs {cycle}");
    }
}

#[test]
fn a_crossing_inside_a_step_is_seen() {
    let b = Backlash { clearance: 1e-5 };
    // δ = 1e-6 − 5e-6 t (1 − t) on [0, 1] (the Hermite cubic of these ends is this
    // quadratic): positive at both ends, below 0 for t(1 − t) > 0.2, from t = (1 − √0.2)/2.
    let dip = b.first_crossing(ContactState::Drive, (1e-6, -5e-6), (1e-6, 5e-6), 1.0);
    let (t, next) = dip.expect("the dip below 0 is a crossing");
    assert_eq!(next, ContactState::Separated);
    assert!((t - (1.0 - 0.2f64.sqrt()) / 2.0).abs() < 1e-15, "{t}");
    // δ = 1e-6 (1 − 2t)² touches 0 at t = 1/2 without changing sign: no crossing.
    let touch = b.first_crossing(ContactState::Drive, (1e-6, -4e-6), (1e-6, 4e-6), 1.0);
    assert_eq!(touch, None);
    // Apart, falling through −j: the back flank; rising through 0: the drive flank.
    let fall = b.first_crossing(ContactState::Separated, (0.0, -3e-5), (-3e-5, -3e-5), 1.0);
    let (t, next) = fall.unwrap();
    assert_eq!(next, ContactState::Back);
    assert!((t - 1.0 / 3.0).abs() < 1e-15, "{t}");
    let rise = b.first_crossing(ContactState::Separated, (-1e-5, 2e-5), (1e-5, 2e-5), 1.0);
    assert_eq!(rise, Some((0.5, ContactState::Drive)));
    // The back flank left upward through −j.
    let leave = b.first_crossing(ContactState::Back, (-2e-5, 2e-5), (0.0, 2e-5), 1.0);
    assert_eq!(leave.map(|(_, s)| s), Some(ContactState::Separated));
}

/// The paper's case at a light load with backlash: the drive torque of 5 N·m and its
/// eccentric masses at 3,000 rpm make the teeth part (docs/model.md#backlash-and-contact-loss).
fn light_load(options: SimulationOptions) -> Vec<(f64, f64, f64)> {
    let mut spec = RotorSpec::paper();
    spec.gear_pair.as_mut().unwrap().backlash = 20e-6;
    let mut sim = Simulation::new(&spec, options, 5.0, 3000.0 * PI / 30.0).unwrap();
    (1..=400)
        .map(|k| {
            sim.advance_to(k as f64 * 2.5e-4).unwrap();
            let o = sim.outputs();
            (o.time, o.mesh_force, sim.mesh_contact())
        })
        .collect()
}

#[test]
fn light_load_paper_case_parts_the_teeth_on_every_solver_path() {
    let fast = light_load(SimulationOptions::default());
    let contact: Vec<f64> = fast.iter().map(|x| x.2).collect();
    let min = contact.iter().copied().fold(f64::MAX, f64::min);
    println!("mesh.contact min {min}");
    // The teeth part, and whole communication steps pass on the back flanks.
    assert!(
        min == -1.0 && contact.iter().any(|&c| c > 0.0 && c < 1.0),
        "{contact:?}"
    );
    for (name, options) in [
        (
            "dense reference",
            SimulationOptions {
                solver: SolverKind::DenseReference,
                ..SimulationOptions::default()
            },
        ),
        (
            "reduction 40",
            SimulationOptions {
                reduction: 40,
                ..SimulationOptions::default()
            },
        ),
    ] {
        let other = light_load(options);
        let (mut df, mut dc) = (0.0f64, 0.0f64);
        for (a, b) in fast.iter().zip(&other) {
            df = df.max((a.1 - b.1).abs());
            dc = dc.max((a.2 - b.2).abs());
        }
        let mean = |v: &[(f64, f64, f64)]| v.iter().map(|x| x.2).sum::<f64>() / v.len() as f64;
        let fmax = |v: &[(f64, f64, f64)]| v.iter().map(|x| x.1.abs()).fold(0.0, f64::max);
        let (mc, mf) = (mean(&fast), fmax(&fast));
        let (oc, of) = (mean(&other), fmax(&other));
        println!(
            "{name}: |ΔF| {df:e} N, |Δ contact| {dc:e}, mean contact {mc} vs {oc}, max F {mf} vs {of}"
        );
        if name == "dense reference" {
            // The same equations solved by dense LU every step: equal to rounding.
            assert!(df < 1e-9 * mf && dc < 1e-9, "{df:e} {dc:e}");
        } else {
            // 40 modes and the static correction: a different discretization, whose
            // impacts shift by a little, so compare what a window shows.
            assert!(
                (mc - oc).abs() < 1e-3 && (mf / of - 1.0).abs() < 1e-3,
                "{mc} {oc} {mf} {of}"
            );
        }
    }
}

// ---- Through the FMU -------------------------------------------------------------------

use crate::support::*;

/// The light-load case through the C ABI: `mesh.backlash` 20 µm, 5 N·m, 3,000 rpm.
fn light_fmu() -> Fmu {
    let f = new_fmu();
    for (vr, x) in [
        (VR_MESH_BACKLASH, 20e-6),
        (VR_INPUT_TORQUE, 5.0),
        (VR_INPUT_SPEED, 3000.0),
    ] {
        assert_eq!(f.set(vr, x), fmi2OK);
    }
    f.init();
    f
}

/// `mesh.contact` and `mesh.force` through the FMU equal the library's for the same rotor
/// (the paper's, built by the FMU's parameters, with its low-load stiffness at 5 N·m),
/// bit for bit; a state saved while the teeth are apart or on the back flanks, serialized
/// and restored into a fresh instance, continues bit for bit (the contact state is part
/// of the state: restored as the drive flanks, the next steps would differ).
#[test]
fn fmu_contact_equals_the_library_and_survives_a_state_round_trip() {
    let f = light_fmu();
    let mut spec = RotorSpec::paper();
    let pair = spec.gear_pair.as_mut().unwrap();
    pair.backlash = 20e-6;
    pair.nominal_torque = 5.0;
    let mut sim =
        Simulation::new(&spec, SimulationOptions::default(), 5.0, 3000.0 * PI / 30.0).unwrap();
    let h = 2.5e-4;
    let (mut k, mut apart) = (0, 0);
    while k < 200 || sim.contact_state() == ContactState::Drive {
        let t = k as f64 * h;
        assert_eq!(f.step(t, h), fmi2OK, "{}", f.sink.dump());
        sim.advance_to(t + h).unwrap();
        let v = f.get(&[VR_MESH_CONTACT, VR_MESH_FORCE]).unwrap();
        assert_eq!(v[0], sim.mesh_contact(), "t = {t}");
        assert_eq!(v[1], sim.outputs().mesh_force, "t = {t}");
        apart += usize::from(v[0] < 1.0);
        k += 1;
    }
    assert!(apart > 20, "{apart} of {k} steps with contact loss");
    let saved = f.get_state();
    let bytes = f.serialize(saved);
    f.free_state(saved);
    let t0 = k as f64 * h;
    let continued = run_light(&f, t0, h);
    let g = light_fmu();
    let restored = g.deserialize(&bytes).unwrap();
    assert_eq!(
        unsafe { (api().fmi2SetFMUstate)(g.c, restored) },
        fmi2OK,
        "{}",
        g.sink.dump()
    );
    g.free_state(restored);
    assert_eq!(run_light(&g, t0, h), continued);
}

/// 100 steps of h at 5 N·m: every output's bits after each.
fn run_light(f: &Fmu, t0: f64, h: f64) -> Vec<Vec<u64>> {
    let outs = outputs();
    (0..100)
        .map(|i| {
            assert_eq!(f.step(t0 + i as f64 * h, h), fmi2OK, "{}", f.sink.dump());
            f.get(&outs).unwrap().iter().map(|x| x.to_bits()).collect()
        })
        .collect()
}
