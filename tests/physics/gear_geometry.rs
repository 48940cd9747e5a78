//! Tests of `gear::geometry` against independent hand calculations
//! (ISO 21771:2007 formulas written out step by step in each test, in mm and
//! degrees) and against published worked examples.

use helical_gear_rotor::spec::gear_geometry::*;
use std::f64::consts::PI;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn spur(z1: u32, z2: u32, x1: f64, x2: f64) -> GearParams {
    GearParams {
        helix_angle: 0.0,
        teeth: [z1, z2],
        profile_shift: [x1, x2],
        ..GearParams::paper()
    }
}

/// Source: ISO 21771:2007 formulas (transverse module, base circle, tip
/// circle, εα with tip/base diameters, εβ = b sinβ/(π mn)), evaluated by hand
/// in mm; target values εα ≈ 1.515 and εβ ≈ 1.089 from the project brief.
#[test]
fn paper_case_matches_hand_formulas() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    // Hand calculation in mm / degrees.
    let mn = 3.0_f64;
    let (z1, z2) = (17.0_f64, 60.0_f64);
    let beta = 20.0_f64.to_radians();
    let an = 20.0_f64.to_radians();
    let b = 30.0_f64;
    let mt = mn / beta.cos(); // 3.19253 mm
    let at = (an.tan() / beta.cos()).atan(); // 21.1728°
    let d1 = z1 * mt;
    let d2 = z2 * mt;
    let db1 = d1 * at.cos();
    let db2 = d2 * at.cos();
    let da1 = d1 + 2.0 * mn;
    let da2 = d2 + 2.0 * mn;
    let df1 = d1 - 2.5 * mn;
    let a = (d1 + d2) / 2.0;
    let pbt = PI * mt * at.cos();
    let g_alpha =
        0.5 * ((da1 * da1 - db1 * db1).sqrt() + (da2 * da2 - db2 * db2).sqrt()) - a * at.sin();
    let eps_a = g_alpha / pbt;
    let eps_b = b * beta.sin() / (PI * mn);
    let beta_b = (beta.tan() * at.cos()).atan(); // tan βb = tan β cos αt

    let tol = 1e-12;
    assert!(rel(g.transverse_module * 1e3, mt) < tol);
    assert!(rel(g.transverse_pressure_angle, at) < tol);
    assert!(rel(g.working_pressure_angle, at) < 1e-12);
    assert!(rel(g.base_helix_angle, beta_b) < tol);
    assert!(rel(g.pitch_radius[0] * 2e3, d1) < tol);
    assert!(rel(g.pitch_radius[1] * 2e3, d2) < tol);
    assert!(rel(g.base_radius[0] * 2e3, db1) < tol);
    assert!(rel(g.base_radius[1] * 2e3, db2) < tol);
    assert!(rel(g.tip_radius[0] * 2e3, da1) < tol);
    assert!(rel(g.tip_radius[1] * 2e3, da2) < tol);
    assert!(rel(g.root_radius[0] * 2e3, df1) < tol);
    assert!(rel(g.centre_distance * 1e3, a) < tol);
    assert!(rel(g.transverse_base_pitch * 1e3, pbt) < tol);
    assert!(rel(g.normal_base_pitch * 1e3, PI * mn * an.cos()) < tol);
    assert!(rel(g.path_of_contact * 1e3, g_alpha) < 1e-11);
    assert!(rel(g.transverse_contact_ratio, eps_a) < 1e-11);
    assert!(rel(g.overlap_ratio, eps_b) < tol);
    assert!(rel(g.total_contact_ratio, eps_a + eps_b) < 1e-11);
    assert!(rel(g.gear_ratio, 60.0 / 17.0) < tol);
    // approach + recess = path of contact
    assert!(rel(g.path_of_approach + g.path_of_recess, g.path_of_contact) < 1e-12);
    // Brief's rounded values (3 decimals).
    assert!(
        (g.transverse_contact_ratio - 1.515).abs() < 5e-4,
        "{}",
        g.transverse_contact_ratio
    );
    assert!(
        (g.overlap_ratio - 1.089).abs() < 5e-4,
        "{}",
        g.overlap_ratio
    );
    // Mesh frequency z1 n / 60 at 10 000 rpm = 2833.33 Hz.
    assert!((g.mesh_frequency_hz(10_000.0) - 2833.333333333).abs() < 1e-6);
    assert_eq!(GearParams::paper().hand2(), Hand::Left);
}

/// Source: spur-gear formulas (β = 0): mt = mn, αt = αn, βb = 0, εβ = 0,
/// εα = [√((z1+2)² − (z1 cos α)²) + √((z2+2)² − (z2 cos α)²) − (z1+z2) sin α] / (2π cos α)
/// for ha* = 1, x = 0 (e.g. Niemann/Winter, Maschinenelemente II).
#[test]
fn spur_case_reduces_to_spur_formulas() {
    let p = spur(20, 45, 0.0, 0.0);
    let g = GearGeometry::new(&p).unwrap();
    let al = 20.0_f64.to_radians();
    let (z1, z2) = (20.0_f64, 45.0_f64);
    let eps = (((z1 + 2.0).powi(2) - (z1 * al.cos()).powi(2)).sqrt()
        + ((z2 + 2.0).powi(2) - (z2 * al.cos()).powi(2)).sqrt()
        - (z1 + z2) * al.sin())
        / (2.0 * PI * al.cos());
    assert_eq!(g.transverse_module, p.normal_module);
    assert_eq!(g.transverse_pressure_angle, p.normal_pressure_angle);
    assert_eq!(g.base_helix_angle, 0.0);
    assert_eq!(g.overlap_ratio, 0.0);
    assert!(rel(g.transverse_contact_ratio, eps) < 1e-12);
    assert!(rel(g.transverse_base_pitch, PI * 3e-3 * al.cos()) < 1e-14);
}

/// Source: KHK Gear Technical Reference, worked examples "profile shifted spur
/// gears" (m = 3, z = 12/24, x = 0.6/0.36, α = 20°: αw = 26.0886°,
/// a = 56.4999 mm) and "normal system profile shifted helical gears"
/// (mn = 3, z = 12/60, β = 30°, xn = 0.09809/0: αt = 22.79588°,
/// αwt = 23.1126°, a = 125.000 mm). Compared to the printed digits.
#[test]
fn profile_shifted_examples_match_published_values() {
    let g = GearGeometry::new(&spur(12, 24, 0.6, 0.36)).unwrap();
    assert!((g.working_pressure_angle.to_degrees() - 26.0886).abs() < 5e-5);
    assert!((g.centre_distance * 1e3 - 56.4999).abs() < 5e-5);
    // working pitch radii sum to a
    assert!(
        rel(
            g.working_pitch_radius[0] + g.working_pitch_radius[1],
            g.centre_distance
        ) < 1e-14
    );

    let p = GearParams {
        helix_angle: 30.0_f64.to_radians(),
        teeth: [12, 60],
        profile_shift: [0.09809, 0.0],
        ..GearParams::paper()
    };
    let g = GearGeometry::new(&p).unwrap();
    assert!((g.transverse_pressure_angle.to_degrees() - 22.79588).abs() < 5e-6);
    assert!((g.working_pressure_angle.to_degrees() - 23.1126).abs() < 5e-5);
    assert!((g.centre_distance * 1e3 - 125.000).abs() < 5e-4);
    // involute equation holds exactly
    let an = p.normal_pressure_angle;
    let rhs = involute(g.transverse_pressure_angle) + 2.0 * 0.09809 * an.tan() / 72.0;
    assert!((involute(g.working_pressure_angle) - rhs).abs() < 1e-15);
}

/// Source: force decomposition of the normal force on the flank — ISO 21771 /
/// standard textbook relations: Fn = T/(rb1 cos βb) must equal
/// Ft/(cos αn cos β) with Ft = T/r1, Fa = Ft tan β, Fr = Ft tan αt, and the
/// three components must add up to Fn (Pythagoras).
#[test]
fn tooth_force_relations() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let t = 126.0;
    let f = g.tooth_forces(t);
    let beta = 20.0_f64.to_radians();
    let an = 20.0_f64.to_radians();
    let r1 = 17.0 * 3e-3 / beta.cos() / 2.0;
    let ft = t / r1;
    assert!(rel(f.tangential, ft) < 1e-13);
    assert!(rel(f.normal, ft / (an.cos() * beta.cos())) < 1e-13);
    assert!(rel(f.axial, ft * beta.tan()) < 1e-13);
    assert!(rel(f.radial, ft * g.transverse_pressure_angle.tan()) < 1e-13);
    let sum = (f.tangential.powi(2) + f.radial.powi(2) + f.axial.powi(2)).sqrt();
    assert!(rel(sum, f.normal) < 1e-13);
    // also for a shifted pair (working pitch circle, working helix angle)
    let p = GearParams {
        profile_shift: [0.4, 0.1],
        ..GearParams::paper()
    };
    let g = GearGeometry::new(&p).unwrap();
    let f = g.tooth_forces(t);
    let sum = (f.tangential.powi(2) + f.radial.powi(2) + f.axial.powi(2)).sqrt();
    assert!(rel(sum, f.normal) < 1e-13);
    assert!(rel(f.tangential * g.working_pitch_radius[0], t) < 1e-13);
}

#[test]
fn each_invalid_field_gives_its_own_error() {
    let base = GearParams::paper();
    let check = |p: GearParams, expect: fn(&GearError) -> bool| {
        let e = GearGeometry::new(&p).unwrap_err();
        assert!(expect(&e), "unexpected error {e:?}");
        assert!(!e.to_string().is_empty());
    };
    check(
        GearParams {
            normal_module: 0.0,
            ..base.clone()
        },
        |e| matches!(e, GearError::InvalidModule { value } if *value == 0.0),
    );
    check(
        GearParams {
            normal_module: f64::NAN,
            ..base.clone()
        },
        |e| matches!(e, GearError::InvalidModule { .. }),
    );
    check(
        GearParams {
            teeth: [17, 0],
            ..base.clone()
        },
        |e| matches!(e, GearError::InvalidTeeth { index: 1, value: 0 }),
    );
    check(
        GearParams {
            helix_angle: 45.0_f64.to_radians(),
            ..base.clone()
        },
        |e| matches!(e, GearError::HelixAngleOutOfRange { .. }),
    );
    check(
        GearParams {
            helix_angle: -0.1,
            ..base.clone()
        },
        |e| matches!(e, GearError::HelixAngleOutOfRange { value } if *value == -0.1),
    );
    check(
        GearParams {
            normal_pressure_angle: 0.0,
            ..base.clone()
        },
        |e| matches!(e, GearError::PressureAngleOutOfRange { .. }),
    );
    check(
        GearParams {
            normal_pressure_angle: 35.0_f64.to_radians(),
            ..base.clone()
        },
        |e| matches!(e, GearError::PressureAngleOutOfRange { .. }),
    );
    check(
        GearParams {
            addendum_coefficient: 0.0,
            ..base.clone()
        },
        |e| matches!(e, GearError::InvalidAddendum { .. }),
    );
    check(
        GearParams {
            clearance_coefficient: -0.1,
            ..base.clone()
        },
        |e| matches!(e, GearError::InvalidClearance { .. }),
    );
    check(
        GearParams {
            profile_shift: [0.0, f64::INFINITY],
            ..base.clone()
        },
        |e| matches!(e, GearError::InvalidProfileShift { index: 1, .. }),
    );
    check(
        GearParams {
            face_width: -0.03,
            ..base.clone()
        },
        |e| matches!(e, GearError::InvalidFaceWidth { value } if *value == -0.03),
    );
}

/// A tiny addendum (ha* = 0.5) gives εα < 1; hand value from the ISO 21771
/// formula with da = d + 2·0.5·mn.
#[test]
fn small_addendum_cannot_mesh() {
    let p = GearParams {
        addendum_coefficient: 0.5,
        ..GearParams::paper()
    };
    let mn = 3.0_f64;
    let beta = 20.0_f64.to_radians();
    let at = (20.0_f64.to_radians().tan() / beta.cos()).atan();
    let mt = mn / beta.cos();
    let (d1, d2) = (17.0 * mt, 60.0 * mt);
    let (db1, db2) = (d1 * at.cos(), d2 * at.cos());
    let (da1, da2) = (d1 + mn, d2 + mn);
    let eps = (0.5 * ((da1 * da1 - db1 * db1).sqrt() + (da2 * da2 - db2 * db2).sqrt())
        - 0.5 * (d1 + d2) * at.sin())
        / (PI * mt * at.cos());
    assert!(eps < 1.0);
    match GearGeometry::new(&p) {
        Err(GearError::CannotMesh { contact_ratio }) => assert!(rel(contact_ratio, eps) < 1e-11),
        other => panic!("expected CannotMesh, got {other:?}"),
    }
}

/// Source: theoretical undercut limit x_min = ha* − z sin²α / 2 (spur), i.e.
/// z_min = 2/sin²20° = 17.1 for x = 0 (Niemann/Winter; KHK Gear Technical
/// Reference "undercut"). z1 = 8: x_min = 1 − 4 sin²20° = 0.53209.
#[test]
fn undercut_refused_and_accepted_with_enough_shift() {
    let x_min = 1.0 - 4.0 * 20.0_f64.to_radians().sin().powi(2);
    match GearGeometry::new(&spur(8, 30, 0.0, 0.0)) {
        Err(GearError::Undercut {
            gear: 1,
            shift,
            min_shift,
        }) => {
            assert_eq!(shift, 0.0);
            assert!((min_shift - x_min).abs() < 1e-14);
            assert!((min_shift - 0.53209).abs() < 5e-6);
        }
        other => panic!("expected Undercut, got {other:?}"),
    }
    // just below the limit is refused, a bit above is accepted
    assert!(matches!(
        GearGeometry::new(&spur(8, 30, x_min - 1e-6, 0.0)),
        Err(GearError::Undercut { .. })
    ));
    let g = GearGeometry::new(&spur(8, 30, 0.6, 0.0)).unwrap();
    assert!(g.transverse_contact_ratio > 1.0);
    // undercut of gear 2 is reported for gear 2
    assert!(matches!(
        GearGeometry::new(&spur(30, 8, 0.0, 0.0)),
        Err(GearError::Undercut { gear: 2, .. })
    ));
    // the 17-tooth helical pinion of the paper case is not undercut
    // (x_min = 1 − 17 sin²αt/(2 cos β) = −0.18 < 0)
    let xm = min_profile_shift_no_undercut(17, 3e-3, 20f64.to_radians(), 20f64.to_radians(), 1.0);
    let at = (20f64.to_radians().tan() / 20f64.to_radians().cos()).atan();
    assert!(
        (xm - (1.0 - 17.0 * at.sin().powi(2) / (2.0 * 20f64.to_radians().cos()))).abs() < 1e-14
    );
    assert!(xm < 0.0);
}

/// Tip interference: z = 6/40 spur with x = 1.0/2.0. Hand check:
/// the tip of gear 2 reaches √(ra2² − rb2²) beyond a·sin αwt (T1).
#[test]
fn tip_interference_is_detected() {
    let p = spur(6, 40, 1.0, 2.0);
    match GearGeometry::new(&p) {
        Err(GearError::TipInterference { gear, path, limit }) => {
            assert_eq!(gear, 2);
            assert!(path > limit);
            // independent hand computation of the limit
            let al = 20.0_f64.to_radians();
            let inv_w = involute(al) + 2.0 * 3.0 * al.tan() / 46.0;
            let aw = inverse_involute(inv_w);
            assert!((involute(aw) - inv_w).abs() < 1e-15);
            let a = 0.5 * 46.0 * 3e-3 * al.cos() / aw.cos();
            assert!(rel(limit, a * aw.sin()) < 1e-12);
            let r2 = 20.0 * 3e-3;
            let ra2 = r2 + 3e-3 * 3.0;
            let rb2 = r2 * al.cos();
            assert!(rel(path, (ra2 * ra2 - rb2 * rb2).sqrt()) < 1e-12);
        }
        other => panic!("expected TipInterference, got {other:?}"),
    }
}

#[test]
fn params_serde_roundtrip_lowercase_hand_and_unknown_fields() {
    let p = GearParams::paper();
    let s = serde_json::to_string(&p).unwrap();
    assert!(s.contains("\"hand1\":\"right\""), "{s}");
    let back: GearParams = serde_json::from_str(&s).unwrap();
    assert_eq!(back, p);
    let bad = s.replacen('{', "{\"hand2\":\"left\",", 1);
    assert!(serde_json::from_str::<GearParams>(&bad).is_err());
    assert_eq!(Hand::Left.opposite(), Hand::Right);
}

#[test]
fn inverse_involute_inverts() {
    for deg in [1.0_f64, 10.0, 20.0, 26.0886, 35.0, 50.0] {
        let a = deg.to_radians();
        assert!((inverse_involute(involute(a)) - a).abs() < 1e-13, "{deg}");
    }
}
