//! Tests of `helical_gear_rotor::strength::section`.
//!
//! Independent references: textbook shaft formulas written in terms of the
//! diameter (τ = 16T/(πd³), σ = 32M/(πd³), σ = 4N/(πd²), hollow-shaft forms
//! with dₒ, dᵢ), Mohr's circle σ1,3 = σ/2 ± √((σ/2)² + τ²), the Jourawski
//! shear results 4V/(3A) (solid), (4V/3A)(ro²+ro·ri+ri²)/(ro²+ri²) (hollow,
//! Gere & Goodno §5.9) and 2V/A (thin tube), and numerical quadrature of the
//! stresses over the section (recovers the resultants ⇒ checks the signs).

use std::f64::consts::{FRAC_PI_2, PI, TAU};

use helical_gear_rotor::strength::criteria::{UstParams, evaluate, principal_stresses};
use helical_gear_rotor::strength::section::{
    DEFAULT_SURFACE_POINTS, InvalidSection, Resultants, Section, SectionError, station_maxima,
    stress_at, surface_points,
};
use nalgebra::Matrix3;

const D: f64 = 0.030; // shaft diameter [m]
const MPA: f64 = 1e6;

fn solid() -> Section {
    Section::solid(D / 2.0).unwrap()
}

fn params() -> UstParams {
    UstParams::new(0.5, 0.8).unwrap()
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(1.0)
}

/// |τ| in the section plane.
fn shear_mag(s: &Matrix3<f64>) -> f64 {
    s[(0, 1)].hypot(s[(0, 2)])
}

fn assert_plane_shape(s: &Matrix3<f64>) {
    assert_eq!(s[(1, 1)], 0.0);
    assert_eq!(s[(2, 2)], 0.0);
    assert_eq!(s[(1, 2)], 0.0);
    assert_eq!(s[(2, 1)], 0.0);
    assert_eq!(s[(0, 1)], s[(1, 0)]);
    assert_eq!(s[(0, 2)], s[(2, 0)]);
}

#[test]
fn section_properties_solid_and_hollow() {
    let s = solid();
    assert!(close(s.area(), PI * D * D / 4.0, 1e-14));
    assert!(close(s.second_moment(), PI * D.powi(4) / 64.0, 1e-14));
    assert!(close(s.polar_moment(), PI * D.powi(4) / 32.0, 1e-14));
    let (d_o, d_i) = (0.040, 0.025);
    let h = Section::new(d_o / 2.0, d_i / 2.0).unwrap();
    assert!(close(h.area(), PI * (d_o * d_o - d_i * d_i) / 4.0, 1e-14));
    assert!(close(
        h.second_moment(),
        PI * (d_o.powi(4) - d_i.powi(4)) / 64.0,
        1e-14
    ));
    assert!(close(
        h.polar_moment(),
        PI * (d_o.powi(4) - d_i.powi(4)) / 32.0,
        1e-14
    ));
}

#[test]
fn section_validation() {
    for (ro, ri, field) in [
        (0.0, 0.0, "outer_radius"),
        (-1.0, 0.0, "outer_radius"),
        (f64::NAN, 0.0, "outer_radius"),
        (0.01, 0.01, "inner_radius"),
        (0.01, -0.001, "inner_radius"),
        (0.01, f64::INFINITY, "inner_radius"),
    ] {
        match Section::new(ro, ri) {
            Err(InvalidSection { field: f, .. }) => assert_eq!(f, field),
            other => panic!("expected error for ({ro}, {ri}): {other:?}"),
        }
    }
    let r = Resultants::default();
    assert_eq!(
        station_maxima(&solid(), &r, 0, &params()),
        Err(SectionError::NoPoints(0))
    );
    let bad = UstParams { b: 2.0, alpha: 1.0 };
    assert!(matches!(
        station_maxima(&solid(), &r, 16, &bad),
        Err(SectionError::Strength(_))
    ));
}

#[test]
fn surface_points_default_16() {
    let a = surface_points(DEFAULT_SURFACE_POINTS);
    assert_eq!(a.len(), 16);
    assert_eq!(a[0], 0.0);
    for (k, ak) in a.iter().enumerate() {
        assert!((ak - TAU * k as f64 / 16.0).abs() < 1e-15);
    }
    assert!(surface_points(0).is_empty());
}

#[test]
fn pure_torsion_126_nm_d30() {
    // τ = 16T/(πd³) = 23.77 MPa, von Mises √3·τ, Tresca 2τ, direction tangential.
    let t = 126.0;
    let tau = 16.0 * t / (PI * D.powi(3));
    assert!((tau / MPA - 23.77).abs() < 0.005);
    let r = Resultants {
        t,
        ..Default::default()
    };
    for phi in surface_points(16) {
        let s = stress_at(&solid(), &r, D / 2.0, phi);
        assert_plane_shape(&s);
        assert_eq!(s[(0, 0)], 0.0);
        assert!(close(shear_mag(&s), tau, 1e-12));
        // Tangential: τ·(y, z) = 0; sense: positive about +x ⇒ τ = τ·(−sin φ, cos φ).
        assert!((s[(0, 1)] + tau * phi.sin()).abs() <= 1e-9 * tau);
        assert!((s[(0, 2)] - tau * phi.cos()).abs() <= 1e-9 * tau);
        let c = evaluate(&s, &params());
        assert!(close(c.von_mises, 3f64.sqrt() * tau, 1e-12));
        assert!(close(c.tresca, 2.0 * tau, 1e-12));
    }
    let m = station_maxima(&solid(), &r, 16, &params()).unwrap();
    assert!(close(m.von_mises.value, 3f64.sqrt() * tau, 1e-12));
    assert!((m.von_mises.value / MPA - 41.17).abs() < 0.01);
}

#[test]
fn pure_bending_extreme_fibre_and_neutral_axis() {
    let mb = 150.0;
    let smax = 32.0 * mb / (PI * D.powi(3)); // M·c/I
    let c = D / 2.0;
    // My > 0: tension at +z (φ = 90°), compression at −z, zero on the y axis.
    let r = Resultants {
        my: mb,
        ..Default::default()
    };
    assert!(close(
        stress_at(&solid(), &r, c, FRAC_PI_2)[(0, 0)],
        smax,
        1e-12
    ));
    assert!(close(
        stress_at(&solid(), &r, c, 3.0 * FRAC_PI_2)[(0, 0)],
        -smax,
        1e-12
    ));
    assert!(stress_at(&solid(), &r, c, 0.0)[(0, 0)].abs() <= 1e-12 * smax);
    assert!(stress_at(&solid(), &r, c, PI)[(0, 0)].abs() <= 1e-12 * smax);
    // Mz > 0: compression at +y (φ = 0), tension at −y, zero on the z axis.
    let r = Resultants {
        mz: mb,
        ..Default::default()
    };
    assert!(close(stress_at(&solid(), &r, c, 0.0)[(0, 0)], -smax, 1e-12));
    assert!(close(stress_at(&solid(), &r, c, PI)[(0, 0)], smax, 1e-12));
    assert!(stress_at(&solid(), &r, c, FRAC_PI_2)[(0, 0)].abs() <= 1e-12 * smax);
    // Linear through the depth.
    assert!(close(
        stress_at(&solid(), &r, c / 2.0, PI)[(0, 0)],
        smax / 2.0,
        1e-12
    ));
}

#[test]
fn axial_force_n_over_a() {
    let n = -25e3;
    let r = Resultants {
        n,
        ..Default::default()
    };
    let sigma = 4.0 * n / (PI * D * D);
    for phi in surface_points(16) {
        let s = stress_at(&solid(), &r, D / 2.0, phi);
        assert!(close(s[(0, 0)], sigma, 1e-12));
        assert_eq!(shear_mag(&s), 0.0);
        let c = evaluate(&s, &params());
        assert!(close(c.von_mises, sigma.abs(), 1e-12));
    }
}

#[test]
fn hollow_section_torsion_and_bending() {
    let (d_o, d_i) = (0.040, 0.025);
    let h = Section::new(d_o / 2.0, d_i / 2.0).unwrap();
    let (t, mb) = (300.0, 200.0);
    let tau_o = 16.0 * t * d_o / (PI * (d_o.powi(4) - d_i.powi(4)));
    let tau_i = tau_o * d_i / d_o;
    let sig_o = 32.0 * mb * d_o / (PI * (d_o.powi(4) - d_i.powi(4)));
    let r = Resultants {
        t,
        my: mb,
        ..Default::default()
    };
    let so = stress_at(&h, &r, d_o / 2.0, FRAC_PI_2);
    let si = stress_at(&h, &r, d_i / 2.0, FRAC_PI_2);
    assert!(close(shear_mag(&so), tau_o, 1e-12));
    assert!(close(shear_mag(&si), tau_i, 1e-12));
    assert!(close(so[(0, 0)], sig_o, 1e-12));
    assert!(close(si[(0, 0)], sig_o * d_i / d_o, 1e-12));
    // Station: maximum at the outer fibre, inner points also evaluated.
    let m = station_maxima(&h, &r, 16, &params()).unwrap();
    let vm = (sig_o * sig_o + 3.0 * tau_o * tau_o).sqrt();
    assert!(close(m.von_mises.value, vm, 1e-12));
    assert_eq!(m.von_mises.radius, d_o / 2.0);
    assert!((m.von_mises.angle - FRAC_PI_2).abs() < 1e-15);
    // Pure axial load: ro and ri points tie, the outer point is reported first.
    let only_n = Resultants {
        n: 1e4,
        ..Default::default()
    };
    let m = station_maxima(&h, &only_n, 4, &params()).unwrap();
    assert_eq!(m.tresca.radius, d_o / 2.0); // ties: outer first
}

#[test]
fn combined_axial_bending_torsion_mohr_circle() {
    let (n, mb, t) = (10e3, 200.0, 126.0);
    let sigma = 4.0 * n / (PI * D * D) + 32.0 * mb / (PI * D.powi(3));
    let tau = 16.0 * t / (PI * D.powi(3));
    // Hand values: σ = 14.147 + 75.451 = 89.598 MPa, τ = 23.767 MPa ⇒ σ1 = 95.513, σ3 = −5.914 MPa.
    assert!((sigma / MPA - 89.598).abs() < 0.002);
    let rad = ((sigma / 2.0).powi(2) + tau * tau).sqrt();
    let (s1, s3) = (sigma / 2.0 + rad, sigma / 2.0 - rad);
    assert!((s1 / MPA - 95.513).abs() < 0.001 && (s3 / MPA + 5.914).abs() < 0.001);
    let r = Resultants {
        n,
        my: mb,
        t,
        ..Default::default()
    };
    let s = stress_at(&solid(), &r, D / 2.0, FRAC_PI_2);
    let p = principal_stresses(&s);
    let tol = 1e-12 * sigma;
    assert!((p[0] - s1).abs() <= tol && p[1].abs() <= tol && (p[2] - s3).abs() <= tol);
    let c = evaluate(&s, &params());
    assert!(close(
        c.von_mises,
        (sigma * sigma + 3.0 * tau * tau).sqrt(),
        1e-12
    ));
    assert!(close(c.tresca, 2.0 * rad, 1e-12));
    // UST with b = 0.5, α = 0.8 on (σ1, 0, σ3): σ2 = 0 vs (σ1+ασ3)/(1+α) > 0 ⇒ branch 1.
    let ust = s1 - 0.8 * (0.5 * 0.0 + s3) / 1.5;
    assert!(close(c.unified, ust, 1e-12));
    let m = station_maxima(&solid(), &r, 16, &params()).unwrap();
    assert!(close(m.von_mises.value, c.von_mises, 1e-12));
    assert!((m.von_mises.angle - FRAC_PI_2).abs() < 1e-15);
}

#[test]
fn station_max_pure_bending_16_points() {
    let mb = 150.0;
    let smax = 32.0 * mb / (PI * D.powi(3));
    // Bending about y: extreme fibre at φ = 90° (grid point 4 of 16).
    let r = Resultants {
        my: mb,
        ..Default::default()
    };
    let m = station_maxima(&solid(), &r, 16, &params()).unwrap();
    for v in [m.von_mises, m.tresca, m.twin_shear] {
        assert!(close(v.value, smax, 1e-12));
        assert!((v.angle - FRAC_PI_2).abs() < 1e-15);
        assert_eq!(v.radius, D / 2.0);
    }
    assert!(close(m.unified.value, smax, 1e-12)); // tension side governs UST
    // Bending about z: compression at +y, tension at −y (φ = 180°) ⇒ UST max there.
    let r = Resultants {
        mz: mb,
        ..Default::default()
    };
    let m = station_maxima(&solid(), &r, 16, &params()).unwrap();
    assert!(close(m.von_mises.value, smax, 1e-12));
    assert_eq!(m.von_mises.angle, 0.0); // first of the two equal extremes
    assert!(close(m.unified.value, smax, 1e-12));
    assert!((m.unified.angle - PI).abs() < 1e-15);
    // Bending axis between grid points: sampled max within cos(π/16) of M·c/I.
    let a = PI / 16.0; // half spacing
    let r = Resultants {
        my: mb * a.cos(),
        mz: -mb * a.sin(),
        ..Default::default()
    };
    let m = station_maxima(&solid(), &r, 16, &params()).unwrap();
    assert!(m.von_mises.value < smax && m.von_mises.value >= smax * a.cos() * (1.0 - 1e-12));
}

#[test]
fn transverse_shear_solid_hollow_thin() {
    let v = 5e3;
    // Solid: 4V/(3A) at the neutral axis (φ = 90° for Vy), zero on the load line.
    let s = solid();
    let r = Resultants {
        vy: v,
        ..Default::default()
    };
    let at_na = stress_at(&s, &r, D / 2.0, FRAC_PI_2);
    assert!(close(at_na[(0, 1)], 4.0 * v / (3.0 * s.area()), 1e-12));
    assert!(at_na[(0, 2)].abs() <= 1e-12 * at_na[(0, 1)]);
    assert!(shear_mag(&stress_at(&s, &r, D / 2.0, 0.0)) <= 1e-9);
    // Tangent to the free surface everywhere, magnitude 4V/(3A)·|sin ψ|.
    for phi in surface_points(16) {
        let st = stress_at(&s, &r, D / 2.0, phi);
        let (y, z) = (phi.cos(), phi.sin());
        assert!((st[(0, 1)] * y + st[(0, 2)] * z).abs() <= 1e-9);
        assert!(close(
            shear_mag(&st),
            4.0 * v / (3.0 * s.area()) * phi.sin().abs(),
            1e-12
        ));
    }
    // Vz: +τxz on the neutral axis φ = 0.
    let rz = Resultants {
        vz: v,
        ..Default::default()
    };
    assert!(close(
        stress_at(&s, &rz, D / 2.0, 0.0)[(0, 2)],
        4.0 * v / (3.0 * s.area()),
        1e-12
    ));
    // Hollow: Gere's (4V/3A)(ro²+ro·ri+ri²)/(ro²+ri²).
    let (ro, ri) = (0.02, 0.0125);
    let h = Section::new(ro, ri).unwrap();
    let gere = 4.0 * v / (3.0 * h.area()) * (ro * ro + ro * ri + ri * ri) / (ro * ro + ri * ri);
    assert!(close(stress_at(&h, &r, ro, FRAC_PI_2)[(0, 1)], gere, 1e-12));
    assert!(close(stress_at(&h, &r, ri, FRAC_PI_2)[(0, 1)], gere, 1e-12)); // wall average
    // Thin tube: 2V/A.
    let th = Section::new(0.02, 0.02 * (1.0 - 1e-3)).unwrap();
    assert!(close(
        stress_at(&th, &r, 0.02, FRAC_PI_2)[(0, 1)],
        2.0 * v / th.area(),
        1e-5
    ));
}

/// Midpoint-rule integral over the annulus of f(stress, y, z) dA.
fn integrate(sec: &Section, r: &Resultants, f: impl Fn(&Matrix3<f64>, f64, f64) -> f64) -> f64 {
    let (nr, nphi) = (400, 64);
    let dr = (sec.outer_radius - sec.inner_radius) / nr as f64;
    let dphi = TAU / nphi as f64;
    let mut acc = 0.0;
    for i in 0..nr {
        let rad = sec.inner_radius + (i as f64 + 0.5) * dr;
        for j in 0..nphi {
            let phi = (j as f64 + 0.5) * dphi;
            let s = stress_at(sec, r, rad, phi);
            acc += f(&s, rad * phi.cos(), rad * phi.sin()) * rad * dr * dphi;
        }
    }
    acc
}

#[test]
fn quadrature_recovers_resultants_sign_convention() {
    // N = ∫σx, My = ∫zσx, Mz = −∫yσx, T = ∫(yτxz − zτxy) on the +x face.
    let r = Resultants {
        n: 1e4,
        vy: 0.0,
        vz: 0.0,
        t: 126.0,
        my: 80.0,
        mz: -55.0,
    };
    for sec in [solid(), Section::new(0.02, 0.012).unwrap()] {
        let tol = 1e-5; // midpoint rule O(h²), h = wall/400
        assert!(close(integrate(&sec, &r, |s, _, _| s[(0, 0)]), r.n, tol));
        assert!(close(
            integrate(&sec, &r, |s, _, z| z * s[(0, 0)]),
            r.my,
            tol
        ));
        assert!(close(
            integrate(&sec, &r, |s, y, _| -y * s[(0, 0)]),
            r.mz,
            tol
        ));
        assert!(close(
            integrate(&sec, &r, |s, y, z| y * s[(0, 2)] - z * s[(0, 1)]),
            r.t,
            tol
        ));
    }
    // Thin tube: the wall-average transverse shear integrates back to Vy, Vz.
    let tube = Section::new(0.02, 0.0199).unwrap();
    let rv = Resultants {
        vy: 3e3,
        vz: -2e3,
        ..Default::default()
    };
    assert!(close(
        integrate(&tube, &rv, |s, _, _| s[(0, 1)]),
        rv.vy,
        1e-5
    ));
    assert!(close(
        integrate(&tube, &rv, |s, _, _| s[(0, 2)]),
        rv.vz,
        1e-5
    ));
}

#[test]
fn station_maxima_equals_brute_force() {
    let h = Section::new(0.02, 0.008).unwrap();
    let r = Resultants {
        n: -5e3,
        vy: 2e3,
        vz: 1e3,
        t: 90.0,
        my: 40.0,
        mz: 70.0,
    };
    let p = params();
    let m = station_maxima(&h, &r, 24, &p).unwrap();
    let mut vm: f64 = f64::NEG_INFINITY;
    let mut un: f64 = f64::NEG_INFINITY;
    for rad in [h.outer_radius, h.inner_radius] {
        for phi in surface_points(24) {
            let c = evaluate(&stress_at(&h, &r, rad, phi), &p);
            vm = vm.max(c.von_mises);
            un = un.max(c.unified);
        }
    }
    assert_eq!(m.von_mises.value, vm);
    assert_eq!(m.unified.value, un);
    let c = evaluate(&stress_at(&h, &r, m.tresca.radius, m.tresca.angle), &p);
    assert_eq!(c.tresca, m.tresca.value);
    // Criterion ordering carries over to the maxima.
    assert!(m.twin_shear.value <= m.von_mises.value && m.von_mises.value <= m.tresca.value);
}

#[test]
fn nan_resultant_propagates() {
    let r = Resultants {
        t: f64::NAN,
        ..Default::default()
    };
    let m = station_maxima(&solid(), &r, 16, &params()).unwrap();
    assert!(m.von_mises.value.is_nan());
}
