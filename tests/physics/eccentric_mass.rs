//! Integration tests of the eccentric mass element (paper Section 2.2, re-derived;
//! the corrections of docs/model.md). Each test names its independent reference and tolerance.

use std::f64::consts::PI;
use std::ops::{Add, Mul, Neg, Sub};

use helical_gear_rotor::gear::eccentric_mass::{
    DOF_THETA_X, DOF_X, DOF_Y, DOF_Z, EccentricMass, EccentricMassError, TrigScalar, UnbalanceModel,
};
use nalgebra::{Matrix3x4, Matrix4, Vector4};

// ---------------------------------------------------------------------------------------
// Helpers
// ---------------------------------------------------------------------------------------

/// Minimal complex number for complex-step differentiation (f'(x) ≈ Im f(x + ih) / h,
/// no subtractive cancellation, so h = 1e-30 gives the derivative to round-off).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Cx {
    re: f64,
    im: f64,
}

impl Cx {
    fn new(re: f64, im: f64) -> Self {
        Self { re, im }
    }
}

impl Add for Cx {
    type Output = Cx;
    fn add(self, o: Cx) -> Cx {
        Cx::new(self.re + o.re, self.im + o.im)
    }
}

impl Sub for Cx {
    type Output = Cx;
    fn sub(self, o: Cx) -> Cx {
        Cx::new(self.re - o.re, self.im - o.im)
    }
}

impl Mul for Cx {
    type Output = Cx;
    fn mul(self, o: Cx) -> Cx {
        Cx::new(
            self.re * o.re - self.im * o.im,
            self.re * o.im + self.im * o.re,
        )
    }
}

impl Neg for Cx {
    type Output = Cx;
    fn neg(self) -> Cx {
        Cx::new(-self.re, -self.im)
    }
}

impl TrigScalar for Cx {
    fn from_f64(value: f64) -> Self {
        Cx::new(value, 0.0)
    }
    fn sin(self) -> Self {
        Cx::new(
            self.re.sin() * self.im.cosh(),
            self.re.cos() * self.im.sinh(),
        )
    }
    fn cos(self) -> Self {
        Cx::new(
            self.re.cos() * self.im.cosh(),
            -self.re.sin() * self.im.sinh(),
        )
    }
}

/// Deterministic xorshift64* generator (no `rand` dependency).
struct Rng(u64);

impl Rng {
    fn next_f64(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D);
        (v >> 11) as f64 / (1u64 << 53) as f64
    }
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * self.next_f64()
    }
}

/// J = ∂R/∂q of the point mass on (x, y, z, θx) at the angle ψ: R = (x, y + e cos ψ,
/// z + e sin ψ).
fn jacobian(e: f64, psi: f64) -> Matrix3x4<f64> {
    Matrix3x4::new(
        1.0,
        0.0,
        0.0,
        0.0,
        0.0,
        1.0,
        0.0,
        -e * psi.sin(),
        0.0,
        0.0,
        1.0,
        e * psi.cos(),
    )
}

fn max_abs(m: &Matrix4<f64>) -> f64 {
    m.iter().fold(0.0_f64, |a, v| a.max(v.abs()))
}

/// |a − b|max ≤ rel · max(|b|max) (zero reference ⇒ exact equality).
fn assert_mat_close(a: &Matrix4<f64>, b: &Matrix4<f64>, rel: f64, what: &str) {
    let scale = max_abs(b);
    let diff = max_abs(&(a - b));
    assert!(
        diff <= rel * scale,
        "{what}: max diff {diff:e} > {rel:e} × {scale:e}\n got {a}\n ref {b}"
    );
}

fn rpm_to_rad_s(rpm: f64) -> f64 {
    rpm * 2.0 * PI / 60.0
}

fn paper() -> EccentricMass {
    EccentricMass::PAPER_DEFAULT
}

/// Complex-step Jacobians of the exact Q with respect to q (K), q̇ (C), q̈ (M), at the
/// nominal trajectory q = q̇ = q̈ = 0.
fn complex_step_linearization(
    em: &EccentricMass,
    theta: f64,
    theta_dot: f64,
    theta_ddot: f64,
) -> (Matrix4<f64>, Matrix4<f64>, Matrix4<f64>) {
    const H: f64 = 1e-30;
    let zero = [Cx::new(0.0, 0.0); 4];
    let nominal = (
        Cx::from_f64(theta),
        Cx::from_f64(theta_dot),
        Cx::from_f64(theta_ddot),
    );
    let mut jac = [Matrix4::zeros(); 3];
    for (which, jac_w) in jac.iter_mut().enumerate() {
        for j in 0..4 {
            let mut args = [zero; 3];
            args[which][j] = Cx::new(0.0, H);
            let out = em.exact_generalized_inertia_force_generic(
                args[0], args[1], args[2], nominal.0, nominal.1, nominal.2,
            );
            for i in 0..4 {
                jac_w[(i, j)] = out[i].im / H;
            }
        }
    }
    (jac[2], jac[1], jac[0]) // (M, C, K)
}

// ---------------------------------------------------------------------------------------
// Rotating unbalance force (torsion locked)
// ---------------------------------------------------------------------------------------

/// Reference: classic rotating unbalance force m e Ω² (e.g. Vance, Rotordynamics of
/// Turbomachinery, ch. 2) with the paper's Section 4 data: 0.2 kg · 0.02 m ·
/// (10,000 rpm = 1047.2 rad/s)² = 4386.5 N. Tolerance 1e-12 relative to the closed form,
/// 0.05 N to the rounded paper-case number.
#[test]
fn constant_speed_force_is_classic_rotating_force_paper_case() {
    let em = paper();
    let omega = rpm_to_rad_s(10_000.0);
    let magnitude = em.mass * em.eccentricity * omega * omega;
    assert!((magnitude - 4386.5).abs() < 0.05, "magnitude {magnitude}");
    for k in 0..16 {
        let theta = 0.4 * k as f64 - 3.0;
        for model in [UnbalanceModel::Dynamic, UnbalanceModel::ConstantForce] {
            let f = em.terms(model, theta, omega, 0.0, false).f;
            let psi0 = theta + em.phase;
            assert!((f[DOF_Y] - magnitude * psi0.cos()).abs() <= 1e-12 * magnitude);
            assert!((f[DOF_Z] - magnitude * psi0.sin()).abs() <= 1e-12 * magnitude);
            assert_eq!(f[DOF_X], 0.0);
            assert_eq!(f[DOF_THETA_X], 0.0);
            let norm = (f[DOF_Y].powi(2) + f[DOF_Z].powi(2)).sqrt();
            assert!((norm - magnitude).abs() <= 1e-12 * magnitude);
        }
    }
    assert!((em.rotating_force_magnitude(omega) - magnitude).abs() <= 1e-12 * magnitude);
}

/// Reference: Newton's second law on the point mass, with its acceleration obtained by
/// central second differences of its position R(t) = e (cos ψ0(t), sin ψ0(t)) along the
/// prescribed run-up Θ(t) = Θ0 + Ω t + ½ α t² (node held, torsion locked). The force on
/// the node is −m R̈ and the torque about x is (R × (−m R̈))·x̂. Expected sign (derived):
/// F·t̂ = −m e α along the direction of motion t̂ = (−sin ψ0, cos ψ0), i.e. the reaction
/// to accelerating the mass, and F·r̂ = m e Ω²; θx gets −m e² α.
/// FD step h = 1e-4/|ψ̇|-scale: truncation ~h²ψ̇²/12 ≈ 1e-9, round-off ~4ε/(h²ψ̇²) ≈ 1e-7;
/// tolerance 1e-5 relative to m e (Ω² + |α|).
#[test]
fn run_up_tangential_force_and_torque_match_newton_on_the_mass() {
    let em = EccentricMass {
        mass: 0.2,
        eccentricity: 0.02,
        phase: 0.7,
    };
    let cases = [
        (0.3, 1047.2, 5.0e3),   // driver speeding up
        (1.1, 1047.2, -8.0e3),  // driver slowing down
        (-2.0, -296.7, -1.5e3), // driven gear (negative speed) speeding up
        (2.5, 0.0, 2.0e4),      // start from rest
    ];
    for (theta0, omega, alpha) in cases {
        let f = em
            .terms(UnbalanceModel::Dynamic, theta0, omega, alpha, false)
            .f;
        let me = em.mass * em.eccentricity;
        let psi0 = theta0 + em.phase;
        // Newton reference by finite differences of the mass position.
        let pos = |t: f64| {
            let psi = theta0 + omega * t + 0.5 * alpha * t * t + em.phase;
            (em.eccentricity * psi.cos(), em.eccentricity * psi.sin())
        };
        let rate = omega.abs().max(alpha.abs().sqrt()).max(1.0);
        let h = 1e-4 / rate;
        let (y_m, z_m) = pos(-h);
        let (y0, z0) = pos(0.0);
        let (y_p, z_p) = pos(h);
        let ay = (y_p - 2.0 * y0 + y_m) / (h * h);
        let az = (z_p - 2.0 * z0 + z_m) / (h * h);
        let f_ref = (-em.mass * ay, -em.mass * az);
        let torque_ref = y0 * f_ref.1 - z0 * f_ref.0;
        let tol = 1e-5 * me * (omega * omega + alpha.abs());
        assert!(
            (f[DOF_Y] - f_ref.0).abs() <= tol,
            "Fy {} vs {}",
            f[DOF_Y],
            f_ref.0
        );
        assert!(
            (f[DOF_Z] - f_ref.1).abs() <= tol,
            "Fz {} vs {}",
            f[DOF_Z],
            f_ref.1
        );
        assert!(
            (f[DOF_THETA_X] - torque_ref).abs() <= tol * em.eccentricity,
            "Tx {} vs {}",
            f[DOF_THETA_X],
            torque_ref
        );
        // Closed-form decomposition (radial / tangential) of the same force.
        let (r_hat, t_hat) = ((psi0.cos(), psi0.sin()), (-psi0.sin(), psi0.cos()));
        let radial = f[DOF_Y] * r_hat.0 + f[DOF_Z] * r_hat.1;
        let tangential = f[DOF_Y] * t_hat.0 + f[DOF_Z] * t_hat.1;
        let scale = me * (omega * omega + alpha.abs());
        assert!((radial - me * omega * omega).abs() <= 1e-12 * scale);
        assert!((tangential + me * alpha).abs() <= 1e-12 * scale);
        assert!((f[DOF_THETA_X] + me * em.eccentricity * alpha).abs() <= 1e-12 * scale);
        // ConstantForce carries the same lateral force but no torque.
        let fc = em
            .terms(UnbalanceModel::ConstantForce, theta0, omega, alpha, false)
            .f;
        assert_eq!(fc[DOF_Y], f[DOF_Y]);
        assert_eq!(fc[DOF_Z], f[DOF_Z]);
        assert_eq!(fc[DOF_THETA_X], 0.0);
        assert_eq!(fc[DOF_X], 0.0);
    }
}

// ---------------------------------------------------------------------------------------
// Linearization against the exact equations
// ---------------------------------------------------------------------------------------

/// Reference: complex-step derivative (h = 1e-30) of the exact nonlinear Lagrange force
/// Q(q, q̇, q̈) with respect to q̈ (→ M), q̇ (→ C), q (→ K) at the nominal trajectory, and
/// F_u = −Q(0, 0, 0). 300 random cases: Θ ∈ [−100, 100] rad, Θ̇ ∈ [−2000, 2000] rad/s (negative
/// = driven gear), Θ̈ ∈ [−1e5, 1e5] rad/s², e ∈ [1e-4, 0.1] m, m ∈ [0.01, 5] kg, γ ∈ [−π, π].
/// Tolerance 1e-10 relative to each matrix's largest entry (complex step has no
/// cancellation; observed differences are round-off, ~1e-16).
#[test]
fn linearized_matrices_equal_complex_step_jacobians_of_exact_force() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for case in 0..300 {
        let em = EccentricMass {
            mass: rng.uniform(0.01, 5.0),
            eccentricity: rng.uniform(1e-4, 0.1),
            phase: rng.uniform(-PI, PI),
        };
        em.validate().unwrap();
        let theta = rng.uniform(-100.0, 100.0);
        let theta_dot = if case % 10 == 0 {
            0.0
        } else {
            rng.uniform(-2000.0, 2000.0)
        };
        let theta_ddot = if case % 7 == 0 {
            0.0
        } else {
            rng.uniform(-1e5, 1e5)
        };
        let t = em.terms(UnbalanceModel::Dynamic, theta, theta_dot, theta_ddot, false);
        let (m_ref, c_ref, k_ref) = complex_step_linearization(&em, theta, theta_dot, theta_ddot);
        assert_mat_close(&t.m, &m_ref, 1e-10, &format!("M case {case}"));
        assert_mat_close(&t.c, &c_ref, 1e-10, &format!("C case {case}"));
        assert_mat_close(&t.k, &k_ref, 1e-10, &format!("K case {case}"));

        let z = Vector4::zeros();
        let q0 = em.exact_generalized_inertia_force(&z, &z, &z, theta, theta_dot, theta_ddot);
        let scale = q0.amax().max(1e-300);
        assert!(
            (t.f + q0).amax() <= 1e-12 * scale,
            "F case {case}: {} vs {}",
            t.f,
            -q0
        );
    }
}

/// Reference: Q_j = m R̈·∂R/∂q_j (d'Alembert / virtual work on the point mass) with R̈
/// from central second differences of R(t) along a random smooth trajectory
/// q(t) = q0 + v t + ½ a t², Θ(t) = Θ0 + Ω t + ½ α t², ∂R/∂q = [[1,0,0,0],[0,1,0,−e sin ψ],
/// [0,0,1,e cos ψ]]. Checks the exact (nonlinear, large θx) function itself, independently
/// of the Lagrange derivation. FD step as in the run-up test; tolerance 1e-5 relative to
/// m (e ψ̇² + e|ψ̈| + |q̈|).
#[test]
fn exact_force_matches_newton_virtual_work_at_large_torsion() {
    let mut rng = Rng(0x0bad_cafe_dead_beef);
    for case in 0..100 {
        let em = EccentricMass {
            mass: rng.uniform(0.05, 2.0),
            eccentricity: rng.uniform(1e-3, 0.05),
            phase: rng.uniform(-PI, PI),
        };
        let q0 = Vector4::from_fn(|i, _| {
            if i == 3 {
                rng.uniform(-PI, PI)
            } else {
                rng.uniform(-1e-2, 1e-2)
            }
        });
        let v = Vector4::from_fn(|i, _| rng.uniform(-1.0, 1.0) * if i == 3 { 50.0 } else { 0.5 });
        let a = Vector4::from_fn(|i, _| rng.uniform(-1.0, 1.0) * if i == 3 { 1e3 } else { 50.0 });
        let (th0, om, al) = (
            rng.uniform(-10.0, 10.0),
            rng.uniform(-1500.0, 1500.0),
            rng.uniform(-1e4, 1e4),
        );
        let q = Vector4::from(q0);
        let got = em.exact_generalized_inertia_force(&q, &v, &a, th0, om, al);

        let pos = |t: f64| {
            let qt = q0 + v * t + a * (0.5 * t * t);
            let psi = th0 + om * t + 0.5 * al * t * t + qt[3] + em.phase;
            nalgebra::Vector3::new(
                qt[0],
                qt[1] + em.eccentricity * psi.cos(),
                qt[2] + em.eccentricity * psi.sin(),
            )
        };
        let psi_dot = om + v[3];
        let psi_ddot = al + a[3];
        let rate = psi_dot.abs().max(psi_ddot.abs().sqrt()).max(1.0);
        let h = 1e-4 / rate;
        let acc = (pos(h) - pos(0.0) * 2.0 + pos(-h)) / (h * h);
        let psi = th0 + q0[3] + em.phase;
        let jac = jacobian(em.eccentricity, psi);
        let reference = jac.transpose() * acc * em.mass;
        let scale = em.mass
            * (em.eccentricity * (psi_dot * psi_dot + psi_ddot.abs())
                + a.fixed_rows::<3>(0).amax());
        for i in 0..4 {
            let s = if i == DOF_THETA_X {
                scale * em.eccentricity
            } else {
                scale
            };
            assert!(
                (got[i] - reference[i]).abs() <= 1e-5 * s,
                "case {case} dof {i}: {} vs {}",
                got[i],
                reference[i]
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Paper-faithful switch
// ---------------------------------------------------------------------------------------

/// Reference: docs/model.md#unbalance-models ("omitted by default") and the paper's printed K_u(θx,θx) = m1u e² θ̇d²
/// (positive). Exact equality by default; 1e-15 relative with the switch.
#[test]
fn paper_faithful_switch_controls_spurious_torsional_stiffness() {
    let em = paper();
    let omega = rpm_to_rad_s(10_000.0);
    for (theta, w, al) in [(0.3, omega, 0.0), (1.7, -omega * 17.0 / 60.0, 120.0)] {
        let def = em.terms(UnbalanceModel::Dynamic, theta, w, al, false);
        assert_eq!(def.k[(DOF_THETA_X, DOF_THETA_X)], 0.0);
        let pf = em.terms(UnbalanceModel::Dynamic, theta, w, al, true);
        let expected = em.mass * em.eccentricity.powi(2) * w * w;
        assert!(expected > 0.0);
        let got = pf.k[(DOF_THETA_X, DOF_THETA_X)];
        assert!(
            (got - expected).abs() <= 1e-15 * expected,
            "{got} vs {expected}"
        );
        // Nothing else changes.
        let mut diff = pf.k - def.k;
        diff[(DOF_THETA_X, DOF_THETA_X)] = 0.0;
        assert_eq!(diff, Matrix4::zeros());
        assert_eq!(pf.m, def.m);
        assert_eq!(pf.c, def.c);
        assert_eq!(pf.f, def.f);
        // The switch is ignored by the matrix-free models.
        for model in [UnbalanceModel::None, UnbalanceModel::ConstantForce] {
            assert_eq!(
                em.terms(model, theta, w, al, true),
                em.terms(model, theta, w, al, false)
            );
        }
    }
}

// ---------------------------------------------------------------------------------------
// Structure, split and low-rank factorization
// ---------------------------------------------------------------------------------------

/// Reference: M_u = m JᵀJ with J = ∂R/∂q at θx = 0 (the point mass's kinetic-energy
/// Hessian); hence symmetric, PSD, singular (rank 3). Tolerance 1e-14 relative.
#[test]
fn mass_matrix_is_m_jt_j_symmetric_and_singular() {
    let mut rng = Rng(42);
    for _ in 0..50 {
        let em = EccentricMass {
            mass: rng.uniform(0.01, 5.0),
            eccentricity: rng.uniform(1e-3, 0.1),
            phase: rng.uniform(-PI, PI),
        };
        let theta = rng.uniform(-20.0, 20.0);
        let t = em.terms(UnbalanceModel::Dynamic, theta, 300.0, 10.0, false);
        let psi0 = theta + em.phase;
        let j = jacobian(em.eccentricity, psi0);
        let reference = j.transpose() * j * em.mass;
        assert_mat_close(&t.m, &reference, 1e-14, "M = m JᵀJ");
        assert_eq!(t.m, t.m.transpose());
        let eig = t.m.symmetric_eigenvalues();
        let min = eig.iter().fold(f64::INFINITY, |a, &v| a.min(v));
        assert!(
            min.abs() <= 1e-12 * max_abs(&t.m),
            "M singular: min eig {min}"
        );
        assert!(eig.iter().all(|&v| v >= -1e-12 * max_abs(&t.m)));
    }
}

/// Reference: the linearized equations (module doc): C_u, K_u non-zero only in the θx
/// column of the y, z rows ⇒ asymmetric. Exact comparisons.
#[test]
fn damping_and_stiffness_are_asymmetric_with_theta_column_support() {
    let em = paper();
    let t = em.terms(UnbalanceModel::Dynamic, 0.4, 1047.2, 3.0e3, false);
    for mat in [&t.c, &t.k] {
        for i in 0..4 {
            for j in 0..4 {
                let allowed = j == DOF_THETA_X && (i == DOF_Y || i == DOF_Z);
                if !allowed {
                    assert_eq!(mat[(i, j)], 0.0, "entry ({i},{j})");
                }
            }
        }
        let asym = max_abs(&(mat - mat.transpose()));
        assert!(asym > 0.0, "asymmetry {asym}");
    }
    assert!((t.c[(DOF_Y, DOF_THETA_X)] - t.c[(DOF_THETA_X, DOF_Y)]).abs() > 1.0);
    assert!((t.k[(DOF_Z, DOF_THETA_X)] - t.k[(DOF_THETA_X, DOF_Z)]).abs() > 1.0);
    // Axial DOF is decoupled: only M(x, x) = m.
    assert_eq!(t.m[(DOF_X, DOF_X)], em.mass);
    for j in 1..4 {
        assert_eq!(t.m[(DOF_X, j)], 0.0);
        assert_eq!(t.m[(j, DOF_X)], 0.0);
    }
}

/// Reference: definition constant + varying = terms (exact up to one addition,
/// tolerance 1e-15 relative); the low-rank vectors reproduce the dense varying matrices
/// and U Vᵀ reproduces the effective matrix a0 ΔM + a1 ΔC + ΔK to 1e-14 relative; rank ≤ 2.
#[test]
fn constant_plus_varying_and_low_rank_factorization() {
    let mut rng = Rng(7);
    for _ in 0..100 {
        let em = EccentricMass {
            mass: rng.uniform(0.01, 5.0),
            eccentricity: rng.uniform(1e-3, 0.1),
            phase: rng.uniform(-PI, PI),
        };
        let (th, w, al) = (
            rng.uniform(-50.0, 50.0),
            rng.uniform(-2000.0, 2000.0),
            rng.uniform(-1e4, 1e4),
        );
        let pf = rng.next_f64() < 0.5;
        let full = em.terms(UnbalanceModel::Dynamic, th, w, al, pf);
        let var = em.varying(th, w, al, pf);
        assert_mat_close(&(em.constant_mass() + var.m), &full.m, 1e-15, "M split");
        assert_eq!(var.c, full.c);
        assert_eq!(var.k, full.k);
        assert_eq!(var.f, full.f);

        let lr = em.varying_low_rank(th, w, al, pf);
        assert_mat_close(&lr.m.to_matrix(), &var.m, 1e-14, "ΔM low rank");
        assert_mat_close(&lr.c.to_matrix(), &var.c, 1e-14, "ΔC low rank");
        assert_mat_close(&lr.k.to_matrix(), &var.k, 1e-14, "ΔK low rank");
        assert_eq!(lr.f, var.f);

        // Newmark average acceleration constants for h = 1e-5 s.
        let h = 1e-5;
        let (a0, a1) = (1.0 / (0.25 * h * h), 0.5 / (0.25 * h));
        let eff_dense = var.m * a0 + var.c * a1 + var.k;
        let eff = lr.effective(a0, a1);
        let (u, v) = eff.factors();
        assert_mat_close(&(u * v.transpose()), &eff_dense, 1e-14, "U Vᵀ");
        assert_mat_close(&eff.to_matrix(), &eff_dense, 1e-14, "effective");
        let sv = eff_dense.singular_values();
        let mut sorted: Vec<f64> = sv.iter().copied().collect();
        sorted.sort_by(|a, b| b.total_cmp(a));
        assert!(sorted[2] <= 1e-12 * sorted[0], "rank ≤ 2: {sorted:?}");
        // ΔM has rank exactly 2 with eigenvalues ±m e.
        let eig = var.m.symmetric_eigenvalues();
        let me = em.mass * em.eccentricity;
        let mut e: Vec<f64> = eig.iter().copied().collect();
        e.sort_by(|a, b| a.total_cmp(b));
        assert!((e[0] + me).abs() <= 1e-12 * me && (e[3] - me).abs() <= 1e-12 * me);
        // Combination helper is linear.
        let comb = lr.m.combine(2.0, &lr.k, -3.0).to_matrix();
        assert_mat_close(&comb, &(var.m * 2.0 - var.k * 3.0), 1e-14, "combine");
    }
    let z = helical_gear_rotor::gear::eccentric_mass::ThetaCross::zero();
    assert_eq!(z.to_matrix(), Matrix4::zeros());
}

// ---------------------------------------------------------------------------------------
// Models, validation
// ---------------------------------------------------------------------------------------

/// Reference: the `unbalance.model` codes (docs/model.md#unbalance-models) (0 none, 1 constant force, 2 dynamic).
#[test]
fn model_codes_round_trip_and_unknown_code_errors() {
    for (code, model) in [
        (0, UnbalanceModel::None),
        (1, UnbalanceModel::ConstantForce),
        (2, UnbalanceModel::Dynamic),
    ] {
        assert_eq!(UnbalanceModel::from_code(code).unwrap(), model);
        assert_eq!(model.code(), code);
    }
    for bad in [-1, 3, 99, i64::MAX] {
        let err = UnbalanceModel::from_code(bad).unwrap_err();
        assert_eq!(err, EccentricMassError::UnknownModelCode(bad));
        assert!(err.to_string().contains(&bad.to_string()));
    }
}

/// Reference: model definitions (module doc). None ⇒ all zero; ConstantForce ⇒ zero
/// matrices and the rotating force m e (Θ̇² r̂ − Θ̈ t̂) on (y, z). Exact / 1e-12 relative.
#[test]
fn none_and_constant_force_models() {
    let em = paper();
    let (th, w, al) = (0.9, 1047.2, 2.0e3);
    assert_eq!(
        em.terms(UnbalanceModel::None, th, w, al, false),
        helical_gear_rotor::gear::eccentric_mass::EccentricTerms::zero()
    );
    let cf = em.terms(UnbalanceModel::ConstantForce, th, w, al, false);
    assert_eq!(cf.m, Matrix4::zeros());
    assert_eq!(cf.c, Matrix4::zeros());
    assert_eq!(cf.k, Matrix4::zeros());
    let me = em.mass * em.eccentricity;
    let (s, c) = (th + em.phase).sin_cos();
    let fy = me * (w * w * c + al * s);
    let fz = me * (w * w * s - al * c);
    let scale = me * w * w;
    assert!((cf.f[DOF_Y] - fy).abs() <= 1e-12 * scale);
    assert!((cf.f[DOF_Z] - fz).abs() <= 1e-12 * scale);
    assert_eq!(cf.f[DOF_X], 0.0);
    assert_eq!(cf.f[DOF_THETA_X], 0.0);
}

/// Reference: the documented parameter ranges; errors name field and value.
#[test]
fn validate_rejects_bad_parameters_with_field_and_value() {
    assert!(paper().validate().is_ok());
    assert!(
        EccentricMass {
            mass: 0.0,
            eccentricity: 0.0,
            phase: -7.0
        }
        .validate()
        .is_ok()
    );
    let cases = [
        (
            EccentricMass {
                mass: -0.1,
                ..paper()
            },
            "mass",
            "-0.1",
        ),
        (
            EccentricMass {
                mass: f64::INFINITY,
                ..paper()
            },
            "mass",
            "inf",
        ),
        (
            EccentricMass {
                eccentricity: f64::NAN,
                ..paper()
            },
            "eccentricity",
            "NaN",
        ),
        (
            EccentricMass {
                eccentricity: -1e-3,
                ..paper()
            },
            "eccentricity",
            "-0.001",
        ),
        (
            EccentricMass {
                phase: f64::NEG_INFINITY,
                ..paper()
            },
            "phase",
            "-inf",
        ),
    ];
    for (em, field, value) in cases {
        let err = em.validate().unwrap_err();
        match &err {
            EccentricMassError::InvalidParameter { field: f, .. } => assert_eq!(*f, field),
            other => panic!("unexpected {other:?}"),
        }
        let msg = err.to_string();
        assert!(msg.contains(field) && msg.contains(value), "{msg}");
    }
}

// ---------------------------------------------------------------------------------------
// Conservation laws of the exact equations
// ---------------------------------------------------------------------------------------

/// Reference: Noether — for a free gear disk (mass M_d, polar inertia J) carrying the
/// point mass, with isotropic lateral/axial springs k and constant nominal speed
/// (Θ̈ = 0, so the Lagrangian is autonomous in ψ), the exact equations
/// M_d q̈ + J-terms + Q(q, q̇, q̈) + k q = 0 conserve total energy and the angular
/// momentum about x. Integrated with RK4 (h = 2e-5 s, 0.2 s, ω·h ≤ 0.03 ⇒ local error
/// ~1e-13); tolerance 1e-9 relative drift. A sign error in any Coriolis/centripetal term
/// of Q breaks both.
#[test]
fn exact_equations_conserve_energy_and_angular_momentum() {
    let em = EccentricMass {
        mass: 0.2,
        eccentricity: 0.02,
        phase: 0.3,
    };
    let (m_d, j_d, k_s, omega) = (2.0, 1e-3, 2.0e4, 400.0);
    // Theta(t) = omega t prescribed; state (q, q̇).
    let accel = |t: f64, q: &Vector4<f64>, qd: &Vector4<f64>| -> Vector4<f64> {
        let theta = omega * t;
        let z = Vector4::zeros();
        let b = em.exact_generalized_inertia_force(q, qd, &z, theta, omega, 0.0);
        let mut a_mat = Matrix4::from_diagonal(&Vector4::new(m_d, m_d, m_d, j_d));
        for jj in 0..4 {
            let col = em.exact_generalized_inertia_force(
                q,
                qd,
                &Vector4::ith(jj, 1.0),
                theta,
                omega,
                0.0,
            ) - b;
            for i in 0..4 {
                a_mat[(i, jj)] += col[i];
            }
        }
        let mut rhs = -b;
        for i in 0..3 {
            rhs[i] -= k_s * q[i];
        }
        a_mat.lu().solve(&rhs).expect("non-singular mass")
    };
    let invariants = |t: f64, q: &Vector4<f64>, qd: &Vector4<f64>| -> (f64, f64) {
        let psi = omega * t + q[3] + em.phase;
        let psi_d = omega + qd[3];
        let (ry, rz) = (
            q[1] + em.eccentricity * psi.cos(),
            q[2] + em.eccentricity * psi.sin(),
        );
        let (vy, vz) = (
            qd[1] - em.eccentricity * psi_d * psi.sin(),
            qd[2] + em.eccentricity * psi_d * psi.cos(),
        );
        let energy = 0.5 * m_d * (qd[0].powi(2) + qd[1].powi(2) + qd[2].powi(2))
            + 0.5 * j_d * psi_d * psi_d
            + 0.5 * em.mass * (qd[0].powi(2) + vy * vy + vz * vz)
            + 0.5 * k_s * (q[0].powi(2) + q[1].powi(2) + q[2].powi(2));
        let ang = j_d * psi_d + m_d * (q[1] * qd[2] - q[2] * qd[1]) + em.mass * (ry * vz - rz * vy);
        (energy, ang)
    };
    let mut q = Vector4::new(1e-4, 2e-4, -1e-4, 0.0);
    let mut qd = Vector4::new(0.0, 0.05, 0.02, 20.0);
    let (e0, l0) = invariants(0.0, &q, &qd);
    let h = 2e-5;
    let steps = 10_000;
    let mut max_theta: f64 = 0.0;
    for n in 0..steps {
        let t = n as f64 * h;
        let k1v = accel(t, &q, &qd);
        let k1x = qd;
        let k2v = accel(t + 0.5 * h, &(q + k1x * (0.5 * h)), &(qd + k1v * (0.5 * h)));
        let k2x = qd + k1v * (0.5 * h);
        let k3v = accel(t + 0.5 * h, &(q + k2x * (0.5 * h)), &(qd + k2v * (0.5 * h)));
        let k3x = qd + k2v * (0.5 * h);
        let k4v = accel(t + h, &(q + k3x * h), &(qd + k3v * h));
        let k4x = qd + k3v * h;
        q += (k1x + k2x * 2.0 + k3x * 2.0 + k4x) * (h / 6.0);
        qd += (k1v + k2v * 2.0 + k3v * 2.0 + k4v) * (h / 6.0);
        max_theta = max_theta.max(q[3].abs());
    }
    let (e1, l1) = invariants(steps as f64 * h, &q, &qd);
    assert!(
        max_theta > 1.0,
        "torsion should move far (nonlinear regime): {max_theta}"
    );
    assert!((e1 - e0).abs() <= 1e-9 * e0, "energy {e0} → {e1}");
    assert!(
        (l1 - l0).abs() <= 1e-9 * l0.abs(),
        "ang. momentum {l0} → {l1}"
    );
}
