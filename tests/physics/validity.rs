//! The validity checks of the start (docs/model.md#validity-warnings) against beam theory:
//! the static centre-distance growth at the mesh of two equal shafts simply supported on
//! elastic bearings, each loaded at mid-span by the radial component of the tooth force.

use std::f64::consts::PI;

use helical_gear_rotor::RotorSpec;
use helical_gear_rotor::simulation::{SMALL_ANGLE, Simulation, SimulationOptions};
use helical_gear_rotor::spec::StageParams;

/// Δa = 2 F_r [L³/(48 EI) + L/(4 κ G A) + 1/(2 k_yy)]: Euler–Bernoulli bending, Timoshenko
/// shear (κ = 6(1 + ν)/(7 + 6ν), solid circle) and the two bearings' compliance. F_r =
/// (T / r_b1) sin α_wt is the radial (centre-line) part of the line-of-action force; the
/// helix's axial force puts a moment at mid-span, which bends the shaft antisymmetrically
/// and does not move the gear.
fn beam_growth(p: &StageParams, torque: f64, base_radius: f64, alpha_wt: f64) -> f64 {
    let m = &p.material;
    let (l, r) = (p.shaft_length, p.shaft_radius);
    let area = PI * r * r;
    let inertia = PI * r.powi(4) / 4.0;
    let kappa = 6.0 * (1.0 + m.nu) / (7.0 + 6.0 * m.nu);
    let f_r = torque / base_radius * alpha_wt.sin();
    let compliance = l.powi(3) / (48.0 * m.youngs_modulus * inertia)
        + l / (4.0 * kappa * m.shear_modulus() * area)
        + 1.0 / (2.0 * p.bearing.kyy);
    2.0 * f_r * compliance
}

fn case(radius: f64) -> (Simulation, StageParams) {
    let p = StageParams {
        shaft_radius: radius,
        ..StageParams::paper()
    };
    let sim = Simulation::new(
        &RotorSpec::from_stage(&p),
        SimulationOptions::default(),
        126.0,
        0.0,
    )
    .unwrap();
    (sim, p)
}

#[test]
fn paper_case_gears_separate_by_beam_theory() {
    let (mut sim, p) = case(0.015);
    let g = &sim.mesh().unwrap().geometry;
    let (rb1, alpha) = (g.base_radius[0], g.working_pressure_angle);
    let (growth, depth) = sim.validity().centre_distance.unwrap();
    let expected = beam_growth(&p, 126.0, rb1, alpha);
    eprintln!(
        "paper case: Δa = {:.4} mm (beam theory {:.4} mm), working depth {:.4} mm, \
         rotation {:.4} rad at node {}",
        growth * 1e3,
        expected * 1e3,
        depth * 1e3,
        sim.validity().rotation.0,
        sim.validity().rotation.1
    );
    assert!(
        (growth / expected - 1.0).abs() < 1e-9,
        "{growth} vs {expected}"
    );
    // No profile shift: the working depth is 2 h_a* m_n.
    assert!((depth - 2.0 * 1.0 * 3e-3).abs() < 1e-12);
    let warnings = sim.take_warnings();
    assert_eq!(warnings.len(), 2, "{warnings:?}");
    assert!(
        warnings[0].contains(&format!("{:.3} mm", growth * 1e3)),
        "{warnings:?}"
    );
    assert!(warnings[1].contains("small-angle"), "{warnings:?}");
    assert!(sim.validity().rotation.0.abs() > SMALL_ANGLE);
    assert!(sim.take_warnings().is_empty(), "each warning is given once");
}

#[test]
fn thick_shafts_pass_both_checks() {
    let (mut sim, p) = case(0.03);
    let g = &sim.mesh().unwrap().geometry;
    let (rb1, alpha) = (g.base_radius[0], g.working_pressure_angle);
    let (growth, depth) = sim.validity().centre_distance.unwrap();
    let expected = beam_growth(&p, 126.0, rb1, alpha);
    let (theta, node) = sim.validity().rotation;
    eprintln!(
        "r = 30 mm: Δa = {:.4} mm (beam theory {:.4} mm) against {:.4} mm; rotation {theta:.4} \
         rad at node {node}",
        growth * 1e3,
        expected * 1e3,
        depth * 1e3
    );
    assert!(
        (growth / expected - 1.0).abs() < 1e-9,
        "{growth} vs {expected}"
    );
    assert!(growth < depth && theta.abs() < SMALL_ANGLE);
    assert!(sim.take_warnings().is_empty());
}
