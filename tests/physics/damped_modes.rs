//! Damped complex modes (`Simulation::damped_modes`, docs/model.md#damped-modes):
//! frequencies, damping ratios and log decrements of the coupled system.
//!
//! References: Rayleigh's closed form ζ_i = α/(2ω_i) + βω_i/2 on a proportionally damped
//! shaft (its damped frequencies ω_i √(1 − ζ_i²)); a second eigen-method — the first-order
//! form [0 I; −M⁻¹K −M⁻¹D] solved directly — where the damping is not proportional (the
//! paper case at 10,000 rpm: mesh and bearing damping, gyroscopic terms); and the log
//! decrement 2πζ/√(1 − ζ²) against the successive peaks of a mode's free decay in the time
//! simulation.

use std::f64::consts::PI;

use faer::prelude::Solve;
use faer::{Mat, c64};
use helical_gear_rotor::RotorSpec;
use helical_gear_rotor::analysis::modal::log_decrement;
use helical_gear_rotor::gear::eccentric_mass::UnbalanceModel;
use helical_gear_rotor::simulation::{Inputs, Simulation, SimulationOptions};
use helical_gear_rotor::spec::{BearingSpec, Material, ShaftSpec};

/// One 0.8 m, r = 20 mm steel shaft of 8 elements on undamped end supports (lateral 1e7,
/// axial 1e8 N/m, torsional 1e4 N·m/rad to ground): no gear, no discrete damping, so its
/// damping is Rayleigh's alone.
fn shaft() -> RotorSpec {
    let support = |node| BearingSpec {
        node,
        kyy: 1e7,
        kzz: 1e7,
        kxx: 1e8,
        ktt: 1e4,
        ..BearingSpec::default()
    };
    RotorSpec {
        shafts: vec![ShaftSpec::uniform(Material::paper_steel(), 0.8, 0.02, 8)],
        disks: vec![],
        bearings: vec![support(1), support(9)],
        axial_stops: vec![],
        load_coupling: None,
        drive_node: 1,
        gear_pair: None,
        unbalances: vec![],
        drive: Default::default(),
    }
}

#[test]
fn proportional_damping_follows_rayleighs_closed_form() {
    let sim = Simulation::new(&shaft(), SimulationOptions::default(), 0.0, 0.0).unwrap();
    let r = sim.rayleigh();
    let undamped = sim.natural_frequencies();
    let modes = sim.damped_modes(0.0).unwrap();
    assert_eq!(modes.len(), undamped.len());
    let mut worst: f64 = 0.0;
    for (m, &f) in modes.iter().zip(undamped) {
        let w = 2.0 * PI * f;
        let zeta = r.alpha_mass / (2.0 * w) + r.alpha_stiffness * w / 2.0;
        if zeta >= 1.0 {
            continue;
        }
        let fd = f * (1.0 - zeta * zeta).sqrt();
        worst = worst
            .max((m.damping_ratio / zeta - 1.0).abs())
            .max((m.frequency_hz / fd - 1.0).abs());
        assert!(
            (m.damping_ratio / zeta - 1.0).abs() < 1e-8,
            "{f} Hz: ζ {} vs {zeta}",
            m.damping_ratio
        );
        assert!(
            (m.frequency_hz / fd - 1.0).abs() < 1e-9,
            "{} vs {fd}",
            m.frequency_hz
        );
        assert!(
            (m.log_decrement() - 2.0 * PI * zeta / (1.0 - zeta * zeta).sqrt()).abs()
                < 1e-8 * m.log_decrement()
        );
    }
    println!(
        "Rayleigh α {:e}, β {:e}; worst {worst:e}",
        r.alpha_mass, r.alpha_stiffness
    );
    // The band's ends have the ratio asked for (2 %).
    let low = &modes[0];
    assert!(
        (low.damping_ratio - 0.02).abs() < 1e-8,
        "{}",
        low.damping_ratio
    );
}

/// K = K_s + k̄_n v vᵀ and D = α M + β K_s + C_b + c_n v vᵀ + Ω G, formed here from the
/// model's matrices.
fn system(sim: &Simulation, speed: f64) -> (Mat<f64>, Mat<f64>) {
    let model = sim.model();
    let n = model.dof_count();
    let r = sim.rayleigh();
    let mesh = model.mesh.as_ref().unwrap();
    let k = &model.stiffness + mesh.global_matrix(n, mesh.mean_normal_stiffness());
    let d = &model.mass * faer::Scale(r.alpha_mass)
        + &model.stiffness * faer::Scale(r.alpha_stiffness)
        + &model.damping
        + mesh.global_matrix(n, mesh.damping)
        + &model.gyroscopic * faer::Scale(speed);
    (k, d)
}

/// ‖(s²M + sD + K) φ‖ / (|s|²‖Mφ‖ + |s|‖Dφ‖ + ‖Kφ‖): the backward error of an eigenpair
/// of the quadratic problem, whatever method found it.
fn residual(m: &Mat<f64>, d: &Mat<f64>, k: &Mat<f64>, s: c64, phi: &[c64]) -> f64 {
    let times = |a: &Mat<f64>| -> Vec<c64> {
        (0..phi.len())
            .map(|i| (0..phi.len()).fold(c64::new(0.0, 0.0), |acc, j| acc + phi[j] * a[(i, j)]))
            .collect()
    };
    let (mp, dp, kp) = (times(m), times(d), times(k));
    let norm = |v: &[c64]| v.iter().map(|x| x.norm_sqr()).sum::<f64>().sqrt();
    let r: Vec<c64> = (0..phi.len())
        .map(|i| s * s * mp[i] + s * dp[i] + kp[i])
        .collect();
    norm(&r) / (s.norm_sqr() * norm(&mp) + s.norm() * norm(&dp) + norm(&kp))
}

/// The eigenvalues of the first-order form of M q̈ + D q̇ + K q = 0 solved directly
/// ([0 I; −M⁻¹K −M⁻¹D], no modal basis): (frequency [Hz], ζ) of the roots with
/// Im s > 0, ascending. Its entries reach ω_max² (the stiffest element's modes, ≈ 1e12
/// rad²/s² here), so a root of the lowest modes carries an error of ≈ ε ω_max² / ω.
fn first_order_roots(sim: &Simulation, speed: f64) -> Vec<(f64, f64)> {
    let model = sim.model();
    let n = model.dof_count();
    let (k, d) = system(sim, speed);
    let lu = model.mass.partial_piv_lu();
    let (mk, md) = (lu.solve(&k), lu.solve(&d));
    let a = Mat::from_fn(2 * n, 2 * n, |i, j| match (i < n, j < n) {
        (true, true) => 0.0,
        (true, false) => f64::from(u8::from(j - n == i)),
        (false, true) => -mk[(i - n, j)],
        (false, false) => -md[(i - n, j - n)],
    });
    let s: Vec<c64> = a.eigenvalues().unwrap();
    let mut roots: Vec<(f64, f64)> = s
        .iter()
        .filter(|s| s.im > 0.0)
        .map(|s| (s.im / (2.0 * PI), -s.re / s.norm()))
        .collect();
    roots.sort_by(|a, b| a.0.total_cmp(&b.0));
    roots
}

#[test]
fn non_proportional_damping_agrees_with_the_first_order_form() {
    let options = SimulationOptions {
        unbalance_model: UnbalanceModel::None,
        ..SimulationOptions::default()
    };
    let speed = 10_000.0 * PI / 30.0;
    let sim = Simulation::new(&RotorSpec::paper(), options, 126.0, speed).unwrap();
    let modes = sim.damped_modes(speed).unwrap();
    let roots = first_order_roots(&sim, speed);
    println!("mode  f [Hz]   ζ   log dec   kind whirl");
    let (mut df, mut dz) = (0.0f64, 0.0f64);
    for (i, m) in modes.iter().take(20).enumerate() {
        let (f, z) = roots[i];
        println!(
            "{:>3}  {:10.4}  {:.5}  {:.5}  {:?} {:?}",
            i + 1,
            m.frequency_hz,
            m.damping_ratio,
            m.log_decrement(),
            m.kind,
            m.whirl
        );
        df = df.max((m.frequency_hz / f - 1.0).abs());
        dz = dz.max((m.damping_ratio - z).abs());
    }
    println!("first-order form: worst frequency {df:e}, damping ratio {dz:e}");
    assert!(df < 5e-5 && dz < 2e-5, "{df:e} {dz:e}");
    // Each pair solves the quadratic problem: its backward error, 3.3e-10 at worst among
    // the first 20 (1e-11 or less would be rounding alone; the library's shapes come
    // through the undamped modal basis).
    let (k, d) = system(&sim, speed);
    let worst = modes
        .iter()
        .take(20)
        .map(|m| {
            let im = 2.0 * PI * m.frequency_hz;
            let z = m.damping_ratio;
            let s = c64::new(-z * im / (1.0 - z * z).sqrt(), im);
            residual(&sim.model().mass, &d, &k, s, &m.shape)
        })
        .fold(0.0, f64::max);
    println!("backward error of the library's pairs: worst {worst:e}");
    assert!(worst < 1e-9, "{worst:e}");
    // Not proportional: the mesh and bearing damping and Ω G make the ratios leave
    // Rayleigh's curve (by more than a tenth of it somewhere among the first 20).
    let r = sim.rayleigh();
    let off = modes.iter().take(20).any(|m| {
        let w = 2.0 * PI * m.frequency_hz;
        let rayleigh = r.alpha_mass / (2.0 * w) + r.alpha_stiffness * w / 2.0;
        (m.damping_ratio / rayleigh - 1.0).abs() > 0.1
    });
    assert!(off, "the paper case's damping is not proportional");
}

#[test]
fn log_decrement_is_the_free_decay_of_the_mode() {
    // The lowest lateral mode of the shaft, started on its own (q = Re φ, q̇ = Re sφ,
    // q̈ = Re s²φ) in the time simulation: its successive peaks fall by e^δ.
    let options = SimulationOptions {
        damping_ratio: 0.05,
        ..SimulationOptions::default()
    };
    let spec = shaft();
    let probe = Simulation::new(&spec, options.clone(), 0.0, 0.0).unwrap();
    let mode = probe.damped_modes(0.0).unwrap()[0].clone();
    let w = 2.0 * PI * mode.frequency_hz;
    let zeta = mode.damping_ratio;
    let s = c64::new(-zeta * w / (1.0 - zeta * zeta).sqrt(), w);
    let period = 1.0 / mode.frequency_hz;
    let dt = period / 400.0;
    let mut sim = Simulation::with_inputs(
        &spec,
        SimulationOptions { dt, ..options },
        Inputs::default(),
    )
    .unwrap();
    let (i_max, _) = mode
        .shape
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.norm().total_cmp(&b.1.norm()))
        .unwrap();
    let scale = c64::new(1e-4, 0.0) / mode.shape[i_max];
    let mut st = sim.state().clone();
    for (i, phi) in mode.shape.iter().enumerate() {
        let p = *phi * scale;
        st.q[i] = p.re;
        st.qd[i] = (s * p).re;
        st.qdd[i] = (s * s * p).re;
    }
    sim.restore(st).unwrap();
    let samples: Vec<f64> = (1..=(8.0 * period / dt) as usize)
        .map(|k| {
            sim.advance_to(k as f64 * dt).unwrap();
            sim.state().q[i_max]
        })
        .collect();
    let peaks: Vec<f64> = samples
        .windows(3)
        .filter(|w| w[1] > w[0] && w[1] >= w[2])
        .map(|w| w[1])
        .collect();
    let measured: Vec<f64> = peaks.windows(2).map(|p| (p[0] / p[1]).ln()).collect();
    let delta = log_decrement(zeta);
    println!("ζ {zeta:.5}, δ {delta:.6}, measured {measured:?}");
    assert!(measured.len() >= 5);
    for m in &measured {
        // Peaks sampled 400 times a period (each off by at most (π/400)²/2 = 3e-5 of
        // itself) and Newmark's own error at ωΔt = 2π/400: 4.5e-5 seen.
        assert!((m / delta - 1.0).abs() < 1e-4, "{m} vs {delta}");
    }
}

/// API 684's formulas by hand (SP6.8.2.1, SP6.8.2.10): AF = 5 needs 17 (1 − 1/3.5) =
/// 12.142857 % below the range and 22.142857 % above; AF = 30 is capped at 16 and 26 %;
/// AF = 2 needs none; inside the range AF ≥ 2.5 fails. AF = 1/(2ζ) against the half-power
/// bandwidth of a single-DOF response 1/√((1 − r²)² + (2ζr)²), found here by bisection.
#[test]
fn api684_margins_by_hand() {
    use helical_gear_rotor::analysis::api684::{
        Position, amplification_factor, required_margin, separation,
    };
    let close = |a: Option<f64>, b: f64| (a.unwrap() - b).abs() < 1e-12;
    assert!(close(
        required_margin(5.0, Position::Below),
        17.0 * (1.0 - 1.0 / 3.5)
    ));
    assert!(close(
        required_margin(5.0, Position::Above),
        10.0 + 17.0 * (1.0 - 1.0 / 3.5)
    ));
    assert!((17.0f64 * (1.0 - 1.0 / 3.5) - 12.142857142857142).abs() < 1e-12);
    assert!(close(required_margin(30.0, Position::Below), 16.0));
    assert!(close(required_margin(30.0, Position::Above), 26.0));
    assert_eq!(required_margin(2.0, Position::Below), None);
    // 8,000 rpm below a 10,000–11,000 rpm range: 25 % ≥ 12.14 % passes; 9,000: 11.1 % fails.
    let s = separation(8000.0, 5.0, (10_000.0, 11_000.0));
    assert!(s.pass && s.position == Position::Below && (s.margin - 25.0).abs() < 1e-12);
    assert!(!separation(9000.0, 5.0, (10_000.0, 11_000.0)).pass);
    // 13,500 rpm above: (13,500 − 11,000)/11,000 = 22.73 % ≥ 22.14 % passes.
    let s = separation(13_500.0, 5.0, (10_000.0, 11_000.0));
    assert!(s.pass && (s.margin - 2500.0 / 110.0).abs() < 1e-12);
    assert!(!separation(10_500.0, 5.0, (10_000.0, 11_000.0)).pass);
    assert!(separation(10_500.0, 2.0, (10_000.0, 11_000.0)).pass);
    for zeta in [0.005, 0.02, 0.05] {
        let amp = |r: f64| 1.0 / ((1.0 - r * r).powi(2) + (2.0 * zeta * r).powi(2)).sqrt();
        let peak_r = (1.0 - 2.0 * zeta * zeta).sqrt();
        let half = amp(peak_r) / 2f64.sqrt();
        let bisect = |mut lo: f64, mut hi: f64| {
            for _ in 0..200 {
                let mid = 0.5 * (lo + hi);
                if (amp(mid) > half) == (amp(lo) > half) {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            0.5 * (lo + hi)
        };
        let (r1, r2) = (bisect(0.5, peak_r), bisect(peak_r, 1.5));
        let af = peak_r / (r2 - r1);
        // Half-power AF = 1/(2ζ) (1 + O(ζ²)): 2.0ζ² off here (5.0e-3 at ζ = 0.05).
        assert!(
            (amplification_factor(zeta) / af - 1.0).abs() < 3.0 * zeta * zeta,
            "{zeta}: {af} vs {}",
            amplification_factor(zeta)
        );
    }
}
