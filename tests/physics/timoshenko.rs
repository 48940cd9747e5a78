//! Timoshenko element checks against closed forms:
//! Przemieniecki, *Theory of Matrix Structural Analysis* (1968) §5.6 / Friswell et al.,
//! *Dynamics of Rotating Machines* (2010) eq. 5.117–5.122 (planar stiffness, translational
//! and rotary mass), rigid-body kinematics, and the exact Timoshenko cantilever deflection.

use helical_gear_rotor::spec::{ElementSpec, Material};
use helical_gear_rotor::structure::timoshenko::{Mat12, TimoshenkoElement};
use nalgebra::{SMatrix, SVector};

fn element(length: f64, ro: f64, ri: f64) -> TimoshenkoElement {
    TimoshenkoElement::new(
        &ElementSpec {
            length,
            outer_radius: ro,
            inner_radius: ri,
        },
        &Material::paper_steel(),
    )
}

fn rel_close(a: &Mat12, b: &Mat12, tol: f64) {
    let scale = b.abs().max();
    let err = (a - b).abs().max();
    assert!(
        err <= tol * scale,
        "max |Δ| = {err:e} > {tol:e}·{scale:e}\n{a}\n{b}"
    );
}

/// Planar matrices on (w_a, s_a, w_b, s_b) with s = dw/dx.
fn planar_closed_forms(el: &TimoshenkoElement) -> [SMatrix<f64, 4, 4>; 3] {
    let l = el.length;
    let p = el.phi();
    let ei = el.e * el.section.second_moment();
    let k = SMatrix::<f64, 4, 4>::from_row_slice(&[
        12.0,
        6.0 * l,
        -12.0,
        6.0 * l,
        6.0 * l,
        (4.0 + p) * l * l,
        -6.0 * l,
        (2.0 - p) * l * l,
        -12.0,
        -6.0 * l,
        12.0,
        -6.0 * l,
        6.0 * l,
        (2.0 - p) * l * l,
        -6.0 * l,
        (4.0 + p) * l * l,
    ]) * (ei / ((1.0 + p) * l.powi(3)));
    let m11 = 13.0 / 35.0 + 7.0 * p / 10.0 + p * p / 3.0;
    let m12 = (11.0 / 210.0 + 11.0 * p / 120.0 + p * p / 24.0) * l;
    let m13 = 9.0 / 70.0 + 3.0 * p / 10.0 + p * p / 6.0;
    let m14 = -(13.0 / 420.0 + 3.0 * p / 40.0 + p * p / 24.0) * l;
    let m22 = (1.0 / 105.0 + p / 60.0 + p * p / 120.0) * l * l;
    let m24 = -(1.0 / 140.0 + p / 60.0 + p * p / 120.0) * l * l;
    let mt = SMatrix::<f64, 4, 4>::from_row_slice(&[
        m11, m12, m13, m14, m12, m22, -m14, m24, m13, -m14, m11, -m12, m14, m24, -m12, m22,
    ]) * (el.rho * el.section.area() * l / (1.0 + p).powi(2));
    let r12 = (0.1 - p / 2.0) * l;
    let r22 = (2.0 / 15.0 + p / 6.0 + p * p / 3.0) * l * l;
    let r24 = (-1.0 / 30.0 - p / 6.0 + p * p / 6.0) * l * l;
    let mr = SMatrix::<f64, 4, 4>::from_row_slice(&[
        1.2, r12, -1.2, r12, r12, r22, -r12, r24, -1.2, -r12, 1.2, -r12, r12, r24, -r12, r22,
    ]) * (el.rho * el.section.second_moment() / ((1.0 + p).powi(2) * l));
    [k, mt, mr]
}

/// Embed the closed-form planar matrices and the axial/torsional rods into 12×12.
fn closed_form_12(el: &TimoshenkoElement) -> (Mat12, Mat12) {
    let [kp, mt, mr] = planar_closed_forms(el);
    let mp = mt + mr;
    let l = el.length;
    let (a, j) = (el.section.area(), el.section.polar_moment());
    let mut k = Mat12::zeros();
    let mut m = Mat12::zeros();
    let rod = |target: &mut Mat12, d: [usize; 2], c: f64, mass_like: bool| {
        let (diag, off) = if mass_like { (2.0 * c, c) } else { (c, -c) };
        target[(d[0], d[0])] += diag;
        target[(d[1], d[1])] += diag;
        target[(d[0], d[1])] += off;
        target[(d[1], d[0])] += off;
    };
    rod(&mut k, [0, 6], el.e * a / l, false);
    rod(&mut k, [3, 9], el.g * j / l, false);
    rod(&mut m, [0, 6], el.rho * a * l / 6.0, true);
    rod(&mut m, [3, 9], el.rho * j * l / 6.0, true);
    let xy = [1, 5, 7, 11];
    let xz = [2, 4, 8, 10];
    let sz = [1.0, -1.0, 1.0, -1.0];
    for r in 0..4 {
        for c in 0..4 {
            k[(xy[r], xy[c])] += kp[(r, c)];
            m[(xy[r], xy[c])] += mp[(r, c)];
            k[(xz[r], xz[c])] += sz[r] * sz[c] * kp[(r, c)];
            m[(xz[r], xz[c])] += sz[r] * sz[c] * mp[(r, c)];
        }
    }
    (k, m)
}

#[test]
fn matrices_equal_the_closed_forms_for_slender_and_stubby_elements() {
    for (l, ro, ri) in [
        (0.125, 0.015, 0.0),
        (0.02, 0.015, 0.0),
        (0.05, 0.03, 0.02),
        (1.0, 0.001, 0.0),
    ] {
        let el = element(l, ro, ri);
        let (k, m) = closed_form_12(&el);
        rel_close(&el.stiffness(), &k, 1e-12);
        rel_close(&el.mass(), &m, 1e-12);
    }
}

#[test]
fn symmetry_skewness_and_definiteness() {
    let el = element(0.125, 0.015, 0.0);
    let (m, k, g) = (el.mass(), el.stiffness(), el.gyroscopic());
    rel_close(&m, &m.transpose(), 1e-15);
    rel_close(&k, &k.transpose(), 1e-15);
    rel_close(&g, &(-g.transpose()), 1e-15);
    assert!(g.abs().max() > 0.0);
    let eig = m.symmetric_eigen().eigenvalues;
    assert!(eig.min() > 0.0, "mass not positive definite: {eig}");
}

#[test]
fn free_element_has_exactly_six_rigid_motions() {
    let el = element(0.125, 0.015, 0.0);
    let k = el.stiffness();
    let eig = k.symmetric_eigen().eigenvalues;
    let max = eig.abs().max();
    let zero = eig.iter().filter(|v| v.abs() < 1e-10 * max).count();
    assert_eq!(zero, 6, "eigenvalues {eig}");
    // The six rigid motions themselves (translations and small rotations about node a).
    let l = el.length;
    let mut rigid: Vec<SVector<f64, 12>> = Vec::new();
    for d in 0..3 {
        let mut q = SVector::<f64, 12>::zeros();
        q[d] = 1.0;
        q[6 + d] = 1.0;
        rigid.push(q);
    }
    // Rotation about x, about y (z = −θy·x), about z (y = θz·x).
    rigid.push(SVector::from_column_slice(&[
        0., 0., 0., 1., 0., 0., 0., 0., 0., 1., 0., 0.,
    ]));
    rigid.push(SVector::from_column_slice(&[
        0., 0., 0., 0., 1., 0., 0., 0., -l, 0., 1., 0.,
    ]));
    rigid.push(SVector::from_column_slice(&[
        0., 0., 0., 0., 0., 1., 0., l, 0., 0., 0., 1.,
    ]));
    for q in rigid {
        assert!(
            (k * q).abs().max() < 1e-9 * max,
            "rigid motion strains the element"
        );
    }
}

#[test]
fn total_mass_and_polar_inertia() {
    let el = element(0.3, 0.02, 0.005);
    let m = el.mass();
    let a = el.section.area();
    let j = el.section.polar_moment();
    let total = el.rho * a * el.length;
    // A unit rigid translation in each direction carries the whole mass.
    for d in 0..3 {
        let mut q = SVector::<f64, 12>::zeros();
        q[d] = 1.0;
        q[6 + d] = 1.0;
        let mass = (q.transpose() * m * q)[0];
        assert!(
            (mass - total).abs() < 1e-12 * total,
            "dir {d}: {mass} vs {total}"
        );
    }
    let mut q = SVector::<f64, 12>::zeros();
    q[3] = 1.0;
    q[9] = 1.0;
    let ip = (q.transpose() * m * q)[0];
    let expect = el.rho * j * el.length;
    assert!((ip - expect).abs() < 1e-12 * expect);
}

#[test]
fn cantilever_tip_deflection_is_exact_timoshenko() {
    // One element, node a clamped, tip load P in y: δ = PL³/(3EI) + PL/(κGA)
    // (Timoshenko & Gere, Mechanics of Materials; exact for this element).
    let el = element(0.1, 0.015, 0.0);
    let k = el.stiffness();
    let kr = nalgebra::Matrix2::new(k[(7, 7)], k[(7, 11)], k[(11, 7)], k[(11, 11)]);
    let p = 1000.0;
    let u = kr.try_inverse().unwrap() * nalgebra::Vector2::new(p, 0.0);
    let l = el.length;
    let i = el.section.second_moment();
    let a = el.section.area();
    let expect = p * l.powi(3) / (3.0 * el.e * i) + p * l / (el.kappa * el.g * a);
    assert!(
        (u[0] - expect).abs() < 1e-10 * expect,
        "{} vs {expect}",
        u[0]
    );
    // Tip slope PL²/(2EI) (shear adds no rotation).
    let slope = p * l * l / (2.0 * el.e * i);
    assert!((u[1] - slope).abs() < 1e-10 * slope);
}

#[test]
fn shear_coefficient_is_cowpers() {
    let el = element(0.1, 0.015, 0.0);
    assert!((el.kappa - 6.0 * 1.3 / (7.0 + 1.8)).abs() < 1e-15);
    assert!(
        (el.kappa - 0.886).abs() < 1e-3,
        "docs/model.md: κ = 0.886 at ν = 0.3"
    );
    // Thin tube limit m → 1: κ → 2(1+ν)/(4+3ν) (Cowper).
    let tube = element(0.1, 0.015, 0.014_999).kappa;
    assert!((tube - 2.0 * 1.3 / (4.0 + 0.9)).abs() < 1e-6, "{tube}");
}
