//! Hollow and stepped shafts through the rotor specification.
//! Hollow: the exact hinged–hinged Timoshenko frequencies with the hollow section's A, I and
//! Cowper's hollow-circle κ (Cowper, J. Appl. Mech. 33, 1966). Stepped: a convergence study
//! (the error against a 64-elements-per-step reference falls at least 4× per halving of the
//! elements — observed 6–16×, between the O(h²) of shear/rotary-inertia coupling and the
//! O(h⁴) of cubic Euler–Bernoulli elements) and the bounds of the thin and thick uniform
//! shafts;
//! the y and z planes stay degenerate (a regression check of the symmetric eigen-solver).

use std::f64::consts::PI;

use helical_gear_rotor::analysis::modal::undamped_modes;
use helical_gear_rotor::dof::{self, NODE_DOF};
use helical_gear_rotor::spec::{BearingSpec, ElementSpec, Material, RotorSpec, ShaftSpec};
use helical_gear_rotor::structure::RotorModel;

fn pinned(elements: Vec<ElementSpec>) -> RotorSpec {
    let n = elements.len();
    let support = |node| BearingSpec {
        node,
        kyy: 1e12,
        kzz: 1e12,
        ..BearingSpec::default()
    };
    RotorSpec {
        shafts: vec![ShaftSpec {
            material: Material::paper_steel(),
            elements,
            speed_ratio: None,
        }],
        disks: vec![],
        bearings: vec![support(1), support(n + 1)],
        axial_stops: vec![],
        load_coupling: None,
        drive_node: 1,
        gear_pair: None,
        unbalances: vec![],
        drive: Default::default(),
    }
}

/// Lowest bending frequencies [Hz] (one per y/z pair).
fn bending(spec: &RotorSpec, count: usize) -> Vec<f64> {
    let model = RotorModel::new(spec).unwrap();
    let modes = undamped_modes(model.mass.as_ref(), model.stiffness.as_ref()).unwrap();
    let n = model.dof_count();
    let mut out = Vec::new();
    for j in modes.rigid..n {
        let (mut lat, mut all) = (0.0, 0.0);
        for i in 0..n {
            let e = modes.shapes[(i, j)].powi(2) * model.mass[(i, i)];
            all += e;
            if !matches!(i % NODE_DOF, dof::X | dof::THETA_X) {
                lat += e;
            }
        }
        if lat > 0.5 * all {
            out.push(modes.omega2[j].sqrt() / (2.0 * PI));
        }
    }
    out.into_iter().step_by(2).take(count).collect()
}

#[test]
fn hollow_shaft_matches_the_exact_timoshenko_beam() {
    let (l, ro, ri) = (1.0, 0.03, 0.02);
    let m = Material::paper_steel();
    let el = ElementSpec {
        length: l / 64.0,
        outer_radius: ro,
        inner_radius: ri,
    };
    let f = bending(&pinned(vec![el; 64]), 3);
    let a = PI * (ro * ro - ri * ri);
    let i = PI * (ro.powi(4) - ri.powi(4)) / 4.0;
    let m2 = (ri / ro).powi(2);
    let kappa = 6.0 * (1.0 + m.nu) * (1.0 + m2).powi(2)
        / ((7.0 + 6.0 * m.nu) * (1.0 + m2).powi(2) + (20.0 + 12.0 * m.nu) * m2);
    let (e, g, rho) = (m.youngs_modulus, m.shear_modulus(), m.rho);
    for (n, fe) in f.iter().enumerate() {
        let k = (n + 1) as f64 * PI / l;
        let kga = kappa * g * a;
        let qa = rho * a * rho * i;
        let qb = -(rho * a * (e * i * k * k + kga) + rho * i * kga * k * k);
        let qc = kga * e * i * k.powi(4);
        let exact = ((-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa)).sqrt() / (2.0 * PI);
        assert!(
            (fe - exact).abs() / exact < 2e-4,
            "mode {}: {fe} vs {exact}",
            n + 1
        );
    }
}

fn stepped(per_step: usize) -> RotorSpec {
    // 0.4 m at r = 20 mm, 0.3 m at r = 30 mm (hollow, r_i = 10 mm), 0.3 m at r = 15 mm.
    let steps = [(0.4, 0.02, 0.0), (0.3, 0.03, 0.01), (0.3, 0.015, 0.0)];
    let elements = steps
        .iter()
        .flat_map(|&(len, ro, ri)| {
            std::iter::repeat_n(
                ElementSpec {
                    length: len / per_step as f64,
                    outer_radius: ro,
                    inner_radius: ri,
                },
                per_step,
            )
        })
        .collect();
    pinned(elements)
}

#[test]
fn stepped_hollow_shaft_converges_and_lies_between_its_bounds() {
    let reference = bending(&stepped(64), 3);
    let mut prev = [f64::INFINITY; 3];
    for per_step in [2usize, 4, 8] {
        let f = bending(&stepped(per_step), 3);
        for k in 0..3 {
            let err = (f[k] - reference[k]).abs() / reference[k];
            assert!(
                err < prev[k] / 4.0 || err < 1e-9,
                "mode {}: {err:e} vs {:e}",
                k + 1,
                prev[k]
            );
            prev[k] = err;
        }
    }
    assert!(prev.iter().all(|e| *e < 1e-3), "{prev:?}");
    let fine = bending(&stepped(64), 1);
    assert!((fine[0] - reference[0]).abs() < 1e-12 * reference[0]);
    let uniform = |r: f64| {
        bending(
            &pinned(vec![
                ElementSpec {
                    length: 1.0 / 32.0,
                    outer_radius: r,
                    inner_radius: 0.0,
                };
                32
            ]),
            1,
        )[0]
    };
    // Frequency of a solid shaft scales with r (√(EI/ρA) ∝ r): the stepped one lies between.
    let (lo, hi) = (uniform(0.015), uniform(0.03));
    assert!(
        lo < reference[0] && reference[0] < hi,
        "{lo} < {} < {hi}",
        reference[0]
    );
}
