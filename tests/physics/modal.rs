//! Modal analysis against closed forms: exact Timoshenko and Euler–Bernoulli pinned–pinned
//! beams (Timoshenko 1921; Han, Benaroya & Wei, JSV 225, 1999, eq. for the hinged–hinged
//! beam), free–free rods (nπ/L)√(E/ρ), (nπ/L)√(G/ρ), the Jeffcott rotor √(48EI/(mL³)),
//! and the structure of gyroscopic eigenvalues.

use std::f64::consts::PI;

use helical_gear_rotor::analysis::modal::{
    ModeKind, Whirl, mode_kind, rotor_modes_at_speed, undamped_modes,
};
use helical_gear_rotor::spec::{BearingSpec, DiskSpec, Material, RotorSpec, ShaftSpec};
use helical_gear_rotor::structure::RotorModel;

fn single_shaft(
    material: Material,
    length: f64,
    radius: f64,
    n: usize,
    k_support: f64,
) -> RotorSpec {
    let support = |node| BearingSpec {
        node,
        kyy: k_support,
        kzz: k_support,
        ..BearingSpec::default()
    };
    RotorSpec {
        shafts: vec![ShaftSpec::uniform(material, length, radius, n)],
        disks: vec![],
        bearings: if k_support > 0.0 {
            vec![support(1), support(n + 1)]
        } else {
            vec![]
        },
        axial_stops: vec![],
        load_coupling: None,
        drive_node: 1,
        gear_pair: None,
        unbalances: vec![],
        drive: Default::default(),
    }
}

/// Elastic modes of one kind (the library's classification, [`mode_kind`]), ascending
/// [Hz]. The closed forms each test compares these lists with are per kind, so a mode
/// classified wrongly fails them too.
fn frequencies_of_kind(model: &RotorModel, kind: ModeKind) -> Vec<f64> {
    let modes = undamped_modes(model.mass.as_ref(), model.stiffness.as_ref()).unwrap();
    let n = model.dof_count();
    let mdiag: Vec<f64> = (0..n).map(|i| model.mass[(i, i)]).collect();
    let mut out = Vec::new();
    for (j, w2) in modes.omega2.iter().enumerate().skip(modes.rigid) {
        let amplitude2: Vec<f64> = (0..n).map(|i| modes.shapes[(i, j)].powi(2)).collect();
        if mode_kind(&amplitude2, &mdiag) == kind {
            out.push(w2.sqrt() / (2.0 * PI));
        }
    }
    out
}

/// Lowest root ω of the hinged–hinged Timoshenko beam for wavenumber k = nπ/L:
/// det [[ρAω² − κGAk², κGAk], [κGAk, ρIω² − EIk² − κGA]] = 0.
fn timoshenko_pinned(m: &Material, r: f64, l: f64, n: usize) -> f64 {
    let a = PI * r * r;
    let i = PI * r.powi(4) / 4.0;
    let kappa = 6.0 * (1.0 + m.nu) / (7.0 + 6.0 * m.nu);
    let (e, g, rho) = (m.youngs_modulus, m.shear_modulus(), m.rho);
    let k = n as f64 * PI / l;
    let kga = kappa * g * a;
    let qa = rho * a * rho * i;
    let qb = -(rho * a * (e * i * k * k + kga) + rho * i * kga * k * k);
    let qc = kga * e * i * k.powi(4);
    let w2 = (-qb - (qb * qb - 4.0 * qa * qc).sqrt()) / (2.0 * qa);
    w2.sqrt() / (2.0 * PI)
}

/// Bending frequencies: pairs (y and z planes) collapse to one value each (to the
/// eigen-solver's accuracy, ~1e-7 with supports 1e7 times stiffer than the beam).
fn bending(model: &RotorModel, count: usize) -> Vec<f64> {
    let f = frequencies_of_kind(model, ModeKind::Lateral);
    for pair in f.chunks(2).take(count) {
        assert!(
            (pair[0] - pair[1]).abs() < 1e-6 * pair[0],
            "planes not degenerate: {pair:?}"
        );
    }
    f.iter().step_by(2).take(count).copied().collect()
}

#[test]
fn pinned_pinned_timoshenko_beam_first_four_modes() {
    let steel = Material::paper_steel();
    let (l, r) = (1.0, 0.015);
    let exact: Vec<f64> = (1..=4)
        .map(|n| timoshenko_pinned(&steel, r, l, n))
        .collect();
    let err = |n_el: usize| -> Vec<f64> {
        let model = RotorModel::new(&single_shaft(steel.clone(), l, r, n_el, 1e12)).unwrap();
        bending(&model, 4)
            .iter()
            .zip(&exact)
            .map(|(f, x)| (f - x).abs() / x)
            .collect()
    };
    let e8 = err(8);
    let e32 = err(32);
    for (i, (tol, (a, b))) in [1e-4, 1e-3, 5e-3, 1e-2]
        .iter()
        .zip(e8.iter().zip(&e32))
        .enumerate()
    {
        assert!(
            a < tol,
            "mode {}: 8 elements rel. error {a:e} > {tol:e}",
            i + 1
        );
        assert!(
            b * 10.0 < *a,
            "mode {}: 32 elements {b:e} not 10x closer than {a:e}",
            i + 1
        );
    }
    println!("exact {exact:?}\n8 el {e8:?}\n32 el {e32:?}");
}

#[test]
fn slender_limit_matches_euler_bernoulli() {
    let steel = Material::paper_steel();
    let (l, r) = (1.0, 0.001); // L/r = 1000
    let model = RotorModel::new(&single_shaft(steel.clone(), l, r, 32, 1e9)).unwrap();
    let (a, i) = (PI * r * r, PI * r.powi(4) / 4.0);
    for (n, f) in bending(&model, 4).iter().enumerate() {
        let k = (n + 1) as f64 * PI / l;
        let eb = k * k * (steel.youngs_modulus * i / (steel.rho * a)).sqrt() / (2.0 * PI);
        assert!((f - eb).abs() / eb < 1e-4, "mode {}: {f} vs EB {eb}", n + 1);
    }
}

#[test]
fn free_free_axial_and_torsional_rods_converge() {
    let steel = Material::paper_steel();
    let l = 1.0;
    let c_axial = (steel.youngs_modulus / steel.rho).sqrt();
    let c_tors = (steel.shear_modulus() / steel.rho).sqrt();
    for (kind, c) in [(ModeKind::Axial, c_axial), (ModeKind::Torsional, c_tors)] {
        let mut prev = [f64::INFINITY; 3];
        for n_el in [8, 16, 32] {
            let model = RotorModel::new(&single_shaft(steel.clone(), l, 0.015, n_el, 0.0)).unwrap();
            let f = frequencies_of_kind(&model, kind);
            for m in 0..3 {
                let exact = (m + 1) as f64 / (2.0 * l) * c;
                let err = (f[m] - exact).abs() / exact;
                // Linear elements with consistent mass converge at second order.
                assert!(
                    err < prev[m] / 3.5,
                    "{kind:?} mode {}: {err:e} vs {:e}",
                    m + 1,
                    prev[m]
                );
                if n_el == 32 {
                    assert!(
                        err < 2e-3 * ((m + 1) as f64).powi(2),
                        "{kind:?} mode {}: {err:e}",
                        m + 1
                    );
                }
                prev[m] = err;
            }
        }
    }
}

#[test]
fn free_free_shaft_has_six_rigid_body_modes() {
    let model =
        RotorModel::new(&single_shaft(Material::paper_steel(), 1.0, 0.015, 8, 0.0)).unwrap();
    let modes = undamped_modes(model.mass.as_ref(), model.stiffness.as_ref()).unwrap();
    assert_eq!(modes.rigid, 6);
}

/// A 10 kg disk (inertias id, ip) at mid-span of a 1 m, r = 15 mm shaft at 1 % of steel's
/// density (its 0.055 kg shift f by ~0.1 %) on stiff supports, and the Jeffcott frequency
/// √(48EI/(mL³))/2π [Hz].
fn jeffcott(id: f64, ip: f64) -> (RotorModel, f64) {
    let light = Material {
        rho: 78.5,
        ..Material::paper_steel()
    };
    let (l, r, m) = (1.0, 0.015, 10.0);
    let mut spec = single_shaft(light.clone(), l, r, 8, 1e10);
    spec.disks.push(DiskSpec {
        node: 5,
        mass: m,
        id,
        ip,
    });
    let i = PI * r.powi(4) / 4.0;
    let f = (48.0 * light.youngs_modulus * i / (m * l.powi(3))).sqrt() / (2.0 * PI);
    (RotorModel::new(&spec).unwrap(), f)
}

#[test]
fn jeffcott_rotor_central_disk() {
    let (model, expect) = jeffcott(1e-6, 2e-6);
    let f = bending(&model, 1)[0];
    assert!((f - expect).abs() / expect < 0.01, "{f} vs {expect}");
}

/// Shaft 1 of the paper with gear 1 and isotropic bearings.
fn gyro_rotor() -> RotorModel {
    let mut spec = single_shaft(Material::paper_steel(), 1.0, 0.015, 8, 2e8);
    spec.disks.push(DiskSpec {
        node: 5,
        mass: 9.2,
        id: 0.03,
        ip: 0.06,
    });
    // Put the disk off-centre so that tilting takes part in the first modes.
    spec.disks[0].node = 3;
    RotorModel::new(&spec).unwrap()
}

#[test]
fn gyroscopic_whirl_splitting() {
    let model = gyro_rotor();
    let lateral = |rpm: f64| {
        let modes = rotor_modes_at_speed(&model, rpm * PI / 30.0, None, None).unwrap();
        modes
            .into_iter()
            .filter(|m| m.kind == ModeKind::Lateral)
            .take(4)
            .collect::<Vec<_>>()
    };
    let rest = lateral(0.0);
    assert!((rest[0].frequency_hz - rest[1].frequency_hz).abs() < 1e-8 * rest[0].frequency_hz);
    assert!((rest[2].frequency_hz - rest[3].frequency_hz).abs() < 1e-8 * rest[2].frequency_hz);
    let mut last = (rest[0].frequency_hz, rest[1].frequency_hz);
    for rpm in [2000.0, 4000.0, 6000.0, 8000.0, 10000.0] {
        let m = lateral(rpm);
        let bw = m
            .iter()
            .find(|m| m.whirl == Some(Whirl::Backward))
            .unwrap()
            .frequency_hz;
        let fw = m
            .iter()
            .find(|m| m.whirl == Some(Whirl::Forward))
            .unwrap()
            .frequency_hz;
        assert!(
            bw < last.0 && fw > last.1,
            "{rpm} rpm: bw {bw} fw {fw} last {last:?}"
        );
        last = (bw, fw);
    }
}

#[test]
fn undamped_gyroscopic_eigenvalues_are_purely_imaginary() {
    let model = gyro_rotor();
    let modes = rotor_modes_at_speed(&model, 10000.0 * PI / 30.0, None, None).unwrap();
    assert!(modes.len() > 20);
    for m in &modes {
        assert!(
            m.damping_ratio.abs() < 1e-10,
            "{} Hz: ζ = {:e}",
            m.frequency_hz,
            m.damping_ratio
        );
    }
}

#[test]
fn modes_at_speed_at_rest_equal_undamped_modes() {
    // Second method: the state-space route at Ω = 0 against the symmetric eigenproblem.
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    let at_rest = undamped_modes(model.mass.as_ref(), model.stiffness.as_ref()).unwrap();
    let f0 = at_rest.frequencies_hz();
    let fs: Vec<f64> = rotor_modes_at_speed(&model, 0.0, None, None)
        .unwrap()
        .iter()
        .map(|m| m.frequency_hz)
        .collect();
    assert_eq!(f0.len(), fs.len());
    for (a, b) in f0.iter().zip(&fs) {
        assert!((a - b).abs() < 1e-8 * a, "{a} vs {b}");
    }
}

#[test]
fn jeffcott_critical_speed_equals_its_natural_frequency() {
    // A central disk does not tilt in its first mode, so gyroscopics leave it at the
    // Jeffcott value: critical speed [rpm] = 60·√(48EI/(mL³))/2π (within 1 %).
    use helical_gear_rotor::analysis::modal::critical_speeds;
    let (model, f) = jeffcott(0.01, 0.02);
    let crit = critical_speeds(&model, None, (100.0, 4000.0), 1.0, 4, 9).unwrap();
    let lateral: Vec<_> = crit
        .iter()
        .filter(|c| c.kind == ModeKind::Lateral)
        .collect();
    assert!(lateral.len() >= 2, "{crit:?}");
    for c in &lateral[..2] {
        assert!(
            (c.speed_rpm / 60.0 - f).abs() / f < 0.01,
            "{} rpm vs {} rpm",
            c.speed_rpm,
            60.0 * f
        );
        assert!((c.frequency_hz - c.speed_rpm / 60.0).abs() < 1e-9);
    }
}

#[test]
fn absurd_speed_is_an_error_not_a_panic() {
    // faer's general eigen-solver indexes out of bounds on non-finite input; the modal
    // analysis must refuse it with an error instead (the FMU then reports fmi2Error).
    let model = RotorModel::new(&RotorSpec::paper()).unwrap();
    assert!(rotor_modes_at_speed(&model, 1e308, None, None).is_err());
    assert!(rotor_modes_at_speed(&model, f64::INFINITY, None, None).is_err());
}
