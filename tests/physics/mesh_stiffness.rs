//! Tests of `mesh_stiffness`: ISO 6336-1 method B against a published worked
//! example and a hand calculation; the contact-line TVMS against independent
//! computations (exact integrals, slicing into thin spur gears, spur
//! single/double contact, integer contact ratios); the table model and its
//! loaders.

use helical_gear_rotor::gear::mesh_stiffness::*;
use helical_gear_rotor::spec::gear_geometry::*;
use helical_gear_rotor::spec::mesh_model::*;
use helical_gear_rotor::spec::mesh_table::*;
use std::f64::consts::PI;

const TWO_PI: f64 = 2.0 * PI;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

fn paper_opts() -> IsoStiffnessOptions {
    IsoStiffnessOptions {
        nominal_torque: 126.0,
        ..Default::default()
    }
}

fn tvms(p: &GearParams) -> (GearGeometry, MeshStiffness) {
    let g = GearGeometry::new(p).unwrap();
    let m = MeshStiffness::new(&g, MeshModel::TimeVarying, &paper_opts()).unwrap();
    (g, m)
}

/// Source: ISO/TR 6336-30:2017, Annex A example 1 "single helical case
/// carburized gear pair" (mn = 8 mm, z = 17/103, x = 0.145/0, β = 15.8°,
/// αn = 20°, b = 100 mm, basic rack hfP = 1.4 mn, T1 = 9000 N·m), reference
/// values as transcribed in gfsReboucas/Drivetrain, MATISO_6336.m
/// `example_01`: zn = 18.905/114.543, Ft = 127352 N, c′th = 17.85584,
/// c′ = 12.37047, cγα = 17.46485, cγβ = 14.84512 N/(mm·µm).
/// c′th and c′ are compared to the printed digits. cγα depends on εα, and the
/// TR uses a = 500 mm (our zero-backlash a = 499.998 mm) and its own tip
/// diameters, so it is compared to 5e-4 relative (εα: 1.5495 here vs
/// 1.5491 implied by the TR's cγα/c′).
#[test]
fn iso6336_method_b_reproduces_iso_tr_6336_30_example_1() {
    let p = GearParams {
        normal_module: 8e-3,
        teeth: [17, 103],
        helix_angle: 15.8_f64.to_radians(),
        hand1: Hand::Right,
        normal_pressure_angle: 20_f64.to_radians(),
        addendum_coefficient: 1.0,
        clearance_coefficient: 0.4,
        profile_shift: [0.145, 0.0],
        face_width: 0.1,
    };
    let g = GearGeometry::new(&p).unwrap();
    let opts = IsoStiffnessOptions {
        nominal_torque: 9000.0,
        ..Default::default()
    };
    let s = iso6336_stiffness(&g, &opts).unwrap();
    assert!((s.virtual_teeth[0] - 18.905).abs() < 5e-4);
    assert!((s.virtual_teeth[1] - 114.543).abs() < 5e-4);
    assert!((s.line_load * 100.0 - 127352.0).abs() < 1.0); // Ft [N] = line load · b[mm]
    assert_eq!(s.low_load_factor, 1.0);
    assert!((s.c_b - 0.9).abs() < 1e-15);
    assert!((s.c_th - 17.85584).abs() < 5e-6, "{}", s.c_th);
    assert!((s.c_prime - 12.37047).abs() < 5e-6, "{}", s.c_prime);
    assert!(rel(s.c_gamma_alpha, 17.46485) < 5e-4, "{}", s.c_gamma_alpha);
    assert!(rel(s.c_gamma_beta, 14.84512) < 5e-4, "{}", s.c_gamma_beta);
}

/// Hand calculation of ISO 6336-1 method B for the paper case, step by step
/// (independent of the library except for εα, checked in the geometry tests).
#[test]
fn iso6336_paper_case_hand_calculation() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let s = iso6336_stiffness(&g, &paper_opts()).unwrap();
    let beta = 20.0_f64.to_radians();
    // sin βb = sin β cos αn
    let bb = (beta.sin() * 20.0_f64.to_radians().cos()).asin();
    let f = bb.cos().powi(2) * beta.cos();
    let (zn1, zn2) = (17.0 / f, 60.0 / f);
    let q = 0.04723 + 0.15551 / zn1 + 0.25791 / zn2; // x = 0: C4..C9 terms vanish
    let cth = 1.0 / q;
    let cb: f64 = (1.0 + 0.5 * (1.2 - 1.25)) * 1.0; // αn = 20°
    assert!((cb - 0.975).abs() < 1e-15);
    let cp = cth * 0.8 * 1.0 * cb * beta.cos();
    // line load: Ft = T / r1, r1 = 17·3/(2 cos β) mm → 4643.2 N / 30 mm = 154.8 N/mm > 100
    let ft = 126.0 / (17.0 * 3e-3 / (2.0 * beta.cos()));
    assert!(rel(s.line_load, ft / 30.0) < 1e-12);
    assert!(s.line_load > 100.0);
    let cga = cp * (0.75 * g.transverse_contact_ratio + 0.25);
    assert!(rel(s.q_prime, q) < 1e-14);
    assert!(rel(s.c_th, cth) < 1e-14);
    assert!(rel(s.c_prime, cp) < 1e-14);
    assert!(rel(s.c_gamma_alpha, cga) < 1e-14);
    // k_mean = cγα [N/(mm·µm)] · 1e9 · b [m]
    assert!(rel(s.k_mean, cga * 1e9 * 0.03) < 1e-14);
}

/// Low-load correction (ISO 6336-1:2006, Ft KA / b < 100 N/mm): c′ scales with
/// ((Ft KA / b)/100)^0.25; off → no scaling; zero load with the correction on is an error.
/// Hand evaluation at 50 N·m on the paper's pair: r1 = m_n z1 / (2 cos β) =
/// 3 mm · 17 / (2 cos 20°) = 27.1365 mm, Ft = 1842.53 N, Ft / b = 61.4178 N/mm,
/// (0.614178)^0.25 = 0.885266 (the linear ratio, 0.614, made the mesh 31 % too soft).
#[test]
fn low_load_correction() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let full = iso6336_stiffness(&g, &paper_opts()).unwrap();
    let low = IsoStiffnessOptions {
        nominal_torque: 50.0,
        ..Default::default()
    };
    let s = iso6336_stiffness(&g, &low).unwrap();
    assert!((s.line_load - 61.4178).abs() < 1e-4, "{}", s.line_load);
    assert!(
        (s.low_load_factor - 0.885266).abs() < 1e-6,
        "{}",
        s.low_load_factor
    );
    assert!(rel(s.c_prime, full.c_prime * 0.885266) < 1e-6);
    let off = IsoStiffnessOptions {
        low_load_correction: false,
        ..low.clone()
    };
    assert_eq!(iso6336_stiffness(&g, &off).unwrap().c_prime, full.c_prime);
    let zero = IsoStiffnessOptions::default();
    assert!(matches!(
        iso6336_stiffness(&g, &zero),
        Err(MeshError::NonPositiveLineLoad { .. })
    ));
    let bad = IsoStiffnessOptions {
        c_m: 0.0,
        ..paper_opts()
    };
    assert!(matches!(
        iso6336_stiffness(&g, &bad),
        Err(MeshError::InvalidOption { field: "c_m", .. })
    ));
}

/// The TVMS mean over one period equals the ISO mean: exactly from the
/// breakpoint table, and numerically by dense midpoint sampling of
/// `stiffness()` (paper helical case; continuous piecewise linear, so the
/// sampling error is O(h²)).
#[test]
fn tvms_mean_equals_iso_mean() {
    let (_, m) = tvms(&GearParams::paper());
    let k_iso = m.iso().k_mean;
    assert!(rel(m.mean(), k_iso) < 1e-12);
    let n = 200_000;
    let sampled: f64 = (0..n)
        .map(|i| m.stiffness((i as f64 + 0.5) * TWO_PI / n as f64))
        .sum::<f64>()
        / n as f64;
    assert!(rel(sampled, k_iso) < 1e-9, "{}", rel(sampled, k_iso));
    // periodic in p, any real argument
    for p in [0.3, 2.0, 5.9] {
        let k = m.stiffness(p);
        assert!(rel(m.stiffness(p + 7.0 * TWO_PI), k) < 1e-12);
        assert!(rel(m.stiffness(p - 3.0 * TWO_PI), k) < 1e-12);
    }
    // min/max agree with dense sampling
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for i in 0..n {
        let k = m.stiffness(i as f64 * TWO_PI / n as f64);
        lo = lo.min(k);
        hi = hi.max(k);
    }
    assert!(rel(lo, m.min()) < 1e-9 && rel(hi, m.max()) < 1e-9);
    // transverse / normal convention: Fn = Fbt / cos βb, δn = δt cos βb
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let cb = g.base_helix_angle.cos();
    let (dt, fbt) = (1e-6, m.mean() * 1e-6);
    let kn = (fbt / cb) / (dt * cb);
    assert!(rel(m.mean_stiffness_along(Plane::Normal), kn) < 1e-14);
    assert_eq!(m.mean_stiffness_along(Plane::Transverse), m.mean());
}

/// Ripple vanishes when εβ is an integer (b = n π mn / sin β): the contact-line
/// length is then constant. Checked with exact min/max and dense sampling.
#[test]
fn ripple_vanishes_for_integer_overlap_ratio() {
    for n in [1.0, 2.0] {
        let beta = 20.0_f64.to_radians();
        let p = GearParams {
            face_width: n * PI * 3e-3 / beta.sin(),
            ..GearParams::paper()
        };
        let (g, m) = tvms(&p);
        assert!((g.overlap_ratio - n).abs() < 1e-12);
        assert!((m.max() - m.min()) / m.mean() < 1e-9, "εβ = {n}");
        for i in 0..1000 {
            let k = m.stiffness(i as f64 * 0.00628);
            assert!(rel(k, m.mean()) < 1e-9);
        }
    }
    // and it does not vanish for the paper case (εβ = 1.089, εα = 1.515)
    let (_, m) = tvms(&GearParams::paper());
    assert!((m.max() - m.min()) / m.mean() > 1e-2);
}

/// Ripple vanishes when εα is an integer (here 2, by choosing ha*) for a
/// helical pair with non-integer εβ.
#[test]
fn ripple_vanishes_for_integer_transverse_contact_ratio() {
    let mk = |ha: f64| GearParams {
        teeth: [40, 80],
        helix_angle: 15.0_f64.to_radians(),
        addendum_coefficient: ha,
        face_width: 0.02,
        ..GearParams::paper()
    };
    let eps = |ha: f64| GearGeometry::new(&mk(ha)).unwrap().transverse_contact_ratio;
    let (mut lo, mut hi) = (1.0, 1.6);
    assert!(eps(lo) < 2.0 && eps(hi) > 2.0);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if eps(mid) < 2.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (g, m) = tvms(&mk(hi));
    assert!((g.transverse_contact_ratio - 2.0).abs() < 1e-12);
    assert!(g.overlap_ratio.fract() > 0.1 && g.overlap_ratio.fract() < 0.9);
    assert!((m.max() - m.min()) / m.mean() < 1e-9);
    // spur gear with εα = 2 as well: always exactly two pairs in contact
    let mk_spur = |ha: f64| GearParams {
        helix_angle: 0.0,
        ..mk(ha)
    };
    let eps_s = |ha: f64| {
        GearGeometry::new(&mk_spur(ha))
            .unwrap()
            .transverse_contact_ratio
    };
    let (mut lo, mut hi) = (1.0, 1.6);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if eps_s(mid) < 2.0 {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let (_, m) = tvms(&mk_spur(hi));
    assert!((m.max() - m.min()) / m.mean() < 1e-9);
}

/// Spur gears (β = 0): k alternates between double and single contact,
/// k_double = 2 k_single; single contact occupies the fraction (2 − εα) of the
/// period, at p ∈ (2π(εα − 1), 2π) with p = 0 at the start of contact of a
/// new pair (point A). Hand derivation: pair 0 enters at p = 0, the previous
/// pair leaves when it has travelled gα, i.e. at p = 2π(εα − 1).
#[test]
fn spur_single_double_alternation() {
    // 20/60 teeth (a 17-tooth spur pinion would be undercut without shift)
    let p = GearParams {
        helix_angle: 0.0,
        teeth: [20, 60],
        ..GearParams::paper()
    };
    let (g, m) = tvms(&p);
    let ea = g.transverse_contact_ratio;
    assert!(ea > 1.0 && ea < 2.0);
    assert!(rel(m.max(), 2.0 * m.min()) < 1e-12);
    // k_single = k_mean / εα (mean = k_s [2(εα−1) + (2−εα)] = k_s εα)
    assert!(rel(m.min(), m.iso().k_mean / ea) < 1e-12);
    let p_leave = TWO_PI * (ea - 1.0);
    let double_mid = 0.5 * p_leave;
    let single_mid = 0.5 * (p_leave + TWO_PI);
    assert!(rel(m.stiffness(double_mid), m.max()) < 1e-12);
    assert!(rel(m.stiffness(single_mid), m.min()) < 1e-12);
    assert_eq!(m.contact_line_count(double_mid), 2);
    assert_eq!(m.contact_line_count(single_mid), 1);
    assert!(rel(m.stiffness(p_leave - 1e-9), m.max()) < 1e-12);
    assert!(rel(m.stiffness(p_leave + 1e-9), m.min()) < 1e-12);
    assert!(rel(m.stiffness(TWO_PI - 1e-9), m.min()) < 1e-12);
    assert!(rel(m.stiffness(1e-9), m.max()) < 1e-12);
    // fraction of the period in single contact, by sampling
    let n = 100_000;
    let single = (0..n)
        .filter(|&i| {
            let k = m.stiffness((i as f64 + 0.5) * TWO_PI / n as f64);
            rel(k, m.min()) < 1e-9
        })
        .count();
    let frac = single as f64 / n as f64;
    assert!(
        (frac - (2.0 - ea)).abs() < 2.0 / n as f64,
        "{frac} vs {}",
        2.0 - ea
    );
}

/// Independent check: slice the face width into N thin spur gears. Slice j at
/// y_j = (j + ½) b/N is a spur mesh whose phase lags by y_j tan βb / pbt base
/// pitches; it contributes (b/N)/cos βb per tooth pair in contact
/// (pair k in contact iff 0 <= pbt (p/2π + k) − y_j tan βb <= gα). The total
/// must agree with the exact contact-line length, with an error that shrinks
/// like 1/N (< 1e-3 relative at N = 2000).
#[test]
fn slicing_into_thin_spur_gears_agrees() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let m = MeshStiffness::new(&g, MeshModel::TimeVarying, &paper_opts()).unwrap();
    let b = g.params.face_width;
    let tb = g.base_helix_angle.tan();
    let cb = g.base_helix_angle.cos();
    let pbt = g.transverse_base_pitch;
    let ga = g.path_of_contact;
    let sliced = |p: f64, n: usize| -> f64 {
        let mut total = 0.0;
        for j in 0..n {
            let y = (j as f64 + 0.5) * b / n as f64;
            let mut count = 0;
            for k in -2..10 {
                let x = pbt * (p / TWO_PI + k as f64) - y * tb;
                if (0.0..=ga).contains(&x) {
                    count += 1;
                }
            }
            total += count as f64 * (b / n as f64) / cb;
        }
        total
    };
    let max_err = |n: usize| {
        (0..97)
            .map(|i| {
                let p = (i as f64 + 0.123) * TWO_PI / 97.0;
                rel(sliced(p, n), m.contact_line_length(p))
            })
            .fold(0.0, f64::max)
    };
    let e200 = max_err(200);
    let e2000 = max_err(2000);
    assert!(e2000 < 1e-3, "{e2000}");
    assert!(e2000 < e200 / 4.0, "{e200} {e2000}");
    // stiffness = k_line · L
    let p = 1.234;
    assert!(
        rel(
            m.stiffness(p),
            m.stiffness_per_line_length() * m.contact_line_length(p)
        ) < 1e-12
    );
    // mean contact-line length b εα / cos βb (exact) vs slicing mean
    let n_p = 400;
    let mean_sliced: f64 = (0..n_p)
        .map(|i| sliced((i as f64 + 0.5) * TWO_PI / n_p as f64, 2000))
        .sum::<f64>()
        / n_p as f64;
    assert!(rel(mean_sliced, b * g.transverse_contact_ratio / cb) < 2e-3);
}

#[test]
fn constant_mean_model() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let m = MeshStiffness::new(&g, MeshModel::ConstantMean, &paper_opts()).unwrap();
    let k = m.iso().k_mean;
    for p in [-10.0, 0.0, 1.0, 100.0] {
        assert_eq!(m.stiffness(p), k);
    }
    assert_eq!(m.min(), k);
    assert_eq!(m.max(), k);
    assert!(rel(m.mean(), k) < 1e-15);
}

/// Table model: exact at nodes, linear in between, periodic wrap between the
/// last node and the first node + 2π (hand-computed values).
#[test]
fn table_model_interpolation_and_wrap() {
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    let pts = vec![(1.0, 100.0), (2.0, 300.0), (4.0, 200.0)];
    let m = MeshStiffness::new(&g, MeshModel::Table(pts.clone()), &paper_opts()).unwrap();
    for &(a, k) in &pts {
        assert!(rel(m.stiffness(a), k) < 1e-14);
        assert!(rel(m.stiffness(a + TWO_PI), k) < 1e-12);
        assert!(rel(m.stiffness(a - 5.0 * TWO_PI), k) < 1e-12);
    }
    assert!(rel(m.stiffness(1.5), 200.0) < 1e-14);
    assert!(rel(m.stiffness(3.0), 250.0) < 1e-14);
    // wrap: from (4, 200) to (1 + 2π, 100)
    let gap = 1.0 + TWO_PI - 4.0;
    let at = |q: f64| 200.0 + (100.0 - 200.0) * (q - 4.0) / gap;
    assert!(rel(m.stiffness(5.5), at(5.5)) < 1e-13);
    assert!(rel(m.stiffness(0.5), at(0.5 + TWO_PI)) < 1e-13);
    assert!(rel(m.stiffness(0.0), at(TWO_PI)) < 1e-13);
    assert!(rel(m.stiffness(TWO_PI - 1e-12), at(TWO_PI)) < 1e-9);
    assert_eq!(m.max(), 300.0);
    assert_eq!(m.min(), 100.0);
    // exact mean of a periodic polygon: Σ (k_i + k_{i+1})/2 Δ_i / 2π
    let mean = (200.0 * 1.0 + 250.0 * 2.0 + 150.0 * gap) / TWO_PI;
    assert!(rel(m.mean(), mean) < 1e-13);
    // table starting at 0
    let m = MeshStiffness::new(
        &g,
        MeshModel::Table(vec![(0.0, 1.0), (PI, 3.0)]),
        &paper_opts(),
    )
    .unwrap();
    assert!(rel(m.stiffness(1.5 * PI), 2.0) < 1e-14);
    assert!(rel(m.stiffness(-0.5 * PI), 2.0) < 1e-13);
}

#[test]
fn table_validation_errors() {
    use MeshError::*;
    assert!(matches!(
        validate_table(&[(0.0, 1.0)]),
        Err(TooFewPoints { count: 1 })
    ));
    assert!(matches!(
        validate_table(&[(0.0, 1.0), (TWO_PI, 1.0)]),
        Err(AngleOutOfRange { index: 1, .. })
    ));
    assert!(matches!(
        validate_table(&[(-0.1, 1.0), (1.0, 1.0)]),
        Err(AngleOutOfRange { index: 0, .. })
    ));
    assert!(matches!(
        validate_table(&[(1.0, 1.0), (1.0, 2.0)]),
        Err(NotIncreasing { index: 1, .. })
    ));
    assert!(matches!(
        validate_table(&[(0.0, 1.0), (1.0, 0.0)]),
        Err(InvalidStiffness { index: 1, .. })
    ));
    assert!(matches!(
        validate_table(&[(0.0, f64::NAN), (1.0, 1.0)]),
        Err(InvalidStiffness { index: 0, .. })
    ));
    let g = GearGeometry::new(&GearParams::paper()).unwrap();
    assert!(matches!(
        MeshStiffness::new(&g, MeshModel::Table(vec![]), &paper_opts()),
        Err(TooFewPoints { count: 0 })
    ));
}

#[test]
fn csv_loader() {
    let t =
        table_from_csv_str("angle_rad,stiffness\n0.0, 1e8\n# comment\n\n3.0;2e8\n5 3e8\n").unwrap();
    assert_eq!(t, vec![(0.0, 1e8), (3.0, 2e8), (5.0, 3e8)]);
    assert_eq!(
        table_from_csv_str("0,1\n1,2").unwrap(),
        vec![(0.0, 1.0), (1.0, 2.0)]
    );
    match table_from_csv_str("a,k\n0,1\n1,x\n") {
        Err(MeshError::Csv { line: 3, message }) => assert!(message.contains("stiffness")),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        table_from_csv_str("0,1\n1,2,3\n"),
        Err(MeshError::Csv { line: 2, .. })
    ));
    // a header is only allowed on the first line
    assert!(matches!(
        table_from_csv_str("0,1\nangle,k\n"),
        Err(MeshError::Csv { line: 2, .. })
    ));
    assert!(matches!(
        table_from_csv_str("0,1\n0.5,2\n0.4,3\n"),
        Err(MeshError::NotIncreasing { index: 2, .. })
    ));
}

#[test]
fn json_loader() {
    let a = table_from_json_str("[[0.0, 1e8], [3.0, 2e8]]").unwrap();
    assert_eq!(a, vec![(0.0, 1e8), (3.0, 2e8)]);
    let b = table_from_json_str(r#"{"angle": [0.0, 3.0], "stiffness": [1e8, 2e8]}"#).unwrap();
    assert_eq!(a, b);
    let msg = |s: &str| match table_from_json_str(s) {
        Err(MeshError::Json { message }) => message,
        other => panic!("{other:?}"),
    };
    assert!(msg("[[0.0, 1e8], [3.0]]").contains("[1]"));
    assert!(msg(r#"[[0.0, 1e8], [3.0, "x"]]"#).contains("[1][1]"));
    assert!(msg(r#"{"angle": [0.0, 3.0]}"#).contains("stiffness"));
    assert!(msg(r#"{"angle": [0.0], "stiffness": [1.0, 2.0]}"#).contains("entries"));
    assert!(msg(r#"{"angle": [0.0, 1.0], "stiffness": [1.0, 2.0], "x": 1}"#).contains("\"x\""));
    assert!(msg(r#"{"angle": [0.0, 1.0], "stiffness": [1.0, null]}"#).contains("stiffness[1]"));
    assert!(msg("not json").len() > 3);
    assert!(matches!(
        table_from_json_str("[[0.0, 1.0], [7.0, 1.0]]"),
        Err(MeshError::AngleOutOfRange { index: 1, .. })
    ));
}

#[test]
fn model_codes() {
    assert_eq!(
        MeshModel::from_code(0, None).unwrap(),
        MeshModel::ConstantMean
    );
    assert_eq!(
        MeshModel::from_code(1, None).unwrap(),
        MeshModel::TimeVarying
    );
    let t = vec![(0.0, 1.0), (1.0, 2.0)];
    assert_eq!(
        MeshModel::from_code(2, Some(t.clone())).unwrap(),
        MeshModel::Table(t.clone())
    );
    assert!(matches!(
        MeshModel::from_code(3, None),
        Err(MeshError::UnknownModelCode { code: 3 })
    ));
    assert!(matches!(
        MeshModel::from_code(-1, None),
        Err(MeshError::UnknownModelCode { code: -1 })
    ));
    for m in [
        MeshModel::ConstantMean,
        MeshModel::TimeVarying,
        MeshModel::Table(t),
    ] {
        let c = m.code();
        let back = MeshModel::from_code(
            c,
            if c == 2 {
                Some(vec![(0.0, 1.0), (1.0, 2.0)])
            } else {
                None
            },
        )
        .unwrap();
        assert_eq!(back, m);
    }
    assert_eq!(MeshModel::default(), MeshModel::TimeVarying);
}

/// Hand values: two unit inertias on unit base radii give m_e = 1/2 kg;
/// c = 2 ζ √(k m) = 2 · 0.5 · √(4 · 1) = 2; and the critical damping
/// 2√(k m_e) gives ζ = 1 for the one-DOF torsional mesh model.
#[test]
fn damping_helpers() {
    assert!((equivalent_mass(1.0, 1.0, 1.0, 1.0) - 0.5).abs() < 1e-15);
    // m_e = 1/(rb1²/I1 + rb2²/I2) with I1 = 2e-3, I2 = 5e-2, rb = 0.025/0.09
    let me = equivalent_mass(2e-3, 5e-2, 0.025, 0.09);
    let hand = 1.0 / (0.025_f64.powi(2) / 2e-3 + 0.09_f64.powi(2) / 5e-2);
    assert!(rel(me, hand) < 1e-15);
    assert!((mesh_damping(4.0, 0.5, 1.0) - 2.0).abs() < 1e-15);
    assert!(rel(mesh_damping(5e8, 1.0, me), 2.0 * (5e8 * me).sqrt()) < 1e-15);
}
