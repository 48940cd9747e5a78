//! Tests of `helical_gear_rotor::strength::criteria`.
//!
//! Independent references: nalgebra `SymmetricEigen` (QR-based symmetric eigen
//! solver) and constructed spectra `R·diag(λ)·Rᵀ`; textbook closed forms for
//! uniaxial tension/compression and pure shear (Yu, *Unified Strength Theory and
//! Its Applications*, Springer 2018, ch. 4–5; any mechanics-of-materials text).

use helical_gear_rotor::strength::criteria::{
    self as criteria, Criteria, StrengthError, UstParams, evaluate, invariants, mohr_coulomb,
    principal_stresses, stress_tensor, tresca, twin_shear, unified, unified_branch1,
    unified_branch2, unified_first_branch, unified_function, von_mises,
};
use nalgebra::{Matrix3, Quaternion, SymmetricEigen, UnitQuaternion};

/// Required accuracy of principal stresses relative to the Frobenius norm.
const EIG_TOL: f64 = 1e-10;

/// Deterministic SplitMix64 PRNG.
struct Rng(u64);

impl Rng {
    fn next_u64(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }
    /// Uniform in [0, 1).
    fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 * (1.0 / (1u64 << 53) as f64)
    }
    /// Uniform in [-1, 1).
    fn sym(&mut self) -> f64 {
        2.0 * self.unit() - 1.0
    }
    fn rotation(&mut self) -> Matrix3<f64> {
        loop {
            let q = Quaternion::new(self.sym(), self.sym(), self.sym(), self.sym());
            let n = q.norm();
            if n > 1e-3 && n <= 1.0 {
                return *UnitQuaternion::from_quaternion(q)
                    .to_rotation_matrix()
                    .matrix();
            }
        }
    }
    fn tensor(&mut self, scale: f64) -> Matrix3<f64> {
        stress_tensor(
            scale * self.sym(),
            scale * self.sym(),
            scale * self.sym(),
            scale * self.sym(),
            scale * self.sym(),
            scale * self.sym(),
        )
    }
    /// Random sorted principal stresses (σ1 ≥ σ2 ≥ σ3) of magnitude `scale`.
    fn principal(&mut self, scale: f64) -> [f64; 3] {
        let mut p = [scale * self.sym(), scale * self.sym(), scale * self.sym()];
        p.sort_by(|a, b| b.total_cmp(a));
        p
    }
}

fn sorted_desc(mut v: [f64; 3]) -> [f64; 3] {
    v.sort_by(|a, b| b.total_cmp(a));
    v
}

fn reference_eigen(t: &Matrix3<f64>) -> [f64; 3] {
    let e = SymmetricEigen::new(*t).eigenvalues;
    sorted_desc([e[0], e[1], e[2]])
}

fn rotated(r: &Matrix3<f64>, d: [f64; 3]) -> Matrix3<f64> {
    let m = r * Matrix3::from_diagonal(&nalgebra::Vector3::new(d[0], d[1], d[2])) * r.transpose();
    // Symmetrise exactly (rounding makes R·D·Rᵀ slightly asymmetric).
    (m + m.transpose()) * 0.5
}

/// max_i |a_i − b_i| / ‖t‖_F (0 if both exactly equal for the zero tensor).
fn rel_err(a: &[f64; 3], b: &[f64; 3], t: &Matrix3<f64>) -> f64 {
    let n = t.norm();
    let d = (0..3).map(|i| (a[i] - b[i]).abs()).fold(0.0, f64::max);
    if n == 0.0 { d } else { d / n }
}

/// Check one tensor against SymmetricEigen (and optionally a known spectrum);
/// returns the larger relative error.
fn check(t: &Matrix3<f64>, known: Option<[f64; 3]>) -> f64 {
    let p = principal_stresses(t);
    assert!(p[0] >= p[1] && p[1] >= p[2], "not sorted: {p:?}");
    let mut e = rel_err(&p, &reference_eigen(t), t);
    if let Some(k) = known {
        // The constructed spectrum is exact up to the rounding of R·D·Rᵀ (~1e-16).
        e = e.max(rel_err(&p, &sorted_desc(k), t));
    }
    assert!(e <= EIG_TOL, "error {e:e} for {t:?}: got {p:?}");
    e
}

#[test]
fn principal_general_random_tensors_all_scales() {
    let mut rng = Rng(1);
    let mut worst: f64 = 0.0;
    for &scale in &[1.0, 1e6, 1e12, 1e-6, 1e-3] {
        for _ in 0..2000 {
            worst = worst.max(check(&rng.tensor(scale), None));
        }
    }
    println!("general: worst relative error {worst:e}");
}

#[test]
fn principal_double_roots_random_rotations() {
    // R·diag(a, a, b)·Rᵀ: the case where the plain trig formula loses ~8 digits.
    let mut rng = Rng(2);
    let mut worst: f64 = 0.0;
    for &scale in &[1.0, 1e12, 1e-6] {
        for _ in 0..1500 {
            let r = rng.rotation();
            let (a, b) = (scale * rng.sym(), scale * rng.sym());
            let d = if rng.unit() < 0.5 {
                [a, a, b]
            } else {
                [b, a, a]
            };
            worst = worst.max(check(&rotated(&r, d), Some(d)));
        }
    }
    println!("double roots: worst relative error {worst:e}");
}

#[test]
fn principal_nearly_double_roots() {
    let mut rng = Rng(3);
    let mut worst: f64 = 0.0;
    for &gap in &[1e-4, 1e-7, 1e-9, 1e-11, 1e-13, 1e-15] {
        for _ in 0..300 {
            let r = rng.rotation();
            let (a, b) = (1e8 * rng.sym(), 1e8 * rng.sym());
            let d = [a, a + gap * 1e8, b];
            worst = worst.max(check(&rotated(&r, d), Some(d)));
        }
    }
    println!("nearly double roots: worst relative error {worst:e}");
}

#[test]
fn principal_triple_roots_hydrostatic() {
    let mut rng = Rng(4);
    for &scale in &[1.0, 1e12, 1e-6, 1e300, 1e-300] {
        for _ in 0..200 {
            let a = scale * rng.sym();
            // Exact hydrostatic: J2 = 0 branch, result must be exact.
            let t = Matrix3::identity() * a;
            assert_eq!(principal_stresses(&t), [a, a, a]);
            // Rotated hydrostatic: tiny rounding deviator (~1e-16).
            let t = rotated(&rng.rotation(), [a, a, a]);
            let p = principal_stresses(&t);
            assert!(rel_err(&p, &[a, a, a], &t) <= EIG_TOL, "{p:?} vs {a}");
        }
    }
}

#[test]
fn principal_zero_roots_and_zero_tensor() {
    assert_eq!(principal_stresses(&Matrix3::zeros()), [0.0; 3]);
    let mut rng = Rng(5);
    let mut worst: f64 = 0.0;
    for _ in 0..1000 {
        let r = rng.rotation();
        let (a, b) = (1e8 * rng.sym(), 1e8 * rng.sym());
        worst = worst.max(check(&rotated(&r, [0.0, a, b]), Some([0.0, a, b])));
        worst = worst.max(check(&rotated(&r, [0.0, 0.0, a]), Some([0.0, 0.0, a])));
    }
    println!("zero roots: worst relative error {worst:e}");
}

#[test]
fn principal_large_mean_small_deviator() {
    // p·I + small deviator: error is relative to the norm (dominated by p).
    let mut rng = Rng(6);
    for _ in 0..1000 {
        let t = Matrix3::identity() * (1e9 * rng.sym()) + rng.tensor(1e-2);
        check(&t, None);
    }
}

#[test]
fn principal_extreme_scales_no_overflow() {
    // SymmetricEigen is not used here (it may overflow); compare to the known spectrum.
    let mut rng = Rng(7);
    for &scale in &[1e300, 1e-300, 1e-310] {
        for _ in 0..200 {
            let r = rng.rotation();
            let d = [scale * rng.sym(), scale * rng.sym(), scale * rng.sym()];
            let t = rotated(&r, d);
            let p = principal_stresses(&t);
            let tol = if scale < 1e-300 { 1e-6 } else { EIG_TOL }; // subnormal inputs
            assert!(rel_err(&p, &sorted_desc(d), &t) <= tol, "{p:?} vs {d:?}");
            assert!(p.iter().all(|x| x.is_finite()));
        }
    }
}

#[test]
fn principal_satisfy_invariants() {
    // σ³ − I1σ² + I2σ − I3 = 0 ⇔ I1 = Σσ, I2 = Σσiσj, I3 = Πσ.
    let mut rng = Rng(8);
    for _ in 0..2000 {
        let t = rng.tensor(1e8);
        let n = t.norm();
        let [s1, s2, s3] = principal_stresses(&t);
        let [i1, i2, i3] = invariants(&t);
        assert!((i1 - (s1 + s2 + s3)).abs() <= 1e-12 * n);
        assert!((i2 - (s1 * s2 + s2 * s3 + s3 * s1)).abs() <= 1e-12 * n * n);
        assert!((i3 - s1 * s2 * s3).abs() <= 1e-12 * n * n * n);
    }
}

#[test]
fn principal_uses_symmetric_part_and_nan() {
    let t = Matrix3::new(1.0, 2.0, 0.0, 4.0, 1.0, 0.0, 0.0, 0.0, 0.0);
    // Symmetric part has τxy = 3: eigenvalues 4, 0, −2.
    let p = principal_stresses(&t);
    assert!(rel_err(&p, &[4.0, 0.0, -2.0], &t) < 1e-15);
    let mut t = Matrix3::zeros();
    t[(1, 2)] = f64::NAN;
    assert!(principal_stresses(&t).iter().all(|x| x.is_nan()));
}

/// The plain trigonometric formula (no deflation), for comparison only.
fn naive_trig(t: &Matrix3<f64>) -> [f64; 3] {
    let p = t.trace() / 3.0;
    let s = t - Matrix3::identity() * p;
    let j2 = 0.5 * (s * s).trace();
    if j2 == 0.0 {
        return [p; 3];
    }
    let c = (1.5 * 3f64.sqrt() * s.determinant() / j2.powf(1.5)).clamp(-1.0, 1.0);
    let th = c.acos() / 3.0;
    let r = 2.0 * (j2 / 3.0).sqrt();
    let tp = std::f64::consts::TAU / 3.0;
    sorted_desc([
        p + r * th.cos(),
        p + r * (th - tp).cos(),
        p + r * (th + tp).cos(),
    ])
}

#[test]
fn plain_trig_formula_loses_accuracy_near_double_roots() {
    // Documents why the deflation step exists: on double roots the plain formula
    // misses 1e-10, the implementation does not.
    let mut rng = Rng(9);
    let (mut naive_worst, mut ours_worst): (f64, f64) = (0.0, 0.0);
    for _ in 0..2000 {
        let r = rng.rotation();
        let (a, b) = (rng.sym(), rng.sym());
        let d = [a, a, b];
        let t = rotated(&r, d);
        naive_worst = naive_worst.max(rel_err(&naive_trig(&t), &sorted_desc(d), &t));
        ours_worst = ours_worst.max(rel_err(&principal_stresses(&t), &sorted_desc(d), &t));
    }
    println!("double roots: plain trig {naive_worst:e}, implementation {ours_worst:e}");
    assert!(naive_worst > EIG_TOL);
    assert!(ours_worst < 1e-14);
}

// ---------------------------------------------------------------- criteria

const MPA: f64 = 1e6;

fn all_params() -> Vec<UstParams> {
    let mut v = Vec::new();
    for &b in &[0.0, 0.25, 0.5, 0.75, 1.0] {
        for &alpha in &[0.2, 0.5, 0.8, 1.0] {
            v.push(UstParams::new(b, alpha).unwrap());
        }
    }
    v
}

#[test]
fn uniaxial_tension_gives_100_mpa_for_every_criterion() {
    let t = stress_tensor(100.0 * MPA, 0.0, 0.0, 0.0, 0.0, 0.0);
    for params in all_params() {
        let c = evaluate(&t, &params);
        for v in [c.von_mises, c.tresca, c.twin_shear, c.unified] {
            assert!((v - 100.0 * MPA).abs() <= 1e-6, "{c:?} {params:?}");
        }
        assert!((mohr_coulomb(&c.principal, params.alpha) - 100.0 * MPA).abs() <= 1e-6);
    }
}

#[test]
fn uniaxial_compression_at_sigma_c_gives_sigma_t_in_ust() {
    // Calibration: −σc with σc = σt/α must reach σt for every b.
    for params in all_params() {
        let sc = 100.0 * MPA / params.alpha;
        let c = evaluate(&stress_tensor(0.0, -sc, 0.0, 0.0, 0.0, 0.0), &params);
        assert!((c.unified - 100.0 * MPA).abs() <= 1e-6, "{params:?}");
    }
}

#[test]
fn pure_shear_100_mpa_textbook_values() {
    let t = stress_tensor(0.0, 0.0, 0.0, 100.0 * MPA, 0.0, 0.0);
    let c: Criteria = evaluate(&t, &UstParams::new(0.5, 1.0).unwrap());
    let tol = 1e-6; // Pa
    assert!((c.von_mises - 3f64.sqrt() * 100.0 * MPA).abs() <= tol);
    assert!((c.von_mises / MPA - 173.205).abs() < 1e-3);
    assert!((c.tresca - 200.0 * MPA).abs() <= tol);
    assert!((c.twin_shear - 150.0 * MPA).abs() <= tol);
    assert!((c.unified - 500.0 / 3.0 * MPA).abs() <= tol);
    assert!((c.unified / MPA - 166.667).abs() < 1e-3);
}

#[test]
fn ust_special_cases_random_states() {
    let mut rng = Rng(20);
    for _ in 0..20000 {
        let p = rng.principal(500.0 * MPA);
        let tol = 1e-12 * 500.0 * MPA;
        let ust = |b: f64, alpha: f64| unified(&p, &UstParams::new(b, alpha).unwrap());
        assert!((ust(0.0, 1.0) - tresca(&p)).abs() <= tol);
        assert!((ust(1.0, 1.0) - twin_shear(&p)).abs() <= tol);
        let alpha = 0.05 + 0.95 * rng.unit();
        assert!((ust(0.0, alpha) - mohr_coulomb(&p, alpha)).abs() <= tol);
    }
}

#[test]
fn ust_shear_form_equals_closed_forms() {
    // F·(1+α)/(1+b) (Yu's τ/σ form with C = (1+b)σt/(1+α)) equals the closed forms
    // σ1 − α(bσ2+σ3)/(1+b) (branch 1) and (σ1+bσ2)/(1+b) − ασ3 (branch 2).
    let mut rng = Rng(21);
    let (mut n1, mut n2) = (0, 0);
    for _ in 0..20000 {
        let p = rng.principal(500.0 * MPA);
        let params = UstParams::new(rng.unit(), 0.01 + 0.99 * rng.unit()).unwrap();
        let eq = unified_function(&p, &params) * (1.0 + params.alpha) / (1.0 + params.b);
        let closed = if unified_first_branch(&p, &params) {
            n1 += 1;
            unified_branch1(&p, &params)
        } else {
            n2 += 1;
            unified_branch2(&p, &params)
        };
        assert!((eq - closed).abs() <= 1e-12 * 500.0 * MPA);
        assert_eq!(closed, unified(&p, &params));
    }
    assert!(n1 > 1000 && n2 > 1000, "both branches exercised: {n1} {n2}");
}

#[test]
fn ust_is_continuous_across_branch_boundary() {
    // Boundary: σ2 = (σ1 + ασ3)/(1+α). branch1 − branch2 = b(σ1 + ασ3 − (1+α)σ2)/(1+b),
    // so UST = max(branch1, branch2) and is Lipschitz with constant ≤ 1 in σ2.
    let mut rng = Rng(22);
    for _ in 0..20000 {
        let params = UstParams::new(rng.unit(), 0.01 + 0.99 * rng.unit()).unwrap();
        let s1 = 500.0 * MPA * rng.sym();
        let s3 = s1 - 500.0 * MPA * rng.unit();
        let s2 = (s1 + params.alpha * s3) / (1.0 + params.alpha);
        let p = [s1, s2, s3];
        let tol = 1e-12 * 1e9;
        assert!((unified_branch1(&p, &params) - unified_branch2(&p, &params)).abs() <= tol);
        for &h in &[1e-3, 1.0, 1e3] {
            let lo = unified(&[s1, (s2 - h).max(s3), s3], &params);
            let hi = unified(&[s1, (s2 + h).min(s1), s3], &params);
            assert!(
                (hi - lo).abs() <= 2.0 * h + tol,
                "jump {} for h={h}",
                hi - lo
            );
        }
        // Random states: UST equals the larger of the two closed forms.
        let q = rng.principal(500.0 * MPA);
        let m = unified_branch1(&q, &params).max(unified_branch2(&q, &params));
        assert!((unified(&q, &params) - m).abs() <= tol);
    }
}

#[test]
fn ordering_twin_shear_le_von_mises_le_tresca() {
    // With σ1 − σ3 = 1, σ2 = σ3 + t, t ∈ [0,1]: Tresca = 1, VM = √(1 − t + t²),
    // TS = 1 − t/2 (t ≤ ½) or (1+t)/2 (t ≥ ½). VM² − TS² = 3t²/4 resp. 3(1−t)²/4 ≥ 0
    // and VM² ≤ 1, so TS ≤ VM ≤ Tresca for every state (the chain is right);
    // the extreme ratios occur at pure shear (t = ½): Tresca/VM = VM/TS = 2/√3,
    // Tresca/TS = 4/3. UST(α = 1) decreases monotonically in b from Tresca to TS.
    let mut rng = Rng(23);
    let k = 2.0 / 3f64.sqrt();
    for _ in 0..20000 {
        let t = rng.tensor(300.0 * MPA);
        let tol = 1e-12 * t.norm();
        let c = evaluate(&t, &UstParams::new(0.5, 1.0).unwrap());
        assert!(c.twin_shear <= c.von_mises + tol, "{c:?}");
        assert!(c.von_mises <= c.tresca + tol, "{c:?}");
        assert!(c.tresca <= k * c.von_mises + tol);
        assert!(c.von_mises <= k * c.twin_shear + tol);
        assert!(c.tresca <= 4.0 / 3.0 * c.twin_shear + tol);
        let mut prev = f64::INFINITY;
        for i in 0..=10 {
            let u = unified(&c.principal, &UstParams::new(i as f64 / 10.0, 1.0).unwrap());
            assert!(u <= prev + tol && u >= c.twin_shear - tol && u <= c.tresca + tol);
            prev = u;
        }
    }
}

#[test]
fn ust_params_validation_names_field_and_value() {
    assert!(UstParams::new(0.0, 1.0).is_ok());
    assert!(UstParams::new(1.0, 1e-9).is_ok());
    for (b, alpha, field) in [
        (-0.1, 1.0, "b"),
        (1.1, 1.0, "b"),
        (f64::NAN, 1.0, "b"),
        (0.5, 0.0, "alpha"),
        (0.5, 1.5, "alpha"),
        (0.5, f64::INFINITY, "alpha"),
    ] {
        let e = UstParams::new(b, alpha).unwrap_err();
        let StrengthError::InvalidParameter { field: f, .. } = &e;
        assert_eq!(*f, field);
        let msg = e.to_string();
        assert!(msg.contains(&format!("`{field}`")), "{msg}");
        let v = if field == "b" { b } else { alpha };
        assert!(msg.contains(&format!("{v}")), "{msg}");
    }
}

#[test]
fn evaluate_matches_individual_functions() {
    let mut rng = Rng(24);
    for _ in 0..1000 {
        let t = rng.tensor(1e8);
        let params = UstParams::new(rng.unit(), 0.1 + 0.9 * rng.unit()).unwrap();
        let c = evaluate(&t, &params);
        let p = principal_stresses(&t);
        assert_eq!(c.principal, p);
        assert_eq!(c.von_mises, von_mises(&p));
        assert_eq!(c.tresca, criteria::tresca(&p));
        assert_eq!(c.twin_shear, twin_shear(&p));
        assert_eq!(c.unified, unified(&p, &params));
        // von Mises from the tensor components (independent formula).
        let s = |i: usize, j: usize| t[(i, j)];
        let vm = (0.5
            * ((s(0, 0) - s(1, 1)).powi(2)
                + (s(1, 1) - s(2, 2)).powi(2)
                + (s(2, 2) - s(0, 0)).powi(2))
            + 3.0 * (s(0, 1).powi(2) + s(1, 2).powi(2) + s(0, 2).powi(2)))
        .sqrt();
        assert!((vm - c.von_mises).abs() <= 1e-12 * t.norm());
    }
}
